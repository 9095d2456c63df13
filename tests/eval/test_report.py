"""Tests for eval.report: the stable metrics.json shape, CSV, Table 1 Markdown and the figures."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
import torch

from eval.metrics import MultiLabelMeter
from eval.report import (
    PAPER_TABLE1,
    metrics_document,
    model_summary,
    table_markdown,
    write_reports,
)
from gtd.taxonomy import GRASP_TYPES


def _result(seed: int) -> dict:
    g = torch.Generator().manual_seed(seed)
    target = torch.rand(2, 6, 8, 8, generator=g) < 0.3
    probs = target.float() * 0.5 + torch.rand(2, 6, 8, 8, generator=g) * 0.5
    probs[:, 5] = 0.0
    target[:, 5] = False  # tripod absent everywhere: NaN under the default rule
    meter = MultiLabelMeter(thresholds=[0.5, 0.5, 0.6, 0.5, 0.5, 0.5])
    meter.update(probs, target)
    return meter.compute()


def test_model_summary_has_the_stable_shape_and_null_for_nan():
    r = _result(0)
    doc = model_summary(r, meta={"split": "test"})
    assert list(doc["per_class"]) == list(GRASP_TYPES)
    for name, entry in doc["per_class"].items():
        assert set(entry) >= {"iou", "precision", "recall", "threshold"}, name
    assert doc["per_class"]["power"]["threshold"] == 0.6
    assert doc["per_class"]["tripod"]["iou"] is None
    assert doc["mean_iou"] == pytest.approx(float(np.nanmean(r["iou"])))
    assert doc["prob_confusion"]["matrix"][5] == [None] * 6
    assert doc["run"] == {"split": "test"}
    json.dumps(doc, allow_nan=False)  # strict JSON


def test_metrics_document_one_model_is_the_object_several_is_a_mapping():
    one = metrics_document({"a": _result(0)})
    assert "per_class" in one
    two = metrics_document({"a": _result(0), "b": _result(1)})
    assert set(two) == {"a", "b"} and "per_class" in two["b"]
    with pytest.raises(ValueError, match="no results"):
        metrics_document({})


def test_table_markdown_layout_and_paper_block_is_labelled():
    r = _result(0)
    text = table_markdown({"ours": r}, caption="caption line")
    lines = text.splitlines()
    header = "| Model | " + " | ".join(GRASP_TYPES) + " | Average |"
    assert lines[2] == header
    ours = next(line for line in lines if line.startswith("| ours |"))
    cells = [c.strip() for c in ours.strip("|").split("|")]
    assert cells[1:6] == [f"{v:.2f}" for v in r["iou"][:5]]
    assert cells[6] == "n/a" and cells[7] == f"{r['mean_iou']:.2f}"
    assert "caption line" in text
    assert "not produced by this run" in text
    assert "| DeepLab-based (paper) | 0.63 | 0.58 | 0.71 | 0.56 | 0.61 | 0.52 | 0.60 |" in text
    assert "paper" not in table_markdown({"ours": r}, include_paper=False)


def test_paper_numbers_are_the_published_ones():
    # Average column equals the mean of the six published values to the paper's two decimals.
    for values in PAPER_TABLE1.values():
        assert len(values) == 7
        assert round(sum(values[:6]) / 6, 2) == pytest.approx(values[6], abs=0.011)


def test_write_reports_writes_all_files(tmp_path):
    results = {"m1": _result(0), "m2": _result(1)}
    paths = write_reports(tmp_path / "out", results, meta={"m1": {"x": 1}}, caption="c")
    assert {p.name for p in paths.values()} == {
        "metrics.json",
        "per_class_iou.csv",
        "table.md",
        "confusion_matrix.png",
        "iou_bars.png",
    }
    doc = json.loads(paths["metrics"].read_text())
    assert doc["m1"]["run"] == {"x": 1} and doc["m2"]["run"] == {}
    with paths["csv"].open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2 * 7
    row = next(r for r in rows if r["model"] == "m2" and r["class"] == "pinch")
    assert float(row["iou"]) == pytest.approx(results["m2"]["iou"][3], abs=1e-6)
    assert int(row["tp"]) == results["m2"]["tp"][3]
    tripod = next(r for r in rows if r["model"] == "m1" and r["class"] == "tripod")
    assert tripod["iou"] == ""  # NaN
    mean = next(r for r in rows if r["model"] == "m1" and r["class"] == "mean")
    assert math.isclose(float(mean["iou"]), results["m1"]["mean_iou"], abs_tol=1e-6)
    for key in ("confusion", "bars"):
        data = paths[key].read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
    assert not list((tmp_path / "out").glob(".*.tmp"))  # atomic writes leave no temp files
