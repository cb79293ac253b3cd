// Cost of one BEV powertrain step (target: under 1 microsecond), on the shipped Leaf-40-like
// vehicle, with speeds taken in turn from the three shipped drive cycles so that every branch
// (motoring, regeneration, friction blending, standstill) is exercised.
// Run: build/release/bench/powertrain_bench
#include <benchmark/benchmark.h>

#include "config/vehicle_file.hpp"
#include "powertrain/bev_powertrain.hpp"
#include "powertrain/drive_cycle.hpp"
#include "util/data_dir.hpp"

namespace {

std::vector<double> all_cycle_speeds() {
  std::vector<double> v;
  for (const char* name : {"udds", "hwfet", "us06"}) {
    const auto c =
        ecosim::read_drive_cycle(ecosim::data_dir() / "cycles" / (std::string(name) + ".csv"));
    v.insert(v.end(), c.speed_mps.begin(), c.speed_mps.end());
  }
  return v;
}

void BM_BevStep(benchmark::State& state) {
  const auto vehicle = ecosim::load_vehicle_file(ecosim::default_vehicle_path());
  const auto speeds = all_cycle_speeds();
  ecosim::BevState s;
  s.soc_pct = 60;
  ecosim::PowertrainDiagnostics d;
  std::size_t k = 1;
  for (auto _ : state) {
    auto r = ecosim::bev_step(vehicle.params, s, speeds[k - 1], speeds[k], 1.0, d);
    benchmark::DoNotOptimize(r);
    if (++k == speeds.size()) {
      k = 1;
      s.soc_pct = 60;  // keep the SOC inside the OCV map over millions of iterations
    }
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BevStep);

}  // namespace
