"""This stage's runs against `planner-v11` (the `opposed` stage's runs) on the same trials
(README.md): ours' held / strict / DexGraspBench / mean attempts on the low parts of
`../low_parts` (seeds 1 and 2), per run and summed, and every trial whose outcome changed.

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_low_parts

labels = ("`planner-v11`", "wider openings")
print("## The generated low parts, Shadow hand (part of the rule)\n")
print_low_parts(Path("../opposed"), labels)
