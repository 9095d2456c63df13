"""The train-shapes comparison's table from the stored outputs (README.md here).

python docs/results/vision/shapes/summarise.py > docs/results/vision/shapes/summary.md
"""

import csv
import json
from collections import defaultdict
from pathlib import Path

HERE = Path(__file__).parent
ROOT = HERE.parents[3]
RUNS = {  # name: (objects, train frames, epochs, history.json)
    "current-360": ("current (11)", 360, 8, HERE / "current-360/train/history.json"),
    "shapes-360": ("shapes (311)", 360, 8, HERE / "shapes-360/train/history.json"),
    "sim-idle": ("current (11)", 960, 8, ROOT / "docs/results/train/sim-idle/history.json"),
    "shapes-960": ("shapes (311)", 960, 8, HERE / "shapes-960/train/history.json"),
    "shapes-2160": ("shapes (311)", 2160, 4, HERE / "shapes-2160/train/history.json"),
    "current-960-rgbd": (
        "current (11), RGB-D",
        960,
        8,
        HERE / "current-960-rgbd/train/history.json",
    ),
    "shapes-960-rgbd": ("shapes (311), RGB-D", 960, 8, HERE / "shapes-960-rgbd/train/history.json"),
    "current-960-s1": ("current (11), seed 1", 960, 8, HERE / "current-960-s1/train/history.json"),
    "current-960-rgbd-s1": (
        "current (11), RGB-D, seed 1",
        960,
        8,
        HERE / "current-960-rgbd-s1/train/history.json",
    ),
    # the fifth stage (README.md): this machine's build of the recipe, and the recipe's objects
    # with 39 pybullet_data blobs
    "sim-here": ("current (11), another build", 960, 8, HERE / "sim-here/train/history.json"),
    "meshes-960": ("current (11) + 39 blobs", 960, 8, HERE / "meshes-960/train/history.json"),
}


def vision(name: str, trials: int) -> str:
    s = json.loads((HERE / name / f"vision_only_tune_seed7_t{trials}/vision.json").read_text())
    s = s["summary"]
    return f"{100 * s['accepted_rate']:.1f} % / {100 * s['on_object_rate']:.1f} %"


def objects_accepted(name: str) -> str:
    """Tune objects whose s* is accepted on most of their 10 frames (trials of one object are
    not independent: this is the count that matters)."""
    by: defaultdict[str, list[int]] = defaultdict(list)
    with open(HERE / name / "vision_only_tune_seed7_t10/vision.csv") as f:
        for row in csv.DictReader(f):
            by[row["object"]].append(int(row["accepted"]))
    return f"{sum(2 * sum(v) > len(v) for v in by.values())} of {len(by)}"


def main() -> None:
    print(
        "| run | objects | train frames | epochs | own val mean IoU (best) "
        "| **tune objects: s\\* accepted / p' on object, 90 frames** | objects mostly accepted "
        "| same, 27 frames "
        "| mean IoU, tune objects (150 frames) | mean IoU, current train objects' val (120) |"
    )
    print("|---|---|---:|---:|---:|---|---:|---|---:|---:|")
    for name, (objects, frames, epochs, history) in RUNS.items():
        if not (HERE / name / "eval_tune/metrics.json").is_file():
            continue
        val = max(e["mean_iou"] for e in json.loads(history.read_text()))
        tune = json.loads((HERE / name / "eval_tune/metrics.json").read_text())["mean_iou"]
        train = json.loads((HERE / name / "eval_train_val/metrics.json").read_text())["mean_iou"]
        print(
            f"| {name} | {objects} | {frames} | {epochs} | {val:.3f} | {vision(name, 10)} "
            f"| {objects_accepted(name)} | {vision(name, 3)} | {tune:.3f} | {train:.3f} |"
        )


if __name__ == "__main__":
    main()
