# Training configuration of the benchmark AV policy "AV w/o e" (paper section 1.4.6): 11
# observations (spec section 4: speed and SOC only for the energy-aware policy), reward R1 only, in the 15/55/30 mix of level-0, level-1
# and level-2 cars, SOC at the start uniform in [15, 90] %. Made with:
#   build/release/ecosim train policies/av_without_e.train.yaml
# Setting E0, seed 205, chosen by the frozen-policy reward among two settings x two
# seeds (docs/world.md). The run itself is policies/ring2100/av_without_e-E0-seed205.train.yaml: the same
# configuration, on byte-identical inputs.
scenario: ../sumo_scenarios/highway3/scenario.sumocfg
seed: 205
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
  w5: 0                      # R1 only [paper]
record:
  steps: none
  out: av_without_e.train.db   # learning curves (table training_blocks)
training:
  name: av_without_e
  observations: 11
  min_visits: 40             # [paper] n for the AV
  block_episodes: 500
  checkpoint_episodes: 1000
  policy: av_without_e.policy
  learner: {rbar_correction: off, policy_step: visited, greedy_set: tried, epsilon: 0.2}
