"""`gtd-export`: turn a checkpoint into files other systems run, and prove they agree with PyTorch.

Writes into `--out`:
    model.onnx  probabilities (sigmoid inside the graph), dynamic batch, optionally dynamic
                height/width; weights inside the one file (torch.export-based exporter)
    model.ts    the same network + sigmoid as TorchScript (torch.jit.load, C++ libtorch)
    model.json  model card: input layout and normalisation, class order, thresholds, metrics,
                training config, the measured parity, and a five-line onnxruntime example

After exporting, each file runs on a seeded sample and must match the PyTorch probabilities
within `--tolerance` (max abs diff, default 1e-4); otherwise nothing is written and the exit
status is 1. Files are built in a temporary folder inside `--out` and moved in only when all
checks pass, so `--out` never holds a half-written or unverified model.

    gtd-export runs/quickstart/best.pt --out exported/ --format onnx torchscript --size 480x640 --dynamic
"""

from __future__ import annotations

import argparse
import hashlib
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
from gtd.io import atomic_write_text
from gtd.sizes import size_type
from models.checkpoint import load_checkpoint
from models.networks import count_parameters
from models.predictor import input_size_of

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
) -> None:
    """Export `sigmoid(model(x))` to one ONNX file with the weights inside.

    Args:
        model: a `build_model` network in eval mode.
        path: the .onnx file to write.
        sample: (B >= 2, C, H, W) example input; its H and W are fixed unless `dynamic_size`.
        dynamic_size: make height and width dynamic too (batch always is), from `DYNAMIC_MIN`
            to `DYNAMIC_MAX` pixels; the sample must then be at least `DYNAMIC_MIN` in both.
        opset: ONNX opset, default the exporter's.
        metadata: key/value strings stored in the file (onnxruntime: get_modelmeta()).

    Raises:
        ExportError: the exporter failed.
    """
    try:
        import onnx
    except ImportError:
        raise ExportError(
            "ONNX export needs onnx and onnxscript: pip install 'gtd-toolkit[export]'"
        ) from None
    wrapped = ProbsModel(model).eval()
    dims: dict[int, Any] = {0: torch.export.Dim("batch", min=1, max=4096)}
    if dynamic_size:
        dims[2] = torch.export.Dim("height", min=DYNAMIC_MIN, max=DYNAMIC_MAX)
        dims[3] = torch.export.Dim("width", min=DYNAMIC_MIN, max=DYNAMIC_MAX)
    try:
        program = torch.onnx.export(
            wrapped,
            (sample,),
            dynamo=True,
            input_names=[INPUT_NAME],
            output_names=[OUTPUT_NAME],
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
    if metadata:
        proto = onnx.load(os.fspath(path))
        for key, value in metadata.items():
            entry = proto.metadata_props.add()
            entry.key, entry.value = key, value
        onnx.save(proto, os.fspath(path))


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
    normalization: Mapping[str, Sequence[float]], *, size: tuple[int, int] | None = None
) -> str:
    """Five lines of Python that run model.onnx on an `image` (and `depth`) with onnxruntime.

    Args:
        normalization: the checkpoint's {"mean", "std"}; 4 channels means RGB-D.
        size: the fixed (H, W) of a static-size export, or None when height/width are dynamic.
    """
    mean = [round(float(v), 6) for v in normalization["mean"]]
    std = [round(float(v), 6) for v in normalization["std"]]
    hw = f"{size[0]}, {size[1]}" if size is not None else "H, W"
    if len(mean) == 4:
        planes = (
            f"np.dstack([image / 255.0, depth])  # image ({hw}, 3) uint8 RGB, depth ({hw}) metres"
        )
    else:
        planes = f"image / 255.0  # image: ({hw}, 3) uint8 RGB"
    return "\n".join(
        [
            "import numpy as np, onnxruntime as ort",
            'session = ort.InferenceSession("model.onnx", providers=["CPUExecutionProvider"])',
            f"x = {planes}",
            f"x = ((x - np.float32({mean})) / np.float32({std})).astype(np.float32).transpose(2, 0, 1)[None]",
            'probs = session.run(["probs"], {"input": x})[0][0]  # (6, H, W) in [0, 1]; masks = probs > thresholds',
        ]
    )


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
) -> dict[str, Any]:
    """The model.json content: what a user needs to run the exported model correctly."""
    c = int(ckpt["in_channels"])
    h, w = size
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
        },
        "output": {
            "name": OUTPUT_NAME,
            "dtype": "float32",
            "shape": ["batch", len(ckpt["class_names"]), dims[2], dims[3]],
            "meaning": "independent per-pixel probabilities (sigmoid), one map per class; types may overlap",
        },
        "classes": list(ckpt["class_names"]),
        "thresholds": dict(zip(ckpt["class_names"], ckpt["thresholds"], strict=True)),
        "metrics": _jsonable(ckpt.get("metrics")),
        "training": {
            "config": _jsonable(ckpt.get("config")),
            "checkpoint": source,
            "checkpoint_sha256": source_sha256,
            "checkpoint_format_version": ckpt["format_version"],
            "created": ckpt.get("created"),
            "torch_version": ckpt.get("torch_version"),
        },
        "export": {
            "torch_version": str(torch.__version__),
            "size": [h, w],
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
            "onnxruntime": usage_snippet(ckpt["normalization"], size=None if dynamic_size else size)
        },
    }


def export_checkpoint(
    checkpoint: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    *,
    formats: Sequence[str] = FORMATS,
    size: tuple[int, int] = (480, 640),
    dynamic_size: bool = False,
    tolerance: float = DEFAULT_TOLERANCE,
    opset: int | None = None,
) -> dict[str, Any]:
    """Export a checkpoint, check every file against PyTorch, then move the files into `out_dir`.

    Args:
        checkpoint: a `save_checkpoint` file.
        out_dir: output folder (created).
        formats: any of "onnx", "torchscript"; model.json is always written.
        size: (height, width) of the sample; the ONNX input size when not `dynamic_size`.
        dynamic_size: dynamic height/width in the ONNX graph (checked at a second size).
        tolerance: largest allowed max abs difference of probabilities.
        opset: ONNX opset, default the exporter's.

    Returns:
        The model card written to model.json.

    Raises:
        ValueError: unknown format, or a dynamic size below `DYNAMIC_MIN`.
        CheckpointError: bad checkpoint.
        ExportError: export failed or outputs differ; `out_dir` then holds no new file.
    """
    unknown = [f for f in formats if f not in FORMATS]
    if unknown or not formats:
        raise ConfigError(f"formats must be some of {', '.join(FORMATS)}, got {list(formats)}")
    if dynamic_size and min(size) < DYNAMIC_MIN:
        raise ConfigError(
            f"dynamic sizes start at {DYNAMIC_MIN} pixels; use --size {DYNAMIC_MIN}x{DYNAMIC_MIN} or more"
        )
    model, ckpt = load_checkpoint(checkpoint)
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
        for fmt in dict.fromkeys(formats):
            path = tmp / FILENAMES[fmt]
            if fmt == "onnx":
                meta = {
                    "gtd_classes": json.dumps(list(ckpt["class_names"])),
                    "gtd_normalization": json.dumps(_jsonable(ckpt["normalization"])),
                    "gtd_thresholds": json.dumps(list(ckpt["thresholds"])),
                }
                export_onnx(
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
        )
        atomic_write_text(tmp / CARD_NAME, json.dumps(card, indent=2, allow_nan=False) + "\n")
        for name in [*files.values(), CARD_NAME]:  # the card last: it describes the files
            os.replace(tmp / name, out / name)
        return card
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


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
        default=(480, 640),
        help="WIDTHxHEIGHT of the sample and of the ONNX input unless --dynamic (default 640x480)",
    )
    p.add_argument(
        "--dynamic", action="store_true", help="dynamic height and width in the ONNX graph"
    )
    p.add_argument(
        "--tolerance",
        type=float,
        default=DEFAULT_TOLERANCE,
        help=f"max abs difference of probabilities allowed vs PyTorch (default {DEFAULT_TOLERANCE:g})",
    )
    p.add_argument("--opset", type=int, default=None, help="ONNX opset (default: the exporter's)")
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
    return 0


_size_arg = size_type(minimum=32)  # five 2x poolings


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
