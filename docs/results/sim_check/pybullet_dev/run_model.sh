#!/usr/bin/env bash
# The README's model runs on the 43 standing pybullet_data meshes (after run.sh made the object file):
#   bash docs/results/sim_check/pybullet_dev/run_model.sh runs/sim/best.pt
set -eu
ck=$(realpath "${1:?usage: run_model.sh CHECKPOINT}")
cd "$(dirname "$0")/../../../.."
here=docs/results/sim_check/pybullet_dev
objects=/tmp/pbdata_import/pybullet_dev.yaml
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
note() {  # note OUT START: the command's provenance into OUT/command.txt
  { echo "# bash $here/run_model.sh CHECKPOINT (WORKERS=${WORKERS:-2}), $(date -u +%F) on $(nproc --all) CPU cores"
    echo "# checkpoint sha256 $(sha256sum "$ck" | cut -c1-64)"
    echo "# code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - $2 )) s"; } > "$1/command.txt"
}
start=$(date +%s)
# --vision-only takes the centre placement only (the loop below runs on the table placements)
python -m sim_check.experiment --vision-only --checkpoint "$ck" --objects "$objects" \
  --trials 2 --seed 5 --workers "${WORKERS:-2}" --out "$here/vision_sim_s5"
note "$here/vision_sim_s5" "$start"
start=$(date +%s)
python -m sim_check.experiment --objects "$objects" --checkpoint "$ck" --placement table \
  --trials 2 --seed 5 --workers "${WORKERS:-2}" --snapshots 0 --failure-snapshots 0 \
  --out "$here/shadow_sim_s5"
note "$here/shadow_sim_s5" "$start"
