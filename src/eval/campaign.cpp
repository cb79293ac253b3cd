#include "eval/campaign.hpp"

#include <algorithm>
#include <set>

#include "config/key_values.hpp"
#include "config/yaml_reader.hpp"
#include "driving/observation.hpp"
#include "experiment/experiment_config_keys.hpp"
#include "experiment/policy_factory.hpp"
#include "plan/command_inputs.hpp"
#include "util/errors.hpp"
#include "util/number_text.hpp"
#include "util/rng.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

const std::vector<std::string> kLevels = {"level0", "level1", "level2"};

// Fails unless `name` is one of `known` (the names defined in `section`).
void expect_name(const YamlReader& y, std::string_view key, const std::string& name,
                 const std::vector<std::string>& known, const std::string& section) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  y.fail(key, "a name from " + section + " (" + list + ")", "'" + name + "'");
}

std::vector<int> read_cars(const YamlReader& root) {
  std::vector<int> out;
  if (!root.has("cars")) {
    for (int n = 0; n <= 30; ++n) out.push_back(n);  // [paper] n_c = 0..30
    return out;
  }
  if (root.node()["cars"].IsMap()) {
    const YamlReader r = root.child("cars");
    r.expect_keys({"from", "to", "step"});
    const auto from = r.whole_number_in("from", 0, 200);
    const auto to = r.whole_number_in("to", from, 200);
    const auto step = r.has("step") ? r.whole_number_in("step", 1, 200) : 1;
    for (auto n = from; n <= to; n += step) out.push_back(static_cast<int>(n));
    return out;
  }
  for (auto n : root.whole_numbers_in("cars", 0, 200)) {
    if (std::find(out.begin(), out.end(), n) != out.end()) {
      root.fail("cars", "each density once", "n_c = " + std::to_string(n) + " twice");
    }
    out.push_back(static_cast<int>(n));
  }
  return out;
}

// A policy under test: its spec (`av_with_e: ../../policies/av_with_e.policy`), or a map with the
// spec and the ego's safety add-on (`av_with_e+addon: {policy: ..., addon: return_to_lane}`).
CampaignPolicy read_policy(const YamlReader& p, const std::string& name) {
  if (!p.node()[name].IsMap()) {
    const std::string spec = read_policy_spec(p, name, "");
    // Loaded now so that a missing or truncated file fails before any episode.
    if (spec != "fsm") make_policy(spec, 0, p.where(name));
    return {name, spec};
  }
  const YamlReader m = p.child(name);
  m.expect_keys({"policy", "addon"});
  if (!m.has("policy")) m.fail("policy", "the policy (as ego.policy takes it)", "none");
  CampaignPolicy out{name, read_policy_spec(m, "policy", "")};
  if (out.spec != "fsm") make_policy(out.spec, 0, m.where("policy"));
  if (m.has("addon") && read_choice(m, "addon", {"none", "return_to_lane"}) == 1) {
    out.addon = EgoAddon::ReturnToLane;
  }
  return out;
}

std::vector<CampaignPolicy> read_policies(const YamlReader& root) {
  const YamlReader p = root.child("policies");
  std::vector<CampaignPolicy> out;
  for (const std::string& name : p.keys()) out.push_back(read_policy(p, name));
  if (out.empty()) p.fail({}, "at least one policy under test", "none");
  return out;
}

std::vector<CampaignEnvironment> read_environments(const YamlReader& root) {
  const YamlReader envs = root.child("environments");
  std::vector<CampaignEnvironment> out;
  for (const std::string& name : envs.keys()) {
    const YamlReader e = envs.child(name);
    e.expect_keys({"mix", "policies"});
    CampaignEnvironment env;
    env.name = name;
    const std::vector<double> shares = read_shares(e, "mix", kLevels);
    if (shares.empty()) e.fail("mix", "the shares of level0, level1 and level2", "none");
    std::copy(shares.begin(), shares.end(), env.mix.begin());
    const YamlReader pol = e.child_or_empty("policies");
    pol.expect_keys(kLevels);
    for (std::size_t k = 0; k < 3; ++k) {
      env.policies[k] = read_policy_spec(pol, kLevels[k], "level0");
      if (env.mix[k] > 0 && env.policies[k] != "level0") {
        make_policy(env.policies[k], kLevelKObservations, pol.where(kLevels[k]));
      }
    }
    out.push_back(env);
  }
  if (out.empty()) envs.fail({}, "at least one traffic environment", "none");
  return out;
}

std::vector<std::string> names_of(const auto& v) {
  std::vector<std::string> out;
  for (const auto& x : v) out.push_back(x.name);
  return out;
}

std::vector<CampaignCell> read_cells(const YamlReader& root, const Campaign& c) {
  std::vector<CampaignCell> out;
  std::set<std::tuple<std::string, std::string, int>> seen;
  const auto policies = names_of(c.policies);
  const auto envs = names_of(c.environments);
  for (const YamlReader& item : root.items("cells")) {
    item.expect_keys({"policies", "environments"});
    const auto ps = item.strings("policies");
    const auto es = item.strings("environments");
    for (const auto& p : ps) expect_name(item, "policies", p, policies, "policies");
    for (const auto& e : es) expect_name(item, "environments", e, envs, "environments");
    for (const auto& p : ps) {
      for (const auto& e : es) {
        for (int n : c.cars) {
          if (seen.insert({p, e, n}).second) out.push_back({p, e, n});
        }
      }
    }
  }
  if (out.empty()) root.fail("cells", "at least one (policy, environment) pair", "none");
  return out;
}

CheckMetric read_metric(const YamlReader& y) {
  const std::vector<std::string> names = {"collision_rate", "collision_rate_filtered",
                                          "lane_changes", "mpge", "mean_speed"};
  return static_cast<CheckMetric>(read_choice(y, "metric", names));
}

std::vector<CampaignCheck> read_checks(const YamlReader& root, const Campaign& c) {
  std::vector<CampaignCheck> out;
  if (!root.has("checks")) return out;
  for (const YamlReader& y : root.items("checks")) {
    y.expect_keys({"name", "policy", "environment", "cars", "metric", "statistic", "max", "min"});
    CampaignCheck k;
    k.line = y.node().Mark().line + 1;
    k.policy = y.string("policy");
    expect_name(y, "policy", k.policy, names_of(c.policies), "policies");
    k.environment = y.string("environment");
    expect_name(y, "environment", k.environment, names_of(c.environments), "environments");
    k.cars = static_cast<int>(y.whole_number_in("cars", 0, 200));
    bool in_cells = false;
    for (const auto& cell : c.cells) {
      in_cells = in_cells || (cell.policy == k.policy && cell.environment == k.environment &&
                              cell.cars == k.cars);
    }
    if (!in_cells) y.fail("cars", "a cell the campaign runs", "no such cell");
    k.metric = read_metric(y);
    if (y.has("max")) k.max = y.number("max");
    if (y.has("min")) k.min = y.number("min");
    if (!k.max && !k.min) y.fail("max", "a bound (max, min or both)", "none");
    if (k.max && k.min && *k.min > *k.max) {  // no value could pass (issue 19)
      y.fail("min", "a value at most max (" + number_text(*k.max) + ")", number_text(*k.min));
    }
    // The cautious default: a maximum is compared with the interval's upper end, a minimum with
    // its lower end (the check passes only if the data exclude a violation).
    k.statistic = k.max ? CheckStatistic::Upper : CheckStatistic::Lower;
    if (y.has("statistic")) {
      k.statistic =
          static_cast<CheckStatistic>(read_choice(y, "statistic", {"estimate", "lower", "upper"}));
    }
    k.name = y.string_or("name", k.policy + " vs " + k.environment + " at n_c = " +
                                     std::to_string(k.cars) + ": " + check_metric_name(k.metric));
    out.push_back(k);
  }
  return out;
}

}  // namespace

const char* check_metric_name(CheckMetric m) {
  switch (m) {
    case CheckMetric::CollisionRate:
      return "collision_rate";
    case CheckMetric::CollisionRateFiltered:
      return "collision_rate_filtered";
    case CheckMetric::LaneChanges:
      return "lane_changes";
    case CheckMetric::Mpge:
      return "mpge";
    case CheckMetric::MeanSpeed:
      return "mean_speed";
  }
  return "?";
}

Campaign load_campaign(const std::filesystem::path& path) {
  const YamlReader root = YamlReader::load_file(path);
  root.expect_keys({"name", "scenario", "experiment", "seed", "episodes_per_cell", "episode_steps",
                    "soc_start_pct", "cars", "policies", "environments", "cells", "checks",
                    "record"});
  Campaign c;
  c.file = path;
  c.name = root.string_or("name", path.stem().string());
  const std::filesystem::path scenario = root.file_path("scenario");
  c.base = load_run_config(
      scenario, root.has("experiment") ? root.file_path("experiment") : std::filesystem::path{});
  c.seed =
      static_cast<std::uint64_t>(root.has("seed") ? root.whole_number_in("seed", 0, kMaxSeed) : 1);
  if (root.has("episodes_per_cell")) {
    c.episodes_per_cell = static_cast<int>(root.whole_number_in("episodes_per_cell", 1, kMaxCount));
  }
  if (root.has("episode_steps")) {
    c.episode_steps = static_cast<int>(root.whole_number_in("episode_steps", 1, kMaxEpisodeSteps));
  }
  std::tie(c.soc_start_min_pct, c.soc_start_max_pct) =
      root.range_or("soc_start_pct", 0, 100, {c.soc_start_min_pct, c.soc_start_max_pct});
  c.cars = read_cars(root);
  c.policies = read_policies(root);
  c.environments = read_environments(root);
  c.cells = read_cells(root, c);
  c.checks = read_checks(root, c);
  const YamlReader rec = root.child_or_empty("record");
  rec.expect_keys({"steps", "out"});
  if (rec.has("steps")) {
    c.record_steps =
        read_choice(rec, "steps", {"all", "none"}) == 0 ? RecordSteps::All : RecordSteps::None;
  }
  if (rec.has("out")) c.out = rec.file_path("out");
  return c;
}

std::uint64_t cell_seed(std::uint64_t campaign_seed, int cars) {
  Rng r = Rng::for_stream(campaign_seed, static_cast<std::uint64_t>(cars));
  return r.next() >> 11;  // 53 bits: a seed the experiment file could also hold
}

std::string campaign_key(const Campaign& c) {
  std::string k;
  k += "seed " + std::to_string(c.seed) + "\n";
  k += "episode_steps " + std::to_string(c.episode_steps) + "\n";
  k += "soc " + number_text(c.soc_start_min_pct) + " " + number_text(c.soc_start_max_pct) + "\n";
  k += "scenario " + c.base.sumocfg.string() + "\n";
  k += "experiment " + c.base.file.string() + "\n";
  for (const auto& p : c.policies) {
    // Only a policy with the add-on says so: campaigns without it keep their keys.
    k += "policy " + p.name + " " + p.spec +
         (p.addon == EgoAddon::ReturnToLane ? " addon return_to_lane" : "") + "\n";
  }
  for (const auto& e : c.environments) {
    k += "environment " + e.name;
    for (std::size_t i = 0; i < 3; ++i) {
      k += ' ';
      k += number_text(e.mix[i]);
      k += ' ';
      k += e.policies[i];
    }
    k += "\n";
  }
  for (const auto& cell : c.cells) {
    k += "cell " + cell.policy + " " + cell.environment + " " + std::to_string(cell.cars) + "\n";
  }
  return k;
}

}  // namespace ecosim
