"""Ours minus the baseline per column, with a 95 % cluster-bootstrap interval over objects (both
sides' trials of an object resampled together, as the trials share their scenes).

    python paired.py RUN              # ours against the baseline of the same run
    python paired.py RUN OTHER_RUN    # ours of RUN against ours of OTHER_RUN (same scenes)
"""

import csv
import sys

import numpy as np
from scipy.stats import bootstrap


def read(run: str) -> list[dict[str, str]]:
    with open(f"{run}/results.csv") as f:
        return list(csv.DictReader(f))


def per_object(rows: list[dict[str, str]], method: str, key: str, objects: list[str]) -> np.ndarray:
    return np.array(
        [
            sum(int(r[key]) for r in rows if r["object"] == o and r["method"] == method)
            for o in objects
        ],
        dtype=float,
    )


def diff(a: np.ndarray, b: np.ndarray, n: np.ndarray, axis: int = -1) -> np.ndarray:
    return (a.sum(axis=axis) - b.sum(axis=axis)) / n.sum(axis=axis)


run = sys.argv[1]
rows = read(run)
other = (
    (read(sys.argv[2]), "prior", sys.argv[2])
    if len(sys.argv) > 2
    else (rows, "baseline", "baseline")
)
objects = sorted({r["object"] for r in rows})
assert objects == sorted({r["object"] for r in other[0]}), "the runs hold other objects"
n = np.array(
    [sum(r["object"] == o and r["method"] == "prior" for r in rows) for o in objects], dtype=float
)
print(f"{run} (ours) against {other[2]}: {len(objects)} objects, {int(n.sum())} trials each")
for key in ("success", "success_strict", "success_dgb"):
    a, b = per_object(rows, "prior", key, objects), per_object(other[0], other[1], key, objects)
    res = bootstrap(
        (a, b, n),
        diff,
        paired=True,
        vectorized=True,
        n_resamples=2000,
        method="percentile",
        random_state=0,
    )
    lo, hi = res.confidence_interval
    print(
        f"  {key:15s} ours {a.sum() / n.sum():6.1%}  other {b.sum() / n.sum():6.1%}  "
        f"difference {100 * diff(a, b, n):+5.1f} points [{100 * lo:+.1f}, {100 * hi:+.1f}]"
    )
