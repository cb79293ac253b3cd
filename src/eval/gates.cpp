#include "eval/gates.hpp"

#include <cmath>
#include <cstdio>

#include "results/cell_metric_table.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {

// The estimate and the half width of its 95 % interval, or for rates the interval's ends.
struct Interval {
  double estimate, lo, hi;
};

// A check's metric is a Rate or a Mean of the metric table (campaign files are checked when read).
Interval interval_of(const CellMetrics& m, const std::string& metric) {
  const CellMetric* d = checkable_metric(metric);
  if (d == nullptr) throw Error("no checkable cell metric '" + metric + "'");
  const double x = m.*d->value;
  if (d->form == MetricForm::Rate) return {x, m.*d->lo, m.*d->hi};
  return {x, x - m.*d->half, x + m.*d->half};
}

const char* statistic_name(CheckStatistic s) {
  switch (s) {
    case CheckStatistic::Estimate:
      return "estimate";
    case CheckStatistic::Lower:
      return "lower 95 % bound";
    case CheckStatistic::Upper:
      return "upper 95 % bound";
  }
  return "?";
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

}  // namespace

std::vector<CheckResult> evaluate_checks(const std::vector<CampaignCheck>& checks,
                                         const std::vector<CellMetrics>& cells) {
  std::vector<CheckResult> out;
  for (const CampaignCheck& k : checks) {
    CheckResult r;
    r.check = k;
    const CellMetrics* cell = nullptr;
    for (const CellMetrics& m : cells) {
      if (m.policy == k.policy && m.environment == k.environment && m.cars == k.cars) cell = &m;
    }
    std::string bound;
    if (k.max) bound += "<= " + fmt(*k.max);
    if (k.min) bound += (bound.empty() ? ">= " : " and >= ") + fmt(*k.min);
    const std::string what =
        k.name + " (" + k.metric + ", " + statistic_name(k.statistic) + " " + bound + ")";
    if (cell == nullptr || cell->episodes == 0) {
      r.message = what + ": FAIL, the cell has no stored episodes";
      out.push_back(r);
      continue;
    }
    r.episodes = cell->episodes;
    const Interval iv = interval_of(*cell, k.metric);
    const double v = k.statistic == CheckStatistic::Estimate ? iv.estimate
                     : k.statistic == CheckStatistic::Lower  ? iv.lo
                                                             : iv.hi;
    r.value = v;
    r.passed = std::isfinite(v) && (!k.max || v <= *k.max) && (!k.min || v >= *k.min);
    r.message = what + ": " + (r.passed ? "pass" : "FAIL") + ", " + fmt(v) + " from " +
                std::to_string(cell->episodes) + " episodes (estimate " + fmt(iv.estimate) +
                ", 95 % interval [" + fmt(iv.lo) + ", " + fmt(iv.hi) + "])";
    out.push_back(r);
  }
  return out;
}

// Not a metric with a bound of the campaign's choosing: a world in which a battery makes energy
// (kinematics.powertrain_limit none) gives results no energy finding can rest on.
CheckResult energy_balance_check(const std::vector<CellMetrics>& cells) {
  CheckResult r;
  r.check.name = "energy_balance";
  std::int64_t violations = 0, episodes = 0;
  std::string worst;
  std::int64_t worst_n = 0;
  for (const CellMetrics& m : cells) {
    violations += m.balance_violations;
    episodes += m.episodes;
    if (m.balance_violations > worst_n) {
      worst_n = m.balance_violations;
      worst = m.policy + " / " + m.environment + " / n_c = " + std::to_string(m.cars);
    }
  }
  r.episodes = episodes;
  r.value = static_cast<double>(violations);
  r.passed = violations == 0;
  r.message =
      "energy_balance (every vehicle-step: battery energy >= kinetic energy change + "
      "road-load work): " +
      std::string(r.passed ? "pass" : "FAIL") + ", " + std::to_string(violations) +
      " violating vehicle-steps in " + std::to_string(episodes) + " episodes" +
      (worst_n > 0 ? " (most in " + worst + ": " + std::to_string(worst_n) + ")" : "");
  return r;
}

std::string junit_xml(const std::string& suite, const std::vector<CheckResult>& results) {
  int failures = 0;
  for (const auto& r : results) failures += r.passed ? 0 : 1;
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite name=\"" +
                  xml_escape(suite) + "\" tests=\"" + std::to_string(results.size()) +
                  "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\">\n";
  for (const auto& r : results) {
    x += "    <testcase classname=\"" + xml_escape(suite) + "\" name=\"" +
         xml_escape(r.check.name) + "\"";
    if (r.passed) {
      x += "/>\n";
    } else {
      x += ">\n      <failure message=\"" + xml_escape(r.message) + "\"/>\n    </testcase>\n";
    }
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace ecosim
