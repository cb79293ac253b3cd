# Evaluation against all-level-0 traffic (spec section 7, "vs level-0"), for `ecosim run` by hand
# and tools/world-sensitivity.sh (the sanity figures are a campaign now: sanity-campaign.yaml):
#   ecosim run sumo_scenarios/highway3/scenario.sumocfg --config sumo_scenarios/highway3/eval-vs-level0.yaml --ego-policy P
seed: 1000
episodes: 100
episode_steps: 200
traffic:
  cars: 25
  mix: {level0: 1, level1: 0, level2: 0}
  policies: {level0: level0, level1: level0, level2: level0}
ego:
  policy: level0
  soc_start_pct: [15, 90]
  vehicle: ../../data/vehicles/leaf40/vehicle.yaml
record:
  steps: none
  out: ../../results/eval-vs-level0.db
