// Cost of one co-simulation step (target: ecosim / bare libsumo <= 1.10) on the shipped highway3
// scenario with eval-vs-level0.yaml (every driver on the level-0 rule), 31 vehicles (the ego and 30
// cars), in one process and one SUMO. The arms, each over the same pre-drawn episodes (placements
// from draw_episode):
//   (a) bare libsumo: SumoTraffic::reset, setSpeed once on every vehicle, then only
//       libsumo::Simulation::step() for the episode's steps;
//   (b) bare libsumo, commanded: the same with setSpeed on every vehicle before every step;
//   (c) ecosim: EpisodeLoop::run (record_steps = none);
//   (d) ecosim: EpisodeLoop::run (record_steps = all, rows kept in memory, nothing written);
//   (f) ecosim as (c) with fleet.energy off: the ego's powertrain only (issue 23: (c)/(f) is what
//       counting every car's energy costs, target <= 1.02);
//   (h) ecosim as (c) on FakeTraffic (src/traffic/fake_traffic.hpp) on the same ring: no SUMO at
//       all, so a profile of it is ecosim's own work alone (its figure adds the fake's bookkeeping;
//       its trajectories are the fake's, not SUMO's);
//   (i) ecosim as (c) with kinematics.powertrain_limit none: (c) - (i) is what the traction limit
//       of every vehicle costs (issue 30; here no command is cut, the drivers being level-0);
//   (g) the calls alone: the SumoTraffic calls that (c)'s loop made, recorded once and replayed
//       with none of ecosim's logic (recorded_calls.hpp), so that (c) - (g) is ecosim's own work
//       per step (issue 31: target <= 5 us for 31 vehicles) and (g) - (a) the price of the calls.
// and (e), apart: the ways of reading every vehicle's state after a step (state_reads.hpp).
// Every arm's time includes the episode reset (SumoTraffic::reset: remove + add 31 vehicles + one
// insertion step) once per episode; cost per step = arm time / decision steps actually run. Arms
// alternate episode by episode within each repetition, each is repeated, and the median repetition
// is reported, with the medians of the per-repetition ratios and differences as headline figures.
// Run (from the repository top): build/release/bench/cosim_step_bench
//   options: --episodes N (default 50), --reps N (default 3), --arms LETTERS (default abcdefg;
//   h and i on request; a subset for profiling), --scenario FILE.sumocfg (default
//   sumo_scenarios/highway3/scenario.sumocfg)
#include <libsumo/libsumo.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "episode/episode_loop.hpp"
#include "experiment/episode_setup.hpp"
#include "experiment/experiment_config.hpp"
#include "plan/command_inputs.hpp"
#include "recorded_calls.hpp"
#include "state_reads.hpp"
#include "sumo/sumo_traffic.hpp"
#include "traffic/fake_traffic.hpp"

namespace {
using ecosim::bench::seconds_since;

using ecosim::bench::Clock;

constexpr int kCars = 30;
constexpr int kVehicles = kCars + 1;
constexpr double kTargetRatio = 1.10;  // issue 8
constexpr double kTargetOwnUs = 5.0;   // issue 31: ecosim's own work per step, (c) - (g)

struct Options {
  std::filesystem::path scenario = "sumo_scenarios/highway3/scenario.sumocfg";
  int episodes = 50;
  int reps = 3;
  std::string arms = "abcdefg";  // h on request
};

struct Episode {
  ecosim::EpisodeSpec spec;
  ecosim::Rng rng;  // the stream that drew `spec`, continued by EpisodeLoop::run
};

struct Timing {
  double seconds = 0;
  long long steps = 0;
  double reset_seconds = 0;  // bare arms only: the part of `seconds` spent in reset
  double us_per_step() const { return 1e6 * seconds / static_cast<double>(steps); }
};

struct EcosimTally {
  long long lane_changes = 0, collisions = 0, ego_collisions = 0;
  long long vehicle_rows = 0;
};

// The all-level-0 evaluation configuration (as when the figures in docs/performance.md were
// taken) resolved as `ecosim run` resolves it, with n_c fixed to 30.
ecosim::Plan load_plan(const std::filesystem::path& sumocfg) {
  ecosim::PlanRequest r;
  r.kind = ecosim::RunKind::Run;
  r.config = ecosim::load_run_config(sumocfg, sumocfg.parent_path() / "eval-vs-level0.yaml");
  r.config_role = "experiment";
  r.overrides.cars = {kCars, kCars};
  r.overrides.out = "unused.db";  // nothing is written
  return ecosim::make_plan(std::move(r));
}

// Keeps nothing; asks for per-step rows in arm (d).
struct DiscardSink final : ecosim::EpisodeSink {
  bool record = false;
  bool wants_steps() const override { return record; }
  void on_episode(const ecosim::EpisodeResult&) override {}
};

// (a) and (b): every vehicle at one fixed speed (so same-lane gaps stay as drawn and nothing
// collides), set once after the reset or, when `every_step`, again before every step.
Timing run_bare(ecosim::SumoTraffic& traffic, const std::vector<Episode>& episodes, int steps,
                double speed, bool every_step) {
  Timing t;
  std::vector<std::string> ids;
  const Clock::time_point t0 = Clock::now();
  for (const Episode& e : episodes) {
    const Clock::time_point r0 = Clock::now();
    traffic.reset(e.spec.placements);
    t.reset_seconds += seconds_since(r0);
    ids.clear();
    for (std::size_t i = 0; i < e.spec.placements.size(); ++i) {
      ids.push_back(traffic.vehicle_id(static_cast<int>(i)));
      libsumo::Vehicle::setSpeed(ids.back(), speed);
    }
    for (int k = 0; k < steps; ++k) {
      if (every_step) {
        for (const std::string& id : ids) libsumo::Vehicle::setSpeed(id, speed);
      }
      libsumo::Simulation::step();
    }
    t.steps += steps;
  }
  t.seconds = seconds_since(t0);
  return t;
}

// (c) and (d).
Timing run_ecosim(ecosim::EpisodeLoop& loop, const std::vector<Episode>& episodes, bool record,
                  EcosimTally& tally) {
  DiscardSink sink;
  sink.record = record;
  std::vector<ecosim::Rng> rngs;  // copied before the clock starts
  rngs.reserve(episodes.size());
  for (const Episode& e : episodes) rngs.push_back(e.rng);
  Timing t;
  tally = {};
  const Clock::time_point t0 = Clock::now();
  for (std::size_t k = 0; k < episodes.size(); ++k) {
    const ecosim::EpisodeResult r = loop.run(episodes[k].spec, rngs[k], sink);
    t.steps += r.steps;
    tally.lane_changes += r.lane_changes_total;
    tally.collisions += r.collisions;
    tally.ego_collisions += r.ego_collision_step ? 1 : 0;
    tally.vehicle_rows += static_cast<long long>(r.vehicle_steps.size());
  }
  t.seconds = seconds_since(t0);
  return t;
}

// (g): the recorded calls of (c)'s episodes made again, with the same resets.
Timing run_calls(ecosim::SumoTraffic& traffic,
                 const std::vector<ecosim::bench::TrafficCall>& calls) {
  Timing t;
  const Clock::time_point t0 = Clock::now();
  t.steps = ecosim::bench::replay_calls(traffic, calls);
  t.seconds = seconds_since(t0);
  return t;
}

// The median over repetitions of x[r] / y[r]: arms that ran next to each other within a
// repetition; on a shared machine whose speed drifts between repetitions, the steadier figure.
double median_ratio(const std::vector<Timing>& x, const std::vector<Timing>& y) {
  std::vector<double> v;
  for (std::size_t r = 0; r < x.size() && r < y.size(); ++r) {
    v.push_back(x[r].us_per_step() / y[r].us_per_step());
  }
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The same for the difference x[r] - y[r], in us per step.
double median_difference(const std::vector<Timing>& x, const std::vector<Timing>& y) {
  std::vector<double> v;
  for (std::size_t r = 0; r < x.size() && r < y.size(); ++r) {
    v.push_back(x[r].us_per_step() - y[r].us_per_step());
  }
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The median repetition. By value: the repetitions stay in their order, which the per-repetition
// ratios pair by (sorting them in place once paired a repetition of one arm with another of the
// other).
Timing median(std::vector<Timing> v) {
  std::sort(v.begin(), v.end(),
            [](const Timing& x, const Timing& y) { return x.us_per_step() < y.us_per_step(); });
  return v[v.size() / 2];
}

int run(const Options& o) {
  const ecosim::Plan plan = load_plan(o.scenario);
  const ecosim::ExperimentConfig& c = plan.config;
  ecosim::SumoTraffic traffic(
      ecosim::SumoOptions{{c.sumocfg, c.seed}});  // libsumo: one per process, shared by all arms
  const std::unique_ptr<ecosim::Driver> ego = ecosim::make_ego_driver(plan);
  ecosim::EpisodeLoop loop(traffic, plan, *ego);
  ecosim::Plan ego_only = plan;  // fleet.energy off
  ego_only.fleet_energy = false;
  ecosim::EpisodeLoop loop_ego_only(traffic, ego_only, *ego);

  std::vector<Episode> episodes;
  for (int k = 0; k < o.episodes; ++k) {
    ecosim::Rng rng = ecosim::Rng::for_stream(c.seed, static_cast<std::uint64_t>(k));
    ecosim::EpisodeSpec spec =
        ecosim::draw_episode(c, traffic.road(), traffic.vehicle_length_m(), k, rng);
    if (static_cast<int>(spec.placements.size()) != kVehicles) {
      std::fprintf(stderr, "cosim_step_bench: episode %d has %zu vehicles, expected %d\n", k,
                   spec.placements.size(), kVehicles);
      return 1;
    }
    episodes.push_back({std::move(spec), rng});
  }
  const int steps = c.episode_steps;
  const double bare_speed = 0.5 * (c.initial_speed_min_mps + c.initial_speed_max_mps);
  constexpr std::size_t kArms = 8;
  const bool arm[kArms] = {
      o.arms.find('a') != std::string::npos, o.arms.find('b') != std::string::npos,
      o.arms.find('c') != std::string::npos, o.arms.find('d') != std::string::npos,
      o.arms.find('f') != std::string::npos, o.arms.find('g') != std::string::npos,
      o.arms.find('h') != std::string::npos, o.arms.find('i') != std::string::npos};
  ecosim::Plan no_limit = plan;
  no_limit.config.kinematics.powertrain_limit = ecosim::PowertrainLimit::None;
  ecosim::EpisodeLoop loop_no_limit(traffic, no_limit, *ego);
  ecosim::FakeTraffic fake(traffic.road(), traffic.vehicle_length_m(), traffic.lane_change_steps(),
                           traffic.vehicle_width_m());
  ecosim::EpisodeLoop loop_fake(fake, plan, *ego);
  // (g)'s calls: (c)'s episodes run once through a recording traffic, before any timing.
  // Per episode, so that the arms can alternate episode by episode.
  std::vector<std::vector<ecosim::bench::TrafficCall>> calls(episodes.size());
  if (arm[5]) {
    for (std::size_t k = 0; k < episodes.size(); ++k) {
      ecosim::bench::RecordingTraffic recording(traffic, calls[k]);
      ecosim::EpisodeLoop recorded(recording, plan, *ego);
      EcosimTally unused;
      run_ecosim(recorded, {episodes[k]}, false, unused);
    }
  }
  // What (c)'s steps ask of libsumo, counted by SumoTraffic over one pass of the episodes.
  if (arm[2]) {
    const ecosim::SumoCallCounts before = traffic.calls();
    EcosimTally unused;
    run_ecosim(loop, episodes, false, unused);
    const ecosim::SumoCallCounts n = traffic.calls() - before;
    const double st = static_cast<double>(n.steps);
    std::printf(
        "(c) per decision step, libsumo calls: %.1f getters (of which %.2f lane and %.2f lateral "
        "reads), %.2f setSpeed, %.3f changeLane, %.0f getCollisions (resets apart)\n",
        static_cast<double>(n.getters) / st, static_cast<double>(n.lane_reads) / st,
        static_cast<double>(n.lateral_reads) / st, static_cast<double>(n.set_speed) / st,
        static_cast<double>(n.change_lane) / st, static_cast<double>(n.collision_reports) / st);
  }

  std::printf("cosim_step_bench: %s (%s), %s via libsumo\n", o.scenario.c_str(), c.file.c_str(),
              libsumo::Simulation::getVersion().second.c_str());
  std::printf(
      "%d vehicles (ego + %d cars), %d episodes x %d steps per arm, %d repetitions (arms "
      "alternate), median repetition shown\n",
      kVehicles, kCars, o.episodes, steps, o.reps);
  std::printf(
      "every arm's time includes one reset per episode (remove + add %d vehicles + 1 insertion "
      "step); bare arms: all vehicles at %.1f m/s, speed mode 0\n\n",
      kVehicles, bare_speed);

  // Warm-up: one episode of each selected arm, not timed.
  {
    const std::vector<Episode> one(episodes.begin(), episodes.begin() + 1);
    EcosimTally unused;
    if (arm[0]) run_bare(traffic, one, steps, bare_speed, false);
    if (arm[1]) run_bare(traffic, one, steps, bare_speed, true);
    if (arm[2]) run_ecosim(loop, one, false, unused);
    if (arm[3]) run_ecosim(loop, one, true, unused);
    if (arm[4]) run_ecosim(loop_ego_only, one, false, unused);
    if (arm[5]) run_calls(traffic, calls[0]);
    if (arm[6]) run_ecosim(loop_fake, one, false, unused);
    if (arm[7]) run_ecosim(loop_no_limit, one, false, unused);
  }

  // The arms alternate episode by episode within each repetition: on a shared machine whose
  // speed changes from one second to the next, every arm meets nearly the same machine, so that
  // the per-repetition ratios and differences below compare like with like (issue 31).
  std::vector<Timing> times[kArms];
  EcosimTally tally_c, tally_d;
  const auto add = [](Timing& sum, const Timing& t) {
    sum.seconds += t.seconds;
    sum.steps += t.steps;
    sum.reset_seconds += t.reset_seconds;
  };
  const auto add_tally = [](EcosimTally& sum, const EcosimTally& t) {
    sum.lane_changes += t.lane_changes;
    sum.collisions += t.collisions;
    sum.ego_collisions += t.ego_collisions;
    sum.vehicle_rows += t.vehicle_rows;
  };
  for (int r = 0; r < o.reps; ++r) {
    Timing rep[kArms];
    tally_c = {};
    tally_d = {};
    for (std::size_t k = 0; k < episodes.size(); ++k) {
      const std::vector<Episode> one = {episodes[k]};
      EcosimTally t;
      if (arm[0]) add(rep[0], run_bare(traffic, one, steps, bare_speed, false));
      if (arm[1]) add(rep[1], run_bare(traffic, one, steps, bare_speed, true));
      if (arm[2]) add(rep[2], run_ecosim(loop, one, false, t));
      add_tally(tally_c, t);
      if (arm[3]) add(rep[3], run_ecosim(loop, one, true, t));
      add_tally(tally_d, t);
      if (arm[4]) add(rep[4], run_ecosim(loop_ego_only, one, false, t));
      if (arm[5]) add(rep[5], run_calls(traffic, calls[k]));
      if (arm[6]) add(rep[6], run_ecosim(loop_fake, one, false, t));
      if (arm[7]) add(rep[7], run_ecosim(loop_no_limit, one, false, t));
    }
    for (std::size_t a = 0; a < kArms; ++a) {
      if (arm[a]) times[a].push_back(rep[a]);
    }
  }

  const char* names[kArms] = {
      "(a) bare libsumo, speeds set once",  "(b) bare libsumo, setSpeed x31/step",
      "(c) ecosim, record_steps none",      "(d) ecosim, record_steps all",
      "(f) ecosim, none, fleet.energy off", "(g) (c)'s SUMO calls alone",
      "(h) ecosim on FakeTraffic, no SUMO", "(i) ecosim, none, no traction limit"};
  std::printf("%-37s %9s %10s %10s %15s  %s\n", "arm", "us/step", "steps/s", "steps", "veh upd/s",
              "us/step of each rep");
  double med[kArms] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t a = 0; a < kArms; ++a) {
    if (!arm[a]) continue;
    std::vector<Timing> v = times[a];
    std::string reps;
    for (const Timing& t : v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.1f", reps.empty() ? "" : " ", t.us_per_step());
      reps += buf;
    }
    const Timing m = median(v);
    med[a] = m.us_per_step();
    const double sps = 1e6 / med[a];
    std::printf("%-37s %9.1f %10.0f %10lld %15.0f  %s\n", names[a], med[a], sps, m.steps,
                sps * kVehicles, reps.c_str());
  }
  if (arm[0] || arm[1]) {
    const Timing m = median(times[arm[0] ? 0 : 1]);
    std::printf("\nreset (in the bare arm's time): %.2f ms per episode = %.1f us per step\n",
                1e3 * m.reset_seconds / o.episodes, 1e6 * m.reset_seconds / m.steps);
  }
  if (arm[2]) {
    std::printf(
        "ecosim episodes (c): %.1f lane changes, %.2f collisions per episode; %lld of %d ended "
        "early by an ego collision\n",
        static_cast<double>(tally_c.lane_changes) / o.episodes,
        static_cast<double>(tally_c.collisions) / o.episodes, tally_c.ego_collisions, o.episodes);
  }
  if (arm[3]) {
    std::printf("record all (d): %lld vehicle rows per repetition kept in memory\n",
                tally_d.vehicle_rows);
  }
  std::printf("\n");
  if (arm[0] && arm[2]) {
    const double q = med[2] / med[0];
    const double p = median_ratio(times[2], times[0]);  // the headline figure (issue 31)
    std::printf("(c)/(a) median of per-repetition ratios = %.3f   target <= %.2f: %s\n", p,
                kTargetRatio, p <= kTargetRatio ? "PASS" : "FAIL");
    std::printf("(c)/(a) ratio of the medians           = %.3f\n", q);
  }
  if (arm[2] && arm[5]) {
    const double own = median_difference(times[2], times[5]);
    std::printf(
        "(c)-(g) ecosim's own work            = %.2f us/step (median of per-repetition "
        "differences)   target <= %.1f: %s\n",
        own, kTargetOwnUs, own <= kTargetOwnUs ? "PASS" : "FAIL");
  }
  if (arm[2] && arm[7]) {
    std::printf(
        "(c)-(i) the traction limit           = %.2f us/step (median of per-repetition "
        "differences)\n",
        median_difference(times[2], times[7]));
  }
  if (arm[0] && arm[5]) {
    std::printf("(g)-(a) the price of ecosim's calls  = %.2f us/step; (g)/(a) = %.3f\n",
                median_difference(times[5], times[0]), median_ratio(times[5], times[0]));
  }
  if (arm[1] && arm[2]) {
    std::printf("(c)/(b) ecosim / commanded libsumo   = %.3f\n", med[2] / med[1]);
  }
  if (arm[0] && arm[1])
    std::printf("(b)/(a) commanded / bare             = %.3f\n", med[1] / med[0]);
  if (arm[2] && arm[3])
    std::printf("(d)/(c) record all / record none     = %.3f\n", med[3] / med[2]);
  if (arm[2] && arm[4]) {
    const double p = median_ratio(times[2], times[4]);
    std::printf(
        "(c)/(f) fleet energy on / off        = %.3f   median of per-repetition ratios "
        "%.3f   target <= 1.02: %s\n",
        med[2] / med[4], p, p <= 1.02 ? "PASS" : "FAIL");
  }
  if (o.arms.find('e') != std::string::npos) {
    std::vector<std::vector<ecosim::Placement>> placements;
    for (const Episode& e : episodes) placements.push_back(e.spec.placements);
    ecosim::bench::compare_state_reads(traffic, placements, steps, bare_speed, o.reps);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Cost of a co-simulation step against bare libsumo (docs/performance.md)",
               "cosim_step_bench"};
  ecosim::bench::add_repetition_options(app, o.episodes, o.reps);
  app.add_option("--arms", o.arms, "Arms to run, among a to i (default abcdefg)")
      ->check([](const std::string& v) {
        return v.empty() || v.find_first_not_of("abcdefghi") != std::string::npos
                   ? std::string("expected letters among a to i")
                   : std::string();
      });
  app.add_option("--scenario", o.scenario, "SUMO configuration (default: the shipped highway3)");
  return ecosim::bench::run_tool(app, argc, argv, [&] { return run(o); });
}
