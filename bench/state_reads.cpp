#include "state_reads.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

#include "bench_support.hpp"

namespace ecosim::bench {
namespace {

enum class Read {
  kNone,             // the step alone
  kState,            // SumoTraffic::state for each vehicle: four getters
  kReadStates,       // SumoTraffic::read_states: three getters, edge and lane index per lane
  kSubscription,     // Vehicle::subscribe once per episode, getSubscriptionResults per vehicle
  kAllSubscriptions  // the same subscriptions, getAllSubscriptionResults once per step
};
constexpr Read kReads[] = {Read::kNone, Read::kState, Read::kReadStates, Read::kSubscription,
                           Read::kAllSubscriptions};
constexpr const char* kNames[] = {"step only", "state() x n: 4 getters", "read_states: 3 getters",
                                  "subscribe, getSubscriptionResults x n",
                                  "subscribe, getAllSubscriptionResults"};

const std::vector<int> kVariables = {libsumo::VAR_ROAD_ID, libsumo::VAR_LANEPOSITION,
                                     libsumo::VAR_LANE_INDEX, libsumo::VAR_SPEED};

// The state as SumoTraffic::state computes it, from one vehicle's subscription results.
VehicleState from_results(const libsumo::TraCIResults& r, const RingRoad& road) {
  const auto& edge = static_cast<const libsumo::TraCIString&>(*r.at(libsumo::VAR_ROAD_ID)).value;
  double offset = 0;
  for (std::size_t e = 0; e < road.edges.size(); ++e) {
    if (road.edges[e] == edge) offset = road.edge_offset_m[e];
  }
  VehicleState s;
  s.s = wrap_ring(
      offset + static_cast<const libsumo::TraCIDouble&>(*r.at(libsumo::VAR_LANEPOSITION)).value,
      road.circumference_m);
  s.lane = static_cast<const libsumo::TraCIInt&>(*r.at(libsumo::VAR_LANE_INDEX)).value;
  s.speed = static_cast<const libsumo::TraCIDouble&>(*r.at(libsumo::VAR_SPEED)).value;
  return s;
}

// A digest of every value read, to check that all ways read the same.
std::uint64_t digest(std::uint64_t h, const VehicleState& s) {
  for (const std::uint64_t v : {std::bit_cast<std::uint64_t>(s.s),
                                static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.lane)),
                                std::bit_cast<std::uint64_t>(s.speed)}) {
    h = (h ^ v) * 0x100000001b3ull;
  }
  return h;
}

struct ReadTiming {
  double seconds = 0;       // steps and reads, with the episode's reset
  double read_seconds = 0;  // the reads alone (two clock reads a step)
  long long steps = 0;
  long long reads = 0;
  std::uint64_t digest = 0xcbf29ce484222325ull;
};

// One episode read the way `how`, added to `t`.
void run_read(SumoTraffic& traffic, Read how, const std::vector<Placement>& placements, int steps,
              double speed, ReadTiming& t) {
  std::vector<VehicleState> states;
  std::vector<char> active;
  const RingRoad& road = traffic.road();
  const Clock::time_point t0 = Clock::now();
  {
    traffic.reset(placements);
    const std::size_t n = placements.size();
    active.assign(n, 1);
    states.assign(n, {});
    const bool subscribed = how == Read::kSubscription || how == Read::kAllSubscriptions;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& id = traffic.vehicle_id(static_cast<int>(i));
      libsumo::Vehicle::setSpeed(id, speed);
      if (subscribed) libsumo::Vehicle::subscribe(id, kVariables);
    }
    for (int k = 0; k < steps; ++k) {
      libsumo::Simulation::step();
      const Clock::time_point r0 = Clock::now();
      switch (how) {
        case Read::kNone:
          continue;
        case Read::kState:
          for (std::size_t i = 0; i < n; ++i) states[i] = traffic.state(static_cast<int>(i));
          break;
        case Read::kReadStates:
          traffic.read_states(active, states);
          break;
        case Read::kSubscription:
          for (std::size_t i = 0; i < n; ++i) {
            states[i] = from_results(
                libsumo::Vehicle::getSubscriptionResults(traffic.vehicle_id(static_cast<int>(i))),
                road);
          }
          break;
        case Read::kAllSubscriptions: {
          const libsumo::SubscriptionResults all = libsumo::Vehicle::getAllSubscriptionResults();
          for (std::size_t i = 0; i < n; ++i) {
            states[i] = from_results(all.at(traffic.vehicle_id(static_cast<int>(i))), road);
          }
          break;
        }
      }
      t.read_seconds += seconds_since(r0);
      for (const VehicleState& s : states) t.digest = digest(t.digest, s);
      t.reads += static_cast<long long>(n);
    }
    // Subscriptions would otherwise cost the next episodes' steps too.
    if (subscribed) {
      for (std::size_t i = 0; i < n; ++i) {
        libsumo::Vehicle::unsubscribe(traffic.vehicle_id(static_cast<int>(i)));
      }
    }
    t.steps += steps;
  }
  t.seconds += seconds_since(t0);
}

}  // namespace

void compare_state_reads(SumoTraffic& traffic, const std::vector<std::vector<Placement>>& episodes,
                         int steps, double speed, int reps) {
  constexpr std::size_t kWays = std::size(kReads);
  std::vector<ReadTiming> times[kWays];
  for (int r = 0; r < reps; ++r) {
    // Ways alternate episode by episode, so that a busy machine slows them alike.
    for (std::size_t w = 0; w < kWays; ++w) times[w].emplace_back();
    for (const auto& placements : episodes) {
      for (std::size_t w = 0; w < kWays; ++w) {
        run_read(traffic, kReads[w], placements, steps, speed, times[w].back());
      }
    }
  }
  auto us_per_step = [](const ReadTiming& x) {
    return 1e6 * x.seconds / static_cast<double>(x.steps);
  };
  std::printf(
      "\n(e) reading every vehicle's state after each step (%zu episodes x %d steps, speeds set "
      "once, ways alternating per episode; median of %d). ns/read vs step: (us/step - step "
      "only's) per vehicle read, which includes what subscriptions cost inside the step; "
      "alone: timed around the reads\n",
      episodes.size(), steps, reps);
  std::printf("%-40s %9s %16s %16s %5s  %s\n", "read", "us/step", "ns/read vs step",
              "ns/read, alone", "same", "us/step of each rep");
  double base = 0;
  const std::uint64_t reference = times[1].front().digest;
  for (std::size_t w = 0; w < kWays; ++w) {
    std::vector<ReadTiming>& v = times[w];
    std::string reps_text;
    for (const ReadTiming& x : v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.1f", reps_text.empty() ? "" : " ", us_per_step(x));
      reps_text += buf;
    }
    std::sort(v.begin(), v.end(), [&](const ReadTiming& x, const ReadTiming& y) {
      return us_per_step(x) < us_per_step(y);
    });
    const ReadTiming& m = v[v.size() / 2];
    const double us = us_per_step(m);
    if (w == 0) {
      base = us;
      std::printf("%-40s %9.1f %16s %16s %5s  %s\n", kNames[w], us, "", "", "", reps_text.c_str());
      continue;
    }
    const double ns_per_read =
        1e3 * (us - base) * static_cast<double>(m.steps) / static_cast<double>(m.reads);
    const double ns_alone = 1e9 * m.read_seconds / static_cast<double>(m.reads);
    std::printf("%-40s %9.1f %16.1f %16.1f %5s  %s\n", kNames[w], us, ns_per_read, ns_alone,
                m.digest == reference ? "yes" : "NO", reps_text.c_str());
  }
}

}  // namespace ecosim::bench
