"""Benchmark: per-stage times of `gtd-analyze` on a 640x480 frame with the fast network, and the
two Mean Shift implementations.

    python bench/bench_analyze.py [--repeats 5] [--threads 2] [--model lraspp_mobilenet_v3]

Runs the real command (`sim_check.analyze.run`, checkpoint written by `models.save_checkpoint`
with random weights: timing does not depend on them) on a reference photo (a synthetic frame if
shared/ is absent), for both saliency modes, and prints the median of every stage, the per-frame
time (saliency + ROI + network + Ω analysis; the paper: 29.22 s) and the whole command. Then it
times Ω with scikit-learn's MeanShift (weights as repetitions) against our weighted Mean Shift on
the same maps, the baseline measured in the same run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import models
from gtd.io import read_image, write_png
from sim_check.analysis import analyse_roi
from sim_check.analyze import build_parser, network_from_checkpoint, network_probs, run
from sim_check.saliency import saliency_map, salient_regions

REF = Path(__file__).resolve().parents[2] / "shared" / "reference" / "vocus2"
PAPER_S = {"roi": 1.8, "network": 24.18, "total": 29.22}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--threads", type=int, default=2, help="torch threads (default 2)")
    p.add_argument(
        "--model", default="lraspp_mobilenet_v3", help="a fast model of models.list_models()"
    )
    p.add_argument("--image", help="640x480 RGB image (default: the reference coffee photo)")
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    if args.model not in models.list_models():
        print(
            f"error: unknown model {args.model!r}; expected one of {', '.join(models.list_models())}"
        )
        return 1

    with tempfile.TemporaryDirectory() as tmp:
        image_path = Path(args.image) if args.image else REF / "images" / "coffee.png"
        if not image_path.is_file():
            image_path = Path(tmp) / "frame.png"
            rng = np.random.default_rng(0)
            frame = np.full((480, 640, 3), 110, np.uint8)
            frame[150:300, 200:330] = rng.integers(150, 255, 3, dtype=np.uint8)
            write_png(image_path, frame)
        ckpt = Path(tmp) / "fast.pt"
        torch.manual_seed(0)
        models.save_checkpoint(
            ckpt, model=models.build_model(args.model), model_name=args.model, model_kwargs={}
        )
        image = read_image(image_path)
        print(
            f"{image_path.name} {image.shape[1]}x{image.shape[0]}, model {args.model} (random weights), "
            f"torch {torch.__version__} with {args.threads} thread(s), median of {args.repeats} runs"
        )

        for mode in ("exact", "fast"):
            argv = [
                str(image_path),
                "--checkpoint",
                str(ckpt),
                "--saliency",
                mode,
                "--out",
                str(Path(tmp) / mode),
            ]
            args_ns = build_parser().parse_args(argv)
            run(args_ns)  # warm up (first torch call, imports)
            reports = [run(args_ns) for _ in range(args.repeats)]
            stages = list(reports[0]["timings_s"])
            med = {k: statistics.median(r["timings_s"][k] for r in reports) for k in stages}
            frame = statistics.median(r["frame_s"] for r in reports)
            total = statistics.median(r["total_s"] for r in reports)
            print(
                f"\nsaliency {mode}: " + ", ".join(f"{k} {1000 * v:.0f} ms" for k, v in med.items())
            )
            print(
                f"  per frame (saliency + roi + network + analysis) {1000 * frame:.0f} ms, whole command "
                f"{1000 * total:.0f} ms; paper {PAPER_S['total']} s per frame -> {PAPER_S['total'] / frame:.0f}x, "
                f"target: well under 1 s"
            )

        # Mean Shift: scikit-learn (baseline) vs our weighted implementation, same maps and ROI
        network = network_from_checkpoint(ckpt)
        probs = network_probs(network, image)
        roi = salient_regions(saliency_map(image, mode="fast"))[0].roi
        yy, xx = np.mgrid[: image.shape[0], : image.shape[1]]
        x, y, w, h = roi
        blob = np.exp(
            -(((xx - x - w / 2) / (w / 4)) ** 2 + ((yy - y - h / 2) / (h / 4)) ** 2)
        ).astype(np.float32)
        cases = {"network maps": probs, "a blob per type": np.repeat(blob[None], 6, axis=0)}
        print(f"\nMean Shift in ROI {roi} (x, y, w, h), all six types clustered:")
        for label, maps in cases.items():
            times = {}
            points = {}
            for method in ("sklearn", "weighted"):
                ts = []
                for _ in range(args.repeats):
                    t = time.perf_counter()
                    omega = analyse_roi(maps, roi, method=method, all_types=True)  # type: ignore[arg-type]
                    ts.append(time.perf_counter() - t)
                times[method] = statistics.median(ts)
                points[method] = omega.point
            print(
                f"  {label}: sklearn {1000 * times['sklearn']:.0f} ms, weighted {1000 * times['weighted']:.0f} ms "
                f"({times['sklearn'] / times['weighted']:.1f}x faster); p sklearn {points['sklearn']}, weighted {points['weighted']}"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
