#!/bin/bash
# usage: run.sh CODE_DIR OUT_ROOT: clutter K = 3 on the tune objects, development seed 1, Shadow,
# oracle prior, table placements: (a) target given to both, (b) target given to neither
# (one after the other, one worker: the machine's 2 cores are shared)
cd $1
export PYTHONPATH=$1 OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg
S="python -m sim_check.experiment --hand shadow --objects tune --clutter 3 --placement table --trials 2 --oracle-prior --max-attempts 8 --width 320 --height 240 --seed 1 --workers 1 --snapshots 0 --failure-snapshots 0"
$S --target given --out $2/given > $2/given.log 2>&1
$S --target none --out $2/none > $2/none.log 2>&1
echo done
