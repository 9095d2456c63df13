#!/usr/bin/env bash
# Evaluate one checkpoint: IoU per object set on the object-set frames (train, test and ycb6
# objects, seed 1000, the sim recipe's scene options; rendered by render.py) and the real-photo
# check (bench/real_photos.py: every split of the real-photo set, whole photos and --context 3). Usage: bash docs/results/vision/evaluate.sh CHECKPOINT NAME
#   writes docs/results/vision/NAME/{eval/,real_photos.json,real_photos.txt}
set -euo pipefail
ckpt=$1 name=$2 out=docs/results/vision/$2
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 MUJOCO_GL=egl MPLBACKEND=Agg PYTHONPATH=$PWD
mkdir -p "$out"
python -m eval.cli --checkpoint "$ckpt" --data data/synth-objects-eval --split all \
  --out "$out/eval" --no-progress --no-paper | tee "$out/eval.txt"
rm -f "$out/eval/confusion_matrix.png" "$out/eval/iou_bars.png"  # keep the stored outputs small
python bench/real_photos.py --checkpoint "$ckpt" --out "$out" | tee "$out/real_photos.txt"
mkdir -p "$out/context3"  # each box in a window 3 times its size, at the training size
python bench/real_photos.py --checkpoint "$ckpt" --context 3 --out "$out/context3" | tee "$out/context3/real_photos.txt"
