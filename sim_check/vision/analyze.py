"""`gtd-analyze`: images to Ω = {ROI, grasp type, grasp point}, with timings per stage.

    gtd-analyze IMAGE|FOLDER... [--checkpoint MODEL] [--depth DEPTH.png|DIR] [--saliency exact|fast]
                [--roi-mask none|support] [--rois K | --roi X,Y,W,H ...]
                [--size trained|native|WxH] [--no-figure] --out DIR

For each image, writes analysis.json (Ω per ROI, the salient regions, the resolved options and
the time of every stage), saliency.npy (float32 (H, W) VOCUS2 map at the input's size, zero off
what stands on the table with --roi-mask support; not with --roi) and analysis.png (the paper's
Figure 5: input with ROIs and points, saliency, six grasp-type maps): into DIR for one image
file, into DIR/STEM/ for several or a folder (plus DIR/summary.json), with a progress bar.
Without a model it runs saliency and ROI only. A thin layer over
`sim_check.vision.analysis.analyze_image`; the model comes from `models.load_predictor` and
runs at its training input size unless --size says otherwise. Light start-up: torch (and
scipy.spatial) load only when a model (or Mean Shift) needs them.
"""

from __future__ import annotations

import argparse
import io
import json
import math
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from gtd.command import (
    add_device_option,
    add_max_pixels_option,
    add_network_size_option,
    add_progress_option,
    apply_limits,
    command,
    positive_int,
    resolve_device,
)
from gtd.config import read_yaml
from gtd.errors import GtdError
from gtd.io import (
    DEPTH_SCALE,
    atomic_write_bytes,
    atomic_write_text,
    read_depth_png,
    read_image,
    write_png,
)
from sim_check.vision.analysis import (
    DEFAULT_MODE,
    ImageAnalysis,
    Roi,
    analyze_image,
    overlay_figure,
)
from sim_check.vision.saliency import MODES, PRESETS, SaliencyConfig
from sim_check.vision.support import ROI_MASKS, roi_saliency

if TYPE_CHECKING:
    from models.predictor import Predictor


class AnalyzeError(GtdError):
    """Bad input for gtd-analyze; the message names the file and the problem."""


IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp")


def image_report(result: ImageAnalysis, predictor: Predictor | None) -> dict[str, Any]:
    """The JSON-safe part of analysis.json that describes one analysis."""
    report: dict[str, Any] = {
        "roi_source": result.roi_source,
        "regions": [
            {"roi": list(r.roi), "peak": list(r.peak), "peak_value": r.peak_value, "area": r.area}
            for r in result.regions
        ]
        or [{"roi": list(roi)} for roi in result.rois],
        "omega": [o.to_dict() for o in result.omegas],
    }
    if predictor is not None:
        report["network"] = predictor.describe()
    return report


def build_parser() -> argparse.ArgumentParser:
    """The command line of gtd-analyze."""
    p = argparse.ArgumentParser(
        prog="gtd-analyze",
        description="VOCUS2 saliency (or given boxes) -> ROI -> (with a model) grasp type s* and "
        "point p, for one image or many.",
    )
    p.add_argument(
        "images",
        nargs="+",
        metavar="IMAGE",
        help="RGB images (PNG/JPEG; grey and RGBA are converted) or folders of them",
    )
    p.add_argument(
        "--checkpoint",
        metavar="MODEL",
        help="gtd-train checkpoint (.pt) or gtd-export folder (model.onnx + model.json); "
        "without it: saliency and ROI only",
    )
    p.add_argument(
        "--depth",
        help="uint16 depth PNG for RGB-D models and --roi-mask support (0 = unknown); with many "
        "images a folder of STEM.png depth files",
    )
    p.add_argument(
        "--depth-scale",
        type=float,
        default=DEPTH_SCALE,
        help=f"metres per depth unit (default {DEPTH_SCALE})",
    )
    p.add_argument(
        "--saliency",
        choices=MODES,
        default=DEFAULT_MODE,
        help=f"VOCUS2 mode (default {DEFAULT_MODE})",
    )
    p.add_argument(
        "--preset",
        choices=sorted(PRESETS),
        default="default",
        help="VOCUS2 parameters (coffee: cluttered tables)",
    )
    p.add_argument(
        "--saliency-config", help="YAML file of SaliencyConfig fields (may name a preset)"
    )
    p.add_argument(
        "--roi-mask",
        choices=ROI_MASKS,
        default="none",
        help="support: look for the salient ROI only on what the --depth image shows standing "
        "on the largest plane (the table), as gtd-sim-check does; none: the whole image "
        "(default); given --roi boxes are used as they are",
    )
    p.add_argument(
        "--rois", type=int, default=1, help="number of ROIs by inhibition of return (default 1)"
    )
    p.add_argument(
        "--roi",
        type=_roi_arg,
        action="append",
        metavar="X,Y,W,H",
        help="the object's box (pixels) from the user or a detector, in place of saliency; "
        "repeat for several objects; applies to every image",
    )
    add_network_size_option(p)
    add_max_pixels_option(p)
    p.add_argument(
        "--mean-shift",
        choices=("weighted", "sklearn"),
        default="weighted",
        help="Mean Shift implementation",
    )
    p.add_argument(
        "--bandwidth", type=float, help="Mean Shift radius in pixels (default: estimated)"
    )
    p.add_argument(
        "--no-figure",
        action="store_true",
        help="skip analysis.png (and the other types' candidate points it shows)",
    )
    add_device_option(p)
    p.add_argument(
        "--threads", type=positive_int, help="CPU threads of the network (default: its runtime's)"
    )
    add_progress_option(p)
    p.add_argument(
        "--out",
        required=True,
        help="output folder (one image: its files; several or a folder: OUT/STEM/)",
    )
    return p


def parse_roi(text: str) -> Roi:
    """'x,y,w,h' (pixels) -> (x, y, w, h).

    Raises:
        ValueError: not four integers, negative x or y, or w, h < 1.
    """
    try:
        x, y, w, h = (int(v) for v in text.split(","))
    except ValueError:
        raise ValueError(
            f"--roi must be X,Y,W,H in pixels, e.g. 120,80,200,150; got {text!r}"
        ) from None
    if x < 0 or y < 0 or w < 1 or h < 1:
        raise ValueError(f"--roi {text}: x, y must be >= 0 and w, h >= 1")
    return x, y, w, h


def _roi_arg(text: str) -> Roi:
    try:
        return parse_roi(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def list_images(paths: Sequence[str]) -> tuple[list[Path], bool]:
    """The image files named or inside the folders named (sorted per folder, not recursive).

    Returns:
        (files, batch): batch is False for exactly one file given as a file.

    Raises:
        AnalyzeError: a path that does not exist, a folder without images (a dataset root is
            pointed to its images/), or two images with the same stem (their outputs would
            share OUT/STEM).
    """
    files: list[Path] = []
    for text in paths:
        path = Path(text)
        if path.is_dir():
            found = sorted(
                f for f in path.iterdir() if f.is_file() and f.suffix.lower() in IMAGE_SUFFIXES
            )
            if not found and (path / "images").is_dir():
                # A dataset root (or any folder holding images/): point to where its images lie.
                raise AnalyzeError(
                    f"{path}: no images here, but {path / 'images'} holds the dataset's images:"
                    f" pass {path / 'images'}"
                )
            if not found:
                raise AnalyzeError(
                    f"{path}: no images ({', '.join(IMAGE_SUFFIXES)}) in this folder"
                )
            files += found
        elif path.exists():
            files.append(path)
        else:
            raise AnalyzeError(f"{path}: file not found")
    stems: dict[str, Path] = {}
    for f in files:
        if f.stem in stems and stems[f.stem] != f:
            raise AnalyzeError(
                f"{f}: same name as {stems[f.stem]}; their outputs would share one folder"
            )
        stems[f.stem] = f
    batch = len(paths) > 1 or Path(paths[0]).is_dir()
    return list(dict.fromkeys(files)), batch


def _saliency_config(args: argparse.Namespace) -> SaliencyConfig:
    if args.saliency_config is None:
        return PRESETS[args.preset]
    path = Path(args.saliency_config)
    data = read_yaml(path)
    data.setdefault("preset", args.preset)
    return SaliencyConfig.from_dict(data, source=str(path))


def _load_model(args: argparse.Namespace) -> tuple[Predictor | None, float]:
    if args.checkpoint is None:
        return None, 0.0
    from models.predictor import load_predictor

    t = time.perf_counter()
    path = Path(args.checkpoint)
    if args.threads is not None and not (path.is_dir() or path.suffix in (".json", ".onnx")):
        import torch  # a PyTorch checkpoint: its threads are torch's

        torch.set_num_threads(args.threads)
    predictor = load_predictor(path, device=str(resolve_device(args.device)), threads=args.threads)
    return predictor, time.perf_counter() - t


def _depth_for(args: argparse.Namespace, image_path: Path, batch: bool) -> Path | None:
    if args.depth is None:
        return None
    depth = Path(args.depth)
    if depth.is_dir():
        return depth / f"{image_path.stem}.png"
    if batch:
        raise AnalyzeError(f"{depth}: with several images --depth must be a folder of STEM.png")
    return depth


def analyze_file(
    args: argparse.Namespace,
    image_path: Path,
    out: Path,
    *,
    predictor: Predictor | None,
    config: SaliencyConfig,
    depth_path: Path | None,
) -> dict[str, Any]:
    """Analyse one image file and write its outputs into `out`; returns its analysis.json."""
    t_start = time.perf_counter()
    t = t_start
    image = read_image(image_path)
    depth = None
    if depth_path is not None:
        depth = read_depth_png(depth_path, depth_scale=args.depth_scale, shape=image.shape[:2])
    timings = {"read": time.perf_counter() - t}
    if predictor is not None and predictor.in_channels == 4 and depth is None:
        raise AnalyzeError(
            f"{image_path}: the model takes RGB-D input: pass --depth DEPTH.png (uint16)"
        )
    saliency = None
    if args.roi_mask == "support" and args.roi is None and depth is not None:
        t = time.perf_counter()
        saliency = roi_saliency(image, depth, roi_mask="support", config=config, mode=args.saliency)
        timings["saliency"] = time.perf_counter() - t
    result = analyze_image(
        image,
        predictor=predictor,
        depth=depth if predictor is not None and predictor.in_channels == 4 else None,
        rois=args.roi,
        count=args.rois,
        config=config,
        mode=args.saliency,
        saliency=saliency,
        method=args.mean_shift,
        bandwidth=args.bandwidth,
        all_types=not args.no_figure,
        size=args.size,
    )
    timings.update(result.timings)
    report: dict[str, Any] = {
        "image": str(image_path),
        "depth": None if depth_path is None else str(depth_path),
        "checkpoint": None if args.checkpoint is None else str(args.checkpoint),
        "image_size": [int(image.shape[1]), int(image.shape[0])],
        "saliency": None
        if result.saliency is None
        else {"mode": args.saliency, "config": config.to_dict(), "roi_mask": args.roi_mask},
        **image_report(result, predictor),
    }
    if predictor is not None:
        report["network"]["size"] = list(predictor.run_size(image.shape[:2], args.size))
        report["mean_shift"] = {"method": args.mean_shift, "bandwidth": args.bandwidth}
    figure = None
    if not args.no_figure:
        t = time.perf_counter()
        figure = overlay_figure(
            image, result.saliency, rois=result.rois, probs=result.probs, omegas=result.omegas
        )
        timings["figure"] = time.perf_counter() - t
    t = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    if result.saliency is not None:
        buf = io.BytesIO()
        np.save(buf, result.saliency.astype(np.float32, copy=False))
        atomic_write_bytes(out / "saliency.npy", buf.getvalue())
    if figure is not None:
        write_png(out / "analysis.png", figure)
    timings["write"] = time.perf_counter() - t
    report["timings_s"] = timings
    # the Ω pipeline of one frame (the paper's 29.22 s), and the whole of this image
    report["frame_s"] = result.frame_s
    report["total_s"] = time.perf_counter() - t_start
    atomic_write_text(out / "analysis.json", json.dumps(report, indent=1) + "\n")
    return report


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Do what the parsed command line asks.

    Returns:
        {"reports": analysis.json of each image done, "failed": [(image, message)], "batch",
        "load_s", "total_s"}; one image given as a file is analysed into OUT itself.

    Raises:
        AnalyzeError, DatasetError, models.PredictorError, ConfigError: bad options or model
            (before any image), or the one image's problem when not a batch.
    """
    t_start = time.perf_counter()
    if args.rois < 1:
        raise AnalyzeError(f"--rois must be >= 1, got {args.rois}")
    if args.bandwidth is not None and not (args.bandwidth > 0 and math.isfinite(args.bandwidth)):
        raise AnalyzeError(f"--bandwidth must be a positive number of pixels, got {args.bandwidth}")
    if not (args.depth_scale > 0 and math.isfinite(args.depth_scale)):
        raise AnalyzeError(f"--depth-scale must be a positive number, got {args.depth_scale}")
    if args.roi_mask == "support" and args.depth is None:
        raise AnalyzeError("--roi-mask support needs --depth (the plane is fitted to depth)")
    config = _saliency_config(args)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise AnalyzeError(f"{out}: exists and is not a folder")
    files, batch = list_images(args.images)
    predictor, load_s = _load_model(args)
    if predictor is not None and args.depth is not None and predictor.in_channels == 3:
        print("note: the model takes RGB only; --depth is not used", file=sys.stderr)
    reports: list[dict[str, Any]] = []
    failed: list[tuple[str, str]] = []
    bar = None
    if batch:
        from tqdm import tqdm

        shown = True if args.no_progress else None  # None: on a terminal only
        bar = tqdm(total=len(files), desc="gtd-analyze", unit="image", disable=shown)
    for path in files:
        depth_path = _depth_for(args, path, batch)
        try:
            report = analyze_file(
                args,
                path,
                out / path.stem if batch else out,
                predictor=predictor,
                config=config,
                depth_path=depth_path,
            )
        except (GtdError, OSError) as e:  # the frame's bad input; anything else is a bug
            if not batch:
                raise
            failed.append((str(path), str(e)))
            (bar.write if bar is not None else print)(f"error: {e}", file=sys.stderr)
        else:
            if not batch and predictor is not None:
                report["timings_s"] = {"load_checkpoint": load_s, **report["timings_s"]}
                report["total_s"] += load_s
                atomic_write_text(out / "analysis.json", json.dumps(report, indent=1) + "\n")
            reports.append(report)
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    summary = {
        "reports": reports,
        "failed": failed,
        "batch": batch,
        "load_s": load_s,
        "total_s": time.perf_counter() - t_start,
    }
    if batch:
        frames = [r["frame_s"] for r in reports]
        doc = {
            "images": len(files),
            "analysed": len(reports),
            "failed": [{"image": i, "error": m} for i, m in failed],
            "checkpoint": None if args.checkpoint is None else str(args.checkpoint),
            "load_s": load_s,
            "frame_s_median": float(np.median(frames)) if frames else None,
            "total_s": summary["total_s"],
            "results": [
                {
                    "image": r["image"],
                    "out": str(out / Path(r["image"]).stem),
                    "omega": [
                        {"roi": o["roi"], "grasp_type": o["grasp_type"], "point": o["point"]}
                        for o in r["omega"]
                    ],
                    "frame_s": r["frame_s"],
                }
                for r in reports
            ],
        }
        out.mkdir(parents=True, exist_ok=True)
        atomic_write_text(out / "summary.json", json.dumps(doc, indent=1) + "\n")
    return summary


def _summary(report: dict[str, Any], out: str) -> str:
    lines = []
    for i, r in enumerate(report["regions"]):
        line = f"ROI {i + 1}: {tuple(r['roi'])} (x, y, w, h)"
        if report["omega"]:
            o = report["omega"][i]
            line += f"  s* = {o['grasp_type']} ({o['scores'][o['grasp_type']]:.3f})  p = {tuple(o['point'])}"
        lines.append(line)
    stages = ", ".join(f"{k} {1000 * v:.0f} ms" for k, v in report["timings_s"].items())
    lines.append(
        f"{stages}; frame {1000 * report['frame_s']:.0f} ms, total {1000 * report['total_s']:.0f} ms"
    )
    lines.append(f"wrote {out}/analysis.json")
    return "\n".join(lines)


def _batch_summary(result: dict[str, Any], out: str) -> str:
    frames = [r["frame_s"] for r in result["reports"]]
    lines = [
        f"{Path(r['image']).name}: "
        + (
            ", ".join(f"{o['grasp_type']} at {tuple(o['point'])}" for o in r["omega"])
            or "ROI " + ", ".join(str(tuple(g["roi"])) for g in r["regions"])
        )
        for r in result["reports"]
    ]
    if frames:
        lines.append(
            f"{len(frames)} images, median frame {1000 * float(np.median(frames)):.0f} ms "
            f"(saliency + roi + network + analysis), {result['total_s']:.1f} s in all"
        )
    if result["failed"]:
        lines.append(f"{len(result['failed'])} images failed (see the errors above)")
    lines.append(f"wrote {out}/STEM/analysis.json per image and {out}/summary.json")
    return "\n".join(lines)


@command
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-analyze`; returns the exit status (0 ok, 1 some frames of a batch failed, 2 bad input or usage)."""
    args = build_parser().parse_args(argv)
    apply_limits(args)
    result = run(args)
    if result["batch"]:
        print(_batch_summary(result, args.out))
        return 1 if result["failed"] else 0
    print(_summary(result["reports"][0], args.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
