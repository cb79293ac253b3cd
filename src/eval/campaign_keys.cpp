#include "eval/campaign_keys.hpp"

#include "eval/campaign_sections.hpp"
#include "plan/command_inputs.hpp"
#include "util/whole_numbers.hpp"

namespace ecosim {
namespace {

using Table = KeyTable<Campaign>;

// The structured keys are read and written by campaign_sections.hpp.
Table make_campaign_keys() {
  Table t;
  t.string("name", ECOSIM_FIELD(name), "the campaign's name in the database and the report");
  t.path("scenario", ECOSIM_FIELD(scenario), "the .sumocfg").required = true;
  t.path("experiment", ECOSIM_FIELD(experiment),
         "the experiment file every cell starts from (default: experiment.yaml beside the "
         "scenario)");
  t.whole("seed", 0, kMaxSeed, ECOSIM_FIELD(seed), "the campaign seed; cell seeds derive from it");
  t.whole("episodes_per_cell", 1, kMaxCount, ECOSIM_FIELD(episodes_per_cell),
          "episodes in every cell");
  t.whole("episode_steps", 1, kMaxEpisodeSteps, ECOSIM_FIELD(episode_steps),
          "1-s decisions per episode");
  t.range("soc_start_pct", 0, 100, ECOSIM_FIELD(soc_start_min_pct), ECOSIM_FIELD(soc_start_max_pct),
          "the ego's SOC at the start, uniform");
  t.custom("cars", "a list of whole numbers in [0, 200] or {from, to, step}", "the densities n_c",
           read_campaign_cars, write_campaign_cars);
  t.custom("policies", "a map of name: policy or name: {policy, addon}", "the policies under test",
           read_campaign_policies, write_campaign_policies)
      .required = true;
  t.custom("environments", "a map of name: {mix, policies}", "the traffic environments",
           read_campaign_environments, write_campaign_environments)
      .required = true;
  t.custom("cells", "a list of {policies: [...], environments: [...]}",
           "the (policy, environment) pairs run at every density", read_campaign_cells,
           write_campaign_cells)
      .required = true;
  t.custom("checks", "a list of checks", "policy gates", read_campaign_checks,
           write_campaign_checks)
      .written = [](const Campaign& c) { return !c.checks.empty(); };
  t.choice<RecordSteps>("record.steps", {{"all", RecordSteps::All}, {"none", RecordSteps::None}},
                        ECOSIM_FIELD(record_steps), "per-step rows of every vehicle");
  t.path("record.out", ECOSIM_FIELD(out), "the results database");
  // The base experiment, once the scenario and the experiment file are known; its path resolved,
  // so that the resolved YAML names the file every cell starts from.
  t.check([](const YamlReader&, Campaign& c) {
    c.base = load_run_config(c.scenario, c.experiment);
    c.experiment = c.base.file;
  });
  return t;
}

}  // namespace

const KeyTable<Campaign>& campaign_keys() {
  static const Table table = make_campaign_keys();
  return table;
}

}  // namespace ecosim
