#!/usr/bin/env bash
# Measure one point of the training curve: IoU per object set on the object-set frames, the
# real-photo check (whole photo) and `--vision-only` on the TUNE objects (3 trials, seed 7; the
# test objects are run once per final checkpoint only), plus what the curve needs to place it.
# Usage: bash docs/results/vision/curve_point.sh CHECKPOINT NAME FRAMES HISTORY EPOCH
#   FRAMES: the run's training frames (its train split); HISTORY: its history.json; EPOCH: the epoch CHECKPOINT
#   is from (0-based). Writes docs/results/vision/curve/NAME/{point.json,eval/,real_photos.*,
#   vision_only_tune_seed7*}; docs/results/vision/curve.py makes the table and figure.
set -euo pipefail
ckpt=$1 name=$2 frames=$3 history=$4 epoch=$5 out=docs/results/vision/curve/$2
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg PYTHONPATH=$PWD
mkdir -p "$out"
python -m eval.cli --checkpoint "$ckpt" --data data/synth-objects-eval --split all \
  --out "$out/eval" --no-progress --no-paper > "$out/eval.txt"
rm -f "$out/eval/confusion_matrix.png" "$out/eval/iou_bars.png"  # keep the stored outputs small
python bench/real_photos.py --checkpoint "$ckpt" --out "$out" > "$out/real_photos.txt"
python -m sim_check.experiment --vision-only --checkpoint "$ckpt" --objects tune --trials 3 \
  --seed 7 --workers 1 --out "$out/vision_only_tune_seed7" > "$out/vision_only_tune_seed7.txt" 2>&1
rm -rf "$out/vision_only_tune_seed7/snapshots"
printf '{"checkpoint": "%s", "frames": %d, "history": "%s", "epoch": %d}\n' \
  "$ckpt" "$frames" "$history" "$epoch" > "$out/point.json"
tail -n 1 "$out/real_photos.txt"; grep "^vision on" "$out/vision_only_tune_seed7.txt" || true
