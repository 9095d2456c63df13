#!/usr/bin/env bash
# Stage 3 of README.md: bash docs/results/sim_check/planner_dev/turns/run_model.sh CHECKPOINT
# (after ../../pybullet_dev/run.sh made the meshes' object file)
set -eu
ck=$(realpath "${1:?usage: run_model.sh CHECKPOINT}")
cd "$(dirname "$0")/../../../../.."
here=docs/results/sim_check/planner_dev/turns
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
run() {  # OUT OPTIONS...
  local out=$1 start=$(date +%s); shift
  python -m sim_check.experiment --checkpoint "$ck" --workers 2 --snapshots 0 --failure-snapshots 0 \
    --out "$out" "$@" > /dev/null
  { echo "# checkpoint sha256 $(sha256sum "$ck" | cut -c1-64)"
    echo "# code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s"; } > "$out/command.txt"
}
for k in 0 4; do for seed in 1 2; do
  run "$here/model_k${k}_s$seed" --objects tune --trials 2 --seed $seed --switch-after $k
done; done
run "$here/pybullet_model_k4_s5" --objects /tmp/pbdata_import/pybullet_dev.yaml --placement table \
  --trials 2 --seed 5 --switch-after 4
