"""This stage's runs, the two changes against `planner-v6` on fresh development trials
(README.md): ours' held / strict / DexGraspBench / mean attempts per run and summed, and every
trial whose outcome changed, with the oracle prior and with the `sim` model.

usage: python compare_before.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import FRESH_COLUMNS, FRESH_SEEDS, print_both

LABELS = ("before (`planner-v6`)", "after (masks above the table, wide parts)")
print_both(
    Path("."),
    LABELS,
    seeds=FRESH_SEEDS,
    before_prefix="before_",
    header=FRESH_COLUMNS,
)
