// The campaign file reader: defaults, densities, the expansion of cells, the errors it reports,
// the density seeds of common random numbers and the campaign's identity.
#include "eval/campaign.hpp"

#include <set>
#include <tuple>

#include "eval/campaign_keys.hpp"
#include "results/cell_metric_table.hpp"
#include "support/error_matchers.hpp"
#include "support/scenario_builder.hpp"
#include "support/temp_dir.hpp"
#include "util/errors.hpp"

namespace ecosim {
namespace {
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// The scenario and experiment every campaign of these tests runs.
std::string head() {
  return "scenario: " + test::shipped_scenario().string() +
         "\nexperiment: " + test::level0_experiment().string() + "\n";
}

// A campaign with one policy, one environment and one pair, plus `extra` top-level lines.
std::string minimal(const std::string& extra = "") {
  return head() + extra +
         "policies: {p: level0}\n"
         "environments:\n"
         "  e: {mix: {level0: 1, level1: 0, level2: 0}}\n"
         "cells:\n"
         "  - {policies: [p], environments: [e]}\n";
}

// Two policies, two environments, densities 0 and 8, and `tail` appended (checks, ...).
std::string two_by_two(const std::string& tail = "") {
  return head() +
         "cars: [0, 8]\n"
         "policies: {a: random, b: 'constant:maintain'}\n"
         "environments:\n"
         "  level0: {mix: {level0: 1, level1: 0, level2: 0}}\n"
         "  mixed: {mix: {level0: 0.5, level1: 0.5, level2: 0}, policies: {level1: random}}\n"
         "cells:\n"
         "  - {policies: [a, b], environments: [level0, mixed]}\n" +
         tail;
}

std::vector<std::tuple<std::string, std::string, int>> cells_of(const Campaign& c) {
  std::vector<std::tuple<std::string, std::string, int>> out;
  for (const auto& cell : c.cells) out.emplace_back(cell.policy, cell.environment, cell.cars);
  return out;
}

TEST(Campaign, DefaultsAreThePapersDesign) {
  test::TempDir dir;
  const auto file = dir.write("my-campaign.yaml", minimal());
  const Campaign c = load_campaign(file);
  EXPECT_EQ(c.file, file);
  EXPECT_EQ(c.name, "my-campaign");  // the file's stem
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.episodes_per_cell, 10000);
  EXPECT_EQ(c.episode_steps, 200);
  EXPECT_EQ(c.soc_start_min_pct, 15);
  EXPECT_EQ(c.soc_start_max_pct, 90);
  std::vector<int> all;
  for (int n = 0; n <= 30; ++n) all.push_back(n);
  EXPECT_EQ(c.cars, all);
  ASSERT_EQ(c.cells.size(), 31u);
  for (int n = 0; n <= 30; ++n) {
    EXPECT_EQ(c.cells[static_cast<std::size_t>(n)].cars, n);
    EXPECT_EQ(c.cells[static_cast<std::size_t>(n)].policy, "p");
    EXPECT_EQ(c.cells[static_cast<std::size_t>(n)].environment, "e");
  }
  EXPECT_TRUE(c.checks.empty());
  EXPECT_EQ(c.record_steps, RecordSteps::None);
  EXPECT_TRUE(c.out.empty());
  ASSERT_EQ(c.policies.size(), 1u);
  EXPECT_EQ(c.policies[0].name, "p");
  EXPECT_EQ(c.policies[0].spec, "level0");
  ASSERT_EQ(c.environments.size(), 1u);
  EXPECT_EQ(c.environments[0].name, "e");
  EXPECT_EQ(c.environments[0].mix, (std::array<double, 3>{1, 0, 0}));
  // Level policies default to the level-0 rule.
  EXPECT_EQ(c.environments[0].policies, (std::array<std::string, 3>{"level0", "level0", "level0"}));
}

TEST(Campaign, ReadsItsKeys) {
  test::TempDir dir;
  const auto file = dir.write(
      "c.yaml", minimal("name: quick\nseed: 77\nepisodes_per_cell: 12\nepisode_steps: 30\n"
                        "soc_start_pct: [20, 80]\ncars: [3, 1, 7]\n"
                        "record: {steps: all, out: sub/r.db}\n"));
  const Campaign c = load_campaign(file);
  EXPECT_EQ(c.name, "quick");
  EXPECT_EQ(c.seed, 77u);
  EXPECT_EQ(c.episodes_per_cell, 12);
  EXPECT_EQ(c.episode_steps, 30);
  EXPECT_EQ(c.soc_start_min_pct, 20);
  EXPECT_EQ(c.soc_start_max_pct, 80);
  // A list keeps its order.
  EXPECT_EQ(c.cars, (std::vector<int>{3, 1, 7}));
  EXPECT_EQ(c.record_steps, RecordSteps::All);
  // Relative to the campaign file.
  EXPECT_EQ(c.out, dir.path() / "sub" / "r.db");
  EXPECT_EQ(c.base.sumocfg, test::shipped_scenario());
}

TEST(Campaign, CarsAsFromToStep) {
  test::TempDir dir;
  EXPECT_EQ(load_campaign(dir.write("a.yaml", minimal("cars: {from: 0, to: 30, step: 10}\n"))).cars,
            (std::vector<int>{0, 10, 20, 30}));
  // The last density is the last one at or below `to`.
  EXPECT_EQ(load_campaign(dir.write("b.yaml", minimal("cars: {from: 2, to: 9, step: 3}\n"))).cars,
            (std::vector<int>{2, 5, 8}));
  // step defaults to 1.
  EXPECT_EQ(load_campaign(dir.write("c.yaml", minimal("cars: {from: 4, to: 6}\n"))).cars,
            (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(load_campaign(dir.write("d.yaml", minimal("cars: {from: 5, to: 5}\n"))).cars,
            (std::vector<int>{5}));
  EXPECT_THROW_MSG(load_campaign(dir.write("e.yaml", minimal("cars: {from: 5, to: 4}\n"))),
                   InputError, AllOf(HasSubstr("e.yaml:"), HasSubstr("cars.to: expected")));
  EXPECT_THROW_MSG(
      load_campaign(dir.write("f.yaml", minimal("cars: {from: 0, to: 4, by: 2}\n"))), InputError,
      AllOf(HasSubstr("f.yaml:"), HasSubstr("cars.by"), HasSubstr("unknown key 'by'")));
}

TEST(Campaign, CellsExpandByPairThenDensityWithoutDuplicates) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", head() +
                                            "cars: [0, 8]\n"
                                            "policies: {a: random, b: level0, c: fsm}\n"
                                            "environments:\n"
                                            "  x: {mix: {level0: 1, level1: 0, level2: 0}}\n"
                                            "  y: {mix: {level0: 0, level1: 1, level2: 0}}\n"
                                            "cells:\n"
                                            "  - {policies: [b, a], environments: [y, x]}\n"
                                            "  - {policies: [a, c], environments: x}\n");
  const Campaign c = load_campaign(file);
  using T = std::tuple<std::string, std::string, int>;
  EXPECT_THAT(cells_of(c),
              ElementsAre(T{"b", "y", 0}, T{"b", "y", 8}, T{"b", "x", 0}, T{"b", "x", 8},
                          T{"a", "y", 0}, T{"a", "y", 8}, T{"a", "x", 0}, T{"a", "x", 8},
                          // (a, x) again: dropped; (c, x) is new.
                          T{"c", "x", 0}, T{"c", "x", 8}));
  // The policies in file order, specs as ego.policy takes them.
  ASSERT_EQ(c.policies.size(), 3u);
  EXPECT_EQ(c.policies[0].name, "a");
  EXPECT_EQ(c.policies[0].spec, "random");
  EXPECT_EQ(c.policies[2].spec, "fsm");
  EXPECT_EQ(c.environments[1].mix, (std::array<double, 3>{0, 1, 0}));
}

TEST(Campaign, ChecksAndTheirDefaultStatistic) {
  test::TempDir dir;
  const auto file = dir.write(
      "c.yaml", two_by_two("checks:\n"
                           "  - {policy: a, environment: mixed, cars: 8, metric: collision_rate,"
                           " max: 40}\n"
                           "  - {name: fast, policy: b, environment: level0, cars: 0,"
                           " metric: mean_speed, min: 20}\n"
                           "  - {name: both, policy: b, environment: level0, cars: 8,"
                           " metric: mpge, statistic: estimate, min: 1, max: 500}\n"));
  const Campaign c = load_campaign(file);
  ASSERT_EQ(c.checks.size(), 3u);
  const CampaignCheck& k0 = c.checks[0];
  EXPECT_EQ(k0.name, "a vs mixed at n_c = 8: collision_rate");
  EXPECT_EQ(k0.policy, "a");
  EXPECT_EQ(k0.environment, "mixed");
  EXPECT_EQ(k0.cars, 8);
  EXPECT_EQ(k0.metric, "collision_rate");
  EXPECT_EQ(k0.statistic, CheckStatistic::Upper);  // a maximum: the interval's upper end
  EXPECT_EQ(k0.max, 40.0);
  EXPECT_FALSE(k0.min.has_value());
  const CampaignCheck& k1 = c.checks[1];
  EXPECT_EQ(k1.name, "fast");
  EXPECT_EQ(k1.metric, "mean_speed");
  EXPECT_EQ(k1.statistic, CheckStatistic::Lower);  // a minimum: the lower end
  EXPECT_EQ(k1.min, 20.0);
  EXPECT_FALSE(k1.max.has_value());
  const CampaignCheck& k2 = c.checks[2];
  EXPECT_EQ(k2.metric, "mpge");
  EXPECT_EQ(k2.statistic, CheckStatistic::Estimate);
  EXPECT_EQ(k2.min, 1.0);
  EXPECT_EQ(k2.max, 500.0);
  EXPECT_GT(k2.line, k1.line);
  EXPECT_GT(k1.line, k0.line);
}

TEST(Campaign, AnUnknownTopLevelKeyNamesFileAndKey) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", minimal("episodes: 5\n"));
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"), HasSubstr(": episodes: expected one of "),
                         HasSubstr("found unknown key 'episodes'")));
}

TEST(Campaign, ACellPolicyNotInPoliciesIsAnError) {
  test::TempDir dir;
  const auto file =
      dir.write("c.yaml", two_by_two("  - {policies: [a, zz], environments: [level0]}\n"));
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"),
                         HasSubstr("cells[1].policies: expected a name from policies (a, b), "
                                   "found 'zz'")));
}

TEST(Campaign, ACellEnvironmentNotDefinedIsAnError) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", two_by_two("  - {policies: [a], environments: [mix]}\n"));
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"),
                         HasSubstr("cells[1].environments: expected a name from environments "
                                   "(level0, mixed), found 'mix'")));
}

TEST(Campaign, ADensityTwiceIsAnError) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", minimal("cars: [0, 8, 0]\n"));
  EXPECT_THROW_MSG(
      load_campaign(file), InputError,
      AllOf(HasSubstr(file.string() + ":"), HasSubstr("cars: expected each density once, found "
                                                      "n_c = 0 twice")));
}

TEST(Campaign, ACheckOnACellTheCampaignDoesNotRunIsAnError) {
  test::TempDir dir;
  // n_c = 5 is not among the densities.
  auto file = dir.write("a.yaml", two_by_two("checks:\n"
                                             "  - {policy: a, environment: mixed, cars: 5,"
                                             " metric: collision_rate, max: 10}\n"));
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"),
                         HasSubstr("checks[0].cars: expected a cell the campaign runs, found no "
                                   "such cell")));
  // The pair (b, mixed) is not run although b and mixed are defined.
  file = dir.write("b.yaml", head() +
                                 "cars: [0]\n"
                                 "policies: {a: random, b: level0}\n"
                                 "environments:\n"
                                 "  level0: {mix: {level0: 1, level1: 0, level2: 0}}\n"
                                 "  mixed: {mix: {level0: 0.5, level1: 0.5, level2: 0}}\n"
                                 "cells:\n"
                                 "  - {policies: [a], environments: [mixed]}\n"
                                 "  - {policies: [b], environments: [level0]}\n"
                                 "checks:\n"
                                 "  - {policy: a, environment: mixed, cars: 0, metric: mpge,"
                                 " min: 1}\n"
                                 "  - {policy: b, environment: mixed, cars: 0, metric: mpge,"
                                 " min: 1}\n");
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"),
                         HasSubstr("checks[1].cars: expected a cell the campaign runs")));
  // A policy that is not defined at all.
  file = dir.write("c.yaml", two_by_two("checks:\n"
                                        "  - {policy: q, environment: mixed, cars: 0,"
                                        " metric: mpge, min: 1}\n"));
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   HasSubstr("checks[0].policy: expected a name from policies (a, b), found 'q'"));
}

TEST(Campaign, ACheckWithNeitherMaxNorMinIsAnError) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", two_by_two("checks:\n"
                                                   "  - {policy: a, environment: mixed, cars: 8,"
                                                   " metric: collision_rate}\n"));
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"),
                         HasSubstr("checks[0].max: expected a bound (max, min or both), found "
                                   "none")));
}

// Issue 19: a check no value can pass (min above max) was accepted.
TEST(Campaign, ACheckWithMinAboveMaxIsAnError) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", two_by_two("checks:\n"
                                                   "  - {policy: a, environment: mixed, cars: 8,"
                                                   " metric: collision_rate, min: 5, max: 2}\n"));
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"),
                         HasSubstr("checks[0].min: expected a value at most max (2), found 5")));
}

TEST(Campaign, AnUnknownMetricIsAnError) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", two_by_two("checks:\n"
                                                   "  - {policy: a, environment: mixed, cars: 8,"
                                                   " metric: crashes, max: 1}\n"));
  EXPECT_THROW_MSG(
      load_campaign(file), InputError,
      AllOf(HasSubstr(file.string() + ":"), HasSubstr("checks[0].metric"), HasSubstr("crashes")));
}

TEST(Campaign, AMissingPolicyFileIsAnError) {
  test::TempDir dir;
  const auto file = dir.write("c.yaml", head() +
                                            "policies: {p: level0, q: no-such.policy}\n"
                                            "environments:\n"
                                            "  e: {mix: {level0: 1, level1: 0, level2: 0}}\n"
                                            "cells:\n"
                                            "  - {policies: [p], environments: [e]}\n");
  EXPECT_THROW_MSG(load_campaign(file), InputError,
                   AllOf(HasSubstr(file.string() + ":"), HasSubstr("policies.q: expected a policy"),
                         HasSubstr((dir.path() / "no-such.policy").string() + "' (no such file)")));
  // Also a level policy of an environment that has cars of that level.
  const auto env = dir.write(
      "d.yaml",
      head() +
          "policies: {p: level0}\n"
          "environments:\n"
          "  e: {mix: {level0: 0, level1: 1, level2: 0}, policies: {level1: gone.policy}}\n"
          "cells:\n"
          "  - {policies: [p], environments: [e]}\n");
  EXPECT_THROW_MSG(load_campaign(env), InputError,
                   AllOf(HasSubstr(env.string() + ":"),
                         HasSubstr("environments.e.policies.level1: expected a policy"),
                         HasSubstr("(no such file)")));
}

TEST(Campaign, CellSeedDependsOnSeedAndDensityOnly) {
  EXPECT_EQ(cell_seed(1, 8), cell_seed(1, 8));
  EXPECT_EQ(cell_seed(7000, 0), cell_seed(7000, 0));
  EXPECT_NE(cell_seed(1, 8), cell_seed(1, 9));
  EXPECT_NE(cell_seed(1, 0), cell_seed(1, 1));
  EXPECT_NE(cell_seed(1, 8), cell_seed(2, 8));
  // Every density of a campaign has its own seed, and seeds fit in 53 bits (as the experiment
  // file's seed).
  std::set<std::uint64_t> seeds;
  for (int n = 0; n <= 30; ++n) {
    const std::uint64_t s = cell_seed(7000, n);
    EXPECT_LT(s, std::uint64_t{1} << 53);
    seeds.insert(s);
  }
  EXPECT_EQ(seeds.size(), 31u);
}

// The campaign is read through its key table, which also writes it: the resolved YAML, read
// again, is the same campaign (the same cells, checks and identity).
TEST(Campaign, ItsResolvedYamlReadsBackAsTheSameCampaign) {
  test::TempDir dir;
  const Campaign c = load_campaign(dir.write(
      "a.yaml", "episodes_per_cell: 5\n" +
                    two_by_two("checks:\n  - {policy: a, environment: mixed, cars: 8, metric: "
                               "mean_speed, min: 3}\n")));
  const std::string resolved = campaign_keys().yaml(c);
  const Campaign again = load_campaign(dir.write("again.yaml", resolved));
  EXPECT_EQ(cells_of(again), cells_of(c));
  EXPECT_EQ(campaign_key(again), campaign_key(c));
  EXPECT_EQ(campaign_keys().yaml(again), resolved);
  EXPECT_EQ(again.episodes_per_cell, 5);
  ASSERT_EQ(again.checks.size(), 1u);
  EXPECT_EQ(again.checks[0].metric, "mean_speed");
  EXPECT_EQ(again.checks[0].statistic, CheckStatistic::Lower);
  EXPECT_EQ(again.environments[1].policies[1], "random");
}

TEST(Campaign, KeyLeavesOutEpisodesPerCellAndChecksButNotTheSeed) {
  test::TempDir dir;
  const std::string checks =
      "checks:\n  - {policy: a, environment: mixed, cars: 8, metric: collision_rate, max: 40}\n";
  const auto base = campaign_key(load_campaign(dir.write("a.yaml", two_by_two())));
  const auto more = campaign_key(
      load_campaign(dir.write("b.yaml", "episodes_per_cell: 77\n" + two_by_two(checks))));
  EXPECT_EQ(more, base);
  const auto other_out = campaign_key(
      load_campaign(dir.write("c.yaml", "record: {out: x.db}\nname: other\n" + two_by_two())));
  EXPECT_EQ(other_out, base);
  const auto seed = campaign_key(load_campaign(dir.write("d.yaml", "seed: 2\n" + two_by_two())));
  EXPECT_NE(seed, base);
  const auto steps =
      campaign_key(load_campaign(dir.write("e.yaml", "episode_steps: 30\n" + two_by_two())));
  EXPECT_NE(steps, base);
  const auto soc =
      campaign_key(load_campaign(dir.write("f.yaml", "soc_start_pct: [20, 90]\n" + two_by_two())));
  EXPECT_NE(soc, base);
  // Another set of cells is another campaign.
  const auto fewer = campaign_key(load_campaign(dir.write(
      "g.yaml", head() + "cars: [0]\n"
                         "policies: {a: random, b: 'constant:maintain'}\n"
                         "environments:\n"
                         "  level0: {mix: {level0: 1, level1: 0, level2: 0}}\n"
                         "  mixed: {mix: {level0: 0.5, level1: 0.5, level2: 0}, policies: {level1: "
                         "random}}\n"
                         "cells:\n"
                         "  - {policies: [a, b], environments: [level0, mixed]}\n")));
  EXPECT_NE(fewer, base);
}

TEST(Campaign, CheckMetricNamesAreTheCheckableMetricsOfTheTable) {
  EXPECT_EQ(checkable_metric_names(),
            (std::vector<std::string>{"collision_rate", "collision_rate_filtered", "lane_changes",
                                      "mpge", "mean_speed", "merge_share"}));
}

// Issue 20: a policy under test with the safety add-on is a series of its own, named in cells and
// checks like any other; only it says so in the campaign's identity.
TEST(Campaign, APolicyWithTheAddOnIsASeriesOfItsOwn) {
  test::TempDir dir;
  const std::string body =
      "cars: [0]\n"
      "environments:\n"
      "  e: {mix: {level0: 1, level1: 0, level2: 0}}\n"
      "cells:\n"
      "  - {policies: [p, p+addon], environments: [e]}\n"
      "checks:\n"
      "  - {policy: p+addon, environment: e, cars: 0, metric: collision_rate, max: 50}\n";
  const Campaign c = load_campaign(dir.write(
      "a.yaml",
      head() + "policies: {p: fsm, p+addon: {policy: fsm, addon: return_to_lane}}\n" + body));
  ASSERT_EQ(c.policies.size(), 2u);
  EXPECT_EQ(c.policies[0].addon, EgoAddon::None);
  EXPECT_EQ(c.policies[1].spec, "fsm");
  EXPECT_EQ(c.policies[1].addon, EgoAddon::ReturnToLane);
  EXPECT_THAT(cells_of(c), ElementsAre(std::tuple{"p", "e", 0}, std::tuple{"p+addon", "e", 0}));
  EXPECT_EQ(c.checks.at(0).policy, "p+addon");
  // The identity is the resolved campaign: only the policy with the add-on says so.
  EXPECT_THAT(campaign_key(c), HasSubstr("  p+addon: {policy: fsm, addon: return_to_lane}\n"));
  EXPECT_THAT(campaign_key(c), HasSubstr("  p: fsm\n"));
  // addon: none is the plain policy.
  const Campaign d = load_campaign(dir.write(
      "b.yaml", head() + "policies: {p: fsm, p+addon: {policy: fsm, addon: none}}\n" + body));
  EXPECT_EQ(d.policies[1].addon, EgoAddon::None);

  EXPECT_THROW_MSG(
      load_campaign(dir.write("c.yaml", head() +
                                            "policies: {p: fsm, p+addon: {policy: fsm, "
                                            "addon: sometimes}}\n" +
                                            body)),
      InputError,
      AllOf(HasSubstr("c.yaml:"), HasSubstr("addon: expected 'none' or 'return_to_lane'")));
  EXPECT_THROW_MSG(load_campaign(dir.write("d.yaml", head() +
                                                         "policies: {p: fsm, p+addon: {addon: "
                                                         "return_to_lane}}\n" +
                                                         body)),
                   InputError, HasSubstr("policy: expected the policy"));
  EXPECT_THROW_MSG(load_campaign(dir.write("e.yaml", head() +
                                                         "policies: {p: fsm, p+addon: {policy: "
                                                         "fsm, filter: 1}}\n" +
                                                         body)),
                   InputError, HasSubstr("unknown key 'filter'"));
}

}  // namespace
}  // namespace ecosim
