# A quick campaign with the paper's design at a few densities and a few dozen episodes per cell,
# used by CI (tests/eval) and to try `ecosim eval`, `--check` and `ecosim report` in a minute:
#   ecosim eval sumo_scenarios/highway3/quick-campaign.yaml --check
#   ecosim report results/quick-campaign.db --out /tmp/quick-report
name: quick
scenario: scenario.sumocfg
experiment: experiment.yaml
seed: 7000
episodes_per_cell: 24
episode_steps: 200
soc_start_pct: [15, 90]
cars: [0, 10, 20, 30]
policies:
  av_with_e: ../../policies/av_with_e.policy
  av_without_e: ../../policies/av_without_e.policy
  fsm: fsm
  level0: level0
  level1: ../../policies/level1.policy
  level2: ../../policies/level2.policy
  # The paper's safety add-on around two of them (issue 20, docs/evaluation.md): series of their own.
  av_with_e+addon: {policy: ../../policies/av_with_e.policy, addon: return_to_lane}
  level1+addon: {policy: ../../policies/level1.policy, addon: return_to_lane}
environments:
  mix:
    mix: {level0: 0.15, level1: 0.55, level2: 0.30}
    policies: {level1: ../../policies/level1.policy, level2: ../../policies/level2.policy}
  level0:
    mix: {level0: 1, level1: 0, level2: 0}
cells:
  - {policies: [av_with_e, av_without_e, fsm], environments: [mix]}
  - {policies: [level0, level1, level2, av_with_e], environments: [level0, mix]}
  - {policies: [av_with_e+addon, level1+addon], environments: [mix]}
checks:
  # Example gates (docs/evaluation.md): bounds a CI job would hold a policy to.
  - name: level-0 never changes lane in empty traffic
    policy: level0
    environment: level0
    cars: 0
    metric: lane_changes
    statistic: estimate
    max: 0
  # With 24 episodes and none colliding, the Wilson interval's upper end is 13.8 %: a bound on
  # the upper end must leave room for the sample size.
  - name: AV w/ e collides in at most 15 % of empty-road episodes (upper 95 % bound)
    policy: av_with_e
    environment: mix
    cars: 0
    metric: collision_rate
    max: 15
  # A series with the safety add-on is gated like any other (issue 20).
  - name: AV w/ e with the add-on collides in at most 15 % of empty-road episodes (upper 95 % bound)
    policy: av_with_e+addon
    environment: mix
    cars: 0
    metric: collision_rate
    max: 15
record:
  steps: none
  out: ../../results/quick-campaign.db
