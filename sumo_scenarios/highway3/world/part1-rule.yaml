# Issue 18, part 1: the shipped (old-world) policies under the action rule, 300 episodes per cell,
# on a seed no other file uses. Measured at commit 33b70dc (500 m ring, 1-s lane changes):
#   ecosim eval sumo_scenarios/highway3/world/part1-rule.yaml --workers 2
name: part1-rule
scenario: ../scenario.sumocfg
experiment: ../experiment.yaml
seed: 918273
episodes_per_cell: 300
episode_steps: 200
soc_start_pct: [15, 90]
cars: [0, 10, 20, 25, 30]
policies:
  av_with_e: ../../../policies/av_with_e.policy
  level0: level0
  level1: ../../../policies/level1.policy
environments:
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../../policies/level1.policy, level2: ../../../policies/level2.policy}
  level0:
    mix: {level0: 1, level1: 0, level2: 0}
cells:
  - {policies: [level1], environments: [level0]}
  - {policies: [level0, av_with_e], environments: [mix]}
record:
  steps: none
  out: ../../../results/part1-rule.db
