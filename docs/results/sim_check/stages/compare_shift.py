"""The baseline's palm shift, measured on development seeds 1-3 (Shadow, oracle, 3 trials per
object): ours' rows must be unchanged (wall times aside), the baseline's rates before and after.

    python compare_shift.py BEFORE_ROOT AFTER_ROOT    # each holds seed1/ seed2/ seed3/
"""

import csv
import sys
from pathlib import Path

TIME = {"seconds", "seconds_per_attempt", "vision_seconds", "seconds_first"}


def rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def rates(sel: list[dict[str, str]]) -> str:
    n = len(sel)
    ok = sum(int(r["success"]) for r in sel)
    strict = sum(int(r["success_strict"]) for r in sel)
    att = [int(r["attempts"]) for r in sel if int(r["success"])]
    mean = sum(att) / len(att) if att else float("nan")
    return f"success {ok}/{n} ({100 * ok / n:.1f} %), strict {strict}/{n}, attempts {mean:.1f}"


before_root, after_root = Path(sys.argv[1]), Path(sys.argv[2])
all_b: list[dict[str, str]] = []
all_a: list[dict[str, str]] = []
for seed in ("seed1", "seed2", "seed3"):
    b, a = rows(before_root / seed / "results.csv"), rows(after_root / seed / "results.csv")
    same = [
        {k: v for k, v in rb.items() if k not in TIME} == {k: ra[k] for k in rb if k not in TIME}
        for rb, ra in zip(b, a, strict=True)
        if rb["method"] == "prior"
    ]
    print(f"{seed}: ours' rows unchanged (wall times aside): {sum(same)} of {len(same)}")
    for method in ("baseline",):
        print(f"  {method} before: {rates([r for r in b if r['method'] == method])}")
        print(f"  {method} after:  {rates([r for r in a if r['method'] == method])}")
    all_b += b
    all_a += a
print("seeds 1-3, baseline before:", rates([r for r in all_b if r["method"] == "baseline"]))
print("seeds 1-3, baseline after: ", rates([r for r in all_a if r["method"] == "baseline"]))
dgb = [r for r in all_a if "success_dgb" in r]
for method in ("prior", "baseline"):
    sel = [r for r in dgb if r["method"] == method]
    print(f"seeds 1-3, {method} success_dgb: {sum(int(r['success_dgb']) for r in sel)}/{len(sel)}")
