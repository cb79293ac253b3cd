#pragma once
// The plan: everything a command resolves once before it runs an episode (the configuration with
// its command-line overrides, the vehicle, the drivers' policies, the run record and its identity,
// the seed), in one value that does not change while the command works. `run`, `train` and
// `eval` make theirs with make_plan and hand it to the episode loop (src/episode).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "config/vehicle_file.hpp"
#include "experiment/experiment_config.hpp"
#include "plan/input_cache.hpp"
#include "plan/run_record.hpp"
#include "policy/policy.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

// Who drives the ego.
enum class EgoKind {
  Policy,   // a Policy (built-in or a policy file) on the 13 AV observations
  Fsm,      // the FSM benchmark controller
  Learner,  // the learner being trained (src/training supplies the driver)
};

struct Plan {
  ExperimentConfig config;  // resolved: overrides applied, checked
  BevParams vehicle;        // the ego's powertrain
  // The cars' powertrains by level (config.fleet_vehicle, or the ego's), when something needs them:
  // the fleet's energy or the cars' traction limit; none: the ego's for every level (also in plans
  // made by hand in tests).
  std::optional<std::array<BevParams, 3>> level_vehicle;
  // The cars' energy is counted (config.fleet_energy; never in training, which stores no episode).
  bool fleet_energy = false;
  EgoKind ego = EgoKind::Policy;
  std::shared_ptr<const Policy> ego_policy;                   // for EgoKind::Policy
  std::array<std::shared_ptr<const Policy>, 3> level_policy;  // by driver level
  RunRecord run;  // kind, configuration text, inputs, identity, seed
  // False (run, train): every driver of an episode draws from the one stream that drew the
  // episode, in vehicle order. True (eval): after the episode is drawn, vehicle i draws from its
  // own stream, so that the traffic's random numbers do not depend on how many the ego's policy
  // uses (common random numbers across the policies under test).
  bool vehicle_streams = false;
};

// Command-line values that replace configuration keys.
struct ConfigOverrides {
  std::optional<int> episodes;
  std::optional<std::uint64_t> seed;
  std::optional<std::filesystem::path> out;
  std::optional<std::pair<int, int>> cars;  // n_c range
  std::optional<int> episode_steps;
  std::optional<RecordSteps> record;
  std::optional<std::string> ego_policy;
  std::optional<EgoAddon> ego_addon;
  // A campaign's cell (src/eval) also sets the traffic and the ego's start; its policy specs are
  // resolved against the campaign file already.
  std::optional<std::array<double, 3>> mix;
  std::optional<std::array<std::string, 3>> level_policies;
  std::optional<std::pair<double, double>> soc_start_pct;
};

struct PlanRequest {
  RunKind kind = RunKind::Run;  // the run row's kind
  ExperimentConfig config;      // as read from the file
  std::string config_role;      // the role of that file among the run's inputs
  ConfigOverrides overrides;
  bool ego_learns = false;       // train: the ego is the learner
  bool vehicle_streams = false;  // Plan::vehicle_streams; part of the run's identity when true
  // The resolved configuration text stored with the run; default resolved_config_yaml. The
  // identity is this text of the configuration without `episodes` and `out` (a rerun with more
  // episodes or into another database continues the run) and the fingerprints of the inputs.
  std::function<std::string(const ExperimentConfig&)> resolved_yaml;
  std::string command_line;
  // Where to read the files from; none: read them for this plan alone. A command that makes many
  // plans from the same files passes one cache to all of them (input_cache.hpp).
  InputCache* inputs = nullptr;
  // The simulator's version for the run row (e.g. "SUMO 1.15.0", from SumoTraffic::version());
  // none: a run without SUMO. Given by the command, so that the plan layer needs no libsumo.
  std::optional<std::string> sumo_version;
};

// What the simulator needs to start for this plan (a TrafficFactory's argument), or for a
// configuration that has no plan of its own (a campaign's one simulator for all its cells).
TrafficRequest traffic_request(const ExperimentConfig& config);
inline TrafficRequest traffic_request(const Plan& plan) { return traffic_request(plan.config); }

// Applies the overrides, checks the configuration, loads the vehicle and every policy, reads the
// scenario files, and fills the run record. Throws InputError naming the file and key at fault.
Plan make_plan(PlanRequest request);

}  // namespace ecosim
