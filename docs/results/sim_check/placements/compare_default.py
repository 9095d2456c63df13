"""Compare two default_subset.sh output roots: rows equal in all but the wall-time columns.

usage: python compare_default.py BEFORE_ROOT AFTER_ROOT
"""

import csv
import sys

T = {"seconds", "seconds_per_attempt", "vision_seconds", "seconds_first"}
ok = True
for sub in ("shadow", "clutter"):
    a = list(csv.DictReader(open(f"{sys.argv[1]}/{sub}/results.csv")))
    b = list(csv.DictReader(open(f"{sys.argv[2]}/{sub}/results.csv")))
    ha = open(f"{sys.argv[1]}/{sub}/results.csv").readline()
    hb = open(f"{sys.argv[2]}/{sub}/results.csv").readline()
    same = (
        ha == hb
        and len(a) == len(b)
        and all(
            {k: v for k, v in x.items() if k not in T} == {k: v for k, v in y.items() if k not in T}
            for x, y in zip(a, b)
        )
    )
    print(sub, len(a), "rows", "identical (wall-time columns aside)" if same else "DIFFER")
    ok &= same
print("OK" if ok else "FAIL")
