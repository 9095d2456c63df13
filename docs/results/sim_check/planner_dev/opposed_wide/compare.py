"""This stage's runs against `planner-v11` (the `opposed` stage's runs) on the same trials
(README.md): ours' held / strict / DexGraspBench / mean attempts on the low parts of
`../low_parts` (seeds 1 and 2), per run and summed, and every trial whose outcome changed.

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_comparison

labels = ("`planner-v11`", "wider openings")
print("## The generated low parts, Shadow hand (part of the rule)\n")
print_comparison(
    Path("../opposed"),
    labels,
    ("low_s1", "low_s2"),
    before_runs=("low_s1", "low_s2"),
    header="| code | low parts, seed 1 (20) | low parts, seed 2 (20) | all 40 |",
)
