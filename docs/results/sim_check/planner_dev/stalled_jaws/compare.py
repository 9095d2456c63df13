"""The jaw hands' development trials, planner-v7 against planner-v8 (README.md): ours' held /
strict / DexGraspBench / mean attempts per run and summed, and every trial whose outcome changed.

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_comparison

labels = ("`planner-v7`", "`planner-v8`")
for hand, title in (("gripper", "parallel gripper"), ("barrett", "Barrett-like hand")):
    print(f"\n## {title}\n")
    runs = tuple(f"{hand}_v8_{s}" for s in ("s1", "s2", "pybullet_s5"))
    olds = tuple(f"{hand}_v7_{s}" for s in ("s1", "s2", "pybullet_s5"))
    print_comparison(Path("."), labels, runs, before_runs=olds, hand=title)
