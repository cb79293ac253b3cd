#pragma once
// What every driver does each step: from what it sees, a command (speed for the coming step, lane
// at its end, and the action it counts as). Tabular and rule policies and the FSM controller are
// all drivers; the episode loop knows no other kind.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "driving/actions.hpp"
#include "driving/neighbours.hpp"
#include "driving/observation.hpp"
#include "policy/fsm_controller.hpp"
#include "policy/policy.hpp"

namespace ecosim {

// Every vehicle's state at the start of the step, for a driver that looks beyond its five
// neighbours (the safety add-on, return_to_lane_driver.hpp). Given to the ego only.
struct SceneView {
  const std::vector<VehicleState>& states;
  const std::vector<char>& active;  // vehicles in the simulation
  int self;                         // the driver's index in states
  const RingRoad& road;
  double vehicle_length_m;
};

// What a driver sees at the start of a step.
struct DriverView {
  const NeighbourScan& scan;
  const VehicleState& self;
  int lanes;
  double soc_pct;   // the ego's battery; unused by level-k drivers
  ActionMask mask;  // the actions allowed now (spec section 2)
  const Kinematics& kinematics;
  const ObservationParams& observation;
  const SceneView* scene = nullptr;  // the ego's; none for traffic cars
};

struct DriverCommand {
  double speed_mps;
  int lane;
  Action action;               // the action taken, or for the FSM the nearest of the seven
  int mode = -1;               // the FSM's mode (FsmMode), -1 for other drivers
  std::int64_t observed = -1;  // the observation index the action was chosen on, -1 if none
  // Of the action; NaN: none (the FSM, and level-k traffic, whose choices are not recorded).
  double probability = std::numeric_limits<double>::quiet_NaN();
  PolicySource source = PolicySource::None;
  bool addon_abort = false;       // the safety add-on cancelled or took back a lane change
  std::optional<FsmTrace> fsm{};  // the FSM's conditions and accelerations (FsmDriver only)
};

class Driver {
 public:
  virtual ~Driver() = default;
  virtual void begin_episode() {}
  virtual DriverCommand decide(const DriverView& v, Rng& rng) = 0;
  // True if commands carry a mode (the FSM), whose steps per mode are then stored.
  virtual bool reports_modes() const { return false; }
};

// A Policy driving the ego or a traffic car. The ego sees the AV observation (13: its speed and SOC
// too; a policy of 11 observations uses the first 11) and reports the probability of its action;
// a traffic car sees the level-k observation (11) and skips the probability (the per-step loop
// runs it for every car, and only the ego's choices are recorded). Stateless: one instance may
// drive any number of vehicles.
class PolicyDriver final : public Driver {
 public:
  PolicyDriver(std::shared_ptr<const Policy> policy, bool ego)
      : policy_(std::move(policy)), ego_(ego) {}
  DriverCommand decide(const DriverView& v, Rng& rng) override;

 private:
  std::shared_ptr<const Policy> policy_;
  bool ego_;
};

// The observation a driver on the AV (or level-k) observation space sees, with the policy's count.
Observation driver_observation(const DriverView& v, bool av, int count);

// The command that carries out action `a` (one of the seven) chosen on `observed`.
DriverCommand action_command(const DriverView& v, Action a, const Observation& observed,
                             double probability, PolicySource source);

// The FSM benchmark controller (spec section 4): continuous acceleration, clamped to the speed
// bounds; its nearest action is what is recorded and rewarded.
class FsmDriver final : public Driver {
 public:
  void begin_episode() override { fsm_.reset(); }
  DriverCommand decide(const DriverView& v, Rng& rng) override;
  bool reports_modes() const override { return true; }

 private:
  FsmController fsm_;
};

}  // namespace ecosim
