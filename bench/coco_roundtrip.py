"""Read our COCO export back with pycocotools and compare with our own masks.

    python bench/coco_roundtrip.py DATASET [--out docs/results/coco]

For each export mode (polygons, --rle) it writes `export-MODE.json` to a temporary folder, loads
it with `pycocotools.coco.COCO`, rebuilds every (image, grasp type) mask as the union of
`annToMask` of its annotations (crowd ones included) and compares it with the dataset's masks
(`gtd.dataset.read_masks`: the mask PNG, else the labels). Prints and writes (to --out)
`roundtrip.json` and `roundtrip.md`: mean, median and worst IoU per (image, type), the worst IoU
of regions of 100 pixels or more, and how many masks are pixel-exact. Not a timing benchmark.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np
from pycocotools.coco import COCO

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gtd.coco import export_coco
from gtd.dataset import list_ids, read_masks
from gtd.taxonomy import GRASP_TYPES


def compare(root: Path, coco_json: Path) -> dict[str, object]:
    """IoU statistics of pycocotools' reading of `coco_json` against the masks of `root`."""
    with contextlib.redirect_stdout(io.StringIO()):  # COCO() prints progress
        coco = COCO(str(coco_json))
    by_name = {img["file_name"]: img for img in coco.dataset["images"]}
    ious, big, exact, total = [], [], 0, 0
    for sample_id in list_ids(root):
        found = read_masks(root, sample_id)
        if found is None:
            continue
        masks, _ = found
        img = next(v for k, v in by_name.items() if Path(k).stem == sample_id)
        for k in range(len(GRASP_TYPES)):
            ours = masks[k]
            theirs = np.zeros_like(ours)
            for ann in coco.loadAnns(coco.getAnnIds(imgIds=img["id"], catIds=[k + 1])):
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", DeprecationWarning)
                    theirs |= coco.annToMask(ann).astype(bool)
            union = (ours | theirs).sum()
            if union == 0:
                continue
            iou = float((ours & theirs).sum() / union)
            total += 1
            exact += int(iou == 1.0)
            ious.append(iou)
            if ours.sum() >= 100:
                big.append(iou)
    return {
        "masks": total,
        "pixel_exact": exact,
        "mean_iou": float(np.mean(ious)) if ious else None,
        "median_iou": float(np.median(ious)) if ious else None,
        "worst_iou": float(np.min(ious)) if ious else None,
        "regions_100px": len(big),
        "worst_iou_100px": float(np.min(big)) if big else None,
    }


def main() -> int:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("root", type=Path)
    p.add_argument("--out", type=Path, default=None, help="folder for roundtrip.json/.md")
    args = p.parse_args()
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for mode, rle in (("polygons", False), ("rle", True)):
            path = Path(tmp) / f"export-{mode}.json"
            counts = export_coco(args.root, path, rle=rle)
            results[mode] = {**counts, **compare(args.root, path)}
    lines = [
        f"COCO export of `{args.root}` read back with pycocotools `COCO.annToMask`, per (image, grasp type):",
        "",
        "| export | images | annotations | masks | pixel-exact | mean IoU | median IoU | worst IoU | regions >= 100 px | worst IoU (>= 100 px) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for mode, r in results.items():
        lines.append(
            f"| {mode} | {r['images']} | {r['annotations']} | {r['masks']} | {r['pixel_exact']} | "
            f"{r['mean_iou']:.4f} | {r['median_iou']:.4f} | {r['worst_iou']:.4f} | "
            f"{r['regions_100px']} | {r['worst_iou_100px']:.4f} |"
        )
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "roundtrip.json").write_text(json.dumps(results, indent=2) + "\n")
        (args.out / "roundtrip.md").write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
