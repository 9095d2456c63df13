"""Real-photo check: a model's s* inside given boxes against a preferred and an accepted set.

    python bench/real_photos.py --checkpoint CKPT [--checkpoint CKPT2 ...] [--set bench/real_photos.yaml]
                                [--size trained|native|WxH] [--context F] [--out DIR]

For every photo of the set (`bench/real_photos.yaml`: photos inside installed packages, read in
place, with one box and a preferred + accepted grasp-type set per object), the model's maps go
through `sim_check.vision.analysis.analyze_image` with the boxes as ROIs (what `gtd-analyze
--roi` runs), and s* of each box is compared with the object's preferred type and accepted set.
Beside each model: the best constant answer (one grasp type for every object, chosen with the
labels, so an upper bound on any constant) and its hits. `--context F` analyses each box in a
window F times its larger side around it, resized to the model's training size, so the object
appears at about the scale of the training frames (a photo's close-up object is many times
larger). Prints a table per model and writes
`real_photos.json` (every box's s*, its six scores, hits) to --out.

A photo whose package is not installed is left out and named (`pip install scikit-image`,
`apt-get install labelme-examples`); with none left the exit status is 2.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gtd.command import add_network_size_option, command
from gtd.config import read_yaml
from gtd.errors import ConfigError, GtdError
from gtd.io import atomic_write_text, read_image
from gtd.taxonomy import GRASP_TYPES

DEFAULT_SET = Path(__file__).with_name("real_photos.yaml")
_ROOT = Path(__file__).resolve().parents[1]
SHARED = (_ROOT / "shared", _ROOT.parent / "shared", _ROOT.parent.parent / "shared")
"""Where the project's shared/ folder may be: in the repository, beside it, or beside a worktree's
parent."""


@dataclass(frozen=True)
class PhotoObject:
    """One labelled object: its photo, box (x, y, w, h) and grasp types."""

    photo: str
    name: str
    box: tuple[int, int, int, int]
    preferred: str
    accepted: frozenset[str]


def photo_path(entry: dict[str, Any]) -> Path | None:
    """Where an entry's photo lies: inside an installed Python package (`package` + `file`
    relative to the package folder), at an absolute path of a Debian package (`file`), or in the
    project's shared/ folder (`shared`); None when it is not there."""
    if "shared" in entry:
        for base in SHARED:
            if (base / str(entry["shared"])).is_file():
                return base / str(entry["shared"])
        return None
    file = str(entry["file"])
    if "package" in entry:
        spec = importlib.util.find_spec(str(entry["package"]))
        if spec is None or spec.origin is None:
            return None
        path = Path(spec.origin).parent / file
    else:
        path = Path(file)
    return path if path.is_file() else None


def read_set(path: str | Path) -> tuple[dict[str, Path], list[PhotoObject], list[str]]:
    """The set's photos found ({name: path}), its objects (of the found photos) and the photos
    left out (with the package to install).

    Raises:
        ConfigError: a malformed set file (unknown grasp type, preferred not accepted, bad box).
    """
    doc = read_yaml(path)
    if doc.get("version") != 1 or not isinstance(doc.get("photos"), list):
        raise ConfigError(f"{path}: needs version: 1 and a list of photos")
    found: dict[str, Path] = {}
    objects: list[PhotoObject] = []
    missing: list[str] = []
    for entry in doc["photos"]:
        name = str(entry["name"])
        where = photo_path(entry)
        if where is None:
            source = entry.get("package") or entry.get("debian") or "the shared/ folder"
            missing.append(f"{name} ({entry.get('file') or entry['shared']}; needs {source})")
            continue
        found[name] = where
        for obj in entry["objects"]:
            accepted = frozenset(obj["accepted"])
            unknown = sorted(({obj["preferred"]} | accepted) - set(GRASP_TYPES))
            if unknown or obj["preferred"] not in accepted:
                raise ConfigError(
                    f"{path}: {name}/{obj['name']}: unknown grasp types {unknown}"
                    if unknown
                    else f"{path}: {name}/{obj['name']}: preferred must be among accepted"
                )
            box = tuple(int(v) for v in obj["box"])
            if len(box) != 4 or box[2] < 1 or box[3] < 1:
                raise ConfigError(f"{path}: {name}/{obj['name']}: box must be x, y, w, h")
            objects.append(
                PhotoObject(name, str(obj["name"]), box, str(obj["preferred"]), accepted)
            )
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


def table(name: str, rows: Sequence[dict[str, Any]], constant: dict[str, Any]) -> str:
    n = len(rows)
    lines = [
        f"model {name}",
        "| photo | object | s* | max score | preferred | accepted | hit (pref / acc) |",
        "|---|---|---|---:|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['photo']} | {r['object']} | {r['s_star']} | {max(r['scores'].values()):.3f} | "
            f"{r['preferred']} | {', '.join(r['accepted'])} | "
            f"{'yes' if r['preferred_hit'] else 'no'} / {'yes' if r['accepted_hit'] else 'no'} |"
        )
    pref = sum(r["preferred_hit"] for r in rows)
    acc = sum(r["accepted_hit"] for r in rows)
    lines += [
        "",
        f"model: preferred {pref} of {n}, accepted {acc} of {n}; best constant answer "
        f"({constant['grasp_type']}): preferred {constant['preferred']} of {n}, accepted "
        f"{constant['accepted']} of {n}",
    ]
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--checkpoint", action="append", required=True, help="model (repeatable)")
    p.add_argument("--set", default=str(DEFAULT_SET), help="the photo set (YAML)")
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


@command
def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    photos, objects, missing = read_set(args.set)
    for m in missing:
        print(f"left out: {m}", file=sys.stderr)
    if not objects:
        raise GtdError(args.set, "no photo of the set is installed")
    constant = best_constant(objects)
    report: dict[str, Any] = {
        "set": str(args.set),
        "photos": {k: str(v) for k, v in photos.items()},
        "left_out": missing,
        "best_constant": constant,
        "context": args.context,
        "models": {},
    }
    for ckpt in args.checkpoint:
        rows = score_model(ckpt, photos, objects, size=args.size, context=args.context)
        print(table(ckpt, rows, constant) + "\n")
        report["models"][ckpt] = {
            "preferred": sum(r["preferred_hit"] for r in rows),
            "accepted": sum(r["accepted_hit"] for r in rows),
            "objects": len(rows),
            "boxes": rows,
        }
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        atomic_write_text(out / "real_photos.json", json.dumps(report, indent=2) + "\n")
        print(f"wrote {out / 'real_photos.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
