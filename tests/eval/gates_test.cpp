// Policy gates: checks against hand-made cell metrics, and their JUnit XML report.
#include "eval/gates.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ecosim {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

// A cell of 24 episodes: 3 ego collisions (2 after the filter), lane changes 1.5 +- 0.25,
// MPGe 120 +- 10, speed 20 +- 1.
CellMetrics cell(const std::string& policy, const std::string& env, int cars) {
  CellMetrics m;
  m.policy = policy;
  m.environment = env;
  m.cars = cars;
  m.episodes_planned = 24;
  m.episodes = 24;
  m.ego_collisions = 3;
  m.ego_collisions_filtered = 2;
  m.collision_rate_pct = 12.5;
  m.collision_rate_lo_pct = 4.0;
  m.collision_rate_hi_pct = 31.0;
  m.collision_rate_filtered_pct = 8.0;
  m.collision_rate_filtered_lo_pct = 2.0;
  m.collision_rate_filtered_hi_pct = 26.0;
  m.lane_changes = 1.5;
  m.lane_changes_half = 0.25;
  m.mpge = 120;
  m.mpge_half = 10;
  m.mpge_clean = 125;
  m.mpge_clean_half = 9;
  m.mean_speed_mps = 20;
  m.mean_speed_half = 1;
  return m;
}

CampaignCheck check(const std::string& name, const std::string& metric, std::optional<double> max,
                    std::optional<double> min) {
  CampaignCheck k;
  k.name = name;
  k.policy = "av";
  k.environment = "mix";
  k.cars = 10;
  k.metric = metric;
  k.max = max;
  k.min = min;
  k.statistic = max ? CheckStatistic::Upper : CheckStatistic::Lower;  // as load_campaign
  return k;
}

const std::vector<CellMetrics> kCells = {cell("av", "mix", 0), cell("av", "mix", 10),
                                         cell("fsm", "mix", 10)};

TEST(Gates, AMaximumIsComparedWithTheUpperBoundByDefault) {
  // Upper end 31: a maximum of 30 fails although the estimate 12.5 is below it.
  auto r = evaluate_checks(
      {check("tight", "collision_rate", 30, {}), check("loose", "collision_rate", 31, {})}, kCells);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].passed);
  ASSERT_TRUE(r[0].value.has_value());
  EXPECT_EQ(*r[0].value, 31.0);
  EXPECT_EQ(r[0].episodes, 24);
  EXPECT_EQ(r[0].message,
            "tight (collision_rate, upper 95 % bound <= 30): FAIL, 31 from 24 episodes "
            "(estimate 12.5, 95 % interval [4, 31])");
  EXPECT_TRUE(r[1].passed);  // the bound is inclusive
  EXPECT_EQ(*r[1].value, 31.0);
  EXPECT_EQ(r[1].message,
            "loose (collision_rate, upper 95 % bound <= 31): pass, 31 from 24 episodes "
            "(estimate 12.5, 95 % interval [4, 31])");
  EXPECT_EQ(r[1].check.name, "loose");
}

TEST(Gates, AMinimumIsComparedWithTheLowerBound) {
  // MPGe 120 +- 10: lower end 110.
  auto r = evaluate_checks({check("a", "mpge", {}, 110), check("b", "mpge", {}, 110.5),
                            check("c", "mean_speed", {}, 19), check("d", "mean_speed", {}, 19.01)},
                           kCells);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_EQ(*r[0].value, 110.0);
  EXPECT_FALSE(r[1].passed);
  EXPECT_EQ(*r[1].value, 110.0);
  EXPECT_THAT(r[1].message, HasSubstr("b (mpge, lower 95 % bound >= 110.5): FAIL, 110 from 24"));
  EXPECT_TRUE(r[2].passed);
  EXPECT_EQ(*r[2].value, 19.0);
  EXPECT_FALSE(r[3].passed);
}

TEST(Gates, TheStatisticCanBeTheEstimateOrEitherEnd) {
  auto est = check("est", "lane_changes", 1.5, {});
  est.statistic = CheckStatistic::Estimate;
  auto est_low = check("est low", "lane_changes", 1.49, {});
  est_low.statistic = CheckStatistic::Estimate;
  auto lower_max = check("lower max", "collision_rate_filtered", 2.0, {});
  lower_max.statistic = CheckStatistic::Lower;
  auto upper_min = check("upper min", "collision_rate_filtered", {}, 26.0);
  upper_min.statistic = CheckStatistic::Upper;
  auto both = check("both", "mean_speed", 20.5, 19.5);
  both.statistic = CheckStatistic::Estimate;
  auto both_out = check("both out", "mean_speed", 20.5, 19.5);  // upper end 21
  const auto r = evaluate_checks({est, est_low, lower_max, upper_min, both, both_out}, kCells);
  ASSERT_EQ(r.size(), 6u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_EQ(*r[0].value, 1.5);
  EXPECT_THAT(r[0].message, HasSubstr("(lane_changes, estimate <= 1.5): pass, 1.5 from 24"));
  EXPECT_THAT(r[0].message, HasSubstr("95 % interval [1.25, 1.75]"));
  EXPECT_FALSE(r[1].passed);
  EXPECT_TRUE(r[2].passed);
  EXPECT_EQ(*r[2].value, 2.0);
  EXPECT_THAT(r[2].message, HasSubstr("(collision_rate_filtered, lower 95 % bound <= 2)"));
  EXPECT_TRUE(r[3].passed);
  EXPECT_EQ(*r[3].value, 26.0);
  EXPECT_TRUE(r[4].passed);
  EXPECT_EQ(*r[4].value, 20.0);
  EXPECT_THAT(r[4].message, HasSubstr("(mean_speed, estimate <= 20.5 and >= 19.5): pass"));
  EXPECT_FALSE(r[5].passed);
  EXPECT_EQ(*r[5].value, 21.0);
}

// Issue 34: a metric added to the metric table is a check with no change to the gates.
TEST(Gates, TheMergeShareIsACheckLikeTheRates) {
  std::vector<CellMetrics> cells = kCells;
  for (CellMetrics& m : cells) {
    m.ego_merge_collisions = 2;
    m.merge_share_pct = 200.0 / 3;
    m.merge_share_lo_pct = 20.8;
    m.merge_share_hi_pct = 93.9;
  }
  const auto r = evaluate_checks(
      {check("merges", "merge_share", 95, {}), check("few merges", "merge_share", 90, {})}, cells);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_EQ(*r[0].value, 93.9);
  EXPECT_THAT(r[0].message, HasSubstr("merges (merge_share, upper 95 % bound <= 95): pass"));
  EXPECT_FALSE(r[1].passed);
}

TEST(Gates, TheCheckFindsItsOwnCell) {
  std::vector<CellMetrics> cells = kCells;
  cells[2].collision_rate_hi_pct = 90;  // fsm at 10
  cells[0].collision_rate_hi_pct = 80;  // av at 0
  auto k = check("av", "collision_rate", 50, {});
  auto f = k;
  f.policy = "fsm";
  auto z = k;
  z.cars = 0;
  const auto r = evaluate_checks({k, f, z}, cells);
  EXPECT_TRUE(r[0].passed);
  EXPECT_EQ(*r[0].value, 31.0);
  EXPECT_FALSE(r[1].passed);
  EXPECT_EQ(*r[1].value, 90.0);
  EXPECT_FALSE(r[2].passed);
  EXPECT_EQ(*r[2].value, 80.0);
}

TEST(Gates, AMissingCellFailsWithAMessage) {
  auto k = check("gone", "collision_rate", 50, {});
  k.environment = "level0";
  auto r = evaluate_checks({k}, kCells);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_FALSE(r[0].value.has_value());
  EXPECT_EQ(r[0].episodes, 0);
  EXPECT_EQ(r[0].message,
            "gone (collision_rate, upper 95 % bound <= 50): FAIL, the cell has no stored episodes");
  // No cells at all.
  r = evaluate_checks({k}, {});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  // A cell without episodes fails the same way.
  auto empty = cell("av", "mix", 10);
  empty.episodes = 0;
  r = evaluate_checks({check("zero", "collision_rate", 50, {})}, {empty});
  EXPECT_FALSE(r[0].passed);
  EXPECT_FALSE(r[0].value.has_value());
  EXPECT_THAT(r[0].message, HasSubstr("the cell has no stored episodes"));
}

TEST(Gates, NaNFails) {
  // One episode: no interval; no episode with an MPGe: no estimate.
  std::vector<CellMetrics> cells = kCells;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  cells[1].lane_changes_half = nan;
  cells[1].mpge = nan;
  cells[1].mpge_half = nan;
  auto lc_est = check("lc est", "lane_changes", 5, {});
  lc_est.statistic = CheckStatistic::Estimate;
  const auto r =
      evaluate_checks({check("lc", "lane_changes", 5, {}), lc_est,
                       check("mpge max", "mpge", 1e9, {}), check("mpge min", "mpge", {}, -1e9)},
                      cells);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_FALSE(r[0].passed);
  ASSERT_TRUE(r[0].value.has_value());
  EXPECT_TRUE(std::isnan(*r[0].value));
  EXPECT_THAT(r[0].message, HasSubstr(": FAIL, nan from 24 episodes"));
  EXPECT_TRUE(r[1].passed);  // the estimate itself is defined
  EXPECT_FALSE(r[2].passed);
  EXPECT_FALSE(r[3].passed);
}

TEST(Gates, JunitCountsTestsAndFailures) {
  const auto r =
      evaluate_checks({check("one", "collision_rate", 50, {}),
                       check("two", "collision_rate", 10, {}), check("three", "mean_speed", {}, 5)},
                      kCells);
  const std::string x = junit_xml("ecosim eval quick", r);
  EXPECT_EQ(x,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites>\n"
            "  <testsuite name=\"ecosim eval quick\" tests=\"3\" failures=\"1\" errors=\"0\">\n"
            "    <testcase classname=\"ecosim eval quick\" name=\"one\"/>\n"
            "    <testcase classname=\"ecosim eval quick\" name=\"two\">\n"
            "      <failure message=\"two (collision_rate, upper 95 % bound &lt;= 10): FAIL, 31 "
            "from 24 episodes (estimate 12.5, 95 % interval [4, 31])\"/>\n"
            "    </testcase>\n"
            "    <testcase classname=\"ecosim eval quick\" name=\"three\"/>\n"
            "  </testsuite>\n"
            "</testsuites>\n");
}

TEST(Gates, JunitOfNoChecksAndOfAllFailing) {
  EXPECT_THAT(junit_xml("s", {}), HasSubstr("tests=\"0\" failures=\"0\""));
  EXPECT_THAT(junit_xml("s", {}), Not(HasSubstr("<testcase")));
  const auto r = evaluate_checks(
      {check("a", "collision_rate", 1, {}), check("b", "collision_rate", 2, {})}, kCells);
  const std::string x = junit_xml("s", r);
  EXPECT_THAT(x, HasSubstr("tests=\"2\" failures=\"2\""));
  std::size_t failures = 0;
  for (std::size_t p = x.find("<failure "); p != std::string::npos;
       p = x.find("<failure ", p + 1)) {
    ++failures;
  }
  EXPECT_EQ(failures, 2u);
}

TEST(Gates, JunitEscapesXml) {
  const auto r = evaluate_checks({check("a & b < \"c\" > d", "collision_rate", 1, {})}, kCells);
  const std::string x = junit_xml("suite <&>\"", r);
  EXPECT_THAT(x, HasSubstr("<testsuite name=\"suite &lt;&amp;&gt;&quot;\" tests=\"1\""));
  EXPECT_THAT(x, HasSubstr("classname=\"suite &lt;&amp;&gt;&quot;\" "
                           "name=\"a &amp; b &lt; &quot;c&quot; &gt; d\">"));
  EXPECT_THAT(x, HasSubstr("<failure message=\"a &amp; b &lt; &quot;c&quot; &gt; d "
                           "(collision_rate, upper 95 % bound &lt;= 1): FAIL"));
  // Nothing unescaped is left between the quotes.
  EXPECT_THAT(x, Not(HasSubstr("a & b")));
  EXPECT_THAT(x, Not(HasSubstr("<&>")));
}

}  // namespace
}  // namespace ecosim

namespace ecosim {
namespace {

// The energy balance is a gate of every campaign: a single violating vehicle-step fails it, and
// the message names the cell with the most.
TEST(Gates, TheEnergyBalanceFailsOnASingleViolatingStep) {
  std::vector<CellMetrics> cells = {cell("av", "mix", 0), cell("av", "mix", 10)};
  const CheckResult ok = energy_balance_check(cells);
  EXPECT_TRUE(ok.passed);
  EXPECT_EQ(ok.check.name, "energy_balance");
  EXPECT_EQ(ok.episodes, 48);
  EXPECT_THAT(ok.message, HasSubstr("pass, 0 violating vehicle-steps in 48 episodes"));
  cells[1].balance_violations = 1;
  const CheckResult bad = energy_balance_check(cells);
  EXPECT_FALSE(bad.passed);
  EXPECT_THAT(bad.message, HasSubstr("FAIL, 1 violating vehicle-steps in 48 episodes (most in "
                                     "av / mix / n_c = 10: 1)"));
  EXPECT_TRUE(energy_balance_check({}).passed);  // no cells: nothing violated
}

}  // namespace
}  // namespace ecosim
