"""The `gtd-v1` dataset format on disk: `dataset.yaml`, images, depth, labels, masks, splits.

```
ROOT/dataset.yaml       DatasetInfo
ROOT/images/ID.png|jpg  RGB
ROOT/depth/ID.png       optional, uint16 in depth_scale units, 0 = unknown
ROOT/labels/ID.json     labelme schema
ROOT/masks/ID.png       uint8, bit k = grasp type k, bit 7 = ignore
ROOT/splits/NAME.txt    one ID a line
```
A sample's image is written last, so an ID is listed only once all its files are complete.
"""

from __future__ import annotations

import dataclasses
import glob
import hashlib
import math
import os
import unicodedata
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from gtd.errors import ConfigError, DatasetError, shown
from gtd.io import (
    DEPTH_SCALE,
    atomic_write_bytes,
    atomic_write_text,
    read_depth_png,
    read_image,
    read_raw,
    read_text,
    remove_stale_temps,
    write_png,
)
from gtd.labelme import (
    LabelmeDoc,
    LabelmeError,
    check_points_in_image,
    doc_ignore,
    doc_masks,
    read_labelme,
    write_labelme,
)
from gtd.masks import pack_masks, unpack_masks
from gtd.taxonomy import GRASP_TYPES, IGNORE_BIT, NUM_CLASSES

FORMAT_VERSION = "gtd-v1"
MASK_ENCODING = "bitpacked-uint8-v1"
IMAGE_EXTENSIONS = (".png", ".jpg", ".jpeg")
MAX_INFO_BYTES = 1 << 20  # dataset.yaml is a few lines; a larger one is refused unread
_UNUSED_BITS = 0xFF & ~((1 << NUM_CLASSES) - 1) & ~(1 << IGNORE_BIT)


@dataclass
class DatasetInfo:
    """Contents of `dataset.yaml`.

    Attributes:
        name: dataset name.
        version: format version, always "gtd-v1".
        classes: grasp types in channel/bit order; must equal `gtd.taxonomy.GRASP_TYPES`.
        mask_encoding: "bitpacked-uint8-v1".
        image_size: [width, height] when all images share one size, else None.
        depth_scale: metres per depth PNG unit.
        objects: object names that appear.
        source: where the images come from.
        licence: licence of the data.
        intrinsics: camera intrinsics {fx, fy, cx, cy} in pixels, if known.
        extra: other keys, preserved.
    """

    name: str = "gtd"
    version: str = FORMAT_VERSION
    classes: list[str] = field(default_factory=lambda: list(GRASP_TYPES))
    mask_encoding: str = MASK_ENCODING
    image_size: list[int] | None = None
    depth_scale: float = DEPTH_SCALE
    objects: list[str] = field(default_factory=list)
    source: str = ""
    licence: str = ""
    intrinsics: dict[str, float] | None = None
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class Sample:
    """One sample read from disk: `image` (H, W, 3) uint8, `depth` (H, W) float32 metres (0 =
    unknown) or None, `masks` (6, H, W) bool and `ignore` (H, W) bool (None when unlabelled),
    `labels` the labelme document or None."""

    id: str
    image: np.ndarray
    depth: np.ndarray | None
    masks: np.ndarray | None
    ignore: np.ndarray | None
    labels: LabelmeDoc | None


@dataclass(frozen=True)
class Problem:
    """One validation finding: the file and what is wrong with it."""

    path: str
    reason: str

    def __str__(self) -> str:
        return f"{self.path}: {self.reason}"


def read_info(root: str | os.PathLike[str]) -> DatasetInfo:
    """Read and check `ROOT/dataset.yaml`; every field is type-checked.

    Raises:
        DatasetError: missing, unreadable, non-UTF-8 or invalid file, a field of the wrong type
            (naming the key), another format version, other classes.
    """
    path = Path(root) / "dataset.yaml"
    if not path.is_file():
        raise DatasetError(
            path,
            "not found; is this a gtd-v1 dataset folder? (`gtd-data import-labelme` makes one)",
        )
    return parse_info(read_text(path, what="dataset.yaml", limit=MAX_INFO_BYTES), source=path)


def parse_info(text: str, *, source: str | os.PathLike[str] = "dataset.yaml") -> DatasetInfo:
    """Parse and check the text of a `dataset.yaml` (see `read_info`).

    Raises:
        DatasetError: naming `source` and the key.
    """
    raw = safe_yaml(text, source=source)
    if not isinstance(raw, dict):
        raise DatasetError(source, "must be a YAML mapping")
    bad_keys = [k for k in raw if not isinstance(k, str)]
    if bad_keys:
        raise DatasetError(source, f"keys must be strings, got {shown(bad_keys[0])}")
    known = {f.name for f in dataclasses.fields(DatasetInfo)} - {"extra"}
    values = {k: v for k, v in raw.items() if k in known}
    for key, check in _INFO_CHECKS.items():
        if key in values:
            problem = check(values[key])
            if problem:
                raise DatasetError(source, f"{key}: {problem}, got {shown(values[key])}")
    if "intrinsics" in values and values["intrinsics"] is not None:
        values["intrinsics"] = {k: float(v) for k, v in values["intrinsics"].items()}
    if "depth_scale" in values:
        values["depth_scale"] = float(values["depth_scale"])
    info = DatasetInfo(**values)
    info.extra = {k: v for k, v in raw.items() if k not in known}
    if info.version != FORMAT_VERSION:
        raise DatasetError(source, f"version {info.version!r} is not {FORMAT_VERSION!r}")
    if list(info.classes) != list(GRASP_TYPES):
        raise DatasetError(
            source, f"classes {shown(info.classes)} differ from the grasp types {list(GRASP_TYPES)}"
        )
    if info.mask_encoding != MASK_ENCODING:
        raise DatasetError(source, f"mask_encoding {info.mask_encoding!r} is not {MASK_ENCODING!r}")
    return info


class _NoAliasLoader(yaml.SafeLoader):
    """`yaml.SafeLoader` that refuses aliases: `*name` expansion is a memory bomb."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            raise _AliasFound
        return super().compose_node(parent, index)


class _AliasFound(Exception):
    pass


def safe_yaml(text: str, *, source: str | os.PathLike[str]) -> Any:
    """`yaml.safe_load` that also refuses aliases and deep nesting, naming `source`."""
    try:
        return yaml.load(text, Loader=_NoAliasLoader)  # a SafeLoader: no tags run
    except _AliasFound:
        raise DatasetError(source, "YAML aliases (*name) are not allowed") from None
    except yaml.YAMLError as e:
        raise DatasetError(source, f"invalid YAML: {' '.join(str(e).split())}") from None
    except RecursionError:
        raise DatasetError(source, "invalid YAML: nested too deeply") from None


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def _str_list(v: Any) -> str | None:
    ok = isinstance(v, list) and all(isinstance(x, str) for x in v)
    return None if ok else "must be a list of strings"


def _image_size(v: Any) -> str | None:
    if v is None:
        return None
    ok = (
        isinstance(v, list)
        and len(v) == 2
        and all(isinstance(x, int) and not isinstance(x, bool) and x > 0 for x in v)
    )
    return None if ok else "must be [width, height] of positive integers or null"


def _positive_finite(v: Any) -> str | None:
    ok = _is_number(v) and math.isfinite(v) and v > 0
    return None if ok else "must be a positive finite number"


def _intrinsics(v: Any) -> str | None:
    if v is None:
        return None
    ok = isinstance(v, dict) and all(
        isinstance(k, str) and _is_number(x) and math.isfinite(x) for k, x in v.items()
    )
    return None if ok else "must map names (fx, fy, cx, cy) to finite numbers, or be null"


def _string(v: Any) -> str | None:
    return None if isinstance(v, str) else "must be a string"


_INFO_CHECKS: dict[str, Any] = {
    "name": _string,
    "version": _string,
    "classes": _str_list,
    "mask_encoding": _string,
    "image_size": _image_size,
    "depth_scale": _positive_finite,
    "objects": _str_list,
    "source": _string,
    "licence": _string,
    "intrinsics": _intrinsics,
}


def write_info(root: str | os.PathLike[str], info: DatasetInfo) -> None:
    """Write `ROOT/dataset.yaml` atomically."""
    data = dataclasses.asdict(info)
    data.update(data.pop("extra"))
    atomic_write_text(Path(root) / "dataset.yaml", yaml.safe_dump(data, sort_keys=False))


def create_dataset(root: str | os.PathLike[str], info: DatasetInfo | None = None) -> Path:
    """Create the folder layout and `dataset.yaml` (kept if one exists and `info` is None).

    Also removes the temporary files of writes that a killed process left (`remove_stale_temps`).
    """
    root = Path(root)
    for sub in ("images", "depth", "labels", "masks", "splits"):
        (root / sub).mkdir(parents=True, exist_ok=True)
        remove_stale_temps(root / sub)  # what killed writes left behind
    remove_stale_temps(root)
    if info is not None or not (root / "dataset.yaml").exists():
        write_info(root, info or DatasetInfo(name=root.name))
    return root


def image_file(root: str | os.PathLike[str], sample_id: str) -> Path:
    """Path of a sample's image (PNG or JPEG).

    Raises:
        DatasetError: no image with that ID.
    """
    images = Path(root) / "images"
    for ext in IMAGE_EXTENSIONS:
        p = images / f"{sample_id}{ext}"
        if p.is_file():
            return p
    # list_ids accepts any case of the extension (a.PNG, b.JPG): find those too
    for p in images.glob(f"{glob.escape(sample_id)}.*"):
        if p.suffix.lower() in IMAGE_EXTENSIONS and p.stem == sample_id and p.is_file():
            return p
    raise DatasetError(images / f"{sample_id}.png", "image not found")


MAX_ID_BYTES = 200  # file names hold 255 bytes: the ID, an extension and a temporary prefix


def sample_id_problem(sample_id: str) -> str | None:
    """Why `sample_id` cannot be a sample ID, or None when it can.

    IDs are file stems and lines of the split files (one ID a line, each line stripped), so an
    ID must be non-empty, not hidden (a leading "."), without leading or trailing whitespace,
    line breaks, control characters or path separators, and at most `MAX_ID_BYTES` bytes of
    UTF-8. Imports refuse such IDs and `validate_dataset` reports them: one rule for both.
    """
    if not sample_id:
        return "the ID is empty"
    shown_id = repr(sample_id)
    if sample_id.startswith("."):
        return f"ID {shown_id} starts with '.' (a hidden file, never listed)"
    if sample_id != sample_id.strip():
        return (
            f"ID {shown_id} has leading or trailing whitespace, which the split files "
            "(one ID a line, stripped) cannot hold"
        )
    if len(f"x{sample_id}x".splitlines()) > 1:
        return f"ID {shown_id} holds a line break, which the split files cannot hold"
    bad = next((c for c in sample_id if unicodedata.category(c) in ("Cc", "Cs")), None)
    if bad is not None:
        return f"ID {shown_id} holds the control character U+{ord(bad):04X}"
    if "/" in sample_id or "\\" in sample_id:
        return f"ID {shown_id} holds a path separator"
    try:
        size = len(sample_id.encode("utf-8"))
    except UnicodeEncodeError:  # lone surrogates from undecodable file names
        return f"ID {shown_id} is not valid Unicode"
    if size > MAX_ID_BYTES:
        return f"ID {shown_id[:40]}... is {size} bytes long; at most {MAX_ID_BYTES} are allowed"
    return None


def list_ids(root: str | os.PathLike[str]) -> list[str]:
    """Sorted IDs of all images in `ROOT/images`."""
    images = Path(root) / "images"
    if not images.is_dir():
        raise DatasetError(images, "folder not found")
    return sorted(
        p.stem
        for p in images.iterdir()
        if p.suffix.lower() in IMAGE_EXTENSIONS and not p.name.startswith(".")
    )


def encode_depth(depth: np.ndarray, *, depth_scale: float) -> np.ndarray:
    """Metres (H, W) float -> uint16 PNG units; non-finite, <= 0 or out-of-range values become 0 (unknown)."""
    units = np.where(np.isfinite(depth), depth / depth_scale, 0.0)
    units = np.where((units > 0) & (units <= np.iinfo(np.uint16).max), np.round(units), 0.0)
    return units.astype(np.uint16)


def write_sample(
    root: str | os.PathLike[str],
    sample_id: str,
    *,
    image: np.ndarray,
    depth: np.ndarray | None = None,
    masks: np.ndarray | None = None,
    ignore: np.ndarray | None = None,
    labels: LabelmeDoc | None = None,
    depth_scale: float = DEPTH_SCALE,
    image_source: str | os.PathLike[str] | None = None,
) -> None:
    """Write one sample's files atomically, the image last.

    Args:
        image: (H, W, 3) uint8 RGB, written as PNG.
        depth: (H, W) float32 metres, 0 or non-finite for unknown.
        masks: (6, H, W) bool; when None and `labels` is given, derived from the labels.
        ignore: (H, W) bool pixels to ignore.
        labels: labelme document; its imagePath is set to the image's relative path and its
            imageData to null.
        image_source: a PNG/JPEG file holding `image`, copied byte for byte instead of re-encoding.
    """
    root = Path(root)
    h, w = image.shape[:2]
    suffix = Path(image_source).suffix.lower() if image_source is not None else ".png"
    if suffix == ".jpeg":
        suffix = ".jpg"
    if suffix not in IMAGE_EXTENSIONS:
        raise ValueError(f"{image_source}: images must be PNG or JPEG")
    # check everything before writing anything, so a bad sample leaves no partial files
    if depth is not None and depth.shape != (h, w):
        raise ValueError(f"depth must be {(h, w)}, got {depth.shape}")
    if labels is not None:
        # the image lives in images/: point at it, and do not embed a second copy
        labels = dataclasses.replace(
            labels, image_path=f"../images/{sample_id}{suffix}", image_data=None
        )
        if masks is None:
            masks = doc_masks(labels)
            if ignore is None:
                ignore = doc_ignore(labels)
    if masks is not None:
        if masks.shape != (NUM_CLASSES, h, w):
            raise ValueError(f"masks must be {(NUM_CLASSES, h, w)}, got {masks.shape}")
        packed = pack_masks(masks, ignore=ignore)
    if depth is not None:
        write_png(root / "depth" / f"{sample_id}.png", encode_depth(depth, depth_scale=depth_scale))
    if labels is not None:
        write_labelme(root / "labels" / f"{sample_id}.json", labels)
    if masks is not None:
        write_png(root / "masks" / f"{sample_id}.png", packed)
    if image_source is not None:
        atomic_write_bytes(
            root / "images" / f"{sample_id}{suffix}", Path(image_source).read_bytes()
        )
    else:
        write_png(root / "images" / f"{sample_id}.png", image)


def read_masks(
    root: str | os.PathLike[str], sample_id: str
) -> tuple[np.ndarray, np.ndarray] | None:
    """Read (masks (6, H, W) bool, ignore (H, W) bool) from the mask PNG, else from the labels; None if neither."""
    root = Path(root)
    mask_path = root / "masks" / f"{sample_id}.png"
    if mask_path.is_file():
        packed = read_raw(mask_path)
        if packed.ndim != 2 or packed.dtype != np.uint8:
            raise DatasetError(
                mask_path,
                f"mask PNG must be single-channel 8-bit, got {packed.shape} {packed.dtype}",
            )
        return unpack_masks(packed)
    label_path = root / "labels" / f"{sample_id}.json"
    if label_path.is_file():
        doc = read_labelme(label_path)
        return doc_masks(doc), doc_ignore(doc)
    return None


def read_depth(
    root: str | os.PathLike[str], sample_id: str, *, depth_scale: float = DEPTH_SCALE
) -> np.ndarray | None:
    """A sample's depth in metres (H, W) float32 (0 = unknown), or None if it has none."""
    path = Path(root) / "depth" / f"{sample_id}.png"
    if not path.is_file():
        return None
    return read_depth_png(path, depth_scale=depth_scale)


def read_sample(
    root: str | os.PathLike[str], sample_id: str, *, info: DatasetInfo | None = None
) -> Sample:
    """Read all files of one sample (see `Sample`).

    Raises:
        DatasetError: a missing image or a file that breaks the format, naming it.
    """
    root = Path(root)
    info = info or read_info(root)
    image = read_image(image_file(root, sample_id))
    label_path = root / "labels" / f"{sample_id}.json"
    labels = read_labelme(label_path) if label_path.is_file() else None
    found = read_masks(root, sample_id)
    masks, ignore = found if found is not None else (None, None)
    if masks is not None and masks.shape[1:] != image.shape[:2]:
        mask_path = root / "masks" / f"{sample_id}.png"
        raise DatasetError(
            mask_path if mask_path.is_file() else label_path,  # masks came from the labels
            f"size {masks.shape[1:]} differs from the image's {image.shape[:2]}",
        )
    depth = read_depth(root, sample_id, depth_scale=info.depth_scale)
    if depth is not None and depth.shape != image.shape[:2]:
        raise DatasetError(
            root / "depth" / f"{sample_id}.png",
            f"size {depth.shape} differs from the image's {image.shape[:2]}",
        )
    return Sample(sample_id, image, depth, masks, ignore, labels)


SPLITS = ("train", "val", "test")
"""The three splits every gtd-v1 dataset has: models learn on train, are selected on val (best
checkpoint, early stopping, thresholds) and reported on test."""


def random_split(
    ids: list[str], *, test_fraction: float = 0.1, val_fraction: float = 0.1, seed: int = 0
) -> dict[str, list[str]]:
    """Seeded random train/val/test split of `ids`; each list sorted.

    Both fractions are shares of all images (the paper's 10 % test by default, and 10 % val). The
    test IDs depend only on (ids, seed, test_fraction), so adding val to a dataset split before
    val existed keeps its test split and moves images from train to val. A non-zero fraction
    gets at least one image while train keeps one.
    """
    for name, value in (("test_fraction", test_fraction), ("val_fraction", val_fraction)):
        if not 0.0 <= value < 1.0:
            raise ConfigError(f"{name} must be in [0, 1), got {value}")
    if test_fraction + val_fraction >= 1.0:
        raise ConfigError(
            f"test_fraction + val_fraction must leave images for train, got {test_fraction} + {val_fraction}"
        )
    order = np.random.default_rng(seed).permutation(len(ids))
    n_test = round(len(ids) * test_fraction)
    if test_fraction > 0 and n_test == 0 and len(ids) >= 2:
        n_test = 1
    n_val = round(len(ids) * val_fraction)
    if val_fraction > 0 and n_val == 0 and len(ids) - n_test >= 2:
        n_val = 1
    n_val = min(n_val, max(0, len(ids) - n_test - 1))
    ordered = sorted(ids)
    shuffled = [ordered[i] for i in order]
    return {
        "train": sorted(shuffled[n_test + n_val :]),
        "val": sorted(shuffled[n_test : n_test + n_val]),
        "test": sorted(shuffled[:n_test]),
    }


def write_splits(root: str | os.PathLike[str], splits: dict[str, list[str]]) -> None:
    """Write `ROOT/splits/NAME.txt` for every split, atomically."""
    for name, ids in splits.items():
        atomic_write_text(Path(root) / "splits" / f"{name}.txt", "".join(f"{i}\n" for i in ids))


def read_split(root: str | os.PathLike[str], name: str) -> list[str]:
    """IDs of split `name`.

    Raises:
        DatasetError: the split file is missing (run `gtd-data split`) or names a missing image.
    """
    path = Path(root) / "splits" / f"{name}.txt"
    if not path.is_file():
        if name == "val" and (Path(root) / "splits" / "train.txt").is_file():
            raise DatasetError(
                path,
                "split 'val' not found: this dataset has only train/test (made before val "
                f"existed); add it with `gtd-data split {root}` (same --seed and --test-fraction "
                "keep the test split; --val-fraction, default 0.1, moves images from train to val)",
            )
        raise DatasetError(path, f"split {name!r} not found; run `gtd-data split {root}`")
    ids = [line.strip() for line in read_text(path, what="split").splitlines() if line.strip()]
    missing = sorted(set(ids) - set(list_ids(root)))
    if missing:
        raise DatasetError(path, f"{len(missing)} IDs have no image, e.g. {missing[0]!r}")
    return ids


def dataset_fingerprint(root: str | os.PathLike[str]) -> str:
    """sha256 of the dataset's image list: each split's IDs (in `SPLITS` order, then any other
    split file) with their image file's name and byte size, so a changed, added or moved image
    changes it. Reads no image data (a stat per image).

    Raises:
        DatasetError: no images folder.
    """
    root = Path(root)
    digest = hashlib.sha256()
    names = (
        {p.stem for p in (root / "splits").glob("*.txt")} if (root / "splits").is_dir() else set()
    )
    for name in [*[n for n in SPLITS if n in names], *sorted(names - set(SPLITS))]:
        path = root / "splits" / f"{name}.txt"
        ids = [line.strip() for line in read_text(path, what="split").splitlines() if line.strip()]
        for sample_id in sorted(ids):
            try:
                image = image_file(root, sample_id)
                entry = f"{name}\t{image.name}\t{image.stat().st_size}\n"
            except DatasetError:
                entry = f"{name}\t{sample_id}\tmissing\n"
            digest.update(entry.encode("utf-8"))
    if not names:
        for sample_id in list_ids(root):
            image = image_file(root, sample_id)
            digest.update(f"-\t{image.name}\t{image.stat().st_size}\n".encode())
    return digest.hexdigest()


MIN_SPLIT_IMAGES = 5
"""Below this many images a val or test split's IoU (and thresholds tuned on val) say little."""


def split_report(
    splits: dict[str, list[str]],
    *,
    statuses: dict[str, str],
    kept_statuses: Sequence[str] | None = None,
) -> tuple[list[str], list[str]]:
    """What a split includes and leaves out, for `gtd-data split` to print.

    Args:
        splits: {"train": [...], "val": [...], "test": [...]}, as `random_split` gives.
        statuses: every image's review status (`gtd.review.read_status`), ID -> status; the
            images of the dataset, split or not.
        kept_statuses: the --status values the split was restricted to (None: all images).

    Returns:
        (lines, warnings): one line for what was left out and why, one per split with its
        review statuses; warnings for splits under `MIN_SPLIT_IMAGES` images and for images of
        an unfinished review status that went into a split.
    """
    placed = {i for members in splits.values() for i in members}
    lines: list[str] = []
    warnings: list[str] = []
    left = sorted(i for i in statuses if i not in placed)
    if left:
        by_status = Counter(statuses[i] for i in left)
        why = f"--status {' '.join(kept_statuses)}" if kept_statuses else "not split"
        parts = ", ".join(f"{n} {status}" for status, n in sorted(by_status.items()))
        example = ", ".join(left[:3]) + (", ..." if len(left) > 3 else "")
        lines.append(f"left out {len(left)} of {len(statuses)} images ({why}): {parts} ({example})")
    else:
        lines.append(f"all {len(statuses)} images are in a split")
    for name, members in splits.items():
        counts = Counter(statuses.get(i, "todo") for i in members)
        parts = ", ".join(f"{n} {status}" for status, n in sorted(counts.items()))
        lines.append(f"  {name}: {len(members)} images ({parts or 'none'})")
        unfinished = sorted(i for i in members if statuses.get(i) in ("todo", "needs_review"))
        if unfinished:
            example = ", ".join(unfinished[:3]) + (", ..." if len(unfinished) > 3 else "")
            warnings.append(
                f"{name} holds {len(unfinished)} image(s) marked todo or needs_review ({example}); "
                "`--status accepted --status labelled` leaves them out"
            )
        if name != "train" and len(members) < MIN_SPLIT_IMAGES:
            warnings.append(
                f"{name} has {len(members)} image(s), under {MIN_SPLIT_IMAGES}: "
                + ("its IoU and thresholds tuned on it say" if name == "val" else "its IoU says")
                + " little; label more images or raise --"
                + ("val" if name == "val" else "test")
                + "-fraction"
            )
    return lines, warnings


def split_seed(info: DatasetInfo) -> int:
    """The seed `gtd-data split` uses by default: a gtd-synth dataset's own seed (the one its
    splits were drawn with), else 0."""
    synth = info.extra.get("synth")
    seed = synth.get("seed") if isinstance(synth, dict) else None
    return seed if isinstance(seed, int) and not isinstance(seed, bool) else 0


def validate_dataset(root: str | os.PathLike[str]) -> list[Problem]:
    """Check every file of a dataset; return all problems found (empty when valid)."""
    root = Path(root)
    problems: list[Problem] = []

    def add(path: Path, reason: str) -> None:
        problems.append(Problem(str(path), reason))

    try:
        info = read_info(root)
    except DatasetError as e:
        return [Problem(e.path, e.reason)]
    try:
        ids = list_ids(root)
    except DatasetError as e:
        return [Problem(e.path, e.reason)]
    if not ids:
        add(root / "images", "no images")
    for sample_id in sorted(i for i, n in Counter(ids).items() if n > 1):
        add(root / "images", f"more than one image with ID {sample_id!r} (e.g. .png and .jpg)")
    ids = sorted(set(ids))
    id_set = set(ids)
    for sample_id in ids:
        problem = sample_id_problem(sample_id)
        if problem:
            add(image_file(root, sample_id), problem)
    for sub, ext in (("labels", ".json"), ("masks", ".png"), ("depth", ".png")):
        folder = root / sub
        if folder.is_dir():
            for p in sorted(folder.iterdir()):
                if p.name.startswith("."):
                    continue
                if p.suffix != ext:
                    add(p, f"unexpected file in {sub}/ (expected *{ext})")
                elif p.stem not in id_set:
                    add(p, "no image with this ID")
    for sample_id in ids:
        problems.extend(_validate_sample(root, sample_id, info))
    problems.extend(_validate_splits(root, id_set))
    return problems


def _validate_sample(root: Path, sample_id: str, info: DatasetInfo) -> list[Problem]:
    problems: list[Problem] = []
    img_path = image_file(root, sample_id)
    try:
        image = read_image(img_path)
    except DatasetError as e:
        return [Problem(e.path, e.reason)]
    h, w = image.shape[:2]
    if info.image_size is not None and list(info.image_size) != [w, h]:
        problems.append(
            Problem(
                str(img_path),
                f"size {w}x{h} differs from dataset.yaml image_size {info.image_size}",
            )
        )
    label_path = root / "labels" / f"{sample_id}.json"
    if label_path.is_file():
        try:
            doc = read_labelme(label_path)
        except LabelmeError as e:
            problems.append(Problem(e.path, e.reason))
        else:
            if (doc.image_height, doc.image_width) != (h, w):
                problems.append(
                    Problem(
                        str(label_path),
                        f"imageHeight/imageWidth {doc.image_height}x{doc.image_width} differ from the image's {h}x{w}",
                    )
                )
            problems.extend(
                Problem(str(label_path), r) for r in check_points_in_image(doc, source=label_path)
            )
    mask_path = root / "masks" / f"{sample_id}.png"
    if mask_path.is_file():
        try:
            packed = read_raw(mask_path)
        except DatasetError as e:
            problems.append(Problem(e.path, e.reason))
        else:
            if packed.ndim != 2 or packed.dtype != np.uint8:
                problems.append(
                    Problem(
                        str(mask_path),
                        f"must be single-channel uint8, got {packed.shape} {packed.dtype}",
                    )
                )
            else:
                if packed.shape != (h, w):
                    problems.append(
                        Problem(
                            str(mask_path),
                            f"size {packed.shape[1]}x{packed.shape[0]} differs from the image's {w}x{h}",
                        )
                    )
                if (packed & _UNUSED_BITS).any():
                    problems.append(
                        Problem(
                            str(mask_path),
                            "bit 6 is set; only bits 0-5 (grasp types) and 7 (ignore) are defined",
                        )
                    )
    depth_path = root / "depth" / f"{sample_id}.png"
    if depth_path.is_file():
        try:
            raw = read_raw(depth_path)
        except DatasetError as e:
            problems.append(Problem(e.path, e.reason))
        else:
            if raw.ndim != 2 or raw.dtype != np.uint16:
                problems.append(
                    Problem(
                        str(depth_path),
                        f"must be single-channel uint16, got {raw.shape} {raw.dtype}",
                    )
                )
            elif raw.shape != (h, w):
                problems.append(
                    Problem(
                        str(depth_path),
                        f"size {raw.shape[1]}x{raw.shape[0]} differs from the image's {w}x{h}",
                    )
                )
    return problems


def _validate_splits(root: Path, id_set: set[str]) -> list[Problem]:
    problems: list[Problem] = []
    seen: dict[str, str] = {}
    folder = root / "splits"
    if not folder.is_dir():
        return problems
    for path in sorted(folder.glob("*.txt")):
        try:
            ids = [
                line.strip() for line in read_text(path, what="split").splitlines() if line.strip()
            ]
        except DatasetError as e:
            problems.append(Problem(e.path, e.reason))
            continue
        if len(ids) != len(set(ids)):
            problems.append(Problem(str(path), "lists an ID more than once"))
        for i in sorted(set(ids)):
            if i not in id_set:
                problems.append(Problem(str(path), f"ID {i!r} has no image"))
            elif i in seen and seen[i] != path.stem and path.stem in SPLITS:
                pair = sorted((seen[i], path.stem), key=SPLITS.index)
                problems.append(Problem(str(path), f"ID {i!r} is in both {pair[0]} and {pair[1]}"))
            if path.stem in SPLITS:
                seen.setdefault(i, path.stem)
    return problems


__all__ = [
    "DEPTH_SCALE",
    "MIN_SPLIT_IMAGES",
    "SPLITS",
    "DatasetInfo",
    "Problem",
    "Sample",
    "create_dataset",
    "dataset_fingerprint",
    "encode_depth",
    "image_file",
    "list_ids",
    "parse_info",
    "random_split",
    "read_depth",
    "read_depth_png",
    "read_info",
    "read_masks",
    "read_sample",
    "read_split",
    "safe_yaml",
    "sample_id_problem",
    "split_report",
    "split_seed",
    "validate_dataset",
    "write_info",
    "write_sample",
    "write_splits",
]
