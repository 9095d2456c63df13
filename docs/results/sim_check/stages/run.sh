#!/bin/bash
# usage: run.sh CODE_DIR OUT_ROOT: five small oracle experiments (three hands, clutter K = 3, 3 shards merged)
set -e
cd $1
export PYTHONPATH=$1 OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg
S="python -m sim_check.experiment"
for hand in shadow barrett gripper; do
  $S --hand $hand --objects tuna_fish_can,banana,chips_can,apple --trials 2 --oracle-prior --max-attempts 10 --seed 1 --out $2/$hand > $2/$hand.log 2>&1
done
$S --hand shadow --objects apple,orange,tomato_soup_can --clutter 3 --trials 2 --oracle-prior --max-attempts 6 --width 320 --height 240 --seed 2 --failure-snapshots 2 --out $2/clutter > $2/clutter.log 2>&1
for i in 0 1 2; do $S --hand barrett --objects banana,orange --trials 3 --oracle-prior --max-attempts 6 --seed 3 --shard $i/3 --out $2/sharded >> $2/sharded.log 2>&1; done
$S --merge $2/sharded >> $2/sharded.log 2>&1
echo done
