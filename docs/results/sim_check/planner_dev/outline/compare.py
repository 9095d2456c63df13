"""This stage's runs against `planner-v11` (the `opposed` stage's runs) on the same trials
(README.md): ours' held / strict / DexGraspBench / mean attempts per run and summed, and every
trial whose outcome changed, for the Shadow hand with the oracle and with the `sim` model, then
on the low parts of `../low_parts` (seeds 1 and 2).

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_stage

print_stage(Path("../opposed"), ("`planner-v11`", "the outline fits too"))
