#!/usr/bin/env bash
# The own-data recipe against its start weights and --config finetune, on a 20-image synthetic
# set of other objects than the start model saw. Run from the repository root:
#   bash docs/results/train/own/run.sh /tmp/own_exp
# Writes the runs (checkpoints stay in WORK, out of git) and copies the small outputs here.
set -euo pipefail
WORK=${1:-/tmp/own_exp}
HERE=docs/results/train/own
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=2 MUJOCO_GL=egl MPLBACKEND=Agg
mkdir -p "$WORK"
# start weights: the quickstart recipe on 200 household-object images (160x120)
python -m gtd.synth --out "$WORK/source" --n 200 --size 160x120 --objects household --seed 11 --workers 2 --quiet
python -m train.train --config quickstart --data "$WORK/source" --out "$WORK/start" epochs=4 data.workers=1
# the user's "own" data: 20 images of the YCB objects in the experiment layout, split 10/5/5
python -m gtd.synth --out "$WORK/target" --n 20 --size 160x120 --objects ycb --layout experiment --seed 5 --workers 2 --quiet --test-fraction 0.25 --val-fraction 0.25
python -m gtd.cli split "$WORK/target" --test-fraction 0.25 --val-fraction 0.25 --seed 5
# fine-tune both ways from the same start
python -m train.train --config finetune --data "$WORK/target" --out "$WORK/finetune" --weights "$WORK/start/best.pt" data.workers=1 data.synth_n=0
python -m train.train --config own --data "$WORK/target" --out "$WORK/own" --weights "$WORK/start/best.pt" data.workers=1
# the three on the target's test split (never used to choose anything; 5 images) and on 100 more
# images of the target's kind (seed 6), none of which any run saw
python -m gtd.synth --out "$WORK/heldout" --n 100 --size 160x120 --objects ycb --layout experiment --seed 6 --workers 2 --quiet
ls "$WORK/heldout/images" | sed 's/\.[a-z]*$//' > "$WORK/heldout/splits/all.txt"
for run in start finetune own; do
  python -m eval.cli --checkpoint "$WORK/$run/best.pt" --data "$WORK/target" --split test --out "$WORK/eval_$run" --no-progress --name "$run"
  python -m eval.cli --checkpoint "$WORK/$run/best.pt" --data "$WORK/heldout" --split all --out "$WORK/heldout_$run" --no-progress --name "$run"
done
for run in start finetune own; do
  mkdir -p "$HERE/$run"
  cp "$WORK/$run/config.yaml" "$HERE/$run/"
  cp "$WORK/$run/history.json" "$HERE/$run/"
  cp "$WORK/eval_$run/metrics.json" "$HERE/$run/test_metrics.json"
  cp "$WORK/heldout_$run/metrics.json" "$HERE/$run/heldout_metrics.json"
done
cp "$WORK/own/start_metrics.json" "$HERE/own/"
