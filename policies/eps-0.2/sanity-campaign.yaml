# The sanity figures of this folder's policies (tools/sanity-eval.sh): sumo_scenarios/highway3/
# sanity-campaign.yaml with this folder's level-1, level-2 and AV policies, as egos and as the
# mix's level-1/level-2 cars. The policy files are not in git (policies/README.md: bring them back
# with git restore, or train them again), then, from the repository top:
#   tools/sanity-eval.sh policies/eps-0.2/sanity-campaign.yaml
name: sanity-eval-eps-0.2
scenario: ../../sumo_scenarios/highway3/scenario.sumocfg
experiment: ../../sumo_scenarios/highway3/experiment.yaml
seed: 1000
episodes_per_cell: 100
episode_steps: 200
soc_start_pct: [15, 90]
cars: [25]
policies:
  level0: level0
  level1: level1.policy
  level2: level2.policy
  av_with_e: av_with_e.policy
  av_without_e: av_without_e.policy
  fsm: fsm
environments:
  level0:
    mix: {level0: 1, level1: 0, level2: 0}
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: level1.policy, level2: level2.policy}
cells:
  - {policies: [level0, level1, level2, av_with_e, av_without_e, fsm], environments: [level0, mix]}
record:
  steps: none
  out: ../../results/sanity-eval-eps-0.2.db
