"""The jaw hands' fresh development trials, planner-v9 against planner-v10 (README.md): ours'
held / strict / DexGraspBench / mean attempts per run and summed, and every trial whose outcome
changed.

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import FRESH_COLUMNS, FRESH_SEEDS, print_comparison

labels = ("`planner-v9`", "`planner-v10`")
for hand, title in (("gripper", "parallel gripper"), ("barrett", "Barrett-like hand")):
    print(f"\n## {title}\n")
    runs = tuple(f"{hand}_v10_{s}" for s in FRESH_SEEDS)
    olds = tuple(f"{hand}_v9_{s}" for s in FRESH_SEEDS)
    print_comparison(Path("."), labels, runs, before_runs=olds, header=FRESH_COLUMNS, hand=title)
