#include "powertrain/drive_cycle.hpp"

#include <cmath>

#include "util/errors.hpp"
#include "util/number_text.hpp"

namespace ecosim {
namespace {
constexpr double kMaxCycleSpeedMps = 100;
// A backward model's step: drive cycles are sampled at 1-10 Hz; a minute between samples is no
// cycle any more (issue 19: a step of 1e300 s was accepted).
constexpr double kMaxCycleStepS = 60;
}  // namespace

DriveCycle drive_cycle_from_csv(const CsvTable& csv, const std::string& name) {
  const auto ct = csv.column("time_s");
  const auto cv = csv.column("speed_mps");
  if (csv.rows() < 2) {
    throw InputError(csv.source() + ": expected at least 2 samples, found " +
                     std::to_string(csv.rows()));
  }
  DriveCycle c;
  c.name = name;
  c.dt_s = csv.at(1, ct) - csv.at(0, ct);
  if (c.dt_s > kMaxCycleStepS) {
    throw InputError(csv.where(1) + ": time_s: expected a time step of at most " +
                     number_text(kMaxCycleStepS) + " s, found " + number_text(c.dt_s));
  }
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const double t = csv.at(r, ct);
    const double v = csv.at(r, cv);
    // 100 m/s (360 km/h) is far above any drive cycle; beyond it the powertrain has no answer
    // (a 1e30 speed failed inside the pack model with exit 1).
    if (!(v >= 0 && v <= kMaxCycleSpeedMps)) {
      throw InputError(csv.where(r) + ": speed_mps: expected a speed in [0, 100] m/s, found " +
                       number_text(v));
    }
    if (r > 0) {
      const double step = t - c.time_s.back();
      if (step == 0) {
        throw InputError(csv.where(r) + ": time_s: duplicate time " + number_text(t));
      }
      if (step < 0) {
        throw InputError(csv.where(r) + ": time_s: expected increasing times, found " +
                         number_text(t) + " after " + number_text(c.time_s.back()));
      }
      // Times are written to a few decimals at most, so a tolerance of 1e-6 s separates a real gap
      // from rounding.
      if (std::abs(step - c.dt_s) > 1e-6) {
        throw InputError(csv.where(r) + ": time_s: gap in the cycle: expected " +
                         number_text(c.time_s.back() + c.dt_s) + " (step " + number_text(c.dt_s) +
                         " s), found " + number_text(t));
      }
    }
    c.time_s.push_back(t);
    c.speed_mps.push_back(v);
  }
  return c;
}

DriveCycle read_drive_cycle(const std::filesystem::path& path) {
  return drive_cycle_from_csv(CsvTable::read(path), path.stem().string());
}

}  // namespace ecosim
