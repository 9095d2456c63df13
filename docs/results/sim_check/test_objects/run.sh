#!/bin/bash
# usage: run.sh TAG HAND TRIALS SEED DEST: one report run on the test objects (oracle prior, both
# methods), from a frozen git worktree of TAG; writes DEST/command.txt (command, wall time, tag, commit)
set -e
tag=$1 hand=$2 trials=$3 seed=$4 dest=$(realpath -m "$5")
repo=$(git rev-parse --show-toplevel)
tree=/tmp/gtd-test-objects-$tag
[ -d "$tree" ] || git -C "$repo" worktree add --detach "$tree" "$tag"
cd "$tree"
export PYTHONPATH=$tree OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg
cmd="python -m sim_check.experiment --hand $hand --oracle-prior --objects test --trials $trials --seed $seed --workers 1 --snapshots 0 --failure-snapshots 0 --out $dest"
start=$(date +%s)
$cmd > /tmp/gtd-test-objects-$tag-$hand.log 2>&1
end=$(date +%s)
{
  echo "command: $cmd"
  echo "run from: a git worktree of tag $tag (commit $(git rev-parse HEAD))"
  echo "wall time: $((end - start)) s (2-core machine shared with other sessions, --workers 1)"
  echo "started: $(date -u -d @$start +%FT%TZ)"
} > "$dest/command.txt"
