"""`gtd-eval`: evaluate checkpoints or saved predictions on a split and write the paper-style reports.

```
gtd-eval --checkpoint CKPT [--checkpoint CKPT2 ...] --data ROOT [--split test] [--out DIR]
         [--thresholds checkpoint|auto|0.5|0.4,0.5,...|FILE] [--val-split val] [--write-thresholds]
         [--batch-size N] [--device auto|cpu|cuda[:i]] [--size trained|native|WxH]
gtd-eval --predictions DIR [--predictions DIR2 ...] --data ROOT [...]
```
Writes metrics.json, per_class_iou.csv, table.md, confusion_matrix.png and iou_bars.png in DIR.
"""

from __future__ import annotations

import argparse
import io
import sys
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from eval.inference import (
    PredictionSet,
    Sink,
    evaluate_model,
    evaluate_predictions,
    object_set_groups,
    validation_ids,
)
from eval.metrics import MultiLabelMeter, ThresholdSweep
from eval.report import write_reports
from gtd.command import (
    NetworkSize,
    add_device_option,
    add_max_pixels_option,
    add_network_size_option,
    add_progress_option,
    apply_limits,
    command,
    non_negative_int,
    resolve_device,
)
from gtd.dataset import MIN_SPLIT_IMAGES
from gtd.errors import GtdError
from gtd.io import DatasetError, atomic_write_bytes, read_json, read_text
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES
from models import Predictor, Size, load_predictor, read_checkpoint, resolve_thresholds


class EvalError(GtdError):
    """A problem with the command's inputs, reported as `error: ...` by `main`."""


@dataclass
class Candidate:
    """One thing to evaluate: a checkpoint or a folder of predictions."""

    kind: str  # "checkpoint" (a checkpoint or an export folder) or "predictions"
    path: Path
    name: str = ""
    predictor: Predictor | None = None


def _input_size(c: Candidate, spec: NetworkSize) -> Size:
    """The `Predictor` size rule of a --size value (see `gtd.command.parse_network_size`)."""
    return spec


def _reported_size(c: Candidate, spec: NetworkSize) -> list[int] | None:
    """The network input size written into metrics.json (None: each image's own)."""
    if c.predictor is None or spec == "native":
        return None
    if spec == "trained":
        size = c.predictor.fixed_size or c.predictor.input_size
        return list(size) if size else None
    return list(spec)


def read_thresholds_file(path: str | Path, *, model_name: str | None = None) -> np.ndarray:
    """Per-class thresholds from a file.

    Accepted: a JSON/YAML list of 6 numbers; a mapping {grasp type: number}; or a `metrics.json`
    of a previous run (per_class.*.threshold; with several models, the entry of `model_name`).

    Raises:
        EvalError: unreadable file or a shape other than those above.
    """
    path = Path(path)
    try:
        if path.suffix == ".json":
            data = read_json(path, what="thresholds file")
        else:
            data = yaml.safe_load(read_text(path, what="thresholds file"))
    except DatasetError as e:
        raise EvalError(f"{path}: cannot read thresholds: {e.reason}") from None
    except (yaml.YAMLError, RecursionError) as e:
        raise EvalError(f"{path}: cannot read thresholds: {' '.join(str(e).split())}") from None
    if isinstance(data, dict) and "per_class" not in data and not set(data) <= set(GRASP_TYPES):
        # A metrics.json of several models.
        entry = data.get(model_name) if model_name else None
        if not isinstance(entry, dict):
            raise EvalError(
                f"{path}: holds several models ({', '.join(map(str, data))}); none is named {model_name!r}"
            )
        data = entry
    if isinstance(data, dict) and "per_class" in data:
        data = {k: v.get("threshold") for k, v in data["per_class"].items()}
    try:
        return resolve_thresholds(data)
    except (TypeError, ValueError) as e:
        raise EvalError(f"{path}: {e}") from None


def parse_thresholds(
    spec: str, *, predictor: Predictor | None, model_name: str
) -> tuple[np.ndarray, str]:
    """Resolve a --thresholds value other than "auto" to (thresholds (6,), description)."""
    if spec == "checkpoint":
        if predictor is None:
            return resolve_thresholds(0.5), "0.5 (no checkpoint)"
        # checked when loaded; as stored (float64), not the float32 copy
        return resolve_thresholds(predictor.describe()["thresholds"]), "stored in the checkpoint"
    try:
        values = [float(v) for v in spec.split(",")]
    except ValueError:
        values = []
    if values:
        try:
            arr = resolve_thresholds(values[0] if len(values) == 1 else values)
        except ValueError as e:
            raise EvalError(f"--thresholds {spec}: {e}") from None
        return arr, spec
    if not Path(spec).is_file():
        raise EvalError(
            f"--thresholds {spec!r}: not 'checkpoint', 'auto', numbers or an existing file"
        )
    return read_thresholds_file(spec, model_name=model_name), f"from {spec}"


def write_checkpoint_thresholds(path: str | Path, thresholds: np.ndarray) -> None:
    """Store per-class thresholds in a checkpoint under "thresholds", atomically.

    The file is re-read (validated, `weights_only=True`) so nothing else in it changes.
    """
    path = Path(path)
    ckpt = read_checkpoint(path)
    ckpt["thresholds"] = [float(t) for t in thresholds]
    buf = io.BytesIO()
    torch.save(ckpt, buf)
    atomic_write_bytes(path, buf.getvalue())


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="gtd-eval",
        description="Per-class IoU, the paper's probability confusion matrix and Table 1 style reports "
        "for GTD models (checkpoints) or saved predictions of any other system.",
    )
    src = p.add_argument_group("what to evaluate (one or more)")
    src.add_argument(
        "--checkpoint",
        action="append",
        default=[],
        metavar="CKPT",
        help="checkpoint from gtd-train, or a gtd-export folder (repeat to compare models)",
    )
    src.add_argument(
        "--predictions",
        action="append",
        default=[],
        metavar="DIR",
        help="folder of ID.npy float32 (6, H, W) probabilities or ID.png bit-packed masks",
    )
    src.add_argument(
        "--name",
        action="append",
        default=[],
        help="display name per checkpoint then prediction folder, in order",
    )
    p.add_argument("--data", required=True, metavar="ROOT", help="gtd-v1 dataset folder")
    p.add_argument("--split", default="test", help="split to evaluate (default: test)")
    p.add_argument(
        "--out", default="runs/eval", metavar="DIR", help="report folder (default: runs/eval)"
    )
    p.add_argument(
        "--thresholds",
        default="checkpoint",
        help="'checkpoint' (stored ones, else 0.5; default), 'auto' (per class, maximising IoU "
        "on a validation split), one number, six comma-separated numbers, or a JSON/YAML file "
        "(list, {type: value} or a previous metrics.json)",
    )
    p.add_argument(
        "--val-split",
        default="val",
        help="split --thresholds auto tunes on (default: val; never the evaluated split)",
    )
    p.add_argument(
        "--val-images",
        type=int,
        default=200,
        help="at most this many validation images for --thresholds auto (default: 200)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help=f"let --thresholds auto tune on fewer than {MIN_SPLIT_IMAGES} validation images",
    )
    p.add_argument(
        "--write-thresholds",
        action="store_true",
        help="store the thresholds used into each checkpoint (atomic rewrite)",
    )
    p.add_argument(
        "--empty-class",
        choices=("nan", "zero", "one"),
        default="nan",
        help="value of a class absent from both ground truth and prediction: nan (default: "
        "left out of the average), zero (torchmetrics) or one",
    )
    p.add_argument(
        "--batch-size",
        type=int,
        default=4,
        help="images per network batch (default: 4; only same-size images share one)",
    )
    p.add_argument(
        "--workers",
        type=non_negative_int,
        default=2,
        help="DataLoader worker processes (default: 2; 0: in this process)",
    )
    add_device_option(p)
    add_network_size_option(p)
    add_max_pixels_option(p)
    p.add_argument(
        "--no-paper", action="store_true", help="leave the paper's published numbers out"
    )
    add_progress_option(p)
    return p


def _load_candidates(args: argparse.Namespace, device: torch.device) -> list[Candidate]:
    cands = [Candidate("checkpoint", Path(c)) for c in args.checkpoint]
    cands += [Candidate("predictions", Path(d)) for d in args.predictions]
    if not cands:
        raise EvalError("give at least one --checkpoint or --predictions")
    if args.name and len(args.name) != len(cands):
        raise EvalError(f"{len(args.name)} --name for {len(cands)} checkpoints/prediction folders")
    for c in cands:
        if c.kind == "checkpoint":
            c.predictor = load_predictor(c.path, device=str(device))
            c.name = c.predictor.name
        else:
            c.name = c.path.resolve().name
    if args.name:
        for c, n in zip(cands, args.name, strict=True):
            c.name = n
    # The same architecture twice: tell them apart by file name, else folder/file, else the path.
    labels: list[Callable[[Path], str]] = [
        lambda p: p.stem,
        lambda p: f"{p.parent.name}/{p.stem}",
        str,
    ]
    for name, count in Counter(c.name for c in cands).items():
        if count == 1:
            continue
        group = [c for c in cands if c.name == name]
        for label in labels:
            renamed = [f"{name} ({label(c.path)})" for c in group]
            if len(set(renamed)) == len(renamed):
                break
        for c, new_name in zip(group, renamed, strict=True):
            c.name = new_name
    if len({c.name for c in cands}) != len(cands):
        raise EvalError("two inputs share a name; use --name")
    return cands


def _run(
    c: Candidate,
    args: argparse.Namespace,
    sinks: Sequence[Sink],
    *,
    split: str | None,
    ids: Sequence[str] | None,
    device: torch.device,
    desc: str,
) -> int:
    progress = False if args.no_progress else None
    if c.kind == "predictions":
        return evaluate_predictions(
            PredictionSet(c.path, args.data, split=split, ids=ids),
            sinks,
            batch_size=args.batch_size,
            workers=args.workers,
            progress=progress,
            desc=desc,
        )
    assert c.predictor is not None
    return evaluate_model(
        c.predictor,
        args.data,
        sinks,
        split=split,
        ids=ids,
        size=_input_size(c, args.size),
        batch_size=args.batch_size,
        workers=args.workers,
        progress=progress,
        desc=desc,
    )


def _choose_thresholds(
    c: Candidate, args: argparse.Namespace, device: torch.device
) -> tuple[np.ndarray, dict[str, Any]]:
    if args.val_split == args.split:
        print(
            f"warning: choosing thresholds on the evaluated split {args.split!r} itself "
            "overstates the result",
            file=sys.stderr,
        )
    try:
        ids = validation_ids(args.data, split=args.val_split, limit=args.val_images)
    except DatasetError as e:
        raise EvalError(f"--thresholds auto tunes on split {args.val_split!r}: {e}") from None
    if len(ids) < MIN_SPLIT_IMAGES and not args.force:
        raise EvalError(
            f"--thresholds auto: split {args.val_split!r} has {len(ids)} image(s), under "
            f"{MIN_SPLIT_IMAGES}; thresholds tuned on so few fit those images, not the model: "
            "label more (gtd-data split reports the split sizes) or pass --force"
        )
    where = args.val_split
    if args.val_split == "train":
        where += " (the model has seen these images)"
    sweep = ThresholdSweep(NUM_CLASSES)
    try:
        n = _run(c, args, [sweep], split=None, ids=ids, device=device, desc=f"{c.name} thresholds")
    except DatasetError as e:
        raise EvalError(f"choosing thresholds on {where}: {e}") from None
    thresholds, best = sweep.best_thresholds()
    info = {
        "split": where,
        "num_images": n,
        "val_iou": [None if np.isnan(v) else float(v) for v in best],
    }
    return thresholds, info


def evaluate(args: argparse.Namespace) -> dict[str, Path]:
    """Run the whole command; returns the report files."""
    if args.batch_size < 1:
        raise EvalError(f"--batch-size must be at least 1, got {args.batch_size}")
    if args.val_images < 1:
        raise EvalError(f"--val-images must be at least 1, got {args.val_images}")
    if args.write_thresholds and not args.checkpoint:
        raise EvalError("--write-thresholds needs a --checkpoint")
    device = resolve_device(args.device)
    cands = _load_candidates(args, device)
    results: dict[str, dict[str, Any]] = {}
    by_set: dict[str, dict[str, dict[str, Any]]] = {}
    try:
        groups = object_set_groups(args.data, split=args.split)
    except DatasetError:
        groups = {}  # the evaluation itself names what is wrong with the dataset
    meta: dict[str, dict[str, Any]] = {}
    sources: list[str] = []
    for c in cands:
        selection: dict[str, Any] | None = None
        if args.thresholds == "auto":
            thresholds, selection = _choose_thresholds(c, args, device)
            source = f"auto (max IoU per class on {selection['split']}, {selection['num_images']} images)"
        else:
            thresholds, source = parse_thresholds(
                args.thresholds, predictor=c.predictor, model_name=c.name
            )
        meter = MultiLabelMeter(NUM_CLASSES, thresholds=thresholds, empty_class=args.empty_class)
        if groups:  # one pass per object set, the whole split's meter fed by all of them
            per_set: dict[str, dict[str, Any]] = {}
            for set_name, ids in groups.items():
                m = MultiLabelMeter(
                    NUM_CLASSES, thresholds=thresholds, empty_class=args.empty_class
                )
                desc = f"{c.name} {set_name}"
                _run(c, args, [meter, m], split=None, ids=ids, device=device, desc=desc)
                per_set[set_name] = m.compute()
            by_set[c.name] = per_set
        else:
            _run(c, args, [meter], split=args.split, ids=None, device=device, desc=c.name)
        results[c.name] = meter.compute()
        sources.append(f"{c.name}: {source}")
        meta[c.name] = {
            "source": c.kind,
            "path": str(c.path),
            "model_name": c.predictor.name if c.predictor is not None else None,
            "data": str(args.data),
            "split": args.split,
            "thresholds": source,
            "threshold_selection": selection,
            "input_size": _reported_size(c, args.size),
            "device": str(device) if c.kind == "checkpoint" else "cpu",
            "empty_class": args.empty_class,
        }
        if args.write_thresholds and c.predictor is not None:
            if c.predictor.backend != "torch":
                raise EvalError(f"{c.path}: --write-thresholds rewrites .pt checkpoints only")
            write_checkpoint_thresholds(c.path, thresholds)
    first = next(iter(results.values()))
    rule = {"nan": "undefined, left out of the average", "zero": "0", "one": "1"}[args.empty_class]
    caption = (
        f"Split `{args.split}` of `{args.data}`: {first['num_images']} images, IoU = TP / (TP + FP + FN) "
        f"over all pixels of the split, a pixel positive where prob > threshold. Thresholds: "
        f"{'; '.join(sources)}. A class absent from both ground truth and prediction: {rule}."
    )
    return write_reports(
        args.out,
        results,
        meta=meta,
        caption=caption,
        include_paper=not args.no_paper,
        by_set=by_set,
    )


@command
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-eval`; returns the exit status."""
    args = build_parser().parse_args(argv)
    apply_limits(args)
    paths = evaluate(args)
    print(Path(paths["table"]).read_text(encoding="utf-8"))
    print("wrote " + ", ".join(str(p) for p in paths.values()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
