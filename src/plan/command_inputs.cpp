#include "plan/command_inputs.hpp"

#include <optional>
#include <string_view>

#include "config/vehicle_file.hpp"
#include "util/canonical_path.hpp"
#include "util/errors.hpp"
#include "util/file_kind.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {

ExperimentConfig load_run_config(const std::filesystem::path& sumocfg,
                                 const std::filesystem::path& config_file,
                                 const std::vector<std::string>& sets) {
  const std::filesystem::path file =
      config_file.empty() ? sumocfg.parent_path() / "experiment.yaml" : config_file;
  if (!file_exists(file)) {
    throw InputError(
        file.string() + ": no experiment configuration" +
        (config_file.empty() ? " beside " + sumocfg.string() + " (pass --config FILE)" : ""));
  }
  return run_config_of(sumocfg, load_experiment_config(file, sets));
}

ExperimentConfig run_config_of(const std::filesystem::path& sumocfg, ExperimentConfig c) {
  c.sumocfg = canonical_path(sumocfg);
  if (c.vehicle.empty()) c.vehicle = default_vehicle_path();
  c.vehicle = canonical_path(c.vehicle);
  return c;
}

namespace {

// "A<sep>B" with whole numbers A and B, nothing before, between or after; or "A" alone if
// `single` (then B = A).
std::optional<std::pair<std::int64_t, std::int64_t>> whole_pair(const std::string& text, char sep,
                                                                bool single) {
  const auto at = text.find(sep);
  if (at == std::string::npos) {
    const auto v = single ? parse_whole_number(text) : std::nullopt;
    if (!v) return std::nullopt;
    return std::make_pair(*v, *v);
  }
  const auto a = parse_whole_number(std::string_view(text).substr(0, at));
  const auto b = parse_whole_number(std::string_view(text).substr(at + 1));
  if (!a || !b) return std::nullopt;
  return std::make_pair(*a, *b);
}

}  // namespace

std::pair<int, int> parse_cars(const std::string& text) {
  const auto v = whole_pair(text, '-', true);
  if (!v || v->first < 0 || v->second < v->first || v->second > 200) {
    throw InputError("--cars: expected N or MIN-MAX (0..200), found '" + text + "'");
  }
  return {static_cast<int>(v->first), static_cast<int>(v->second)};
}

std::pair<int, int> parse_shard(const std::string& text) {
  if (text.empty()) return {0, 1};
  const auto v = whole_pair(text, '/', false);
  if (!v || v->second < 1 || v->second > kMaxCount || v->first < 0 || v->first >= v->second) {
    throw InputError("--shard: expected I/N with 0 <= I < N, found '" + text + "'");
  }
  return {static_cast<int>(v->first), static_cast<int>(v->second)};
}

}  // namespace ecosim
