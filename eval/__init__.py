"""Evaluation: multi-label per-class IoU and confusion accumulators, reports in the paper's Table 1
layout, plots, and the `gtd-eval` command. Imports `gtd` and `models`; `train` uses its metrics."""
