#!/usr/bin/env bash
# The runs of README.md: [CODE=DIR] bash docs/results/sim_check/planner_dev/section/run.sh [CHECKPOINT]
# (the 122 development trials, oracle prior; with CHECKPOINT the same with that model, and
# NAME=model_before with CODE a `git worktree` of tag planner-v5 for the model's runs before).
exec bash "$(dirname "$0")/../dev_runs.sh" "$(dirname "$0")" "$@"
