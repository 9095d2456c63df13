"""The low-parts probe's table from its runs' results.csv (ours and the baseline per run).

python docs/results/sim_check/planner_dev/low_parts/summary.py > .../low_parts/summary.md
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent
RUNS = {
    "base_s1": "as it is, seed 1",
    "base_s2": "as it is, seed 2",
    "friction05_s1": "every friction 0.5, seed 1",
    "mass005_s1": "every mass 0.05 kg, seed 1",
    "x_s1": "turn: palm x across the part, seed 1",
    "half_s1": "turn: half way, seed 1",
    "half_s2": "turn: half way, seed 2",
    "opposed_s1": "precision's thumb opposed, seed 1",
}

print("| run | method | held | strict | DexGraspBench | mean attempts |")
print("|---|---|---:|---:|---:|---:|")
for run, label in RUNS.items():
    rows = pd.read_csv(HERE / run / "results.csv")
    for method, name in (("prior", "ours"), ("baseline", "baseline")):
        r = rows[rows.method == method]
        print(
            f"| {label} | {name} | {r.success.sum()} / {len(r)} | {r.success_strict.sum()} | "
            f"{r.success_dgb.sum()} | {r.attempts.mean():.2f} |"
        )

TOTALS = {"as it is": ("base_s1", "base_s2"), "turn: half way": ("half_s1", "half_s2")}
print()
print("| both seeds | method | held | strict | DexGraspBench | mean attempts |")
print("|---|---|---:|---:|---:|---:|")
for label, runs in TOTALS.items():
    rows = pd.concat([pd.read_csv(HERE / run / "results.csv") for run in runs])
    for method, name in (("prior", "ours"), ("baseline", "baseline")):
        r = rows[rows.method == method]
        print(
            f"| {label} | {name} | {r.success.sum()} / {len(r)} | {r.success_strict.sum()} | "
            f"{r.success_dgb.sum()} | {r.attempts.mean():.2f} |"
        )

# the development meshes as low and wide (objects.txt: "name x x y x z ..." in cm), from the
# `distinct` stage's runs of them (planner-v10, seed 5, friction 0.5, the object files' default)
SIZES = HERE.parents[2] / "objects" / "import_meshes" / "objects.txt"
low = set()
for line in SIZES.read_text().splitlines():
    f = line.split()
    if len(f) > 5 and f[2] == "x" and f[4] == "x":
        x, y, z = float(f[1]), float(f[3]), float(f[5])
        if z <= 4.5 and min(x, y) >= 4.0:
            low.add(f[0])
rows = pd.read_csv(HERE.parent / "distinct" / "dev_pybullet_s5" / "results.csv")
rows = rows[rows.object.isin(low)]
print()
print(
    f"The {rows.object.nunique()} development meshes at most 4.5 cm tall and at least 4 cm wide "
    "(`../distinct/dev_pybullet_s5`, friction 0.5):"
)
print()
print("| method | held | strict | DexGraspBench | mean attempts |")
print("|---|---:|---:|---:|---:|")
for method, name in (("prior", "ours"), ("baseline", "baseline")):
    r = rows[rows.method == method]
    print(
        f"| {name} | {r.success.sum()} / {len(r)} | {r.success_strict.sum()} | "
        f"{r.success_dgb.sum()} | {r.attempts.mean():.2f} |"
    )

# per object: the opposed thumb against the code as it is, seed 1
base = pd.read_csv(HERE / "base_s1" / "results.csv")
opposed = pd.read_csv(HERE / "opposed_s1" / "results.csv")
print()
print("Seed 1, ours per object: held / strict, as it is and with the precision thumb opposed:")
print()
print("| object | as it is | thumb opposed |")
print("|---|---:|---:|")
for name in sorted(base.object.unique()):
    a = base[(base.method == "prior") & (base.object == name)]
    b = opposed[(opposed.method == "prior") & (opposed.object == name)]
    print(
        f"| {name} | {a.success.sum()} / {a.success_strict.sum()} | "
        f"{b.success.sum()} / {b.success_strict.sum()} |"
    )
