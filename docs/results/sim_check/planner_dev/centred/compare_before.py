"""This stage's runs against `planner-v4` on the same trials (README.md): ours' held / strict /
DexGraspBench / mean attempts per run and summed, and every trial whose outcome changed.

usage: python compare_before.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_comparison

print_comparison(Path("../low_wraps"), ("before (`planner-v4`)", "after (centred)"))
