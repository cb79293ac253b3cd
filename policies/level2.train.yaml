# Training configuration of the level-2 policy (spec section 4, paper Table 1.2): 11 observations,
# reward R1 (w5 = 0), against traffic of all level-1 cars. Made with:
#   build/release/ecosim train policies/level2.train.yaml
# Setting S0, seed 203, chosen by the frozen-policy reward among two settings x two
# seeds (docs/world.md). The run itself is policies/ring2100/level2-S0-seed203.train.yaml: the same
# configuration, on byte-identical inputs.
# Every key: docs/training.md and docs/experiment-config.md.
scenario: ../sumo_scenarios/highway3/scenario.sumocfg
seed: 203
episodes: 50000              # [paper]
episode_steps: 200           # [paper]
traffic:
  cars: [21, 30]             # [paper] n_c drawn per episode
  mix: {level0: 0, level1: 1, level2: 0}
  policies: {level0: level0, level1: level1.policy, level2: level0}
ego:
  soc_start_pct: [15, 90]
  vehicle: ../data/vehicles/leaf40/vehicle.yaml
reward:
  w5: 0                      # R1 only [paper]
record:
  steps: none
  out: level2.train.db   # learning curves (table training_blocks)
training:
  name: level2
  observations: 11
  min_visits: 20             # [paper] n for level-k
  block_episodes: 500
  checkpoint_episodes: 1000
  policy: level2.policy
  learner: {rbar_correction: off, policy_step: visited, greedy_set: tried, epsilon: 0.01}
