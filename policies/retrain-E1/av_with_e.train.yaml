# av_with_e retrained with the study's setting E1 (the Rbar correction, eps = 0.2), against traffic of the
# study's E1 level-1 (policies/study/level1-E1-seed101.policy) and level2.policy beside this file. Made with:
#   /tmp/studybin/ecosim (built from a0ec5a3) train policies/retrain-E1/av_with_e.train.yaml
scenario: ../../sumo_scenarios/highway3/scenario.sumocfg
seed: 103
episodes: 50000              # [paper]
episode_steps: 200           # [paper]
traffic:
  cars: [21, 30]             # [paper, Algorithm 1]
  mix: {level0: 0.15, level1: 0.55, level2: 0.30}   # [paper]
  policies: {level0: level0, level1: ../study/level1-E1-seed101.policy, level2: level2.policy}
ego:
  soc_start_pct: [15, 90]    # [paper]
  vehicle: ../../data/vehicles/leaf40/vehicle.yaml
reward:
  w5: 5                      # R1 + R2 [paper]
record:
  steps: none
  out: training-curves.db
training:
  name: av_with_e
  observations: 13
  min_visits: 40             # [paper] n for the AV
  block_episodes: 500
  checkpoint_episodes: 1000
  policy: av_with_e.policy
  learner: {rbar_correction: on, policy_step: visited, greedy_set: tried, epsilon: 0.2}
