#!/bin/bash
# usage: run.sh TAG DEST ARG...: one report run on the test objects from a frozen git worktree of
# TAG: `python -m sim_check.experiment --objects test ARG... --out DEST` (both methods in the same
# run); writes DEST/command.txt (command, wall time, tag, commit, load).
set -e
tag=$1 dest=$(realpath -m "$2")
shift 2
# gtd-sim-check would resume a folder of the same settings: an earlier tag's run must leave first
if [ -e "$dest" ]; then
  echo "error: $dest exists (an earlier report run; its figures go to docs/history.md): remove it first" >&2
  exit 2
fi
repo=$(git rev-parse --show-toplevel)
tree=/tmp/gtd-test-objects-$tag
[ -d "$tree" ] || git -C "$repo" worktree add --detach "$tree" "$tag"
cd "$tree"
export PYTHONPATH=$tree OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg
cmd="python -m sim_check.experiment --objects test $* --snapshots 0 --failure-snapshots 0 --out $dest"
start=$(date +%s)
$cmd > "/tmp/gtd-test-objects-$tag-$(basename "$dest").log" 2>&1
end=$(date +%s)
{
  echo "command: $cmd"
  echo "run from: a git worktree of tag $tag (commit $(git rev-parse HEAD))"
  echo "wall time: $((end - start)) s (2-core machine, load at the end: $(cut -d' ' -f1-3 /proc/loadavg))"
  echo "started: $(date -u -d @$start +%FT%TZ)"
  args=("$@")
  for i in "${!args[@]}"; do  # which model made the prior
    if [ "${args[$i]}" = --checkpoint ]; then
      ck=${args[$((i + 1))]}
      echo "checkpoint: $ck, sha256 $(sha256sum "$ck" | cut -c1-64)"
    fi
  done
} > "$dest/command.txt"
