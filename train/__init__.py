"""`gtd-train`: the multi-label segmentation training loop (single process or torchrun/DDP),
with named YAML recipes (`paper`, `quickstart`). Imports `gtd`, `models` and `eval`; nothing imports it."""
