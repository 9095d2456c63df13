"""Shards of `gtd-sim-check`: which trials a shard runs, its settings, and the merge.

With `--shard I/N` a process runs every N-th trial (from the I-th, 0-based, `gtd.shard.Shard`) and
writes its rows to `OUT/shards/I-of-N/results.csv`, with the settings it ran under in that
folder's `config.json`; `merge_shards` writes results.csv, table2.md, summary.json and timing.json
of the union, the same bytes as one process running every trial. Shards whose settings differ
(another `--trials`, other objects, another hand...) are refused, at the run and at the merge.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from gtd.shard import Shard
from sim_check.report import write_reports
from sim_check.results import Row, read_results, write_results
from sim_check.spec import ExperimentError

CONFIG_KEYS = {
    "hand": str,
    "prior": str,
    "seed": int,
    "max_attempts": int,
    "objects": list,
    "trials": int,
}
"""Keys every `config.json` has, with their types (others are optional)."""


def read_config(path: Path) -> dict[str, Any]:
    """An output folder's `config.json`.

    Raises:
        ExperimentError: naming the file, when it is not JSON, not an object, or lacks a key or
            has one of the wrong type (`CONFIG_KEYS`).
    """
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ExperimentError(f"{path}: not UTF-8 text (byte {e.start})") from None
    try:
        config = json.loads(text)
    except (ValueError, RecursionError) as e:  # JSONDecodeError, a 5,000-digit integer, nesting
        reason = (
            " ".join(str(e).split()) if not isinstance(e, RecursionError) else "nested too deeply"
        )
        raise ExperimentError(f"{path}: not a gtd-sim-check config.json ({reason})") from None
    if not isinstance(config, dict):
        raise ExperimentError(f"{path}: not a gtd-sim-check config.json (not a JSON object)")
    for key, kind in CONFIG_KEYS.items():
        if key not in config:
            raise ExperimentError(f"{path}: not a gtd-sim-check config.json (no {key!r})")
        value = config[key]
        if not isinstance(value, kind) or isinstance(value, bool):
            raise ExperimentError(f"{path}: {key} is {value!r}, expected {kind.__name__}")
    if not all(isinstance(o, str) for o in config["objects"]):
        raise ExperimentError(f"{path}: objects must be a list of names")
    return config


def shard_trials(objects: Sequence[str], trials: int, shard: Shard | None) -> list[tuple[str, int]]:
    """The (object, trial) pairs one shard runs: every N-th of the experiment's trials in order
    (objects, then trials), from the I-th; all of them when `shard` is None."""
    pairs = [(obj, t) for obj in objects for t in range(trials)]
    if shard is None:
        return pairs
    return [pairs[i] for i in shard.select(range(len(pairs)))]


def shard_dir(out: Path, shard: Shard) -> Path:
    """`OUT/shards/I-of-N`."""
    return out / "shards" / f"{shard.index}-of-{shard.count}"


def complete_trials(rows: Sequence[Row]) -> set[tuple[str, int]]:
    """(object, trial) pairs with a row for both methods."""
    done = {(str(r["object"]), int(r["trial"])) for r in rows if r["method"] == "prior"}
    return done & {(str(r["object"]), int(r["trial"])) for r in rows if r["method"] == "baseline"}


def _shards(out: Path) -> dict[int, set[int]]:
    """The shard folders under `out`: N -> the indices I found."""
    found: dict[int, set[int]] = {}
    for d in sorted((out / "shards").glob("*-of-*")):
        index, _, count = d.name.partition("-of-")
        if index.isdigit() and count.isdigit():
            found.setdefault(int(count), set()).add(int(index))
    return found


def _differences(a: dict[str, Any], b: dict[str, Any]) -> dict[str, tuple[Any, Any]]:
    return {k: (a.get(k), b.get(k)) for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)}


def check_shard_config(out: Path, shard: Shard, config: dict[str, Any]) -> None:
    """Refuse a shard whose settings differ from those the other shards of `out` ran under.

    Raises:
        ExperimentError: naming the first shard that differs and how.
    """
    for n, indices in sorted(_shards(out).items()):
        for i in sorted(indices):
            path = shard_dir(out, Shard(i, n)) / "config.json"
            if not path.is_file():
                continue
            diff = _differences(read_config(path), config)
            if diff:
                raise ExperimentError(
                    f"{path}: shard {i}/{n} ran with other settings (differs in {diff}); "
                    f"shards merged into one --out must share every setting: use a new --out"
                )


def merge_shards(out: Path) -> Row:
    """`--merge DIR`: results.csv, table2.md, summary.json and timing.json of all shards' rows.

    Raises:
        ExperimentError: no config.json, no shards, shards of different N or a missing one,
            shards run with different settings, a trial in two shards, or trials of the
            experiment that no shard has finished.
    """
    cfg_path = out / "config.json"
    if not cfg_path.is_file():
        raise ExperimentError(f"{out}: no config.json, not a gtd-sim-check folder")
    config = read_config(cfg_path)
    found = _shards(out)
    if not found:
        raise ExperimentError(f"{out}: no shards/I-of-N folders to merge")
    if len(found) > 1:
        raise ExperimentError(f"{out}: shards of different N {sorted(found)}; keep one")
    n, have = next(iter(found.items()))
    missing_shards = sorted(set(range(n)) - have)
    if missing_shards:
        raise ExperimentError(f"{out}: shards {missing_shards} of {n} are missing")
    configs = {}
    for i in range(n):
        path = shard_dir(out, Shard(i, n)) / "config.json"
        if path.is_file():  # folders written before shards kept their own have none
            configs[i] = read_config(path)
    if configs:
        first, ref = next(iter(configs.items()))
        for i, other in configs.items():
            diff = _differences(ref, other)
            if diff:
                raise ExperimentError(
                    f"{out}: shards {first}/{n} and {i}/{n} ran with other settings "
                    f"(differ in {diff}); they cannot be merged"
                )
        config = ref
    rows: list[Row] = []
    owner: dict[tuple[str, int], int] = {}
    for i in range(n):
        part = read_results(shard_dir(out, Shard(i, n)) / "results.csv")
        finished = complete_trials(part)
        part = [r for r in part if (r["object"], int(r["trial"])) in finished]
        for key in finished:
            if key in owner:
                raise ExperimentError(f"{out}: trial {key} is in shards {owner[key]} and {i}")
            owner[key] = i
        rows += part
    wanted = shard_trials(config["objects"], int(config["trials"]), None)
    missing = [k for k in wanted if k not in owner]
    if missing:
        raise ExperimentError(
            f"{out}: {len(missing)} trials not finished in any shard (first: {missing[0]}); "
            "run the shards again, they resume"
        )
    write_results(out / "results.csv", rows)
    summary = write_reports(out, config)
    return {"summary": summary, "trials_run": 0, "rows": len(rows), "shards": n}
