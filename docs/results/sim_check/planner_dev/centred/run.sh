#!/usr/bin/env bash
# The runs of README.md: [CODE=DIR] bash docs/results/sim_check/planner_dev/centred/run.sh
# (the 122 development trials, oracle prior; CODE: the code that runs, default this checkout).
exec bash "$(dirname "$0")/../dev_runs.sh" "$(dirname "$0")"
