"""This stage's runs against `planner-v4` on the same trials (README.md): ours' held / strict /
DexGraspBench / mean attempts per run and summed, and every trial whose outcome changed.

usage: python compare_before.py > summary.md   (from this folder)
"""

import csv
import itertools
from pathlib import Path

BEFORE = Path("../low_wraps")
RUNS = ["dev_s1", "dev_s2", "dev_pybullet_s5"]
COLUMNS = ("success", "success_strict", "success_dgb", "attempts")


def ours(folder: Path | str) -> dict[tuple[str, str], dict[str, str]]:
    with open(Path(folder) / "results.csv", newline="") as f:
        return {(r["object"], r["trial"]): r for r in csv.DictReader(f) if r["method"] == "prior"}


def counts(rows: list[dict[str, str]]) -> str:
    held, strict, dgb = (sum(int(r[c]) for r in rows) for c in COLUMNS[:3])
    return f"{held} / {strict} / {dgb} / {sum(int(r['attempts']) for r in rows) / len(rows):.2f}"


before = [ours(BEFORE / run) for run in RUNS]
after = [ours(run) for run in RUNS]
print("Ours, Shadow hand, oracle: held / strict / DexGraspBench (counts) and mean attempts\n")
print("| code | tune, seed 1 (18) | tune, seed 2 (18) | 43 meshes, seed 5 (86) | all 122 |")
print("|---|---|---|---|---|")
for name, runs in (("before (`planner-v4`)", before), ("after (centred)", after)):
    rows = [list(r.values()) for r in runs]
    cells = [counts(r) for r in [*rows, list(itertools.chain(*rows))]]
    print(f"| {name} | " + " | ".join(cells) + " |")
print("\nTrials whose outcome changed (held, strict, DexGraspBench, attempts: before -> after):\n")
for run, b, a in zip(RUNS, before, after, strict=True):
    for key in a:
        old, new = (tuple(x[key][c] for c in COLUMNS) for x in (b, a))
        if old != new:
            print(f"- {run} {key[0]} trial {key[1]}: {', '.join(old)} -> {', '.join(new)}")
