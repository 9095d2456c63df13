"""`--shard I/N`: a deterministic partition of work items (sample indices, trials) over N processes.

Shard I of N takes the items whose index is I modulo N, so the N shards are disjoint, cover every
item, differ in size by at most one, and depend on nothing but (I, N): a Slurm job array
(`--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`) or N Ray tasks get the same partition.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterable
from dataclasses import dataclass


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


__all__ = ["Shard", "parse_shard"]
