# The fleet's energy (issue 23, docs/evaluation.md "The fleet's energy"): four egos in the paper's
# mix at n_c = 10, 20 and 30, 1,000 episodes per cell, common random numbers, so that the fleet's
# energy with each ego can be compared on the same episodes:
#   ecosim eval sumo_scenarios/highway3/fleet-campaign.yaml --workers 2
#   ecosim report results/fleet-campaign.db --out docs/results-fleet
name: fleet
scenario: scenario.sumocfg
experiment: experiment.yaml
seed: 7000                       # the paper campaign's: its cells' first episodes
episodes_per_cell: 1000
episode_steps: 200               # [paper]
soc_start_pct: [15, 90]          # [paper]
cars: [10, 20, 30]
policies:
  av_with_e: ../../policies/av_with_e.policy
  av_without_e: ../../policies/av_without_e.policy
  fsm: fsm
  level0: level0
environments:
  mix:                           # [paper] 15/55/30 % level-0/1/2 cars
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
cells:
  - {policies: [av_with_e, av_without_e, fsm, level0], environments: [mix]}
record:
  steps: none
  out: ../../results/fleet-campaign.db
