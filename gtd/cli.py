"""`gtd-data`: validate, import, export, split, re-derive masks and summarise gtd-v1 datasets; check object files."""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from gtd.coco import coco_labels, export_coco, import_coco
from gtd.command import add_max_pixels_option, apply_limits, command
from gtd.convert import import_labelme, labelme_labels, rebuild_masks
from gtd.dataset import (
    Problem,
    list_ids,
    random_split,
    read_info,
    split_report,
    split_seed,
    validate_dataset,
    write_splits,
)
from gtd.errors import ConfigError, DatasetError
from gtd.label_map import LabelMap, label_table, read_label_map, write_starting_map
from gtd.review import REVIEW_STATES, filter_by_status, read_status
from gtd.stats import dataset_stats, pos_weight


def _print_problems(problems: list[Problem]) -> None:
    for p in problems:
        print(f"{p.path}: {p.reason}", file=sys.stderr)


def _validate(args: argparse.Namespace) -> int:
    if not Path(args.root).is_dir():  # nothing to check: bad input (2), not a finding (1)
        found = (
            "is a file, not a dataset folder" if Path(args.root).exists() else "folder not found"
        )
        raise DatasetError(args.root, found)
    problems = validate_dataset(args.root)
    _print_problems(problems)
    if problems:
        print(f"{len(problems)} problem(s) in {args.root}", file=sys.stderr)
        return 1
    print(f"{args.root}: valid gtd-v1 dataset, {len(list_ids(args.root))} images")
    return 0


def _label_map(args: argparse.Namespace) -> LabelMap | None:
    return read_label_map(args.map) if args.map is not None else None


def _import_labelme(args: argparse.Namespace) -> int:
    label_map = _label_map(args)
    result = import_labelme(args.src, args.root, label_map=label_map)
    _print_problems(result.problems)
    if result.labels:
        print("shapes per source label in the imported files:")
        print("\n".join(label_table(result.labels, result.label_map)))
    print(
        f"imported {result.imported} labelme file(s) into {args.root}"
        + (f", skipped {len(result.problems)}" if result.problems else "")
    )
    return 1 if result.problems else 0


def _import_coco(args: argparse.Namespace) -> int:
    label_map = _label_map(args)
    counts = import_coco(args.json, args.root, images_dir=args.images, label_map=label_map)
    for file_name, sample_id in counts["renamed"].items():
        print(f"{file_name}: its stem is shared with another image; imported as ID {sample_id!r}")
    if counts["labels"]:
        print("annotations per category:")
        print("\n".join(label_table(counts["labels"], label_map or LabelMap(), unit="annotations")))
    crowd = f" ({counts['crowd']} iscrowd, as ignored pixels)" if counts["crowd"] else ""
    ignored = f", ignored {counts['ignored']} (mapped to [])" if counts["ignored"] else ""
    print(
        f"imported {counts['images']} images, {counts['annotations']} annotations{crowd}"
        f"{ignored} into {args.root}"
    )
    return 0


def _labels(args: argparse.Namespace) -> int:
    label_map = _label_map(args)
    problems: list[Problem] = []
    if Path(args.src).is_dir():
        shapes, files, n, problems = labelme_labels(args.src)
        what = f"{n} labelme file(s)"
    else:
        shapes, files = coco_labels(args.src)
        what = "COCO categories"
    _print_problems(problems)
    print(f"{args.src}: {len(shapes)} label(s) in {what}")
    if shapes:
        unit = "shapes" if Path(args.src).is_dir() else "annotations"
        print("\n".join(label_table(shapes, label_map, unit=unit)))
    if args.write_map is not None:
        write_starting_map(args.write_map, shapes, files, source=str(args.src))
        print(f"wrote {args.write_map}: edit it, then pass it to the import with --map")
    return 1 if problems else 0


def _export_coco(args: argparse.Namespace) -> int:
    counts = export_coco(args.root, args.out, rle=args.rle)
    print(f"wrote {args.out}: {counts['images']} images, {counts['annotations']} annotations")
    return 0


def _split(args: argparse.Namespace) -> int:
    info = read_info(args.root)
    seed = split_seed(info) if args.seed is None else args.seed
    all_ids = list_ids(args.root)
    ids = filter_by_status(args.root, all_ids, args.status) if args.status else all_ids
    try:
        splits = random_split(
            ids,
            test_fraction=args.test_fraction,
            val_fraction=args.val_fraction,
            seed=seed,
        )
    except ConfigError as e:  # the library names its arguments; the user gave options
        raise ConfigError(f"--test-fraction/--val-fraction: {e}") from None
    write_splits(args.root, splits)
    counts = ", ".join(f"{name} {len(members)}" for name, members in splits.items())
    print(f"{args.root}: {counts} (seed {seed})")
    labels = Path(args.root) / "labels"
    statuses = {i: read_status(labels / f"{i}.json") for i in all_ids}
    lines, warnings = split_report(splits, statuses=statuses, kept_statuses=args.status)
    for line in lines:
        print(line)
    for warning in warnings:
        print(f"warning: {warning}", file=sys.stderr)
    return 0


def _masks(args: argparse.Namespace) -> int:
    n, problems = rebuild_masks(args.root)
    _print_problems(problems)
    print(f"wrote {n} mask(s) in {Path(args.root) / 'masks'}")
    return 1 if problems else 0


def _stats(args: argparse.Namespace) -> int:
    read_info(args.root)
    stats = dataset_stats(args.root, split=args.split, status=args.status)
    stats["pos_weight"] = pos_weight(stats)
    if args.json:
        print(json.dumps(stats, indent=2))
        return 0
    print(
        f"{args.root}: {stats['images']} images, {stats['labelled_images']} labelled, {stats['pixels']} valid pixels"
    )
    print(
        f"{'grasp type':<12} {'pixels':>12} {'frequency':>10} {'images':>8} {'polygons':>9} {'pos_weight':>11}"
    )
    for (name, row), w in zip(stats["per_class"].items(), stats["pos_weight"], strict=True):
        print(
            f"{name:<12} {row['pixels']:>12} {row['frequency']:>10.4f} {row['images']:>8} {row['polygons']:>9} {w:>11.2f}"
        )
    return 0


def _add_status_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--status",
        action="append",
        choices=REVIEW_STATES,
        help="only images of this review status (gtd-annotate's flags.review; repeatable)",
    )


def build_parser() -> argparse.ArgumentParser:
    """The `gtd-data` argument parser."""
    parser = argparse.ArgumentParser(
        prog="gtd-data",
        description=__doc__,
        epilog="Exit status: 0 done, 1 problems found, 2 bad input or usage.",
    )
    limits = argparse.ArgumentParser(add_help=False)
    add_max_pixels_option(limits)
    mapping = argparse.ArgumentParser(add_help=False)
    mapping.add_argument(
        "--map",
        type=Path,
        default=None,
        metavar="MAP.yaml",
        help='label map: object label -> [grasp types], [] ignores, "*" the default '
        "(`gtd-data labels SRC --write-map` writes one); grasp-type labels map to themselves",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser(
        "validate", parents=[limits], help="list every problem with file and reason; exit 1 if any"
    )
    p.add_argument("root", type=Path, help="gtd-v1 dataset folder")
    p.set_defaults(func=_validate)
    p = sub.add_parser(
        "import-labelme",
        parents=[limits, mapping],
        help="import a folder of labelme JSON files (+ images); bad files are named and skipped",
    )
    p.add_argument("src", type=Path, help="folder of labelme JSON files (searched recursively)")
    p.add_argument("root", type=Path, help="dataset folder to create, or an existing one to add to")
    p.set_defaults(func=_import_labelme)
    p = sub.add_parser(
        "import-coco",
        parents=[limits, mapping],
        help="import COCO JSON (CVAT, Label Studio, labelme exports); categories through --map "
        "(all or nothing)",
    )
    p.add_argument("json", type=Path, help="COCO JSON file")
    p.add_argument("root", type=Path, help="dataset folder to create, or an existing one to add to")
    p.add_argument(
        "--images",
        type=Path,
        default=None,
        help="folder that file_name is relative to (default: the JSON's)",
    )
    p.set_defaults(func=_import_coco)
    p = sub.add_parser(
        "labels",
        parents=[limits, mapping],
        help="list the labels of a labelme folder or COCO file with their counts",
    )
    p.add_argument("src", type=Path, help="a folder of labelme JSON files, or a COCO JSON file")
    p.add_argument(
        "--write-map",
        type=Path,
        default=None,
        metavar="FILE",
        help="write a starting label map (every label listed; edit it, then import with --map)",
    )
    p.set_defaults(func=_labels)
    p = sub.add_parser(
        "export-coco",
        parents=[limits],
        help="write COCO JSON: polygons along the pixel edges, one per image, type and region",
    )
    p.add_argument("root", type=Path, help="gtd-v1 dataset folder")
    p.add_argument("out", type=Path, help="COCO JSON file to write")
    p.add_argument(
        "--rle",
        action="store_true",
        help="one exact compressed-RLE annotation per image and type instead of polygons",
    )
    p.set_defaults(func=_export_coco)
    p = sub.add_parser(
        "split",
        help="seeded random train/val/test split (rewrites splits/*.txt; after gtd-synth --shard)",
    )
    p.add_argument("root", type=Path, help="gtd-v1 dataset folder")
    p.add_argument(
        "--test-fraction", type=float, default=0.1, help="share of images in test (default 0.1)"
    )
    p.add_argument(
        "--val-fraction", type=float, default=0.1, help="share of images in val (default 0.1)"
    )
    p.add_argument(
        "--seed",
        type=int,
        default=None,
        help="split seed (default: a gtd-synth dataset's own seed, else 0)",
    )
    _add_status_option(p)
    p.set_defaults(func=_split)
    p = sub.add_parser(
        "masks", parents=[limits], help="re-derive mask PNGs from the labelme labels"
    )
    p.add_argument("root", type=Path, help="gtd-v1 dataset folder")
    p.set_defaults(func=_masks)
    p = sub.add_parser(
        "stats",
        parents=[limits],
        help="images, per-type pixel frequencies, polygon counts, pos_weight",
    )
    p.add_argument("root", type=Path, help="gtd-v1 dataset folder")
    p.add_argument("--split", default=None)
    _add_status_option(p)
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=_stats)
    p = sub.add_parser(
        "objects",
        help="check an object file: drop each object onto a table in MuJoCo (stands? size in cm) "
        "and write OUT/objects.png, a contact sheet",
    )
    p.add_argument("file", help="object file (.yaml) or a built-in set name (ycb6, household, ...)")
    p.add_argument("--out", required=True, type=Path, help="folder for objects.png")
    p.add_argument(
        "--settle", type=float, default=1.5, help="simulated seconds after letting go (default 1.5)"
    )
    p.set_defaults(func=_objects)
    return parser


def _objects(args: argparse.Namespace) -> int:
    from gtd.io import write_png
    from gtd.object_check import check_objects, format_table
    from gtd.object_files import BUILTIN_SETS, load_object_file, load_set

    start = time.perf_counter()
    if args.file in BUILTIN_SETS and not Path(args.file).is_file():
        specs = load_set(args.file)
    else:
        specs = load_object_file(args.file)
    loaded = time.perf_counter()
    results, sheet = check_objects(specs, settle_s=args.settle)
    args.out.mkdir(parents=True, exist_ok=True)
    assert sheet is not None
    write_png(args.out / "objects.png", sheet)
    print(format_table(results))
    fallen = [r.name for r in results if not r.stands]
    print(
        f"{len(results)} objects, {len(results) - len(fallen)} stand; loaded in "
        f"{loaded - start:.1f} s, settled and drawn in {time.perf_counter() - loaded:.1f} s; "
        f"wrote {args.out / 'objects.png'}"
    )
    if fallen:
        print(f"{args.file}: does not stand: {', '.join(fallen)}", file=sys.stderr)
        return 1
    return 0


@command
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-data`."""
    args = build_parser().parse_args(argv)
    apply_limits(args)
    return int(args.func(args))


if __name__ == "__main__":
    raise SystemExit(main())
