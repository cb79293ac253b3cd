# Training configuration of the level-1 policy (spec section 4, paper Table 1.2): 11 observations,
# reward R1 (w5 = 0), against traffic of all level-0 cars. Made with:
#   build/release/ecosim train policies/level1.train.yaml
# Setting E0, seed 101, chosen by the frozen-policy reward among two settings x two
# seeds (docs/world.md). The run itself is policies/ring2100/level1-E0-seed101.train.yaml: the same
# configuration, on byte-identical inputs.
# Every key: docs/training.md and docs/experiment-config.md.
scenario: ../sumo_scenarios/highway3/scenario.sumocfg
seed: 101
episodes: 50000              # [paper]
episode_steps: 200           # [paper]
traffic:
  cars: [21, 30]             # [paper] n_c drawn per episode
  mix: {level0: 1, level1: 0, level2: 0}
  policies: {level0: level0, level1: level0, level2: level0}
ego:
  soc_start_pct: [15, 90]
  vehicle: ../data/vehicles/leaf40/vehicle.yaml
reward:
  w5: 0                      # R1 only [paper]
record:
  steps: none
  out: level1.train.db   # learning curves (table training_blocks)
training:
  name: level1
  observations: 11
  min_visits: 20             # [paper] n for level-k
  block_episodes: 500
  checkpoint_episodes: 1000
  policy: level1.policy
  learner: {rbar_correction: off, policy_step: visited, greedy_set: tried, epsilon: 0.2}
