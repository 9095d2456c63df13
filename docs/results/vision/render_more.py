"""Twice the `sim` recipe's frames for the curve's data point: data/synth-sim-objects-2400 holds
the recipe's 1200 frames (hard links to data/synth-sim-objects, rendered by render.py) and frames
1200-2399 of the same generator (same seed and scene options), with splits `train2160` (the
recipe's 960 train frames and the 1200 new ones), `val1200` and `test1200` (the recipe's own val
and test frames, so that both runs are chosen and tested on the same frames).
Run from the repository root after render.py: python docs/results/vision/render_more.py"""

import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))

from gtd.config import load_config
from gtd.dataset import read_split, write_splits
from gtd.synth import ensure_synthetic
from train.config import NAMED_CONFIGS, TrainConfig

N = 2400


def main() -> None:
    cfg = load_config(TrainConfig, "sim", named=NAMED_CONFIGS)
    src, dst = Path(cfg.data.root), Path(f"{cfg.data.root}-{N}")
    base = {s: read_split(src, s) for s in ("train", "val", "test")}
    if not dst.exists():  # start from the recipe's frames: hard links, no copy
        tmp = dst.with_name(dst.name + ".tmp")
        os.system(f"rm -rf '{tmp}' && cp -al '{src}' '{tmp}' && rm -rf '{tmp}/splits'")
        os.replace(tmp, dst)
    t = time.time()
    ensure_synthetic(
        dst,
        n=N,
        seed=cfg.seed,
        size=tuple(cfg.data.synth_size),
        scene=cfg.data.synth_scene,
        workers=2,
    )
    print(f"{dst}: frames 1200-{N - 1} in {time.time() - t:.0f} s", flush=True)
    new = [f"{i:06d}" for i in range(1200, N)]
    write_splits(
        dst, {"train2160": base["train"] + new, "val1200": base["val"], "test1200": base["test"]}
    )


if __name__ == "__main__":
    main()
