# Issue 18: what the world does to the shipped policies, with lane changes of 1 s
# (kinematics.lane_change_s). 300 episodes per cell on a seed no other file uses:
#   ecosim eval sumo_scenarios/highway3/world/world-check-lc1.yaml --workers 2
name: world-check-lc1
scenario: ../scenario.sumocfg
experiment: experiment-lc1.yaml
seed: 918273
episodes_per_cell: 300
episode_steps: 200
soc_start_pct: [15, 90]
cars: [0, 10, 20, 25, 30]
policies:
  av_with_e: ../../../policies/av_with_e.policy
  fsm: fsm
  level0: level0
  level1: ../../../policies/level1.policy
environments:
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../../policies/level1.policy, level2: ../../../policies/level2.policy}
  level0:
    mix: {level0: 1, level1: 0, level2: 0}
cells:
  - {policies: [level1], environments: [level0, mix]}
  - {policies: [level0, av_with_e, fsm], environments: [mix]}
record:
  steps: none
  out: ../../../results/world-check-lc1.db
