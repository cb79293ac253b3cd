#pragma once
// SQL that takes a results database back to an older schema version's columns, for the upgrade
// tests and for hashing the golden outputs of the world before issue 30 as they were.
#include <string>

namespace ecosim::test {

// Version 10's (issue 32): the FSM's trace.
inline const std::string kDropSchema10 = "DROP TABLE fsm_steps; ";

// Version 9's (issue 32): the anatomy of ego collisions.
inline const std::string kDropSchema9 =
    "ALTER TABLE collisions DROP COLUMN mover; "
    "ALTER TABLE collisions DROP COLUMN change_steps_apart; "
    "ALTER TABLE collisions DROP COLUMN rear_end; "
    "ALTER TABLE collisions DROP COLUMN other_level; "
    "ALTER TABLE collisions DROP COLUMN ego_action; "
    "ALTER TABLE collisions DROP COLUMN ego_mode; "
    "ALTER TABLE collisions DROP COLUMN ego_change_step; "
    "ALTER TABLE collisions DROP COLUMN ego_change_action; "
    "ALTER TABLE collisions DROP COLUMN ego_change_mode; "
    "ALTER TABLE collisions DROP COLUMN change_of; "
    "ALTER TABLE collisions DROP COLUMN change_step; "
    "ALTER TABLE collisions DROP COLUMN change_front_gap_m; "
    "ALTER TABLE collisions DROP COLUMN change_front_closing_mps; "
    "ALTER TABLE collisions DROP COLUMN change_rear_gap_m; "
    "ALTER TABLE collisions DROP COLUMN change_rear_closing_mps; ";

// Version 8's (issue 30): the traction limit's and the energy balance's columns; the campaign
// views read them, so they go first.
inline const std::string kDropSchema8 =
    "DROP VIEW cell_metrics; DROP VIEW cell_sums; DROP VIEW cell_episodes; "
    "ALTER TABLE episodes DROP COLUMN limit_cut_steps; "
    "ALTER TABLE episodes DROP COLUMN limit_cut_mps; "
    "ALTER TABLE episodes DROP COLUMN cars_limit_cut_steps; "
    "ALTER TABLE episodes DROP COLUMN cars_limit_cut_mps; "
    "ALTER TABLE episodes DROP COLUMN balance_violations; "
    "ALTER TABLE episodes DROP COLUMN cars_balance_violations; "
    "ALTER TABLE ego_steps DROP COLUMN commanded_speed_mps; "
    "ALTER TABLE ego_steps DROP COLUMN accel_mps2; ";

}  // namespace ecosim::test
