"""Reachability of `--placement table`'s area: one Shadow trial (oracle prior, ours and the
baseline) with the object at each corner of `TABLE_AREA`, camera and light as a table trial.

usage: PYTHONPATH=. python docs/results/sim_check/placements/corners.py > corners.txt
"""

import itertools
import sys

import sim_check.spec
import sim_check.trial as trial
from sim_check.grasp.search import Budget
from sim_check.spec import TABLE_AREA, TrialSpec, object_names, placement

object_names("tune")  # registers the tune objects' file
OBJECTS = sys.argv[1:] or ["tomato_soup_can", "pear"]
print("object corner_x corner_y method success strict attempts cause")
for obj, (x, y) in itertools.product(OBJECTS, itertools.product(*TABLE_AREA)):
    yaw = placement(7, obj, 0, kind="table")[1]

    def at_corner(seed, name, t, *, kind="centre", xy=(x, y), yaw=yaw, obj=obj):
        return (xy, yaw) if name == obj else placement(seed, name, t, kind=kind)

    trial.placement = sim_check.spec.placement = at_corner  # the scene and the view's aim
    spec = TrialSpec("shadow", obj, 0, 7, True, None, Budget(10, 3), None, 320, 240)
    spec = TrialSpec(**{**spec.__dict__, "placement": "table"})
    for row in trial.run_trial(spec).rows():
        print(
            obj,
            x,
            y,
            row["method"],
            row["success"],
            row["success_strict"],
            row["attempts"],
            row["cause"],
            flush=True,
        )
