"""Whether two runs' results.csv agree in every column but the seconds, and their median plans.

python check.py shadow_s5 shadow_s5_idle_timing
"""

import csv
import json
import sys

TIMES = {"seconds", "seconds_per_attempt", "vision_seconds", "seconds_first"}


def rows(run: str) -> list[dict[str, str]]:
    with open(f"{run}/results.csv") as f:
        return sorted(csv.DictReader(f), key=lambda r: (r["method"], r["object"], int(r["trial"])))


a, b = rows(sys.argv[1]), rows(sys.argv[2])
differ = [
    (ra["method"], ra["object"], ra["trial"], k)
    for ra, rb in zip(a, b, strict=True)
    for k in ra
    if k not in TIMES and ra[k] != rb[k]
]
print(f"{len(a)} rows; columns other than the seconds differ in {len(differ)} places {differ[:5]}")
for run in sys.argv[1:]:
    with open(f"{run}/timing.json") as f:
        t = json.load(f)
    print(
        f"{run}: median s/plan ours {t['prior']['seconds_per_plan_median']:.2f}, "
        f"baseline {t['baseline']['seconds_per_plan_median']:.2f}"
    )
