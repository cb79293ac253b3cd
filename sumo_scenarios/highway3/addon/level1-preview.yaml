# Issue 20, a first measurement before the reproduction: the retrained level-1 (issue 18, part 4)
# with and without the safety add-on against the mix of the retrained level-1 and level-2, at
# three densities, 500 episodes per cell (the issue's measure is 1,000 per cell at n_c = 0..30,
# in paper-campaign.yaml, once the AV policies are retrained):
#   ecosim eval sumo_scenarios/highway3/addon/level1-preview.yaml --workers 2
#   ecosim report results/addon-level1-preview.db --out /tmp/addon-preview
name: addon-level1-preview
scenario: ../scenario.sumocfg
experiment: ../experiment.yaml
seed: 7000
episodes_per_cell: 500
episode_steps: 200
soc_start_pct: [15, 90]
cars: [10, 20, 30]
policies:
  level1: ../../../policies/world18/level1-E0-seed101.policy
  level1+addon: {policy: ../../../policies/world18/level1-E0-seed101.policy, addon: return_to_lane}
environments:
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../../policies/world18/level1-E0-seed101.policy, level2: ../../../policies/world18/level2-E0-seed203.policy}
cells:
  - {policies: [level1, level1+addon], environments: [mix]}
record:
  steps: none
  out: ../../../results/addon-level1-preview.db
