"""This stage's runs against `planner-v6` on the same trials (README.md): ours' held / strict /
DexGraspBench / mean attempts per run and summed, and every trial whose outcome changed, with
the oracle prior and with the `sim` model.

usage: python compare_before.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_both

labels = ("before (`planner-v6`)", "after (power from above)")
print_both(Path("../section"), labels)
