#!/usr/bin/env bash
# The five OpenCV sample scans (/tmp/gtd_scans/scans.yaml, made by docs/results/objects/import_scans/run.sh),
# 2 trials each, seed 5, table placements, Shadow, oracle prior:
#   CODE=DIR bash docs/results/sim_check/planner_dev/stalled/scans.sh NAME   # into stalled/NAME
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=$here/${1:?usage: CODE=DIR scans.sh NAME}
cd "${CODE:-$here/../../../../..}"
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
start=$(date +%s)
python -m sim_check.experiment --objects /tmp/gtd_scans/scans.yaml --oracle-prior --placement table \
  --trials 2 --seed 5 --workers 2 --snapshots 0 --failure-snapshots 0 --out "$out" > /dev/null
echo "# python -m sim_check.experiment --objects /tmp/gtd_scans/scans.yaml --oracle-prior --placement table --trials 2 --seed 5 (code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s)" > "$out/command.txt"
