#pragma once
// The one episode loop of ecosim. Every step it reads every vehicle, lets its driver command it
// from the same snapshot, steps the traffic, detects collisions (and cross-checks the simulator's
// report), runs the ego's powertrain on the speed it reached and computes the ego's reward; other
// colliding cars leave, an ego collision ends the episode. `run`, `train` and `eval` all run their
// episodes here and differ only in their sinks.
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "episode/episode_sink.hpp"
#include "plan/plan.hpp"
#include "policy/driver.hpp"
#include "powertrain/motor_step_cache.hpp"
#include "powertrain/traction_limit.hpp"
#include "traffic/traffic.hpp"

namespace ecosim {

class EpisodeLoop {
 public:
  // `plan` and `ego` must outlive the loop. Level-k cars drive with the plan's level policies.
  EpisodeLoop(Traffic& traffic, const Plan& plan, Driver& ego);
  // The same with the level-k cars driven by `level_drivers` (by level; they must outlive the
  // loop) instead of the plan's policies: for tests whose cars follow a given speed trace.
  EpisodeLoop(Traffic& traffic, const Plan& plan, Driver& ego,
              const std::array<Driver*, 3>& level_drivers);

  // Runs one episode; `rng` continues the stream that drew `spec` (and, with the plan's
  // vehicle_streams, seeds each vehicle's own stream). The result also goes to `sink`.
  // It is begin, step until false, finish: a caller that acts between decisions (an environment
  // stepped from Python, say) calls them itself and gets the same episode.
  EpisodeResult run(const EpisodeSpec& spec, Rng& rng, EpisodeSink& sink);

  // Starts an episode (the vehicles placed, the ego's battery at the spec's SOC). `rng` and `sink`
  // must outlive it.
  void begin(const EpisodeSpec& spec, Rng& rng, EpisodeSink& sink);
  // One decision of every vehicle and one step of the traffic; false once the episode is over
  // (an ego collision, or its last step), true while there are decisions left.
  bool step();
  // Ends the episode begun: its result, also told to the sink.
  EpisodeResult finish();
  // The episode so far (steps, reward sums, collisions; the step rows if the sink wants them).
  const EpisodeResult& current() const { return out_; }
  // The ego's battery now: SOC, E_batt and distance since the episode began.
  const BevState& battery() const { return battery_; }
  // What the ego's driver will be shown at the next step: `fn(view)` is called with the view
  // command_all builds for vehicle 0 (its neighbours, mask, SOC, the scene).
  void with_ego_view(const std::function<void(const DriverView&)>& fn) const;
  // The stream the ego's driver decides with this episode: the episode's, or with
  // Plan::vehicle_streams the ego's own (as `ecosim eval`'s cells draw).
  Rng& ego_decision_rng() { return plan_.vehicle_streams ? vehicle_rng_.at(0) : *rng_; }

 private:
  void start(const EpisodeSpec& spec, EpisodeResult& out, bool record);
  void command_all(EpisodeResult& out, Rng& rng);
  double reachable(std::size_t i, double v0, double v1, EpisodeResult& out) const;
  const BevParams& car_vehicle(int level) const;
  bool settle_collisions(int t, EpisodeResult& out);  // true if the ego collided
  CollisionAnatomy anatomy_of(int t, const Collision& c) const;
  const RewardComponents& ego_energy_and_reward(int t, bool ego_hit, EpisodeResult& out,
                                                bool record);
  void count_fleet_energy();
  void note_removals(int t);
  void remove_collided();
  void record_vehicles(EpisodeResult& out, int step);

  Traffic& traffic_;
  const Plan& plan_;
  Driver& ego_;
  std::array<std::unique_ptr<Driver>, 3> own_level_;  // the plan's policies' drivers
  std::array<Driver*, 3> level_{};                    // who drives each level
  // Per-vehicle working state, reused across steps and episodes.
  std::vector<VehicleState> now_, before_, prev_before_;
  std::vector<char> active_;
  std::vector<DriverCommand> command_;
  std::vector<Driver*> driver_;
  std::vector<Rng> vehicle_rng_;         // with vehicle_streams: vehicle i's stream, this episode
  std::vector<LaneChangeStart> change_;  // vehicle i's last lane change this episode
  std::vector<NeighbourScan> scans_;     // of every vehicle, this step
  std::vector<Collision> found_;
  std::vector<std::pair<int, int>> sumo_only_;  // pairs only SUMO reported, this episode
  // The traction limit of the ego (0) and of each level's cars (1 + level), where it applies.
  std::array<TractionLimit, 4> limit_;
  bool limit_ego_ = false, limit_cars_ = false;
  double ego_wanted_mps_ = 0;  // the ego's driver's command this step, before the limit
  BevState battery_;
  std::vector<BevState> car_battery_;      // vehicle i's, with the plan's fleet_energy (0: unused)
  std::vector<MotorStepCache> car_motor_;  // and the motor side of its last step
  std::vector<int> removed_step_;          // vehicle i's removal step, or -1
  PowertrainDiagnostics fleet_diagnostics_;  // bev_step counts into it; not stored (yet)
  RewardComponents reward_;
  // The episode under way (begin .. finish).
  EpisodeResult out_;
  Rng* rng_ = nullptr;
  EpisodeSink* sink_ = nullptr;
  bool record_ = false;
  int t_ = 0;
  bool over_ = true;
};

// The ego's driver for a plan whose ego is a policy or the FSM (a learner's comes from training).
std::unique_ptr<Driver> make_ego_driver(const Plan& plan);

// Episodes `episodes` in the order given, each drawn from its own generator (plan seed, k); stops
// before the next episode once `*stop` is true.
void run_episodes(Traffic& traffic, const Plan& plan, Driver& ego, const std::vector<int>& episodes,
                  EpisodeSink& sink, const std::atomic<bool>* stop = nullptr);

}  // namespace ecosim
