# Training configuration of the energy-aware AV policy "AV w/ e" (paper section 1.4.5): 13
# observations (the 11 plus speed and SOC), reward R1 + R2, in the 15/55/30 mix of level-0, level-1
# and level-2 cars, SOC at the start uniform in [15, 90] %. Made with:
#   build/release/ecosim train policies/av_with_e.train.yaml
# Setting S0, seed 204, chosen by the frozen-policy reward among two settings x two
# seeds (docs/world.md). The run itself is policies/ring2100/av_with_e-S0-seed204.train.yaml: the same
# configuration, on byte-identical inputs.
scenario: ../sumo_scenarios/highway3/scenario.sumocfg
seed: 204
episodes: 50000              # [paper]
episode_steps: 200           # [paper]
traffic:
  cars: [21, 30]             # [paper, Algorithm 1]
  mix: {level0: 0.15, level1: 0.55, level2: 0.30}   # [paper]
  policies: {level0: level0, level1: level1.policy, level2: level2.policy}
ego:
  soc_start_pct: [15, 90]    # [paper]
  vehicle: ../data/vehicles/leaf40/vehicle.yaml
reward:
  w5: 5                      # R1 + R2 [paper]
record:
  steps: none
  out: av_with_e.train.db   # learning curves (table training_blocks)
training:
  name: av_with_e
  observations: 13
  min_visits: 40             # [paper] n for the AV
  block_episodes: 500
  checkpoint_episodes: 1000
  policy: av_with_e.policy
  learner: {rbar_correction: off, policy_step: visited, greedy_set: tried, epsilon: 0.01}
