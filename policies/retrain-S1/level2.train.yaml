# Level-2 retrained with the learner settings chosen by the study (S1: the Rbar correction), against
# traffic of the study's S1 level-1 policy (seed 101, the shipped level-1 seed). Made with:
#   /tmp/studybin/ecosim (built from 8abc085) train policies/retrain-S1/level2.train.yaml
scenario: ../../sumo_scenarios/highway3/scenario.sumocfg
seed: 102
episodes: 50000              # [paper]
episode_steps: 200           # [paper]
traffic:
  cars: [21, 30]             # [paper] n_c drawn per episode
  mix: {level0: 0, level1: 1, level2: 0}
  policies: {level0: level0, level1: ../study/level1-S1-seed101.policy, level2: level0}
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
  learner: {rbar_correction: on, policy_step: visited, greedy_set: tried}
