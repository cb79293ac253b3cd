// ecosim's own work in one co-simulation step, part by part (issue 31: target <= 5 us a step for
// 31 vehicles, all parts together): the neighbour scan of every vehicle, the collision check, the
// traction limit of every vehicle, and the powertrain step of every vehicle (the ego's and, with
// the fleet's energy, every car's). Each on snapshots like the bench's world: 31 vehicles spread
// over the 1800-m ring's three lanes at 20-25 m/s, one step of motion apart, a few mid-change.
// Run: build/release/bench/step_parts_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "config/vehicle_file.hpp"
#include "driving/collisions.hpp"
#include "driving/neighbours.hpp"
#include "powertrain/bev_powertrain.hpp"
#include "powertrain/traction_limit.hpp"
#include "traffic/fake_traffic.hpp"
#include "traffic/ring_road.hpp"

namespace {

constexpr int kVehicles = 31;
constexpr double kCar = 5.0, kWidth = 1.8;

struct World {
  ecosim::RingRoad road = ecosim::make_test_ring(1800.0, 3);
  std::vector<std::vector<ecosim::VehicleState>> before, after;  // 64 snapshots
  std::vector<char> active = std::vector<char>(kVehicles, 1);
  World() {
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 64; ++k) {
      std::vector<ecosim::VehicleState> b(kVehicles), a(kVehicles);
      for (int i = 0; i < kVehicles; ++i) {
        ecosim::VehicleState& v = b[static_cast<std::size_t>(i)];
        v.s = 1800.0 * u(rng);
        v.lane = static_cast<int>(u(rng) * 3) % 3;
        v.speed = 20 + 5 * u(rng);
        if (u(rng) < 0.03 && v.lane < 2) v.lateral_m = 1.8;
        ecosim::VehicleState& w = a[static_cast<std::size_t>(i)];
        w = v;
        w.s = ecosim::wrap_ring(v.s + v.speed, 1800.0);
      }
      before.push_back(std::move(b));
      after.push_back(std::move(a));
    }
  }
};

const World& world() {
  static const World w;
  return w;
}

const ecosim::BevParams& leaf() {
  static const ecosim::VehicleFile v = ecosim::load_vehicle_file(ecosim::default_vehicle_path());
  return v.params;
}

void NeighbourScanOfEveryVehicle(benchmark::State& st) {
  const World& w = world();
  std::vector<ecosim::NeighbourScan> out;
  std::size_t k = 0;
  for (auto _ : st) {
    ecosim::scan_all_neighbours(w.after[k++ % 64], w.active, w.road, kCar, 100.0, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(NeighbourScanOfEveryVehicle);

void CollisionCheck(benchmark::State& st) {
  const World& w = world();
  std::size_t k = 0;
  for (auto _ : st) {
    const std::size_t i = k++ % 64;
    auto c = ecosim::detect_collisions(w.before[i], w.after[i], w.active, w.road, kCar, kWidth);
    benchmark::DoNotOptimize(c.data());
  }
}
BENCHMARK(CollisionCheck);

// Every vehicle's command through the limit: a third hard-accelerate (cut), the rest maintain.
void TractionLimitOfEveryVehicle(benchmark::State& st) {
  const World& w = world();
  const ecosim::TractionLimit limit(leaf());
  ecosim::LimitCounts n;
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& b = w.before[k++ % 64];
    double sum = 0;
    for (int i = 0; i < kVehicles; ++i) {
      const double v = b[static_cast<std::size_t>(i)].speed;
      sum += limit.limit(v, i % 3 == 0 ? v + 5 : v, 1.0, n);
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(TractionLimitOfEveryVehicle);

void PowertrainOfEveryVehicle(benchmark::State& st) {
  const World& w = world();
  std::vector<ecosim::BevState> battery(kVehicles);
  ecosim::PowertrainDiagnostics d;
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& b = w.before[k % 64];
    const auto& a = w.before[(k + 1) % 64];
    ++k;
    for (std::size_t i = 0; i < kVehicles; ++i) {
      battery[i].soc_pct = 60;
      benchmark::DoNotOptimize(
          ecosim::bev_step(leaf(), battery[i], b[i].speed, a[i].speed, 1.0, d));
    }
  }
}
BENCHMARK(PowertrainOfEveryVehicle);

}  // namespace

BENCHMARK_MAIN();
