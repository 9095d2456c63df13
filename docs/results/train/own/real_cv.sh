#!/usr/bin/env bash
# Choosing the own-data recipe on real photos without its test photos: 3-fold cross-validation
# over the real-photo set's 9 train and val photos (bench/real_photo_set/index.yaml). Run from the
# repository root after run.sh (it reuses run.sh's start weights):
#   bash docs/results/train/own/real_cv.sh /tmp/own_exp [SIM_CHECKPOINT]
# Needs apt-get install -y opencv-doc labelme-examples and pip install scikit-image (the photos).
#
# Protocol (written before this script's first run):
# - Photos: the 9 of the set's train and val splits; its 4 test photos are never read here.
# - Folds (held out / val / train), fixed by hand before any run so that each held-out group mixes
#   a many-part photo with a one- or two-part one:
#     fold 1: held out orange, coins, box_in_scene; val blox, smarties; train the other 4
#     fold 2: held out blox, apple, apc2016_obj3;   val orange, smarties; train the other 4
#     fold 3: held out smarties, rubberwhale1, pca_test1; val orange, blox; train the other 4
# - Start weights: run.sh's (the quickstart recipe on 200 synthetic household images). Per fold:
#   the start weights, --config finetune, and four variants of --config own, all from the same
#   start, training seed 0, best.pt chosen on the fold's 2 val photos:
#     own          the recipe as it stands
#     own_bb01     optim.backbone_lr=0.1 (the backbone at a tenth of the head's learning rate)
#     own_frozen   optim.backbone_lr=0 (only the head learns; norm statistics follow the photos)
#     own_320      data.size=[240,320] (twice the side)
# - Measure: mean IoU on the fold's 3 held-out photos (pooled pixels), then its mean over the folds.
# - Decision: the variant with the highest mean over the folds becomes the recipe if it is above
#   the start weights and finetune in that mean and in at least 2 of the 3 folds; otherwise the
#   recipe stays. Then real.sh runs once on the test photos with the recipe so chosen.
#
# Second stage (written after the first stage's results and the test run of its winner, own_320,
# before this stage's first run; the test photos are still never read here):
# - The first stage's winner lost on the test photos (0.026 against the start's 0.082): fine-tuning
#   on 4-7 photos forgets what the start weights knew about the photos it does not see. The
#   standard remedy for that is weight-space ensembling of the start and the fine-tuned weights
#   (WiSE-FT, Wortsman et al., CVPR 2022): own_320_wise = (1 - a) * start + a * own_320's best.pt,
#   every floating-point tensor of the state dict, a = 0.5 fixed in advance (the paper's default;
#   no value of a is chosen on these folds), computed by models.checkpoint.blend_weights from the
#   first stage's own_320 checkpoints (the same weights the recipe's blend would start from).
# - Decision: own_320_wise becomes the recipe (own.yaml's wise_alpha: 0.5) if its mean over the
#   folds is above the start weights', finetune's and own_320's, and it is above the start
#   weights and finetune in at least 2 of the 3 folds; otherwise the recipe stays. If it is
#   adopted, real.sh runs once on the test photos at a new git tag, and its result is reported
#   beside the two earlier test runs of the same 4 photos (a third look at them).
#
# Third stage (written after the second stage's result, before this stage's first run; the test
# photos are still never read here): a stronger start. The start weights so far (4 epochs on 200
# synthetic household renders) score near 0 on real photos. This stage starts from the `sim`
# recipe's checkpoint instead (docs/results/train/sim-idle: 960 renders of the train objects with
# the recipe's texture, light and camera randomisation, 8 epochs; pass it as the second argument,
# sha256 561251e9...), and runs per fold, as the first stage did: its own score (start_sim),
# --config finetune from it (finetune_sim) and --config own as it stands (320x240, own_sim).
# - Decision: if own_sim's mean over the folds is above start_sim's and finetune_sim's, and it is
#   above both in at least 2 of the 3 folds, real.sh runs once on the test photos from this start
#   (a third look at them, reported beside the earlier two) and the own-data docs recommend a
#   `sim`-recipe checkpoint as the start; own.yaml does not change. Otherwise nothing runs on the
#   test photos.
set -euo pipefail
WORK=${1:-/tmp/own_exp}
HERE=docs/results/train/own/real_cv
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} MUJOCO_GL=egl MPLBACKEND=Agg
R="$WORK/real_cv"
mkdir -p "$R"
[ -d "$R/data" ] || python bench/real_photo_set.py --out "$R/data"
S="$R/data/splits"
fold() {  # fold number, held-out photos, val photos; train = the other train/val photos
  local k=$1 held=$2 val=$3
  printf '%s\n' $held > "$S/cv${k}_held.txt"
  printf '%s\n' $val > "$S/cv${k}_val.txt"
  cat "$S/train.txt" "$S/val.txt" | grep -vxF -f "$S/cv${k}_held.txt" | grep -vxF -f "$S/cv${k}_val.txt" > "$S/cv${k}_train.txt"
}
fold 1 "orange coins box_in_scene" "blox smarties"
fold 2 "blox apple apc2016_obj3" "orange smarties"
fold 3 "smarties rubberwhale1 pca_test1" "orange blox"
declare -A VARIANT=(
  [own]=""
  [own_bb01]="optim.backbone_lr=0.1"
  [own_frozen]="optim.backbone_lr=0"
  [own_320]="data.size=[240,320]"
)
splits() { echo "data.train_split=cv$1_train data.val_split=cv$1_val data.test_split=null data.workers=1"; }
for k in 1 2 3; do
  F="$R/fold$k"
  mkdir -p "$F"
  [ -f "$F/finetune/best.pt" ] || python -m train.train --config finetune --data "$R/data" --out "$F/finetune" --weights "$WORK/start/best.pt" data.synth_n=0 $(splits $k)
  for v in own own_bb01 own_frozen own_320; do
    # shellcheck disable=SC2086
    [ -f "$F/$v/best.pt" ] || python -m train.train --config own --data "$R/data" --out "$F/$v" --weights "$WORK/start/best.pt" $(splits $k) ${VARIANT[$v]}
  done
  # second stage: own_320's best.pt blended with the start weights (a = 0.5)
  if [ ! -f "$F/own_320_wise/best.pt" ]; then
    mkdir -p "$F/own_320_wise"
    python - "$WORK/start/best.pt" "$F/own_320/best.pt" "$F/own_320_wise/best.pt" <<'PY'
import sys, torch
from models.checkpoint import blend_weights, read_checkpoint
from gtd.io import atomic_open
start, tuned = (read_checkpoint(p) for p in sys.argv[1:3])
tuned["state_dict"] = blend_weights(start["state_dict"], tuned["state_dict"], alpha=0.5)
with atomic_open(sys.argv[3]) as f:
    torch.save(tuned, f)
PY
  fi
  for run in start finetune own own_bb01 own_frozen own_320 own_320_wise; do
    ck="$F/$run/best.pt"
    [ "$run" = start ] && ck="$WORK/start/best.pt"
    [ -f "$F/eval_$run/metrics.json" ] || python -m eval.cli --checkpoint "$ck" --data "$R/data" --split "cv${k}_held" --out "$F/eval_$run" --no-progress --name "$run" --workers 1 > /dev/null
  done
done
# third stage: the sim recipe's checkpoint as the start (second argument)
SIM=${2:-}
if [ -n "$SIM" ]; then
  for k in 1 2 3; do
    F="$R/fold$k"
    [ -f "$F/finetune_sim/best.pt" ] || python -m train.train --config finetune --data "$R/data" --out "$F/finetune_sim" --weights "$SIM" data.synth_n=0 $(splits $k)
    [ -f "$F/own_sim/best.pt" ] || python -m train.train --config own --data "$R/data" --out "$F/own_sim" --weights "$SIM" $(splits $k)
    for run in start_sim finetune_sim own_sim; do
      ck="$F/$run/best.pt"
      [ "$run" = start_sim ] && ck="$SIM"
      [ -f "$F/eval_$run/metrics.json" ] || python -m eval.cli --checkpoint "$ck" --data "$R/data" --split "cv${k}_held" --out "$F/eval_$run" --no-progress --name "$run" --workers 1 > /dev/null
    done
  done
fi
rm -rf "$HERE"
mkdir -p "$HERE"
cp "$S"/cv*.txt "$HERE/"
python - "$R" "$HERE" <<'PY' | tee "$HERE/summary.md"
"""Held-out mean IoU per fold and run, the mean over the folds, and the protocol's decision."""
import json, sys
from pathlib import Path

work, here = Path(sys.argv[1]), Path(sys.argv[2])
folds = (1, 2, 3)


def held_out(run):
    return [json.loads((work / f"fold{k}" / f"eval_{run}" / "metrics.json").read_text())["mean_iou"] for k in folds]


def table(title, cols):
    """Print one Markdown table: a column per run, a row per fold, then the mean; return the means."""
    mean = {r: sum(v) / len(v) for r, v in cols.items()}
    print(f"| {title} | " + " | ".join(cols) + " |")
    print("|---|" + "---:|" * len(cols))
    for i, k in enumerate(folds):
        print(f"| fold {k} | " + " | ".join(f"{v[i]:.3f}" for v in cols.values()) + " |")
    print("| **mean of 3 folds** | " + " | ".join(f"{m:.3f}" for m in mean.values()) + " |")
    return mean


def wins(a, b):
    return sum(x > y for x, y in zip(a, b))


runs = ("start", "finetune", "own", "own_bb01", "own_frozen", "own_320")
iou = {r: held_out(r) for r in runs}
mean = table("held-out mean IoU", iou)
best = max(runs[2:], key=mean.get)
w1 = {b: wins(iou[best], iou[b]) for b in ("start", "finetune")}
ok = all(mean[best] > mean[b] and w1[b] >= 2 for b in w1)
print(f"\nhighest mean: {best}; above start in {w1['start']}/3 folds, above finetune in {w1['finetune']}/3; "
      + ("it becomes the recipe" if ok else "the recipe stays as it is"))
# second stage: own_320_wise against start, finetune and own_320 (its protocol in the header)
w = held_out("own_320_wise")
print()
mw = table("held-out mean IoU", {r: iou[r] for r in ("start", "finetune", "own_320")} | {"own_320_wise": w})["own_320_wise"]
wins2 = {b: wins(w, iou[b]) for b in ("start", "finetune")}
ok2 = all(mw > mean[b] for b in ("start", "finetune", "own_320")) and all(v >= 2 for v in wins2.values())
print(f"\nown_320_wise: above start in {wins2['start']}/3 folds, above finetune in {wins2['finetune']}/3; "
      + ("it becomes the recipe (wise_alpha 0.5)" if ok2 else "the recipe stays as it is"))
doc = {"iou": iou | {"own_320_wise": w}, "mean": mean | {"own_320_wise": mw}, "best": best, "adopted": ok, "wise_adopted": ok2}
# third stage: from the sim recipe's checkpoint (its protocol in the header)
if (work / "fold1" / "eval_own_sim" / "metrics.json").is_file():
    sim_runs = ("start_sim", "finetune_sim", "own_sim")
    s3 = {r: held_out(r) for r in sim_runs}
    print()
    m3 = table("held-out mean IoU, from the sim checkpoint", s3)
    wins3 = {b: wins(s3["own_sim"], s3[b]) for b in sim_runs[:2]}
    ok3 = all(m3["own_sim"] > m3[b] and wins3[b] >= 2 for b in wins3)
    print(f"\nown_sim: above start_sim in {wins3['start_sim']}/3 folds, above finetune_sim in {wins3['finetune_sim']}/3; "
          + ("real.sh runs once from the sim checkpoint" if ok3 else "nothing runs on the test photos"))
    doc |= {"sim_iou": s3, "sim_mean": m3, "sim_adopted": ok3}
(here / "summary.json").write_text(json.dumps(doc, indent=1) + "\n")
PY
