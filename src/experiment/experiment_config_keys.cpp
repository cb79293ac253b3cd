#include "experiment/experiment_config_keys.hpp"

#include <limits>

#include "experiment/policy_factory.hpp"
#include "util/number_text.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

using Table = KeyTable<ExperimentConfig>;

constexpr double kBig = 1e9;

template <class F>
void policy(Table& t, std::string name, F field, std::string type, std::string doc) {
  t.custom(
      std::move(name), std::move(type), std::move(doc),
      [=](const YamlReader& s, std::string_view leaf, ExperimentConfig& c) {
        field(c) = read_policy_spec(s, leaf, field(c));
      },
      [=](YAML::Emitter& e, const ExperimentConfig& c) { e << field(c); });
}

void add_run_keys(Table& t) {
  t.path("scenario", ECOSIM_FIELD(sumocfg), "the .sumocfg; the command line's SCENARIO wins");
  t.whole("seed", 0, kMaxSeed, ECOSIM_FIELD(seed),
          "run seed; episode k draws from Rng::for_stream(seed, k)");
  t.whole("episodes", 1, kMaxCount, ECOSIM_FIELD(episodes), "episodes 0 .. episodes-1");
  t.whole("episode_steps", 1, kMaxEpisodeSteps, ECOSIM_FIELD(episode_steps),
          "1-s decisions per episode (fewer after an ego collision)");
}

void add_traffic_keys(Table& t) {
  t.range("traffic.cars", 0, 200, ECOSIM_FIELD(cars_min), ECOSIM_FIELD(cars_max),
          "surrounding cars n_c, uniform per episode in [lo, hi]", "cars");
  t.shares("traffic.mix", {"level0", "level1", "level2"}, ECOSIM_FIELD(mix),
           "probability of each driver level per car");
  const std::string type = "a policy: level0, random, constant:<action> or a policy file";
  policy(t, "traffic.policies.level0", ECOSIM_FIELD(level_policy[0]), type,
         "the policy of level-0 drivers");
  policy(t, "traffic.policies.level1", ECOSIM_FIELD(level_policy[1]), type,
         "the policy of level-1 drivers");
  policy(t, "traffic.policies.level2", ECOSIM_FIELD(level_policy[2]), type,
         "the policy of level-2 drivers");
}

void add_ego_keys(Table& t) {
  policy(t, "ego.policy", ECOSIM_FIELD(ego_policy),
         "a policy: level0, random, constant:<action>, fsm or a policy file", "the ego's policy");
  t.range("ego.soc_start_pct", 0, 100, ECOSIM_FIELD(soc_start_min_pct),
          ECOSIM_FIELD(soc_start_max_pct), "the ego's SOC at the start, uniform");
  t.path("ego.vehicle", ECOSIM_FIELD(vehicle), "vehicle file of the ego's powertrain");
  // Left out of the resolved configuration while off, so that runs without it keep their identity.
  const auto on = [](const ExperimentConfig& c) { return c.ego_addon != EgoAddon::None; };
  t.choice<EgoAddon>("ego.addon",
                     {{"none", EgoAddon::None}, {"return_to_lane", EgoAddon::ReturnToLane}},
                     ECOSIM_FIELD(ego_addon),
                     "the safety add-on around the ego's driver: none or return_to_lane (it gives "
                     "up a lane change when a problem scenario starts)")
      .written = on;
  t.number("addon.same_position_m", 0, 1000, ECOSIM_FIELD(addon_same_position_m),
           "return_to_lane: the other outer lane's car counts within this of the ego, front "
           "bumper to front bumper")
      .written = on;
  t.number("addon.front_range_m", 0, kBig, ECOSIM_FIELD(addon_front_range_m),
           "return_to_lane: the car in front counts within this bumper gap (default: "
           "observation.horizon_m)")
      .written = on;
}

void add_initial_state_keys(Table& t) {
  t.number("initial_state.min_gap_m", 0, 1000, ECOSIM_FIELD(initial_min_gap_m),
           "least same-lane bumper gap at the start");
  t.range("initial_state.speed_mps", 0, 100, ECOSIM_FIELD(initial_speed_min_mps),
          ECOSIM_FIELD(initial_speed_max_mps), "initial speeds, uniform");
}

void add_kinematics_keys(Table& t) {
  t.number("kinematics.speed_min_mps", 0, 100, ECOSIM_FIELD(kinematics.speed_min_mps),
           "least commanded speed");
  t.number("kinematics.speed_max_mps", 0, 100, ECOSIM_FIELD(kinematics.speed_max_mps),
           "greatest commanded speed");
  t.number("kinematics.accel_mps2", 0, 20, ECOSIM_FIELD(kinematics.accel_mps2),
           "accelerate / decelerate");
  t.number("kinematics.hard_accel_mps2", 0, 20, ECOSIM_FIELD(kinematics.hard_accel_mps2),
           "hard accelerate / hard decelerate");
  t.number("kinematics.lane_change_s", 1, 2, ECOSIM_FIELD(kinematics.lane_change_s),
           "duration of a lane change: 2 [FSM17] or 1 (within the step)");
  // Left out of the resolved configuration when none, so that runs of the world before the limit
  // keep their identity.
  t.choice<PowertrainLimit>(
       "kinematics.powertrain_limit",
       {{"all", PowertrainLimit::All},
        {"ego", PowertrainLimit::Ego},
        {"none", PowertrainLimit::None}},
       ECOSIM_FIELD(kinematics.powertrain_limit),
       "whose commanded speed is limited to what its vehicle's motor and brakes can deliver over "
       "the step: all (every vehicle, on its level's vehicle file), ego, or none (the paper's "
       "backward model: a car follows any command)")
      .written = [](const ExperimentConfig& c) {
    return c.kinematics.powertrain_limit != PowertrainLimit::None;
  };
}

void add_observation_keys(Table& t) {
  t.number("observation.close_m", 0, kBig, ECOSIM_FIELD(observation.close_m),
           "gaps below this are close");
  t.number("observation.nominal_m", 0, kBig, ECOSIM_FIELD(observation.nominal_m),
           "gaps below this (and not close) are nominal, above far");
  t.number("observation.rate_mps", 0, kBig, ECOSIM_FIELD(observation.rate_mps),
           "range rates within +-this are stable");
  t.number("observation.horizon_m", 0, kBig, ECOSIM_FIELD(observation.horizon_m),
           "no vehicle within this gap: far, stable");
  t.number("observation.av_speed_low_mps", 0, 100, ECOSIM_FIELD(observation.av_speed_low_mps),
           "AV speeds up to this are low");
  t.number("observation.av_speed_medium_mps", 0, 100, ECOSIM_FIELD(observation.av_speed_medium_mps),
           "AV speeds up to this are medium");
  t.number("observation.av_soc_low_pct", 0, 100, ECOSIM_FIELD(observation.av_soc_low_pct),
           "AV SOCs below this are low");
  t.number("observation.av_soc_medium_pct", 0, 100, ECOSIM_FIELD(observation.av_soc_medium_pct),
           "AV SOCs below this are medium");
}

void add_reward_keys(Table& t) {
  t.number("reward.w1", 0, kBig, ECOSIM_FIELD(reward.w1), "weight of c (collision)");
  t.number("reward.w2", 0, kBig, ECOSIM_FIELD(reward.w2), "weight of v (speed)");
  t.number("reward.w3", 0, kBig, ECOSIM_FIELD(reward.w3), "weight of h (headway)");
  t.number("reward.w4", 0, kBig, ECOSIM_FIELD(reward.w4), "weight of u (effort)");
  t.number("reward.w5", 0, kBig, ECOSIM_FIELD(reward.w5), "weight of e (energy)");
  t.number("reward.nominal_speed_mps", 0, 100, ECOSIM_FIELD(reward.nominal_speed_mps),
           "v_n in v = (V - v_n) / a_n");
  t.number("reward.nominal_accel_mps2", 1e-6, 100, ECOSIM_FIELD(reward.nominal_accel_mps2), "a_n");
  t.number("reward.energy_floor_j", 0, kBig, ECOSIM_FIELD(reward.energy_floor_j),
           "e = 0 while abs(E_batt) is below this");
  t.number("reward.energy_rate_clip", 0, kBig, ECOSIM_FIELD(reward.energy_rate_clip),
           "e is clipped to +-this");
}

void add_record_keys(Table& t) {
  t.choice<RecordSteps>("record.steps", {{"all", RecordSteps::All}, {"none", RecordSteps::None}},
                        ECOSIM_FIELD(record_steps),
                        "all: per-step rows of every episode; none: episode rows only");
  t.path("record.out", ECOSIM_FIELD(out), "the SQLite results database");
}

// Written into the resolved configuration only where they differ from the defaults, so that runs
// made before the fleet's energy was counted keep their identity.
void add_fleet_keys(Table& t) {
  t.choice<bool>("fleet.energy", {{"on", true}, {"off", false}}, ECOSIM_FIELD(fleet_energy),
                 "on: every car's battery energy is counted on a powertrain of its level's "
                 "vehicle (tables fleet_energy, fleet_cars); off: the ego's only")
      .written = [](const ExperimentConfig& c) { return !c.fleet_energy; };
  const std::string doc = " cars' powertrain (default: ego.vehicle)";
  t.path("fleet.vehicles.level0", ECOSIM_FIELD(fleet_vehicle[0]),
         "vehicle file of the level-0" + doc);
  t.path("fleet.vehicles.level1", ECOSIM_FIELD(fleet_vehicle[1]),
         "vehicle file of the level-1" + doc);
  t.path("fleet.vehicles.level2", ECOSIM_FIELD(fleet_vehicle[2]),
         "vehicle file of the level-2" + doc);
  t.number("fleet.soc_start_pct", 0, 100, ECOSIM_FIELD(fleet_soc_pct),
           "every car's SOC at the start")
      .written = [](const ExperimentConfig& c) { return c.fleet_soc_pct != kFleetSocPct; };
}

void add_checks(Table& t) {
  t.check([](const YamlReader& root, ExperimentConfig& c) {
    const auto& m = c.kinematics;
    if (!(m.speed_max_mps > m.speed_min_mps)) {
      root.child_or_empty("kinematics")
          .fail("speed_max_mps", "a value above speed_min_mps", number_text(m.speed_max_mps));
    }
    // SUMO moves a car exactly half a lane per step over 2 s (measured); other durations put
    // it off the lane lines at step ends, which the observation cannot place.
    if (m.lane_change_s != 1 && m.lane_change_s != 2) {
      root.child_or_empty("kinematics")
          .fail("lane_change_s", "1 or 2 (seconds, whole steps of 1 s)",
                number_text(m.lane_change_s));
    }
  });
  t.check([](const YamlReader&, ExperimentConfig& c) {
    if (c.addon_front_range_m < 0) c.addon_front_range_m = c.observation.horizon_m;
  });
  t.check([](const YamlReader& root, ExperimentConfig& c) {
    const auto& p = c.observation;
    if (!(p.nominal_m > p.close_m)) {
      root.child_or_empty("observation")
          .fail("nominal_m", "a value above close_m", number_text(p.nominal_m));
    }
  });
}

Table make_experiment_keys() {
  Table t;
  add_run_keys(t);
  add_traffic_keys(t);
  add_ego_keys(t);
  add_initial_state_keys(t);
  add_kinematics_keys(t);
  add_observation_keys(t);
  add_reward_keys(t);
  add_fleet_keys(t);
  add_record_keys(t);
  add_checks(t);
  return t;
}

}  // namespace

const KeyTable<ExperimentConfig>& experiment_keys() {
  static const Table table = make_experiment_keys();
  return table;
}

std::string read_policy_spec(const YamlReader& y, std::string_view key,
                             const std::string& fallback) {
  if (!y.has(key)) return fallback;
  const std::string s = y.string(key);
  return is_builtin_policy(s) ? s : y.file_path(key).string();
}

}  // namespace ecosim
