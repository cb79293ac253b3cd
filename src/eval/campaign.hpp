#pragma once
// A campaign (docs/campaign-file.md): the paper's evaluation design (spec section 7, Algorithm 2)
// as one YAML file. It names the policies under test, the traffic environments, the densities n_c,
// the episodes per cell, and which (policy, environment) pairs to run at every density; each cell
// (policy, environment, n_c) becomes one run of the results database. Optional checks turn the
// campaign into a policy gate for CI.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/experiment_config.hpp"

namespace ecosim {

struct CampaignPolicy {
  std::string name;                 // as in the report, e.g. av_with_e
  std::string spec;                 // what ego.policy takes: level0, fsm, a policy file, ...
  EgoAddon addon = EgoAddon::None;  // ego.addon: a series of its own, e.g. av_with_e+addon
};

struct CampaignEnvironment {
  std::string name;                       // e.g. mix, level0
  std::array<double, 3> mix{};            // level-0/1/2 shares
  std::array<std::string, 3> policies{};  // the level policies
};

// Which number of the metric is compared: its estimate or an end of its 95 % interval.
enum class CheckStatistic { Estimate, Lower, Upper };

struct CampaignCheck {
  std::string name;
  std::string policy, environment;
  int cars = 0;
  std::string metric = "collision_rate";  // a checkable metric of results/cell_metric_table.hpp
  CheckStatistic statistic = CheckStatistic::Upper;
  std::optional<double> max, min;  // at least one
  int line = 0;                    // in the campaign file, for messages
};

struct CampaignCell {
  std::string policy, environment;
  int cars = 0;
};

struct Campaign {
  std::filesystem::path file;
  std::string name;  // default: the file's stem
  std::filesystem::path scenario,
      experiment;         // as given (experiment: the one `base` was read from)
  ExperimentConfig base;  // the experiment file's keys (kinematics, reward, vehicle, ...)
  std::uint64_t seed = 1;
  int episodes_per_cell = 10000;                          // [paper]
  int episode_steps = 200;                                // [paper]
  double soc_start_min_pct = 15, soc_start_max_pct = 90;  // [paper]
  std::vector<int> cars;                                  // the densities, default 0..30 [paper]
  std::vector<CampaignPolicy> policies;
  std::vector<CampaignEnvironment> environments;
  std::vector<CampaignCell> cells;  // in run order: by pair as listed, then by density
  std::vector<CampaignCheck> checks;
  RecordSteps record_steps = RecordSteps::None;
  std::filesystem::path out;
};

// Reads and checks the file through its key table (campaign_keys.hpp); every error names the
// file, line and key.
Campaign load_campaign(const std::filesystem::path& path);

// The seed of every cell at density n_c, whatever its policy or environment: episode k of any two
// cells with the same n_c draws the same placements, speeds and SOC (common random numbers).
std::uint64_t cell_seed(std::uint64_t campaign_seed, int cars);

// The campaign's identity: its resolved YAML (campaign_keys.hpp) without name, episodes_per_cell,
// checks and out (a rerun with more episodes continues it).
std::string campaign_key(const Campaign& c);

}  // namespace ecosim
