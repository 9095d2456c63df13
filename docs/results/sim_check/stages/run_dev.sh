#!/bin/bash
# usage: run_dev.sh CODE_DIR OUT_ROOT: Shadow, oracle, ycb6, 3 trials per object, development seeds 1-3
cd $1
export PYTHONPATH=$1 OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg
for seed in 1 2 3; do
  python -m sim_check.experiment --hand shadow --objects ycb6 --trials 3 --oracle-prior --seed $seed --snapshots 0 --failure-snapshots 0 --out $2/seed$seed > $2/seed$seed.log 2>&1
done
echo done
