#!/usr/bin/env bash
# The low-parts probe (README): the generated objects, ours and the baseline on them (Shadow,
# oracle, table placements, 2 trials per object, development seeds 1 and 2), under the code of
# this checkout and under the two turn variants (turn_variants.patch, LOWV=x|half, in a
# worktree) and with an opposed thumb (opposed_thumb.patch, OPPOSED=1), then summary.md and the contacts of one trial:
#   bash docs/results/sim_check/planner_dev/low_parts/run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../../.." && pwd)
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
python "$here/make.py" /tmp/low_parts
wt=/tmp/gtd-low-parts-variants
[ -d "$wt" ] || { git -C "$root" worktree add -q --detach "$wt" HEAD && git -C "$wt" apply "$here/turn_variants.patch"; }
check() {  # CODE VARIANT OUT SEED
  (cd "$1" && LOWV=$2 PYTHONPATH=$1 python -m sim_check.experiment --hand shadow --oracle-prior \
    --objects /tmp/low_parts/low_parts.yaml --placement table --trials 2 --seed "$4" --workers 2 \
    --snapshots 0 --failure-snapshots 0 --out "$3" > /dev/null)
  echo "# LOWV=$2 python -m sim_check.experiment --hand shadow --oracle-prior --objects /tmp/low_parts/low_parts.yaml --placement table --trials 2 --seed $4 (code: $(git -C "$1" describe --tags --always --dirty))" > "$3/command.txt"
}
for s in 1 2; do check "$root" "" "$here/base_s$s" $s; done
check "$wt" x "$here/x_s1" 1
for control in friction05 mass005; do
  (cd "$root" && PYTHONPATH=$root python -m sim_check.experiment --hand shadow --oracle-prior \
    --objects /tmp/low_parts/low_parts_$control.yaml --placement table --trials 2 --seed 1 \
    --workers 2 --snapshots 0 --failure-snapshots 0 --out "$here/${control}_s1" > /dev/null)
done
for s in 1 2; do check "$wt" half "$here/half_s$s" $s; done
wt2=/tmp/gtd-low-parts-opposed
[ -d "$wt2" ] || { git -C "$root" worktree add -q --detach "$wt2" HEAD && git -C "$wt2" apply "$here/opposed_thumb.patch"; }
(cd "$wt2" && OPPOSED=1 PYTHONPATH=$wt2 python -m sim_check.experiment --hand shadow --oracle-prior \
  --objects /tmp/low_parts/low_parts.yaml --placement table --trials 2 --seed 1 --workers 2 \
  --snapshots 0 --failure-snapshots 0 --out "$here/opposed_s1" > /dev/null)
python "$here/summary.py" > "$here/summary.md"
cd "$root" && PYTHONPATH=$root python "$here/contacts.py" /tmp/low_parts/low_parts.yaml slab_b 0 1 > "$here/contacts_slab_b.txt"
