// Cost of one Jaakkola learner update (JaakkolaLearner::update) on realistic traces, timed apart
// from SUMO. Two traces are recorded first, each from the first N episodes of a training run on
// the shipped highway3 scenario (the ego is a LearningEgo, trained while recording,
// so the visit pattern is that of training; every car is level-0, so no trained policy file is
// needed):
//   (a) level-k: policies/level1.train.yaml as shipped: 11 observations, reward R1;
//   (b) AV: policies/av_with_e.train.yaml (13 observations, reward R1 + R2 with w5 = 5) with its
//       traffic policies overridden to level0 (its level1.policy and level2.policy are not used).
// Every (observation index, action, reward) and the episode starts are captured by an
// episode sink. Each trace is then replayed (begin_episode at every episode start, update at
// every step) into:
//   fresh:     a new learner (what training does);
//   +present:  a learner whose table already holds E extra entries (default 100,000) for
//              observations the trace never visits, put there with restore(0, 0, table): its
//              updates are exactly those of `fresh` (same live traces), only |O| differs;
//   +learned:  a learner that first learned one step at each of E unvisited observations
//              (random action, a reward drawn from the trace), then begin_episode: a larger t,
//              so a larger gamma_t and somewhat longer-lived traces;
//   no resets: a new learner and the same updates but no begin_episode at the episode starts,
//              with gamma0 0.9 and 0.99: traces then outlive the (short) episodes, so the same
//              visits leave many more live traces. Not what training does; it shows what the cost
//              follows.
// Reported: us per update (median of the repetitions), the mean and maximum number of live traces
// after each update (JaakkolaLearner::live_traces()), ns per live trace, and the table size.
// Run (from the repository top): build/release/bench/learner_bench
//   options: --episodes N (default 1000), --reps N (default 21), --extra N (default 100000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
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

struct Options {
  int episodes = 1000;
  int reps = 21;
  int extra = 100000;
};

struct Step {
  std::uint32_t o;
  ecosim::Action a;
  double reward;
};

struct Trace {
  std::string name;
  int observations = 0;
  ecosim::JaakkolaParams params;
  std::vector<Step> steps;
  std::vector<std::size_t> episode_start;  // index into steps of each episode's first step
  int ego_collisions = 0;
  double record_seconds = 0;  // co-simulation + learning while recording
  std::size_t recorded_table = 0;
  double recorded_reward_sum = 0;
};

struct Replay {
  double seconds = 0;
  double us_per_update(const Trace& t) const {
    return 1e6 * seconds / static_cast<double>(t.steps.size());
  }
};

struct LiveStats {
  double mean = 0;
  std::size_t max = 0;
  std::size_t table = 0;
};

// Records every ego decision; the learning ego before it in the sink list learns from it.
class Recorder final : public ecosim::EpisodeSink {
 public:
  explicit Recorder(Trace& t) : t_(t) {}
  void on_ego_decision(const ecosim::EgoDecision& d) override {
    t_.steps.push_back({static_cast<std::uint32_t>(d.observed), d.action, d.reward.total});
  }
  void on_episode(const ecosim::EpisodeResult& r) override {
    if (r.ego_collision_step) ++t_.ego_collisions;
  }

 private:
  Trace& t_;
};

// The first `episodes` episodes of training with configuration `c`, wired as ecosim train wires
// them (trainer.cpp: the plan, a LearningEgo as driver and first sink), on the process's one SUMO.
Trace record(ecosim::SumoTraffic& traffic, const ecosim::TrainingConfig& c, int episodes,
             const std::string& name) {
  const ecosim::Plan plan =
      ecosim::make_training_plan(c, {}, "learner_bench", ecosim::SumoTraffic::version());
  const ecosim::ExperimentConfig& x = plan.config;
  ecosim::LearningEgo ego(c.learner, c.observations);
  ecosim::EpisodeLoop loop(traffic, plan, ego);
  Trace t;
  t.name = name;
  t.observations = c.observations;
  t.params = c.learner;
  t.steps.reserve(static_cast<std::size_t>(episodes) * static_cast<std::size_t>(x.episode_steps));
  Recorder recorder(t);
  ecosim::SinkList sinks({&ego, &recorder});
  const Clock::time_point t0 = Clock::now();
  for (int k = 0; k < episodes; ++k) {
    ecosim::Rng rng = ecosim::Rng::for_stream(x.seed, static_cast<std::uint64_t>(k));
    const ecosim::EpisodeSpec spec =
        ecosim::draw_episode(x, traffic.road(), traffic.vehicle_length_m(), k, rng);
    t.episode_start.push_back(t.steps.size());
    loop.run(spec, rng, sinks);
  }
  t.record_seconds = seconds_since(t0);
  t.recorded_table = ego.learner().table().size();
  t.recorded_reward_sum = ego.learner().reward_sum();
  return t;
}

// Replays the whole trace into `l`; `live` (if given) gets the live-trace statistics.
void replay(const Trace& t, ecosim::JaakkolaLearner& l, LiveStats* live, bool resets = true) {
  double live_sum = 0;
  std::size_t next_episode = 0;
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    if (next_episode < t.episode_start.size() && t.episode_start[next_episode] == i) {
      if (resets) l.begin_episode();
      ++next_episode;
    }
    const Step& s = t.steps[i];
    l.update(s.o, s.a, s.reward);
    if (live != nullptr) {
      live_sum += static_cast<double>(l.live_traces());
      live->max = std::max(live->max, l.live_traces());
    }
  }
  if (live != nullptr) {
    live->mean = live_sum / static_cast<double>(t.steps.size());
    live->table = l.table().size();
  }
}

// E observations the trace never visits, in random order.
std::vector<std::uint32_t> unvisited(const Trace& t, int extra, ecosim::Rng& rng) {
  const std::uint32_t states =
      t.observations == ecosim::kAvObservations ? ecosim::kAvStates : ecosim::kLevelKStates;
  std::unordered_set<std::uint32_t> visited;
  for (const Step& s : t.steps) visited.insert(s.o);
  std::vector<std::uint32_t> out;
  for (std::uint32_t o = 0; o < states; ++o) {
    if (visited.count(o) == 0) out.push_back(o);
  }
  for (std::size_t i = out.size(); i > 1; --i) std::swap(out[i - 1], out[rng.below(i)]);
  if (static_cast<std::size_t>(extra) > out.size()) {
    throw std::runtime_error("--extra: only " + std::to_string(out.size()) +
                             " unvisited observations");
  }
  out.resize(static_cast<std::size_t>(extra));
  return out;
}

struct Variant {
  std::string name;
  ecosim::JaakkolaLearner start;  // copied before each timed replay
  bool resets = true;             // begin_episode at every episode start
};

std::vector<Variant> variants(const Trace& t, int extra) {
  std::vector<Variant> v;
  v.push_back({"fresh learner", ecosim::JaakkolaLearner(t.params)});
  if (extra > 0) {
    ecosim::Rng rng(12345);
    const std::vector<std::uint32_t> obs = unvisited(t, extra, rng);

    std::unordered_map<std::uint32_t, ecosim::JaakkolaLearner::Entry> table;
    table.reserve(obs.size());
    for (std::uint32_t o : obs) table.emplace(o, ecosim::JaakkolaLearner::Entry{});
    ecosim::JaakkolaLearner present(t.params);
    present.restore(0, 0, std::move(table));
    v.push_back({"+" + std::to_string(extra) + " present entries", present});

    ecosim::JaakkolaLearner learned(t.params);
    for (std::uint32_t o : obs) {
      const auto a = static_cast<ecosim::Action>(rng.below(ecosim::kActionCount));
      learned.update(o, a, t.steps[rng.below(t.steps.size())].reward);
    }
    learned.begin_episode();
    v.push_back(
        {"+" + std::to_string(extra) + " learned (t=" + std::to_string(learned.steps()) + ")",
         learned});
  }
  // More live traces on the same visits: the cost follows them.
  v.push_back({"no resets, gamma0 0.9", ecosim::JaakkolaLearner(t.params), false});
  ecosim::JaakkolaParams longer = t.params;
  longer.gamma0 = 0.99;
  v.push_back({"no resets, gamma0 0.99", ecosim::JaakkolaLearner(longer), false});
  return v;
}

// The replay from a fresh learner must end where the recording learner ended.
bool reproduces(const Trace& t) {
  ecosim::JaakkolaLearner l(t.params);
  replay(t, l, nullptr);
  return l.table().size() == t.recorded_table && l.reward_sum() == t.recorded_reward_sum &&
         l.steps() == t.steps.size();
}

void report(const Trace& t, const Options& o) {
  std::size_t distinct = 0;
  {
    std::unordered_set<std::uint32_t> seen;
    for (const Step& s : t.steps) seen.insert(s.o);
    distinct = seen.size();
  }
  const double steps = static_cast<double>(t.steps.size());
  std::printf(
      "%s: %zu episodes, %zu updates (%.1f per episode, %d ended by an ego collision), %zu "
      "distinct observations\n",
      t.name.c_str(), t.episode_start.size(), t.steps.size(),
      steps / static_cast<double>(t.episode_start.size()), t.ego_collisions, distinct);
  std::printf(
      "  recording (co-simulation + learning): %.2f s = %.1f us per step; replay reproduces the "
      "recorded learner: %s\n",
      t.record_seconds, 1e6 * t.record_seconds / steps, reproduces(t) ? "yes" : "NO");

  std::vector<Variant> vs = variants(t, o.extra);
  std::printf("  %-34s %10s %10s %10s %9s %13s  %s\n", "learner at the start", "us/update",
              "live mean", "live max", "table", "ns/live trace", "min / max of reps");
  for (const Variant& v : vs) {
    LiveStats live;
    {
      ecosim::JaakkolaLearner l = v.start;  // untimed warm-up pass, also gives the statistics
      replay(t, l, &live, v.resets);
    }
    std::vector<double> us;
    for (int r = 0; r < o.reps; ++r) {
      ecosim::JaakkolaLearner l = v.start;
      const Clock::time_point t0 = Clock::now();
      replay(t, l, nullptr, v.resets);
      us.push_back(1e6 * seconds_since(t0) / steps);
    }
    std::sort(us.begin(), us.end());
    const double med = us[us.size() / 2];
    std::printf("  %-34s %10.3f %10.1f %10zu %9zu %13.1f  %.3f / %.3f\n", v.name.c_str(), med,
                live.mean, live.max, live.table, 1e3 * med / live.mean, us.front(), us.back());
  }
  std::printf("\n");
}

int run(const Options& o) {
  ecosim::TrainingConfig level1 = ecosim::load_training_config("policies/level1.train.yaml");
  ecosim::TrainingConfig av = ecosim::load_training_config("policies/av_with_e.train.yaml");
  av.experiment.level_policy = {"level0", "level0", "level0"};
  ecosim::validate_experiment_config(level1.experiment);
  ecosim::validate_experiment_config(av.experiment);
  if (level1.experiment.sumocfg != av.experiment.sumocfg) {
    throw std::runtime_error("the two training configurations use different scenarios");
  }
  // libsumo: one SUMO per process, for both recordings. Fully commanded runs do not depend on
  // SUMO's seed, so the AV recording equals one started with the AV configuration's seed.
  ecosim::SumoTraffic traffic(
      ecosim::SumoOptions{{level1.experiment.sumocfg, level1.experiment.seed}});

  std::printf("learner_bench: %s, %s via libsumo\n", level1.experiment.sumocfg.c_str(),
              ecosim::SumoTraffic::version().c_str());
  std::printf(
      "traces: the first %d training episodes of each configuration (ego = LearningEgo of the "
      "learner being trained, all cars level-0); replays timed without SUMO, median of %d reps\n\n",
      o.episodes, o.reps);
  const Trace a =
      record(traffic, level1, o.episodes, "(a) level1.train.yaml: 11 observations, R1 (w5 = 0)");
  const Trace b = record(traffic, av, o.episodes,
                         "(b) av_with_e.train.yaml, traffic level0: 13 observations, R1 + R2 "
                         "(w5 = 5)");
  report(a, o);
  report(b, o);
  std::printf("learner parameters: epsilon %g, gamma0 %g, gamma_tau_steps %g, trace_threshold %g\n",
              a.params.epsilon, a.params.gamma0, a.params.gamma_tau_steps,
              a.params.trace_threshold);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "The Jaakkola learner's update cost on recorded training traces (docs/performance.md)",
      "learner_bench"};
  app.add_option("--episodes", o.episodes, "Training episodes recorded per trace (default 1000)")
      ->check(CLI::PositiveNumber);
  app.add_option("--reps", o.reps, "Replays timed (default 21)")->check(CLI::PositiveNumber);
  app.add_option("--extra", o.extra, "Extra table entries for the |O| check (default 100000)")
      ->check(CLI::NonNegativeNumber);
  return ecosim::bench::run_tool(app, argc, argv, [&] { return run(o); });
}
