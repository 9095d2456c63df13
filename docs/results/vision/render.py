"""Render the `sim` recipe's dataset and the object-set evaluation frames (the recipe's scene
options, objects of the train, test and ycb6 sets, another seed), and write the reduced-scale
train splits. Run from the repository root: python docs/results/vision/render.py"""

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))

from gtd.config import load_config
from gtd.dataset import read_split, write_splits
from gtd.synth import ensure_synthetic
from train.config import NAMED_CONFIGS, TrainConfig


def main() -> None:
    cfg = load_config(TrainConfig, "sim", named=NAMED_CONFIGS)
    t = time.time()
    root = ensure_synthetic(
        cfg.data.root,
        n=cfg.data.synth_n,
        seed=cfg.seed,
        size=tuple(cfg.data.synth_size),
        scene=cfg.data.synth_scene,
        workers=2,
    )
    print(f"{root}: {cfg.data.synth_n} frames in {time.time() - t:.0f} s", flush=True)
    train = read_split(root, "train")
    for n in (120, 360):
        write_splits(root, {f"train{n}": train[:n]})
    t = time.time()
    scene = {**cfg.data.synth_scene, "objects": ["train", "test", "ycb6"]}
    ev = ensure_synthetic(
        "data/synth-objects-eval",
        n=300,
        seed=1000,
        size=tuple(cfg.data.synth_size),
        scene=scene,
        workers=2,
    )
    ids = [i for s in ("train", "val", "test") for i in read_split(ev, s)]
    write_splits(ev, {"all": sorted(ids)})
    print(f"{ev}: 300 frames in {time.time() - t:.0f} s", flush=True)


if __name__ == "__main__":
    main()
