#!/bin/bash
# usage: run.sh CODE_DIR OUT_ROOT: --occlusion layouts, clutter K = 3, the tune objects, development
# seed 2, gripper, oracle prior: the covered fraction per trial (column occluded)
cd $1
export PYTHONPATH=$1 OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg
python -m sim_check.experiment --hand gripper --objects tune --clutter 3 --occlusion --target given --trials 1 --oracle-prior --max-attempts 4 --width 320 --height 240 --seed 2 --snapshots 0 --failure-snapshots 0 --out $2/occlusion > $2/occlusion.log 2>&1
echo done
