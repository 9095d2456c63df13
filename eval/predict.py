"""`gtd-predict`: grasp-type probabilities and masks for a folder of photos.

    gtd-predict photos/ more/IMG_1.jpg --checkpoint runs/own/best.pt --out predictions/

CHECKPOINT is a gtd-train checkpoint or a gtd-export folder; both run through
`models.load_predictor` at the model's training size, so the files are what gtd-eval scores. Per
image, into `OUT/<stem>/`:

    probs.npy      (6, H, W) float32 probabilities at the photo's size (gtd-eval --predictions reads it)
    masks.png      (H, W) uint8, bit k set where probs[k] > threshold[k] (the dataset's
                   bitpacked-uint8-v1 mask encoding, as `ROOT/masks/ID.png`)
    overlay.png    the photo with the masks' colours blended over it
    result.json    source, size, model, thresholds, the types present with their pixel shares

Each file is written atomically. An unreadable image is named on stderr and skipped; the others
are still written and the exit status is then 2. Images whose four files all exist are skipped
with `--skip-existing`, so an interrupted run resumes.
"""

from __future__ import annotations

import argparse
import io
import json
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from gtd.command import (
    add_device_option,
    add_max_pixels_option,
    add_progress_option,
    apply_limits,
    command,
    resolve_device,
)
from gtd.dataset import IMAGE_EXTENSIONS
from gtd.errors import GtdError, report_error
from gtd.io import atomic_open, atomic_write_text, read_image, write_png
from gtd.masks import overlay_masks, pack_masks
from gtd.taxonomy import GRASP_TYPES
from models import Predictor, load_predictor

OUTPUT_FILES = ("probs.npy", "masks.png", "overlay.png", "result.json")


class PredictError(GtdError):
    """Bad input to gtd-predict (exit 2), naming the file."""


def find_images(inputs: Sequence[str | Path]) -> list[Path]:
    """The image files named by `inputs`: files as given, folders' images (not recursive) sorted.

    Raises:
        PredictError: an input that does not exist, a folder with no images, or two images
            with the same stem (their outputs would share `OUT/<stem>/`).
    """
    found: list[Path] = []
    for item in map(Path, inputs):
        if item.is_dir():
            images = sorted(
                p
                for p in item.iterdir()
                if p.is_file()
                and p.suffix.lower() in IMAGE_EXTENSIONS
                and not p.name.startswith(".")
            )
            if not images:
                hint = ""
                if (item / "images").is_dir():  # a dataset root: where its images lie
                    hint = f"; {item / 'images'} holds the dataset's images: pass that folder"
                raise PredictError(
                    item, f"no images ({', '.join(IMAGE_EXTENSIONS)}) in this folder{hint}"
                )
            found += images
        elif item.exists():
            found.append(item)
        else:
            raise PredictError(item, "not found")
    seen: dict[str, Path] = {}
    for path in found:
        if path.stem in seen and seen[path.stem] != path:
            raise PredictError(
                path, f"has the same name as {seen[path.stem]}; outputs go to OUT/{path.stem}/"
            )
        seen[path.stem] = path
    return list(dict.fromkeys(found))


def predict_image(predictor: Predictor, image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(probs (6, H, W) float32, masks (6, H, W) bool) of one RGB image at its own size."""
    probs = predictor.probs(image)
    masks = probs > predictor.thresholds[:, None, None]
    return probs, masks


def summary(
    source: Path, probs: np.ndarray, masks: np.ndarray, predictor: Predictor
) -> dict[str, Any]:
    """result.json: the types present (any pixel above its threshold), per type the share of
    pixels and the highest probability."""
    share = masks.reshape(len(GRASP_TYPES), -1).mean(axis=1)
    peak = probs.reshape(len(GRASP_TYPES), -1).max(axis=1)
    return {
        "source": str(source),
        "size": [int(probs.shape[1]), int(probs.shape[2])],
        "model": predictor.describe(),
        "types_present": [t for t, s in zip(GRASP_TYPES, share, strict=True) if s > 0],
        "per_type": {
            t: {"pixel_share": float(s), "max_prob": float(p), "threshold": float(th)}
            for t, s, p, th in zip(GRASP_TYPES, share, peak, predictor.thresholds, strict=True)
        },
    }


def write_outputs(
    folder: Path, image: np.ndarray, probs: np.ndarray, masks: np.ndarray, doc: dict[str, Any]
) -> None:
    """Write the four files of one image into `folder`, each atomically (result.json last)."""
    folder.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    np.save(buf, probs.astype(np.float32))
    with atomic_open(folder / "probs.npy") as f:
        f.write(buf.getvalue())
    write_png(folder / "masks.png", pack_masks(masks))
    write_png(folder / "overlay.png", overlay_masks(image, masks))
    atomic_write_text(folder / "result.json", json.dumps(doc, indent=2) + "\n")


def outputs_exist(folder: Path) -> bool:
    """Whether an image's output folder holds all its files (what `--skip-existing` skips)."""
    return all((folder / name).is_file() for name in OUTPUT_FILES)


def predict_files(
    predictor: Predictor,
    images: Sequence[Path],
    out: Path,
    *,
    skip_existing: bool = False,
    show_progress: bool = True,
) -> Iterator[tuple[Path, GtdError | None]]:
    """Predict every image into `out/<stem>/`; yields (image, None) when written or skipped
    (`outputs_exist`), or (image, error) when it could not be read (and goes on with the next)."""
    shown = None if show_progress else True  # None: on a terminal only
    for path in tqdm(images, desc="gtd-predict", disable=shown, dynamic_ncols=True):
        folder = out / path.stem
        if skip_existing and outputs_exist(folder):
            yield path, None
            continue
        try:
            image = read_image(path)
        except GtdError as exc:
            yield path, exc
            continue
        probs, masks = predict_image(predictor, image)
        write_outputs(folder, image, probs, masks, summary(path, probs, masks, predictor))
        yield path, None


def build_parser() -> argparse.ArgumentParser:
    """The `gtd-predict` argument parser."""
    p = argparse.ArgumentParser(
        prog="gtd-predict",
        description="Write grasp-type probabilities, bit-packed masks, an overlay and a summary "
        "for each photo.",
        epilog="Exit status: 0 done, 2 bad input (an unreadable image: the others are written).",
    )
    p.add_argument("inputs", nargs="+", help="image files or folders of images")
    p.add_argument(
        "--checkpoint", required=True, help="a gtd-train checkpoint or a gtd-export folder"
    )
    p.add_argument("--out", required=True, type=Path, help="output folder (OUT/<stem>/...)")
    add_device_option(p)
    add_max_pixels_option(p)
    p.add_argument(
        "--skip-existing", action="store_true", help="skip images whose outputs all exist"
    )
    add_progress_option(p)
    return p


@command
def main(argv: Sequence[str] | None = None) -> int:
    """Run `gtd-predict`; returns the exit status (0 done, 2 bad input or an unreadable image)."""
    args = build_parser().parse_args(argv)
    apply_limits(args)
    images = find_images(args.inputs)
    predictor = load_predictor(args.checkpoint, device=str(resolve_device(args.device)))
    if predictor.in_channels != 3:
        raise PredictError(
            args.checkpoint,
            "this model takes RGB-D input; gtd-predict reads photos only "
            "(score it on a dataset with depth with gtd-eval)",
        )
    skipped = sum(args.skip_existing and outputs_exist(args.out / p.stem) for p in images)
    failed = 0
    for _, error in predict_files(
        predictor,
        images,
        args.out,
        skip_existing=args.skip_existing,
        show_progress=not args.no_progress,
    ):
        if error is not None:
            failed += 1
            report_error(error)  # named; the other images are still predicted
    done = len(images) - failed - skipped
    note = f", {skipped} skipped (their outputs are there)" if skipped else ""
    print(f"{args.out}: {done} of {len(images)} image(s) predicted{note}")
    return 2 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
