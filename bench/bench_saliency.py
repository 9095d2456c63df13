"""Benchmark: VOCUS2 exact vs fast mode per 640x480 image, and agreement with the reference maps.

    python bench/bench_saliency.py [--repeats 5] [--threads 1]

For every reference image and both configurations (default, coffee) it prints the median time
of the exact and the fast mode measured in this run, the fast/exact speed-up (target >= 3x),
the exact mode's max abs error and the fast mode's Pearson r against the authors' C++ maps
(target >= 0.99). OpenCV runs single-threaded by default, as the reference timing (about 170 ms
per image on one core of this machine, quoted from shared/reference/vocus2/README.md; the C++
binary is not run here). Without the reference data it times synthetic 640x480 images only.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from sim_check.vision.saliency import preset, saliency_map

REF = Path(__file__).resolve().parents[2] / "shared" / "reference" / "vocus2"
CONFIGS = {"default": "default", "coffee_cfg": "coffee"}
REFERENCE_MS = 170.0


def _median_ms(fn: object, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()  # type: ignore[operator]
        times.append(time.perf_counter() - t)
    return 1000.0 * statistics.median(times)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--threads", type=int, default=1, help="OpenCV threads (default 1)")
    args = p.parse_args()
    cv2.setNumThreads(args.threads)

    names = sorted(q.stem for q in (REF / "images").glob("*.png")) if REF.is_dir() else []
    images = {
        n: cv2.cvtColor(cv2.imread(str(REF / "images" / f"{n}.png")), cv2.COLOR_BGR2RGB)
        for n in names
    }
    if not images:
        print(f"reference data not found at {REF}: timing synthetic images only")
        rng = np.random.default_rng(0)
        images = {
            f"synthetic{i}": cv2.GaussianBlur(
                rng.integers(0, 256, (480, 640, 3), np.uint8), (0, 0), 3
            )
            for i in range(3)
        }

    print(f"OpenCV {cv2.__version__}, {args.threads} thread(s), median of {args.repeats} runs")
    print(
        f"{'image':<12} {'config':<8} {'exact ms':>9} {'fast ms':>8} {'fast/exact':>10} {'exact err':>10} {'fast r':>8}"
    )
    ratios: dict[str, list[float]] = {c: [] for c in CONFIGS.values()}
    exact_ms: dict[str, list[float]] = {c: [] for c in CONFIGS.values()}
    worst_r, worst_err = 1.0, 0.0
    for folder, name in CONFIGS.items():
        cfg = preset(name)
        for img_name, image in images.items():
            saliency_map(image, config=cfg, mode="exact")  # warm up
            t_exact = _median_ms(
                lambda image=image, cfg=cfg: saliency_map(image, config=cfg, mode="exact"),
                args.repeats,
            )
            t_fast = _median_ms(
                lambda image=image, cfg=cfg: saliency_map(image, config=cfg, mode="fast"),
                args.repeats,
            )
            ratios[name].append(t_exact / t_fast)
            exact_ms[name].append(t_exact)
            err = r = float("nan")
            ref_path = REF / folder / f"{img_name}_saliency.npy"
            if ref_path.is_file():
                ref = np.load(ref_path)
                err = float(np.abs(saliency_map(image, config=cfg, mode="exact") - ref).max())
                r = float(
                    np.corrcoef(saliency_map(image, config=cfg, mode="fast").ravel(), ref.ravel())[
                        0, 1
                    ]
                )
                worst_r, worst_err = min(worst_r, r), max(worst_err, err)
            print(
                f"{img_name:<12} {name:<8} {t_exact:9.1f} {t_fast:8.1f} {t_exact / t_fast:9.2f}x {err:10.2e} {r:8.5f}"
            )
    for name in ratios:
        print(
            f"{name}: fast/exact speed-up median {statistics.median(ratios[name]):.2f}x "
            f"(min {min(ratios[name]):.2f}x, target >= 3x); exact median {statistics.median(exact_ms[name]):.0f} ms"
        )
    print(
        f"exact default median / quoted reference {REFERENCE_MS:.0f} ms = "
        f"{statistics.median(exact_ms['default']) / REFERENCE_MS:.2f} (target <= 1.2; quoted, not run here)"
    )
    if names:
        print(
            f"worst exact max abs error {worst_err:.2e} (target <= 1e-4); worst fast Pearson r {worst_r:.5f} (target >= 0.99)"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
