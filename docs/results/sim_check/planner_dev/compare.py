"""Ours against the baseline per results folder: success, strict, success_dgb (% of trials),
mean attempts and the median seconds per plan, from each folder's results.csv.

usage: python compare.py RUN_DIR [RUN_DIR ...]
"""

import csv
import statistics
import sys
from pathlib import Path

for folder in sys.argv[1:]:
    with open(Path(folder) / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    print(folder)
    for method in ("prior", "baseline"):
        rs = [r for r in rows if r["method"] == method]
        if not rs:
            continue

        def pct(key: str, rs: list[dict[str, str]] = rs) -> float:
            return 100 * sum(int(r[key]) for r in rs) / len(rs)

        print(
            f"  {'ours' if method == 'prior' else 'baseline':8s} trials {len(rs):3d}"
            f"  success {pct('success'):5.1f}  strict {pct('success_strict'):5.1f}"
            f"  dgb {pct('success_dgb'):5.1f}"
            f"  attempts {statistics.mean(int(r['attempts']) for r in rs):5.1f}"
            f"  median s/plan {statistics.median(float(r['seconds']) for r in rs):6.2f}"
        )
    objects = sorted({r["object"] for r in rows})
    for obj in objects:
        cells = []
        for method in ("prior", "baseline"):
            rs = [r for r in rows if r["method"] == method and r["object"] == obj]
            cells.append(
                f"{sum(int(r['success']) for r in rs)}/{len(rs)}"
                f" ({statistics.mean(int(r['attempts']) for r in rs):.1f})"
            )
        print(f"    {obj:16s} ours {cells[0]:12s} baseline {cells[1]}")
