"""`--shard I/N`: a deterministic partition of work items (sample indices, trials) over N processes,
and `--executor local|submitit|ray --shards N`: the N shards run by an engine.

Shard I of N takes the items whose index is I modulo N, so the N shards are disjoint, cover every
item, differ in size by at most one, and depend on nothing but (I, N): a Slurm job array
(`--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`) or N Ray tasks get the same partition.

`run_shards` runs a command's own entry point once per shard, `main([*argv, "--shard", "I/N"])`,
in this process one after the other (`local`), as a submitit job array (`submitit`: Slurm where
there is one, else its local executor) or as Ray tasks (`ray`: the cluster `RAY_ADDRESS` names,
else a local one). The engine only runs shards: each shard writes and resumes its own part of the
output as `--shard` does by hand, and the command merges the parts afterwards, so the result is
the same bytes as one process, whatever ran the shards, and a preempted run resumes when it is
started again (under Slurm, submitit requeues a preempted shard by itself, `ShardRunner.checkpoint`).
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from gtd.errors import GtdError


@dataclass(frozen=True)
class Shard:
    """Shard `index` of `count` (0 <= index < count); `Shard(0, 1)` is the whole job."""

    index: int = 0
    count: int = 1

    def __post_init__(self) -> None:
        if self.count < 1 or not 0 <= self.index < self.count:
            raise ValueError(f"shard must be I/N with 0 <= I < N, got {self.index}/{self.count}")

    @property
    def whole(self) -> bool:
        """Whether this shard is the whole job (N = 1)."""
        return self.count == 1

    def owns(self, item: int) -> bool:
        """Whether work item `item` (an index >= 0) belongs to this shard."""
        return item % self.count == self.index

    def select(self, items: Iterable[int]) -> list[int]:
        """The items of `items` that belong to this shard, in their order."""
        return [i for i in items if self.owns(i)]

    def __str__(self) -> str:
        return f"{self.index}/{self.count}"


def parse_shard(text: str) -> Shard:
    """Parse "I/N" (e.g. "0/4") for argparse; errors name the expected form."""
    try:
        index, count = (int(v) for v in text.split("/"))
        return Shard(index, count)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"shard must be I/N with 0 <= I < N (e.g. 0/4), got {text!r}"
        ) from None


EXECUTORS = ("local", "submitit", "ray")
"""The engines `--executor` can name."""
EXECUTOR_FLAGS = ("--executor", "--shards", "--executor-option")
"""The options `add_executor_arguments` adds (a shard's own command line has none of them)."""


def add_executor_arguments(parser: argparse.ArgumentParser) -> None:
    """Add `--executor`, `--shards N` and `--executor-option KEY=VALUE` to a command."""
    from gtd.command import positive_int  # gtd.command builds on this module

    parser.add_argument(
        "--executor",
        choices=EXECUTORS,
        default=None,
        help="run the job as --shards N shards with this engine, then merge them into --out: "
        "local (this process, one shard after the other), submitit (a Slurm job array, or "
        "submitit's local executor without Slurm), ray (the cluster RAY_ADDRESS names, else a "
        "local one); rerun the same command to resume",
    )
    parser.add_argument(
        "--shards",
        type=positive_int,
        default=None,
        metavar="N",
        help="number of shards for --executor (default 1)",
    )
    parser.add_argument(
        "--executor-option",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="passed to the engine: submitit's update_parameters (e.g. timeout_min=60, "
        "slurm_partition=gpu, cluster=local) or ray's remote options (e.g. num_cpus=2)",
    )


def executor_options(items: Sequence[str]) -> dict[str, Any]:
    """`KEY=VALUE` items as a dict, values parsed as YAML (`60` an int, `gpu` a string).

    Raises:
        GtdError: an item without `=`.
    """
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise GtdError(f"--executor-option {item!r}: expected KEY=VALUE")
        try:
            out[key] = yaml.safe_load(value)
        except yaml.YAMLError:
            out[key] = value
    return out


def shard_argv(argv: Sequence[str]) -> list[str]:
    """A command line without the executor's options (`EXECUTOR_FLAGS`), what each shard runs
    with `--shard I/N` added."""
    out: list[str] = []
    skip = False
    for arg in argv:
        if skip:
            skip = False
            continue
        name = arg.split("=", 1)[0]
        if name in EXECUTOR_FLAGS:
            skip = "=" not in arg
            continue
        out.append(arg)
    return out


@dataclass(frozen=True)
class ShardRunner:
    """Runs one shard of a command: `main([*argv, "--shard", shard])`; picklable (by the module
    and name of `main`), so any engine can ship it.

    Attributes:
        main: the command's entry point, `main(argv) -> int`.
        argv: its command line without the executor's options (`shard_argv`).
        env: environment variables set before the call (e.g. threads per shard).
    """

    main: Callable[[Sequence[str]], int]
    argv: tuple[str, ...]
    env: Mapping[str, str] = field(default_factory=dict)

    def __call__(self, shard: str) -> int:
        """Run shard `shard` ("I/N"); returns its exit status."""
        os.environ.update(self.env)
        return int(self.main([*self.argv, "--shard", shard]))

    def checkpoint(self, shard: str) -> Any:
        """submitit's hook on preemption or timeout: requeue the same shard, which resumes from
        what it has written."""
        import submitit

        return submitit.helpers.DelayedSubmission(self, shard)


def run_shards(
    runner: ShardRunner,
    count: int,
    *,
    executor: str = "local",
    folder: str | os.PathLike[str],
    options: Mapping[str, Any] | None = None,
) -> list[int]:
    """Run shards 0/N .. N-1/N of a command with an engine and wait for all of them.

    Args:
        runner: the command (`ShardRunner`).
        count: N.
        executor: one of `EXECUTORS`.
        folder: where the engine keeps its logs (submitit's job folder).
        options: engine options (`executor_options`): submitit's `update_parameters` (plus
            `cluster`, e.g. "local" or "debug"), or Ray's `.options(...)`.

    Returns:
        each shard's exit status, in shard order.

    Raises:
        GtdError: an unknown executor or options, or its package is not installed.
    """
    shards = [str(Shard(i, count)) for i in range(count)]
    options = dict(options or {})
    if executor == "local":
        if options:
            raise GtdError(f"--executor local takes no --executor-option, got {sorted(options)}")
        return [runner(s) for s in shards]
    if executor == "submitit":
        try:
            import submitit
        except ImportError:
            raise GtdError("--executor submitit needs submitit: pip install submitit") from None
        cluster = options.pop("cluster", None)
        engine = submitit.AutoExecutor(folder=Path(folder) / "submitit", cluster=cluster)
        engine.update_parameters(**{"name": "gtd-shard", "timeout_min": 24 * 60, **options})
        jobs = engine.map_array(runner, shards)
        return [int(job.result()) for job in jobs]
    if executor == "ray":
        try:
            import ray
        except ImportError:
            raise GtdError("--executor ray needs ray: pip install ray") from None
        started = not ray.is_initialized()
        if started:
            ray.init(address=os.environ.get("RAY_ADDRESS"), log_to_driver=False)
        try:
            task = ray.remote(_call).options(**{"num_cpus": 1, "max_retries": 3, **options})
            return [int(v) for v in ray.get([task.remote(runner, s) for s in shards])]
        finally:
            if started:
                ray.shutdown()
    raise GtdError(f"--executor {executor!r}: choose from {', '.join(EXECUTORS)}")


def _call(runner: ShardRunner, shard: str) -> int:
    """A Ray task: one shard (a retried task resumes from what the shard wrote)."""
    return runner(shard)


__all__ = [
    "EXECUTORS",
    "Shard",
    "ShardRunner",
    "add_executor_arguments",
    "executor_options",
    "parse_shard",
    "run_shards",
    "shard_argv",
]
