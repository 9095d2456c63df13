"""Print the ablation table from the stored outputs: per folder NAME of docs/results/vision,
the mean IoU on all object-set frames and per set (eval/metrics.json) and the real-photo hits
(real_photos.json). python docs/results/vision/summarise.py NAME... > docs/results/vision/summary.md"""

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def fmt(x: object) -> str:
    return "n/a" if x is None else f"{x:.3f}"


def main(names: list[str]) -> None:
    print(
        "| run | all frames | train objects | test objects | ycb6 | photos: preferred | photos: accepted |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    constant = None
    for name in names:
        m = json.loads((HERE / name / "eval" / "metrics.json").read_text())
        sets = m.get("object_sets", {})
        cells = [fmt(m["mean_iou"])] + [
            fmt(sets.get(s, {}).get("mean_iou")) for s in ("train", "test", "ycb6")
        ]
        rp = HERE / name / "real_photos.json"
        if rp.is_file():
            doc = json.loads(rp.read_text())
            (model,) = doc["models"].values()
            n = model["objects"]
            cells += [f"{model['preferred']} of {n}", f"{model['accepted']} of {n}"]
            constant = doc["best_constant"] | {"n": n}
        else:
            cells += ["(RGB-D: no depth)", ""]
        print(f"| {name} | " + " | ".join(cells) + " |")
    if constant:
        print(
            f"\nbest constant answer on the photos ({constant['grasp_type']}): preferred "
            f"{constant['preferred']} of {constant['n']}, accepted {constant['accepted']} of {constant['n']}"
        )


if __name__ == "__main__":
    main(sys.argv[1:])
