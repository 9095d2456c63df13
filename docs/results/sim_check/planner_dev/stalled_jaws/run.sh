#!/usr/bin/env bash
# CODE=WORKTREE [OUT=DIR] bash run.sh HAND NAME: the jaw hand's 122 development trials into
# DIR/NAME_s1, NAME_s2, NAME_pybullet_s5 (DIR default: this folder; oracle prior; needs
# /tmp/pbdata_import/pybullet_dev.yaml, ../pybullet_dev/run.sh)
set -eu
here=$(realpath "${OUT:-$(dirname "$0")}")
hand=${1:?usage: CODE=DIR run.sh HAND NAME} name=${2:?usage: CODE=DIR run.sh HAND NAME}
cd "${CODE:?}"
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
check() {
  local out=$1 start=$(date +%s); shift
  python -m sim_check.experiment --hand "$hand" --oracle-prior --workers 2 --snapshots 0 --failure-snapshots 0 --out "$out" "$@" > /dev/null
  echo "# python -m sim_check.experiment --hand $hand --oracle-prior $* (code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s)" > "$out/command.txt"
}
for seed in 1 2; do check "$here/${name}_s$seed" --objects tune --trials 2 --seed $seed; done
check "$here/${name}_pybullet_s5" --objects /tmp/pbdata_import/pybullet_dev.yaml --placement table --trials 2 --seed 5
