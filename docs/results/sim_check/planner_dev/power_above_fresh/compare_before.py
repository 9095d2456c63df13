"""`planner-v7` against `planner-v6` on the fresh development trials (README.md): ours' held /
strict / DexGraspBench / mean attempts per run and summed, and every trial whose outcome
changed, with the oracle prior and with the `sim` model.

usage: python compare_before.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import print_both

HEADER = "| code | tune, seed 3 (18) | tune, seed 4 (18) | 43 meshes, seed 6 (86) | all 122 |"
LABELS = ("`planner-v6`", "`planner-v7` (power from above)")
print_both(
    Path("../model_masks_fresh"),
    LABELS,
    seeds=("s3", "s4", "pybullet_s6"),
    before_prefix="before_",
    header=HEADER,
)
