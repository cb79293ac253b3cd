# Energy that adds up (issue 30): the AV policies, the FSM and level-0 in the paper's mix at
# n_c = 0, 10, 20 and 30, 300 episodes per cell, on a seed no other campaign uses. Run with the
# binary of the world before the traction limit and with today's, it gives the before and after of
# docs/powertrain.md (MPGe, total distance over total energy, episodes with MPGe undefined, cut
# steps and energy-balance violations per cell):
#   ecosim eval sumo_scenarios/highway3/energy-campaign.yaml --workers 2
#   ecosim report results/energy-campaign.db --out DIR
name: energy
scenario: scenario.sumocfg
experiment: experiment.yaml
seed: 30030
episodes_per_cell: 300
episode_steps: 200               # [paper]
soc_start_pct: [15, 90]          # [paper]
cars: [0, 10, 20, 30]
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
  out: ../../results/energy-campaign.db
