#!/usr/bin/env bash
# The runs of README.md: [CODE=DIR] bash docs/results/sim_check/planner_dev/low_wraps/run.sh RUN [CHECKPOINT]
#   RUN = before | after: run 1 (the low large-wrap meshes, seeds 6 and 7); before: CODE a
#         `git worktree` of tag planner-v3
#   RUN = dev: run 2 (the 122 development trials, oracle prior)
#   RUN = model CHECKPOINT: run 3 (the same 122 trials with the `sim` model); model_before:
#         the same from CODE a `git worktree` of tag planner-v3
# CODE: the code that runs (default: this checkout). Needs the 43 meshes of ../../pybullet_dev
# (its run.sh makes /tmp/pbdata_import/pybullet_dev.yaml).
set -eu
run=${1:?usage: [CODE=DIR] run.sh before|after|dev|model [CHECKPOINT]}
here=$(cd "$(dirname "$0")" && pwd)
data=/tmp/pbdata_import
python - "$data/pybullet_dev.yaml" "$data/low_wraps.yaml" <<'PY'
import sys, yaml
doc = yaml.safe_load(open(sys.argv[1]))
doc["objects"] = [o for o in doc["objects"] if o["name"] in ("pb_jenga", "pb_785")]
yaml.safe_dump(doc, open(sys.argv[2], "w"), sort_keys=False)
PY
cd "${CODE:-$here/../../../../..}"
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
prior=(--oracle-prior) name=dev
if [ "$run" = model ] || [ "$run" = model_before ]; then
  ck=$(realpath "${2:?run.sh $run CHECKPOINT}"); prior=(--checkpoint "$ck") name=$run
fi
check() {  # OUT OPTIONS...: one gtd-sim-check run, its command and code beside it
  local out=$1 start=$(date +%s); shift
  python -m sim_check.experiment --workers 2 --snapshots 0 --failure-snapshots 0 --out "$out" "$@" > /dev/null
  { echo "# python -m sim_check.experiment $* (code: $(git describe --tags --always --dirty); wall $(( $(date +%s) - start )) s)"
    if [ -n "${ck:-}" ]; then echo "# checkpoint sha256 $(sha256sum "$ck" | cut -c1-64)"; fi; } > "$out/command.txt"
}
case $run in
  before|after)
    for seed in 6 7; do
      check "$here/${run}_s$seed" --oracle-prior --objects "$data/low_wraps.yaml" --placement table --trials 4 --seed $seed
    done ;;
  dev|model|model_before)
    for seed in 1 2; do
      check "$here/${name}_s$seed" --objects tune --trials 2 --seed $seed "${prior[@]}"
    done
    check "$here/${name}_pybullet_s5" --objects "$data/pybullet_dev.yaml" --placement table --trials 2 --seed 5 "${prior[@]}" ;;
  *) echo "unknown run $run" >&2; exit 2 ;;
esac
