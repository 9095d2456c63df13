"""`gtd-export`: turn a checkpoint into files other systems run, and prove they agree with PyTorch.

Writes into `--out`:
    model.onnx  probabilities (sigmoid inside the graph), dynamic batch, optionally dynamic
                height/width; weights inside the one file (torch.export-based exporter)
    model.ts    the same network + sigmoid as TorchScript (torch.jit.load, C++ libtorch)
    model.json  model card: input layout and normalisation, the training size, class order,
                thresholds, metrics, training config and provenance, the opset, the measured
                parity, and a complete OpenCV + onnxruntime snippet (read, resize, run, threshold)

By default the graph takes the checkpoint's training size, the size `models.load_predictor` runs
the checkpoint at, so the export is the model that was evaluated. `--size` picks another (and
says what that changes); `--dynamic` makes height and width dynamic. The ONNX graph has two
outputs: `probs` (sigmoid inside) and `logits`; a frame of another size is resized to the run
size, and its logits are resized back before the sigmoid, as the PyTorch Predictor does.

After exporting, each file runs on a seeded sample and must match the PyTorch probabilities
within `--tolerance` (max abs diff, default 1e-4); otherwise nothing is written and the exit
status is 1. Files are built in a temporary folder inside `--out` and moved in only when all
checks pass, so `--out` never holds a half-written or unverified model.

    gtd-export runs/quickstart/best.pt --out exported/
    gtd-export runs/quickstart/best.pt --out exported/ --format onnx --size 640x480 --dynamic
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import io
import json
import math
import os
import shutil
import tempfile
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import Tensor, nn

from gtd.command import command
from gtd.errors import CheckFailed, ConfigError
from gtd.io import atomic_write_text, check_pixels
from gtd.sizes import format_size, size_type
from models.checkpoint import load_checkpoint
from models.networks import count_parameters
from models.predictor import input_size_of, resize_of

FORMATS = ("onnx", "torchscript")
FILENAMES = {"onnx": "model.onnx", "torchscript": "model.ts"}
CARD_NAME = "model.json"
DEFAULT_TOLERANCE = 1e-4
# torch.export assumes a symbolic size is never 1; SegNet's bottleneck is H/32, so dynamic sizes
# start at 64 (smaller inputs would also leave DeepLab's output-stride-16 maps at 2x2 or less).
NOISE_SCALE = 1e-6
DYNAMIC_MIN = 64
DYNAMIC_MAX = 8192
INPUT_NAME = "input"
OUTPUT_NAME = "probs"
LOGITS_NAME = "logits"
# torch's exporter writes opset 18 and converts down with onnx's version converter, which fails
# (and falls back to 18) below 13; the written opset is checked after every export anyway
MIN_OPSET = 13
FALLBACK_SIZE = (480, 640)  # a checkpoint that records no training size


class ExportError(CheckFailed, RuntimeError):
    """Export failed, or an exported model disagrees with PyTorch (exit 1: a check failed)."""


class ProbsModel(nn.Module):
    """A segmentation network followed by the per-class sigmoid: (B, C, H, W) -> probs (B, K, H, W)."""

    def __init__(self, model: nn.Module) -> None:
        super().__init__()
        self.model = model

    def forward(self, x: Tensor) -> Tensor:
        """(B, C, H, W) normalised input -> (B, K, H, W) probabilities in [0, 1]."""
        return torch.sigmoid(self.model(x))


class ProbsLogitsModel(nn.Module):
    """(B, C, H, W) -> (probs, logits), both (B, K, H, W): the ONNX graph's two outputs (logits
    are what a consumer resizes to another frame size before the sigmoid)."""

    def __init__(self, model: nn.Module) -> None:
        super().__init__()
        self.model = model

    def forward(self, x: Tensor) -> tuple[Tensor, Tensor]:
        """(B, C, H, W) normalised input -> (probs, logits)."""
        logits = self.model(x)
        return torch.sigmoid(logits), logits


def sample_inputs(
    *, in_channels: int, size: tuple[int, int], dynamic_size: bool, seed: int = 0
) -> list[Tensor]:
    """Seeded N(0, 1) inputs (the range of normalised images) for tracing and parity checks.

    Returns:
        [(2, C, H, W)] at `size` (batch 2: torch.export would fix a batch of 1 as a constant),
        plus (1, C, H', W') at another, odd size (>= DYNAMIC_MIN) when `dynamic_size`.
    """
    g = torch.Generator().manual_seed(seed)
    h, w = size
    inputs = [torch.randn(2, in_channels, h, w, generator=g)]
    if dynamic_size:
        h2, w2 = max(DYNAMIC_MIN + 1, h // 2 + 1), max(DYNAMIC_MIN + 1, (3 * w) // 4 + 1)
        inputs.append(torch.randn(1, in_channels, h2, w2, generator=g))
    return inputs


def export_onnx(
    model: nn.Module,
    path: str | os.PathLike[str],
    *,
    sample: Tensor,
    dynamic_size: bool = False,
    opset: int | None = None,
    metadata: Mapping[str, str] | None = None,
) -> int:
    """Export `sigmoid(model(x))` and `model(x)` to one ONNX file with the weights inside.

    Args:
        model: a `build_model` network in eval mode.
        path: the .onnx file to write.
        sample: (B >= 2, C, H, W) example input; its H and W are fixed unless `dynamic_size`.
        dynamic_size: make height and width dynamic too (batch always is), from `DYNAMIC_MIN`
            to `DYNAMIC_MAX` pixels; the sample must then be at least `DYNAMIC_MIN` in both.
        opset: ONNX opset, default the exporter's.
        metadata: key/value strings stored in the file (onnxruntime: get_modelmeta()).

    Returns:
        The opset of the written file (the default domain's).

    Raises:
        ExportError: the exporter failed, or wrote another opset than `opset`.
    """
    try:
        import onnx
    except ImportError:
        raise ExportError(
            "ONNX export needs onnx and onnxscript: pip install 'gtd-toolkit[export]'"
        ) from None
    wrapped = ProbsLogitsModel(model).eval()
    dims: dict[int, Any] = {0: torch.export.Dim("batch", min=1, max=4096)}
    if dynamic_size:
        dims[2] = torch.export.Dim("height", min=DYNAMIC_MIN, max=DYNAMIC_MAX)
        dims[3] = torch.export.Dim("width", min=DYNAMIC_MIN, max=DYNAMIC_MAX)
    log = io.StringIO()
    try:
        # the exporter prints a converter's traceback to stderr and goes on at its own opset when
        # a conversion fails; keep that out of the terminal and check the written opset instead
        with contextlib.redirect_stderr(log):
            program = torch.onnx.export(
                wrapped,
                (sample,),
                dynamo=True,
                input_names=[INPUT_NAME],
                output_names=[OUTPUT_NAME, LOGITS_NAME],
                dynamic_shapes={"x": dims},
                opset_version=opset,
                verbose=False,
            )
    except Exception as exc:  # the exporter raises many types; the first line says what failed
        raise ExportError(f"ONNX export failed: {type(exc).__name__}: {_first_line(exc)}") from exc
    if program is None:
        raise ExportError("ONNX export returned no program")
    # One self-contained file (the weights of every model here are far below protobuf's 2 GB).
    program.save(os.fspath(path), external_data=False)
    proto = onnx.load(os.fspath(path))
    written = next((o.version for o in proto.opset_import if o.domain in ("", "ai.onnx")), None)
    if written is None or (opset is not None and written != opset):
        raise ExportError(
            f"the ONNX exporter could not write opset {opset} (it wrote {written}); "
            f"use an opset from {MIN_OPSET} up, or leave --opset out"
        )
    if metadata:
        for key, value in metadata.items():
            entry = proto.metadata_props.add()
            entry.key, entry.value = key, value
        onnx.save(proto, os.fspath(path))
    return int(written)


def export_torchscript(model: nn.Module, path: str | os.PathLike[str]) -> None:
    """Script `sigmoid(model(x))` (shape-generic, unlike tracing) and save it.

    Raises:
        ExportError: TorchScript could not compile the model.
    """
    wrapped = ProbsModel(model).eval()
    try:
        with warnings.catch_warnings():
            # torch 2.14 marks TorchScript deprecated; it is still what libtorch C++ users load.
            warnings.filterwarnings(
                "ignore", message=".*torch.jit.*deprecated", category=FutureWarning
            )
            scripted = torch.jit.script(wrapped)
            torch.jit.save(scripted, os.fspath(path))
    except Exception as exc:
        raise ExportError(
            f"TorchScript export failed: {type(exc).__name__}: {_first_line(exc)}"
        ) from exc


def run_onnx(path: str | os.PathLike[str], inputs: Sequence[Tensor]) -> list[np.ndarray]:
    """Run an exported ONNX model with onnxruntime (CPU) on each input; returns probs arrays."""
    try:
        import onnxruntime as ort
    except ImportError:
        raise ExportError(
            "onnxruntime is needed to check the ONNX export: pip install 'gtd-toolkit[export]'"
        ) from None
    options = ort.SessionOptions()
    options.intra_op_num_threads = torch.get_num_threads()
    options.add_session_config_entry("session.intra_op.allow_spinning", "0")  # shared CPUs
    session = ort.InferenceSession(os.fspath(path), options, providers=["CPUExecutionProvider"])
    try:
        return [session.run([OUTPUT_NAME], {INPUT_NAME: x.numpy()})[0] for x in inputs]
    except Exception as exc:  # onnxruntime raises its own Fail/InvalidArgument types
        raise ExportError(f"onnxruntime could not run {path}: {_first_line(exc)}") from exc


def run_torchscript(path: str | os.PathLike[str], inputs: Sequence[Tensor]) -> list[np.ndarray]:
    """Load a TorchScript file and run it on each input; returns probs arrays."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*torch.jit.*deprecated", category=FutureWarning)
        scripted = torch.jit.load(os.fspath(path), map_location="cpu")
    with torch.inference_mode():
        return [scripted(x).numpy() for x in inputs]


def reference_probs(model: nn.Module, inputs: Sequence[Tensor]) -> list[np.ndarray]:
    """PyTorch eager probabilities, the ground truth every export is compared with."""
    with torch.inference_mode():
        return [torch.sigmoid(model(x)).numpy() for x in inputs]


def reference_noise(model: nn.Module, x: Tensor, reference: np.ndarray, *, seed: int = 1) -> float:
    """Max abs change of PyTorch's probabilities when `x` moves by `NOISE_SCALE` (seeded noise).

    Float32 exporters reorder sums, so their outputs differ by rounding; a model whose output is
    continuous keeps that near 1e-7, but max-unpooling (SegNet) moves features by a pixel when
    two values of a pooling window are within rounding of each other. This measures that floor.
    """
    g = torch.Generator().manual_seed(seed)
    nudged = x + NOISE_SCALE * torch.randn(x.shape, generator=g)
    return max_abs_diff(reference_probs(model, [nudged]), [reference])


def max_abs_diff(outputs: Sequence[np.ndarray], references: Sequence[np.ndarray]) -> float:
    """Largest |output - reference| over all pairs; inf if any shape differs, nan propagates."""
    worst = 0.0
    for out, ref in zip(outputs, references, strict=True):
        if out.shape != ref.shape:
            return math.inf
        diff = float(np.max(np.abs(out.astype(np.float64) - ref)))
        if not diff <= worst:  # also takes NaN
            worst = diff
    return worst


def usage_snippet(
    normalization: Mapping[str, Sequence[float]],
    *,
    size: tuple[int, int],
    thresholds: Sequence[float],
    letterbox: bool = False,
) -> str:
    """A complete Python program that runs model.onnx on one photo with OpenCV and onnxruntime.

    It does what `models.load_predictor(...).probs` does: read (OpenCV reads BGR) -> RGB ->
    x = (RGB / 255 - mean) / std -> resize to the run size (bilinear, on the float planes) -> run
    -> resize the logits back to the photo's size (bilinear) -> sigmoid -> threshold. RGB-D models
    take depth in metres as a 4th plane, resized nearest.

    Args:
        normalization: the checkpoint's {"mean", "std"}; 4 channels means RGB-D.
        size: the (H, W) the network runs at (the static graph's size, or the training size).
        thresholds: the per-class thresholds, in class order.
        letterbox: fit the photo inside the run size with its aspect ratio kept and pad it
            (bottom, right) with black, then crop the padding's logits off.
    """
    mean = [round(float(v), 8) for v in normalization["mean"]]
    std = [round(float(v), 8) for v in normalization["std"]]
    ths = [round(float(t), 6) for t in thresholds]
    h, w = size
    lines = [
        "import sys",
        "import cv2, numpy as np, onnxruntime as ort",
        'session = ort.InferenceSession("model.onnx", providers=["CPUExecutionProvider"])',
        f"MEAN, STD = np.float32({mean}), np.float32({std})",
        f"THRESHOLDS = np.float32({ths})  # classes in model.json's order",
        "image = cv2.imread(sys.argv[1], cv2.IMREAD_COLOR)  # OpenCV reads BGR",
        "image = cv2.cvtColor(image, cv2.COLOR_BGR2RGB)  # the model takes RGB",
        "H, W = image.shape[:2]",
        "x = image.astype(np.float32) / 255.0",
    ]
    if len(mean) == 4:
        lines += [
            "# depth (H, W) float32 metres, 0 = unknown (e.g. a 16-bit PNG times the dataset's depth_scale)",
            "depth = cv2.imread(sys.argv[2], cv2.IMREAD_UNCHANGED).astype(np.float32) * float(sys.argv[3])",
            "x = np.dstack([x, depth])",
        ]
    lines += ["x = (x - MEAN) / STD  # normalise first, then resize the float planes"]
    if letterbox:
        lines += [
            f"s = min({h} / H, {w} / W)  # letterbox: fit inside {w}x{h}, aspect ratio kept",
            f"h, w = max(1, min({h}, round(H * s))), max(1, min({w}, round(W * s)))",
        ]
    else:
        lines += [f"h, w = {h}, {w}  # the training size; the photo is stretched to it"]
    if len(mean) == 4:
        lines += [
            "rgb = cv2.resize(x[..., :3], (w, h), interpolation=cv2.INTER_LINEAR)",
            "d = cv2.resize(x[..., 3], (w, h), interpolation=cv2.INTER_NEAREST)",
            "x = np.dstack([rgb, d])  # colour bilinear, depth nearest",
        ]
    else:
        lines += ["x = cv2.resize(x, (w, h), interpolation=cv2.INTER_LINEAR)  # bilinear"]
    if letterbox:
        lines += [
            f"canvas = np.empty(({h}, {w}, x.shape[2]), np.float32)",
            "canvas[:] = -MEAN / STD  # pad below and right with black, as training pads",
            "canvas[:h, :w] = x",
            "x = canvas",
        ]
    lines += [
        "x = np.ascontiguousarray(x.transpose(2, 0, 1)[None], np.float32)  # (1, C, h, w)",
        'logits = session.run(["logits"], {"input": x})[0][0]  # (6, h, w)',
    ]
    if letterbox:
        lines += ["logits = logits[:, :h, :w]  # the photo's part, without the padding"]
    lines += [
        "logits = cv2.resize(np.ascontiguousarray(logits.transpose(1, 2, 0)), (W, H), interpolation=cv2.INTER_LINEAR)",
        "logits = logits.reshape(H, W, -1).transpose(2, 0, 1)  # back to the photo's size, bilinear",
        "probs = 1.0 / (1.0 + np.exp(-logits))  # (6, H, W) float32 in [0, 1]",
        "masks = probs > THRESHOLDS[:, None, None]  # (6, H, W) bool; types may overlap",
    ]
    return "\n".join(lines)


def model_card(
    ckpt: Mapping[str, Any],
    *,
    files: Mapping[str, str],
    size: tuple[int, int],
    dynamic_size: bool,
    parity: Mapping[str, float],
    noise: float,
    tolerance: float,
    parameters: int,
    source: str,
    source_sha256: str,
    opset: int | None = None,
    run_size: tuple[int, int] | None = None,
    size_note: str | None = None,
) -> dict[str, Any]:
    """The model.json content: what a user needs to run the exported model correctly.

    Args:
        size: the (h, w) the graph was traced (and, when static, fixed) at.
        run_size: the (h, w) consumers resize frames to (the training size for a dynamic graph);
            default `size`.
        size_note: what a size other than the training size changes, if it is one.
    """
    c = int(ckpt["in_channels"])
    h, w = size
    run_h, run_w = run_size or size
    resize_mode = resize_of(ckpt)
    channels = (
        ["red", "green", "blue", "depth"][:c] if c <= 4 else [f"channel_{i}" for i in range(c)]
    )
    dims = ["batch", c, "height" if dynamic_size else h, "width" if dynamic_size else w]
    return {
        "format": "gtd-model-card-v1",
        "model": {
            "name": ckpt["model_name"],
            "options": _jsonable(ckpt["model_kwargs"]),
            "parameters": parameters,
            "backbone_weights": ckpt.get("backbone_weights"),
        },
        "files": dict(files),
        "input": {
            "name": INPUT_NAME,
            "dtype": "float32",
            "layout": "NCHW",
            "shape": dims,
            "channels": channels,
            "preprocessing": (
                "RGB divided by 255, depth in metres (0 = unknown) as the 4th channel; "
                if c == 4
                else "RGB divided by 255; "
            )
            + "then (x - mean) / std per channel",
            "normalization": _jsonable(ckpt["normalization"]),
            # the size the network was trained at: `models.load_predictor` resizes frames to it
            "trained_size": list(trained) if (trained := input_size_of(ckpt)) else None,
            # (h, w) frames are resized to before the graph (the usage snippet does it)
            "run_size": [run_h, run_w],
            "resize": "bilinear (OpenCV INTER_LINEAR, torch bilinear align_corners=False) on the "
            "normalised float planes; depth nearest; logits resized back bilinearly, then sigmoid",
            # stretch: frames resized to run_size; letterbox: fitted inside it, aspect kept,
            # padded bottom/right with black, and the padding's logits cropped off
            "resize_mode": resize_mode,
        },
        "output": {
            "name": OUTPUT_NAME,
            "dtype": "float32",
            "shape": ["batch", len(ckpt["class_names"]), dims[2], dims[3]],
            "meaning": "independent per-pixel probabilities (sigmoid), one map per class; types may overlap",
            "logits": LOGITS_NAME,
        },
        "classes": list(ckpt["class_names"]),
        "thresholds": dict(zip(ckpt["class_names"], ckpt["thresholds"], strict=True)),
        "metrics": _jsonable(ckpt.get("metrics")),
        "training": {
            "config": _jsonable(ckpt.get("config")),
            "checkpoint": source,
            "checkpoint_sha256": source_sha256,
            "checkpoint_format_version": ckpt["format_version"],
            # where the weights it was fine-tuned from came from, and the data it saw
            "provenance": _jsonable((ckpt.get("extra") or {}).get("provenance")),
            "created": ckpt.get("created"),
            "torch_version": ckpt.get("torch_version"),
        },
        "export": {
            "torch_version": str(torch.__version__),
            "size": [h, w],
            "size_note": size_note,
            "opset": opset,
            "dynamic_batch": True,
            "dynamic_size": dynamic_size,
            "parity_max_abs_diff": dict(parity),
            "tolerance": tolerance,
            # how far PyTorch itself moves for an input change of NOISE_SCALE: the floor under
            # any parity figure (1e-6 or less for DeepLab/LRASPP; up to 1e-2 for SegNet's unpooling)
            "reference_noise_max_abs_diff": noise,
            "reference_noise_input_scale": NOISE_SCALE,
        },
        "usage": {
            "onnxruntime": usage_snippet(
                ckpt["normalization"],
                size=(run_h, run_w),
                thresholds=ckpt["thresholds"],
                letterbox=resize_mode == "letterbox",
            ),
            "run": "python snippet.py PHOTO"
            + (" DEPTH.png DEPTH_SCALE" if c == 4 else "")
            + "  (in the export folder; the snippet is the 'onnxruntime' text)",
        },
    }


def export_checkpoint(
    checkpoint: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    *,
    formats: Sequence[str] = FORMATS,
    size: tuple[int, int] | None = None,
    dynamic_size: bool = False,
    tolerance: float = DEFAULT_TOLERANCE,
    opset: int | None = None,
) -> dict[str, Any]:
    """Export a checkpoint, check every file against PyTorch, then move the files into `out_dir`.

    Args:
        checkpoint: a `save_checkpoint` file.
        out_dir: output folder (created).
        formats: any of "onnx", "torchscript"; model.json is always written.
        size: (height, width) of the sample, the ONNX input size when not `dynamic_size`;
            default the checkpoint's training size (else 480x640).
        dynamic_size: dynamic height/width in the ONNX graph (checked at a second size).
        tolerance: largest allowed max abs difference of probabilities.
        opset: ONNX opset, default the exporter's.

    Returns:
        The model card written to model.json.

    Raises:
        ConfigError: unknown format, a dynamic size below `DYNAMIC_MIN`, a tolerance that is not
            a finite number >= 0, an opset outside [MIN_OPSET, onnx's latest], or a training
            size the checkpoint records badly.
        LimitError: an export size above `gtd.io.max_pixels()`.
        CheckpointError: bad checkpoint.
        ExportError: export failed or outputs differ; `out_dir` then holds no new file.
    """
    unknown = [f for f in formats if f not in FORMATS]
    if unknown or not formats:
        raise ConfigError(f"formats must be some of {', '.join(FORMATS)}, got {list(formats)}")
    check_tolerance(tolerance)
    if opset is not None:
        check_opset(opset)
    model, ckpt = load_checkpoint(checkpoint)
    try:
        trained = input_size_of(ckpt)
        resize_of(ckpt)
    except ValueError as exc:
        raise ConfigError(checkpoint, str(exc)) from None
    size = size or trained or FALLBACK_SIZE
    # the sample is allocated at this size, which may come from the checkpoint's header
    check_pixels(size[0], size[1], source=checkpoint, what="export size")
    if dynamic_size and min(size) < DYNAMIC_MIN:
        raise ConfigError(
            "--dynamic",
            f"checked at {size[1]}x{size[0]}, but dynamic sizes start at {DYNAMIC_MIN} pixels a "
            f"side; add --size {DYNAMIC_MIN}x{DYNAMIC_MIN} or more",
        )
    run_size = (trained or size) if dynamic_size else size
    note = size_change_note(trained, size=size, dynamic_size=dynamic_size)
    inputs = sample_inputs(
        in_channels=int(ckpt["in_channels"]), size=size, dynamic_size=dynamic_size
    )
    references = reference_probs(model, inputs)
    noise = reference_noise(model, inputs[0], references[0])
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".gtd-export-", dir=out))
    try:
        parity: dict[str, float] = {}
        files: dict[str, str] = {}
        written_opset: int | None = None
        for fmt in dict.fromkeys(formats):
            path = tmp / FILENAMES[fmt]
            if fmt == "onnx":
                meta = {
                    "gtd_classes": json.dumps(list(ckpt["class_names"])),
                    "gtd_normalization": json.dumps(_jsonable(ckpt["normalization"])),
                    "gtd_thresholds": json.dumps(list(ckpt["thresholds"])),
                }
                written_opset = export_onnx(
                    model,
                    path,
                    sample=inputs[0],
                    dynamic_size=dynamic_size,
                    opset=opset,
                    metadata=meta,
                )
                outputs = run_onnx(path, inputs)
            else:
                export_torchscript(model, path)
                outputs = run_torchscript(path, inputs)
            parity[fmt] = max_abs_diff(outputs, references)
            files[fmt] = FILENAMES[fmt]
        bad = {fmt: d for fmt, d in parity.items() if not d <= tolerance}
        if bad:
            detail = ", ".join(f"{fmt} by {d:.3g}" for fmt, d in bad.items())
            hint = ""
            if noise > tolerance:
                hint = (
                    f"; note that PyTorch's own output moves by {noise:.3g} when the input moves by "
                    f"{NOISE_SCALE:g} (SegNet's max-unpooling jumps at pooling ties; an untrained "
                    "deep network amplifies rounding), so this check can only pass at a smaller "
                    "--size (with --dynamic) or a larger --tolerance"
                )
            raise ExportError(
                f"exported model differs from PyTorch ({detail}; max abs diff of probabilities on a "
                f"seeded sample, tolerance {tolerance:g}); refusing to write it to {out}{hint}"
            )
        card = model_card(
            ckpt,
            files=files,
            size=size,
            dynamic_size=dynamic_size,
            parity=parity,
            noise=noise,
            tolerance=tolerance,
            parameters=count_parameters(model),
            source=os.fspath(checkpoint),
            source_sha256=_sha256(Path(checkpoint)),
            opset=written_opset,
            run_size=run_size,
            size_note=note,
        )
        atomic_write_text(tmp / CARD_NAME, json.dumps(card, indent=2, allow_nan=False) + "\n")
        for name in files.values():
            os.replace(tmp / name, out / name)
        # a format this export did not write is an earlier export's: the card would not describe it
        for name in set(FILENAMES.values()) - set(files.values()):
            (out / name).unlink(missing_ok=True)
        os.replace(tmp / CARD_NAME, out / CARD_NAME)  # the card last: it describes the files
        return card
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def check_tolerance(tolerance: float) -> float:
    """Return `tolerance` if it is a finite number >= 0.

    Raises:
        ConfigError: NaN, infinite or negative (a check against it would mean nothing).
    """
    if not (isinstance(tolerance, int | float) and math.isfinite(tolerance) and tolerance >= 0):
        raise ConfigError(f"tolerance must be a finite number >= 0, got {tolerance!r}")
    return float(tolerance)


def check_opset(opset: int) -> int:
    """Return `opset` if the exporter can write it (MIN_OPSET up to onnx's latest).

    Raises:
        ConfigError: outside that range.
    """
    try:
        import onnx

        latest = int(onnx.defs.onnx_opset_version())
    except ImportError:
        latest = 10**3  # checked after the export instead
    if isinstance(opset, bool) or not isinstance(opset, int) or not MIN_OPSET <= opset <= latest:
        raise ConfigError(f"opset must be an integer from {MIN_OPSET} to {latest}, got {opset!r}")
    return opset


def size_change_note(
    trained: tuple[int, int] | None, *, size: tuple[int, int], dynamic_size: bool
) -> str | None:
    """What exporting at `size` changes against the training size (None when nothing does)."""
    if trained is None:
        return (
            f"the checkpoint records no training size; the graph is fixed at {format_size(size)}"
            + (" (dynamic: any size)" if dynamic_size else "")
        )
    if dynamic_size:
        return (
            f"dynamic height and width: the graph takes any size from {DYNAMIC_MIN}; "
            f"load_predictor and the card's snippet still resize frames to the training size "
            f"{format_size(trained)}; running it at another size gives other predictions than "
            "the evaluated checkpoint"
        )
    if tuple(size) != tuple(trained):
        return (
            f"the model was trained at {format_size(trained)}; this graph is fixed at "
            f"{format_size(size)}, so load_predictor and the card's snippet resize frames to "
            f"{format_size(size)} and its predictions (and gtd-eval's numbers) differ from the "
            f"checkpoint's; leave --size out to export at {format_size(trained)}"
        )
    return None


def build_parser() -> argparse.ArgumentParser:
    """The `gtd-export` argument parser."""
    p = argparse.ArgumentParser(
        prog="gtd-export",
        description="Export a GTD checkpoint to ONNX and TorchScript with a model card, and check "
        "that the exported models match PyTorch.",
    )
    p.add_argument("checkpoint", help="checkpoint file written by gtd-train (save_checkpoint)")
    p.add_argument(
        "--out", required=True, help="output folder for model.onnx, model.ts, model.json"
    )
    p.add_argument(
        "--format",
        nargs="+",
        choices=FORMATS,
        default=list(FORMATS),
        dest="formats",
        help="formats to write (default: both)",
    )
    p.add_argument(
        "--size",
        type=_size_arg,
        default=None,
        help="WIDTHxHEIGHT of the sample and of the ONNX input unless --dynamic "
        "(default: the checkpoint's training size)",
    )
    p.add_argument(
        "--dynamic", action="store_true", help="dynamic height and width in the ONNX graph"
    )
    p.add_argument(
        "--tolerance",
        type=_tolerance_arg,
        default=DEFAULT_TOLERANCE,
        help=f"max abs difference of probabilities allowed vs PyTorch (default {DEFAULT_TOLERANCE:g})",
    )
    p.add_argument(
        "--opset",
        type=_opset_arg,
        default=None,
        help=f"ONNX opset, {MIN_OPSET} or later (default: the exporter's)",
    )
    return p


@command
def main(argv: Sequence[str] | None = None) -> int:
    """Run `gtd-export`; returns the exit status (0 ok, 1 failed export or parity check, 2 bad input)."""
    args = build_parser().parse_args(argv)
    card = export_checkpoint(
        args.checkpoint,
        args.out,
        formats=args.formats,
        size=args.size,
        dynamic_size=args.dynamic,
        tolerance=args.tolerance,
        opset=args.opset,
    )
    out = Path(args.out)
    for fmt, name in card["files"].items():
        diff = card["export"]["parity_max_abs_diff"][fmt]
        print(f"{out / name}  ({fmt}, max abs diff vs PyTorch {diff:.2e})")
    print(f"{out / CARD_NAME}  (model card)")
    if card["export"]["size_note"]:
        print(f"note: {card['export']['size_note']}")
    return 0


_size_arg = size_type(minimum=32)  # five 2x poolings


def _tolerance_arg(text: str) -> float:
    try:
        return check_tolerance(float(text))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _opset_arg(text: str) -> int:
    try:
        return check_opset(int(text))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _jsonable(value: Any) -> Any:
    """Tensors to lists, non-finite floats to None, other non-JSON values to str."""
    if isinstance(value, Tensor):
        return _jsonable(value.tolist())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, bool | int | str):
        return value
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    return str(value)


if __name__ == "__main__":
    raise SystemExit(main())
