"""Compare two default_subset.sh output roots: rows equal in all but the wall-time columns.

usage: python compare_default.py BEFORE_ROOT AFTER_ROOT
"""

import csv
import sys
from pathlib import Path

WALL = {"seconds", "seconds_per_attempt", "vision_seconds", "seconds_first"}


def rows(root: str, sub: str) -> tuple[str, list[dict[str, str]]]:
    text = (Path(root) / sub / "results.csv").read_text()
    kept = [
        {k: v for k, v in r.items() if k not in WALL} for r in csv.DictReader(text.splitlines())
    ]
    return text.splitlines()[0], kept


ok = True
for sub in ("shadow", "clutter"):
    (ha, a), (hb, b) = rows(sys.argv[1], sub), rows(sys.argv[2], sub)
    same = ha == hb and a == b
    print(sub, len(a), "rows", "identical (wall-time columns aside)" if same else "DIFFER")
    ok &= same
print("OK" if ok else "FAIL")
