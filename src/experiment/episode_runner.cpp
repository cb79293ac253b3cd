#include "experiment/episode_runner.hpp"

#include <algorithm>

#include "driving/neighbours.hpp"

namespace ecosim {

EpisodeRunner::EpisodeRunner(Traffic& traffic, const ExperimentConfig& config,
                             const BevParams& vehicle, EpisodePolicies policies)
    : traffic_(traffic), config_(config), vehicle_(vehicle), policies_(std::move(policies)) {}

void EpisodeRunner::record_vehicles(EpisodeResult& out, int step) {
  for (std::size_t i = 0; i < now_.size(); ++i) {
    if (!active_[i]) continue;
    const VehiclePose p = traffic_.pose(static_cast<int>(i));
    out.vehicle_steps.push_back({step, static_cast<int>(i), p.x, p.y, p.angle, p.edge, now_[i].lane,
                                 now_[i].s, now_[i].speed,
                                 step == 0 ? -1 : static_cast<int>(action_[i])});
  }
}

EpisodeResult EpisodeRunner::run(const EpisodeSpec& spec, Rng& rng, bool record,
                                 EgoStepListener* listener) {
  EpisodeResult out;
  out.spec = spec;
  const RingRoad& road = traffic_.road();
  const double L = traffic_.vehicle_length_m();
  const Kinematics& kin = config_.kinematics;
  const ObservationParams& op = config_.observation;
  const std::size_t n = spec.placements.size();

  traffic_.reset(spec.placements);
  now_.assign(n, {});
  before_.assign(n, {});
  active_.assign(n, 1);
  action_.assign(n, Action::Maintain);
  cmd_speed_.assign(n, 0.0);
  policy_of_.assign(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    policy_of_[i] = i == 0 ? policies_.ego.get()
                           : policies_.level[static_cast<std::size_t>(spec.levels[i])].get();
    now_[i] = traffic_.state(static_cast<int>(i));
  }
  if (record) record_vehicles(out, 0);

  BevState ego;
  ego.soc_pct = spec.soc_start_pct;
  FsmController* fsm = policies_.ego_fsm.get();
  out.fsm = fsm != nullptr;
  if (fsm != nullptr) fsm->reset();
  std::uint32_t ego_observation = 0;
  std::vector<std::pair<int, int>> sumo_only;  // pairs only SUMO reported, this episode
  std::vector<NeighbourScan> scans;            // of every vehicle, this step
  for (int t = 1; t <= config_.episode_steps; ++t) {
    // Observe, choose and command, every vehicle from the same snapshot.
    scan_all_neighbours(now_, active_, road, L, op.horizon_m, scans);
    for (std::size_t i = 0; i < n; ++i) {
      if (!active_[i]) continue;
      const VehicleState& me = now_[i];
      const NeighbourScan& scan = scans[i];
      const ActionMask mask =
          action_mask(me.speed, me.lane, road.lanes, scan.left_overlap, scan.right_overlap, kin);
      int lane = me.lane;
      if (i == 0 && fsm != nullptr) {
        // The FSM's acceleration is continuous (spec section 4); its nearest action is recorded.
        const FsmDecision d = fsm->decide(scan, me.speed, me.lane, road.lanes, kin);
        ++out.fsm_mode_steps[static_cast<std::size_t>(d.mode)];
        action_[i] = d.nearest;
        cmd_speed_[i] =
            std::clamp(me.speed + d.accel_mps2 * kin.dt_s, kin.speed_min_mps, kin.speed_max_mps);
        lane = me.lane + d.lane_change;
      } else {
        Observation obs = i == 0 ? observe_av(scan, me.lane, road.lanes, me.speed, ego.soc_pct, op)
                                 : observe_level_k(scan, me.lane, road.lanes, op);
        obs.count = policy_of_[i]->observation_count();
        if (i == 0) ego_observation = obs.index();
        action_[i] = policy_of_[i]->act(obs, mask, rng);
        cmd_speed_[i] = commanded_speed(me.speed, action_[i], kin);
        lane = commanded_lane(me.lane, action_[i]);
      }
      if (lane != me.lane) {
        ++out.lane_changes_total;
        if (i == 0) ++out.ego_lane_changes;
      }
      traffic_.command(static_cast<int>(i), cmd_speed_[i], lane);
    }
    traffic_.step();
    std::swap(before_, now_);
    traffic_.read_states(active_, now_);

    // Collisions by geometry, cross-checked against the simulator's own report.
    const auto found = detect_collisions(before_, now_, active_, road, L);
    auto reported = traffic_.reported_collisions();
    for (auto& [a, b] : reported) {
      if (a > b) std::swap(a, b);
    }
    bool ego_hit = false;
    for (const Collision& c : found) {
      const auto it = std::find(reported.begin(), reported.end(), std::pair{c.a, c.b});
      const bool by_sumo = it != reported.end();
      if (by_sumo) reported.erase(it);
      out.collision_rows.push_back({t, c.a, c.b, c.kind, c.lane, by_sumo});
      if (c.a == 0) {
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
      if (std::find(sumo_only.begin(), sumo_only.end(), pair) == sumo_only.end()) {
        sumo_only.push_back(pair);
      }
    }
    out.collisions += static_cast<int>(found.size());

    // The ego's powertrain on its commanded speed, and its reward.
    const BevStepSignals pt =
        bev_step(vehicle_, ego, before_[0].speed, cmd_speed_[0], kin.dt_s, out.diagnostics);
    const NeighbourScan ego_scan = scan_neighbours(now_, active_, 0, road, L, op.horizon_m);
    const RangeCat headway = ego_scan[Neighbour::Front].present
                                 ? range_category(ego_scan[Neighbour::Front].gap_m, op)
                                 : RangeCat::Far;
    const RewardComponents r = compute_reward(
        ego_hit, cmd_speed_[0], headway, action_[0],
        {ego.distance_m, ego.energy_j, pt.mean_speed_mps, pt.battery_power_w}, config_.reward);
    if (listener != nullptr) listener->on_ego_step(ego_observation, action_[0], r);
    out.reward_sum += r;
    out.steps = t;
    if (record) {
      record_vehicles(out, t);
      out.ego_steps.push_back({t, static_cast<int>(action_[0]), cmd_speed_[0], pt, r});
    }

    // Other colliding cars leave the simulation; an ego collision ends the episode.
    if (ego_hit) break;
    for (const Collision& c : found) {
      for (int v : {c.a, c.b}) {
        if (active_[static_cast<std::size_t>(v)]) {
          traffic_.remove(v);
          active_[static_cast<std::size_t>(v)] = 0;
        }
      }
    }
  }
  out.sumo_only_collisions = static_cast<int>(sumo_only.size());
  out.soc_end_pct = ego.soc_pct;
  out.distance_m = ego.distance_m;
  out.energy_j = ego.energy_j;
  out.mean_speed_mps = out.steps > 0 ? ego.distance_m / (out.steps * kin.dt_s) : 0.0;
  return out;
}

}  // namespace ecosim
