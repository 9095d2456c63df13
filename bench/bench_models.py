"""Benchmark: per-image CPU inference time of every model at 640x480, and ONNX Runtime against
PyTorch eager for the fast model(s), measured in the same run.

    OMP_WAIT_POLICY=PASSIVE python bench/bench_models.py                # all models, 2 threads
    python bench/bench_models.py --models lraspp_mobilenet_v3 --reps 10

Prints one row per model: parameters, median seconds per image (batch 1, eval, no grad), and for
the ONNX models the ORT time and the ratio ORT / PyTorch (< 1: ORT is faster), both timed in
alternation so that they share whatever load the machine has. The heavy ResNet/VGG models run
`--heavy-reps` times (default 1) after one warm-up call.
"""

from __future__ import annotations

import os

os.environ.setdefault(
    "OMP_WAIT_POLICY", "PASSIVE"
)  # before torch: spinning threads thrash shared CPUs

import argparse
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch

from gtd.sizes import size_type
from models import build_model, count_parameters, list_models
from models.export import export_onnx

HEAVY = {"deeplab_resnet101", "deeplab_resnet50", "segnet_vgg16"}
# Extra rows: the output-stride-16 DeepLabs (dilate layer4 only, ASPP 6/12/18).
VARIANTS: dict[str, tuple[str, dict[str, int]]] = {
    "deeplab_resnet50 os16": ("deeplab_resnet50", {"output_stride": 16}),
    "deeplab_resnet101 os16": ("deeplab_resnet101", {"output_stride": 16}),
}


def time_call(fn: Callable[[], object], *, reps: int) -> float:
    """Median wall seconds of `fn()` over `reps` calls, after one warm-up call."""
    fn()
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument(
        "--models",
        nargs="+",
        default=[*list_models(), *VARIANTS],
        help="models (and variants) to time",
    )
    p.add_argument(
        "--size",
        type=size_type(minimum=32),
        default=(480, 640),
        help="WIDTHxHEIGHT (default 640x480)",
    )
    p.add_argument("--threads", type=int, default=2, help="torch and onnxruntime intra-op threads")
    p.add_argument("--reps", type=int, default=10, help="timed calls for the fast models")
    p.add_argument("--heavy-reps", type=int, default=1, help="timed calls for ResNet/VGG models")
    p.add_argument(
        "--onnx",
        nargs="*",
        default=["lraspp_mobilenet_v3"],
        help="models also timed with ONNX Runtime (default: the fast model)",
    )
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    h, w = args.size
    x = torch.from_numpy(np.random.default_rng(0).standard_normal((1, 3, h, w), dtype=np.float32))
    print(
        f"CPU inference, batch 1, {w}x{h}, {args.threads} threads, torch {torch.__version__}, "
        f"load average {os.getloadavg()[0]:.1f} at start"
    )
    print(f"{'model':<26} {'params':>9} {'PyTorch s':>10} {'ORT s':>8} {'ORT/PyTorch':>12}")
    for label in args.models:
        name, options = VARIANTS.get(label, (label, {}))
        torch.manual_seed(0)
        model = build_model(name, **options).eval()
        reps = args.heavy_reps if name in HEAVY else args.reps

        def eager(m: torch.nn.Module = model) -> object:
            with torch.inference_mode():
                return torch.sigmoid(m(x))  # as exported: probabilities

        row = f"{label:<26} {count_parameters(model) / 1e6:>8.2f}M"
        if label in args.onnx:
            with tempfile.TemporaryDirectory() as tmp:
                run_ort = onnxruntime_runner(model, x, Path(tmp), threads=args.threads)
                eager_s, ort_s, ratio = time_pair(eager, run_ort, reps=reps)
            row += f" {eager_s:>10.3f} {ort_s:>8.3f} {ratio:>12.2f}"
        else:
            row += f" {time_call(eager, reps=reps):>10.3f}"
        print(row, flush=True)


def time_pair(
    a: Callable[[], object], b: Callable[[], object], *, reps: int
) -> tuple[float, float, float]:
    """Time `a` and `b` alternately (so both see the same load on a shared machine).

    Returns:
        Median seconds of `a`, of `b`, and the median of the per-round ratios b / a.
    """
    a()
    b()
    ta, tb = [], []
    for _ in range(reps):
        for fn, times in ((a, ta), (b, tb)):
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
    ratios = [y / x for x, y in zip(ta, tb, strict=True)]
    return statistics.median(ta), statistics.median(tb), statistics.median(ratios)


def onnxruntime_runner(
    model: torch.nn.Module, x: torch.Tensor, folder: Path, *, threads: int
) -> Callable[[], object]:
    """Export `model` (static size, as gtd-export without --dynamic); return a call running ORT on `x`."""
    import onnxruntime as ort

    path = folder / "model.onnx"
    export_onnx(model, path, sample=x.expand(2, -1, -1, -1).contiguous())
    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    # no spin-waiting, like OMP_WAIT_POLICY=PASSIVE for torch: fair on shared CPUs
    options.add_session_config_entry("session.intra_op.allow_spinning", "0")
    session = ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
    feed = {"input": x.numpy()}
    return lambda: session.run(["probs"], feed)


if __name__ == "__main__":
    main()
