# Experiment configuration for `ecosim run sumo_scenarios/highway3/scenario.sumocfg`.
# Every key is documented, with its unit and default, in docs/experiment-config.md; relative paths
# are taken from this file's directory. [paper] values are the chapter's, [chosen] ours.
seed: 1
episodes: 10
episode_steps: 200            # 1-s decisions per episode [paper]
traffic:
  cars: 25                    # n_c surrounding cars; a range [21, 30] draws n_c per episode
  mix: {level0: 0.15, level1: 0.55, level2: 0.30}   # [paper] level of each car
  # The shipped policies, trained with `ecosim train policies/<name>.train.yaml`.
  policies: {level0: level0, level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
ego:
  policy: ../../policies/av_with_e.policy   # AV w/ e, the energy-aware policy
  soc_start_pct: [15, 90]     # [paper] uniform
  vehicle: ../../data/vehicles/leaf40/vehicle.yaml
initial_state:
  min_gap_m: 10               # [chosen] same-lane bumper gap at the start
  speed_mps: [20, 25]         # [chosen] uniform
record:
  steps: all                  # per-step rows of every episode (needed for replay)
  out: ../../results/highway3.db
