"""Render the ablation without the photo randomisation: the `sim` recipe's objects (train set)
and layout with the old recipe's scene options only (no procedural textures, fovy jitter, blur,
JPEG or distractors; the experiment's own pose spread; shadows 0.2; noise 3), 480 frames, and
write its train360 and val40 splits. python docs/results/vision/render_plain.py"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))

from gtd.dataset import read_split, write_splits
from gtd.synth import ensure_synthetic


def main() -> None:
    scene = {
        "objects": ["train"],
        "layout": "experiment",
        "max_distractors": 0,
        "shadow_probability": 0.2,
    }
    root = ensure_synthetic(
        "data/synth-sim-objects-plain", n=480, seed=0, size=(240, 320), scene=scene, workers=2
    )
    write_splits(
        root, {"train360": read_split(root, "train")[:360], "val40": read_split(root, "val")[:40]}
    )
    write_splits(
        "data/synth-sim-objects", {"val40": read_split("data/synth-sim-objects", "val")[:40]}
    )
    print(root)


if __name__ == "__main__":
    main()
