"""This stage's runs against `planner-v13` (the `clearance` stage's runs) on the same trials
(README.md): ours' held / strict / DexGraspBench / mean attempts per run and summed, and every
trial whose outcome changed, for the Shadow hand with the oracle and with the `sim` model, then
on the low parts of `../low_parts` (seeds 1 and 2).

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_stage

print_stage(Path("../clearance"), ("`planner-v13`", "wider opposed openings, with room"))
