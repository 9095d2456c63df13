"""This check's runs (README.md): ours' held / strict / DexGraspBench / mean attempts under
`planner-v12` and `planner-v15` on the fresh development trials, and every trial whose outcome
changed.

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import FRESH_COLUMNS, print_comparison

labels = ("`planner-v12`", "`planner-v15`")
seeds = ("s3", "s4", "pybullet_s6")
print("## Shadow hand, 122 fresh development trials\n")
print_comparison(
    Path("."),
    labels,
    tuple(f"v15_dev_{s}" for s in seeds),
    before_runs=tuple(f"v12_dev_{s}" for s in seeds),
    header=FRESH_COLUMNS,
)
print("\n## The generated low parts, seeds 3 and 4\n")
print_comparison(
    Path("."),
    labels,
    ("v15_low_s3", "v15_low_s4"),
    before_runs=("v12_low_s3", "v12_low_s4"),
    header="| code | low parts, seed 3 (20) | low parts, seed 4 (20) | all 40 |",
)
