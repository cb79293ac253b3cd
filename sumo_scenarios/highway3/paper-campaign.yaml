# The paper's evaluation (spec section 7, Algorithm 2; the chapter's section 1.5.2): every policy of
# figures 1.4-1.6 in its traffic environments, at every density n_c = 0..30, 10,000 episodes of
# 200 s per cell, SOC at the start uniform in [15, 90] %. About 3 million episodes:
#   ecosim eval sumo_scenarios/highway3/paper-campaign.yaml --workers 2
#   ecosim report results/paper-campaign.db --out docs/results
# --episodes-per-cell N runs a smaller version of the same design (docs/evaluation.md).
name: paper
scenario: scenario.sumocfg
experiment: experiment.yaml      # kinematics, observation, reward, vehicle, initial state
seed: 7000
episodes_per_cell: 10000         # [paper]
episode_steps: 200               # [paper] 200 s of 1-s decisions
soc_start_pct: [15, 90]          # [paper]
cars: {from: 0, to: 30}          # [paper] n_c = 0..30
policies:
  av_with_e: ../../policies/av_with_e.policy
  av_without_e: ../../policies/av_without_e.policy
  fsm: fsm
  level0: level0
  level1: ../../policies/level1.policy
  level2: ../../policies/level2.policy
  # The paper's safety add-on around two of them (issue 20, docs/evaluation.md): series of their own.
  av_with_e+addon: {policy: ../../policies/av_with_e.policy, addon: return_to_lane}
  level1+addon: {policy: ../../policies/level1.policy, addon: return_to_lane}
environments:
  mix:                           # [paper] 15/55/30 % level-0/1/2 cars
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
  level0:
    mix: {level0: 1, level1: 0, level2: 0}
  level1:
    mix: {level0: 0, level1: 1, level2: 0}
    policies: {level1: ../../policies/level1.policy}
cells:
  # Figure 1.4: the three AV policies in the mix.
  - {policies: [av_with_e, av_without_e, fsm], environments: [mix]}
  # Figures 1.5 and 1.6: level-k and the AV policy vs level-0 and vs the mix.
  - {policies: [level0, level1, level2, av_with_e], environments: [level0, mix]}
  # Issue 20: AV w/ e and level-1 with the safety add-on, vs the mix (Figs. 1.4 and 1.5).
  - {policies: [av_with_e+addon, level1+addon], environments: [mix]}
  # Spec section 7's third environment, all level-1.
  - {policies: [av_with_e, av_without_e, fsm, level0, level1, level2], environments: [level1]}
record:
  steps: none
  out: ../../results/paper-campaign.db
