"""One contract for a loaded model: `load_predictor(path)` -> `Predictor`.

A `Predictor` holds a network (a PyTorch module rebuilt from a `gtd-train` checkpoint, or an ONNX
Runtime session of a `gtd-export` folder) with everything its output depends on: the registry
name, input channels, normalisation, per-class thresholds, class names and the input size it was
trained at, all checked once when it is loaded. Every model consumer (gtd-eval, gtd-analyze,
gtd-sim-check, gtd-annotate, train's evaluation) goes through it:

    predictor = models.load_predictor("runs/quickstart/best.pt")   # or an export folder
    probs = predictor.probs(image, depth)                          # (6, H, W) float32

`probs` runs the network at the size it was trained at (the normalised input resized to it,
colour bilinear and depth nearest; the output resized back to the frame bilinearly), or at the
frame's own size with `size="native"`, or at any (h, w). Both backends resize the logits back and
then take the sigmoid (an export's graph has a `logits` output; exports without one have their
probabilities resized). This module imports neither torch
nor onnxruntime until a model of that kind is loaded, so light commands stay light.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from gtd.errors import GtdError
from gtd.io import DatasetError, check_pixels, read_json
from gtd.normalization import check_normalization
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES
from models.thresholds import resolve_thresholds

if TYPE_CHECKING:
    import torch
    from torch import nn

__all__ = [
    "CARD_FORMAT",
    "Predictor",
    "PredictorError",
    "Size",
    "check_normalization",
    "input_size_of",
    "load_predictor",
    "predictor_from_model",
    "resize_of",
    "run_folder_hint",
]

Size = Literal["trained", "native"] | tuple[int, int]
"""Network input size: "trained" (the training input size, else the frame's), "native" (the
frame's own size), or (h, w)."""
CARD_FORMAT = "gtd-model-card-v1"
_BACKENDS = ("torch", "onnx")


class PredictorError(GtdError):
    """A model file or folder that cannot be used, or an input it cannot take; names the file.

    Attributes:
        path: the checkpoint or export folder (None when the problem is not a file's).
        reason: the problem, without the path.
    """

    def __init__(self, path: str | os.PathLike[str] | None, reason: str) -> None:
        super().__init__(path, reason)


def input_size_of(record: Mapping[str, Any]) -> tuple[int, int] | None:
    """The (h, w) a checkpoint's (or model card's) network was trained at, if it records one.

    Looks at "input_size", then the gtd-train config's data.size (a card keeps it under
    training.config).

    Raises:
        ValueError: a recorded size that is not two positive integers.
    """
    size = record.get("input_size")
    if size is None:
        config = record.get("config")
        if config is None and isinstance(record.get("training"), Mapping):
            config = record["training"].get("config")
        data = config.get("data") if isinstance(config, Mapping) else None
        size = data.get("size") if isinstance(data, Mapping) else None
    if size is None:
        return None
    try:
        h, w = (int(v) for v in size)
    except (TypeError, ValueError):
        raise ValueError(f"input size {size!r} is not (height, width)") from None
    if h < 1 or w < 1:
        raise ValueError(f"input size {size!r} must be positive")
    return h, w


RESIZE_MODES = ("stretch", "letterbox")


def resize_of(record: Mapping[str, Any]) -> str:
    """How a checkpoint's (or model card's) frames go to the training size: "stretch" (the
    default, and what records without one mean) or "letterbox" (aspect kept, padded).

    Looks at "resize", then the gtd-train config's data.resize (a card keeps it under
    input.resize_mode).

    Raises:
        ValueError: an unknown mode.
    """
    mode = record.get("resize")
    if mode is None and isinstance(record.get("input"), Mapping):
        mode = record["input"].get("resize_mode")
    if mode is None:
        config = record.get("config")
        if config is None and isinstance(record.get("training"), Mapping):
            config = record["training"].get("config")
        data = config.get("data") if isinstance(config, Mapping) else None
        mode = data.get("resize") if isinstance(data, Mapping) else None
    mode = mode or "stretch"
    if mode not in RESIZE_MODES:
        raise ValueError(f"resize mode {mode!r} is not one of {', '.join(RESIZE_MODES)}")
    return str(mode)


class Predictor:
    """A loaded grasp-type model and what its output depends on (see the module docstring).

    Attributes:
        name: registry model name (`models.list_models()`).
        in_channels: 3 (RGB) or 4 (RGB-D, depth in metres as the 4th channel).
        class_names: channel order, `gtd.taxonomy.GRASP_TYPES`.
        thresholds: (6,) float32, what counts as a high probability per class.
        normalization: {"mean": [C], "std": [C]} applied to RGB/255 (+ depth).
        input_size: (h, w) the model was trained at, or None when not recorded.
        backend: "torch" or "onnx".
        source: the file or folder it came from.
        device: where it runs ("cpu", "cuda:0", ...).
        fixed_size: (h, w) of a static-size ONNX graph (the only size it runs at), else None.
        resize: "stretch" (frames resized to the run size) or "letterbox" (fitted inside it
            with their aspect ratio kept, `gtd.transforms.letterbox_size`, and padded bottom
            and right with black, as training pads; the padding's output is cropped off).
    """

    def __init__(
        self,
        *,
        name: str,
        in_channels: int,
        normalization: Mapping[str, Sequence[float]],
        thresholds: Any = None,
        class_names: Sequence[str] = GRASP_TYPES,
        input_size: tuple[int, int] | None = None,
        backend: str,
        runner: Any,
        source: str = "<model>",
        device: str = "cpu",
        fixed_size: tuple[int, int] | None = None,
        resize: str = "stretch",
    ) -> None:
        if backend not in _BACKENDS:
            raise PredictorError(source, f"unknown backend {backend!r}")
        if list(class_names) != list(GRASP_TYPES):
            raise PredictorError(
                source,
                f"the model's classes {list(class_names)} are not the grasp types {list(GRASP_TYPES)}",
            )
        if in_channels not in (3, 4):
            raise PredictorError(
                source, f"the model takes {in_channels} channels; expected 3 (RGB) or 4 (RGB-D)"
            )
        try:
            self.normalization = check_normalization(normalization, in_channels=in_channels)
            stored = resolve_thresholds(thresholds)
            self.thresholds = stored.astype(np.float32)
        except ValueError as exc:
            raise PredictorError(source, str(exc)) from None
        if input_size is not None and (len(input_size) != 2 or min(input_size) < 1):
            raise PredictorError(source, f"input size {input_size} is not (height, width)")
        for declared in (input_size, fixed_size):  # refused before anything of that size exists
            if declared is not None:
                check_pixels(
                    int(declared[0]), int(declared[1]), source=source, what="declared input size"
                )
        self.name = str(name)
        self.in_channels = int(in_channels)
        self.class_names = tuple(class_names)
        self.input_size = None if input_size is None else (int(input_size[0]), int(input_size[1]))
        self.backend = backend
        self.source = source
        self.device = device
        self.fixed_size = fixed_size
        if resize not in RESIZE_MODES:
            raise PredictorError(source, f"resize mode {resize!r} is not one of {RESIZE_MODES}")
        self.resize = resize
        self._runner = runner
        self._stored_thresholds = [float(t) for t in stored]  # as written, for reports
        self._mean = np.asarray(self.normalization["mean"], np.float32)[:, None, None]
        self._std = np.asarray(self.normalization["std"], np.float32)[:, None, None]

    def __repr__(self) -> str:
        return (
            f"Predictor({self.name!r}, backend={self.backend!r}, in_channels={self.in_channels}, "
            f"input_size={self.input_size}, source={self.source!r})"
        )

    @property
    def module(self) -> nn.Module:
        """The PyTorch network (backend "torch" only).

        Raises:
            PredictorError: an ONNX model.
        """
        if self.backend != "torch":
            raise PredictorError(self.source, "an ONNX model has no PyTorch module")
        return self._runner

    def describe(self) -> dict[str, Any]:
        """JSON-safe summary for reports (thresholds as stored, not rounded to float32)."""
        return {
            "model_name": self.name,
            "backend": self.backend,
            "source": self.source,
            "in_channels": self.in_channels,
            "input_size": None if self.input_size is None else list(self.input_size),
            "resize": self.resize,
            "device": self.device,
            "thresholds": list(self._stored_thresholds),
        }

    # ------------------------------------------------------------------ preprocessing and size

    def preprocess(self, image: np.ndarray, depth: np.ndarray | None = None) -> np.ndarray:
        """The normalised network input of one frame at its own size.

        Args:
            image: (H, W, 3) uint8 RGB.
            depth: (H, W) float32 metres (0 = unknown); needed by RGB-D models, ignored by RGB ones.

        Returns:
            (C, H, W) float32, `(x - mean) / std` with x = RGB/255 (+ depth): what
            `gtd.transforms.ToTensor` gives training and gtd-eval, bit for bit.

        Raises:
            PredictorError: a bad image, or depth missing or of another size for an RGB-D model.
        """
        if not isinstance(image, np.ndarray) or image.ndim != 3 or image.shape[2] != 3:
            shape = getattr(image, "shape", None)
            raise PredictorError(None, f"image must be (H, W, 3) uint8 RGB, got shape {shape}")
        if image.dtype != np.uint8:
            raise PredictorError(None, f"image must be uint8 RGB, got {image.dtype}")
        planes = image.transpose(2, 0, 1).astype(np.float32) / np.float32(255.0)  # (3, H, W)
        if self.in_channels == 4:
            if depth is None:
                raise PredictorError(
                    self.source, "this model takes RGB-D input: pass depth (H, W) float32 metres"
                )
            depth = np.asarray(depth)
            if depth.shape != image.shape[:2]:
                raise PredictorError(
                    None, f"depth shape {depth.shape} does not match image {image.shape[:2]}"
                )
            planes = np.concatenate([planes, depth.astype(np.float32, copy=False)[None]])
        return (planes - self._mean) / self._std

    def run_size(self, frame: tuple[int, int], size: Size = "trained") -> tuple[int, int]:
        """The (h, w) the network runs at for a frame of size `frame` (h, w).

        Raises:
            PredictorError: an unknown size, or one a static-size ONNX graph cannot take.
        """
        if size == "native":
            run = (int(frame[0]), int(frame[1]))
        elif size == "trained":
            if self.fixed_size is not None:
                return self.fixed_size
            run = self.input_size or (int(frame[0]), int(frame[1]))
        elif (
            isinstance(size, tuple | list)
            and len(size) == 2
            and all(isinstance(v, int | np.integer) and v >= 1 for v in size)
        ):
            run = (int(size[0]), int(size[1]))
        else:
            raise PredictorError(
                None, f"size must be 'trained', 'native' or (height, width), got {size!r}"
            )
        if self.fixed_size is not None and run != self.fixed_size:
            raise PredictorError(
                self.source,
                f"this ONNX graph has a fixed input size of {self.fixed_size[1]}x{self.fixed_size[0]} "
                f"and cannot run at {run[1]}x{run[0]}; export with --dynamic or at that --size",
            )
        check_pixels(run[0], run[1], source=self.source, what="network input")
        return run

    # ------------------------------------------------------------------ inference

    def probs(
        self, image: np.ndarray, depth: np.ndarray | None = None, *, size: Size = "trained"
    ) -> np.ndarray:
        """Grasp-type probabilities of one frame at the frame's size.

        Args:
            image: (H, W, 3) uint8 RGB.
            depth: (H, W) float32 metres for RGB-D models (ignored by RGB models).
            size: where the network runs, see `Size` (default: its training input size).

        Returns:
            (6, H, W) float32 in [0, 1].

        Raises:
            PredictorError: bad input, or an output of the wrong shape.
        """
        x = self.preprocess(image, depth)[None]  # (1, C, H, W)
        run = self.run_size(image.shape[:2], size)
        if self.backend == "torch":
            import torch

            with torch.inference_mode():
                t = torch.from_numpy(x).to(self.device)
                out = self._torch_batch(t, run, tuple(image.shape[:2]))
                return out[0].float().cpu().numpy()
        return self._onnx_batch(x, run, tuple(image.shape[:2]))[0]

    def probs_batch(
        self,
        images: torch.Tensor,
        *,
        size: Size = "trained",
        out_size: tuple[int, int] | None = None,
    ) -> torch.Tensor:
        """Probabilities of a normalised batch (what `preprocess` or gtd's `ToTensor` gives).

        Args:
            images: (B, C, H, W) float32 on the predictor's device.
            size: where the network runs, see `Size`.
            out_size: (H', W') of the returned maps; None gives (H, W).

        Returns:
            (B, 6, H', W') float32 probabilities (a torch tensor on the input's device).

        Raises:
            PredictorError: channels that do not fit, or an output of the wrong shape.
        """
        import torch

        if images.ndim != 4 or images.shape[1] != self.in_channels:
            raise PredictorError(
                self.source,
                f"input batch {tuple(images.shape)} is not (B, {self.in_channels}, H, W)",
            )
        frame = (int(images.shape[-2]), int(images.shape[-1]))
        run = self.run_size(frame, size)
        target = tuple(out_size) if out_size is not None else frame
        with torch.inference_mode():
            if self.backend == "torch":
                return self._torch_batch(images, run, target)
            x = images.detach().float().cpu().numpy()
            return torch.from_numpy(self._onnx_batch(x, run, target)).to(images.device)

    def _inner_size(self, frame: tuple[int, int], run: tuple[int, int]) -> tuple[int, int]:
        """The (h, w) a frame is resized to inside the run size: all of it, or the letterbox."""
        if self.resize != "letterbox":
            return run
        from gtd.transforms import letterbox_size

        return letterbox_size(frame, run)

    def _torch_batch(
        self, images: torch.Tensor, run: tuple[int, int], target: tuple[int, ...]
    ) -> torch.Tensor:
        import torch
        import torch.nn.functional as F

        inner = self._inner_size((int(images.shape[-2]), int(images.shape[-1])), run)
        x = _resize_input_torch(images, inner)
        if (
            inner != run
        ):  # letterbox: black (0 before normalising) below and right, as training pads
            canvas = torch.as_tensor(-self._mean / self._std, device=x.device, dtype=x.dtype)
            canvas = canvas.expand(x.shape[0], -1, run[0], run[1]).clone()
            canvas[..., : inner[0], : inner[1]] = x
            x = canvas
        out = self._runner(x)
        if isinstance(out, dict):
            out = out["out"]
        if out.ndim != 4 or out.shape[0] != x.shape[0] or out.shape[1] != NUM_CLASSES:
            raise PredictorError(
                self.source,
                f"the model returned shape {tuple(out.shape)}; expected ({x.shape[0]}, {NUM_CLASSES}, h, w) logits",
            )
        if inner != run:
            out = out[..., : inner[0], : inner[1]]
        if tuple(out.shape[-2:]) != tuple(target):
            out = F.interpolate(out.float(), size=target, mode="bilinear", align_corners=False)
        return torch.sigmoid(out.float())

    def _onnx_batch(
        self, x: np.ndarray, run: tuple[int, int], target: tuple[int, ...]
    ) -> np.ndarray:
        import cv2

        inner = self._inner_size((int(x.shape[-2]), int(x.shape[-1])), run)
        h, w = inner
        if tuple(x.shape[-2:]) != inner:
            resized = []
            for (
                planes
            ) in x:  # (C, H, W): colour bilinear, depth nearest, as `gtd.transforms.Resize`
                hwc = planes.transpose(1, 2, 0)
                rgb = cv2.resize(
                    np.ascontiguousarray(hwc[..., :3]), (w, h), interpolation=cv2.INTER_LINEAR
                )
                chans = [rgb.transpose(2, 0, 1)]
                if planes.shape[0] > 3:
                    rest = cv2.resize(
                        np.ascontiguousarray(hwc[..., 3]), (w, h), interpolation=cv2.INTER_NEAREST
                    )
                    chans.append(rest[None])
                resized.append(np.concatenate(chans))
            x = np.stack(resized)
        if (
            inner != run
        ):  # letterbox: black (0 before normalising) below and right, as training pads
            canvas = np.empty((x.shape[0], x.shape[1], run[0], run[1]), np.float32)
            canvas[:] = (-self._mean / self._std)[None]
            canvas[..., :h, :w] = x
            x = canvas
        session, input_name, output_name, logits_name = self._runner
        # a graph with logits is resized as PyTorch does it (logits back, then the sigmoid), so
        # an export gives its checkpoint's probabilities; older exports resize probabilities
        wanted = logits_name or output_name
        try:
            out = session.run([wanted], {input_name: np.ascontiguousarray(x, np.float32)})[0]
        except Exception as exc:  # onnxruntime raises its own Fail/InvalidArgument types
            first = str(exc).strip().splitlines()
            raise PredictorError(
                self.source, f"ONNX Runtime could not run the model: {first[0] if first else exc}"
            ) from None
        if out.ndim != 4 or out.shape[:2] != (x.shape[0], NUM_CLASSES):
            raise PredictorError(
                self.source,
                f"the model returned shape {out.shape}; expected ({x.shape[0]}, {NUM_CLASSES}, h, w)",
            )
        out = out.astype(np.float32, copy=False)
        if inner != run:
            out = out[..., :h, :w]
        th, tw = int(target[0]), int(target[1])
        if out.shape[-2:] != (th, tw):
            out = np.stack(
                [
                    cv2.resize(
                        np.ascontiguousarray(p.transpose(1, 2, 0)),
                        (tw, th),
                        interpolation=cv2.INTER_LINEAR,
                    )
                    .reshape(th, tw, -1)
                    .transpose(2, 0, 1)
                    for p in out
                ]
            )
        if logits_name is not None:
            return (1.0 / (1.0 + np.exp(-out))).astype(np.float32)
        return np.clip(out, 0.0, 1.0)


def _resize_input_torch(images: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """Resize a normalised (B, C, H, W) batch to `size` (h, w) as `gtd.transforms.Resize` does:
    colour bilinear, a 4th (depth) channel nearest so unknown depth stays unmixed."""
    import torch
    import torch.nn.functional as F

    if tuple(images.shape[-2:]) == tuple(size):
        return images
    rgb = F.interpolate(images[:, :3], size=size, mode="bilinear", align_corners=False)
    if images.shape[1] == 3:
        return rgb
    rest = F.interpolate(images[:, 3:], size=size, mode="nearest")
    return torch.cat([rgb, rest], dim=1)


def predictor_from_model(
    model: nn.Module,
    *,
    name: str,
    in_channels: int,
    normalization: Mapping[str, Sequence[float]],
    thresholds: Any = None,
    input_size: tuple[int, int] | None = None,
    class_names: Sequence[str] = GRASP_TYPES,
    source: str = "<model>",
    resize: str = "stretch",
) -> Predictor:
    """A `Predictor` around a network in memory (training's evaluation, tests).

    The model is used as it is (its device, its train/eval mode: put it in eval mode first).
    """
    param = next(iter(model.parameters()), None)
    device = str(param.device) if param is not None else "cpu"
    return Predictor(
        name=name,
        in_channels=in_channels,
        normalization=normalization,
        thresholds=thresholds,
        class_names=class_names,
        input_size=input_size,
        backend="torch",
        runner=model,
        source=source,
        device=device,
        resize=resize,
    )


def load_predictor(
    path: str | os.PathLike[str], *, device: str = "cpu", threads: int | None = None
) -> Predictor:
    """Load a `gtd-train` checkpoint (.pt) or a `gtd-export` folder (model.onnx + model.json).

    Args:
        path: the checkpoint file; or the export folder, its model.json or its model.onnx.
        device: "cpu", "cuda", "cuda:1", ... (ONNX: CPU, or CUDA where onnxruntime has it).
        threads: ONNX Runtime intra-op threads (default: its own choice); PyTorch's are the
            caller's (`torch.set_num_threads`).

    Returns:
        the predictor; a PyTorch network is in eval mode on `device`.

    Raises:
        PredictorError: a missing, unsafe or malformed file, classes other than the grasp types,
            inconsistent channels/normalisation/thresholds, or an unavailable device; the
            message names the file.
    """
    p = Path(path)
    if p.is_dir() or p.suffix in (".json", ".onnx"):
        return _load_onnx(p, device=device, threads=threads)
    if not p.exists():
        raise PredictorError(p, "checkpoint file not found")
    return _load_torch(p, device=device)


def _load_torch(path: Path, *, device: str) -> Predictor:
    import torch

    from models.checkpoint import CheckpointError, model_from_checkpoint, read_checkpoint

    try:
        dev = torch.device(device)
    except (RuntimeError, TypeError) as exc:
        raise PredictorError(path, f"device {device!r}: {exc}") from None
    if dev.type == "cuda" and not torch.cuda.is_available():
        raise PredictorError(path, f"device {device}: CUDA is not available on this machine")
    try:
        ckpt = read_checkpoint(path, map_location="cpu")
        model = model_from_checkpoint(ckpt, source=str(path))
    except CheckpointError as exc:  # already names the file
        raise PredictorError(None, str(exc)) from None
    try:
        input_size = input_size_of(ckpt)
        resize = resize_of(ckpt)
        in_channels = int(ckpt["in_channels"])
    except (TypeError, ValueError) as exc:
        raise PredictorError(path, str(exc)) from None
    return Predictor(
        name=str(ckpt["model_name"]),
        in_channels=in_channels,
        normalization=ckpt["normalization"] or {},
        thresholds=ckpt["thresholds"],
        class_names=list(ckpt["class_names"]),
        input_size=input_size,
        backend="torch",
        runner=model.to(dev).eval(),
        source=str(path),
        device=str(dev),
        resize=resize,
    )


def run_folder_hint(folder: str | os.PathLike[str]) -> str:
    """ "; pass RUN/best.pt" where `folder` is a gtd-train run folder given for its checkpoint, else ""."""
    best = Path(folder) / "best.pt"
    return f"; it is a gtd-train run folder: pass {best}" if best.is_file() else ""


def _load_onnx(path: Path, *, device: str, threads: int | None) -> Predictor:
    folder = path if path.is_dir() else path.parent
    card_path = folder / "model.json"
    if not card_path.is_file():
        raise PredictorError(
            folder,
            "no model.json (a gtd-export folder holds model.onnx + model.json)"
            + run_folder_hint(folder),
        )
    try:
        card = read_json(card_path, what="model card")
    except DatasetError as exc:
        raise PredictorError(card_path, f"not a readable model card: {exc.reason}") from None
    if not isinstance(card, dict) or card.get("format") != CARD_FORMAT:
        raise PredictorError(card_path, f"not a gtd-export model card (format {CARD_FORMAT})")
    try:
        files = card["files"]
        onnx_name = files["onnx"]
        name = card["model"]["name"]
        spec = card["input"]
        normalization = spec["normalization"]
        in_channels = len(normalization["mean"])
        classes = card["classes"]
        thresholds = card["thresholds"]
        input_size = (
            input_size_of({"input_size": spec["trained_size"]})
            if spec.get("trained_size") is not None
            else input_size_of(card)
        )
        resize = resize_of(card)
    except (KeyError, TypeError, ValueError) as exc:
        raise PredictorError(card_path, f"model card lacks or mangles {exc}") from None
    if not isinstance(onnx_name, str) or "/" in onnx_name or "\\" in onnx_name:
        raise PredictorError(card_path, f"files.onnx must be a file name, got {onnx_name!r}")
    onnx_path = folder / onnx_name
    if path.suffix == ".onnx" and path.name != onnx_name:
        raise PredictorError(path, f"the model card beside it describes {onnx_name}")
    if not onnx_path.is_file():
        raise PredictorError(onnx_path, "ONNX file not found (the model card names it)")
    try:
        import onnxruntime as ort
    except ImportError:
        raise PredictorError(
            folder, "running an exported model needs onnxruntime: pip install 'gtd-toolkit[export]'"
        ) from None
    if device == "cpu":
        providers = ["CPUExecutionProvider"]
    elif device.startswith("cuda") and "CUDAExecutionProvider" in ort.get_available_providers():
        providers = ["CUDAExecutionProvider", "CPUExecutionProvider"]
    else:
        raise PredictorError(
            folder, f"device {device!r}: this onnxruntime has {ort.get_available_providers()}"
        )
    options = ort.SessionOptions()
    options.log_severity_level = 3
    if threads is not None:
        options.intra_op_num_threads = int(threads)
    options.add_session_config_entry("session.intra_op.allow_spinning", "0")  # shared CPUs
    try:
        session = ort.InferenceSession(os.fspath(onnx_path), options, providers=providers)
    except Exception as exc:  # onnxruntime's own error types
        first = str(exc).strip().splitlines()
        raise PredictorError(
            onnx_path, f"ONNX Runtime cannot load it: {first[0] if first else exc}"
        ) from None
    inputs, outputs = session.get_inputs(), session.get_outputs()
    if len(inputs) != 1 or len(outputs) < 1:
        raise PredictorError(onnx_path, "expected one input and a probabilities output")
    shape = list(inputs[0].shape)
    if len(shape) != 4 or shape[1] != in_channels:
        raise PredictorError(
            onnx_path, f"input shape {shape} does not take the card's {in_channels} channels"
        )
    fixed = (int(shape[2]), int(shape[3])) if all(isinstance(v, int) for v in shape[2:]) else None
    if isinstance(classes, list) and isinstance(thresholds, Mapping):
        thresholds = [thresholds.get(c) for c in classes]
    out_name = next((o.name for o in outputs if o.name == "probs"), outputs[0].name)
    logits_name = next((o.name for o in outputs if o.name == "logits"), None)
    return Predictor(
        name=str(name),
        in_channels=in_channels,
        normalization=normalization,
        thresholds=thresholds,
        class_names=list(classes) if isinstance(classes, list) else [],
        input_size=input_size,
        backend="onnx",
        runner=(session, inputs[0].name, out_name, logits_name),
        source=os.fspath(folder),
        device=device,
        fixed_size=fixed,
        resize=resize,
    )
