-- The FSM ego per n_c (issue 32's before and after): episodes, ego collision rate, mean speed and
-- the mode shares (of all FSM steps). sqlite3 -header -column DB < tools/fsm_cells.sql
SELECT cars AS n_c, count(*) AS episodes,
       round(100.0 * avg(collision_step IS NOT NULL), 1) AS collision_pct,
       round(avg(mean_speed_mps), 2) AS speed_mps,
       round(100.0 * sum(fsm_steps_a) / sum(fsm_steps_a + fsm_steps_c + fsm_steps_l + fsm_steps_r + fsm_steps_p), 1) AS A_pct,
       round(100.0 * sum(fsm_steps_c) / sum(fsm_steps_a + fsm_steps_c + fsm_steps_l + fsm_steps_r + fsm_steps_p), 1) AS C_pct,
       round(100.0 * sum(fsm_steps_l) / sum(fsm_steps_a + fsm_steps_c + fsm_steps_l + fsm_steps_r + fsm_steps_p), 1) AS L_pct,
       round(100.0 * sum(fsm_steps_r) / sum(fsm_steps_a + fsm_steps_c + fsm_steps_l + fsm_steps_r + fsm_steps_p), 1) AS R_pct,
       round(100.0 * sum(fsm_steps_p) / sum(fsm_steps_a + fsm_steps_c + fsm_steps_l + fsm_steps_r + fsm_steps_p), 2) AS P_pct
FROM episodes WHERE policy = 'fsm' GROUP BY cars ORDER BY cars;
-- The ego collisions' anatomy per n_c: who moved, the kind, and the paper's problem scenarios.
SELECT e.cars AS n_c, c.mover, c.kind, coalesce(c.rear_end, '') AS rear_end, count(*) AS collisions,
       sum(c.problem_scenario <> 'none') AS in_problem_scenarios
FROM collisions c JOIN episodes e USING (run_id, episode)
WHERE c.vehicle_a = 0 GROUP BY 1, 2, 3, 4 ORDER BY 1, 5 DESC;
