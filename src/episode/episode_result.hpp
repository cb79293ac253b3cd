#pragma once
// What one episode produced: its summary, and when recorded every vehicle at every step and the
// ego's powertrain and reward at every step; its collisions always.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "driving/collisions.hpp"
#include "driving/problem_scenarios.hpp"
#include "driving/reward.hpp"
#include "episode/collision_anatomy.hpp"
#include "experiment/episode_setup.hpp"
#include "policy/fsm_controller.hpp"
#include "policy/policy.hpp"
#include "powertrain/bev_powertrain.hpp"
#include "powertrain/traction_limit.hpp"

namespace ecosim {

struct VehicleStepRow {
  int step;  // 0 = the start, k = after the k-th decision
  int vehicle;
  double x, y, angle;
  std::string edge;
  int lane;
  double s, speed;
  int action;  // the action that led here; -1 at step 0
};

struct EgoStepRow {
  int step;  // 1..steps
  int action;
  double speed_mps;          // reached: the command limited to what the powertrain can deliver
  double commanded_mps;      // the driver's command (the action's speed), before the limit
  std::int64_t observation;  // the one the action was chosen on, -1 if the driver has none
  PolicySource source;       // a tabular policy's row or its fallback
  double probability;        // of the action; NaN if not known
  BevStepSignals powertrain;
  RewardComponents reward;
  std::optional<FsmTrace> fsm;  // what the FSM ego evaluated (FsmDriver only)
};

struct CollisionRow {
  int step;
  int a, b;  // vehicle indices, a < b; the ego is 0
  CollisionKind kind;
  int lane;
  bool sumo_reported;
  // For ego collisions (a == 0): which of the paper's problem scenarios it is (spec section 7),
  // and its anatomy (issue 32).
  std::optional<ProblemScenario> scenario;
  std::optional<CollisionAnatomy> anatomy;
};

// A car's battery energy over its episode (issue 23): from its commanded speed on its level's
// powertrain, as the ego's; a car removed after a collision counts until its removal step.
struct CarEnergy {
  int level = 0;  // 0, 1 or 2
  double distance_m = 0, energy_j = 0;
  std::optional<int> removed_step;  // the step of its collision, if it left the episode
};

struct EpisodeResult {
  EpisodeSpec spec;
  int steps = 0;  // decisions taken (fewer than configured after an ego collision)
  double soc_end_pct = 0;
  double distance_m = 0, energy_j = 0;
  double mean_speed_mps = 0;
  // 1/2 M (v_end^2 - v_start^2) of the ego from its start speed to its last commanded speed: what
  // a change of speed over the episode put into (or took from) the ego's kinetic energy.
  double kinetic_energy_change_j = 0;
  int ego_lane_changes = 0;
  int ego_addon_aborts = 0;    // lane changes the safety add-on gave up (0 without it)
  int lane_changes_total = 0;  // all vehicles
  std::optional<int> ego_collision_step;
  std::optional<CollisionKind> ego_collision_kind;
  int collisions = 0;
  int sumo_only_collisions = 0;  // SUMO reported a pair our geometry did not (cross-check)
  bool fsm = false;              // the ego's driver reported modes (the FSM)
  std::array<int, kFsmModes> fsm_mode_steps{};  // steps in A, C, L, R, P
  PowertrainDiagnostics diagnostics;
  // The traction limit's cuts (kinematics.powertrain_limit): the ego's, and every car's summed.
  LimitCounts ego_limit, cars_limit;
  // Steps whose battery energy fell short of the wheels' work (spec section 8's balance): the
  // ego's, and the cars' summed over cars (counted with the fleet's energy only).
  int ego_balance_violations = 0;
  int cars_balance_violations = 0;
  RewardComponents reward_sum;
  std::vector<VehicleStepRow> vehicle_steps;  // when recorded
  std::vector<EgoStepRow> ego_steps;          // when recorded
  std::vector<CollisionRow> collision_rows;   // always
  // Car i (vehicle i + 1), when the plan counts the fleet's energy (fleet_counted).
  bool fleet_counted = false;
  std::vector<CarEnergy> car_energy;
};

}  // namespace ecosim
