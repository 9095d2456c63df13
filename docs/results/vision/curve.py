"""The training curve of the `sim` recipe from the stored outputs: every folder
docs/results/vision/curve/NAME/ written by curve_point.sh (point.json, eval/metrics.json,
real_photos.json, vision_only_tune_seed7/vision.json) is one point, placed by its run's
history.json (val mean IoU of its epoch, training images seen, loaded wall minutes up to it).
Prints a markdown table and writes curve.png beside this file.

    python docs/results/vision/curve.py > docs/results/vision/curve.md
"""

import json
import sys
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]

# the targets, drawn as lines (the tune objects stand in for the test objects)
TARGETS = {"C0": 0.5, "C2": 0.85, "C3": 0.9}  # colour of the series: val IoU, accepted, on object
PHOTO_TARGET = 7


def load_point(folder: Path) -> dict[str, Any]:
    point = json.loads((folder / "point.json").read_text())
    history = json.loads((ROOT / point["history"]).read_text())
    upto = history[: point["epoch"] + 1]
    frames_train = point["frames"]
    ev = json.loads((folder / "eval" / "metrics.json").read_text())
    sets = ev.get("object_sets", {})
    photos = json.loads((folder / "real_photos.json").read_text())
    (model,) = photos["models"].values()
    vision = json.loads((folder / "vision_only_tune_seed7" / "vision.json").read_text())["summary"]
    return {
        "name": folder.name,
        "run": Path(point["history"]).parent.name,  # the training run the point comes from
        "train_frames": frames_train,
        "epochs": len(upto),
        "images_seen": frames_train * len(upto),
        "minutes": sum(h["seconds"] for h in upto) / 60,
        "val_iou": upto[-1]["mean_iou"],
        "iou_train": sets.get("train", {}).get("mean_iou"),
        "iou_test": sets.get("test", {}).get("mean_iou"),
        "iou_ycb6": sets.get("ycb6", {}).get("mean_iou"),
        "tune_frames": vision["frames"],
        "accepted": vision["accepted_rate"],
        "on_object": vision["on_object_rate"],
        "agreement": vision["agreement"],
        **photo_counts(model),
    }


def photo_counts(model: dict[str, Any]) -> dict[str, Any]:
    """Preferred / accepted hits on the real-photo set's test split and on all its photos."""
    test, every = model["splits"]["test"], model["splits"]["all"]
    return {
        "photos_preferred": test["preferred"],
        "photos_accepted": test["accepted"],
        "photos_n": test["n"],
        "photos_all_preferred": every["preferred"],
        "photos_all_n": every["n"],
        "constant": test["best_constant"],
        "constant_all": every["best_constant"],
    }


def table(points: list[dict[str, Any]]) -> str:
    rows = [
        "| point | train frames | epochs | images seen | train minutes (loaded) | val mean IoU "
        "| IoU train / test / ycb6 objects | tune objects: s* accepted / p' on object / s* agreement "
        "| real photos, test split: preferred / accepted | all photos: preferred |",
        "|---|---:|---:|---:|---:|---:|---|---|---|---|",
    ]
    for p in points:
        f = lambda x: "n/a" if x is None else f"{x:.3f}"  # noqa: E731
        rows.append(
            f"| {p['name']} | {p['train_frames']} | {p['epochs']} | {p['images_seen']} "
            f"| {p['minutes']:.1f} | {p['val_iou']:.3f} "
            f"| {f(p['iou_train'])} / {f(p['iou_test'])} / {f(p['iou_ycb6'])} "
            f"| {100 * p['accepted']:.1f} % / {100 * p['on_object']:.1f} % / "
            f"{100 * p['agreement']:.1f} % ({p['tune_frames']} frames) "
            f"| {p['photos_preferred']} / {p['photos_accepted']} of {p['photos_n']} "
            f"| {p['photos_all_preferred']} of {p['photos_all_n']} |"
        )
    c, a, p0 = points[0]["constant"], points[0]["constant_all"], points[0]
    rows.append(
        f"\ntargets: val mean IoU 0.5 (the issue's is on the test split), s* accepted 85 %, "
        f"p' on the object 90 % (the issue's are on the test objects; tune objects here), "
        f"real photos {10 * PHOTO_TARGET} % preferred; the best constant answer gets "
        f"{c['preferred']} / {c['accepted']} of {p0['photos_n']} on the test split "
        f"({c['grasp_type']}) and {a['preferred']} of {p0['photos_all_n']} preferred on all "
        f"photos ({a['grasp_type']})"
    )
    return "\n".join(rows)


def figure(points: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    runs: dict[str, list[dict[str, Any]]] = {}
    for p in points:
        runs.setdefault(p["run"], []).append(p)
    series = [
        ("val mean IoU", "val_iou", "C0"),
        ("IoU test objects", "iou_test", "C1"),
        ("s* accepted (tune)", "accepted", "C2"),
        ("p' on object (tune)", "on_object", "C3"),
        ("real photos preferred (test split)", "photos_frac", "C4"),
    ]
    markers = "osd^v<>"
    for ax, x, label in (
        (axes[0], "images_seen", "training images seen"),
        (axes[1], "minutes", "training minutes (loaded 2-core machine)"),
    ):
        for i, ps in enumerate(runs.values()):
            ps = sorted(ps, key=lambda p: p[x])
            for _name, key, colour in series:
                ys = [
                    p["photos_preferred"] / p["photos_n"] if key == "photos_frac" else p[key]
                    for p in ps
                ]
                ax.plot([p[x] for p in ps], ys, marker=markers[i % len(markers)], color=colour)
        for colour, y in TARGETS.items():
            ax.axhline(y, color=colour, linewidth=0.8, linestyle=":")
        ax.axhline(PHOTO_TARGET / 10, color="C4", linewidth=0.8, linestyle=":")
        ax.set_xlabel(label)
        ax.grid(alpha=0.3)
    # one legend for the measures (colours), one for the runs (markers)
    handles = [Line2D([], [], color=c, label=n) for n, _k, c in series]
    handles += [
        Line2D(
            [],
            [],
            color="k",
            marker=markers[i % len(markers)],
            linestyle="none",
            label=f"{run} ({ps[0]['train_frames']} frames)",
        )
        for i, (run, ps) in enumerate(runs.items())
    ]
    axes[0].set_ylabel("rate / IoU (dotted: targets)")
    axes[0].set_ylim(0, 1.05)
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=7, frameon=False)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    fig.savefig(path, dpi=90)


def main(argv: list[str]) -> None:
    folders = [HERE / "curve" / n for n in argv] or sorted(
        p.parent for p in (HERE / "curve").glob("*/point.json")
    )
    points = sorted(
        (load_point(f) for f in folders), key=lambda p: (p["train_frames"], p["epochs"])
    )
    print(table(points))
    figure(points, HERE / "curve.png")


if __name__ == "__main__":
    main(sys.argv[1:])
