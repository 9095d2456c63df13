"""The report runs here against an earlier tag's, trial by trial: every column of results.csv but
the seconds. usage: python same_trials.py REF > same_trials.txt  (REF: a git ref whose tree
still holds the earlier runs; from this folder)"""

import csv
import io
import subprocess
import sys

RUNS = ("shadow_seed100", "shadow_model_seed100", "barrett_seed100", "gripper_seed100")
RUNS += ("clutter_given_seed100", "clutter_none_seed100")
ref = sys.argv[1]
print(f"trials whose columns other than seconds differ from the runs at {ref}")
for run in RUNS:
    path = f"docs/results/sim_check/test_objects/{run}/results.csv"
    shown = subprocess.run(
        ["git", "show", f"{ref}:{path}"], capture_output=True, text=True, check=True
    )
    old = list(csv.DictReader(io.StringIO(shown.stdout)))
    with open(f"{run}/results.csv", newline="") as f:
        new = list(csv.DictReader(f))
    keys = [k for k in old[0] if not k.startswith("seconds") and k != "vision_seconds"]
    changed = [n for o, n in zip(old, new, strict=True) if any(o[k] != n[k] for k in keys)]
    print(f"{run}: {len(changed)} of {len(new)} rows")
