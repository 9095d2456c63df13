"""This stage's runs against `planner-v7` on the same trials (README.md): ours' held / strict /
DexGraspBench / mean attempts per run and summed, and every trial whose outcome changed, with
the oracle prior and with the `sim` model; then the five scans before and after.

usage: python compare_before.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_both, print_scans

labels = ("before (`planner-v7`)", "after (fallback when stalled)")
print_both(Path("../power_above"), labels)
print_scans(labels, "scans_before", "scans_after")
