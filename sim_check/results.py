"""`results.csv` of `gtd-sim-check`: its columns, reading and writing, and a trial's cause.

One row per trial and method (`prior` ours, `baseline`), written sorted by object, trial and
method, so the same rows give the same bytes however they were computed (one process, workers,
shards).
"""

from __future__ import annotations

import csv
import io
from collections import Counter
from pathlib import Path
from typing import TYPE_CHECKING, Any

from gtd.io import atomic_write_text
from sim_check.spec import ExperimentError

if TYPE_CHECKING:
    from sim_check.grasp.attempt import AttemptResult
    from sim_check.grasp.search import PlanResult

FIELDS = (
    "method",
    "object",
    "trial",
    "success",
    "success_strict",
    "attempts",
    "attempts_total",
    "feasible",
    "checks",
    "seconds",
    "seconds_per_attempt",
    "vision_seconds",
    "grasp_type",
    "oracle_grasp_type",
    "point_x",
    "point_y",
    "fc_margin",
    "epsilon",
    "moved_mm",
    "turned_deg",
    "first_strict",
    "ranked_changed",
)


OPTIONAL_FIELDS = ("oracle_grasp_type",)
"""Columns that older results.csv files lack (read back as empty)."""

EXTRA_FIELDS = (
    "cause",
    "causes",
    "roi_on_target",
    "phase_steps",
    "seconds_first",
    "success_dgb",
    "executed_type",
)
"""Columns added later, optional when reading (older folders resume without them):
`cause` of the trial (`sim_check.grasp.attempt.CAUSES`: the executed grasp's, or for a trial
without a held grasp the best attempt's), `causes` (every attempt's cause, `name=count;...`),
`roi_on_target` (ours: Ω's grasp point lies on the intended object; blank for the baseline) and
`phase_steps` (simulation steps per attempt phase summed over the trial, `name=steps;...`) and
`seconds_first` (planning seconds until the first feasible grasp, vision apart, see
`vision_seconds`: what a search that stops there, `--n-feasible 1`, would take; blank when none
was found) and `success_dgb` (the executed grasp passed DexGraspBench's published test,
`sim_check.grasp.attempt.dgb_test`, beside `success_strict`) and `executed_type` (the grasp
type the executed grasp closed with: s*, a pre-shape rule's type in its place, or a type ours
turned to; blank without a held grasp)."""


Row = dict[str, Any]
"""One results.csv row (values as written, or as read back: strings)."""


CAUSE_RANK = {"no_contact": 0, "slipped": 1, "other_lifted": 2, "strict": 3, "held": 4}
"""How close an attempt came: a failed trial's best attempt is the highest-ranked, then the one
that rose most."""


def best_attempt(res: PlanResult) -> AttemptResult | None:
    """The attempt that explains a trial: the executed grasp when one held, otherwise the failed
    attempt that came closest (`CAUSE_RANK`, then the rise); None when nothing was tried."""
    if res.best is not None:
        return res.best
    if not res.tried:
        return None
    return max(res.tried, key=lambda r: (CAUSE_RANK.get(r.cause, -1), r.rise))


def trial_cause(res: PlanResult) -> str:
    """Why a trial ended as it did: `held` (strict test passed), `strict` (held, failed the strict
    test), or the best failed attempt's cause; `no_attempt` when the pre-filter left none."""
    best = best_attempt(res)
    return "no_attempt" if best is None else best.cause


def format_pairs(counts: Counter[str]) -> str:
    """`name=count;...` in name order (results.csv cells)."""
    return ";".join(f"{k}={v}" for k, v in sorted(counts.items()) if v)


def parse_pairs(text: str) -> Counter[str]:
    """A `name=count;...` cell back as a Counter (blank: empty)."""
    out: Counter[str] = Counter()
    for item in str(text or "").split(";"):
        if "=" in item:
            k, v = item.split("=", 1)
            out[k] += int(v)
    return out


def read_results(path: Path) -> list[dict[str, str]]:
    """Rows of an existing `results.csv` (empty list when there is none).

    Raises:
        ExperimentError: the file lacks the expected columns, is not UTF-8 text, or has a row
            that is cut short or whose method, trial or counts do not parse (a truncated file).
    """
    if not path.exists():
        return []
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ExperimentError(f"{path}: not UTF-8 text (byte {e.start})") from None
    if text and not text.endswith("\n"):  # every write ends its last row
        raise ExperimentError(f"{path}: the last line is cut short (a truncated file)")
    try:
        with io.StringIO(text, newline="") as f:
            reader = csv.DictReader(f)
            missing = set(FIELDS) - set(OPTIONAL_FIELDS) - set(reader.fieldnames or ())
            if missing:
                raise ExperimentError(f"{path}: missing columns {sorted(missing)}")
            rows = []
            for row in reader:
                _check_row(path, reader.line_num, row)
                rows.append({**dict.fromkeys(OPTIONAL_FIELDS, ""), **row})
            return rows
    except csv.Error as e:
        raise ExperimentError(f"{path}: not a CSV table ({e})") from None


_INT_FIELDS = ("trial", "success", "attempts", "attempts_total", "checks")


def _check_row(path: Path, line: int, row: dict[str, Any]) -> None:
    """A row read back must be whole: every required column there, counts as integers."""
    short = [k for k in FIELDS if k not in OPTIONAL_FIELDS and row.get(k) is None]
    if short or None in row:
        raise ExperimentError(
            f"{path}: line {line}: row has {len(row) - (None in row)} of the "
            f"{len(FIELDS) + len(EXTRA_FIELDS)} columns (truncated?); delete the row or the file"
        )
    if row["method"] not in ("prior", "baseline"):
        raise ExperimentError(f"{path}: line {line}: unknown method {row['method']!r}")
    for key in _INT_FIELDS:
        try:
            int(row[key])
        except ValueError:
            raise ExperimentError(
                f"{path}: line {line}: {key} {row[key]!r} is not an integer (truncated?)"
            ) from None


def write_results(path: Path, rows: list[Row]) -> None:
    buf = io.StringIO()
    # `--occlusion` folders alone carry the covered fraction: other folders keep their columns
    layout = ("occluded",) if any("occluded" in r for r in rows) else ()
    writer = csv.DictWriter(
        buf, fieldnames=(*FIELDS, *EXTRA_FIELDS, *layout), lineterminator="\n", restval=""
    )
    writer.writeheader()
    key = {"prior": 0, "baseline": 1}
    for r in sorted(
        rows, key=lambda r: (str(r["object"]), int(r["trial"]), key.get(str(r["method"]), 2))
    ):
        writer.writerow(r)
    atomic_write_text(path, buf.getvalue())
