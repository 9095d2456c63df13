"""How well the labelme polygons of a gtd-synth dataset reproduce its exact masks.

    python bench/polygon_iou.py ROOT [--n 150]

For the first N images (ID order) it rasterises `labels/ID.json` (`gtd.labelme.doc_masks`, the
same code `gtd-data masks` and the annotation tool use) and compares it with `masks/ID.png`, the
renderer's segmentation-derived masks: per-class IoU = TP / (TP + FP + FN) over all pixels of the
N images, and the mean over classes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from gtd.dataset import list_ids, read_masks
from gtd.labelme import doc_masks, read_labelme
from gtd.taxonomy import GRASP_TYPES


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("root", type=Path)
    p.add_argument("--n", type=int, default=150)
    args = p.parse_args()
    ids = list_ids(args.root)[: args.n]
    tp = np.zeros(len(GRASP_TYPES), np.int64)
    fp = np.zeros_like(tp)
    fn = np.zeros_like(tp)
    for sid in ids:
        found = read_masks(args.root, sid)
        if found is None:
            raise SystemExit(f"error: {args.root / 'masks' / sid}.png: no mask")
        exact = found[0]
        traced = doc_masks(read_labelme(args.root / "labels" / f"{sid}.json"))
        tp += (exact & traced).sum(axis=(1, 2))
        fp += (~exact & traced).sum(axis=(1, 2))
        fn += (exact & ~traced).sum(axis=(1, 2))
    iou = tp / np.maximum(tp + fp + fn, 1)
    print(f"{args.root}: {len(ids)} images, polygons (labels/) rasterised vs masks/ (exact)")
    print(" ".join(f"{n:>10}" for n in GRASP_TYPES) + f" {'mean':>10}")
    print(" ".join(f"{v:>10.4f}" for v in iou) + f" {iou.mean():>10.4f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
