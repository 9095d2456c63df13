#!/usr/bin/env bash
# The own-data recipe against its start weights and --config finetune, on synthetic 20-image sets
# of other objects than the start model saw. Run from the repository root:
#   bash docs/results/train/own/run.sh /tmp/own_exp
# Writes the runs (checkpoints stay in WORK, out of git) and copies the small outputs here.
#
# Protocol (written before this script's run; it was run once, as written):
# - Start weights: one model, the quickstart recipe for 4 epochs on 200 household-object images
#   (gtd-synth --objects household --seed 11), trained once; every run below starts from its
#   best.pt.
# - Five replicates, target seeds S = 101..105. Replicate S: 20 images of the YCB objects in the
#   experiment layout (gtd-synth --seed S), split 10 train / 5 val / 5 test by `gtd-data split
#   --seed S`; its held-out set: 200 more images of the same kind from seed S + 100, which no run
#   sees and nothing is chosen on.
# - Per replicate: --config finetune and --config own from the start weights, training seed S,
#   the recipes as train/configs/{finetune,own}.yaml stand (own was not retuned after its
#   single-seed result). Inside a run the model is chosen on val only (best.pt; own: early
#   stopping on val, the start weights kept when no validation beats them).
# - Primary measure: held-out mean IoU (200 images) of start, finetune and own. Per replicate the
#   paired differences own - start and own - finetune; over the five replicates their mean with a
#   95 % paired t interval (4 degrees of freedom) and the sign count. "own beats X" holds when the
#   interval's lower end is above 0.
# - Reported beside, no decision on them: the 5-image test splits and the 5-image val scores.
set -euo pipefail
WORK=${1:-/tmp/own_exp}
SEEDS=${SEEDS:-"101 102 103 104 105"}
HERE=docs/results/train/own
export PYTHONPATH=$PWD OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=2 MUJOCO_GL=egl MPLBACKEND=Agg
mkdir -p "$WORK"
# start weights: the quickstart recipe on 200 household-object images (160x120); kept if WORK has them
if [ ! -f "$WORK/start/best.pt" ]; then
  python -m gtd.synth --out "$WORK/source" --n 200 --size 160x120 --objects household --seed 11 --workers 2 --quiet
  python -m train.train --config quickstart --data "$WORK/source" --out "$WORK/start" epochs=4 data.workers=1
fi
for S in $SEEDS; do
  R="$WORK/s$S"
  echo "== replicate $S"
  # the user's "own" data: 20 images of the YCB objects in the experiment layout, split 10/5/5
  python -m gtd.synth --out "$R/target" --n 20 --size 160x120 --objects ycb --layout experiment --seed "$S" --workers 2 --quiet --test-fraction 0.25 --val-fraction 0.25
  python -m gtd.cli split "$R/target" --test-fraction 0.25 --val-fraction 0.25 --seed "$S"
  # 200 held-out images of the same kind from another seed
  python -m gtd.synth --out "$R/heldout" --n 200 --size 160x120 --objects ycb --layout experiment --seed $((S + 100)) --workers 2 --quiet
  ls "$R/heldout/images" | sed 's/\.[a-z]*$//' > "$R/heldout/splits/all.txt"
  # fine-tune both ways from the same start
  python -m train.train --config finetune --data "$R/target" --out "$R/finetune" --weights "$WORK/start/best.pt" data.workers=1 data.synth_n=0 seed="$S"
  python -m train.train --config own --data "$R/target" --out "$R/own" --weights "$WORK/start/best.pt" data.workers=1 seed="$S"
  for run in start finetune own; do
    ck="$R/$run/best.pt"
    [ "$run" = start ] && ck="$WORK/start/best.pt"
    python -m eval.cli --checkpoint "$ck" --data "$R/target" --split test --out "$R/eval_$run" --no-progress --name "$run" --workers 1
    python -m eval.cli --checkpoint "$ck" --data "$R/heldout" --split all --out "$R/heldout_$run" --no-progress --name "$run" --workers 1
  done
done
# the small outputs: the start run once, then per replicate
rm -rf "$HERE/start" "$HERE/finetune" "$HERE/own" "$HERE"/s[0-9]*
mkdir -p "$HERE/start"
cp "$WORK/start/config.yaml" "$WORK/start/history.json" "$HERE/start/"
for S in $SEEDS; do
  R="$WORK/s$S"
  for run in start finetune own; do
    mkdir -p "$HERE/s$S/$run"
    [ "$run" = start ] || cp "$R/$run/config.yaml" "$R/$run/history.json" "$HERE/s$S/$run/"
    cp "$R/eval_$run/metrics.json" "$HERE/s$S/$run/test_metrics.json"
    cp "$R/heldout_$run/metrics.json" "$HERE/s$S/$run/heldout_metrics.json"
  done
  cp "$R/own/start_metrics.json" "$HERE/s$S/own/"
done
python - "$HERE" $SEEDS <<'PY' | tee "$HERE/summary.md"
"""Per-replicate and mean numbers; the paired t interval of the protocol."""
import json, math, sys
from pathlib import Path
from scipy import stats

here, seeds = Path(sys.argv[1]), sys.argv[2:]
runs = ("start", "finetune", "own")
load = lambda p: json.loads(p.read_text())
rows = {}
for s in seeds:
    d = here / f"s{s}"
    val = {"start": load(d / "own" / "start_metrics.json")["mean_iou"]}
    for r in ("finetune", "own"):
        # best.pt: the best validation, or the start weights when none beat them
        val[r] = max([val["start"]] + [e["mean_iou"] for e in load(d / r / "history.json")])
    rows[s] = {
        r: {
            "heldout": load(d / r / "heldout_metrics.json")["mean_iou"],
            "test": load(d / r / "test_metrics.json")["mean_iou"],
            "val": val[r],
            "heldout_per_class": {k: v["iou"] for k, v in load(d / r / "heldout_metrics.json")["per_class"].items()},
        }
        for r in runs
    }

def paired(measure, a, b):
    diffs = [rows[s][a][measure] - rows[s][b][measure] for s in seeds]
    n = len(diffs)
    mean = sum(diffs) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in diffs) / (n - 1)) if n > 1 else float("nan")
    half = stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n) if n > 1 else float("nan")
    return {"diffs": diffs, "mean": mean, "low": mean - half, "high": mean + half,
            "positive": sum(x > 0 for x in diffs), "n": n}

summary = {"seeds": seeds, "rows": rows, "paired": {}}
print("| replicate (target seed / held-out seed) | start | finetune | own | own - start | own - finetune |")
print("|---|---:|---:|---:|---:|---:|")
for m, label in (("heldout", "held-out, 200 images"), ("test", "test split, 5 images"), ("val", "val, 5 images")):
    for s in seeds:
        v = rows[s]
        print(f"| {label}: {s} / {int(s) + 100} | {v['start'][m]:.3f} | {v['finetune'][m]:.3f} | {v['own'][m]:.3f} "
              f"| {v['own'][m] - v['start'][m]:+.3f} | {v['own'][m] - v['finetune'][m]:+.3f} |")
    means = {r: sum(rows[s][r][m] for s in seeds) / len(seeds) for r in runs}
    ps, pf = paired(m, "own", "start"), paired(m, "own", "finetune")
    summary["paired"][m] = {"own-start": ps, "own-finetune": pf, "means": means}
    cell = lambda p: f"{p['mean']:+.3f} [{p['low']:+.3f}, {p['high']:+.3f}], {p['positive']}/{p['n']} > 0"
    print(f"| **{label}: mean** | {means['start']:.3f} | {means['finetune']:.3f} | {means['own']:.3f} | {cell(ps)} | {cell(pf)} |")
print()
print("Brackets: 95 % paired t interval over the replicates; n/N > 0: replicates where own scored higher.")
print()
print("| held-out (mean over replicates) | " + " | ".join(rows[seeds[0]]["own"]["heldout_per_class"]) + " |")
print("|---|" + "---:|" * 6)
for r in runs:
    per = [[rows[s][r]["heldout_per_class"][k] for s in seeds] for k in rows[seeds[0]][r]["heldout_per_class"]]
    pcs = [sum(x for x in xs if not math.isnan(x)) / max(1, sum(not math.isnan(x) for x in xs)) for xs in per]
    print(f"| {r} | " + " | ".join(f"{x:.3f}" for x in pcs) + " |")
(here / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
PY
