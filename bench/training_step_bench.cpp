// Training steps/s against co-simulation steps/s, in one run and one SUMO (target: training cost
// per step / co-simulation cost per step <= 1.3). policies/level1.train.yaml's experiment
// configuration (highway3, 21-30 cars, all level-0, so no trained policy file is needed); the
// episodes are drawn once with draw_episode (Rng::for_stream(seed, k), k = 0 .. N-1, as training
// draws them) and every arm runs the same N episodes through EpisodeLoop::run (record_steps
// none):
//   (a) co-simulation: the ego a PolicyDriver of a UniformRandomPolicy (stochastic, as early in
//       training), no learning;
//   (b) lookup: the ego is a LearningEgo whose learner is not updated (the warm-up learner,
//       below; the ego is not among the sinks): the policy lookup in the table, no learning;
//   (c) training: the ego is a LearningEgo that is also the first sink, so it updates at every
//       step and resets its traces at every episode start, the learner persisting across the N
//       episodes (the trainer's loop, trainer.cpp, without its per-block SQLite rows and
//       checkpoints). Each
//       repetition starts from a copy of the warm-up learner.
// Warm-up (untimed): a training pass over episodes N .. 2N-1, which also gives the learner of (b)
// and the starting learner of (c). Arms alternate (a, b, c, a, ...), each is repeated, the
// median repetition is reported. Cost per step = arm time (episode resets included) / decision
// steps actually run: episodes end early on an ego collision, differently in each arm. As the
// episodes are short (about 20-30 steps) the reset (remove + add all vehicles + one insertion
// step, about 0.6 ms) is a large part of a step's cost and the arms' episode lengths differ, so
// the reset time is also measured (SUMO wrapped in a Traffic that times reset()) and the cost per
// step without it is reported beside the ratio.
// Run (from the repository top): build/release/bench/training_step_bench
//   options: --episodes N (default 1000), --reps N (default 5),
//            --config FILE (default policies/level1.train.yaml)
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "episode/episode_loop.hpp"
#include "experiment/episode_setup.hpp"
#include "rl/jaakkola_learner.hpp"
#include "sumo/sumo_traffic.hpp"
#include "training/learning_ego.hpp"
#include "training/trainer.hpp"

namespace {
using ecosim::bench::seconds_since;

using ecosim::bench::Clock;

constexpr double kTargetRatio = 1.3;

struct Options {
  std::filesystem::path config = "policies/level1.train.yaml";
  int episodes = 1000;  // early-training episodes are short (an ego collision after ~20 steps)
  int reps = 5;
};

struct Episode {
  ecosim::EpisodeSpec spec;
  ecosim::Rng rng;  // the stream that drew `spec`, continued by EpisodeLoop::run
};

struct Timing {
  double seconds = 0;
  double reset_seconds = 0;  // the part of `seconds` spent in Traffic::reset
  long long steps = 0;
  int ego_collisions = 0;
  long long ego_lane_changes = 0;
  double live_sum = 0;  // (c): live traces after each update, summed
  double us_per_step() const { return 1e6 * seconds / static_cast<double>(steps); }
  double us_per_step_without_reset() const {
    return 1e6 * (seconds - reset_seconds) / static_cast<double>(steps);
  }
};

// Forwards to SUMO and times reset() (two clock reads per episode).
class ResetTimer final : public ecosim::Traffic {
 public:
  explicit ResetTimer(ecosim::Traffic& t) : t_(t) {}
  const ecosim::RingRoad& road() const override { return t_.road(); }
  double vehicle_length_m() const override { return t_.vehicle_length_m(); }
  double vehicle_width_m() const override { return t_.vehicle_width_m(); }
  int lane_change_steps() const override { return t_.lane_change_steps(); }
  void reset(const std::vector<ecosim::Placement>& vehicles) override {
    const auto t0 = std::chrono::steady_clock::now();
    t_.reset(vehicles);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  ecosim::VehicleState state(int vehicle) override { return t_.state(vehicle); }
  void read_states(const std::vector<char>& active,
                   std::vector<ecosim::VehicleState>& out) override {
    t_.read_states(active, out);
  }
  ecosim::VehiclePose pose(int vehicle) override { return t_.pose(vehicle); }
  void command(int vehicle, double speed, int lane) override { t_.command(vehicle, speed, lane); }
  void step() override { t_.step(); }
  void remove(int vehicle) override { t_.remove(vehicle); }
  std::vector<std::pair<int, int>> reported_collisions() override {
    return t_.reported_collisions();
  }
  double take_seconds() {
    const double s = seconds_;
    seconds_ = 0;
    return s;
  }

 private:
  ecosim::Traffic& t_;
  double seconds_ = 0;
};

// After the learning ego's update (it comes first in the sink list): a tally of live traces.
class LiveTally final : public ecosim::EpisodeSink {
 public:
  explicit LiveTally(const ecosim::LearningEgo& ego) : ego_(ego) {}
  void on_ego_decision(const ecosim::EgoDecision&) override {
    live_sum_ += static_cast<double>(ego_.learner().live_traces());
  }
  void on_episode(const ecosim::EpisodeResult&) override {}
  double take_live_sum() {
    const double s = live_sum_;
    live_sum_ = 0;
    return s;
  }

 private:
  const ecosim::LearningEgo& ego_;
  double live_sum_ = 0;
};

struct NoSink final : ecosim::EpisodeSink {
  void on_episode(const ecosim::EpisodeResult&) override {}
};

std::vector<Episode> draw(const ecosim::ExperimentConfig& x, const ecosim::Traffic& traffic,
                          int first, int count) {
  std::vector<Episode> out;
  for (int k = first; k < first + count; ++k) {
    ecosim::Rng rng = ecosim::Rng::for_stream(x.seed, static_cast<std::uint64_t>(k));
    ecosim::EpisodeSpec spec =
        ecosim::draw_episode(x, traffic.road(), traffic.vehicle_length_m(), k, rng);
    out.push_back({std::move(spec), rng});
  }
  return out;
}

// One arm over all episodes (a learning ego resets its traces at each episode start itself).
Timing run_arm(ecosim::EpisodeLoop& loop, ResetTimer& timer, const std::vector<Episode>& episodes,
               ecosim::EpisodeSink& sink, LiveTally* tally) {
  std::vector<ecosim::Rng> rngs;  // copied before the clock starts
  rngs.reserve(episodes.size());
  for (const Episode& e : episodes) rngs.push_back(e.rng);
  Timing t;
  timer.take_seconds();
  const Clock::time_point t0 = Clock::now();
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    const ecosim::EpisodeResult r = loop.run(episodes[k].spec, rngs[k], sink);
    t.steps += r.steps;
    t.ego_collisions += r.ego_collision_step ? 1 : 0;
    t.ego_lane_changes += r.ego_lane_changes;
  }
  t.seconds = seconds_since(t0);
  t.reset_seconds = timer.take_seconds();
  if (tally != nullptr) t.live_sum = tally->take_live_sum();
  return t;
}

const Timing& median(std::vector<Timing>& v) {
  std::sort(v.begin(), v.end(),
            [](const Timing& x, const Timing& y) { return x.us_per_step() < y.us_per_step(); });
  return v[v.size() / 2];
}

int run(const Options& o) {
  const ecosim::TrainingConfig c = ecosim::load_training_config(o.config);
  const ecosim::Plan plan =
      ecosim::make_training_plan(c, {}, "training_step_bench", ecosim::SumoTraffic::version());
  const ecosim::ExperimentConfig& x = plan.config;
  ecosim::SumoTraffic sumo({x.sumocfg, x.seed});  // libsumo: one per process, for all arms
  ResetTimer traffic(sumo);

  // The learner of (c), trained (untimed) on episodes N .. 2N-1; (b) drives with a frozen copy
  // (a learning ego that is not among the sinks, so it never updates).
  ecosim::LearningEgo learning(c.learner, c.observations);
  LiveTally tally(learning);
  ecosim::SinkList learn({&learning, &tally});
  NoSink none;
  ecosim::EpisodeLoop run_c(traffic, plan, learning);
  const std::vector<Episode> warm = draw(x, traffic, o.episodes, o.episodes);
  const Clock::time_point w0 = Clock::now();
  const Timing warm_t = run_arm(run_c, traffic, warm, learn, &tally);
  const double warm_s = seconds_since(w0);
  const ecosim::JaakkolaLearner warmed = learning.learner();
  ecosim::LearningEgo frozen(c.learner, c.observations);
  frozen.learner_for_checkpoint() = warmed;

  ecosim::PolicyDriver random(std::make_shared<ecosim::UniformRandomPolicy>(), true);
  ecosim::EpisodeLoop run_a(traffic, plan, random);
  ecosim::EpisodeLoop run_b(traffic, plan, frozen);

  const std::vector<Episode> episodes = draw(x, traffic, 0, o.episodes);
  std::printf("training_step_bench: %s (%s), %s via libsumo\n", x.sumocfg.c_str(), x.file.c_str(),
              ecosim::SumoTraffic::version().c_str());
  std::printf(
      "%d episodes (cars %d-%d, %d observations, w5 = %g) x up to %d steps per arm, %d "
      "repetitions (arms alternate), median repetition shown; record_steps none\n",
      o.episodes, x.cars_min, x.cars_max, c.observations, x.reward.w5, x.episode_steps, o.reps);
  std::printf(
      "warm-up (untimed): training on episodes %d-%d, %lld steps in %.2f s; learner table %zu "
      "observations, t = %llu\n\n",
      o.episodes, 2 * o.episodes - 1, warm_t.steps, warm_s, warmed.table().size(),
      static_cast<unsigned long long>(warmed.steps()));

  std::vector<Timing> times[3];
  for (int r = 0; r < o.reps; ++r) {
    times[0].push_back(run_arm(run_a, traffic, episodes, none, nullptr));
    times[1].push_back(run_arm(run_b, traffic, episodes, none, nullptr));
    learning.learner_for_checkpoint() = warmed;  // untimed: each repetition of (c) starts alike
    times[2].push_back(run_arm(run_c, traffic, episodes, learn, &tally));
  }

  const char* names[3] = {"(a) co-sim, ego uniform random", "(b) co-sim, ego frozen learner",
                          "(c) training (update every step)"};
  std::printf("%-34s %8s %8s %7s %7s %8s %9s %9s %9s %6s  %s\n", "arm", "us/step", "steps/s",
              "steps", "st/ep", "ego coll", "ego lc/st", "reset ms", "w/o reset", "live",
              "us/step of each rep");
  double med[3] = {0, 0, 0}, med_nr[3] = {0, 0, 0};
  for (std::size_t a = 0; a < 3; ++a) {
    std::vector<Timing> v = times[a];
    std::string reps;
    for (const Timing& t : v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.1f", reps.empty() ? "" : " ", t.us_per_step());
      reps += buf;
    }
    const Timing& m = median(v);
    med[a] = m.us_per_step();
    med_nr[a] = m.us_per_step_without_reset();
    char live[16] = "-";
    if (a == 2) std::snprintf(live, sizeof live, "%.1f", m.live_sum / static_cast<double>(m.steps));
    const auto steps = static_cast<double>(m.steps);
    std::printf("%-34s %8.1f %8.0f %7lld %7.1f %8d %9.3f %9.3f %9.1f %6s  %s\n", names[a], med[a],
                1e6 / med[a], m.steps, steps / o.episodes, m.ego_collisions,
                static_cast<double>(m.ego_lane_changes) / steps, 1e3 * m.reset_seconds / o.episodes,
                med_nr[a], live, reps.c_str());
  }
  std::printf(
      "(us/step = arm time / steps; st/ep = steps per episode; ego lc/st = ego lane changes per "
      "step; reset ms = Traffic::reset per episode; w/o reset = us/step without the resets; "
      "ego coll = episodes ended by an ego collision; live = live traces per update)\n");
  std::printf("\n(c) learner after its last repetition: table %zu observations, t = %llu\n\n",
              learning.learner().table().size(),
              static_cast<unsigned long long>(learning.learner().steps()));
  const double q = med[2] / med[0];
  std::printf(
      "(c)/(a) training / co-simulation     = %.3f   target <= %.2f: %s   (without resets: %.3f)\n",
      q, kTargetRatio, q <= kTargetRatio ? "PASS" : "FAIL", med_nr[2] / med_nr[0]);
  std::printf("(c)/(b) training / frozen-learner    = %.3f   (without resets: %.3f)\n",
              med[2] / med[1], med_nr[2] / med_nr[1]);
  std::printf("(b)/(a) frozen-learner / co-sim      = %.3f   (without resets: %.3f)\n",
              med[1] / med[0], med_nr[1] / med_nr[0]);
  std::printf("(c)-(b) learning cost                = %.2f us per step   (without resets: %.2f)\n",
              med[2] - med[1], med_nr[2] - med_nr[1]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Training steps/s against co-simulation steps/s (docs/performance.md)",
               "training_step_bench"};
  ecosim::bench::add_repetition_options(app, o.episodes, o.reps);
  app.add_option("--config", o.config,
                 "Training configuration (default policies/level1.train.yaml)");
  return ecosim::bench::run_tool(app, argc, argv, [&] { return run(o); });
}
