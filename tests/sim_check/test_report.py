"""Table 2 arithmetic: summaries, Wilson intervals, timing, seed kinds."""

import numpy as np
import pytest

from sim_check.report import object_interval, summarise, table2_markdown, timing, wilson
from sim_check.spec import seed_kind


def _row(method, obj, trial, success, attempts, **kw):
    row = {
        "method": method,
        "object": obj,
        "trial": trial,
        "success": success,
        "attempts": attempts,
        "attempts_total": attempts,
        "checks": 0,
        "seconds": 1.0,
        "success_strict": 0,
        "first_strict": "",
        "ranked_changed": "",
    }
    return {**row, **kw}


def test_summary_and_table_follow_the_rows():
    rows = [
        _row(
            "prior",
            "apple",
            0,
            1,
            2,
            seconds=1.0,
            success_strict=1,
            first_strict=0,
            ranked_changed=1,
            attempts_total=5,
            checks=4,
        ),
        _row("prior", "apple", 1, 0, 40, seconds=3.0, attempts_total=40, checks=10),
        _row("baseline", "apple", 0, 1, 10, seconds=2.0, first_strict=0, ranked_changed=0),
        _row(
            "baseline",
            "apple",
            1,
            1,
            20,
            seconds=4.0,
            success_strict=1,
            first_strict=1,
            ranked_changed=0,
        ),
    ]
    s = summarise(rows, ["apple"])
    p, b = s["prior"]["apple"], s["baseline"]["mean"]
    assert p["success"] == 0.5 and p["success_strict"] == 0.5 and p["first_strict"] == 0.0
    assert p["attempts_success"] == 2.0 and p["attempts_all"] == 21.0
    assert p["attempts_total"] == 22.5 and p["checks"] == 7.0 and p["ranked_changed"] == 1.0
    assert b["attempts_success"] == 15.0 and b["seconds"] == 3.0 and b["ranked_changed"] == 0.0
    assert b["success"] == 1.0 and b["success_strict"] == 0.5 and b["first_strict"] == 0.5
    assert p["success_ci95"] == pytest.approx([0.0945, 0.9055], abs=1e-4)  # Wilson, 1 of 2
    assert b["success_ci95"] == pytest.approx([0.3424, 1.0], abs=1e-4)  # 2 of 2
    table = table2_markdown(s, hand="shadow", prior="oracle", seed=3, n_feasible=3)
    assert (
        "| apple | 2 | 50.0 % [9, 91] | 100.0 % [34, 100] | 50.0 % [9, 91] | 50.0 % [9, 91] "
        in table
    )
    assert "| 2.0 / 21.0 | 15.0 / 15.0 | 2.0 | 3.0 |" in table
    assert "| ours | 1 of 2 | 100.0 % | 0.0 % | 50.0 % | 22.5 | 7.0 |" in table
    assert "seed 3 (development seed)" in table and "3 held grasp(s)" in table
    assert np.isnan(summarise(rows[1:2], ["apple"])["prior"]["apple"]["attempts_success"])
    with pytest.raises(KeyError):
        summarise([{"object": "apple"}], ["apple"])


def test_timing_reports_the_median_time_to_the_first_feasible_grasp_of_the_plans_that_found_one():
    rows = [
        _row("prior", "apple", 0, 1, 2, seconds=3.0, seconds_per_attempt=0.5, seconds_first=0.4),
        _row("prior", "apple", 1, 1, 5, seconds=5.0, seconds_per_attempt=0.5, seconds_first=2.0),
        _row("prior", "apple", 2, 1, 3, seconds=4.0, seconds_per_attempt=0.5, seconds_first=0.8),
        _row("prior", "apple", 3, 0, 40, seconds=9.0, seconds_per_attempt=0.2, seconds_first=""),
        _row("baseline", "apple", 0, 0, 40, seconds=8.0, seconds_per_attempt=0.2),
    ]
    rows[3]["vision_seconds"] = 1.0
    t = timing(rows)
    assert t["prior"]["seconds_first_median"] == 0.8 and t["prior"]["seconds_first_plans"] == 3
    # over every trial, the failed one counting its whole search (vision apart): 0.4 0.8 2.0 8.0
    assert t["prior"]["seconds_unranked_median"] == pytest.approx(1.4)
    assert t["prior"]["seconds_per_plan_median"] == 4.5
    # rows written before the column existed have no time to the first grasp
    assert "seconds_first_median" not in t["baseline"]


def test_wilson_interval_and_seed_kinds():
    lo, hi = wilson(7, 10)
    assert (round(lo, 4), round(hi, 4)) == (0.3968, 0.8922)
    assert wilson(0, 10)[0] == 0.0 and wilson(10, 10)[1] == pytest.approx(1.0)
    assert [seed_kind(s) for s in (0, 9, 10, 100, 250)] == [
        "development",
        "development",
        "other",
        "report",
        "report",
    ]


def test_dexgraspbenchs_rate_is_reported_where_every_row_has_it():
    rows = [
        _row("prior", "apple", 0, 1, 1, success_dgb=1),
        _row("prior", "apple", 1, 1, 1, success_dgb=0),
        _row("baseline", "apple", 0, 0, 40, success_dgb=0),
        _row("baseline", "apple", 1, 1, 9, success_dgb=1),
    ]
    s = summarise(rows, ["apple"])
    assert s["prior"]["mean"]["success_dgb"] == 0.5 and s["baseline"]["apple"]["success_dgb"] == 0.5
    table = table2_markdown(s, hand="shadow", prior="oracle")
    assert "DexGraspBench's test" in table and "ours 50.0 % [9, 91]" in table
    old = summarise([{k: v for k, v in r.items() if k != "success_dgb"} for r in rows], ["apple"])
    assert "success_dgb" not in old["prior"]["mean"]
    assert "DexGraspBench's test" not in table2_markdown(old, hand="shadow", prior="oracle")


def test_intervals_over_objects_resample_whole_objects():
    # apple always held, banana never: over trials the rate looks sure, over objects it is not
    rows = [_row("prior", "apple", t, 1, 1) for t in range(10)]
    rows += [_row("prior", "banana", t, 0, 40) for t in range(10)]
    lo, hi = object_interval(rows, "success")
    assert lo == 0.0 and hi == 1.0  # resamples of 2 objects: both apples, both bananas, or one each
    assert object_interval(rows, "success") == [lo, hi]  # seeded
    wlo, whi = wilson(10, 20)
    assert lo < wlo and whi < hi
    assert object_interval(rows[:10], "success") is None  # one object
    same = [_row("prior", o, t, t % 2, 1) for o in ("apple", "banana") for t in range(4)]
    assert object_interval(same, "success") == [0.5, 0.5]
    s = summarise(rows, ["apple", "banana"])
    assert s["prior"]["mean"]["success_ci95_objects"] == [lo, hi]
    assert "cluster bootstrap" in table2_markdown(s, hand="shadow", prior="oracle")
