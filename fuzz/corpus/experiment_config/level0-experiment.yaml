# Experiment for tests: the shipped scenario with every driver, the ego included, on the level-0
# rule (the shipped experiment.yaml uses the trained policies). Tests pass --out.
seed: 1
episodes: 10
episode_steps: 200
traffic:
  cars: 25
  mix: {level0: 0.15, level1: 0.55, level2: 0.30}
  policies: {level0: level0, level1: level0, level2: level0}
ego:
  policy: level0
  soc_start_pct: [15, 90]
  vehicle: ../../data/vehicles/leaf40/vehicle.yaml
