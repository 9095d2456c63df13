"""All-or-nothing writes of many samples: build them in a temporary dataset, then move them in.

An import writes every sample into `.NAME.import-XXXXXXXX/` beside the target dataset. Only
when every sample is written are they moved into the target (the whole folder is renamed when the
target does not exist yet), so a failing or killed import leaves the target as it was. A staging
folder that a killed import left behind is removed by the next import into the same target.
"""

from __future__ import annotations

import glob
import os
import shutil
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from gtd.dataset import IMAGE_EXTENSIONS, DatasetInfo, create_dataset, list_ids, read_info
from gtd.io import HAVE_LOCKS, lock_fd

_LOCK = ".lock"
_SAMPLE_FILES = (("depth", ".png"), ("labels", ".json"), ("masks", ".png"))


def _prefix(root: Path) -> str:
    return f".{root.name}.import-"


def remove_stale_staging(root: str | os.PathLike[str]) -> list[Path]:
    """Delete staging folders of `root` that killed imports left (unlocked ones); returns them."""
    root = Path(root)
    removed: list[Path] = []
    if not root.parent.is_dir():
        return removed
    for p in root.parent.glob(f"{_prefix(root)}*"):
        if not p.is_dir():
            continue
        lock = p / _LOCK
        try:
            if not HAVE_LOCKS and time.time() - p.stat().st_mtime < 3600:
                continue
            fd = os.open(lock, os.O_RDONLY)
            try:
                if not lock_fd(fd, blocking=False):
                    continue  # an import is running
            finally:
                os.close(fd)
        except FileNotFoundError:
            # made before its lock file, or being renamed into place; only age tells
            if time.time() - p.stat().st_mtime < 60:
                continue
        except OSError:
            continue
        shutil.rmtree(p, ignore_errors=True)
        removed.append(p)
    return removed


@contextmanager
def staged_dataset(root: str | os.PathLike[str], *, info: DatasetInfo) -> Iterator[Path]:
    """Yield an empty temporary dataset; on success its samples move into `root`.

    `root` keeps its own `dataset.yaml` when it has one (checked first); else `info` is written.
    Samples of `root` with the same ID are replaced whole (files the new sample lacks are removed).
    On an exception nothing in `root` changes and the temporary folder is removed.

    Raises:
        DatasetError: `root` has an invalid `dataset.yaml`.
    """
    root = Path(root)
    existing = read_info(root) if (root / "dataset.yaml").exists() else None
    root.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_staging(root)
    stage = Path(tempfile.mkdtemp(dir=root.parent, prefix=_prefix(root)))
    lock = os.open(stage / _LOCK, os.O_CREAT | os.O_RDWR, 0o644)
    try:
        lock_fd(lock, blocking=True)
        os.chmod(stage, 0o755)  # mkdtemp makes owner-only folders; datasets are meant to be shared
        create_dataset(stage, existing or info)
        yield stage
        _commit(stage, root)
    finally:
        os.close(lock)
        shutil.rmtree(stage, ignore_errors=True)


def _commit(stage: Path, root: Path) -> None:
    if not root.exists():
        (stage / _LOCK).unlink()
        os.rename(stage, root)  # atomic: the dataset appears whole
        return
    if not (root / "dataset.yaml").exists():
        create_dataset(root, read_info(stage))
    else:
        create_dataset(root)
    for sample_id in list_ids(stage):
        _move_sample(stage, root, sample_id)
    for split in sorted((stage / "splits").glob("*.txt")):
        os.replace(split, root / "splits" / split.name)


def _move_sample(stage: Path, root: Path, sample_id: str) -> None:
    """Replace `root`'s sample `sample_id` by the staged one; the image goes last."""
    old_images = [
        p
        for p in (root / "images").glob(f"{glob.escape(sample_id)}.*")
        if p.stem == sample_id and p.suffix.lower() in IMAGE_EXTENSIONS
    ]
    for p in old_images:  # unlist the old sample while its files are swapped
        p.unlink()
    for sub, ext in _SAMPLE_FILES:
        new, old = stage / sub / f"{sample_id}{ext}", root / sub / f"{sample_id}{ext}"
        if new.is_file():
            os.replace(new, old)
        else:
            old.unlink(missing_ok=True)
    image = next(
        p
        for p in (stage / "images").glob(f"{glob.escape(sample_id)}.*")
        if p.stem == sample_id and p.suffix.lower() in IMAGE_EXTENSIONS
    )
    os.replace(image, root / "images" / image.name)


__all__ = ["remove_stale_staging", "staged_dataset"]
