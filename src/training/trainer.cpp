#include "training/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "episode/episode_loop.hpp"
#include "jobs/job.hpp"
#include "plan/run_record.hpp"
#include "policy/policy_file.hpp"
#include "results/episode_results.hpp"
#include "results/training_blocks.hpp"
#include "training/checkpoint.hpp"
#include "training/learning_ego.hpp"
#include "util/binary_io.hpp"
#include "util/distinct_files.hpp"
#include "util/errors.hpp"
#include "util/utc_time.hpp"
#include "util/version.hpp"

namespace ecosim {
namespace {

// Entropy of pi(o, .) in nats, with every pending policy step applied.
double entropy_at(const JaakkolaLearner& l, std::uint32_t o) {
  double h = 0;
  for (float p : l.policy(o)) {
    if (p > 0) h -= p * std::log(static_cast<double>(p));
  }
  return h;
}

struct PolicyShape {
  double mean_entropy = 0;      // over the observations seen
  double visit_entropy = 0;     // weighted by visits: what the ego meets
  double kept_visit_share = 0;  // of all visits, those to observations kept in the policy file
};

// Summed in observation order, so that a resumed run writes the same numbers.
PolicyShape policy_shape(const JaakkolaLearner& l, int min_visits) {
  PolicyShape s;
  if (l.table().empty()) return s;
  std::vector<std::uint32_t> keys;
  keys.reserve(l.table().size());
  for (const auto& [o, e] : l.table()) keys.push_back(o);
  std::sort(keys.begin(), keys.end());
  double sum = 0, weighted = 0, visits = 0, kept = 0;
  for (std::uint32_t o : keys) {
    const auto k = static_cast<double>(l.table().at(o).k);
    const double h = entropy_at(l, o);
    sum += h;
    weighted += k * h;
    visits += k;
    if (k >= min_visits) kept += k;
  }
  s.mean_entropy = sum / static_cast<double>(keys.size());
  if (visits > 0) {
    s.visit_entropy = weighted / visits;
    s.kept_visit_share = kept / visits;
  }
  return s;
}

// After every episode: the learning-curve block, the checkpoint, the progress.
class TrainingMonitor final : public EpisodeSink {
 public:
  TrainingMonitor(SqliteDb& db, std::int64_t run_id, const TrainingConfig& c, const Plan& plan,
                  LearningEgo& ego, const TrainingOptions& opt, int first_episode)
      : db_(db), run_id_(run_id), c_(c), plan_(plan), ego_(ego), opt_(opt), next_(first_episode) {}
  void on_episode(const EpisodeResult& r) override;
  int episodes_run() const { return run_; }
  // Raised at the end of a block once an interrupt was asked for; the checkpoint is written.
  const std::atomic<bool>* stopped() const { return &stopped_; }
  int finished() const { return next_; }

 private:
  struct Block {
    std::uint64_t steps = 0;
    double reward = 0;
    int episodes = 0, collisions = 0, lane_changes = 0;
    double speed = 0;
  };
  void write_block(int finished);

  SqliteDb& db_;
  std::int64_t run_id_;
  const TrainingConfig& c_;
  const Plan& plan_;
  LearningEgo& ego_;
  const TrainingOptions& opt_;
  int next_;     // the episode index this call is at
  int run_ = 0;  // episodes run in this call
  Block block_;
  std::atomic<bool> stopped_{false};
};

void TrainingMonitor::write_block(int finished) {
  const JaakkolaLearner& l = ego_.learner();
  const double n = std::max(1, block_.episodes);
  TrainingBlockRow row;
  row.block = (finished - 1) / c_.block_episodes;
  row.episodes_end = finished;
  row.steps_total = static_cast<std::int64_t>(l.steps());
  row.block_steps = static_cast<std::int64_t>(block_.steps);
  row.mean_reward = block_.steps > 0 ? block_.reward / static_cast<double>(block_.steps) : 0.0;
  row.average_reward = l.average_reward();
  row.collision_rate = block_.collisions / n;
  row.mean_lane_changes = block_.lane_changes / n;
  row.mean_speed_mps = block_.speed / n;
  const PolicyShape shape = policy_shape(l, c_.min_visits);
  row.entropy = shape.mean_entropy;
  row.visit_entropy = shape.visit_entropy;
  row.kept_visit_share = shape.kept_visit_share;
  row.states_visited = static_cast<std::int64_t>(l.table().size());
  write_training_block(db_, run_id_, row);
  block_ = {};
}

void TrainingMonitor::on_episode(const EpisodeResult& r) {
  block_.steps += static_cast<std::uint64_t>(r.steps);
  block_.reward += r.reward_sum.total;
  ++block_.episodes;
  block_.collisions += r.ego_collision_step ? 1 : 0;
  block_.lane_changes += r.ego_lane_changes;
  block_.speed += r.mean_speed_mps;
  const int finished = ++next_;
  const int total = plan_.config.episodes;
  if (finished % c_.block_episodes == 0 || finished == total) write_block(finished);
  const bool block_end = finished % c_.block_episodes == 0;
  const bool stop = block_end && finished < total && opt_.interrupt && opt_.interrupt->load();
  if (finished % c_.checkpoint_episodes == 0 || stop) {
    write_checkpoint(c_.checkpoint, *plan_.run.run_key, static_cast<std::uint64_t>(finished),
                     ego_.learner());
  }
  if (stop) stopped_ = true;
  ++run_;
  if (opt_.progress) opt_.progress(finished, total);
}

PolicyFileContents policy_contents(const TrainingConfig& c, const Plan& plan,
                                   const JaakkolaLearner& l) {
  PolicyFileContents out;
  auto& h = out.header;
  h.observations = static_cast<std::uint32_t>(c.observations);
  h.min_visits = static_cast<std::uint32_t>(c.min_visits);
  h.seed = plan.config.seed;
  h.episodes = static_cast<std::uint64_t>(plan.config.episodes);
  h.name = c.name;
  h.ecosim_revision = std::string(git_revision());
  h.training_config = plan.run.config_text;
  for (const auto& [o, e] : l.table()) {
    if (e.k >= static_cast<std::uint64_t>(c.min_visits)) {
      out.states.push_back({o, e.k, l.policy(o)});
    }
  }
  std::sort(out.states.begin(), out.states.end(),
            [](const PolicyFileState& a, const PolicyFileState& b) {
              return a.observation < b.observation;
            });
  return out;
}

// Episodes done according to the checkpoint (0 without one), checked against the plan.
std::uint64_t resume_point(const TrainingConfig& c, const Plan& plan, bool restart,
                           JaakkolaLearner& learner) {
  std::uint64_t done = 0;
  if (!restart) {
    if (const auto e = read_checkpoint(c.checkpoint, *plan.run.run_key, learner)) done = *e;
  }
  const auto episodes = static_cast<std::uint64_t>(plan.config.episodes);
  if (done > episodes) {
    throw InputError(c.checkpoint.string() + ": the checkpoint holds " + std::to_string(done) +
                     " episodes, more than the " + std::to_string(episodes) +
                     " asked for; pass --restart to train from scratch");
  }
  if (done < episodes && done % static_cast<std::uint64_t>(c.block_episodes) != 0) {
    // The learning-curve block in progress at the checkpoint cannot be completed exactly.
    throw InputError(
        c.checkpoint.string() + ": the checkpoint ends at episode " + std::to_string(done) +
        ", inside a learning-curve block of " + std::to_string(c.block_episodes) +
        "; extend trainings only from a multiple of training.block_episodes, or --restart");
  }
  return done;
}

}  // namespace

Plan make_training_plan(const TrainingConfig& c, const ConfigOverrides& overrides,
                        const std::string& command_line, std::optional<std::string> sumo_version) {
  PlanRequest r;
  r.sumo_version = std::move(sumo_version);
  r.kind = RunKind::Train;
  r.config = c.experiment;
  r.config_role = "training";
  r.overrides = overrides;
  r.ego_learns = true;
  r.resolved_yaml = [c](const ExperimentConfig& x) {
    TrainingConfig t = c;
    t.experiment = x;
    return resolved_training_yaml(t);
  };
  r.command_line = command_line;
  return make_plan(std::move(r));
}

TrainingSummary train(const Plan& plan, const TrainingConfig& c, const TrainingOptions& opt) {
  // No output over an input or another output, before the checkpoint is even read (issue 19 A).
  check_outputs_distinct({{"record.out", plan.config.out},
                          {"training.policy", c.policy_out},
                          {"training.checkpoint", c.checkpoint}},
                         named_inputs(plan.run.files));
  LearningEgo ego(c.learner, c.observations);
  JaakkolaLearner& learner = ego.learner_for_checkpoint();
  const std::uint64_t done = resume_point(c, plan, opt.restart, learner);
  const int episodes = plan.config.episodes;

  // Outputs and SUMO first: an unwritable policy or checkpoint path, or a scenario SUMO cannot
  // use, fails before the run row is written and before any episode. The simulator started here
  // is the one the job's single worker runs on.
  check_can_write(c.policy_out, "policy file");
  check_can_write(c.checkpoint, "checkpoint");
  std::unique_ptr<Traffic> traffic = done < static_cast<std::uint64_t>(episodes)
                                         ? opt.make_traffic(traffic_request(plan))
                                         : nullptr;
  // The training as the one job (jobs/job.hpp): one group, its episodes counted from the
  // checkpoint's, not stored; one training per run, since a second would race for the checkpoint
  // and the policy file.
  JobRequest request;
  request.out = plan.config.out;
  request.runs = {plan.run};
  request.episodes = episodes;
  request.counted_from = static_cast<int>(done);
  std::unique_ptr<TrainingMonitor> monitor;  // made once the job knows the run
  Job job(request, [&](const TrafficFactory&) {
    EpisodeWork w;
    w.make_traffic = [&traffic] { return std::move(traffic); };
    // Stops where the monitor says (at a block end after an interrupt), not between any episodes.
    w.run = [&](Traffic& t, int group, const std::vector<int>& todo, GroupSinks& sinks,
                const std::atomic<bool>*) {
      SinkList list({&ego, monitor.get(), &sinks.of_group(group, plan)});  // the learner first
      run_episodes(t, plan, ego, todo, list, monitor->stopped());
    };
    return w;
  });
  const std::int64_t run_id = job.run_ids().front();
  monitor = std::make_unique<TrainingMonitor>(job.db(), run_id, c, plan, ego, opt,
                                              static_cast<int>(done));
  TrainingSummary sum;
  sum.run_id = run_id;
  sum.resumed = done > 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t steps_before = learner.steps();
  if (!job.todo().empty()) {
    job.execute(1, opt.make_traffic, nullptr, nullptr);
    sum.episodes_this_call = monitor->episodes_run();
    if (monitor->stopped()->load()) {
      sum.interrupted = true;
      sum.checkpoint_episodes = monitor->finished();
      sum.episodes = episodes;
      return sum;
    }
    write_checkpoint(c.checkpoint, *plan.run.run_key, static_cast<std::uint64_t>(episodes),
                     learner);
  }
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const PolicyFileContents policy = policy_contents(c, plan, learner);
  write_policy_file(c.policy_out, policy);
  job.finish();

  sum.episodes = episodes;
  sum.steps = learner.steps();
  sum.steps_this_call = learner.steps() - steps_before;
  sum.states_visited = learner.table().size();
  sum.states_kept = policy.states.size();
  sum.average_reward = learner.average_reward();
  return sum;
}

}  // namespace ecosim
