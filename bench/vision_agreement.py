"""Summaries of `gtd-sim-check --vision-only` outputs, with the oracle's exact ties made explicit.

    python bench/vision_agreement.py RUN/vision.csv [RUN2/vision.csv ...]

The oracle's s* is the argmax of the mean ground-truth map in the ROI, ties going to the lower
index. For objects whose parts carry two types on exactly the same pixels (in `gtd.objects`, the
apple's and the orange's bodies are power and precision, and nothing else on them is either),
the oracle's scores of those types are equal in every frame, so "power" is a tie-break, not a
finding. Per file this prints the strict agreement (as `--vision-only` reports it), the agreement
counting any of the oracle's tied types as agreeing, p' within 20 mm and the median point error.
"""

from __future__ import annotations

import csv
import math
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from gtd.objects import OBJECTS
from gtd.taxonomy import GRASP_TYPES


def tied_types(obj: str) -> set[str]:
    """Grasp types that cover exactly the same parts of `obj` as another type: their ground-truth
    pixels, hence the oracle's scores, are equal in every frame (empty if none)."""
    spec = OBJECTS[obj]
    parts_of = {t: frozenset(p.name for p in spec.parts if t in p.grasp_types) for t in GRASP_TYPES}
    groups: dict[frozenset[str], set[str]] = {}
    for t, parts in parts_of.items():
        if parts:
            groups.setdefault(parts, set()).add(t)
    return set().union(*(g for g in groups.values() if len(g) > 1)) if groups else set()


def main() -> int:
    for name in sys.argv[1:]:
        with open(name, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        strict = sum(r["grasp_type"] == r["oracle_grasp_type"] for r in rows)
        tie = 0
        for r in rows:
            ties = tied_types(r["object"])
            same = r["grasp_type"] == r["oracle_grasp_type"]
            tie += same or (r["oracle_grasp_type"] in ties and r["grasp_type"] in ties)
        errs = [float(r["point_error_mm"]) for r in rows if r["point_error_mm"]]
        within = sum(e <= 20 for e in errs)
        n = len(rows)
        med = statistics.median(errs) if errs else math.nan
        print(
            f"{name}: {n} frames; s* agreement {100 * strict / n:.1f} % strict, "
            f"{100 * tie / n:.1f} % counting the oracle's exact ties; p' within 20 mm "
            f"{100 * within / max(1, len(errs)):.1f} %, median {med:.1f} mm"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
