"""The Shadow test-object report rerun alone on the idle machine for its seconds: is every other
column of results.csv identical to the report's, and what are the plan times?

    python docs/results/sim_check/test_objects/shadow_seed100_idle_timing/check.py > .../check.txt
"""

import json
from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent
REPORT = HERE.parent / "shadow_seed100"

a = pd.read_csv(REPORT / "results.csv")
b = pd.read_csv(HERE / "results.csv")
t = [c for c in a.columns if "second" in c]
print(f"results.csv of shadow_seed100 (loaded) and of this run (idle): {len(a)} and {len(b)} rows;")
same = a.drop(columns=t).equals(b.drop(columns=t))
print(f"identical in every column but the seconds ({', '.join(t)}): {same}")
for name, folder in (("loaded", REPORT), ("idle", HERE)):
    tj = json.loads((folder / "timing.json").read_text())
    ours, base = tj["prior"], tj["baseline"]
    print(
        f"{name}: median seconds per plan ours {ours['seconds_per_plan_median']:.2f}, "
        f"baseline {base['seconds_per_plan_median']:.2f}; until the first held grasp ours "
        f"{ours['seconds_unranked_median']:.2f}, baseline {base['seconds_unranked_median']:.2f}"
    )
