"""Real-photo check: a model's s* inside the parts of the labelled real-photo set against the
grasp type a person picks first and the types that hold the part.

    python bench/real_photos.py --checkpoint CKPT [--checkpoint CKPT2 ...]
                                [--split all|train|val|test] [--index INDEX.yaml]
                                [--size trained|native|WxH] [--context F] [--out DIR]

The set is the real-photo GTD set (`bench/real_photo_set/index.yaml` and its labels, the photos
read where their packages installed them; `bench/real_photo_set.py` builds the same photos into
a gtd-v1 dataset). Every labelled part is one object: its box is the bounding box of its polygons
(the shapes that share a group_id), `accepted` its labelled grasp types, and `preferred` the
type its photo's `preferred` entry names (a part with one type prefers it). `--split` keeps the
photos of one split of the set's split by photo: a model fine-tuned on the train split is scored
on `--split test` only.

For every photo the model's maps go through `sim_check.vision.analysis.analyze_image` with the
boxes as ROIs (what `gtd-analyze --roi` runs), and s* of each box is compared with the object's
preferred type and accepted set. Per split it prints the preferred and accepted hits of n with
95 % Wilson intervals, beside the best constant answer (one grasp type for every object of the
split, chosen with the labels, so an upper bound on any constant). `--context F` analyses each box
in a window F times its larger side around it, resized to the model's training size, so the
object appears at about the scale of the training frames. `real_photos.json` in --out keeps
every box's s*, its six scores and hits, the checkpoints' sha256 and the per-split counts.

A photo whose package is not installed is left out with one line naming the install command;
with none left the exit status is 2.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from real_photo_set import DEFAULT_INDEX, SPLITS, Photo, label_document, parts, read_index

from gtd.command import add_network_size_option, command
from gtd.errors import ConfigError, GtdError
from gtd.io import atomic_write_text, read_image
from gtd.labelme import LabelmeDoc, doc_masks, parse_labelme
from gtd.taxonomy import GRASP_TYPES
from sim_check.vision.saliency import bounding_box


@dataclass(frozen=True)
class PhotoObject:
    """One labelled part of a photo: its box (x, y, w, h) and grasp types."""

    photo: str
    split: str
    name: str
    box: tuple[int, int, int, int]
    preferred: str
    accepted: frozenset[str]


def photo_objects(photo: Photo, index_path: Path, *, height: int, width: int) -> list[PhotoObject]:
    """The objects of one photo of the index: one per labelled part, its box the bounding box of
    the part's rasterised shapes, its preferred type from the photo's `preferred` entry.

    Raises:
        ConfigError: a part with several grasp types and no preferred entry, a preferred type
            the part does not carry, an entry that names no part, a part with no pixel inside
            the photo.
    """
    doc = label_document(photo, index_path, height=height, width=width)
    parsed = parse_labelme(doc, source=index_path)
    chosen: dict[str, str] = dict(photo.entry.get("preferred") or {})
    found = parts(doc)
    names = Counter(p.description for p in found)
    unused = sorted(set(chosen) - set(names))
    if unused:
        raise ConfigError(index_path, f"photo {photo.id}: preferred names no part: {unused}")
    objects = []
    for part in found:
        where = f"photo {photo.id}, part {part.description or part.key}"
        preferred = chosen.get(part.description)
        if preferred is None:
            if len(part.grasp_types) > 1:
                raise ConfigError(
                    index_path,
                    f"{where}: has {', '.join(sorted(part.grasp_types))}; its preferred type "
                    "goes in the photo's `preferred`",
                )
            (preferred,) = part.grasp_types
        if preferred not in part.grasp_types:
            raise ConfigError(
                index_path, f"{where}: preferred {preferred} is not among its grasp types"
            )
        sub = LabelmeDoc(
            shapes=[parsed.shapes[k] for k in part.shapes],
            image_path="",
            image_height=height,
            image_width=width,
        )
        try:
            box = bounding_box(np.asarray(doc_masks(sub).any(axis=0)))
        except ValueError:
            raise ConfigError(
                index_path, f"{where}: no pixel of it lies inside the photo"
            ) from None
        # parts of one name (six propellers) are told apart by their group
        name = (
            part.description if names[part.description] == 1 else f"{part.description} ({part.key})"
        )
        objects.append(PhotoObject(photo.id, photo.split, name, box, preferred, part.grasp_types))
    return objects


def read_check_set(
    index_path: str | Path, *, split: str = "all"
) -> tuple[dict[str, Path], list[PhotoObject], list[str]]:
    """The photos of `split` ("all" for every split) found ({id: path}), their objects, and one
    line per photo left out (with its install command).

    Raises:
        ConfigError: a malformed index or label file, a part without a valid preferred type.
    """
    index_path = Path(index_path)
    _, photos = read_index(index_path)
    found: dict[str, Path] = {}
    objects: list[PhotoObject] = []
    missing: list[str] = []
    for photo in photos:
        if split != "all" and photo.split != split:
            continue
        if photo.path is None:
            missing.append(f"{photo.id} ({photo.where}; {photo.install})")
            continue
        image = read_image(photo.path)
        found[photo.id] = photo.path
        objects += photo_objects(photo, index_path, height=image.shape[0], width=image.shape[1])
    return found, objects, missing


def best_constant(objects: Sequence[PhotoObject]) -> dict[str, Any]:
    """The one grasp type that, given for every object, is most often the preferred one (ties: the
    one more often accepted, then taxonomy order), with its preferred and accepted hits."""
    rows = [
        (
            sum(o.preferred == t for o in objects),
            sum(t in o.accepted for o in objects),
            -i,
            t,
        )
        for i, t in enumerate(GRASP_TYPES)
    ]
    preferred, accepted, _, t = max(rows)
    return {"grasp_type": t, "preferred": preferred, "accepted": accepted}


def context_crop(
    image: np.ndarray, box: Sequence[int], *, context: float, size: tuple[int, int]
) -> tuple[np.ndarray, tuple[int, int, int, int]]:
    """The window around `box` whose height is `context` times the box's larger side (at the
    aspect of `size` = (h, w)), edge-padded where it leaves the image and resized to `size`, and
    the box in its pixels: the object at about the scale the training frames show objects."""
    import cv2

    x, y, w, h = box
    win_h = context * max(h, w * size[0] / size[1])
    win_w = win_h * size[1] / size[0]
    cx, cy = x + w / 2, y + h / 2
    x0, y0 = round(cx - win_w / 2), round(cy - win_h / 2)
    x1, y1 = x0 + round(win_w), y0 + round(win_h)
    pad = max(0, -x0, -y0, x1 - image.shape[1], y1 - image.shape[0])
    padded = cv2.copyMakeBorder(image, pad, pad, pad, pad, cv2.BORDER_REPLICATE)
    crop = padded[y0 + pad : y1 + pad, x0 + pad : x1 + pad]
    sx, sy = size[1] / crop.shape[1], size[0] / crop.shape[0]
    out = cv2.resize(crop, (size[1], size[0]), interpolation=cv2.INTER_AREA)
    bx, by = round((x - x0) * sx), round((y - y0) * sy)
    return out, (bx, by, max(1, round(w * sx)), max(1, round(h * sy)))


def score_model(
    checkpoint: str,
    photos: dict[str, Path],
    objects: Sequence[PhotoObject],
    *,
    size: Any,
    context: float | None = None,
) -> list[dict[str, Any]]:
    """s* of every box under one model, with its scores and hits. With `context`, each box is
    analysed in its own `context_crop` at the model's training size instead of in the whole
    photo."""
    from models import load_predictor
    from sim_check.vision.analysis import analyze_image

    predictor = load_predictor(checkpoint)
    rows = []
    for name, path in photos.items():
        mine = [o for o in objects if o.photo == name]
        image = read_image(path)
        if context is None:
            result = analyze_image(
                image, predictor=predictor, rois=[o.box for o in mine], size=size
            )
            omegas = list(result.omegas)
        else:
            train_size = predictor.input_size or (240, 320)
            omegas = []
            for o in mine:
                crop, box = context_crop(image, o.box, context=context, size=train_size)
                omegas += analyze_image(crop, predictor=predictor, rois=[box], size=size).omegas
        for o, omega in zip(mine, omegas, strict=True):
            rows.append(
                {
                    "photo": name,
                    "split": o.split,
                    "object": o.name,
                    "box": list(o.box),
                    "s_star": omega.grasp_type,
                    "scores": dict(
                        zip(GRASP_TYPES, (round(s, 4) for s in omega.scores), strict=True)
                    ),
                    "preferred": o.preferred,
                    "accepted": sorted(o.accepted),
                    "preferred_hit": omega.grasp_type == o.preferred,
                    "accepted_hit": omega.grasp_type in o.accepted,
                }
            )
    return rows


def wilson(hits: int, n: int) -> tuple[float, float]:
    """The 95 % Wilson score interval of the rate hits / n (scipy's)."""
    from scipy.stats import binomtest

    ci = binomtest(hits, n).proportion_ci(confidence_level=0.95, method="wilson")
    return float(ci.low), float(ci.high)


def split_summary(
    rows: Sequence[dict[str, Any]], objects: Sequence[PhotoObject]
) -> dict[str, dict[str, Any]]:
    """Per split present in `objects` (in SPLITS order), and "all" when there are several: n, the
    photos, the model's preferred and accepted hits with their Wilson intervals, and the split's
    best constant answer with its own."""
    present = [s for s in SPLITS if any(o.split == s for o in objects)]
    out = {}
    for split in present + (["all"] if len(present) > 1 else []):
        mine = [r for r in rows if split in ("all", r["split"])]
        objs = [o for o in objects if split in ("all", o.split)]
        n = len(objs)
        constant = best_constant(objs)
        counts = {
            "preferred": sum(r["preferred_hit"] for r in mine),
            "accepted": sum(r["accepted_hit"] for r in mine),
        }
        out[split] = {
            "n": n,
            "photos": sorted({o.photo for o in objs}),
            **counts,
            **{f"{k}_ci95": wilson(v, n) for k, v in counts.items()},
            "best_constant": constant
            | {f"{k}_ci95": wilson(constant[k], n) for k in ("preferred", "accepted")},
        }
    return out


def _rate(hits: int, n: int, ci: Sequence[float]) -> str:
    return f"{hits} of {n} ({hits / n:.0%}, {ci[0]:.0%}-{ci[1]:.0%})"


def table(name: str, rows: Sequence[dict[str, Any]], splits: dict[str, dict[str, Any]]) -> str:
    """The per-box table of one model and its per-split summary."""
    lines = [
        f"model {name}",
        "| split | photo | object | box | s* | max score | preferred | accepted | hit (pref / acc) |",
        "|---|---|---|---|---|---:|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['split']} | {r['photo']} | {r['object']} | {' '.join(map(str, r['box']))} | "
            f"{r['s_star']} | {max(r['scores'].values()):.3f} | {r['preferred']} | "
            f"{', '.join(r['accepted'])} | "
            f"{'yes' if r['preferred_hit'] else 'no'} / {'yes' if r['accepted_hit'] else 'no'} |"
        )
    lines += [
        "",
        "| split | photos | n | model: preferred (95 % CI) | model: accepted (95 % CI) | best "
        "constant | its preferred (95 % CI) | its accepted (95 % CI) |",
        "|---|---:|---:|---|---|---|---|---|",
    ]
    for split, s in splits.items():
        c, n = s["best_constant"], s["n"]
        lines.append(
            f"| {split} | {len(s['photos'])} | {n} | "
            f"{_rate(s['preferred'], n, s['preferred_ci95'])} | "
            f"{_rate(s['accepted'], n, s['accepted_ci95'])} | {c['grasp_type']} | "
            f"{_rate(c['preferred'], n, c['preferred_ci95'])} | "
            f"{_rate(c['accepted'], n, c['accepted_ci95'])} |"
        )
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--checkpoint", action="append", required=True, help="model (repeatable)")
    p.add_argument("--index", default=str(DEFAULT_INDEX), help="the real-photo set's index")
    p.add_argument(
        "--split",
        choices=("all", *SPLITS),
        default="all",
        help="score the photos of one split of the set (default: all, with a row per split)",
    )
    p.add_argument("--out", default=None, help="folder for real_photos.json")
    p.add_argument(
        "--context",
        type=float,
        default=None,
        help="analyse each box in a window CONTEXT times its larger side, resized to the "
        "model's training size (default: the whole photo, as gtd-analyze --roi)",
    )
    add_network_size_option(p)
    return p


def report_json(report: dict[str, Any]) -> str:
    """The report as indented JSON with one line per box (the stored outputs stay small and
    readable in a diff)."""
    models = report["models"]
    slots = {f"@boxes {i}@": m["boxes"] for i, m in enumerate(models.values())}
    shallow = report | {
        "models": {k: m | {"boxes": s} for (k, m), s in zip(models.items(), slots, strict=True)}
    }
    text = json.dumps(shallow, indent=2)
    for slot, rows in slots.items():
        lines = ",\n      ".join(json.dumps(r) for r in rows)
        text = text.replace(json.dumps(slot), f"[\n      {lines}\n    ]")
    return text + "\n"


def _shown(path: Path) -> str:
    """`path` relative to the repository when it lies inside it (stored outputs stay the same
    in every checkout)."""
    root = Path(__file__).resolve().parents[1]
    resolved = path.resolve()
    return str(resolved.relative_to(root)) if resolved.is_relative_to(root) else str(path)


@command
def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    photos, objects, missing = read_check_set(args.index, split=args.split)
    for m in missing:
        print(f"left out: {m}", file=sys.stderr)
    if not objects:
        raise GtdError(args.index, f"no photo of split {args.split} is installed")
    report: dict[str, Any] = {
        "index": _shown(Path(args.index)),
        "split": args.split,
        "photos": {k: str(v) for k, v in photos.items()},
        "left_out": missing,
        "best_constant": best_constant(objects),
        "context": args.context,
        "models": {},
    }
    for ckpt in args.checkpoint:
        with open(ckpt, "rb") as f:
            sha256 = hashlib.file_digest(f, "sha256").hexdigest()
        rows = score_model(ckpt, photos, objects, size=args.size, context=args.context)
        splits = split_summary(rows, objects)
        print(table(f"{ckpt} (sha256 {sha256})", rows, splits) + "\n")
        report["models"][ckpt] = {
            "sha256": sha256,
            "preferred": sum(r["preferred_hit"] for r in rows),
            "accepted": sum(r["accepted_hit"] for r in rows),
            "objects": len(rows),
            "splits": splits,
            "boxes": rows,
        }
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        atomic_write_text(out / "real_photos.json", report_json(report))
        print(f"wrote {out / 'real_photos.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
