"""This stage's runs against the code before it (README.md): ours' trials held / strict /
DexGraspBench and mean attempts, per run and summed.

usage: python summary.py > summary.md   (from this folder)
"""

import itertools
import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import counts, rows

TURNS = Path("../turns")
TABLES = {
    "Run 1, the low large-wrap meshes (pb_jenga, pb_785), oracle": (
        ["seed 6 (8)", "seed 7 (8)"],
        {
            "before (`planner-v3`)": ["before_s6", "before_s7"],
            "after": ["after_s6", "after_s7"],
        },
    ),
    "Run 2, the 122 development trials, oracle": (
        ["tune, seed 1 (18)", "tune, seed 2 (18)", "43 meshes, seed 5 (86)"],
        {
            "before (`planner-v3`: stage 4 of ../turns)": [
                TURNS / "shadow_fb_s1",
                TURNS / "shadow_fb_s2",
                TURNS / "pybullet_fb_s5",
            ],
            "after": ["dev_s1", "dev_s2", "dev_pybullet_s5"],
        },
    ),
    "Run 3, the 122 development trials, the `sim` model (its sha256 in command.txt)": (
        ["tune, seed 1 (18)", "tune, seed 2 (18)", "43 meshes, seed 5 (86)"],
        {
            "before (`planner-v3`)": [
                "model_before_s1",
                "model_before_s2",
                "model_before_pybullet_s5",
            ],
            "after": ["model_s1", "model_s2", "model_pybullet_s5"],
        },
    ),
}


print("Ours, Shadow hand: trials held / strict / DexGraspBench (counts) and mean attempts")
print("(all trials); the baseline's row is from the same runs as `after`.")
for title, (columns, runs) in TABLES.items():
    if not all(Path(f, "results.csv").exists() for f in runs["after"]):
        continue
    print(f"\n{title}\n")
    print("| code | " + " | ".join(columns) + " | all |")
    print("|---" * (len(columns) + 2) + "|")
    for name, folders in {**runs, "baseline": runs["after"]}.items():
        method = "baseline" if name == "baseline" else "prior"
        got = [rows(f, method) for f in folders]
        print(
            f"| {name} | "
            + " | ".join(counts(r) for r in [*got, list(itertools.chain(*got))])
            + " |"
        )
