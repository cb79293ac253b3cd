# Sanity figures of the shipped policies (tools/sanity-eval.sh): collision rate with Wilson's 95 %
# interval, lane changes, mean speed and MPGe over 100 episodes at n_c = 25 for each ego (level-0,
# level-1, level-2, AV w/ e, AV w/o e, FSM) against all-level-0 traffic and in the 15/55/30 mix:
#   ecosim eval sumo_scenarios/highway3/sanity-campaign.yaml --workers 2
# or tools/sanity-eval.sh, which runs it and prints the table from the cell_metrics view. For the
# policies of another directory, copy this file beside it (or anywhere: paths are relative to the
# campaign file), point `policies` and the mix's level-1/level-2 policies at that directory and
# `record.out` at a database of its own. --episodes-per-cell 1000 extends the 100 (episode k of a
# cell is the same whatever the number of episodes).
name: sanity-eval
scenario: scenario.sumocfg
experiment: experiment.yaml
seed: 1000
episodes_per_cell: 100
episode_steps: 200
soc_start_pct: [15, 90]
cars: [25]
policies:
  level0: level0
  level1: ../../policies/level1.policy
  level2: ../../policies/level2.policy
  av_with_e: ../../policies/av_with_e.policy
  av_without_e: ../../policies/av_without_e.policy
  fsm: fsm
environments:
  level0:
    mix: {level0: 1, level1: 0, level2: 0}
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
cells:
  - {policies: [level0, level1, level2, av_with_e, av_without_e, fsm], environments: [level0, mix]}
record:
  steps: none
  out: ../../results/sanity-eval.db
