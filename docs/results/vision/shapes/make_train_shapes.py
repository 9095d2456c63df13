"""Write `gtd/object_sets/train_shapes.yaml`: many random primitive objects for vision training.

    python docs/results/vision/shapes/make_train_shapes.py [--n 300] [--seed 0]

Each object is drawn from one of fifteen families of everyday shapes built from MuJoCo primitives
(box, cylinder, capsule, sphere, ellipsoid; several parts for the composite ones), with dimensions
drawn log-uniformly over the ranges of household objects (a few millimetres to about 30 cm), a
random colour and a mass from its volume (300-900 kg/m3). Every part is labelled
`grasp_types: auto` (the geometry rule in `gtd.object_files`), so the labels follow the shape and
not a name. No mesh files: the set is this script's data. The names (`shape_NNN_FAMILY`) cannot be
those of the tune or test objects (tests/gtd/test_object_files.py checks it); the families and
ranges were chosen from everyday objects, not from the tune or test files.
"""

from __future__ import annotations

import argparse
import math
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
import yaml

OUT = Path(__file__).resolve().parents[4] / "gtd" / "object_sets" / "train_shapes.yaml"
LYING = [0.707107, 0.0, 0.707107, 0.0]  # a part's z axis turned onto x
HEADER = """\
# Generated vision-training shapes: random primitive objects of fifteen everyday families, every
# part `grasp_types: auto`. Written by docs/results/vision/shapes/make_train_shapes.py (do not edit
# by hand; rerun it). Rendered by the `sim` recipe beside train.yaml; never tune or test objects.
# Metres, kilograms, quaternions (w, x, y, z); object z up, z = 0 its lowest point.
"""


def lu(rng: np.random.Generator, lo: float, hi: float) -> float:
    """Log-uniform in [lo, hi], rounded to 0.1 mm."""
    return round(float(math.exp(rng.uniform(math.log(lo), math.log(hi)))), 4)


def part(name: str, geom: str, size: list[float], pos=(0.0, 0.0, 0.0), quat=None, **kw: Any):
    p: dict[str, Any] = {"name": name, "geom": geom, "size": [round(s, 4) for s in size]}
    p["pos"] = [round(float(v), 4) for v in pos]
    if quat is not None:
        p["quat"] = list(quat)
    p.update(kw)
    return p


def can(rng):
    r, h = lu(rng, 0.012, 0.06), lu(rng, 0.02, 0.14)
    return [part("body", "cylinder", [r, h], (0, 0, h))]


def bottle(rng):
    r, h = lu(rng, 0.02, 0.045), lu(rng, 0.05, 0.11)
    rn, hn = lu(rng, 0.008, 0.016), lu(rng, 0.01, 0.035)
    rc, hc = rn + lu(rng, 0.001, 0.004), lu(rng, 0.005, 0.012)
    z = 2 * h
    return [
        part("body", "cylinder", [r, h], (0, 0, h)),
        part("neck", "cylinder", [rn, hn], (0, 0, z + hn)),
        part("cap", "cylinder", [rc, hc], (0, 0, z + 2 * hn + hc)),
    ]


def box(rng):
    return [part("body", "box", [lu(rng, 0.008, 0.12) for _ in range(3)])]


def flat_box(rng):
    a, b, c = lu(rng, 0.02, 0.15), lu(rng, 0.015, 0.1), lu(rng, 0.003, 0.02)
    return [part("body", "box", [a, b, c])]


def rod(rng):
    r, half = lu(rng, 0.004, 0.025), lu(rng, 0.04, 0.15)
    geom = "capsule" if rng.uniform() < 0.5 else "cylinder"
    return [part("body", geom, [r, half], (0, 0, r), LYING)]


def ball(rng):
    r = lu(rng, 0.012, 0.075)
    return [part("body", "sphere", [r], (0, 0, r))]


def ellipsoid(rng):
    a, b, c = lu(rng, 0.01, 0.09), lu(rng, 0.01, 0.06), lu(rng, 0.01, 0.06)
    return [part("body", "ellipsoid", [a, b, c], (0, 0, c))]


def mug(rng):
    r, h = lu(rng, 0.025, 0.055), lu(rng, 0.03, 0.07)
    t, reach = lu(rng, 0.004, 0.009), lu(rng, 0.012, 0.03)
    hh = h * rng.uniform(0.5, 0.8)
    x = r + reach
    arm = reach / 2 + t
    return [
        part("body", "cylinder", [r, h], (0, 0, h)),
        part("handle", "capsule", [t, hh], (x, 0, h)),
        part("handle_top", "capsule", [t, arm], (r + reach / 2, 0, h + hh), LYING),
        part("handle_bottom", "capsule", [t, arm], (r + reach / 2, 0, h - hh), LYING),
    ]


def tool(rng):
    """A handle lying on the table with a head at one end (hammer, brush, spatula, spoon)."""
    rh, lh = lu(rng, 0.006, 0.018), lu(rng, 0.04, 0.11)
    kind = int(rng.integers(3))
    if kind == 0:
        head = part("head", "box", [lu(rng, 0.01, 0.04), lu(rng, 0.02, 0.07), lu(rng, 0.008, 0.03)])
        hz = head["size"][2]
    elif kind == 1:
        rr = lu(rng, 0.015, 0.04)
        head = part("head", "cylinder", [rr, lu(rng, 0.01, 0.05)], quat=[0.707107, 0.707107, 0, 0])
        hz = rr
    else:
        size = [lu(rng, 0.015, 0.045), lu(rng, 0.012, 0.035), lu(rng, 0.005, 0.02)]
        head = part("head", "ellipsoid", size)
        hz = size[2]
    # both rest on the table (a thin handle under a tall head would tip the object over)
    head["pos"] = [round(lh + head["size"][0] * 0.8, 4), 0.0, round(hz, 4)]
    return [part("handle", "capsule", [rh, lh], (0, 0, rh), LYING), head]


def pan(rng):
    r, h = lu(rng, 0.05, 0.12), lu(rng, 0.01, 0.05)
    rh, lh = lu(rng, 0.007, 0.015), lu(rng, 0.04, 0.09)
    return [
        part("body", "cylinder", [r, h], (0, 0, h)),
        part("handle", "capsule", [rh, lh], (r + lh, 0, h), LYING),
    ]


def jar(rng):
    r, h = lu(rng, 0.025, 0.06), lu(rng, 0.025, 0.08)
    rl, hl = r + lu(rng, 0.001, 0.006), lu(rng, 0.004, 0.012)
    return [
        part("body", "cylinder", [r, h], (0, 0, h)),
        part("lid", "cylinder", [rl, hl], (0, 0, 2 * h + hl)),
    ]


def dumbbell(rng):
    rb, lb = lu(rng, 0.006, 0.018), lu(rng, 0.03, 0.09)
    re = lu(rng, max(0.015, rb * 1.5), 0.05)
    ends = "sphere" if rng.uniform() < 0.5 else "cylinder"
    size = [re] if ends == "sphere" else [re, lu(rng, 0.008, 0.03)]
    quat = None if ends == "sphere" else LYING
    return [
        part("bar", "capsule", [rb, lb], (0, 0, re), LYING),
        part("end_a", ends, size, (-lb, 0, re), quat),
        part("end_b", ends, size, (lb, 0, re), quat),
    ]


def plate(rng):
    r, h = lu(rng, 0.04, 0.14), lu(rng, 0.003, 0.015)
    return [part("body", "cylinder", [r, h], (0, 0, h))]


def stacked(rng):
    """A box base carrying a cylinder or a ball (a lamp, a pepper mill on a stand, a toy)."""
    a, b, c = lu(rng, 0.02, 0.08), lu(rng, 0.02, 0.08), lu(rng, 0.005, 0.03)
    top = int(rng.integers(2))
    if top == 0:
        r, h = lu(rng, 0.008, min(a, b)), lu(rng, 0.02, 0.1)
        upper = part("top", "cylinder", [r, h], (0, 0, 2 * c + h))
    else:
        r = lu(rng, 0.012, 0.06)
        upper = part("top", "sphere", [r], (0, 0, 2 * c + r))
    return [part("base", "box", [a, b, c], (0, 0, c)), upper]


def lying_can(rng):
    r, h = lu(rng, 0.015, 0.05), lu(rng, 0.03, 0.12)
    return [part("body", "cylinder", [r, h], (0, 0, r), LYING)]


FAMILIES = {
    f.__name__: f
    for f in (
        can,
        bottle,
        box,
        flat_box,
        rod,
        ball,
        ellipsoid,
        mug,
        tool,
        pan,
        jar,
        dumbbell,
        plate,
        stacked,
        lying_can,
    )
}


def volume(p: dict[str, Any]) -> float:
    s = p["size"]
    if p["geom"] == "box":
        return 8 * s[0] * s[1] * s[2]
    if p["geom"] == "sphere":
        return 4 / 3 * math.pi * s[0] ** 3
    if p["geom"] == "ellipsoid":
        return 4 / 3 * math.pi * s[0] * s[1] * s[2]
    if p["geom"] == "cylinder":
        return math.pi * s[0] ** 2 * 2 * s[1]
    return math.pi * s[0] ** 2 * 2 * s[1] + 4 / 3 * math.pi * s[0] ** 3  # capsule


def make(n: int, seed: int) -> list[dict[str, Any]]:
    rng = np.random.default_rng(seed)
    names = list(FAMILIES)
    objects = []
    for i in range(n):
        family = names[i % len(names)]  # every family equally often
        parts = FAMILIES[family](rng)
        colour = [round(float(v), 3) for v in rng.uniform(0.05, 0.95, 3)] + [1]
        for p in parts:
            p["rgba"] = list(colour)  # a copy each: no YAML anchors
            p["grasp_types"] = "auto"
        mass = sum(volume(p) for p in parts) * float(rng.uniform(300, 900))
        objects.append(
            {
                "name": f"shape_{i:03d}_{family}",
                "mass": round(min(max(mass, 0.01), 1.5), 3),
                "friction": round(float(rng.uniform(0.5, 1.0)), 2),
                "parts": parts,
            }
        )
    return objects


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    objects = make(args.n, args.seed)
    text = HEADER + yaml.safe_dump(
        {"version": 1, "objects": objects}, sort_keys=False, default_flow_style=None, width=100
    )
    args.out.write_text(text)
    # the labels the auto rule gives, per part (read back through the loader)
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parents[4]))
    from gtd.object_files import load_object_file

    counts: Counter[str] = Counter()
    for spec in load_object_file(args.out):
        for p in spec.parts:
            counts.update(p.grasp_types)
    print(f"{args.out}: {len(objects)} objects; parts per grasp type (auto): {dict(counts)}")


if __name__ == "__main__":
    main()
