#!/usr/bin/env bash
# This check's runs (README.md): planner-v12 and planner-v15 on the fresh development trials.
#   bash docs/results/sim_check/planner_dev/fresh_v15/run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../../.." && pwd)
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
for tag in planner-v12 planner-v15; do
  tree=/tmp/gtd-fresh-$tag
  [ -d "$tree" ] || git -C "$root" worktree add -q --detach "$tree" "$tag"
  v=${tag#planner-}
  SEEDS="3 4" MESH_SEED=6 NAME="${v}_dev" CODE=$tree bash "$here/../dev_runs.sh" "$here"
  for s in 3 4; do
    (cd "$tree" && PYTHONPATH=$tree python -m sim_check.experiment --hand shadow --oracle-prior \
      --objects /tmp/low_parts/low_parts.yaml --placement table --trials 2 --seed $s --workers 2 \
      --snapshots 0 --failure-snapshots 0 --out "$here/${v}_low_s$s" > /dev/null
     echo "# python -m sim_check.experiment --hand shadow --oracle-prior --objects /tmp/low_parts/low_parts.yaml --placement table --trials 2 --seed $s (code: $(git describe --tags --always))" > "$here/${v}_low_s$s/command.txt")
  done
done
