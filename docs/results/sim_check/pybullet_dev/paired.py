"""Ours minus the baseline per column, with a 95 % cluster-bootstrap interval over objects (both
methods' trials of an object resampled together, as the trials share their scenes).

    python paired.py RUN  # prints the differences of success, success_strict, success_dgb
"""

import csv
import sys

import numpy as np
from scipy.stats import bootstrap

with open(f"{sys.argv[1]}/results.csv") as f:
    rows = list(csv.DictReader(f))
objects = sorted({r["object"] for r in rows})
print(f"{sys.argv[1]}: {len(objects)} objects, {len(rows) // 2} trials per method")
for key in ("success", "success_strict", "success_dgb"):
    hits = {
        m: np.array(
            [
                sum(int(r[key]) for r in rows if r["object"] == o and r["method"] == m)
                for o in objects
            ],
            dtype=float,
        )
        for m in ("prior", "baseline")
    }
    n = np.array(
        [sum(r["object"] == o and r["method"] == "prior" for r in rows) for o in objects],
        dtype=float,
    )

    def diff(a, b, c, axis=-1):
        return (a.sum(axis=axis) - b.sum(axis=axis)) / c.sum(axis=axis)

    res = bootstrap(
        (hits["prior"], hits["baseline"], n),
        diff,
        paired=True,
        vectorized=True,
        n_resamples=2000,
        method="percentile",
        random_state=0,
    )
    d = diff(hits["prior"], hits["baseline"], n)
    lo, hi = res.confidence_interval
    print(
        f"  {key:15s} ours {hits['prior'].sum() / n.sum():6.1%}  baseline "
        f"{hits['baseline'].sum() / n.sum():6.1%}  difference {100 * d:+5.1f} points "
        f"[{100 * lo:+.1f}, {100 * hi:+.1f}]"
    )
