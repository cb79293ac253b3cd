#pragma once
// Policy gates: the campaign's checks against its cell metrics, and a JUnit XML report of them for
// CI systems (docs/evaluation.md).
#include <optional>
#include <string>
#include <vector>

#include "eval/campaign.hpp"
#include "results/campaign_records.hpp"

namespace ecosim {

struct CheckResult {
  CampaignCheck check;
  std::optional<double> value;  // the number compared; none if the cell has no episodes
  std::int64_t episodes = 0;
  bool passed = false;
  std::string message;  // one line: the check, the number, the bound, pass or fail
};

std::vector<CheckResult> evaluate_checks(const std::vector<CampaignCheck>& checks,
                                         const std::vector<CellMetrics>& cells);
// The energy balance (spec section 8), which every campaign's --check also passes: no
// vehicle-step of any cell whose battery energy fell short of the wheels' work.
CheckResult energy_balance_check(const std::vector<CellMetrics>& cells);
// A JUnit XML document: one test suite named `suite`, one test case per check.
std::string junit_xml(const std::string& suite, const std::vector<CheckResult>& results);

}  // namespace ecosim
