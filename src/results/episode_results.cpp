#include "results/episode_results.hpp"

#include <cmath>

#include "results/fleet_results.hpp"
#include "results/insert_statement.hpp"
#include "results/results_schema.hpp"
#include "results/run_rows.hpp"
#include "util/number_text.hpp"

namespace ecosim {
namespace {

const std::array<const char*, 8> kRewardColumns = {"reward_c",  "reward_v", "reward_h",
                                                   "reward_u",  "reward_e", "reward_r1",
                                                   "reward_r2", "reward_r"};
const std::array<const char*, kFsmModes> kFsmColumns = {"fsm_steps_a", "fsm_steps_c", "fsm_steps_l",
                                                        "fsm_steps_r", "fsm_steps_p"};

// `columns` followed by the reward's eight.
std::vector<std::string> with_rewards(std::vector<std::string> columns) {
  columns.insert(columns.end(), kRewardColumns.begin(), kRewardColumns.end());
  return columns;
}

// The anatomy of an ego collision (schema 9), in the collisions table.
const char* const kAnatomyColumns[] = {"mover",
                                       "change_steps_apart",
                                       "rear_end",
                                       "other_level",
                                       "ego_action",
                                       "ego_mode",
                                       "ego_change_step",
                                       "ego_change_action",
                                       "ego_change_mode",
                                       "change_of",
                                       "change_step",
                                       "change_front_gap_m",
                                       "change_front_closing_mps",
                                       "change_rear_gap_m",
                                       "change_rear_closing_mps"};

std::vector<std::string> diagnostic_columns() {
  std::vector<std::string> out;
  for (const auto& [name, value] : PowertrainDiagnostics{}.items()) {
    out.push_back("diag_" + std::string(name));
  }
  return out;
}

// The columns of an episodes row, in insertion order.
std::vector<std::string> episode_columns() {
  std::vector<std::string> cols = {"run_id",
                                   "episode",
                                   "run_seed",
                                   "policy",
                                   "traffic",
                                   "cars",
                                   "cars_level0",
                                   "cars_level1",
                                   "cars_level2",
                                   "steps",
                                   "soc_start_pct",
                                   "soc_end_pct",
                                   "distance_m",
                                   "energy_j",
                                   "mpge",
                                   "kinetic_energy_change_j",
                                   "mean_speed_mps",
                                   "ego_lane_changes",
                                   "ego_addon_aborts",
                                   "lane_changes_total",
                                   "collision_step",
                                   "collision_time_s",
                                   "collision_kind",
                                   "collisions",
                                   "sumo_only_collisions",
                                   "steps_recorded",
                                   "limit_cut_steps",
                                   "limit_cut_mps",
                                   "cars_limit_cut_steps",
                                   "cars_limit_cut_mps",
                                   "balance_violations",
                                   "cars_balance_violations"};
  for (auto& d : diagnostic_columns()) cols.push_back(d);
  cols = with_rewards(cols);
  cols.insert(cols.end(), kFsmColumns.begin(), kFsmColumns.end());
  return cols;
}

// Which episode, of what run, in which traffic.
void set_episode_identity(InsertStatement& ep, std::int64_t run_id, const ExperimentConfig& c,
                          const EpisodeResult& e) {
  std::array<int, 3> per_level{};
  for (int level : e.spec.levels) {
    if (level >= 0) ++per_level[static_cast<std::size_t>(level)];
  }
  ep.set("run_id", run_id).set("episode", e.spec.index);
  ep.set("run_seed", static_cast<std::int64_t>(c.seed)).set("policy", c.ego_policy);
  ep.set("traffic", "mix " + number_text(c.mix[0]) + "/" + number_text(c.mix[1]) + "/" +
                        number_text(c.mix[2]) + "; " + c.level_policy[0] + "/" + c.level_policy[1] +
                        "/" + c.level_policy[2]);
  ep.set("cars", e.spec.cars).set("cars_level0", per_level[0]);
  ep.set("cars_level1", per_level[1]).set("cars_level2", per_level[2]);
}

// What the ego did: its energy, speed, lane changes and collisions.
void set_episode_outcome(InsertStatement& ep, const ExperimentConfig& c, const EpisodeResult& e) {
  ep.set("steps", e.steps).set("soc_start_pct", e.spec.soc_start_pct);
  ep.set("soc_end_pct", e.soc_end_pct).set("distance_m", e.distance_m);
  ep.set("energy_j", e.energy_j).set("mpge", mpge(e.distance_m, e.energy_j));
  ep.set("kinetic_energy_change_j", e.kinetic_energy_change_j);
  ep.set("mean_speed_mps", e.mean_speed_mps).set("ego_lane_changes", e.ego_lane_changes);
  ep.set("lane_changes_total", e.lane_changes_total).set("ego_addon_aborts", e.ego_addon_aborts);
  if (e.ego_collision_step) {
    ep.set("collision_step", *e.ego_collision_step);
    ep.set("collision_time_s", *e.ego_collision_step * c.kinematics.dt_s);
    ep.set("collision_kind", collision_kind_name(*e.ego_collision_kind));
  } else {
    ep.set_null("collision_step").set_null("collision_time_s").set_null("collision_kind");
  }
  ep.set("collisions", e.collisions).set("sumo_only_collisions", e.sumo_only_collisions);
}

// The checks of the powertrain: its diagnostics, the traction limit's cuts and the energy balance.
void set_episode_checks(InsertStatement& ep, const EpisodeResult& e) {
  for (const auto& [name, value] : e.diagnostics.items())
    ep.set("diag_" + std::string(name), value);
  ep.set("limit_cut_steps", e.ego_limit.steps).set("limit_cut_mps", e.ego_limit.cut_mps);
  ep.set("cars_limit_cut_steps", e.cars_limit.steps);
  ep.set("cars_limit_cut_mps", e.cars_limit.cut_mps);
  ep.set("balance_violations", e.ego_balance_violations);
  if (e.fleet_counted) {
    ep.set("cars_balance_violations", e.cars_balance_violations);
  } else {
    ep.set_null("cars_balance_violations");
  }
}

void insert_summary(SqliteDb& db, std::int64_t run_id, const ExperimentConfig& c,
                    const EpisodeResult& e, bool steps_recorded) {
  InsertStatement ep(db, "episodes", episode_columns());
  set_episode_identity(ep, run_id, c, e);
  set_episode_outcome(ep, c, e);
  set_episode_checks(ep, e);
  const auto reward = e.reward_sum.values();
  for (std::size_t i = 0; i < reward.size(); ++i) ep.set(kRewardColumns[i], reward[i]);
  ep.set("steps_recorded", steps_recorded ? 1 : 0);
  for (std::size_t m = 0; m < kFsmColumns.size(); ++m) {
    if (e.fsm) {
      ep.set(kFsmColumns[m], e.fsm_mode_steps[m]);
    } else {
      ep.set_null(kFsmColumns[m]);
    }
  }
  ep.insert();
}

void insert_vehicle_steps(SqliteDb& db, std::int64_t run_id, const EpisodeResult& e) {
  InsertStatement vs(db, "vehicle_steps",
                     {"run_id", "episode", "step", "vehicle", "level", "x", "y", "angle", "edge",
                      "lane", "ring_pos_m", "speed_mps", "action"});
  for (const VehicleStepRow& r : e.vehicle_steps) {
    vs.set("run_id", run_id).set("episode", e.spec.index).set("step", r.step);
    vs.set("vehicle", r.vehicle).set("level", e.spec.levels[static_cast<std::size_t>(r.vehicle)]);
    vs.set("x", r.x).set("y", r.y).set("angle", r.angle).set("edge", r.edge).set("lane", r.lane);
    vs.set("ring_pos_m", r.s).set("speed_mps", r.speed);
    if (r.action >= 0) {
      vs.set("action", r.action);
    } else {
      vs.set_null("action");
    }
    vs.insert();
  }
}

// What the FSM ego evaluated at each recorded step (schema 10).
void insert_fsm_steps(SqliteDb& db, std::int64_t run_id, const EpisodeResult& e) {
  InsertStatement fs(
      db, "fsm_steps",
      {"run_id", "episode", "step",       "mode_before", "mode",     "p1",           "p2",
       "p3l",    "p3r",     "p4l",        "p4c",         "p4r",      "p5",           "p6l",
       "p6r",    "d_fc_m",  "a_acc_mps2", "a_l_mps2",    "a_r_mps2", "a_wanted_mps2"});
  const auto finite_or_null = [&fs](const char* column, double v) {
    if (std::isfinite(v)) {
      fs.set(column, v);
    } else {
      fs.set_null(column);
    }
  };
  for (const EgoStepRow& r : e.ego_steps) {
    if (!r.fsm) continue;
    const FsmTrace& t = *r.fsm;
    fs.set("run_id", run_id).set("episode", e.spec.index).set("step", r.step);
    fs.set("mode_before", std::string(fsm_mode_name(t.mode_before)));
    fs.set("mode", std::string(fsm_mode_name(t.mode)));
    fs.set("p1", int{t.p1}).set("p2", int{t.p2}).set("p3l", int{t.p3l}).set("p3r", int{t.p3r});
    fs.set("p4l", int{t.p4l}).set("p4c", int{t.p4c}).set("p4r", int{t.p4r}).set("p5", int{t.p5});
    fs.set("p6l", int{t.p6l}).set("p6r", int{t.p6r});
    finite_or_null("d_fc_m", t.d_fc_m);
    fs.set("a_acc_mps2", t.a_acc_mps2);
    finite_or_null("a_l_mps2", t.a_l_mps2);
    finite_or_null("a_r_mps2", t.a_r_mps2);
    fs.set("a_wanted_mps2", t.a_wanted_mps2);
    fs.insert();
  }
}

void insert_ego_steps(SqliteDb& db, std::int64_t run_id, const EpisodeResult& e) {
  InsertStatement es(db, "ego_steps",
                     with_rewards({"run_id",
                                   "episode",
                                   "step",
                                   "action",
                                   "speed_mps",
                                   "mg_speed_radps",
                                   "wheel_torque_nm",
                                   "mg_torque_nm",
                                   "friction_brake_torque_nm",
                                   "mg_power_w",
                                   "battery_current_a",
                                   "battery_power_w",
                                   "soc_pct",
                                   "energy_j",
                                   "distance_m",
                                   "observation",
                                   "policy_source",
                                   "action_probability",
                                   "commanded_speed_mps",
                                   "accel_mps2"}));
  for (const EgoStepRow& r : e.ego_steps) {
    const BevStepSignals& p = r.powertrain;
    es.set("run_id", run_id).set("episode", e.spec.index).set("step", r.step);
    es.set("action", r.action).set("speed_mps", r.speed_mps);
    es.set("mg_speed_radps", p.mg_speed_radps).set("wheel_torque_nm", p.wheel_torque_nm);
    es.set("mg_torque_nm", p.mg_torque_nm);
    es.set("friction_brake_torque_nm", p.friction_brake_torque_nm);
    es.set("mg_power_w", p.mg_power_w).set("battery_current_a", p.battery_current_a);
    es.set("battery_power_w", p.battery_power_w).set("soc_pct", p.soc_pct);
    es.set("energy_j", p.energy_j).set("distance_m", p.distance_m);
    es.set("commanded_speed_mps", r.commanded_mps).set("accel_mps2", p.accel_mps2);
    if (r.observation >= 0) {
      es.set("observation", r.observation);
    } else {
      es.set_null("observation");
    }
    if (r.source == PolicySource::None) {
      es.set_null("policy_source");
    } else {
      es.set("policy_source", r.source == PolicySource::Kept ? "kept" : "fallback");
    }
    es.set("action_probability",
           std::isnan(r.probability) ? std::optional<double>() : std::optional(r.probability));
    const auto reward = r.reward.values();
    for (std::size_t i = 0; i < reward.size(); ++i) es.set(kRewardColumns[i], reward[i]);
    es.insert();
  }
}

// A mode index as its name (the FSM's), NULL for drivers without modes.
void set_mode(InsertStatement& s, const char* column, int mode) {
  if (mode >= 0) {
    s.set(column, fsm_mode_name(static_cast<FsmMode>(mode)));
  } else {
    s.set_null(column);
  }
}

// The rival's gap and closing speed (minus the range rate) in one of the change's target slots.
void set_room(InsertStatement& s, const char* gap, const char* closing, const NeighbourInfo& n) {
  if (n.present) {
    s.set(gap, n.gap_m).set(closing, -n.rate_mps);
  } else {
    s.set_null(gap).set_null(closing);
  }
}

// The anatomy columns of an ego collision (schema 9); NULL for the others.
void set_anatomy(InsertStatement& s, const std::optional<CollisionAnatomy>& a) {
  for (const char* c : kAnatomyColumns) s.set_null(c);
  if (!a) return;
  s.set("mover", collision_mover_name(a->mover));
  if (a->change_steps_apart) s.set("change_steps_apart", *a->change_steps_apart);
  if (a->struck_from_behind) {
    s.set("rear_end",
          std::string_view(*a->struck_from_behind ? "struck_from_behind" : "struck_ahead"));
  }
  s.set("other_level", a->other_level).set("ego_action", a->ego_action);
  set_mode(s, "ego_mode", a->ego_mode);
  if (a->ego_change) {
    s.set("ego_change_step", a->ego_change->step).set("ego_change_action", a->ego_change->action);
    set_mode(s, "ego_change_mode", a->ego_change->mode);
  }
  if (a->change_of && a->change) {
    s.set("change_of", collision_mover_name(*a->change_of)).set("change_step", a->change->step);
    set_room(s, "change_front_gap_m", "change_front_closing_mps", a->change->target_front);
    set_room(s, "change_rear_gap_m", "change_rear_closing_mps", a->change->target_rear);
  }
}

void insert_collisions(SqliteDb& db, std::int64_t run_id, const ExperimentConfig& c,
                       const EpisodeResult& e) {
  std::vector<std::string> columns = {"run_id",        "episode",         "step", "time_s",
                                      "vehicle_a",     "vehicle_b",       "kind", "lane",
                                      "sumo_reported", "problem_scenario"};
  columns.insert(columns.end(), std::begin(kAnatomyColumns), std::end(kAnatomyColumns));
  InsertStatement col(db, "collisions", columns);
  for (const CollisionRow& r : e.collision_rows) {
    col.set("run_id", run_id).set("episode", e.spec.index).set("step", r.step);
    col.set("time_s", r.step * c.kinematics.dt_s).set("vehicle_a", r.a).set("vehicle_b", r.b);
    col.set("kind", collision_kind_name(r.kind)).set("lane", r.lane);
    col.set("sumo_reported", r.sumo_reported ? 1 : 0);
    if (r.scenario) {
      col.set("problem_scenario", problem_scenario_name(*r.scenario));
    } else {
      col.set_null("problem_scenario");
    }
    set_anatomy(col, r.anatomy);
    col.insert();
  }
}

}  // namespace

RunHandle open_run(SqliteDb& db, const RunRecord& run) {
  ensure_results_schema(db);
  SqliteTransaction tx(db);
  RunHandle h;
  SqliteStatement find(
      db, "SELECT run_id FROM runs WHERE kind = ?1 AND run_key = ?2 ORDER BY run_id LIMIT 1");
  find.bind(1, run_kind_text(run.kind)).bind(2, run.run_key);
  if (find.step()) {
    h.run_id = find.column_int(0);
    h.resumed = true;
    // The configuration and command as last asked (as for campaigns): a run continued with more
    // episodes says so, so that its target (the `episodes` line) is the one now asked for.
    SqliteStatement last(db,
                         "UPDATE runs SET config_text = ?2, command_line = ?3 WHERE run_id = ?1 "
                         "AND (config_text IS NOT ?2 OR command_line IS NOT ?3)");
    last.bind(1, h.run_id).bind(2, run.config_text).bind(3, run.command_line);
    last.run();
    SqliteStatement eps(db, "SELECT episode FROM episodes WHERE run_id = ?1");
    eps.bind(1, h.run_id);
    while (eps.step()) h.episodes_done.insert(static_cast<int>(eps.column_int(0)));
  } else {
    h.run_id = insert_run(db, run);
  }
  tx.commit();
  return h;
}

void write_episode(SqliteDb& db, std::int64_t run_id, const ExperimentConfig& c,
                   const EpisodeResult& e, bool steps_recorded) {
  SqliteTransaction tx(db);
  insert_summary(db, run_id, c, e, steps_recorded);
  if (steps_recorded) {
    insert_vehicle_steps(db, run_id, e);
    insert_ego_steps(db, run_id, e);
    insert_fsm_steps(db, run_id, e);
  }
  insert_collisions(db, run_id, c, e);
  insert_fleet_energy(db, run_id, e, steps_recorded);
  tx.commit();
}

std::int64_t stored_episodes(SqliteDb& db, std::int64_t run_id) {
  SqliteStatement q(db, "SELECT count(*) FROM episodes WHERE run_id = ?1");
  q.bind(1, run_id);
  return q.step() ? q.column_int(0) : 0;
}

void mark_run_unfinished(SqliteDb& db, std::int64_t run_id) {
  SqliteStatement up(db, "UPDATE runs SET finished_at = NULL WHERE run_id = ?1");
  up.bind(1, run_id);
  up.run();
}

void finish_run(SqliteDb& db, std::int64_t run_id, const std::string& finished_at) {
  SqliteStatement up(db, "UPDATE runs SET finished_at = ?2 WHERE run_id = ?1");
  up.bind(1, run_id).bind(2, finished_at);
  up.run();
}

}  // namespace ecosim
