#include "episode/episode_loop.hpp"

#include <algorithm>

#include "driving/neighbours.hpp"
#include "policy/return_to_lane_driver.hpp"
#include "powertrain/step_motion.hpp"
#include "util/errors.hpp"

namespace ecosim {

EpisodeLoop::EpisodeLoop(Traffic& traffic, const Plan& plan, Driver& ego)
    : traffic_(traffic), plan_(plan), ego_(ego) {
  if (traffic.lane_change_steps() != lane_change_steps(plan.config.kinematics)) {
    throw Error("internal: the traffic's lane changes take " +
                std::to_string(traffic.lane_change_steps()) + " steps, the plan's " +
                std::to_string(lane_change_steps(plan.config.kinematics)));
  }
  for (std::size_t k = 0; k < 3; ++k) {
    own_level_[k] = std::make_unique<PolicyDriver>(plan.level_policy[k], /*ego=*/false);
    level_[k] = own_level_[k].get();
  }
  const PowertrainLimit who = plan.config.kinematics.powertrain_limit;
  limit_ego_ = who != PowertrainLimit::None;
  limit_cars_ = who == PowertrainLimit::All;
  if (limit_ego_) limit_[0] = TractionLimit(plan.vehicle);
  for (int k = 0; k < 3 && limit_cars_; ++k) {
    limit_[static_cast<std::size_t>(k + 1)] = TractionLimit(car_vehicle(k));
  }
}

const BevParams& EpisodeLoop::car_vehicle(int level) const {
  return plan_.level_vehicle ? (*plan_.level_vehicle)[static_cast<std::size_t>(level)]
                             : plan_.vehicle;
}

// The speed vehicle i reaches over the step when commanded v1 from v0: v1 limited to what its
// powertrain can deliver (spec section 8), where kinematics.powertrain_limit applies it.
double EpisodeLoop::reachable(std::size_t i, double v0, double v1, EpisodeResult& out) const {
  const double dt = plan_.config.kinematics.dt_s;
  if (i == 0) return limit_ego_ ? limit_[0].limit(v0, v1, dt, out.ego_limit) : v1;
  if (!limit_cars_) return v1;
  const auto level = static_cast<std::size_t>(out.spec.levels[i]);
  return limit_[1 + level].limit(v0, v1, dt, out.cars_limit);
}

EpisodeLoop::EpisodeLoop(Traffic& traffic, const Plan& plan, Driver& ego,
                         const std::array<Driver*, 3>& level_drivers)
    : EpisodeLoop(traffic, plan, ego) {
  level_ = level_drivers;
}

void EpisodeLoop::record_vehicles(EpisodeResult& out, int step) {
  for (std::size_t i = 0; i < now_.size(); ++i) {
    if (!active_[i]) continue;
    const VehiclePose p = traffic_.pose(static_cast<int>(i));
    out.vehicle_steps.push_back({step, static_cast<int>(i), p.x, p.y, p.angle, p.edge, now_[i].lane,
                                 now_[i].s, now_[i].speed,
                                 step == 0 ? -1 : static_cast<int>(command_[i].action)});
  }
}

void EpisodeLoop::start(const EpisodeSpec& spec, EpisodeResult& out, bool record) {
  const std::size_t n = spec.placements.size();
  traffic_.reset(spec.placements);
  now_.assign(n, {});
  before_.assign(n, {});
  prev_before_.assign(n, {});
  active_.assign(n, 1);
  command_.assign(n, {0.0, 0, Action::Maintain});
  change_.assign(n, {});
  driver_.assign(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    driver_[i] = i == 0 ? &ego_ : level_[static_cast<std::size_t>(spec.levels[i])];
    now_[i] = traffic_.state(static_cast<int>(i));
  }
  if (record) record_vehicles(out, 0);
  battery_ = {};
  battery_.soc_pct = spec.soc_start_pct;
  if (plan_.fleet_energy) {
    car_battery_.assign(n, BevState{});
    car_motor_.assign(n, MotorStepCache{});
    for (BevState& b : car_battery_) b.soc_pct = plan_.config.fleet_soc_pct;
    removed_step_.assign(n, -1);
  }
  sumo_only_.clear();
  out.fsm = ego_.reports_modes();
  ego_.begin_episode();
}

// Every vehicle decides from the same snapshot, then is commanded.
void EpisodeLoop::command_all(EpisodeResult& out, Rng& rng) {
  const RingRoad& road = traffic_.road();
  const Kinematics& kin = plan_.config.kinematics;
  const ObservationParams& op = plan_.config.observation;
  // One sorted pass per lane for every vehicle's neighbours (states do not change while drivers
  // decide: commands take effect in the step).
  scan_all_neighbours(now_, active_, road, traffic_.vehicle_length_m(), op.horizon_m, scans_);
  // The ego also sees every vehicle (the safety add-on looks beyond its five neighbours).
  const SceneView ego_scene{now_, active_, 0, road, traffic_.vehicle_length_m()};
  for (std::size_t i = 0; i < now_.size(); ++i) {
    if (!active_[i]) continue;
    const VehicleState& me = now_[i];
    const NeighbourScan& scan = scans_[i];
    const bool changing = changing_lane(me);
    const ActionMask mask = action_mask(me.speed, me.lane, road.lanes, scan.left_overlap,
                                        scan.right_overlap, kin, changing);
    const DriverView view{scan, me,  road.lanes, battery_.soc_pct,
                          mask, kin, op,         i == 0 ? &ego_scene : nullptr};
    Rng& r = plan_.vehicle_streams ? vehicle_rng_[i] : rng;
    DriverCommand& c = command_[i] = driver_[i]->decide(view, r);
    // The driver's command, then what the vehicle can do of it: SUMO, the observations, the
    // powertrain and the reward all see the speed reached.
    if (i == 0) ego_wanted_mps_ = c.speed_mps;
    c.speed_mps = reachable(i, me.speed, c.speed_mps, out);
    if (i == 0 && c.mode >= 0) {  // an ego driver that reports modes (also one chosen mid-way)
      out.fsm = true;
      ++out.fsm_mode_steps[static_cast<std::size_t>(c.mode)];
    }
    if (i == 0 && c.addon_abort) ++out.ego_addon_aborts;
    if (c.lane != me.lane && !changing) {  // a change starts; one taken back is not another
      ++out.lane_changes_total;
      if (i == 0) ++out.ego_lane_changes;
      // Kept for the anatomy of a collision it may lead to: the target lane's room now.
      const bool left = c.lane > me.lane;
      LaneChangeStart& start = change_[i];
      start.step = t_;
      start.action = i == 0 ? static_cast<int>(c.action) : -1;
      start.mode = i == 0 ? c.mode : -1;
      start.target_front = scan[left ? Neighbour::FrontLeft : Neighbour::FrontRight];
      start.target_rear = scan[left ? Neighbour::RearLeft : Neighbour::RearRight];
    }
    traffic_.command(static_cast<int>(i), c.speed_mps, c.lane);
  }
}

// The ego's collision `c` in step t, taken apart (collision_anatomy.hpp).
CollisionAnatomy EpisodeLoop::anatomy_of(int t, const Collision& c) const {
  const int steps = lane_change_steps(plan_.config.kinematics);
  const double W = traffic_.road().lane_width_m;
  const auto moving = [&](int v) {
    const auto i = static_cast<std::size_t>(v);
    const int started = change_[i].step;
    return (started >= 0 && t - started < steps) ||
           lateral_position_m(before_[i], W) != lateral_position_m(now_[i], W);
  };
  CollisionAnatomy a;
  const bool ego = moving(0), other = moving(c.b);
  a.mover = ego && other ? CollisionMover::Both
            : ego        ? CollisionMover::Ego
            : other      ? CollisionMover::Other
                         : CollisionMover::Neither;
  const LaneChangeStart& ego_change = change_[0];
  const LaneChangeStart& other_change = change_[static_cast<std::size_t>(c.b)];
  if (ego && other && ego_change.step >= 0 && other_change.step >= 0) {
    a.change_steps_apart = other_change.step - ego_change.step;
  }
  if (c.kind == CollisionKind::RearEnd) {
    a.struck_from_behind = ring_delta(before_[0].s, before_[static_cast<std::size_t>(c.b)].s,
                                      traffic_.road().circumference_m) < 0;
  }
  a.other_level = out_.spec.levels[static_cast<std::size_t>(c.b)];
  a.ego_action = static_cast<int>(command_[0].action);
  a.ego_mode = command_[0].mode;
  if (ego_change.step >= 0) a.ego_change = ego_change;
  if (ego && ego_change.step >= 0) {
    a.change_of = CollisionMover::Ego;
    a.change = ego_change;
  } else if (other && other_change.step >= 0) {
    a.change_of = CollisionMover::Other;
    a.change = other_change;
  }
  return a;
}

void EpisodeLoop::with_ego_view(const std::function<void(const DriverView&)>& fn) const {
  const RingRoad& road = traffic_.road();
  const Kinematics& kin = plan_.config.kinematics;
  const ObservationParams& op = plan_.config.observation;
  // The ego's scan alone gives what the all-vehicle scan gives it (neighbours_test).
  const NeighbourScan scan =
      scan_neighbours(now_, active_, 0, road, traffic_.vehicle_length_m(), op.horizon_m);
  const VehicleState& me = now_[0];
  const ActionMask mask = action_mask(me.speed, me.lane, road.lanes, scan.left_overlap,
                                      scan.right_overlap, kin, changing_lane(me));
  const SceneView scene{now_, active_, 0, road, traffic_.vehicle_length_m()};
  fn(DriverView{scan, me, road.lanes, battery_.soc_pct, mask, kin, op, &scene});
}

// Collisions by geometry, cross-checked against the simulator's own report.
bool EpisodeLoop::settle_collisions(int t, EpisodeResult& out) {
  found_ = detect_collisions(before_, now_, active_, traffic_.road(), traffic_.vehicle_length_m(),
                             traffic_.vehicle_width_m());
  auto reported = traffic_.reported_collisions();
  for (auto& [a, b] : reported) {
    if (a > b) std::swap(a, b);
  }
  bool ego_hit = false;
  for (const Collision& c : found_) {
    const auto it = std::find(reported.begin(), reported.end(), std::pair{c.a, c.b});
    const bool by_sumo = it != reported.end();
    if (by_sumo) reported.erase(it);
    out.collision_rows.push_back(
        {t, c.a, c.b, c.kind, c.lane, by_sumo, std::nullopt, std::nullopt});
    if (c.a == 0) {
      // The states when the ego's change under way began: this step's start, or the one before.
      const bool began_before = change_[0].step == t - 1 && t > 1;
      out.collision_rows.back().scenario = classify_problem_scenario(
          before_, now_, active_, 0, c.b, traffic_.road(), traffic_.vehicle_length_m(),
          {.front_range_m = plan_.config.observation.horizon_m},
          began_before ? prev_before_ : before_);
      out.collision_rows.back().anatomy = anatomy_of(t, c);
      ego_hit = true;
      if (!out.ego_collision_step) {
        out.ego_collision_step = t;
        out.ego_collision_kind = c.kind;
      }
    }
  }
  // SUMO repeats a report every step while it still sees the pair colliding: count each pair
  // once per episode.
  for (const auto& pair : reported) {
    if (std::find(sumo_only_.begin(), sumo_only_.end(), pair) == sumo_only_.end()) {
      sumo_only_.push_back(pair);
    }
  }
  out.collisions += static_cast<int>(found_.size());
  return ego_hit;
}

// The ego's powertrain on the speed it reached (its command, limited), the step's energy balance,
// and its reward.
const RewardComponents& EpisodeLoop::ego_energy_and_reward(int t, bool ego_hit, EpisodeResult& out,
                                                           bool record) {
  const Kinematics& kin = plan_.config.kinematics;
  const ObservationParams& op = plan_.config.observation;
  const DriverCommand& c = command_[0];
  const double v0 = before_[0].speed;
  const BevStepSignals pt =
      bev_step(plan_.vehicle, battery_, v0, c.speed_mps, kin.dt_s, out.diagnostics);
  if (!energy_balance_holds(pt.battery_power_w * kin.dt_s,
                            wheel_work_j(plan_.vehicle, v0, c.speed_mps, kin.dt_s))) {
    ++out.ego_balance_violations;
  }
  const NeighbourScan ego_scan =
      scan_neighbours(now_, active_, 0, traffic_.road(), traffic_.vehicle_length_m(), op.horizon_m);
  const RangeCat headway = ego_scan[Neighbour::Front].present
                               ? range_category(ego_scan[Neighbour::Front].gap_m, op)
                               : RangeCat::Far;
  reward_ = compute_reward(
      ego_hit, c.speed_mps, headway, c.action,
      {battery_.distance_m, battery_.energy_j, pt.mean_speed_mps, pt.battery_power_w},
      plan_.config.reward);
  out.reward_sum += reward_;
  out.steps = t;
  if (record) {
    record_vehicles(out, t);
    out.ego_steps.push_back({t, static_cast<int>(c.action), c.speed_mps, ego_wanted_mps_,
                             c.observed, c.source, c.probability, pt, reward_, c.fsm});
  }
  return reward_;
}

// Every car still in the episode on its level's powertrain, from the speed it had to the one it
// reached (as the ego's), so a car that collides this step counts this step too; and each step's
// energy balance.
void EpisodeLoop::count_fleet_energy() {
  const double dt = plan_.config.kinematics.dt_s;
  const std::vector<int>& levels = out_.spec.levels;
  for (std::size_t i = 1; i < now_.size(); ++i) {
    if (!active_[i]) continue;
    const BevParams& vehicle = car_vehicle(levels[i]);
    const double v0 = before_[i].speed, v1 = command_[i].speed_mps;
    MotorStepCache& motor = car_motor_[i];
    const BevStepSignals pt = motor.step(vehicle, car_battery_[i], v0, v1, dt, fleet_diagnostics_);
    if (!energy_balance_holds(pt.battery_power_w * dt, motor.wheel_work_j())) {
      ++out_.cars_balance_violations;
    }
  }
}

// The fleet's record of who leaves at step t: every car in a collision of the step (after an ego
// collision the episode ends at t for all, so those cars are noted too).
void EpisodeLoop::note_removals(int t) {
  for (const Collision& c : found_) {
    for (int v : {c.a, c.b}) {
      if (v > 0) removed_step_[static_cast<std::size_t>(v)] = t;
    }
  }
}

// Other colliding cars leave the simulation.
void EpisodeLoop::remove_collided() {
  for (const Collision& c : found_) {
    for (int v : {c.a, c.b}) {
      if (active_[static_cast<std::size_t>(v)]) {
        traffic_.remove(v);
        active_[static_cast<std::size_t>(v)] = 0;
      }
    }
  }
}

EpisodeResult EpisodeLoop::run(const EpisodeSpec& spec, Rng& rng, EpisodeSink& sink) {
  begin(spec, rng, sink);
  while (step()) {
  }
  return finish();
}

void EpisodeLoop::begin(const EpisodeSpec& spec, Rng& rng, EpisodeSink& sink) {
  out_ = {};
  out_.spec = spec;
  rng_ = &rng;
  sink_ = &sink;
  record_ = sink.wants_steps();
  if (plan_.vehicle_streams) {
    const std::uint64_t base = rng.next();
    vehicle_rng_.clear();
    for (std::size_t i = 0; i < spec.placements.size(); ++i) {
      vehicle_rng_.push_back(Rng::for_stream(base, i));
    }
  }
  start(spec, out_, record_);
  t_ = 0;
  over_ = plan_.config.episode_steps <= 0;
}

bool EpisodeLoop::step() {
  if (over_) return false;
  const int t = ++t_;
  EpisodeResult& out = out_;
  command_all(out, *rng_);
  traffic_.step();
  prev_before_ = before_;  // the start of the step before, for the problem scenarios
  std::swap(before_, now_);
  traffic_.read_states(active_, now_);
  const bool ego_hit = settle_collisions(t, out);
  const RewardComponents& r = ego_energy_and_reward(t, ego_hit, out, record_);
  if (plan_.fleet_energy) {
    count_fleet_energy();
    note_removals(t);
  }
  sink_->on_ego_decision({command_[0].observed, command_[0].action, r});
  if (ego_hit) {  // an ego collision ends the episode
    over_ = true;
    return false;
  }
  remove_collided();
  over_ = t >= plan_.config.episode_steps;
  return !over_;
}

EpisodeResult EpisodeLoop::finish() {
  over_ = true;
  EpisodeResult out = std::move(out_);
  out_ = {};
  const EpisodeSpec& spec = out.spec;
  out.sumo_only_collisions = static_cast<int>(sumo_only_.size());
  out.soc_end_pct = battery_.soc_pct;
  out.distance_m = battery_.distance_m;
  out.energy_j = battery_.energy_j;
  out.mean_speed_mps =
      out.steps > 0 ? battery_.distance_m / (out.steps * plan_.config.kinematics.dt_s) : 0.0;
  const double v0 = spec.placements.empty() ? 0.0 : spec.placements[0].speed;
  const double v1 = out.steps > 0 ? command_[0].speed_mps : v0;  // the last speed reached
  out.kinetic_energy_change_j = 0.5 * plan_.vehicle.mass_kg * (v1 * v1 - v0 * v0);
  if (plan_.fleet_energy) {
    out.fleet_counted = true;
    for (std::size_t i = 1; i < car_battery_.size(); ++i) {
      CarEnergy& e = out.car_energy.emplace_back();
      e.level = spec.levels[i];
      e.distance_m = car_battery_[i].distance_m;
      e.energy_j = car_battery_[i].energy_j;
      if (removed_step_[i] >= 0) e.removed_step = removed_step_[i];
    }
  }
  sink_->on_episode(out);
  return out;
}

namespace {

std::unique_ptr<Driver> make_plain_ego_driver(const Plan& plan) {
  switch (plan.ego) {
    case EgoKind::Fsm:
      return std::make_unique<FsmDriver>();
    case EgoKind::Policy:
      return std::make_unique<PolicyDriver>(plan.ego_policy, /*ego=*/true);
    case EgoKind::Learner:
      break;
  }
  throw Error("internal: the learner's ego driver comes from training, not from the plan");
}

}  // namespace

std::unique_ptr<Driver> make_ego_driver(const Plan& plan) {
  std::unique_ptr<Driver> d = make_plain_ego_driver(plan);
  const ExperimentConfig& c = plan.config;
  if (c.ego_addon == EgoAddon::None) return d;
  return std::make_unique<ReturnToLaneDriver>(
      std::move(d),
      ProblemScenarioThresholds{c.addon_same_position_m, c.addon_front_range_m >= 0
                                                             ? c.addon_front_range_m
                                                             : c.observation.horizon_m});
}

void run_episodes(Traffic& traffic, const Plan& plan, Driver& ego, const std::vector<int>& episodes,
                  EpisodeSink& sink, const std::atomic<bool>* stop) {
  EpisodeLoop loop(traffic, plan, ego);
  const ExperimentConfig& c = plan.config;
  for (int k : episodes) {
    if (stop != nullptr && stop->load()) break;
    Rng rng = Rng::for_stream(c.seed, static_cast<std::uint64_t>(k));
    const EpisodeSpec spec = draw_episode(c, traffic.road(), traffic.vehicle_length_m(), k, rng);
    loop.run(spec, rng, sink);
  }
}

}  // namespace ecosim
