#include "plan/command_inputs.hpp"

#include <cstdio>

#include "config/vehicle_file.hpp"
#include "util/canonical_path.hpp"
#include "util/errors.hpp"

namespace ecosim {

ExperimentConfig load_run_config(const std::filesystem::path& sumocfg,
                                 const std::filesystem::path& config_file) {
  const std::filesystem::path file =
      config_file.empty() ? sumocfg.parent_path() / "experiment.yaml" : config_file;
  if (!std::filesystem::exists(file)) {
    throw InputError(
        file.string() + ": no experiment configuration" +
        (config_file.empty() ? " beside " + sumocfg.string() + " (pass --config FILE)" : ""));
  }
  ExperimentConfig c = load_experiment_config(file);
  c.sumocfg = canonical_path(sumocfg);
  if (c.vehicle.empty()) c.vehicle = default_vehicle_path();
  c.vehicle = canonical_path(c.vehicle);
  return c;
}

std::pair<int, int> parse_cars(const std::string& text) {
  int lo = 0, hi = 0;
  char dash = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d", &lo, &dash, &hi);
  if (n == 1) hi = lo;
  if (!((n == 1) || (n == 3 && dash == '-')) || lo < 0 || hi < lo || hi > 200) {
    throw InputError("--cars: expected N or MIN-MAX (0..200), found '" + text + "'");
  }
  return {lo, hi};
}

std::pair<int, int> parse_shard(const std::string& text) {
  int i = 0, n = 1;
  char slash = 0;
  if (text.empty()) return {0, 1};
  if (std::sscanf(text.c_str(), "%d%c%d", &i, &slash, &n) != 3 || slash != '/' || n < 1 || i < 0 ||
      i >= n) {
    throw InputError("--shard: expected I/N with 0 <= I < N, found '" + text + "'");
  }
  return {i, n};
}

}  // namespace ecosim
