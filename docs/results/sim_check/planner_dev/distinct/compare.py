"""This stage's runs against `planner-v9` (the `roi_depth` stage's runs) on the same trials
(README.md): ours' held / strict / DexGraspBench / mean attempts per run and summed, and every
trial whose outcome changed, for the Shadow hand (oracle and the `sim` model), the gripper and
the Barrett-like hand (oracle).

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_both, print_comparison

labels = ("`planner-v9`", "no attempt twice")
print("## Shadow hand\n")
print_both(Path("../roi_depth"), labels)
for hand, title in (("gripper", "parallel gripper"), ("barrett", "Barrett-like hand")):
    print(f"\n## {title}\n")
    runs = tuple(f"{hand}_{s}" for s in ("s1", "s2", "pybullet_s5"))
    print_comparison(Path("../roi_depth"), labels, runs, hand=title)
