#!/usr/bin/env bash
# The runs of README.md: bash docs/results/sim_check/planner_dev/turns/run.sh PYBULLET_WHEEL [HAND K...]
#   no HAND: the Shadow runs (tune seeds 1, 2 with K = 0, 4, 8; the 43 meshes with K = 4, 8);
#   HAND K...: the tune objects, seeds 1, 2, with that hand and each K.
#   FALLBACK=power: stage 4 (shadow_fb_s1, shadow_fb_s2, pybullet_fb_s5).
#   STAGE=weak_ names the folders of stage 2 (shadow_weak_k4_s1, ...); STAGE=weak_ KS="4" for its runs.
set -eu
wheel=${1:?usage: run.sh PYBULLET_WHEEL [HAND K...]}
cd "$(dirname "$0")/../../../../.."
here=docs/results/sim_check/planner_dev/turns
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
tune() {  # HAND K SEED
  local out=$here/${1}_${STAGE:-}k${2}_s${3} start=$(date +%s)
  python -m sim_check.experiment --hand "$1" --oracle-prior --objects tune --trials 2 --seed "$3" \
    --switch-after "$2" --workers 2 --snapshots 0 --failure-snapshots 0 --out "$out" > /dev/null
  echo "# code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s" > "$out/command.txt"
}
if [ -n "${FALLBACK:-}" ]; then  # stage 4
  for seed in 1 2; do
    out=$here/shadow_fb_s$seed start=$(date +%s)
    python -m sim_check.experiment --oracle-prior --objects tune --trials 2 --seed $seed --fallback "$FALLBACK" \
      --workers 2 --snapshots 0 --failure-snapshots 0 --out "$out" > /dev/null
    echo "# code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s" > "$out/command.txt"
  done
  bash docs/results/sim_check/pybullet_dev/run.sh "$wheel" shadow_s5_fb "--fallback $FALLBACK"
  mv docs/results/sim_check/pybullet_dev/shadow_s5_fb "$here/pybullet_fb_s5"
  exit 0
fi
if [ $# -gt 1 ]; then
  hand=$2; shift 2
  for k in "$@"; do tune "$hand" "$k" 1; tune "$hand" "$k" 2; done
  exit 0
fi
for k in ${KS:-0 4 8}; do tune shadow $k 1; tune shadow $k 2; done
for k in ${KS:-4 8}; do
  bash docs/results/sim_check/pybullet_dev/run.sh "$wheel" "shadow_s5_${STAGE:-}k$k" "--switch-after $k"
  mv "docs/results/sim_check/pybullet_dev/shadow_s5_${STAGE:-}k$k" "$here/pybullet_${STAGE:-}k${k}_s5"
done
