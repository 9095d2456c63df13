#!/usr/bin/env bash
# Measure one checkpoint of the train-shapes comparison on the TUNE objects (never the test
# objects): IoU per object set on the tune-object frames, IoU on the current train objects' val
# split, and `--vision-only` on the tune objects (seed 7; 3 trials as the curve, and 10 trials).
# Usage: bash docs/results/vision/shapes/measure.sh CHECKPOINT NAME  -> docs/results/vision/shapes/NAME/
set -euo pipefail
ckpt=$1 out=docs/results/vision/shapes/$2
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg PYTHONPATH=$PWD
mkdir -p "$out"
uptime > "$out/uptime.txt"
python -m eval.cli --checkpoint "$ckpt" --data data/synth-tune-eval --split all \
  --out "$out/eval_tune" --no-progress --no-paper > "$out/eval_tune.txt"
python -m eval.cli --checkpoint "$ckpt" --data data/synth-sim-objects --split val \
  --out "$out/eval_train_val" --no-progress --no-paper > "$out/eval_train_val.txt"
rm -f "$out"/eval_*/confusion_matrix.png "$out"/eval_*/iou_bars.png  # keep the stored outputs small
for n in 3 10; do
  python -m sim_check.experiment --vision-only --checkpoint "$ckpt" --objects tune --trials $n \
    --seed 7 --workers 1 --out "$out/vision_only_tune_seed7_t$n" > "$out/vision_only_tune_seed7_t$n.txt" 2>&1
  rm -rf "$out/vision_only_tune_seed7_t$n/snapshots"
  grep "^vision on" "$out/vision_only_tune_seed7_t$n.txt" || true
done
uptime >> "$out/uptime.txt"
