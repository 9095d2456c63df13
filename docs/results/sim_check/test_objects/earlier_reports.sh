#!/usr/bin/env bash
# The compare.txt of every earlier report, from git: tag planner-vN's tree still holds the report
# runs of planner-v(N-1) (report.sh's runs leave the tree only after the next tag), so
#   bash docs/results/sim_check/test_objects/earlier_reports.sh > docs/results/sim_check/test_objects/earlier_reports.txt
# prints each superseded report's per-object summary beside the tag that ran it.
set -eu
cd "$(dirname "$0")"
last=${1:-$(git tag --list 'planner-v*' | sed 's/planner-v//' | sort -n | tail -1)}
for n in $(seq 4 "$last"); do
  echo "# the report of planner-v$((n - 1)): git show planner-v$n:docs/results/sim_check/test_objects/compare.txt"
  git show "planner-v$n:docs/results/sim_check/test_objects/compare.txt"
  echo
done
