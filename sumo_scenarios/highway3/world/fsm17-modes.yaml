# Issue 18, part 3: FSM17's mode shares as an out-of-sample check (not a target): the FSM ego at
# 15 and 30 cars among "aggressive" (2/3 level-1, 1/3 level-2) and "mild" (1/3 of each level)
# traffic, with the level-1 and level-2 retrained in the calibrated world (issue 18, part 4):
#   ecosim eval sumo_scenarios/highway3/world/fsm17-modes.yaml --workers 2
# FSM17 publishes A 84.6-90.9 %, C 1.7-3.8 %, L 3.5-6.0 %, R 4.0-6.2 %, P 0.01-0.03 % of the time.
name: fsm17-modes
scenario: ../scenario.sumocfg
experiment: ../experiment.yaml
seed: 17017
episodes_per_cell: 500
episode_steps: 200
soc_start_pct: [15, 90]
cars: [15, 30]
policies:
  fsm: fsm
environments:
  aggressive:
    mix: {level0: 0, level1: 0.6666666666666666, level2: 0.3333333333333333}
    policies: {level1: ../../../policies/world18/level1-E0-seed101.policy, level2: ../../../policies/world18/level2-E0-seed203.policy}
  mild:
    mix: {level0: 0.3333333333333333, level1: 0.3333333333333333, level2: 0.3333333333333334}
    policies: {level1: ../../../policies/world18/level1-E0-seed101.policy, level2: ../../../policies/world18/level2-E0-seed203.policy}
cells:
  - {policies: [fsm], environments: [aggressive, mild]}
record:
  steps: none
  out: ../../../results/fsm17-modes.db
