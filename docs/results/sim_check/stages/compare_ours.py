"""Ours' rows of two sim-check output trees: every column of BEFORE (wall times aside) equal in
AFTER; the baseline's rows counted apart (the palm shift changes the Shadow baseline).

    python compare_ours.py BEFORE_ROOT AFTER_ROOT
"""

import csv
import sys
from pathlib import Path

TIME = {"seconds", "seconds_per_attempt", "vision_seconds", "seconds_first"}
a, b = Path(sys.argv[1]), Path(sys.argv[2])
bad = 0
for ra in sorted(a.rglob("results.csv")):
    rows_a = list(csv.DictReader((ra).open(newline="")))
    rows_b = list(csv.DictReader((b / ra.relative_to(a)).open(newline="")))
    for method in ("prior", "baseline"):
        sa = [r for r in rows_a if r["method"] == method]
        sb = [r for r in rows_b if r["method"] == method]
        same = sum(
            {k: v for k, v in x.items() if k not in TIME} == {k: y[k] for k in x if k not in TIME}
            for x, y in zip(sa, sb, strict=True)
        )
        print(f"{ra.relative_to(a)} {method}: {same} of {len(sa)} rows the same")
        bad += method == "prior" and same != len(sa)
sys.exit(1 if bad else 0)
