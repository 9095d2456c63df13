"""Benchmark: `gtd-analyze` per 640x480 frame, the fast path against today's native-size path and
the paper's 29.22 s, plus start-up and the two Mean Shift implementations.

    python bench/bench_analyze.py [--repeats 3] [--threads 2] [--model lraspp_mobilenet_v3]

Runs the real command (`sim_check.vision.analyze.run`, one process, a batch of frames: the five reference
photos of shared/reference/vocus2 resized to 640x480, or synthetic frames if shared/ is absent)
with a checkpoint of the fast model (random weights, recorded training size 160x120, the
quickstart recipe's; timing does not depend on the weights) in four settings, alternated per
repeat so that every setting shares the machine's load:

- today: the network at the frame's native size, exact saliency, all six types clustered and the
  figure (what `gtd-analyze --checkpoint` did before the Predictor);
- today + fast saliency;
- fast: the network at its training size (the default now), fast saliency, s* clustered only
  (`--no-figure`);
- fast + figure: the same with the six types clustered and analysis.png drawn.

Per frame = saliency + ROI + network + Ω analysis (the paper's 29.22 s); medians over all frames
and repeats, wall time in the command and CPU time (all threads) of the same pipeline
(`analyze_image`): on an idle machine a compute-bound frame's wall time is at most its CPU time,
and the CPU time is far less inflated by other jobs on a shared machine. Then the start-up of a saliency-only command (a fresh interpreter, median of
`--repeats`) beside the import time of torch + scipy.spatial that it no longer pays, and
scikit-learn's MeanShift (weights as repetitions) against our weighted Mean Shift on the same maps.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import cv2
import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import models
from gtd.io import read_image, write_png
from sim_check.vision.analysis import analyse_roi, analyze_image
from sim_check.vision.analyze import build_parser, run
from sim_check.vision.saliency import saliency_map, salient_regions

ROOT = Path(__file__).resolve().parents[1]
REF = ROOT.parent / "shared" / "reference" / "vocus2" / "images"
PAPER_S = 29.22
TARGET_S = 0.1
TRAIN_SIZE = (120, 160)  # (h, w): the quickstart recipe's data.size
SETTINGS = {
    "today": ["--size", "native", "--saliency", "exact"],
    "today + fast saliency": ["--size", "native", "--saliency", "fast"],
    "fast": ["--saliency", "fast", "--no-figure"],
    "fast + figure": ["--saliency", "fast"],
}
STAGES = ("saliency", "roi", "network", "analysis")


def _frames(folder: Path) -> None:
    folder.mkdir()
    photos = sorted(REF.glob("*.png"))
    if photos:
        for p in photos:
            write_png(
                folder / p.name, cv2.resize(read_image(p), (640, 480), interpolation=cv2.INTER_AREA)
            )
        return
    rng = np.random.default_rng(0)
    for k in range(5):
        frame = np.full((480, 640, 3), 110, np.uint8)
        x, y = rng.integers(50, 400), rng.integers(50, 250)
        frame[y : y + 150, x : x + 130] = rng.integers(150, 255, 3, dtype=np.uint8)
        write_png(folder / f"frame{k}.png", frame)


def _child_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _timed(cmd: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(wall, CPU) seconds of a command in a fresh interpreter."""
    c, t = _child_cpu(), time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, env=env, capture_output=True)
    return time.perf_counter() - t, _child_cpu() - c


def _startup(image: Path, out: Path, repeats: int) -> dict[str, tuple[float, float]]:
    """Median (wall, CPU) of a saliency-only command and of importing torch + scipy.spatial."""
    cmd = [sys.executable, "-m", "sim_check.vision.analyze", str(image), "--saliency", "fast"]
    heavy = [sys.executable, "-c", "import torch, scipy.spatial"]
    env = {**os.environ, "OMP_WAIT_POLICY": "PASSIVE"}
    runs: dict[str, list[tuple[float, float]]] = {"command": [], "imports": []}
    for _ in range(repeats):
        runs["command"].append(_timed([*cmd, "--out", str(out)], env))
        runs["imports"].append(_timed(heavy, env))
    return {
        k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v))
        for k, v in runs.items()
    }


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--threads", type=int, default=2, help="network threads (default 2)")
    p.add_argument(
        "--model", default="lraspp_mobilenet_v3", help="a fast model of models.list_models()"
    )
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    if args.model not in models.list_models():
        print(
            f"error: unknown model {args.model!r}; expected one of {', '.join(models.list_models())}"
        )
        return 2
    load0 = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        frames = tmp / "frames"
        _frames(frames)
        ckpt = tmp / "fast.pt"
        torch.manual_seed(0)
        models.save_checkpoint(
            ckpt,
            model=models.build_model(args.model),
            model_name=args.model,
            model_kwargs={},
            input_size=TRAIN_SIZE,
        )
        n = len(list(frames.iterdir()))
        print(
            f"{n} frames 640x480 ({'reference photos' if REF.is_dir() else 'synthetic'}), model {args.model} "
            f"(random weights, trained size {TRAIN_SIZE[1]}x{TRAIN_SIZE[0]}), torch {torch.__version__}, "
            f"{args.threads} network thread(s), {os.cpu_count()} CPUs, load average {load0[0]:.1f}; "
            f"{args.repeats} repeats, settings alternated"
        )
        parsed = {
            name: build_parser().parse_args(
                [str(frames), "--checkpoint", str(ckpt), *extra, "--out", str(tmp / f"out{k}")]
            )
            for k, (name, extra) in enumerate(SETTINGS.items())
        }
        for ns in parsed.values():  # warm-up: imports, first calls
            run(ns)
        reports: dict[str, list[dict]] = {name: [] for name in SETTINGS}
        for _ in range(args.repeats):
            for name, ns in parsed.items():
                reports[name] += run(ns)["reports"]
        med = {
            name: {
                **{s: statistics.median(r["timings_s"].get(s, 0.0) for r in rs) for s in STAGES},
                "frame": statistics.median(r["frame_s"] for r in rs),
            }
            for name, rs in reports.items()
        }
        # CPU time of the same per-frame pipeline (`analyze_image`, all threads of this process):
        # on an idle machine a compute-bound frame's wall time is at most its CPU time, and
        # other jobs inflate CPU time far less than wall time
        predictor = models.load_predictor(ckpt)
        images = [read_image(f) for f in sorted(frames.iterdir())]
        cpu: dict[str, list[float]] = {name: [] for name in SETTINGS}
        for _ in range(args.repeats):
            for name, ns in parsed.items():
                for image in images:
                    c0 = time.process_time()
                    analyze_image(
                        image,
                        predictor=predictor,
                        mode=ns.saliency,
                        size=ns.size,
                        all_types=not ns.no_figure,
                    )
                    cpu[name].append(time.process_time() - c0)
        for name in SETTINGS:
            med[name]["cpu"] = statistics.median(cpu[name])
        base = med["today"]["frame"]
        print(
            "\n| setting | saliency | ROI | network | Ω analysis | per frame (wall) | CPU per frame "
            "| today / this (wall) | paper / this (wall) |"
        )
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for name, m in med.items():
            cells = " | ".join(f"{1000 * m[s]:.0f} ms" for s in STAGES)
            print(
                f"| {name} | {cells} | **{1000 * m['frame']:.0f} ms** | {1000 * m['cpu']:.0f} ms | "
                f"{base / m['frame']:.1f}x | {PAPER_S / m['frame']:.0f}x |"
            )
        fast, fast_cpu = med["fast"]["frame"], med["fast"]["cpu"]
        print(
            f"\nfast path: {1000 * fast:.0f} ms wall per frame, {1000 * fast_cpu:.0f} ms CPU (target <= "
            f"{1000 * TARGET_S:.0f} ms on 2 cores: wall {'met' if fast <= TARGET_S else 'NOT met'}, CPU "
            f"{'met' if fast_cpu <= TARGET_S else 'NOT met'}); {base / fast:.1f}x faster than today's "
            f"native-size path ({1000 * base:.0f} ms), {PAPER_S / fast:.0f}x faster than the paper's {PAPER_S} s"
        )

        up = _startup(frames / sorted(os.listdir(frames))[0], tmp / "startup", args.repeats)
        (wall, cpu_s), (imp_wall, imp_cpu) = up["command"], up["imports"]
        print(
            f"\nstart-up: a saliency-only `python -m sim_check.vision.analyze IMAGE --saliency fast` (fresh "
            f"interpreter, whole command incl. saliency, figure and writing; median of {args.repeats}) "
            f"takes {wall:.2f} s wall, {cpu_s:.2f} s CPU; importing torch + scipy.spatial alone takes "
            f"{imp_wall:.2f} s wall, {imp_cpu:.2f} s CPU, which it no longer pays"
        )

        # Mean Shift: scikit-learn (baseline) vs our weighted implementation, same maps and ROI
        image = images[0]
        probs = predictor.probs(image)
        roi = salient_regions(saliency_map(image, mode="fast"))[0].roi
        yy, xx = np.mgrid[: image.shape[0], : image.shape[1]]
        x, y, w, h = roi
        blob = np.exp(
            -(((xx - x - w / 2) / (w / 4)) ** 2 + ((yy - y - h / 2) / (h / 4)) ** 2)
        ).astype(np.float32)
        cases = {"network maps": probs, "a blob per type": np.repeat(blob[None], 6, axis=0)}
        print(f"\nMean Shift in ROI {roi} (x, y, w, h), all six types clustered:")
        for label, maps in cases.items():
            times, points = {}, {}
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
                f"({times['sklearn'] / times['weighted']:.1f}x faster); p sklearn {points['sklearn']}, "
                f"weighted {points['weighted']}"
            )
    load1 = os.getloadavg()
    print(f"\nload average at the start {load0[0]:.1f}, at the end {load1[0]:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
