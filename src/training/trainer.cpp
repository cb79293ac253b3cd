#include "training/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "config/vehicle_file.hpp"
#include "experiment/episode_runner.hpp"
#include "experiment/policy_factory.hpp"
#include "policy/policy_file.hpp"
#include "results/episode_results.hpp"
#include "results/results_schema.hpp"
#include "rl/learner_policy.hpp"
#include "sumo/scenario_files.hpp"
#include "sumo/sumo_traffic.hpp"
#include "training/checkpoint.hpp"
#include "util/errors.hpp"
#include "util/text_file.hpp"
#include "util/utc_time.hpp"
#include "util/version.hpp"

namespace ecosim {
namespace {

class LearnFromEgo final : public EgoStepListener {
 public:
  explicit LearnFromEgo(JaakkolaLearner& l) : l_(l) {}
  void on_ego_step(std::uint32_t o, Action a, const RewardComponents& r) override {
    l_.update(o, a, r.total);
  }

 private:
  JaakkolaLearner& l_;
};

struct BlockStats {
  std::uint64_t steps = 0;
  double reward = 0;
  int episodes = 0, collisions = 0, lane_changes = 0;
  double speed = 0;
};

// Summed in observation order, so that a resumed run writes the same numbers.
double mean_entropy(const JaakkolaLearner& l) {
  if (l.table().empty()) return 0;
  std::vector<std::uint32_t> keys;
  keys.reserve(l.table().size());
  for (const auto& [o, e] : l.table()) keys.push_back(o);
  std::sort(keys.begin(), keys.end());
  double sum = 0;
  for (std::uint32_t o : keys) {
    for (float p : l.table().at(o).pi) {
      if (p > 0) sum -= p * std::log(static_cast<double>(p));
    }
  }
  return sum / static_cast<double>(keys.size());
}

void write_block(SqliteDb& db, std::int64_t run_id, int block, int episodes_end,
                 const JaakkolaLearner& l, const BlockStats& b) {
  SqliteStatement s(
      db,
      "INSERT OR REPLACE INTO training_blocks VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, "
      "?9, ?10, ?11, ?12)");
  auto w = s.binder();
  const double n = std::max(1, b.episodes);
  w << run_id << block << episodes_end << static_cast<std::int64_t>(l.steps())
    << static_cast<std::int64_t>(b.steps)
    << (b.steps > 0 ? b.reward / static_cast<double>(b.steps) : 0.0) << l.average_reward()
    << b.collisions / n << b.lane_changes / n << b.speed / n << mean_entropy(l)
    << static_cast<std::int64_t>(l.table().size());
  s.run();
}

PolicyFileContents policy_contents(const TrainingConfig& c, const JaakkolaLearner& l,
                                   const std::string& config_text) {
  PolicyFileContents out;
  auto& h = out.header;
  h.observations = static_cast<std::uint32_t>(c.observations);
  h.min_visits = static_cast<std::uint32_t>(c.min_visits);
  h.seed = c.experiment.seed;
  h.episodes = static_cast<std::uint64_t>(c.experiment.episodes);
  h.name = c.name;
  h.ecosim_revision = std::string(git_revision());
  h.training_config = config_text;
  for (const auto& [o, e] : l.table()) {
    if (e.k >= static_cast<std::uint64_t>(c.min_visits)) out.states.push_back({o, e.k, e.pi});
  }
  std::sort(out.states.begin(), out.states.end(),
            [](const PolicyFileState& a, const PolicyFileState& b) {
              return a.observation < b.observation;
            });
  return out;
}

}  // namespace

TrainingSummary train(const TrainingConfig& c, const TrainingOptions& opt) {
  const ExperimentConfig& x = c.experiment;
  const std::string config_text = resolved_training_yaml(c);
  TrainingConfig id_config = c;  // the identity: more episodes, or another out, continue it
  id_config.experiment.episodes = 0;
  id_config.experiment.out.clear();
  const VehicleFile vehicle = load_vehicle_file(x.vehicle);
  // Inputs whose contents the result depends on: vehicle, scenario, the traffic's policy files.
  std::vector<InputFile> inputs = vehicle.files;
  int n_scenario = 0;
  for (const auto& f : scenario_files(x.sumocfg)) {
    inputs.push_back({"scenario:" + std::to_string(n_scenario++), f, read_text_file(f)});
  }
  for (int k = 0; k < 3; ++k) {
    const std::string& spec = x.level_policy[static_cast<std::size_t>(k)];
    if (!is_builtin_policy(spec))
      inputs.push_back(policy_input("policy:level" + std::to_string(k), spec));
  }
  const std::string identity = resolved_training_yaml(id_config) + input_fingerprints(inputs);

  JaakkolaLearner learner(c.learner);
  std::uint64_t done = 0;
  if (!opt.restart) {
    if (const auto e = read_checkpoint(c.checkpoint, identity, learner)) done = *e;
  }
  if (done > static_cast<std::uint64_t>(x.episodes)) {
    throw InputError(c.checkpoint.string() + ": the checkpoint holds " + std::to_string(done) +
                     " episodes, more than the " + std::to_string(x.episodes) +
                     " asked for; pass --restart to train from scratch");
  }
  if (done < static_cast<std::uint64_t>(x.episodes) &&
      done % static_cast<std::uint64_t>(c.block_episodes) != 0) {
    // The learning-curve block in progress at the checkpoint cannot be completed exactly.
    throw InputError(
        c.checkpoint.string() + ": the checkpoint ends at episode " + std::to_string(done) +
        ", inside a learning-curve block of " + std::to_string(c.block_episodes) +
        "; extend trainings only from a multiple of training.block_episodes, or --restart");
  }

  EpisodePolicies policies;
  policies.ego = std::make_shared<LearnerPolicy>(learner, "jaakkola:" + c.name, c.observations);
  for (int k = 0; k < 3; ++k) {
    policies.level[static_cast<std::size_t>(k)] =
        make_policy(x.level_policy[static_cast<std::size_t>(k)], kLevelKObservations,
                    x.file.string() + ": traffic.policies.level" + std::to_string(k));
  }

  RunRecord run;
  run.kind = "train";
  run.command_line = opt.command_line;
  run.config_text = config_text;
  run.run_key = identity;
  run.sumo_version = SumoTraffic::version();
  run.seed = static_cast<std::int64_t>(x.seed);
  run.started_at = utc_now_iso8601();
  run.files.push_back({"training", x.file, read_text_file(x.file)});
  for (const auto& f : inputs) run.files.push_back(f);
  SqliteDb db = SqliteDb::open_for_writing(x.out);
  const RunHandle h = open_run(db, run);

  TrainingSummary sum;
  sum.run_id = h.run_id;
  sum.resumed = done > 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t steps_before = learner.steps();
  if (done < static_cast<std::uint64_t>(x.episodes)) {
    SumoTraffic traffic({x.sumocfg, x.seed});
    EpisodeRunner runner(traffic, x, vehicle.params, policies);
    LearnFromEgo listen(learner);
    BlockStats block;
    for (auto k = static_cast<int>(done); k < x.episodes; ++k) {
      Rng rng = Rng::for_stream(x.seed, static_cast<std::uint64_t>(k));
      const EpisodeSpec spec = draw_episode(x, traffic.road(), traffic.vehicle_length_m(), k, rng);
      learner.begin_episode();
      const EpisodeResult r = runner.run(spec, rng, false, &listen);
      block.steps += static_cast<std::uint64_t>(r.steps);
      block.reward += r.reward_sum.total;
      ++block.episodes;
      block.collisions += r.ego_collision_step ? 1 : 0;
      block.lane_changes += r.ego_lane_changes;
      block.speed += r.mean_speed_mps;
      const int finished = k + 1;
      if (finished % c.block_episodes == 0 || finished == x.episodes) {
        write_block(db, h.run_id, (finished - 1) / c.block_episodes, finished, learner, block);
        block = {};
      }
      if (finished % c.checkpoint_episodes == 0) {
        write_checkpoint(c.checkpoint, identity, static_cast<std::uint64_t>(finished), learner);
      }
      ++sum.episodes_this_call;
      if (opt.progress) opt.progress(finished, x.episodes);
    }
    write_checkpoint(c.checkpoint, identity, static_cast<std::uint64_t>(x.episodes), learner);
  }
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const PolicyFileContents policy = policy_contents(c, learner, config_text);
  write_policy_file(c.policy_out, policy);
  finish_run(db, h.run_id, utc_now_iso8601());

  sum.episodes = x.episodes;
  sum.steps = learner.steps();
  sum.steps_this_call = learner.steps() - steps_before;
  sum.states_visited = learner.table().size();
  sum.states_kept = policy.states.size();
  sum.average_reward = learner.average_reward();
  return sum;
}

}  // namespace ecosim
