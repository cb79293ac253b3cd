# The cells the DQN example is compared in (examples/dqn/README.md): AV w/ e and AV w/o e in the
# paper's 15/55/30 mix at every n_c = 0..30, with the paper campaign's seed, so that episode k at
# n_c is episode k of sumo_scenarios/highway3/paper-campaign.yaml's cells (common random numbers).
# examples/dqn/evaluate.py drives the DQN through the same episodes (ecosim.cell_seed) into the
# same database:
#   build/release/ecosim eval examples/dqn/compare-campaign.yaml --workers 2
name: dqn-compare
scenario: ../../sumo_scenarios/highway3/scenario.sumocfg
experiment: ../../sumo_scenarios/highway3/experiment.yaml
seed: 7000                       # the paper campaign's
episodes_per_cell: 300
episode_steps: 200               # [paper]
soc_start_pct: [15, 90]          # [paper]
cars: {from: 0, to: 30}          # [paper] n_c = 0..30
policies:
  av_with_e: ../../policies/av_with_e.policy
  av_without_e: ../../policies/av_without_e.policy
environments:
  mix:                           # [paper] 15/55/30 % level-0/1/2 cars
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
cells:
  - {policies: [av_with_e, av_without_e], environments: [mix]}
record:
  steps: none
  out: ../../results/dqn-compare.db
