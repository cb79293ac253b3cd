# level2 retrained with the study's setting E1 (the Rbar correction, eps = 0.2), against traffic of the
# study's E1 level-1 (policies/study/level1-E1-seed101.policy). Made with:
#   /tmp/studybin/ecosim (built from a0ec5a3) train policies/retrain-E1/level2.train.yaml
scenario: ../../sumo_scenarios/highway3/scenario.sumocfg
seed: 102
episodes: 50000              # [paper]
episode_steps: 200           # [paper]
traffic:
  cars: [21, 30]             # [paper] n_c drawn per episode
  mix: {level0: 0, level1: 1, level2: 0}
  policies: {level0: level0, level1: ../study/level1-E1-seed101.policy, level2: level0}
ego:
  soc_start_pct: [15, 90]
  vehicle: ../../data/vehicles/leaf40/vehicle.yaml
reward:
  w5: 0                      # R1 only [paper]
record:
  steps: none
  out: training-curves.db    # learning curves (table training_blocks)
training:
  name: level2
  observations: 11
  min_visits: 20             # [paper] n for level-k
  block_episodes: 500
  checkpoint_episodes: 1000
  policy: level2.policy
  learner: {rbar_correction: on, policy_step: visited, greedy_set: tried, epsilon: 0.2}
