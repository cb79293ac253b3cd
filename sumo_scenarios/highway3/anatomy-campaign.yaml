# Why each ego collides (issue 32): the FSM, level-1 and AV w/ e as the ego in the paper's mix at
# n_c = 10, 20 and 30, 1,000 episodes per cell, on the paper campaign's seed (so that its cells'
# episodes are the reproduction's), every ego collision with its anatomy:
#   ecosim eval sumo_scenarios/highway3/anatomy-campaign.yaml --workers 2
#   ecosim report results/anatomy-campaign.db --out DIR      (section "Why the ego collides")
name: anatomy
scenario: scenario.sumocfg
experiment: experiment.yaml
seed: 7000                       # the paper campaign's
episodes_per_cell: 1000
episode_steps: 200               # [paper]
soc_start_pct: [15, 90]          # [paper]
cars: [10, 20, 30]
policies:
  fsm: fsm
  level1: ../../policies/level1.policy
  av_with_e: ../../policies/av_with_e.policy
environments:
  mix:                           # [paper] 15/55/30 % level-0/1/2 cars
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
cells:
  - {policies: [fsm, level1, av_with_e], environments: [mix]}
record:
  steps: none
  out: ../../results/anatomy-campaign.db
