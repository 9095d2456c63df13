"""Render the data of the train-shapes comparison: the `sim` recipe's 1200 frames with its
current train objects (`data/synth-sim-objects`, as docs/results/vision/render.py) or with the
generated shapes beside them (`data/synth-sim-shapes`, the same seed and scene options, objects
`train` and `train_shapes`), each with the split `train360` (the first 360 frames of its train
split); `shapes2400`: 2400 such frames (`data/synth-sim-shapes-2400`, splits `train2160` and
`val120` too); `meshes`: the fifth stage's (`data/synth-sim-meshes`, objects `train` and
meshes.sh's pybullet_data blobs); and the tune-object frames `data/synth-tune-eval` (150 frames, seed 1000, the
recipe's scene options, tune objects only; split `all`). Never the test objects.

    python docs/results/vision/shapes/render.py current|shapes|shapes2400|meshes|tune [--workers N]
"""

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[4]))

from gtd.config import load_config
from gtd.dataset import read_split, write_splits
from gtd.synth import ensure_synthetic
from train.config import NAMED_CONFIGS, TrainConfig

TARGETS = {  # name: (root, objects, frames)
    "current": ("data/synth-sim-objects", ["train"], 1200),
    "shapes": ("data/synth-sim-shapes", ["train", "train_shapes"], 1200),
    "shapes2400": ("data/synth-sim-shapes-2400", ["train", "train_shapes"], 2400),
    # the fifth stage's pybullet_data blobs, as meshes.sh writes their object file
    "meshes": ("data/synth-sim-meshes", ["train", "/tmp/pbdata_train/pybullet_train.yaml"], 1200),
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=[*TARGETS, "tune"])
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args()
    cfg = load_config(TrainConfig, "sim", named=NAMED_CONFIGS)
    size = tuple(cfg.data.synth_size)
    t = time.time()
    if args.what == "tune":
        scene = {**cfg.data.synth_scene, "objects": ["tune"]}
        root = ensure_synthetic(
            "data/synth-tune-eval", n=150, seed=1000, size=size, scene=scene, workers=args.workers
        )
        ids = [i for s in ("train", "val", "test") for i in read_split(root, s)]
        write_splits(root, {"all": sorted(ids)})
        print(f"{root}: 150 frames in {time.time() - t:.0f} s", flush=True)
        return
    path, objects, n = TARGETS[args.what]
    scene = {**cfg.data.synth_scene, "objects": objects}
    root = ensure_synthetic(path, n=n, seed=cfg.seed, size=size, scene=scene, workers=args.workers)
    train = read_split(root, "train")
    write_splits(root, {"train360": train[:360], "train2160": train[:2160]})
    write_splits(root, {"val120": read_split(root, "val")[:120]})
    print(f"{root}: {n} frames in {time.time() - t:.0f} s", flush=True)


if __name__ == "__main__":
    main()
