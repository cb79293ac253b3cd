#pragma once
// One episode of the co-simulation: every step reads every vehicle, builds its observation, lets
// its policy choose within the masks, commands the traffic, steps it, detects collisions (and
// cross-checks SUMO's report), runs the ego's powertrain on its commanded speed, and computes the
// ego's reward.
#include <memory>
#include <optional>
#include <vector>

#include "driving/collisions.hpp"
#include "driving/reward.hpp"
#include "experiment/episode_setup.hpp"
#include "policy/fsm_controller.hpp"
#include "policy/policy.hpp"
#include "powertrain/bev_powertrain.hpp"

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
  double speed_mps;  // commanded, reached by SUMO exactly
  BevStepSignals powertrain;
  RewardComponents reward;
};

struct CollisionRow {
  int step;
  int a, b;  // vehicle indices, a < b; the ego is 0
  CollisionKind kind;
  int lane;
  bool sumo_reported;
};

struct EpisodeResult {
  EpisodeSpec spec;
  int steps = 0;  // decisions taken (fewer than configured after an ego collision)
  double soc_end_pct = 0;
  double distance_m = 0, energy_j = 0;
  double mean_speed_mps = 0;
  int ego_lane_changes = 0;
  int lane_changes_total = 0;  // all vehicles
  std::optional<int> ego_collision_step;
  std::optional<CollisionKind> ego_collision_kind;
  int collisions = 0;
  int sumo_only_collisions = 0;  // SUMO reported a pair our geometry did not (cross-check)
  bool fsm = false;              // the ego drove with the FSM controller
  std::array<int, kFsmModes> fsm_mode_steps{};  // steps in A, C, L, R, P
  PowertrainDiagnostics diagnostics;
  RewardComponents reward_sum;
  std::vector<VehicleStepRow> vehicle_steps;  // when recorded
  std::vector<EgoStepRow> ego_steps;          // when recorded
  std::vector<CollisionRow> collision_rows;   // always
};

// Told of every ego decision and its reward, e.g. by a learner.
class EgoStepListener {
 public:
  virtual ~EgoStepListener() = default;
  virtual void on_ego_step(std::uint32_t observation, Action action, const RewardComponents& r) = 0;
};

struct EpisodePolicies {
  std::shared_ptr<const Policy> ego;
  std::shared_ptr<FsmController> ego_fsm;  // if set, the ego drives with it instead of `ego`
  std::array<std::shared_ptr<const Policy>, 3> level;  // by driver level
};

class EpisodeRunner {
 public:
  EpisodeRunner(Traffic& traffic, const ExperimentConfig& config, const BevParams& vehicle,
                EpisodePolicies policies);

  // Runs the episode; `rng` continues the stream that drew `spec`.
  EpisodeResult run(const EpisodeSpec& spec, Rng& rng, bool record_steps,
                    EgoStepListener* listener = nullptr);

 private:
  void record_vehicles(EpisodeResult& out, int step);

  Traffic& traffic_;
  const ExperimentConfig& config_;
  const BevParams& vehicle_;
  EpisodePolicies policies_;
  // Per-vehicle working arrays, reused across steps and episodes.
  std::vector<VehicleState> now_, before_;
  std::vector<char> active_;
  std::vector<Action> action_;
  std::vector<double> cmd_speed_;
  std::vector<const Policy*> policy_of_;
};

}  // namespace ecosim
