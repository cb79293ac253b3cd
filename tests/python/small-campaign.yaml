# examples/dqn/compare-campaign.yaml at two densities, two short episodes per cell: the campaign
# the Python tests drive Env through (test_env.py, test_dqn_example.py).
name: python-small
scenario: ../../sumo_scenarios/highway3/scenario.sumocfg
experiment: ../../sumo_scenarios/highway3/experiment.yaml
seed: 7000
episodes_per_cell: 2
episode_steps: 40
soc_start_pct: [15, 90]
cars: [0, 20]
policies:
  av_with_e: ../../policies/av_with_e.policy
  av_without_e: ../../policies/av_without_e.policy
environments:
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
cells:
  - {policies: [av_with_e, av_without_e], environments: [mix]}
record:
  steps: none
  out: python-small.db
