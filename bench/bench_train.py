"""Training-loop benchmark: our `train_one_epoch` against a plain torchvision-reference-style loop
on the same model, data and batch, and the data loader's throughput against the model's step rate.

    OMP_WAIT_POLICY=PASSIVE python bench/bench_train.py [--data data/synth] [--model lraspp_mobilenet_v3]

Prints images/s of both loops and their ratio (target >= 1.0), and loader images/s over model
images/s (target >= 3).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import torch
import torch.nn.functional as F
from torch.utils.data import DataLoader

from gtd.data import GTDSegmentation
from gtd.sizes import size_type
from gtd.transforms import train_transforms
from models import build_model
from train.train import multilabel_loss, train_one_epoch


def reference_epoch(
    model: torch.nn.Module, loader: DataLoader, optimizer: torch.optim.Optimizer, scheduler
) -> None:
    """The loop as torchvision's references/segmentation/train.py writes it (BCE for multi-label)."""
    model.train()
    for batch in loader:
        image, target = batch["image"], batch["masks"]
        output = model(image)
        loss = F.binary_cross_entropy_with_logits(output, target)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        scheduler.step()


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--data", default="data/synth")
    p.add_argument("--model", default="lraspp_mobilenet_v3")
    p.add_argument(
        "--size", type=size_type(), default=(120, 160), help="WIDTHxHEIGHT (default 160x120)"
    )
    p.add_argument("--batch-size", type=int, default=8)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--images", type=int, default=96, help="images per timed epoch")
    p.add_argument("--repeats", type=int, default=2)
    args = p.parse_args()
    h, w = args.size
    root = Path(args.data)
    if not (root / "dataset.yaml").exists():
        from gtd.synth import ensure_synthetic

        ensure_synthetic(root, n=max(args.images * 2, 120), seed=0, size=(240, 320))
    dataset = GTDSegmentation(root, split="train", transforms=train_transforms((h, w)))
    subset = torch.utils.data.Subset(dataset, range(min(args.images, len(dataset))))
    loader = DataLoader(
        subset, batch_size=args.batch_size, shuffle=True, drop_last=True, num_workers=args.workers
    )
    n_images = len(loader) * args.batch_size
    torch.manual_seed(0)
    model = build_model(args.model)
    optimizer = torch.optim.SGD(model.parameters(), lr=1e-3, momentum=0.9)
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, lambda s: 1.0)
    device = torch.device("cpu")

    def ours() -> None:
        train_one_epoch(
            model, multilabel_loss, optimizer, loader, scheduler, device, 0, show_progress=False
        )

    def reference() -> None:
        reference_epoch(model, loader, optimizer, scheduler)

    reference()  # warm-up: allocator, worker start-up, first-call costs
    times: dict[str, list[float]] = {"ours": [], "reference": []}
    for _ in range(args.repeats):
        for name, fn in (("ours", ours), ("reference", reference)):
            t0 = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t0)
    ips = {k: n_images / min(v) for k, v in times.items()}
    print(
        f"model {args.model}, {h}x{w}, batch {args.batch_size}, {args.workers} workers, {n_images} images/epoch, torch threads {torch.get_num_threads()}"
    )
    print(f"reference loop: {ips['reference']:.1f} images/s")
    print(f"our loop:       {ips['ours']:.1f} images/s")
    print(f"ratio ours/reference: {ips['ours'] / ips['reference']:.3f}  (target >= 1.0)")

    t0 = time.perf_counter()
    for _ in loader:
        pass
    loader_ips = n_images / (time.perf_counter() - t0)
    batch = next(iter(loader))
    model.train()
    t0 = time.perf_counter()
    steps = 3
    for _ in range(steps):
        loss = multilabel_loss(model(batch["image"]), batch["masks"], batch["ignore"])
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    model_ips = steps * args.batch_size / (time.perf_counter() - t0)
    print(
        f"data loader alone: {loader_ips:.1f} images/s; model steps alone: {model_ips:.1f} images/s"
    )
    print(f"ratio loader/model: {loader_ips / model_ips:.2f}  (target >= 3)")


if __name__ == "__main__":
    main()
