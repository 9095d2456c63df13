"""`gtd-synth`: render a synthetic, labelled grasp-type dataset in the `gtd-v1` format.

Each sample `i` of a dataset made with `seed` comes from `gtd.synthetic_scene.sample_rng(seed, i)` alone, so
re-running, resuming or changing the number of workers writes byte-identical files. A sample is
complete once its image exists (`gtd.dataset.write_sample` writes it last); a re-run renders only
the missing ones, then rewrites the train/val/test splits over all samples.

`--shard I/N` renders only the indices that are I modulo N, so N processes or machines can write
into one folder; `gtd-data split ROOT` then writes the splits of the union, byte-identical to a
one-process run.

    gtd-synth --out data/synth --n 2000 --seed 0 --workers 2 --size 640x480 --preview
    gtd-synth --out /shared/synth --n 100000 --shard 3/16     # one of 16 array jobs
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import os
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gtd.command import (
    add_max_pixels_option,
    add_progress_option,
    add_shard_option,
    apply_limits,
    command,
    non_negative_int,
    positive_int,
)
from gtd.config import from_dict
from gtd.dataset import (
    DEPTH_SCALE,
    SPLITS,
    DatasetInfo,
    create_dataset,
    list_ids,
    random_split,
    read_info,
    read_sample,
    write_sample,
    write_splits,
)
from gtd.errors import ConfigError
from gtd.io import (
    DatasetError,
    LimitError,
    check_pixels,
    remove_if_unlocked,
    write_png,
    writer_lock,
)
from gtd.labelme import labelme_from_masks
from gtd.masks import overlay_masks
from gtd.object_files import register_objects, registered_objects, resolve_objects
from gtd.objects import HOUSEHOLD, OBJECTS, YCB6, ObjectSpec, objects_digest
from gtd.offscreen import gl_backend
from gtd.shard import (
    Shard,
    ShardRunner,
    add_executor_arguments,
    executor_options,
    run_shards,
    shard_argv,
)
from gtd.sizes import size_type
from gtd.synthetic_render import SyntheticRenderer
from gtd.synthetic_scene import LAYOUTS, SceneConfig, intrinsics, scene_record
from gtd.taxonomy import COLOURS, GRASP_TYPES

SYNTH_VERSION = 1
"""Bumped whenever a change alters the pixels a (seed, index, config) gives; part of dataset.yaml."""

MAX_RENDER_SIDE = 16384
"""The largest image side offscreen OpenGL renders (llvmpipe's and most GPUs' framebuffer limit)."""
OBJECT_GROUPS = {"all": tuple(OBJECTS), "household": HOUSEHOLD, "ycb": YCB6}


def sample_id(index: int) -> str:
    """The ID of sample `index` (zero-padded so IDs sort by index)."""
    return f"{index:06d}"


@dataclass(frozen=True)
class SynthStats:
    """What a `synthesize` call did.

    Attributes:
        root: dataset folder.
        rendered: samples rendered by this call.
        skipped: samples already complete.
        seconds: wall time of the rendering loop.
        render_seconds, label_seconds, write_seconds: time summed over samples (all workers) for
            scene building + rendering + masks, polygon tracing, and file writing.
    """

    root: Path
    rendered: int
    skipped: int
    seconds: float
    render_seconds: float
    label_seconds: float
    write_seconds: float


def _synth_record(seed: int, config: SceneConfig) -> dict[str, Any]:
    return {
        "generator_version": SYNTH_VERSION,
        "seed": seed,
        "config": config.to_dict(),
        # the objects' geometry, not only their names: an edited object file is another dataset
        "objects_sha256": objects_digest(OBJECTS[name] for name in config.objects),
    }


def prepare_dataset(root: str | os.PathLike[str], *, seed: int, config: SceneConfig) -> Path:
    """Create `root` with its dataset.yaml, or check that an existing one was made the same way.

    Raises:
        DatasetError: `root` holds a dataset made with another seed, size, object set or renderer
            version (resuming would mix two datasets).
    """
    root = Path(root)
    record = _synth_record(seed, config)
    if (root / "dataset.yaml").exists():
        info = read_info(root)
        found = info.extra.get("synth")
        if isinstance(found, dict) and "objects_sha256" not in found:
            record.pop("objects_sha256")  # made before the digest was recorded: names only
        if found != record:
            raise DatasetError(
                root / "dataset.yaml",
                f"was made with other settings ({_describe(found)}), not ({_describe(record)}); "
                "use another --out folder or the same options to resume",
            )
        return create_dataset(root)
    info = DatasetInfo(
        name=root.name or "gtd-synth",
        image_size=[config.width, config.height],
        depth_scale=DEPTH_SCALE,
        objects=list(config.objects),
        source=f"gtd-synth: MuJoCo renders of object-file objects (gtd.object_files), seed {seed}",
        licence="CC0-1.0",
        intrinsics=intrinsics(config),
        extra={"synth": record},
    )
    return create_dataset(root, info)


def _describe(record: Any) -> str:
    if not isinstance(record, dict):
        return "not by gtd-synth"
    cfg = record.get("config", {})
    digest = str(record.get("objects_sha256", "not recorded"))[:12]
    return (
        f"seed {record.get('seed')}, {cfg.get('width')}x{cfg.get('height')}, "
        f"{len(cfg.get('objects', []))} objects (geometry {digest}), "
        f"version {record.get('generator_version')}"
    )


def is_complete(root: Path, index: int) -> bool:
    """Whether sample `index` was written completely (its image exists; it is written last)."""
    return (root / "images" / f"{sample_id(index)}.png").is_file()


def render_and_write(
    renderer: SyntheticRenderer, root: Path, *, seed: int, index: int
) -> tuple[float, float, float]:
    """Render sample `index` and write its image, depth, masks and labelme JSON.

    Returns:
        Seconds spent (rendering, tracing polygons, writing files).
    """
    t0 = time.perf_counter()
    sample = renderer.render(seed=seed, index=index)
    t1 = time.perf_counter()
    sid = sample_id(index)
    extra = {"gtd_synth": {"seed": seed, "index": index, **scene_record(sample.scene)}}
    doc = labelme_from_masks(sample.masks, image_path=f"../images/{sid}.png", extra=extra)
    t2 = time.perf_counter()
    write_sample(
        root,
        sid,
        image=sample.image,
        depth=sample.depth,
        masks=sample.masks,
        labels=doc,
        depth_scale=DEPTH_SCALE,
    )
    return t1 - t0, t2 - t1, time.perf_counter() - t2


# worker state of a multiprocessing pool (one renderer per process)
_WORKER: dict[str, Any] = {}


def _worker_init(
    config: SceneConfig, root: str, seed: int, objects: tuple[ObjectSpec, ...] = ()
) -> None:
    register_objects(objects)  # objects from files: a spawned process has only the built-ins
    _WORKER["renderer"] = SyntheticRenderer(config)
    _WORKER["root"] = Path(root)
    _WORKER["seed"] = seed


def _worker_task(index: int) -> tuple[int, float, float, float]:
    times = render_and_write(
        _WORKER["renderer"], _WORKER["root"], seed=_WORKER["seed"], index=index
    )
    return (index, *times)


def synthesize(
    root: str | os.PathLike[str],
    *,
    n: int,
    seed: int = 0,
    config: SceneConfig | None = None,
    workers: int = 1,
    progress: bool = True,
    preview: bool = False,
    test_fraction: float = 0.1,
    val_fraction: float = 0.1,
    shard: Shard | None = None,
) -> SynthStats:
    """Render samples 0..n-1 that are not complete yet, then write the splits (and a preview).

    With a `shard` I/N other than the whole job, only the indices that are I modulo N are
    rendered, and neither splits nor preview are written: run `gtd-data split ROOT` once every
    shard has finished.

    Args:
        root: dataset folder (created if missing).
        n: number of samples the dataset should have.
        seed: dataset seed.
        config: scene configuration (default `SceneConfig()`: 640x480, all objects).
        workers: rendering processes; 1 renders in this process.
        progress: show a tqdm progress bar.
        preview: write `ROOT/preview.png`, a contact sheet of the first samples with masks overlaid.
        test_fraction: share of the images in the seeded random test split (the paper's 10 %).
        val_fraction: share of the images in the val split (model selection).
        shard: the part of the indices this call renders (default: all).

    Raises:
        DatasetError: `root` holds a dataset made with other settings.
        RenderError: offscreen rendering is unavailable.
        ConfigError: an option out of range (see `check_options`), before anything is written.
        LockedError: another process is writing the same shard of `root`.
    """
    config = config or SceneConfig()
    shard = shard or Shard()
    check_options(
        n=n,
        seed=seed,
        config=config,
        workers=workers,
        test_fraction=test_fraction,
        val_fraction=val_fraction,
    )
    with writer_lock(lock_path(root, shard), what=f"shard {shard} of {root}"):
        return _synthesize(
            Path(root),
            n=n,
            seed=seed,
            config=config,
            workers=workers,
            progress=progress,
            preview=preview,
            test_fraction=test_fraction,
            val_fraction=val_fraction,
            shard=shard,
        )


def _synthesize(
    root: Path,
    *,
    n: int,
    seed: int,
    config: SceneConfig,
    workers: int,
    progress: bool,
    preview: bool,
    test_fraction: float,
    val_fraction: float,
    shard: Shard,
) -> SynthStats:
    from tqdm import tqdm

    root = prepare_dataset(root, seed=seed, config=config)
    _remove_stale_temporaries(root, shard)
    mine = shard.select(range(n))
    todo = [i for i in mine if not is_complete(root, i)]
    totals = np.zeros(3)
    start = time.perf_counter()
    bar = tqdm(
        total=len(todo),
        desc=f"gtd-synth {root}",
        unit="img",
        disable=True if not progress or not todo else None,  # None: on a terminal only
    )
    if todo and workers == 1:
        with SyntheticRenderer(config) as renderer:
            for i in todo:
                totals += render_and_write(renderer, root, seed=seed, index=i)
                bar.update()
    elif todo:
        gl_backend()  # probe once here; workers inherit the choice through the environment
        # one llvmpipe thread per worker: the workers are the parallelism (pixels do not change)
        saved = os.environ.get("LP_NUM_THREADS")
        os.environ.setdefault("LP_NUM_THREADS", "0")
        try:
            ctx = multiprocessing.get_context("spawn")
            with ctx.Pool(
                min(workers, len(todo)),
                initializer=_worker_init,
                initargs=(config, str(root), seed, registered_objects()),
            ) as pool:
                for _, *times in pool.imap_unordered(_worker_task, todo, chunksize=2):
                    totals += times
                    bar.update()
        finally:
            if saved is None:
                os.environ.pop("LP_NUM_THREADS", None)
    bar.close()
    seconds = time.perf_counter() - start
    if shard.whole:
        ids = list_ids(root)
        splits = random_split(
            ids, test_fraction=test_fraction, val_fraction=val_fraction, seed=seed
        )
        write_splits(root, splits)
        if preview and ids:
            write_png(root / "preview.png", contact_sheet(root, ids[:8]))
    return SynthStats(root, len(todo), len(mine) - len(todo), seconds, *(float(t) for t in totals))


def _remove_stale_temporaries(root: Path, shard: Shard) -> None:
    """Delete temporary files an interrupted run of this shard left behind (`gtd.io`'s atomic
    writes name them `.ID.EXT.*.tmp`); complete files, other shards' files, and any temporary
    file a live writer still holds locked (`gtd.io.atomic_open`) are never touched."""
    for sub in ("images", "depth", "labels", "masks"):
        for p in (root / sub).glob(".*.tmp"):
            stem = p.name[1:].split(".", 1)[0]
            if stem.isdigit() and not shard.owns(int(stem)):
                continue
            remove_if_unlocked(p)


def lock_path(root: str | os.PathLike[str], shard: Shard) -> Path:
    """The writer lock file of one shard of a dataset folder (`ROOT/.gtd-synth.I-of-N.lock`)."""
    return Path(root) / f".gtd-synth.{shard.index}-of-{shard.count}.lock"


def check_options(
    *,
    n: int,
    seed: int,
    config: SceneConfig,
    workers: int,
    test_fraction: float,
    val_fraction: float,
) -> None:
    """Refuse options `synthesize` cannot honour, before anything is written.

    Raises:
        ConfigError: naming the option (`--seed`, `--n`, `--workers`, `--size`, fractions).
    """
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
        raise ConfigError(f"--seed must be an integer in [0, 2**63), got {seed!r}")
    if n < 0:
        raise ConfigError(f"--n must be >= 0, got {n}")
    if workers < 1:
        raise ConfigError(f"--workers must be >= 1, got {workers}")
    size = f"{config.width}x{config.height}"
    if max(config.width, config.height) > MAX_RENDER_SIDE:
        raise ConfigError(
            f"--size {size}: offscreen rendering allows at most {MAX_RENDER_SIDE} pixels a side"
        )
    try:
        check_pixels(config.height, config.width, source="--size", what="image")
    except LimitError as e:
        raise ConfigError(f"--size {size}: {e.reason}") from None
    try:
        random_split([], test_fraction=test_fraction, val_fraction=val_fraction)
    except ValueError as e:
        raise ConfigError(f"--test-fraction/--val-fraction: {e}") from None


def contact_sheet(
    root: str | os.PathLike[str], ids: Sequence[str], *, columns: int = 4, tile_width: int = 320
) -> np.ndarray:
    """A preview image: each sample's RGB above its masks overlaid, plus a colour legend.

    Returns:
        (H, W, 3) uint8 RGB.
    """
    tiles = []
    for sid in ids:
        s = read_sample(root, sid)
        over = overlay_masks(s.image, s.masks, alpha=0.6) if s.masks is not None else s.image
        pair = np.concatenate([s.image, over], axis=0)
        scale = tile_width / pair.shape[1]
        pair = cv2.resize(
            pair, (tile_width, round(pair.shape[0] * scale)), interpolation=cv2.INTER_AREA
        )
        cv2.putText(
            pair, sid, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1, cv2.LINE_AA
        )
        tiles.append(pair)
    th = max(t.shape[0] for t in tiles)
    tiles = [np.pad(t, ((0, th - t.shape[0]), (0, 0), (0, 0))) for t in tiles]
    while len(tiles) % columns:
        tiles.append(np.zeros_like(tiles[0]))
    rows = [np.concatenate(tiles[r : r + columns], axis=1) for r in range(0, len(tiles), columns)]
    sheet = np.concatenate(rows, axis=0)
    legend = np.full((24, sheet.shape[1], 3), 255, np.uint8)
    step = sheet.shape[1] // len(GRASP_TYPES)
    for k, name in enumerate(GRASP_TYPES):
        x = k * step + 6
        cv2.rectangle(legend, (x, 5), (x + 14, 19), tuple(int(c) for c in COLOURS[k]), -1)
        cv2.putText(
            legend, name, (x + 20, 17), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA
        )
    return np.concatenate([sheet, legend], axis=0)


def ensure_synthetic(
    root: str | os.PathLike[str],
    *,
    n: int = 200,
    seed: int = 0,
    size: tuple[int, int] = (120, 160),
    scene: Mapping[str, Any] | None = None,
    workers: int = 1,
) -> Path:
    """Return a synthetic dataset at `root` with samples 0..n-1, rendering only what is missing.

    Args:
        root: dataset folder.
        n: number of samples.
        seed: dataset seed.
        size: (height, width) of the images.
        scene: more `SceneConfig` fields (e.g. {"objects": ["ycb"], "layout": "experiment",
            "max_distractors": 0}); object groups (all, household, ycb) are expanded.
        workers: rendering processes (the files do not depend on it).

    Raises:
        DatasetError: `root` holds a dataset made with other settings.
        RenderError: offscreen rendering is unavailable.
        ValueError: unknown or invalid scene fields.
    """
    root = Path(root)
    config = scene_config(size, scene)
    complete = all((root / "splits" / f"{name}.txt").is_file() for name in SPLITS) and all(
        is_complete(root, i) for i in range(n)
    )
    if complete:
        prepare_dataset(root, seed=seed, config=config)  # still refuse a dataset made otherwise
        return root
    synthesize(root, n=n, seed=seed, config=config, workers=workers, progress=False)
    return root


def scene_config(
    size: tuple[int, int], scene: Mapping[str, Any] | None = None, *, source: str = "scene"
) -> SceneConfig:
    """`SceneConfig` of (height, width) `size` and the fields in `scene` (object groups expanded),
    through the one config loader (`gtd.config.from_dict`: unknown keys and wrong types are errors).

    Raises:
        ConfigError: an unknown field or value, naming `source` and the field.
    """
    fields = dict(scene or {})
    known = set(SceneConfig.__dataclass_fields__) - {"width", "height"}
    unknown = sorted(set(fields) - known)
    if unknown:
        raise ConfigError(
            f"{source}: unknown scene option(s) {unknown}; known: {', '.join(sorted(known))}"
        )
    if "objects" in fields:
        objects = fields["objects"]
        fields["objects"] = parse_objects([objects] if isinstance(objects, str) else objects)
    return from_dict(SceneConfig, {"height": size[0], "width": size[1], **fields}, source=source)


def parse_objects(names: Sequence[str]) -> tuple[str, ...]:
    """Expand object names, groups (all, household, ycb), built-in sets and object files (.yaml,
    whose objects are registered) into unique object names, in order.

    Raises:
        ConfigError: an unknown name.
        GtdError: a bad object file.
    """
    if isinstance(names, str) or not all(isinstance(n, str) for n in names):
        raise ConfigError(f"objects must be a list of names, got {names!r}")
    return resolve_objects(names, groups=OBJECT_GROUPS)


def _share(text: str) -> float:
    """argparse `type=` for a share of images in [0, 1] (`--shadows`)."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 0.0 <= value <= 1.0:  # NaN fails too
        raise argparse.ArgumentTypeError(f"must be a number in [0, 1], got {text!r}")
    return value


_share.__name__ = "share"


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="gtd-synth",
        description="Render a synthetic grasp-type dataset (gtd-v1) with MuJoCo on the CPU. "
        "Resumable: re-running with the same options renders only missing samples.",
    )
    p.add_argument("--out", required=True, type=Path, help="dataset folder (created if missing)")
    p.add_argument(
        "--n", type=non_negative_int, default=2000, help="number of samples (default 2000)"
    )
    p.add_argument("--seed", type=non_negative_int, default=0, help="dataset seed (default 0)")
    p.add_argument(
        "--workers", type=positive_int, default=1, help="rendering processes (default 1)"
    )
    p.add_argument(
        "--size",
        type=size_type(minimum=8),
        default=(480, 640),
        help="WIDTHxHEIGHT (default 640x480)",
    )
    p.add_argument(
        "--objects",
        nargs="+",
        default=["all"],
        help="object names, groups or object files: all (default), household, ycb, ycb6, train, "
        "tune, test, names such as mug banana, or FILE.yaml (docs/synthetic.md, Object files)",
    )
    p.add_argument(
        "--max-objects",
        type=positive_int,
        default=6,
        help="labelled objects per image, at most (default 6)",
    )
    p.add_argument(
        "--max-distractors",
        type=non_negative_int,
        default=4,
        help="unlabelled clutter per image, at most (default 4)",
    )
    p.add_argument(
        "--shadows",
        type=_share,
        default=0.5,
        metavar="P",
        help="share of images with cast shadows (default 0.5; each costs an extra render pass)",
    )
    p.add_argument(
        "--layout",
        choices=LAYOUTS,
        default="tabletop",
        help="tabletop (default: clutter from any view) or experiment (one object, the grasping "
        "experiment's table and camera, varied)",
    )
    p.add_argument(
        "--test-fraction",
        type=float,
        default=0.1,
        help="share of the images in splits/test.txt (default 0.1)",
    )
    p.add_argument(
        "--val-fraction",
        type=float,
        default=0.1,
        help="share of the images in splits/val.txt (default 0.1; model selection)",
    )
    add_shard_option(
        p,
        what="sample indices",
        note="no splits are written: run `gtd-data split ROOT` once all shards are done",
    )
    add_max_pixels_option(p)
    p.add_argument("--preview", action="store_true", help="write ROOT/preview.png, a contact sheet")
    add_progress_option(p, "--quiet")
    add_executor_arguments(p)
    return p


def run_sharded(args: argparse.Namespace, argv: Sequence[str]) -> None:
    """`--executor E --shards N`: the N shards rendered by engine E (each resumes what it has),
    then the splits (and preview) of the union written here, as one process would.

    Raises:
        DatasetError: with --shard, or when a shard failed.
    """
    if not args.shard.whole:
        raise DatasetError(args.out, "--executor/--shards run every shard: drop --shard")
    count = args.shards or 1
    runner = ShardRunner(main, tuple(shard_argv(argv)))
    codes = run_shards(
        runner,
        count,
        executor=args.executor or "local",
        folder=args.out,
        options=executor_options(args.executor_option),
    )
    failed = [f"{i}/{count}" for i, c in enumerate(codes) if c != 0]
    if failed:
        raise DatasetError(args.out, f"shards {failed} failed; rerun the command to resume")


@command(interrupted="interrupted; re-run the same command to continue")
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-synth`; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)
    apply_limits(args)
    if args.executor or args.shards:
        run_sharded(args, argv)
    config = SceneConfig(
        height=args.size[0],
        width=args.size[1],
        objects=parse_objects(args.objects),
        max_objects=args.max_objects,
        max_distractors=args.max_distractors,
        shadow_probability=args.shadows,
        layout=args.layout,
    )
    stats = synthesize(
        args.out,
        n=args.n,
        seed=args.seed,
        config=config,
        workers=args.workers,
        progress=not args.no_progress,
        preview=args.preview,
        test_fraction=args.test_fraction,
        val_fraction=args.val_fraction,
        shard=args.shard,
    )
    busy = stats.render_seconds + stats.label_seconds + stats.write_seconds
    rate = stats.rendered / stats.seconds if stats.seconds > 0 else 0.0
    print(f"{stats.root}: {stats.rendered} rendered, {stats.skipped} already there", end="")
    if stats.rendered:
        print(
            f", {rate:.1f} images/s; time: render {100 * stats.render_seconds / busy:.0f} %, "
            f"polygons {100 * stats.label_seconds / busy:.0f} %, write {100 * stats.write_seconds / busy:.0f} %"
        )
    else:
        print()
    if not args.shard.whole:
        print(
            f"shard {args.shard}: no splits written; once all {args.shard.count} shards are done, "
            f"run `gtd-data split {stats.root}`"
            + (f" with --test-fraction {args.test_fraction}" if args.test_fraction != 0.1 else "")
            + (f" --val-fraction {args.val_fraction}" if args.val_fraction != 0.1 else "")
        )
    elif args.preview:
        print(f"preview: {stats.root / 'preview.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
