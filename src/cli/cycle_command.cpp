#include "cli/cycle_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command_options.hpp"
#include "config/vehicle_file.hpp"
#include "powertrain/cycle_simulation.hpp"
#include "results/cycle_results.hpp"
#include "util/data_dir.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"
#include "util/text_file.hpp"
#include "util/utc_time.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

struct CycleOptions {
  std::string cycle;
  std::string vehicle;
  std::string out;
  double soc_start_pct = 90.0;
};

// A shipped cycle may be named without its path: "udds" means data/cycles/udds.csv.
std::filesystem::path resolve_cycle(const std::string& arg) {
  const std::filesystem::path p(arg);
  if (file_exists(p)) return p;
  const auto shipped = data_dir() / "cycles" / (arg + ".csv");
  if (p.parent_path().empty() && p.extension().empty() && file_exists(shipped)) {
    return shipped;
  }
  throw InputError(arg + ": no such drive cycle file (shipped cycles: udds, hwfet, us06)");
}

void print_summary(const VehicleFile& vehicle, const std::filesystem::path& cycle_path,
                   const DriveCycle& cycle, const CycleResult& r) {
  const BevState& s = r.final_state;
  std::printf("cycle        %s (%s), %.0f s\n", cycle.name.c_str(), cycle_path.c_str(),
              cycle.duration_s());
  std::printf("vehicle      %s (%s)\n", vehicle.params.name.c_str(), vehicle.path.c_str());
  std::printf("distance     %.3f km\n", s.distance_m / 1000.0);
  if (const auto e = wh_per_km(s.distance_m, s.energy_j)) {
    std::printf("battery      %.1f Wh/km (%.1f Wh)\n", *e, s.energy_j / 3600.0);
  }
  if (const auto m = mpge(s.distance_m, s.energy_j)) {
    std::printf("MPGe         %.1f\n", *m);
  } else {
    std::printf("MPGe         n/a (no net battery energy used)\n");
  }
  std::printf("SOC          %.2f %% -> %.2f %%\n", r.soc_start_pct, s.soc_pct);
  std::printf("diagnostics ");
  for (const auto& [name, value] : r.diagnostics.items()) {
    std::printf(" %.*s=%lld", static_cast<int>(name.size()), name.data(),
                static_cast<long long>(value));
  }
  std::printf("\n");
}

}  // namespace

std::function<int()> add_cycle_command(CLI::App& app, const std::string& command_line) {
  auto opt = std::make_shared<CycleOptions>();
  CLI::App* cmd = app.add_subcommand(
      "cycle", "Drive the BEV powertrain through a drive cycle and print its energy use");
  cmd->add_option("CYCLE", opt->cycle,
                  "Drive cycle CSV (columns time_s,speed_mps), or the name of a shipped cycle: "
                  "udds, hwfet, us06")
      ->required();
  cmd->add_option("--vehicle", opt->vehicle,
                  "Vehicle YAML file (default: the shipped Leaf-40-like vehicle, "
                  "data/vehicles/leaf40/vehicle.yaml)");
  cmd->add_option("--out", opt->out,
                  "SQLite results database to append the run and its per-step trace to "
                  "(created if missing)");
  add_number_option(cmd, "--soc", opt->soc_start_pct, 0, 100,
                    "State of charge at the start, % (default 90)");

  return [opt, command_line]() {
    const std::string started = utc_now_iso8601();
    const auto vehicle_path =
        opt->vehicle.empty() ? default_vehicle_path() : std::filesystem::path(opt->vehicle);
    const VehicleFile vehicle = load_vehicle_file(vehicle_path);
    const auto cycle_path = resolve_cycle(opt->cycle);
    const std::string cycle_text = read_text_file(cycle_path);
    const DriveCycle cycle =
        drive_cycle_from_csv(CsvTable::parse(cycle_text, cycle_path.string()), cycle_path.stem());
    // Open the database before the work, so that a read-only or unwritable file fails first.
    std::unique_ptr<SqliteDb> db;
    if (!opt->out.empty()) db = std::make_unique<SqliteDb>(SqliteDb::open_for_writing(opt->out));

    const CycleResult result = simulate_cycle(vehicle.params, cycle, opt->soc_start_pct);
    print_summary(vehicle, cycle_path, cycle, result);
    if (db) {
      RunRecord run;
      run.kind = RunKind::Cycle;
      run.command_line = command_line;
      run.config_text = vehicle.files.front().content;
      run.started_at = started;
      run.finished_at = utc_now_iso8601();
      run.files = vehicle.files;
      run.files.push_back({"cycle", cycle_path, cycle_text});
      const auto id = write_cycle_results(*db, run, vehicle.params.name, cycle, result);
      std::printf("results      %s (run %lld, %zu steps)\n", opt->out.c_str(),
                  static_cast<long long>(id), result.steps.size());
    }
    return 0;
  };
}

}  // namespace ecosim
