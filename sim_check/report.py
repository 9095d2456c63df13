"""Statistics and tables of `gtd-sim-check`: Table 2 and the summaries, from `results.csv`'s rows.

`summarise` gives per method and object the success rates (the paper's lift-and-hold test and the
strict push test) with 95 % Wilson intervals, attempts and seconds; `table2_markdown` lays them
out as the paper's Table 2; `timing` the seconds per plan and attempt. `write_reports` writes
`table2.md`, `summary.json` and `timing.json` of an output folder; the one-process run and
`--merge` both end there, reading the rows back from the file, so the same rows give the same
bytes.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from gtd.io import atomic_write_text
from sim_check.results import Row, parse_pairs, read_results
from sim_check.spec import PUSH_K, seed_kind


def wilson(successes: int, trials: int) -> tuple[float, float]:
    """The 95 % Wilson score interval [low, high] of a success rate (`scipy.stats.binomtest`)."""
    from scipy.stats import binomtest

    ci = binomtest(successes, trials).proportion_ci(confidence_level=0.95, method="wilson")
    return float(ci.low), float(ci.high)


BOOTSTRAP_RESAMPLES = 2000
"""Resamples of the cluster bootstrap over objects (`object_interval`)."""


def object_interval(
    rows: Sequence[Row], key: str, *, resamples: int = BOOTSTRAP_RESAMPLES, seed: int = 0
) -> list[float] | None:
    """95 % interval [low, high] of a rate over objects: a cluster bootstrap (percentile,
    `scipy.stats.bootstrap`) that resamples the objects with all their trials, since trials of one
    object are not independent; None with fewer than 2 objects.

    Args:
        rows: one method's rows.
        key: a 0/1 column (`success`, `success_strict`, `success_dgb`).
        resamples: bootstrap resamples.
        seed: of the resampling (the same rows give the same interval).
    """
    from scipy.stats import bootstrap

    per: dict[str, list[int]] = {}
    for r in rows:
        per.setdefault(str(r["object"]), []).append(int(r[key]))
    if len(per) < 2:
        return None
    hits = np.array([sum(v) for v in per.values()], dtype=np.float64)
    counts = np.array([len(v) for v in per.values()], dtype=np.float64)

    def pooled(h: np.ndarray, n: np.ndarray, axis: int = -1) -> np.ndarray:
        return np.asarray(h.sum(axis=axis) / n.sum(axis=axis))

    if hits.min() == hits.max() and counts.min() == counts.max():  # every resample the same
        rate = float(hits[0] / counts[0])
        return [rate, rate]
    res = bootstrap(
        (hits, counts),
        pooled,
        paired=True,
        vectorized=True,
        n_resamples=resamples,
        method="percentile",
        random_state=np.random.default_rng(seed),
    )
    return [float(res.confidence_interval.low), float(res.confidence_interval.high)]


def _ints(rows: Sequence[Row], key: str) -> list[int]:
    """A column as ints, blanks (no grasp found) left out."""
    return [int(r[key]) for r in rows if str(r.get(key, "")) != ""]


def _mean(values: Sequence[float]) -> float:
    return float(np.mean(values)) if len(values) else float("nan")


def summarise(rows: Sequence[Row], objects: Sequence[str]) -> dict[str, dict[str, dict[str, Any]]]:
    """Per method and object (and "mean"): success rates with 95 % Wilson intervals, attempts,
    seconds and what the ranking changed.

    Keys of each entry:
        trials: number of trials.
        success, success_ci95: a grasp lifted the object 10 cm and held it (the paper's test),
            rate and [low, high].
        success_strict, success_strict_ci95: the executed grasp (the best-ranked held one) also
            passed the strict push test.
        attempts_success: mean attempts until the first feasible grasp over the trials that
            found one (the paper's definition); NaN when none did.
        attempts_all: the same over all trials, a failed trial counting its whole budget.
        attempts_total: mean attempts spent, the search on to `n_feasible` held grasps included.
        checks: mean kinematic pre-filter checks (no attempts).
        seconds: mean seconds per plan.
        first_strict: the strict rate had the first held grasp been executed instead.
        ranked_changed: fraction of the successful trials whose executed grasp is not the first
            held one (the ranking chose another).
        causes: trials per `trial_cause` (held, strict, slipped, no_contact, other_lifted).
        attempt_causes: attempts per cause (`sim_check.grasp.attempt.CAUSES`), over all the trials.
        roi_on_target: fraction of the trials whose Ω grasp point lies on the intended object
            (ours; NaN for the baseline, which knows the object).
        success_ci95_objects, success_strict_ci95_objects, success_dgb_ci95_objects: ("mean"
            only) the 95 % interval over objects (`object_interval`), None with one object.
        success_dgb, success_dgb_ci95: the executed grasp passed DexGraspBench's published test
            (`sim_check.grasp.attempt.dgb_test`); only where every row has the column.

    Returns:
        {method: {object or "mean": {key: value}}}.
    """
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for method in ("prior", "baseline"):
        per: dict[str, dict[str, Any]] = {}
        for obj in [*objects, "mean"]:
            sel = [
                r for r in rows if r["method"] == method and (obj == "mean" or r["object"] == obj)
            ]
            if not sel:
                continue
            n = len(sel)
            ok = [r for r in sel if int(r["success"])]
            strict = sum(_ints(sel, "success_strict"))
            per[obj] = {
                "trials": n,
                "success": len(ok) / n,
                "success_ci95": list(wilson(len(ok), n)),
                "success_strict": strict / n,
                "success_strict_ci95": list(wilson(strict, n)),
                "attempts_success": _mean([float(r["attempts"]) for r in ok]),
                "attempts_all": _mean([float(r["attempts"]) for r in sel]),
                "attempts_total": _mean([float(r["attempts_total"]) for r in sel]),
                "checks": _mean([float(r["checks"]) for r in sel]),
                "seconds": _mean([float(r["seconds"]) for r in sel]),
                "first_strict": sum(_ints(sel, "first_strict")) / n,
                "ranked_changed": _mean([float(v) for v in _ints(ok, "ranked_changed")]),
                "causes": dict(sorted(Counter(str(r.get("cause", "")) for r in sel).items())),
                "attempt_causes": dict(
                    sorted(sum((parse_pairs(r.get("causes", "")) for r in sel), Counter()).items())
                ),
                "roi_on_target": _mean([float(v) for v in _ints(sel, "roi_on_target")]),
            }
            per[obj]["causes"].pop("", None)
            if obj == "mean":
                for key in ("success", "success_strict"):
                    per[obj][f"{key}_ci95_objects"] = object_interval(sel, key)
            dgb = _ints(sel, "success_dgb")
            if len(dgb) == n:  # rows written before the column have none
                per[obj]["success_dgb"] = sum(dgb) / n
                per[obj]["success_dgb_ci95"] = list(wilson(sum(dgb), n))
                if obj == "mean":
                    per[obj]["success_dgb_ci95_objects"] = object_interval(sel, "success_dgb")
        out[method] = per
    return out


def _pct(v: float | None) -> str:
    return "-" if v is None or math.isnan(v) else f"{100 * v:.1f} %"


def _num(v: float | None) -> str:
    return "-" if v is None or math.isnan(v) else f"{v:.1f}"


def table2_markdown(
    summary: dict[str, dict[str, dict[str, Any]]],
    *,
    hand: str,
    prior: str,
    budget: int = 40,
    seed: int | None = None,
    n_feasible: int = 1,
    push_k: float = PUSH_K,
    clutter: int = 1,
    target: str = "saliency",
) -> str:
    """The paper's Table 2 layout, both success tests with 95 % Wilson intervals and both attempt
    definitions, then what ranking the held grasps changed."""

    def get(method: str, obj: str) -> dict[str, Any]:
        return summary.get(method, {}).get(obj, {})

    def rate(method: str, obj: str, key: str) -> str:
        e = get(method, obj)
        if key not in e:
            return "-"
        lo, hi = e[f"{key}_ci95"]
        return f"{_pct(e[key])} [{100 * lo:.0f}, {100 * hi:.0f}]"

    def attempts(method: str, obj: str) -> str:
        e = get(method, obj)
        return f"{_num(e.get('attempts_success'))} / {_num(e.get('attempts_all'))}"

    objs = [o for o in summary.get("prior", {}) if o != "mean"]
    where = "" if seed is None else f"; seed {seed} ({seed_kind(seed)} seed)"
    if clutter > 1:
        where += f"; clutter K = {clutter} (the target and {clutter - 1} other objects)"
    if target == "given":
        where += "; target given (ours' ROI is the target's box, the baseline samples the target)"
    elif target == "none":
        where += (
            "; target none (neither is told it: ours plans on VOCUS2's ROI, the baseline samples "
            "every visible object; success is any one object lifted alone)"
        )
    lines = [
        f"Hand: {hand}; prior: {prior}{where}; budget {budget} attempts per method and trial; "
        f"each method searches on to {n_feasible} held grasp(s), or to the first that passes the "
        "strict test, and executes the best-ranked.",
        "",
        "| Object | Trials | Success ours | Success baseline | Strict ours | Strict baseline "
        "| Attempts ours | Attempts baseline | s/plan ours | s/plan baseline |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for obj in [*objs, "mean"]:
        name = "**Mean**" if obj == "mean" else obj
        trials = int(get("prior", obj).get("trials", 0))
        lines.append(
            f"| {name} | {trials} | {rate('prior', obj, 'success')} | "
            f"{rate('baseline', obj, 'success')} | {rate('prior', obj, 'success_strict')} | "
            f"{rate('baseline', obj, 'success_strict')} | {attempts('prior', obj)} | "
            f"{attempts('baseline', obj)} | {_num(get('prior', obj).get('seconds'))} | "
            f"{_num(get('baseline', obj).get('seconds'))} |"
        )
    if "success_dgb" in get("prior", "mean") and "success_dgb" in get("baseline", "mean"):
        lines += [
            "",
            "DexGraspBench's test (the comparison with the literature: from the held state, each "
            "of 6 directions pushed with 10 m/s^2 x the mass for 2 s; passed if every direction "
            f"moves < 5 cm and turns < 15 deg): ours {rate('prior', 'mean', 'success_dgb')}, "
            f"baseline {rate('baseline', 'mean', 'success_dgb')}.",
        ]

    def over_objects(method: str, key: str) -> str:
        ci = get(method, "mean").get(f"{key}_ci95_objects")
        return "-" if ci is None else f"[{100 * ci[0]:.0f}, {100 * ci[1]:.0f}]"

    if get("prior", "mean").get("success_ci95_objects") is not None:
        lines += [
            "",
            f"Mean intervals over objects (95 %, a cluster bootstrap of {BOOTSTRAP_RESAMPLES} "
            "resamples of the objects with all their trials; trials of one object are not "
            f"independent): success ours {over_objects('prior', 'success')}, baseline "
            f"{over_objects('baseline', 'success')}; strict ours "
            f"{over_objects('prior', 'success_strict')}, baseline "
            f"{over_objects('baseline', 'success_strict')}.",
        ]
    lines += [
        "",
        "| Method | Trials with a held grasp | Executed grasp is not the first held one | "
        "Strict, first held grasp executed | Strict, best-ranked executed | "
        "Attempts spent (all trials) | Kinematic checks |",
        "|---|---|---|---|---|---|---|",
    ]
    for method, label in (("prior", "ours"), ("baseline", "baseline")):
        e = get(method, "mean")
        if not e:
            continue
        held = round(e["success"] * e["trials"])
        lines.append(
            f"| {label} | {held} of {e['trials']} | {_pct(e['ranked_changed'])} | "
            f"{_pct(e['first_strict'])} | {_pct(e['success_strict'])} | "
            f"{_num(e['attempts_total'])} | {_num(e['checks'])} |"
        )
    lines += [
        "",
        "Success: lifted 10 cm and held 0.3 s (the paper's test). Strict: the executed grasp also "
        f"holds against an external force of {push_k:g} x the object's weight along +x, -x, +y, "
        "-y, +z, -z in turn, 1 s each, the object moving < 2 cm and turning < 15 deg in the palm's "
        "frame (as DexGraspBench / DexGraspNet). [low, high]: 95 % Wilson interval. Attempts: mean "
        "attempts until the first feasible grasp over the successful trials / over all trials (a "
        "failed trial counts the whole budget). Both methods skip poses whose palm would touch "
        "the table without an attempt (kinematic checks). Paper (Shadow hand): ours 88.3 % / 3.5, "
        "baseline 71.6 % / 20.5.",
        "",
    ]
    return "\n".join(lines + _causes_markdown(summary, objs, clutter=clutter))


def _causes_markdown(
    summary: dict[str, dict[str, dict[str, Any]]], objs: Sequence[str], *, clutter: int = 1
) -> list[str]:
    """Where the attempts go: per object and method, how the trials ended and every attempt's
    cause; in clutter also how often Ω's point lay on the intended object. Empty for rows
    written before these columns existed."""
    have = any(
        summary.get(m, {}).get("mean", {}).get("attempt_causes") for m in ("prior", "baseline")
    )
    if not have:
        return []

    def fmt(counts: dict[str, int]) -> str:
        return ", ".join(f"{k} {v}" for k, v in counts.items()) or "-"

    roi = clutter > 1
    lines = [
        f"Where the attempts go ({'clutter K = ' + str(clutter) + '; ' if roi else ''}trial: "
        "how each trial ended, its executed grasp's outcome or its best attempt's failure; "
        "attempts: the cause of every attempt):",
        "",
        "| Object | Method |" + (" Ω on target |" if roi else "") + " Trials | Attempts |",
        "|---|---|" + ("---|" if roi else "") + "---|---|",
    ]
    for obj in [*objs, "mean"]:
        for method, label in (("prior", "ours"), ("baseline", "baseline")):
            e = summary.get(method, {}).get(obj)
            if not e:
                continue
            name = "**Mean**" if obj == "mean" else obj
            cell = f" {_pct(e.get('roi_on_target'))} |" if roi else ""
            lines.append(
                f"| {name} | {label} |{cell} {fmt(e.get('causes', {}))} | "
                f"{fmt(e.get('attempt_causes', {}))} |"
            )
    lines += [
        "",
        "held: passed the strict test; strict: held, failed the strict test; slipped: touched "
        "but did not come up with the hand; no_contact: closed on nothing; other_lifted: another "
        "object came up too (clutter).",
        "",
    ]
    return lines


def timing(rows: Sequence[Row]) -> dict[str, dict[str, Any]]:
    """Seconds per plan (mean, median, max) and per attempt, per method; where the rows have
    `seconds_first`, the median planning seconds until the first feasible grasp over the trials
    that found one (`seconds_first_median`) and over every trial, a trial without one counting
    its whole search (`seconds_unranked_median`: what a search stopping at the first feasible
    grasp takes); and the mean simulation steps per attempt in each phase (approach, close,
    squeeze, lift, hold, push) where the rows have them."""
    out: dict[str, dict[str, Any]] = {}
    for method in ("prior", "baseline"):
        s = np.array([float(r["seconds"]) for r in rows if r["method"] == method])
        a = np.array([float(r["seconds_per_attempt"]) for r in rows if r["method"] == method])
        if len(s):
            out[method] = {
                "plans": len(s),
                "seconds_per_plan_mean": float(s.mean()),
                "seconds_per_plan_median": float(np.median(s)),
                "seconds_per_plan_max": float(s.max()),
                "seconds_per_attempt_mean": float(a.mean()),
            }
            sel = [r for r in rows if r["method"] == method]
            if all("seconds_first" in r for r in sel):
                found = [float(r["seconds_first"]) for r in sel if r["seconds_first"] != ""]
                # an unranked search (n_feasible 1) stops at the first feasible grasp, or runs
                # its whole budget when there is none
                unranked = [
                    float(r["seconds_first"])
                    if r["seconds_first"] != ""
                    else float(r["seconds"]) - float(r.get("vision_seconds") or 0.0)
                    for r in sel
                ]
                out[method]["seconds_first_median"] = float(np.median(found)) if found else None
                out[method]["seconds_first_plans"] = len(found)
                out[method]["seconds_unranked_median"] = float(np.median(unranked))
            steps = sum((parse_pairs(r.get("phase_steps", "")) for r in sel), Counter())
            n_att = sum(int(r["attempts_total"]) for r in sel if r.get("phase_steps"))
            if steps and n_att:
                out[method]["steps_per_attempt"] = {
                    k: round(v / n_att, 1) for k, v in sorted(steps.items())
                }
    return out


def _json_safe(value: Any) -> Any:
    """NaN as null, so summary.json is strict JSON."""
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_json_safe(v) for v in value]
    return value


def write_reports(out: Path, config: dict[str, Any]) -> dict[str, dict[str, dict[str, Any]]]:
    """Write table2.md, summary.json and timing.json from `out`/results.csv and the run's config.

    The one-process run and `--merge` both end here, reading the rows back from the file, so the
    same rows give the same bytes.

    Returns:
        the summary (`summarise`).
    """
    rows = read_results(out / "results.csv")
    objects = list(config["objects"])
    summary = summarise(rows, objects)
    budget = int(config["max_attempts"])
    seed = int(config["seed"])
    n_feasible = int(config.get("n_feasible", 1))
    push_k = float(config.get("push_k", PUSH_K))
    atomic_write_text(
        out / "table2.md",
        table2_markdown(
            summary,
            hand=config["hand"],
            prior=config["prior"],
            budget=budget,
            seed=seed,
            n_feasible=n_feasible,
            push_k=push_k,
            clutter=int(config.get("clutter", 1)),
            target=str(config.get("target", "saliency")),
        ),
    )
    doc = {
        "config": {**config, "seed_kind": seed_kind(seed)},
        "methods": {
            method: {**per.get("mean", {}), "objects": {o: per[o] for o in objects if o in per}}
            for method, per in summary.items()
        },
    }
    atomic_write_text(out / "summary.json", json.dumps(_json_safe(doc), indent=2) + "\n")
    atomic_write_text(out / "timing.json", json.dumps(timing(rows), indent=2) + "\n")
    return summary
