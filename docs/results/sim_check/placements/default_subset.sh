#!/bin/bash
# usage: sub.sh CODE_DIR OUT_ROOT : a subset of stages/run.sh
set -e
cd $1
export PYTHONPATH=$1 OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg
S="python -m sim_check.experiment"
$S --hand shadow --objects tuna_fish_can,banana --trials 1 --oracle-prior --max-attempts 10 --seed 1 --snapshots 0 --failure-snapshots 0 --out $2/shadow > $2/shadow.log 2>&1
$S --hand shadow --objects apple,orange,tomato_soup_can --clutter 3 --trials 1 --oracle-prior --max-attempts 6 --width 320 --height 240 --seed 2 --snapshots 0 --failure-snapshots 0 --out $2/clutter > $2/clutter.log 2>&1
echo done
