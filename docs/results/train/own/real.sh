#!/usr/bin/env bash
# The own-data recipe against its start weights and --config finetune on the real-photo set
# (bench/real_photo_set.py: photos that installed packages ship, hand polygons). Run from the
# repository root after run.sh (it reuses run.sh's start weights):
#   bash docs/results/train/own/real.sh /tmp/own_exp
# Needs apt-get install -y opencv-doc labelme-examples and pip install scikit-image (the photos).
#
# Protocol (written before this script's first run):
# - The set's own split by photo (bench/real_photo_set/index.yaml): train 7 / val 2 / test 3 when
#   this was written (a 13th photo in test since: 4).
# - Start weights: run.sh's (the quickstart recipe, 4 epochs on 200 synthetic household images);
#   --config finetune and --config own from them, training seed 0, the recipes as they stand.
#   Inside a run the model is chosen on the 2 val photos only (best.pt).
# - Reported: mean IoU on the test photos (pooled over their pixels), and per test photo (classes
#   absent from a photo's labels and predictions left out). A few photos decide nothing by
#   themselves: the numbers are reported, not tested. The val numbers are reported beside.
set -euo pipefail
WORK=${1:-/tmp/own_exp}
HERE=docs/results/train/own/real
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=2 MUJOCO_GL=egl MPLBACKEND=Agg
R="$WORK/real"
rm -rf "$R"  # a rerun starts over (gtd-train refuses an existing run folder)
python bench/real_photo_set.py --out "$R/data"
python -m train.train --config finetune --data "$R/data" --out "$R/finetune" --weights "$WORK/start/best.pt" data.workers=1 data.synth_n=0
python -m train.train --config own --data "$R/data" --out "$R/own" --weights "$WORK/start/best.pt" data.workers=1
# one split file per test photo, for the per-photo numbers
while read -r id; do echo "$id" > "$R/data/splits/photo_$id.txt"; done < "$R/data/splits/test.txt"
rm -rf "$HERE"
for run in start finetune own; do
  ck="$R/$run/best.pt"
  [ "$run" = start ] && ck="$WORK/start/best.pt"
  mkdir -p "$HERE/$run"
  for split in test val $(sed 's/^/photo_/' "$R/data/splits/test.txt"); do
    python -m eval.cli --checkpoint "$ck" --data "$R/data" --split "$split" --out "$R/eval_${run}_$split" --no-progress --name "$run" --workers 1 > /dev/null
  done
  cp "$R/eval_${run}_test/metrics.json" "$HERE/$run/test_metrics.json"
  cp "$R/eval_${run}_val/metrics.json" "$HERE/$run/val_metrics.json"
  [ "$run" = start ] || cp "$R/$run/config.yaml" "$R/$run/history.json" "$HERE/$run/"
done
python - "$R" "$HERE" $(cat "$R/data/splits/test.txt") <<'PY' | tee "$HERE/summary.md"
"""Test, per-photo and val mean IoU of start, finetune and own."""
import json, sys
from pathlib import Path

work, here, photos = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3:]
runs = ("start", "finetune", "own")
iou = lambda run, split: json.loads((work / f"eval_{run}_{split}" / "metrics.json").read_text())["mean_iou"]
splits = ["test", *[f"photo_{p}" for p in photos], "val"]
table = {run: {s: iou(run, s) for s in splits} for run in runs}
print("| mean IoU | " + " | ".join(runs) + " |")
print("|---|" + "---:|" * len(runs))
for s in splits:
    label = {"test": f"test split ({len(photos)} photos)", "val": "val split (selects best.pt)"}.get(s, f"test photo `{s[6:]}`")
    print(f"| {label} | " + " | ".join(f"{table[r][s]:.3f}" for r in runs) + " |")
(here / "summary.json").write_text(json.dumps(table, indent=1) + "\n")
PY
