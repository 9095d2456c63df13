"""Import labelme's own examples (Debian's `labelme-examples`) and compare with labelme's masks.

    python bench/labelme_examples.py [--examples DIR] [--out docs/results/import]

1. Every folder of labelme JSON files is imported twice, without a label map and with
   `tests/gtd/data/labelme_examples.yaml`: how many files import and how many are skipped.
2. The tutorial image is imported with `tests/gtd/data/apc2016_one_type_each.yaml` (each object
   label to a grasp type of its own) and its masks are compared label by label with the
   `label.png` that labelme's `labelme_json_to_dataset` made. label.png is a class-index image
   where the last shape wins; our masks keep every shape's pixels (OR), so the comparison composes
   ours in the file's shape order the same way ("last wins"); the plain OR masks are shown too.
3. labelme's COCO export is imported without a map and with the examples map.

Writes `examples.json` and `examples.md` to --out. Not a timing benchmark.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np
import PIL.Image

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gtd.coco import import_coco
from gtd.convert import import_labelme
from gtd.dataset import read_sample
from gtd.errors import DatasetError
from gtd.label_map import read_label_map
from gtd.taxonomy import class_index

MAPS = Path(__file__).resolve().parents[1] / "tests" / "gtd" / "data"


def folders(examples: Path) -> list[Path]:
    """The folders that hold labelme JSON files (labelme's COCO export excluded)."""
    found = {p.parent for p in examples.rglob("*.json") if "dataset_coco" not in p.parts[-2]}
    return sorted(found)


def label_png_iou(examples: Path, work: Path) -> dict[str, dict[str, float]]:
    """Per object label of the tutorial: IoU of our masks with labelme's label.png."""
    label_map = read_label_map(MAPS / "apc2016_one_type_each.yaml")
    import_labelme(examples / "tutorial", work / "apc", label_map=label_map)
    masks = read_sample(work / "apc", "apc2016_obj3").masks
    assert masks is not None
    out = examples / "tutorial" / "apc2016_obj3_json"
    names = (out / "label_names.txt").read_text().split()
    theirs = np.asarray(PIL.Image.open(out / "label.png"))
    shapes = json.loads((examples / "tutorial" / "apc2016_obj3.json").read_text())["shapes"]
    order = [s["label"] for s in shapes]
    ours = {k: masks[class_index(label_map.rules[k][0])] for k in order}
    composed = np.zeros(theirs.shape, np.int64)  # our masks painted in shape order, last wins
    for label in order:
        composed[ours[label]] = names.index(label)
    result: dict[str, dict[str, float]] = {}
    for label in order:
        ref = theirs == names.index(label)
        last = composed == names.index(label)
        result[label] = {
            "iou_last_wins": float((last & ref).sum() / (last | ref).sum()),
            "iou_or": float((ours[label] & ref).sum() / (ours[label] | ref).sum()),
            "pixels_label_png": int(ref.sum()),
            "pixels_differing": int((last ^ ref).sum()),
        }
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--examples", type=Path, default=Path("/usr/share/doc/labelme-examples/examples")
    )
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args(argv)
    ex: Path = args.examples
    if not ex.is_dir():
        print(f"error: {ex}: not found (apt-get install labelme-examples)", file=sys.stderr)
        return 2
    label_map = read_label_map(MAPS / "labelme_examples.yaml")
    report: dict[str, object] = {"map": str(MAPS / "labelme_examples.yaml"), "folders": {}}
    lines = [
        "| folder | files | imported without a map | imported with the map |",
        "|---|---|---|---|",
    ]
    totals = [0, 0, 0]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for i, folder in enumerate(folders(ex)):
            n = len(list(folder.glob("*.json")))
            plain = import_labelme(folder, work / f"plain{i}")
            mapped = import_labelme(folder, work / f"mapped{i}", label_map=label_map)
            name = str(folder.relative_to(ex))
            report["folders"][name] = {  # type: ignore[index]
                "files": n,
                "without_map": plain.imported,
                "with_map": mapped.imported,
                "problems_with_map": [p.reason for p in mapped.problems],
            }
            lines.append(f"| {name} | {n} | {plain.imported} | {mapped.imported} |")
            totals = [totals[0] + n, totals[1] + plain.imported, totals[2] + mapped.imported]
        lines.append(f"| **all** | {totals[0]} | {totals[1]} | {totals[2]} |")
        iou = label_png_iou(ex, work)
        report["label_png"] = iou
        lines += [
            "",
            "tutorial/apc2016_obj3.json against labelme's apc2016_obj3_json/label.png:",
            "",
            "| object label | IoU (ours, last shape wins as label.png) | IoU (ours, OR) | pixels in label.png | pixels differing |",
            "|---|---|---|---|---|",
        ]
        lines += [
            f"| {k} | {v['iou_last_wins']:.4f} | {v['iou_or']:.4f} | {v['pixels_label_png']} | {v['pixels_differing']} |"
            for k, v in iou.items()
        ]
        coco = ex / "instance_segmentation" / "data_dataset_coco" / "annotations.json"
        try:
            import_coco(coco, work / "coco0")
            plain_coco = "imported"
        except DatasetError as e:
            plain_coco = f"refused: {e.reason}"
        counts = import_coco(coco, work / "coco1", label_map=label_map)
        report["coco"] = {
            "without_map": plain_coco,
            "with_map": {k: counts[k] for k in ("images", "annotations", "ignored")},
        }
        lines += [
            "",
            f"labelme's COCO export without a map: {plain_coco}",
            f"with the map: {counts['images']} images, {counts['annotations']} annotations "
            f"imported, {counts['ignored']} ignored (categories mapped to [])",
        ]
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "examples.json").write_text(json.dumps(report, indent=2) + "\n")
        (args.out / "examples.md").write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
