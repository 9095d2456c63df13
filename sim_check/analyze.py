"""`gtd-analyze`: one image to Ω = {ROI, grasp type, grasp point}, with timings per stage.

    gtd-analyze IMAGE [--checkpoint CKPT] [--depth DEPTH.png] [--saliency exact|fast] [--rois K] --out DIR

writes DIR/analysis.json (Ω per ROI, the salient regions, the resolved options and the time of
every stage), DIR/saliency.npy (float32 (H, W) VOCUS2 map at the input's size) and
DIR/analysis.png (the paper's Figure 5: input with ROIs and points, saliency, six grasp-type maps).
Without a checkpoint it runs saliency and ROI only. A thin layer over `sim_check.saliency` and
`sim_check.analysis`; the network comes from `models.load_checkpoint`.
"""

from __future__ import annotations

import argparse
import io
import json
import math
import pickle
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gtd.errors import GtdError, report_error
from gtd.io import (
    DatasetError,
    atomic_write_bytes,
    atomic_write_text,
    read_image,
    read_raw,
    write_png,
)
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES
from sim_check.analysis import MeanShiftMethod, analyse_roi, overlay_figure
from sim_check.saliency import MODES, PRESETS, Mode, SaliencyConfig, saliency_map, salient_regions


class AnalyzeError(GtdError):
    """Bad input for gtd-analyze; the message names the file and the problem."""


@dataclass
class Network:
    """A loaded grasp-type network and what its checkpoint says about its input and output.

    Attributes:
        model: module mapping (B, C, H, W) normalised float input to logits (B, 6, H, W).
        mean, std: per input channel normalisation (RGB in [0, 1], then depth in metres).
        in_channels: 3 (RGB) or 4 (RGB-D).
        thresholds: per grasp type, what counts as a high probability.
        model_name: the registry name, for the report.
        device: where the model runs ("cpu", "cuda").
    """

    model: Any
    mean: list[float]
    std: list[float]
    in_channels: int = 3
    thresholds: list[float] = field(default_factory=lambda: [0.5] * NUM_CLASSES)
    model_name: str = "?"
    device: str = "cpu"


def _thresholds_from(value: Any, source: str) -> list[float]:
    if value is None:
        return [0.5] * NUM_CLASSES
    if isinstance(value, int | float):
        return [float(value)] * NUM_CLASSES
    if isinstance(value, Mapping):
        return [float(value.get(name, 0.5)) for name in GRASP_TYPES]
    out = [float(v) for v in value]
    if len(out) != NUM_CLASSES:
        raise AnalyzeError(f"{source}: thresholds must hold {NUM_CLASSES} values, got {len(out)}")
    return out


def network_from_checkpoint(path: str | Path, *, device: str = "cpu") -> Network:
    """Load a checkpoint with `models.load_checkpoint` and check what Ω needs from it.

    Raises:
        AnalyzeError: unreadable checkpoint, or classes/normalisation that do not fit.
    """
    path = Path(path)
    if not path.is_file():
        raise AnalyzeError(f"{path}: checkpoint not found")
    from models import load_checkpoint  # torch is imported only when a network is used

    try:
        model, ckpt = load_checkpoint(path)
    except (OSError, RuntimeError, KeyError, pickle.UnpicklingError, EOFError) as e:
        # models.CheckpointError (a ValueError) already names the file; these are the rest
        raise AnalyzeError(f"{path}: cannot load the checkpoint ({e})") from None
    names = list(ckpt.get("class_names", GRASP_TYPES))
    if names != list(GRASP_TYPES):
        raise AnalyzeError(
            f"{path}: checkpoint classes {names} differ from the grasp types {list(GRASP_TYPES)}"
        )
    in_channels = int(ckpt.get("in_channels", 3))
    norm = ckpt.get("normalization") or {}
    if "mean" not in norm or "std" not in norm:
        raise AnalyzeError(f"{path}: checkpoint has no normalization mean/std")
    mean, std = [float(v) for v in norm["mean"]], [float(v) for v in norm["std"]]
    if len(mean) != in_channels or len(std) != in_channels:
        raise AnalyzeError(
            f"{path}: normalization has {len(mean)} channels, the model takes {in_channels}"
        )
    model = model.to(device).eval()
    return Network(
        model=model,
        mean=mean,
        std=std,
        in_channels=in_channels,
        thresholds=_thresholds_from(ckpt.get("thresholds"), str(path)),
        model_name=str(ckpt.get("model_name", "?")),
        device=device,
    )


def network_probs(
    network: Network, image: np.ndarray, *, depth: np.ndarray | None = None
) -> np.ndarray:
    """Grasp-type probabilities of one image at its own size (`models.predict_probs`).

    Args:
        network: the loaded network.
        image: (H, W, 3) uint8 RGB.
        depth: (H, W) float32 metres (0 = unknown), needed by 4-channel models.

    Returns:
        (6, H, W) float32 probabilities, sigmoid of the logits.

    Raises:
        AnalyzeError: depth missing for an RGB-D model, or an output of the wrong shape.
    """
    from models import predict_probs

    if network.in_channels == 4 and depth is None:
        raise AnalyzeError("the checkpoint's model takes RGB-D input: pass --depth DEPTH.png")
    probs = predict_probs(
        network.model,
        image,
        normalization={"mean": network.mean, "std": network.std},
        depth=depth if network.in_channels == 4 else None,
    )
    if probs.shape != (NUM_CLASSES, *image.shape[:2]):
        raise AnalyzeError(
            f"the network returned shape {probs.shape}, expected ({NUM_CLASSES}, {image.shape[0]}, {image.shape[1]})"
        )
    return probs


def read_depth(path: str | Path, *, scale: float, shape: tuple[int, int]) -> np.ndarray:
    """Read a uint16 depth PNG (`scale` metres per unit, 0 = unknown) as (H, W) float32 metres.

    Raises:
        DatasetError: unreadable file, not single-channel 16-bit, or a size other than `shape`.
    """
    raw = read_raw(path)
    if raw.ndim != 2 or raw.dtype != np.uint16:
        raise DatasetError(
            path, f"depth must be a single-channel 16-bit PNG, got {raw.dtype} {raw.shape}"
        )
    if raw.shape != shape:
        raise DatasetError(
            path, f"depth is {raw.shape[1]}x{raw.shape[0]}, the image is {shape[1]}x{shape[0]}"
        )
    return raw.astype(np.float32) * np.float32(scale)


def analyze_image(
    image: np.ndarray,
    *,
    network: Network | None = None,
    depth: np.ndarray | None = None,
    config: SaliencyConfig = PRESETS["default"],
    mode: Mode = "exact",
    rois: int = 1,
    method: MeanShiftMethod = "weighted",
    bandwidth: float | None = None,
) -> tuple[dict[str, Any], np.ndarray, np.ndarray]:
    """Saliency, ROIs and (with a network) Ω for one image; what `gtd-analyze` writes.

    Args:
        image: (H, W, 3) uint8 RGB.
        network: the grasp-type network, or None for saliency and ROIs only.
        depth: (H, W) float32 metres for RGB-D networks.
        config, mode: VOCUS2 options.
        rois: number of ROIs (inhibition of return).
        method, bandwidth: Mean Shift options.

    Returns:
        (report as JSON-safe dict with "timings_s", saliency (H, W) float32, figure RGB uint8).
    """
    timings: dict[str, float] = {}

    def timed(stage: str, t0: float) -> float:
        t1 = time.perf_counter()
        timings[stage] = t1 - t0
        return t1

    t = time.perf_counter()
    sal = saliency_map(image, config=config, mode=mode)
    t = timed("saliency", t)
    regions = salient_regions(sal, count=rois)
    t = timed("roi", t)
    report: dict[str, Any] = {
        "image_size": [int(image.shape[1]), int(image.shape[0])],
        "saliency": {"mode": mode, "config": config.to_dict()},
        "regions": [
            {"roi": list(r.roi), "peak": list(r.peak), "peak_value": r.peak_value, "area": r.area}
            for r in regions
        ],
        "omega": [],
    }
    probs = None
    omegas = []
    if network is not None:
        probs = network_probs(network, image, depth=depth)
        t = timed("network", t)
        omegas = [
            analyse_roi(
                probs,
                r.roi,
                thresholds=network.thresholds,
                bandwidth=bandwidth,
                method=method,
                all_types=True,
            )
            for r in regions
        ]
        t = timed("analysis", t)
        report["omega"] = [o.to_dict() for o in omegas]
        report["network"] = {
            "model_name": network.model_name,
            "in_channels": network.in_channels,
            "device": network.device,
            "thresholds": network.thresholds,
        }
        report["mean_shift"] = {"method": method, "bandwidth": bandwidth}
    figure = overlay_figure(image, sal, rois=[r.roi for r in regions], probs=probs, omegas=omegas)
    timed("figure", t)
    report["timings_s"] = timings
    return report, sal, figure


def build_parser() -> argparse.ArgumentParser:
    """The command line of gtd-analyze."""
    p = argparse.ArgumentParser(
        prog="gtd-analyze",
        description="VOCUS2 saliency -> ROI -> (with a checkpoint) grasp type s* and point p for one image.",
    )
    p.add_argument("image", help="RGB image (PNG/JPEG; grey and RGBA are converted)")
    p.add_argument(
        "--checkpoint", help="grasp-type network checkpoint; without it: saliency and ROI only"
    )
    p.add_argument("--depth", help="uint16 depth PNG for RGB-D checkpoints (0 = unknown)")
    p.add_argument(
        "--depth-scale", type=float, default=0.001, help="metres per depth unit (default 0.001)"
    )
    p.add_argument("--saliency", choices=MODES, default="exact", help="VOCUS2 mode (default exact)")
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
        "--rois", type=int, default=1, help="number of ROIs by inhibition of return (default 1)"
    )
    p.add_argument(
        "--mean-shift",
        choices=("weighted", "sklearn"),
        default="weighted",
        help="Mean Shift implementation",
    )
    p.add_argument(
        "--bandwidth", type=float, help="Mean Shift radius in pixels (default: estimated)"
    )
    p.add_argument("--device", default="cpu", help="torch device for the network (default cpu)")
    p.add_argument("--threads", type=int, help="torch CPU threads (default: torch's choice)")
    p.add_argument("--out", required=True, help="output folder")
    return p


def _saliency_config(args: argparse.Namespace) -> SaliencyConfig:
    if args.saliency_config is None:
        return PRESETS[args.preset]
    import yaml

    path = Path(args.saliency_config)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except FileNotFoundError:
        raise AnalyzeError(f"{path}: saliency config not found") from None
    except yaml.YAMLError as e:
        raise AnalyzeError(f"{path}: invalid YAML ({e})") from None
    if not isinstance(data, dict):
        raise AnalyzeError(f"{path}: a saliency config must be a YAML mapping")
    data.setdefault("preset", args.preset)
    return SaliencyConfig.from_dict(data, source=str(path))


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Do what the parsed command line asks; returns the report written to analysis.json."""
    t_start = time.perf_counter()
    if args.rois < 1:
        raise AnalyzeError(f"--rois must be >= 1, got {args.rois}")
    if not (args.depth_scale > 0 and math.isfinite(args.depth_scale)):
        raise AnalyzeError(f"--depth-scale must be a positive number, got {args.depth_scale}")
    config = _saliency_config(args)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise AnalyzeError(f"{out}: exists and is not a folder")

    t = time.perf_counter()
    image = read_image(args.image)
    depth = None
    if args.depth is not None:
        depth = read_depth(args.depth, scale=args.depth_scale, shape=image.shape[:2])
    t_read = time.perf_counter() - t

    network = None
    t_load = 0.0
    if args.checkpoint is not None:
        import torch

        if args.threads is not None:
            torch.set_num_threads(args.threads)
        t = time.perf_counter()
        network = network_from_checkpoint(args.checkpoint, device=args.device)
        t_load = time.perf_counter() - t
        if depth is not None and network.in_channels == 3:
            print(
                "note: the checkpoint's model takes RGB only; --depth is not used", file=sys.stderr
            )

    report, sal, figure = analyze_image(
        image,
        network=network,
        depth=depth if network is not None and network.in_channels == 4 else None,
        config=config,
        mode=args.saliency,
        rois=args.rois,
        method=args.mean_shift,
        bandwidth=args.bandwidth,
    )
    timings = {"read": t_read}
    if network is not None:
        timings["load_checkpoint"] = t_load
    timings.update(report.pop("timings_s"))
    per_frame = ("saliency", "roi", "network", "analysis")
    report = {
        "image": str(args.image),
        "depth": None if args.depth is None else str(args.depth),
        "checkpoint": None if args.checkpoint is None else str(args.checkpoint),
        **report,
    }

    t = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    np.save(buf, sal.astype(np.float32, copy=False))
    atomic_write_bytes(out / "saliency.npy", buf.getvalue())
    write_png(out / "analysis.png", figure)
    timings["write"] = time.perf_counter() - t
    report["timings_s"] = timings
    # the Ω pipeline of one frame (the paper's 29.22 s), and the whole command
    report["frame_s"] = sum(timings.get(k, 0.0) for k in per_frame)
    report["total_s"] = time.perf_counter() - t_start
    atomic_write_text(out / "analysis.json", json.dumps(report, indent=1) + "\n")
    return report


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
    lines.append(f"wrote {out}/analysis.json, saliency.npy, analysis.png")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-analyze`; returns the exit status (0 ok, 2 bad input or usage)."""
    args = build_parser().parse_args(argv)
    try:
        report = run(args)
    except (ValueError, OSError) as e:  # GtdError is a ValueError
        return report_error(e)
    print(_summary(report, args.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
