"""This stage's runs against `planner-v10` (the `distinct` stage's runs) on the same trials
(README.md): ours' held / strict / DexGraspBench / mean attempts per run and summed, and every
trial whose outcome changed, for the Shadow hand with the oracle and with the `sim` model; then
the low parts of `../low_parts` (seeds 1 and 2) against that probe's runs of the same trials, and
the jaw hands' tune trials of seed 1 against the `distinct` stage's.

usage: python compare.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_both, print_comparison, print_low_parts

labels = ("`planner-v10`", "opposed thumb")
print("## Shadow hand\n")
print_both(Path("../distinct"), labels)
print("\n## The generated low parts (seen before the rule was written; not part of it)\n")
print_low_parts(Path("../low_parts"), labels, before_runs=("base_s1", "base_s2"))
for hand, title in (("gripper", "parallel gripper"), ("barrett", "Barrett-like hand")):
    print(f"\n## {title}, tune objects, seed 1 (the rule does not act on it)\n")
    print_comparison(
        Path("../distinct"),
        labels,
        (f"{hand}_s1",),
        header="| code | tune, seed 1 (18) | all 18 |",
        hand=title,
    )
