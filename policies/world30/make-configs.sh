#!/usr/bin/env bash
# The configurations of issue 30's retraining on the 1800-m ring (docs/world.md, "Issue 30"):
#   policies/world30/make-configs.sh level1 | level2 LEVEL1.policy | av LEVEL1.policy LEVEL2.policy
# (tools/make-retrain-configs.sh says what each writes).
exec "$(dirname "$0")/../../tools/make-retrain-configs.sh" world30 "issue 30, part 4" "$@"
