#!/usr/bin/env bash
# The learner-settings study of docs/training.md: full-length level-1 trainings (policies/
# level1.train.yaml, 50,000 episodes) under each learner setting and training seed, two at a time,
# each into its own curves database and log under policies/study/. The objective is the final
# average reward Rbar (training_blocks.average_reward of the last block), never evaluation results.
#   tools/learner-study.sh [SETTING...]     (default: every setting below)
# Settings: name and the training.learner keys it sets (E0/E1: S0/S1 with eps = 0.2;
# G0/G1: E0/E1 with gamma_tau_steps = 1e5) (the rest as in level1.train.yaml). Only
# exact combinations: the policy step at every observation is exact only without the Rbar
# correction (tests/rl/jaakkola_dense_test.cpp), so it is not combined with it here.
set -euo pipefail
cd "$(dirname "$0")/.."
ecosim="${ECOSIM:-build/release/ecosim}"
declare -A settings=(
  [S0]="{rbar_correction: off, policy_step: visited, greedy_set: tried}"
  [S1]="{rbar_correction: on, policy_step: visited, greedy_set: tried}"
  [S2]="{rbar_correction: off, policy_step: all, greedy_set: tried}"
  [S3]="{rbar_correction: on, policy_step: visited, greedy_set: all}"
  [E0]="{rbar_correction: off, policy_step: visited, greedy_set: tried, epsilon: 0.2}"
  [E1]="{rbar_correction: on, policy_step: visited, greedy_set: tried, epsilon: 0.2}"
  [G0]="{rbar_correction: off, policy_step: visited, greedy_set: tried, epsilon: 0.2, gamma_tau_steps: 1e5}"
  [G1]="{rbar_correction: on, policy_step: visited, greedy_set: tried, epsilon: 0.2, gamma_tau_steps: 1e5}"
)
seeds=(101 202 303)
names=("$@")
((${#names[@]})) || names=(S1 S3 S2 S0)
out=policies/study
mkdir -p "$out"
jobs_file=$(mktemp)
for s in "${names[@]}"; do
  [[ -n "${settings[$s]:-}" ]] || { echo "learner-study: unknown setting $s" >&2; exit 2; }
  for seed in "${seeds[@]}"; do
    name="level1-$s-seed$seed"
    # The shipped configuration with the seed, the learner setting and the outputs set from the
    # command line (ecosim train --set); paths are relative to the configuration, in policies/.
    printf '%s\n' "train policies/level1.train.yaml --set seed=$seed --set record.out=study/$name.db --set training.policy=study/$name.policy --set 'training.learner=${settings[$s]}' > $out/$name.log 2>&1" >> "$jobs_file"
  done
done
# COMMANDS_ONLY=1 prints the ecosim arguments of each training and stops (for tools/train-queue.sh).
[[ "${COMMANDS_ONLY:-0}" == 1 ]] && { cat "$jobs_file"; rm -f "$jobs_file"; exit 0; }
# Two trainings at a time (2 cores); each logs to its .log under policies/study/.
xargs -P 2 -d '\n' -I{} sh -c "'$ecosim' {}" < "$jobs_file"
rm -f "$jobs_file"
for db in "$out"/level1-*.db; do
  printf '%s ' "$(basename "$db" .db)"
  sqlite3 "$db" "SELECT episodes_end, average_reward FROM training_blocks ORDER BY block DESC LIMIT 1"
done
