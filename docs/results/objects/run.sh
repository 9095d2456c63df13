#!/usr/bin/env bash
# gtd-data objects on every shipped object set; output and timing in docs/results/objects/.
set -u
cd "$(dirname "$0")/../../.."
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl
for set in ycb6 household train tune test; do
  { echo "\$ gtd-data objects $set --out /tmp/objects_$set"
    /usr/bin/time -f "wall %e s" python -m gtd.cli objects "$set" --out "/tmp/objects_$set" 2>&1
    echo "exit $?"; } > "docs/results/objects/$set.txt" 2>&1
done
