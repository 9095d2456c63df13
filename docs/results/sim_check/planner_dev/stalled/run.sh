#!/usr/bin/env bash
# The runs of README.md: [CODE=DIR] bash docs/results/sim_check/planner_dev/stalled/run.sh [CHECKPOINT]
# (the 122 development trials, oracle prior; with CHECKPOINT the same with that model).
exec bash "$(dirname "$0")/../dev_runs.sh" "$(dirname "$0")" "$@"
