#!/bin/bash
# usage: report.sh TAG [CHECKPOINT]: every test-object report run of one frozen code version,
# report seed 100, two at a time on a 2-core machine, into docs/results/sim_check/test_objects/:
# table placements (the whole reachable area, camera and light jitter); the three hands with the
# oracle prior, the Shadow hand with the trained model (CHECKPOINT), and clutter K = 3 with the
# target given to both (a) and to neither (b).
set -e
tag=$1 ck=$2
here=$(dirname "$(realpath "$0")")
for run in shadow_seed100 barrett_seed100 gripper_seed100 shadow_model_seed100 clutter_given_seed100 clutter_none_seed100; do
  if [ -e "$here/$run" ]; then echo "error: $here/$run exists: an earlier report run (git rm it, its figures to docs/history.md)" >&2; exit 2; fi
done
run() { bash "$here/run.sh" "$tag" "$here/$1" "${@:2}"; }
tree=/tmp/gtd-test-objects-$tag  # made once here, before runs start side by side
[ -d "$tree" ] || git -C "$here" worktree add --detach "$tree" "$tag"
common="--placement table --seed 100 --workers 1"
run shadow_seed100 --hand shadow --oracle-prior --trials 5 $common &
run barrett_seed100 --hand barrett --oracle-prior --trials 3 $common
run gripper_seed100 --hand gripper --oracle-prior --trials 3 $common
wait
if [ -n "$ck" ]; then run shadow_model_seed100 --hand shadow --checkpoint "$ck" --trials 5 $common & fi
clutter="--hand shadow --clutter 3 --trials 2 --oracle-prior --max-attempts 8 --width 320 --height 240 $common"
run clutter_given_seed100 $clutter --target given
run clutter_none_seed100 $clutter --target none
wait
