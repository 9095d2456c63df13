"""`planner-v7` against `planner-v6` on the fresh development trials (README.md): ours' held /
strict / DexGraspBench / mean attempts per run and summed, and every trial whose outcome
changed, with the oracle prior and with the `sim` model.

usage: python compare_before.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import FRESH_COLUMNS, FRESH_SEEDS, print_both

LABELS = ("`planner-v6`", "`planner-v7` (power from above)")
print_both(
    Path("../model_masks_fresh"),
    LABELS,
    seeds=FRESH_SEEDS,
    before_prefix="before_",
    header=FRESH_COLUMNS,
)
