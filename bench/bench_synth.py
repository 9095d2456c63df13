"""Benchmark: labelled synthetic images per second at 640x480, and where the time goes.

    python bench/bench_synth.py [--n 40] [--workers 1 2] [--size 640x480]

For each worker count it runs `gtd.synth.synthesize` into a temporary folder (the real pipeline:
scene sampling, RGB + depth + segmentation rendering, masks, polygons, PNG/JSON writing) and prints
wall-clock images/s, its ratio to the target of 10 images/s on 2 cores (docs/design.md section 11),
CPU-ms per image, and the share of worker time spent rendering, tracing polygons and writing.
The baseline, measured in the same run, is the bare MuJoCo cost of the same scenes:
`mujoco.Renderer` drawing RGB, depth and segmentation of the compiled template (three passes, no
labels, no files), so the pipeline's own overhead shows as a ratio. On a machine shared with other
jobs the wall-clock rate is bounded by the free cores; the load average is printed with the result.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
os.environ.setdefault("MUJOCO_GL", "egl")  # the baseline uses mujoco.Renderer, bound at import

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from gtd.offscreen import gl_backend
from gtd.sizes import size_type
from gtd.synth import synthesize
from gtd.synthetic_render import SceneModel
from gtd.synthetic_scene import SceneConfig, sample_rng, sample_scene

TARGET = 10.0  # images/s on 2 cores


def _cpu_seconds() -> float:
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def baseline(config: SceneConfig, n: int) -> tuple[float, float]:
    """Bare mujoco.Renderer RGB + depth + segmentation of the same scenes: (images/s, CPU-ms each)."""
    import mujoco

    sm = SceneModel(config)
    with mujoco.Renderer(sm.model, config.height, config.width) as r:
        sm.apply(sample_scene(sample_rng(0, 0), config))
        r.update_scene(sm.data, camera="cam")
        r.render()  # warm-up (shader compilation)
        t, c = time.perf_counter(), _cpu_seconds()
        for i in range(n):
            sm.apply(sample_scene(sample_rng(0, i), config))
            sm.model.light_castshadow[:] = 0  # like most of our images: compare like with like
            r.update_scene(sm.data, camera="cam")
            r.render()
            r.enable_depth_rendering()
            r.render()
            r.disable_depth_rendering()
            r.enable_segmentation_rendering()
            r.render()
            r.disable_segmentation_rendering()
        wall, cpu = time.perf_counter() - t, _cpu_seconds() - c
    return n / wall, 1000 * cpu / n


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=40, help="images per run (default 40)")
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    p.add_argument("--size", type=size_type(minimum=8), default=(480, 640), help="WIDTHxHEIGHT")
    p.add_argument("--shadows", type=float, default=0.5, help="share of images with shadows")
    args = p.parse_args()
    config = SceneConfig(height=args.size[0], width=args.size[1], shadow_probability=args.shadows)
    print(
        f"gtd-synth benchmark: {args.n} images of {config.width}x{config.height}, backend {gl_backend()}, "
        f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}"
    )
    base_rate, base_cpu = baseline(config, max(10, args.n // 2))
    print(
        f"baseline  mujoco.Renderer RGB+depth+seg only: {base_rate:6.1f} images/s, {base_cpu:6.1f} CPU-ms/image"
    )
    for workers in args.workers:
        with tempfile.TemporaryDirectory() as tmp:
            c = _cpu_seconds()
            stats = synthesize(
                Path(tmp) / "ds", n=args.n, seed=0, config=config, workers=workers, progress=False
            )
            cpu_ms = 1000 * (_cpu_seconds() - c) / args.n
        rate = stats.rendered / stats.seconds
        busy = stats.render_seconds + stats.label_seconds + stats.write_seconds
        print(
            f"gtd-synth workers={workers}: {rate:6.1f} images/s ({rate / TARGET:.2f}x the 10/s target), "
            f"{cpu_ms:6.1f} CPU-ms/image incl. start-up ({cpu_ms / base_cpu:.2f}x baseline); "
            f"render {100 * stats.render_seconds / busy:.0f} %, polygons {100 * stats.label_seconds / busy:.0f} %, "
            f"write {100 * stats.write_seconds / busy:.0f} %"
        )
    print(f"load average after: {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
