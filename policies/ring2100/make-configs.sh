#!/usr/bin/env bash
# The configurations of issue 30's retraining on the adjusted 2100-m ring (docs/world.md, "On the
# 2100-m ring"):
#   policies/ring2100/make-configs.sh level1 | level2 LEVEL1.policy | av LEVEL1.policy LEVEL2.policy
# (tools/make-retrain-configs.sh says what each writes).
exec "$(dirname "$0")/../../tools/make-retrain-configs.sh" ring2100 "issue 30, part 4, the 2100-m ring" "$@"
