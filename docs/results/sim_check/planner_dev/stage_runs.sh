#!/usr/bin/env bash
# A stage's runs (its README.md): the 40 low-part trials, then the 122 development trials with the
# oracle and with the `sim` model; needs /tmp/low_parts/low_parts.yaml (low_parts/make.py) and
# /tmp/pbdata_import/pybullet_dev.yaml (../pybullet_dev/run.sh):
#   bash docs/results/sim_check/planner_dev/stage_runs.sh STAGE_DIR /work/runs/sim/best.pt
set -eu
here=$(realpath "${1:?usage: stage_runs.sh STAGE_DIR SIM_CHECKPOINT}")
ck=${2:?usage: stage_runs.sh STAGE_DIR SIM_CHECKPOINT}
dev=$(cd "$(dirname "$0")" && pwd)
cd "$dev/../../../.."
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
for s in 1 2; do
  start=$(date +%s)
  python -m sim_check.experiment --hand shadow --oracle-prior --objects /tmp/low_parts/low_parts.yaml \
    --placement table --trials 2 --seed $s --workers 2 --snapshots 0 --failure-snapshots 0 \
    --out "$here/low_s$s" > /dev/null
  echo "# python -m sim_check.experiment --hand shadow --oracle-prior --objects /tmp/low_parts/low_parts.yaml --placement table --trials 2 --seed $s (code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s)" > "$here/low_s$s/command.txt"
done
bash "$dev/dev_runs.sh" "$here"
bash "$dev/dev_runs.sh" "$here" "$ck"
