# Evaluation in the 15/55/30 mix of level-0, level-1 and level-2 cars (spec section 7, "vs mix"),
# with the shipped level-1 and level-2 policies, for `ecosim run` by hand (the sanity figures are
# a campaign now: sanity-campaign.yaml):
#   ecosim run sumo_scenarios/highway3/scenario.sumocfg --config sumo_scenarios/highway3/eval-vs-mix.yaml --ego-policy P
seed: 2000
episodes: 100
episode_steps: 200
traffic:
  cars: 25
  mix: {level0: 0.15, level1: 0.55, level2: 0.30}
  policies: {level0: level0, level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
ego:
  policy: level0
  soc_start_pct: [15, 90]
  vehicle: ../../data/vehicles/leaf40/vehicle.yaml
record:
  steps: none
  out: ../../results/eval-vs-mix.db
