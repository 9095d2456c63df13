"""A DDP worker for tests/eval/test_metrics.py, in its own light module so that spawned processes
import only torch and eval.metrics (not sklearn, torchmetrics or the test module)."""

from __future__ import annotations

import numpy as np
import torch
import torch.distributed as dist

from eval.metrics import MultiLabelMeter, ThresholdSweep


def random_maps(seed: int, shape: tuple[int, ...]) -> tuple[torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return torch.rand(shape, generator=g), torch.rand(shape, generator=g) < 0.3


def run(rank: int, world: int, init_file: str, result_file: str) -> None:
    """Each rank accumulates every `world`-th image, reduces, and rank 0 saves the totals."""
    torch.set_num_threads(1)
    dist.init_process_group("gloo", init_method=f"file://{init_file}", rank=rank, world_size=world)
    try:
        probs, target = random_maps(10, (4, 6, 5, 5))
        meter, sweep = MultiLabelMeter(), ThresholdSweep()
        meter.update(probs[rank::world], target[rank::world])
        sweep.update(probs[rank::world], target[rank::world])
        meter.reduce_from_all_processes()
        sweep.reduce_from_all_processes()
        if rank == 0:
            r = meter.compute()
            np.savez(
                result_file,
                tp=r["tp"],
                pc=r["prob_confusion"],
                n=r["num_images"],
                pos=sweep.pos.numpy(),
            )
    finally:
        dist.destroy_process_group()
