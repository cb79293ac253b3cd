#include "eval/campaign_sections.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include "config/key_values.hpp"
#include "driving/observation.hpp"
#include "experiment/experiment_config_keys.hpp"
#include "experiment/policy_factory.hpp"
#include "results/cell_metric_table.hpp"
#include "util/number_text.hpp"

namespace ecosim {
namespace {

const std::vector<std::string> kStatistics = {"estimate", "lower", "upper"};

const std::vector<std::string> kLevels = {"level0", "level1", "level2"};

// Fails unless `name` is one of `known` (the names defined in `section`).
void expect_name(const YamlReader& y, std::string_view key, const std::string& name,
                 const std::vector<std::string>& known, const std::string& section) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  y.fail(key, "a name from " + section + " (" + list + ")", "'" + name + "'");
}

std::vector<int> read_cars(const YamlReader& root, std::string_view key) {
  std::vector<int> out;
  if (root.node()[std::string(key)].IsMap()) {
    const YamlReader r = root.child(key);
    r.expect_keys({"from", "to", "step"});
    const auto from = r.whole_number_in("from", 0, 200);
    const auto to = r.whole_number_in("to", from, 200);
    const auto step = r.has("step") ? r.whole_number_in("step", 1, 200) : 1;
    for (auto n = from; n <= to; n += step) out.push_back(static_cast<int>(n));
    return out;
  }
  for (auto n : root.whole_numbers_in(key, 0, 200)) {
    if (std::find(out.begin(), out.end(), n) != out.end()) {
      root.fail(key, "each density once", "n_c = " + std::to_string(n) + " twice");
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

std::vector<CampaignPolicy> read_policies(const YamlReader& root, std::string_view key) {
  const YamlReader p = root.child(key);
  std::vector<CampaignPolicy> out;
  for (const std::string& name : p.keys()) out.push_back(read_policy(p, name));
  if (out.empty()) p.fail({}, "at least one policy under test", "none");
  return out;
}

std::vector<CampaignEnvironment> read_environments(const YamlReader& root, std::string_view key) {
  const YamlReader envs = root.child(key);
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

std::vector<CampaignCell> read_cells(const YamlReader& root, std::string_view key,
                                     const Campaign& c) {
  std::vector<CampaignCell> out;
  std::set<std::tuple<std::string, std::string, int>> seen;
  const auto policies = names_of(c.policies);
  const auto envs = names_of(c.environments);
  for (const YamlReader& item : root.items(key)) {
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
  if (out.empty()) root.fail(key, "at least one (policy, environment) pair", "none");
  return out;
}

std::string read_metric(const YamlReader& y) {
  const std::vector<std::string> names = checkable_metric_names();
  return names[read_choice(y, "metric", names)];
}

std::vector<CampaignCheck> read_checks(const YamlReader& root, std::string_view key,
                                       const Campaign& c) {
  std::vector<CampaignCheck> out;
  for (const YamlReader& y : root.items(key)) {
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
      k.statistic = static_cast<CheckStatistic>(read_choice(y, "statistic", kStatistics));
    }
    k.name = y.string_or("name", k.policy + " vs " + k.environment +
                                     " at n_c = " + std::to_string(k.cars) + ": " + k.metric);
    out.push_back(k);
  }
  return out;
}

}  // namespace

void read_campaign_cars(const YamlReader& s, std::string_view key, Campaign& c) {
  c.cars = read_cars(s, key);
}
void read_campaign_policies(const YamlReader& s, std::string_view key, Campaign& c) {
  c.policies = read_policies(s, key);
}
void read_campaign_environments(const YamlReader& s, std::string_view key, Campaign& c) {
  c.environments = read_environments(s, key);
}
void read_campaign_cells(const YamlReader& s, std::string_view key, Campaign& c) {
  c.cells = read_cells(s, key, c);
}
void read_campaign_checks(const YamlReader& s, std::string_view key, Campaign& c) {
  c.checks = read_checks(s, key, c);
}

void write_campaign_cars(YAML::Emitter& e, const Campaign& c) { e << YAML::Flow << c.cars; }

void write_campaign_policies(YAML::Emitter& e, const Campaign& c) {
  e << YAML::BeginMap;
  for (const CampaignPolicy& p : c.policies) {
    e << YAML::Key << p.name << YAML::Value;
    if (p.addon == EgoAddon::None) {
      e << p.spec;
    } else {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "policy" << YAML::Value << p.spec
        << YAML::Key << "addon" << YAML::Value << "return_to_lane" << YAML::EndMap;
    }
  }
  e << YAML::EndMap;
}

void write_campaign_environments(YAML::Emitter& e, const Campaign& c) {
  e << YAML::BeginMap;
  for (const CampaignEnvironment& env : c.environments) {
    e << YAML::Key << env.name << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "mix" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (std::size_t k = 0; k < 3; ++k) e << YAML::Key << kLevels[k] << YAML::Value << env.mix[k];
    e << YAML::EndMap << YAML::Key << "policies" << YAML::Value << YAML::BeginMap;
    for (std::size_t k = 0; k < 3; ++k) {
      e << YAML::Key << kLevels[k] << YAML::Value << env.policies[k];
    }
    e << YAML::EndMap << YAML::EndMap;
  }
  e << YAML::EndMap;
}

void write_campaign_cells(YAML::Emitter& e, const Campaign& c) {
  e << YAML::BeginSeq;
  std::set<std::pair<std::string, std::string>> seen;
  for (const CampaignCell& cell : c.cells) {
    if (!seen.insert({cell.policy, cell.environment}).second) continue;
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "policies" << YAML::Value
      << std::vector<std::string>{cell.policy} << YAML::Key << "environments" << YAML::Value
      << std::vector<std::string>{cell.environment} << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

void write_campaign_checks(YAML::Emitter& e, const Campaign& c) {
  e << YAML::BeginSeq;
  for (const CampaignCheck& k : c.checks) {
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << k.name;
    e << YAML::Key << "policy" << YAML::Value << k.policy;
    e << YAML::Key << "environment" << YAML::Value << k.environment;
    e << YAML::Key << "cars" << YAML::Value << k.cars;
    e << YAML::Key << "metric" << YAML::Value << k.metric;
    e << YAML::Key << "statistic" << YAML::Value
      << kStatistics[static_cast<std::size_t>(k.statistic)];
    if (k.max) e << YAML::Key << "max" << YAML::Value << *k.max;
    if (k.min) e << YAML::Key << "min" << YAML::Value << *k.min;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

}  // namespace ecosim
