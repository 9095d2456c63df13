"""`gtd-data`: validate, import, export, split, re-derive masks and summarise gtd-v1 datasets; check object files and make them from mesh folders."""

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
    _add_import_meshes(sub)
    return parser


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"needs a number, got {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"needs a positive number, got {text!r}")
    return value


def _scale(text: str) -> float | None:
    return None if text == "auto" else _positive(text)


def _add_import_meshes(sub: argparse._SubParsersAction) -> None:
    from gtd.mesh_import import DEFAULT_DENSITY

    p = sub.add_parser(
        "import-meshes",
        help="make an object file from folders of mesh files (OBJ, STL, PLY; recursive): units, "
        "resting pose, mass, texture, names; checked with the object-file loader",
    )
    p.add_argument(
        "dirs",
        nargs="+",
        type=Path,
        metavar="DIR",
        help="folders searched recursively for OBJ, STL and PLY meshes (one object per mesh)",
    )
    p.add_argument(
        "--out", required=True, type=Path, metavar="FILE.yaml", help="the object file to write"
    )
    p.add_argument(
        "--scale",
        type=_scale,
        default=None,
        metavar="auto|FLOAT",
        help="file units to metres: auto (default) takes a URDF's scale that names the mesh, else "
        "reads a mesh larger than 1.0 as millimetres; a number applies to every mesh",
    )
    p.add_argument(
        "--size-range",
        type=_positive,
        nargs=2,
        default=None,
        metavar=("MIN", "MAX"),
        help="rescale an object whose largest extent (m) is outside [MIN, MAX] onto the nearer bound",
    )
    p.add_argument(
        "--upright",
        choices=("stable", "as-is"),
        default="stable",
        help="stable (default): the most probable resting pose; as-is: the file's own axes",
    )
    p.add_argument(
        "--density",
        type=_positive,
        default=DEFAULT_DENSITY,
        metavar="KG_M3",
        help=f"mass = density x the mesh's volume (default {DEFAULT_DENSITY:g} kg/m^3)",
    )
    p.add_argument("--mass", type=_positive, default=None, metavar="KG", help="one mass for all")
    p.add_argument("--prefix", default="", help="put in front of every object name")
    p.add_argument(
        "--absolute", action="store_true", help="absolute paths (default: relative to FILE.yaml)"
    )
    p.add_argument("--force", action="store_true", help="overwrite an existing FILE.yaml")
    p.set_defaults(func=_import_meshes)


def _import_meshes(args: argparse.Namespace) -> int:
    from gtd.mesh_import import ImportOptions, import_meshes, summary_line, write_object_file

    start = time.perf_counter()
    options = ImportOptions(
        scale=args.scale,
        size_range=tuple(args.size_range) if args.size_range else None,
        upright=args.upright,
        density=args.density,
        mass=args.mass,
        prefix=args.prefix,
    )
    if args.out.exists() and not args.force:
        raise DatasetError(args.out, "exists; pass --force to overwrite it")
    result = import_meshes(args.dirs, options=options)
    for path, reason in result.skipped:
        print(f"warning: {path}: {reason}; skipped", file=sys.stderr)
    if not result.objects:
        raise DatasetError(args.dirs[0], "no mesh could be imported")
    decided = time.perf_counter()
    header = [
        "Written by gtd-data import-meshes "
        + " ".join(str(d) for d in args.dirs)
        + f" (--scale {args.scale or 'auto'}, --upright {args.upright}"
        + (
            f", --size-range {args.size_range[0]:g} {args.size_range[1]:g}"
            if args.size_range
            else ""
        )
        + (f", --mass {args.mass:g}" if args.mass else f", --density {args.density:g}")
        + ").",
        "Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.",
    ]
    written, refused = write_object_file(
        result.objects, args.out, absolute=args.absolute, force=args.force, header=header
    )
    for name, reason in refused:
        print(f"warning: object {name}: the loader refuses it: {reason}; skipped", file=sys.stderr)
    for o in written:
        print(summary_line(o))
    skipped = len(result.skipped) + len(refused)
    print(
        f"{len(written)} objects written to {args.out}"
        + (f", {skipped} file(s) skipped" if skipped else "")
        + f"; {sum(o.mass for o in written) * 1000:.1f} g in all; decided in "
        f"{decided - start:.1f} s, loaded (the check, with CoACD where concave) in "
        f"{time.perf_counter() - decided:.1f} s"
    )
    return 1 if skipped else 0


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
