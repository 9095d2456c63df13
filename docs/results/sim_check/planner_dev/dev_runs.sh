#!/usr/bin/env bash
# The 122 development trials of a planner stage (tune objects seeds 1 and 2, the 43 meshes of
# ../pybullet_dev seed 5 at table placements; Shadow hand, 2 trials per object):
#   [CODE=DIR] bash docs/results/sim_check/planner_dev/dev_runs.sh STAGE_DIR [CHECKPOINT]
# into STAGE_DIR/dev_s1, dev_s2, dev_pybullet_s5 with the oracle prior, or with CHECKPOINT into
# STAGE_DIR/model_s1, model_s2, model_pybullet_s5 (its sha256 in each command.txt); NAME=PREFIX
# names them PREFIX_s1 ... instead; SEEDS="3 4" MESH_SEED=6 run other development seeds (default
# 1 2 and 5); HAND=gripper|barrett another hand. CODE: the code that runs (default: this checkout). Needs /tmp/pbdata_import/pybullet_dev.yaml
# (made by ../pybullet_dev/run.sh).
set -eu
stage=$(realpath "${1:?usage: [CODE=DIR] dev_runs.sh STAGE_DIR [CHECKPOINT]}")
here=$(cd "$(dirname "$0")" && pwd)
prior=(--hand "${HAND:-shadow}" --oracle-prior) name=dev ck=
if [ -n "${2:-}" ]; then ck=$(realpath "$2"); prior=(--hand "${HAND:-shadow}" --checkpoint "$ck") name=model; fi
name=${NAME:-$name}
cd "${CODE:-$here/../../../..}"
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
check() {  # OUT OPTIONS...: one gtd-sim-check run, its command and code beside it
  local out=$1 start=$(date +%s); shift
  python -m sim_check.experiment "${prior[@]}" --workers 2 --snapshots 0 --failure-snapshots 0 --out "$out" "$@" > /dev/null
  { echo "# python -m sim_check.experiment ${prior[*]} $* (code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s)"
    if [ -n "$ck" ]; then echo "# checkpoint sha256 $(sha256sum "$ck" | cut -c1-64)"; fi; } > "$out/command.txt"
}
for seed in ${SEEDS:-1 2}; do check "$stage/${name}_s$seed" --objects tune --trials 2 --seed $seed; done
mesh=${MESH_SEED:-5}
check "$stage/${name}_pybullet_s$mesh" --objects /tmp/pbdata_import/pybullet_dev.yaml --placement table --trials 2 --seed $mesh
