#!/usr/bin/env bash
# The runs of README.md: [CODE=DIR] bash docs/results/sim_check/planner_dev/centred/run.sh
# (the 122 development trials, oracle prior; CODE: the code that runs, default this checkout).
# Needs the 43 meshes of ../../pybullet_dev (its run.sh makes /tmp/pbdata_import/pybullet_dev.yaml).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cd "${CODE:-$here/../../../../..}"
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
check() {  # OUT OPTIONS...: one gtd-sim-check run, its command and code beside it
  local out=$1 start=$(date +%s); shift
  python -m sim_check.experiment --oracle-prior --workers 2 --snapshots 0 --failure-snapshots 0 --out "$out" "$@" > /dev/null
  echo "# python -m sim_check.experiment --oracle-prior $* (code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s)" > "$out/command.txt"
}
for seed in 1 2; do check "$here/dev_s$seed" --objects tune --trials 2 --seed $seed; done
check "$here/dev_pybullet_s5" --objects /tmp/pbdata_import/pybullet_dev.yaml --placement table --trials 2 --seed 5
