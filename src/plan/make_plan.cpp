#include "driving/actions.hpp"
#include "experiment/policy_factory.hpp"
#include "plan/input_cache.hpp"
#include "plan/plan.hpp"
#include "util/canonical_path.hpp"
#include "util/errors.hpp"
#include "util/utc_time.hpp"

namespace ecosim {
namespace {

// The cars' vehicle files are used when their energy is counted (not in training) or when their
// speeds are limited to what their powertrain can deliver (also in training: the traffic moves).
bool cars_need_vehicles(const ExperimentConfig& c, bool ego_learns) {
  return (c.fleet_energy && !ego_learns) || c.kinematics.powertrain_limit == PowertrainLimit::All;
}

void apply_overrides(const ConfigOverrides& o, ExperimentConfig& c) {
  if (o.episodes) c.episodes = *o.episodes;
  if (o.seed) c.seed = *o.seed;
  if (o.out) c.out = *o.out;
  if (o.cars) std::tie(c.cars_min, c.cars_max) = *o.cars;
  if (o.episode_steps) c.episode_steps = *o.episode_steps;
  if (o.record) c.record_steps = *o.record;
  if (o.ego_addon) c.ego_addon = *o.ego_addon;
  if (o.mix) c.mix = *o.mix;
  if (o.level_policies) c.level_policy = *o.level_policies;
  if (o.soc_start_pct) std::tie(c.soc_start_min_pct, c.soc_start_max_pct) = *o.soc_start_pct;
  if (o.ego_policy) {
    // A policy file on the command line is relative to the working directory.
    c.ego_policy =
        is_builtin_policy(*o.ego_policy) ? *o.ego_policy : canonical_path(*o.ego_policy).string();
  }
}

// The inputs whose contents the results depend on, the configuration file first. The vehicle comes
// before the scenario in trainings and after it in runs, as before the plan layer existed, so that
// the identities of existing runs and checkpoints stay the same.
std::vector<InputFile> plan_inputs(const PlanRequest& r, const ExperimentConfig& c,
                                   const VehicleFile& vehicle, InputCache& cache) {
  std::vector<InputFile> files{{r.config_role, c.file, cache.text(c.file)}};
  const std::vector<InputFile>& scenario = cache.scenario(c.sumocfg);
  const std::vector<InputFile>& first = r.ego_learns ? vehicle.files : scenario;
  const std::vector<InputFile>& second = r.ego_learns ? scenario : vehicle.files;
  files.insert(files.end(), first.begin(), first.end());
  files.insert(files.end(), second.begin(), second.end());
  if (!r.ego_learns && !is_builtin_policy(c.ego_policy)) {
    files.push_back(cache.policy_input("policy:ego", c.ego_policy));
  }
  for (int k = 0; k < 3; ++k) {
    const std::string& spec = c.level_policy[static_cast<std::size_t>(k)];
    if (!is_builtin_policy(spec)) {
      files.push_back(cache.policy_input("policy:level" + std::to_string(k), spec));
    }
  }
  // A level's own vehicle (the ego's is an input already), while something uses it.
  for (int k = 0; k < 3; ++k) {
    const std::filesystem::path& v = c.fleet_vehicle[static_cast<std::size_t>(k)];
    if (!cars_need_vehicles(c, r.ego_learns) || v.empty()) continue;
    for (const InputFile& f : cache.vehicle(v).files) {
      files.push_back({"fleet.level" + std::to_string(k) + ":" + f.role, f.path, f.content});
    }
  }
  return files;
}

}  // namespace

TrafficRequest traffic_request(const ExperimentConfig& c) {
  TrafficRequest r;
  r.sumocfg = c.sumocfg;
  r.seed = c.seed;
  r.route_length_m = c.episode_steps * c.kinematics.speed_max_mps;
  r.lane_change_steps = lane_change_steps(c.kinematics);
  return r;
}

Plan make_plan(PlanRequest r) {
  Plan p;
  ExperimentConfig& c = p.config;
  c = std::move(r.config);
  apply_overrides(r.overrides, c);
  if (c.out.empty()) {
    throw InputError(c.file.string() +
                     ": record.out: expected a results database (or --out FILE), found none");
  }
  validate_experiment_config(c);
  const auto yaml = r.resolved_yaml ? r.resolved_yaml : resolved_config_yaml;
  InputCache own;
  InputCache& cache = r.inputs ? *r.inputs : own;

  const VehicleFile& vehicle = cache.vehicle(c.vehicle);
  p.vehicle = vehicle.params;
  // A training stores no episode, so nothing would keep the cars' energy: not counted there.
  p.fleet_energy = c.fleet_energy && !r.ego_learns;
  if (cars_need_vehicles(c, r.ego_learns)) {
    auto& level = p.level_vehicle.emplace();
    for (std::size_t k = 0; k < 3; ++k) {
      if (c.fleet_vehicle[k].empty()) {
        level[k] = vehicle.params;
        continue;
      }
      try {
        level[k] = cache.vehicle(c.fleet_vehicle[k]).params;
      } catch (const InputError& e) {  // which key named the file
        throw InputError(c.file.string() + ": fleet.vehicles.level" + std::to_string(k) + ": " +
                         e.what());
      }
    }
  }
  const std::string where = c.file.string() + ": ";
  if (r.ego_learns && c.ego_addon != EgoAddon::None) {
    // The add-on is evaluated around trained policies; a learner told what it did not choose
    // would learn the add-on's lane changes.
    throw InputError(where +
                     "ego.addon: expected none in a training (the safety add-on wraps the "
                     "ego of run and eval), found return_to_lane");
  }
  if (r.ego_learns) {
    p.ego = EgoKind::Learner;
  } else if (c.ego_policy == "fsm") {
    p.ego = EgoKind::Fsm;
  } else {
    p.ego_policy = cache.policy(c.ego_policy, 0, where + "ego.policy");
  }
  for (int k = 0; k < 3; ++k) {
    p.level_policy[static_cast<std::size_t>(k)] =
        cache.policy(c.level_policy[static_cast<std::size_t>(k)], kLevelKObservations,
                     where + "traffic.policies.level" + std::to_string(k));
  }

  RunRecord& run = p.run;
  run.kind = r.kind;
  run.command_line = r.command_line;
  run.config_text = yaml(c);
  run.files = plan_inputs(r, c, vehicle, cache);
  ExperimentConfig identity = c;
  identity.episodes = 0;
  identity.out.clear();
  run.run_key = yaml(identity) + input_fingerprints(run.files, {r.config_role});
  p.vehicle_streams = r.vehicle_streams;
  if (r.vehicle_streams) *run.run_key += "random streams: one per vehicle\n";
  run.sumo_version = r.sumo_version;
  run.seed = static_cast<std::int64_t>(c.seed);
  run.started_at = utc_now_iso8601();
  return p;
}

}  // namespace ecosim
