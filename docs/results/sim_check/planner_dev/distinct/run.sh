#!/usr/bin/env bash
# The runs of README.md: [CODE=DIR] bash docs/results/sim_check/planner_dev/distinct/run.sh [CHECKPOINT]
# (the Shadow hand's 122 development trials, oracle prior; with CHECKPOINT the same with that
# model); the jaw hands: CODE=DIR OUT=distinct bash ../stalled_jaws/run.sh HAND NAME.
exec bash "$(dirname "$0")/../dev_runs.sh" "$(dirname "$0")" "$@"
