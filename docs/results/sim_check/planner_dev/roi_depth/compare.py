"""This stage's runs against `planner-v8` on the same frames and trials (README.md): the frames
whose ROI misses the object, then ours' held / strict / DexGraspBench / mean attempts per run and
summed, and every trial whose outcome changed, for the Shadow hand (oracle and the `sim` model),
the gripper and the Barrett-like hand (oracle); then the scans.

usage: python compare.py > summary.md   (from this folder)
"""

import re
import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_both, print_comparison, print_scans

labels = ("`planner-v8`", "the ROI mask")
print("## Frames whose ROI misses the object (`probe.py`)\n")
print("| frames | `planner-v8` | the ROI mask |\n|---|---:|---:|")
for kind in ("tune", "scans", "pybullet"):
    cells = []
    for when in ("before", "after"):
        text = Path(f"{when}_{kind}.txt").read_text()
        pairs = [tuple(map(int, m)) for m in re.findall(r": (\d+) of (\d+) frames miss", text)]
        cells.append(f"{sum(p[0] for p in pairs)} of {sum(p[1] for p in pairs)}")
    print(f"| {kind} | {cells[0]} | {cells[1]} |")
print("\n## Shadow hand\n")
print_both(Path("../stalled"), labels)
for hand, title in (("gripper", "parallel gripper"), ("barrett", "Barrett-like hand")):
    print(f"\n## {title}\n")
    runs = tuple(f"{hand}_{s}" for s in ("s1", "s2", "pybullet_s5"))
    olds = tuple(f"{hand}_v8_{s}" for s in ("s1", "s2", "pybullet_s5"))
    print_comparison(Path("../stalled_jaws"), labels, runs, before_runs=olds, hand=title)
print_scans(labels, "../stalled/scans_after", "scans")
