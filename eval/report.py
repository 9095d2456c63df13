"""Evaluation reports: `metrics.json`, `per_class_iou.csv`, the paper's Table 1 in Markdown, the
probability confusion heatmap and a per-class IoU bar chart comparing models.

Every writer takes `results`, a mapping from model name to the dict `MultiLabelMeter.compute()`
returns (plus optional `meta`), and writes atomically. Figures use matplotlib's object API (no
pyplot state), so they work headless and in threads.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.figure import Figure

from gtd.io import atomic_write_bytes, atomic_write_text
from gtd.taxonomy import GRASP_TYPES

PAPER_TABLE1: dict[str, tuple[float, ...]] = {
    "DeepLab-based": (0.63, 0.58, 0.71, 0.56, 0.61, 0.52, 0.60),
    "SegNet-based": (0.51, 0.56, 0.41, 0.61, 0.46, 0.48, 0.50),
}
"""Deng et al. 2019, Table 1: per-class IoU on the real GTD test split (six types, then the average).
Published numbers for reference only; nothing in this toolkit produced them."""

PAPER_CITATION = "Deng et al., Frontiers in Neurorobotics 13:60 (2019), Table 1"

CSV_COLUMNS = (
    "model",
    "class",
    "iou",
    "precision",
    "recall",
    "f1",
    "threshold",
    "tp",
    "fp",
    "fn",
    "tn",
    "support",
)

__all__ = [
    "CSV_COLUMNS",
    "PAPER_CITATION",
    "PAPER_TABLE1",
    "confusion_figure",
    "iou_bars_figure",
    "metrics_document",
    "model_summary",
    "per_class_rows",
    "table_markdown",
    "write_reports",
]


def _num(x: Any) -> float | int | None:
    """JSON-safe scalar: NaN becomes null (strict JSON has no NaN), numpy types become Python."""
    if isinstance(x, np.integer | int) and not isinstance(x, bool):
        return int(x)
    value = float(x)
    return None if math.isnan(value) else value


def _fmt(x: float | None, digits: int = 2) -> str:
    return "n/a" if x is None or math.isnan(x) else f"{x:.{digits}f}"


def model_summary(
    result: Mapping[str, Any], *, meta: Mapping[str, Any] | None = None
) -> dict[str, Any]:
    """The stable per-model object of `metrics.json`.

    Args:
        result: `MultiLabelMeter.compute()` output.
        meta: extra run information stored under "run" (split, data root, checkpoint, ...).

    Returns:
        {"split" (meta's "split", else None), "per_class": {name: {"iou", "precision", "recall",
        "f1", "threshold", "tp", "fp", "fn", "tn", "support"}}, "mean_iou", "mean_precision",
        "mean_recall", "mean_f1",
        "pixel_accuracy", "num_images", "num_pixels", "empty_class", "prob_confusion": {"classes",
        "matrix" (rows = ground truth, columns = mean predicted probability), "no_label"}, "run"}.
        Undefined values (NaN) are null.
    """
    names = list(result["class_names"])
    per_class = {}
    for i, name in enumerate(names):
        per_class[name] = {
            "iou": _num(result["iou"][i]),
            "precision": _num(result["precision"][i]),
            "recall": _num(result["recall"][i]),
            "f1": _num(result["f1"][i]),
            "threshold": _num(result["thresholds"][i]),
            "tp": _num(result["tp"][i]),
            "fp": _num(result["fp"][i]),
            "fn": _num(result["fn"][i]),
            "tn": _num(result["tn"][i]),
            "support": _num(result["support"][i]),
        }
    return {
        # the split these numbers were measured on ("val" for model selection, "test" for reports)
        "split": (meta or {}).get("split"),
        "per_class": per_class,
        "mean_iou": _num(result["mean_iou"]),
        "mean_precision": _num(result["mean_precision"]),
        "mean_recall": _num(result["mean_recall"]),
        "mean_f1": _num(result["mean_f1"]),
        "pixel_accuracy": _num(result["pixel_accuracy"]),
        "num_images": int(result["num_images"]),
        "num_pixels": int(result["num_pixels"]),
        "empty_class": result["empty_class"],
        "prob_confusion": {
            "classes": names,
            "rows": "ground-truth type",
            "columns": "mean predicted probability of each type over the row type's pixels",
            "matrix": [[_num(v) for v in row] for row in result["prob_confusion"]],
            "no_label": [_num(v) for v in result["prob_confusion_none"]],
        },
        "run": dict(meta or {}),
    }


def metrics_document(
    results: Mapping[str, Mapping[str, Any]],
    *,
    meta: Mapping[str, Mapping[str, Any]] | None = None,
    by_set: Mapping[str, Mapping[str, Mapping[str, Any]]] | None = None,
) -> dict[str, Any]:
    """`metrics.json` content: the per-model object for one model, {name: object} for several.

    `by_set` (model -> object set -> `MultiLabelMeter.compute()`) adds "object_sets": {set:
    {"mean_iou", "iou" per class, "num_images"}} to each model's object."""
    if not results:
        raise ValueError("no results to report")
    meta = meta or {}
    docs = {name: model_summary(r, meta=meta.get(name)) for name, r in results.items()}
    for name, per_set in (by_set or {}).items():
        docs[name]["object_sets"] = {
            s: {
                "mean_iou": _num(r["mean_iou"]),
                "iou": {c: _num(v) for c, v in zip(r["class_names"], r["iou"], strict=True)},
                "num_images": int(r["num_images"]),
            }
            for s, r in per_set.items()
        }
    return next(iter(docs.values())) if len(docs) == 1 else docs


def per_class_rows(results: Mapping[str, Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Long-format rows (one per model and class, then one "mean" row per model) for the CSV."""
    rows: list[dict[str, Any]] = []
    for model, r in results.items():
        for i, name in enumerate(r["class_names"]):
            rows.append(
                {
                    "model": model,
                    "class": name,
                    **{k: r[k][i] for k in ("iou", "precision", "recall", "f1")},
                    "threshold": r["thresholds"][i],
                    **{k: int(r[k][i]) for k in ("tp", "fp", "fn", "tn", "support")},
                }
            )
        rows.append(
            {
                "model": model,
                "class": "mean",
                **{k: r[f"mean_{k}"] for k in ("iou", "precision", "recall", "f1")},
                "threshold": "",
                **{k: int(np.sum(r[k])) for k in ("tp", "fp", "fn", "tn", "support")},
            }
        )
    return rows


def _csv_text(rows: list[dict[str, Any]]) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow(
            {
                k: (
                    ""
                    if isinstance(v, float) and math.isnan(v)
                    else (f"{v:.6f}" if isinstance(v, float) else v)
                )
                for k, v in row.items()
            }
        )
    return buf.getvalue()


def table_markdown(
    results: Mapping[str, Mapping[str, Any]],
    *,
    caption: str = "",
    include_paper: bool = True,
    by_set: Mapping[str, Mapping[str, Mapping[str, Any]]] | None = None,
) -> str:
    """The paper's Table 1 layout: rows = models, columns = the six grasp types + average IoU.
    With `by_set`, a second table gives the IoU per object set the images came from.

    Args:
        results: model name -> `MultiLabelMeter.compute()` output.
        caption: a line under our table (split, thresholds, empty-class rule ...).
        include_paper: append the paper's published GTD numbers as a separate, labelled block.
    """
    names = list(next(iter(results.values()))["class_names"]) if results else list(GRASP_TYPES)
    header = "| Model | " + " | ".join(names) + " | Average |"
    rule = "|---|" + "---:|" * (len(names) + 1)
    lines = ["Per-class IoU (this run)", "", header, rule]
    for model, r in results.items():
        cells = [_fmt(v) for v in r["iou"]] + [_fmt(r["mean_iou"])]
        lines.append(f"| {model} | " + " | ".join(cells) + " |")
    if caption:
        lines += ["", caption]
    if by_set:
        lines += [
            "",
            "Per-class IoU per object set",
            "",
            "| Model | Object set | Images | " + " | ".join(names) + " | Average |",
            "|---|---|---:|" + "---:|" * (len(names) + 1),
        ]
        for model, per_set in by_set.items():
            for set_name, r in per_set.items():
                cells = [_fmt(v) for v in r["iou"]] + [_fmt(r["mean_iou"])]
                lines.append(
                    f"| {model} | {set_name} | {r['num_images']} | " + " | ".join(cells) + " |"
                )
    if include_paper and names == list(GRASP_TYPES):
        lines += [
            "",
            f"Published results of the paper on the real GTD ({PAPER_CITATION}), for reference only:"
            " not produced by this run, other data.",
            "",
            "| Paper's model (GTD) | " + " | ".join(names) + " | Average |",
            rule,
        ]
        for model, values in PAPER_TABLE1.items():
            lines.append(f"| {model} (paper) | " + " | ".join(f"{v:.2f}" for v in values) + " |")
    return "\n".join(lines) + "\n"


def _png_bytes(fig: Figure) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120, bbox_inches="tight")
    return buf.getvalue()


def confusion_figure(results: Mapping[str, Mapping[str, Any]]) -> Figure:
    """The paper's probability confusion matrix, one labelled heatmap per model, side by side.

    Row = ground-truth type, column = mean predicted probability of each type over that type's
    pixels; each cell carries its value, rows of types absent from the ground truth are grey.
    """
    n = len(results)
    fig = Figure(figsize=(5.2 * n + 0.8, 4.8), layout="constrained")
    axes = fig.subplots(1, n, squeeze=False)[0]
    image = None
    for ax, (model, r) in zip(axes, results.items(), strict=True):
        names = list(r["class_names"])
        m = np.asarray(r["prob_confusion"], dtype=np.float64)
        cmap = matplotlib.colormaps["viridis"].with_extremes(bad="lightgrey")
        image = ax.imshow(np.ma.masked_invalid(m), vmin=0.0, vmax=1.0, cmap=cmap)
        ax.set_xticks(range(len(names)), names, rotation=40, ha="right")
        ax.set_yticks(range(len(names)), names)
        ax.set_xlabel("predicted type (mean probability)")
        ax.set_ylabel("ground-truth type")
        ax.set_title(model)
        for i in range(m.shape[0]):
            for j in range(m.shape[1]):
                v = m[i, j]
                text = "n/a" if math.isnan(v) else f"{v:.2f}"
                colour = "black" if math.isnan(v) or v > 0.6 else "white"
                ax.text(j, i, text, ha="center", va="center", fontsize=8, color=colour)
    if image is not None:
        fig.colorbar(image, ax=list(axes), shrink=0.85, label="mean predicted probability")
    return fig


def iou_bars_figure(
    results: Mapping[str, Mapping[str, Any]], *, include_paper: bool = True
) -> Figure:
    """Grouped bars of per-class IoU (and the average), one bar per model; the paper's published
    GTD numbers as hatched, labelled reference bars."""
    names = list(next(iter(results.values()))["class_names"])
    groups = [*names, "average"]
    series: list[tuple[str, np.ndarray, dict[str, Any]]] = []
    for model, r in results.items():
        values = np.append(np.asarray(r["iou"], dtype=np.float64), r["mean_iou"])
        series.append((model, values, {}))
    if include_paper and names == list(GRASP_TYPES):
        for model, paper in PAPER_TABLE1.items():
            style: dict[str, Any] = {
                "hatch": "//",
                "fill": False,
                "edgecolor": "grey" if "SegNet" in model else "black",
            }
            series.append((f"{model}, paper (real GTD)", np.array(paper), style))
    fig = Figure(figsize=(7.5 + 0.5 * len(series), 4.2), layout="constrained")
    ax = fig.subplots()
    width = 0.8 / len(series)
    x = np.arange(len(groups))
    for k, (label, values, style) in enumerate(series):
        heights = np.nan_to_num(values, nan=0.0)
        bars = ax.bar(x - 0.4 + width * (k + 0.5), heights, width, label=label, **style)
        for bar, v in zip(bars, values, strict=True):
            if math.isnan(v):
                ax.text(
                    bar.get_x() + bar.get_width() / 2,
                    0.01,
                    "n/a",
                    ha="center",
                    va="bottom",
                    fontsize=6,
                    rotation=90,
                )
    ax.set_xticks(x, groups, rotation=20)
    ax.set_ylim(0, 1)
    ax.set_ylabel("IoU")
    ax.set_title("Per-class IoU")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    return fig


def write_reports(
    out_dir: str | os.PathLike[str],
    results: Mapping[str, Mapping[str, Any]],
    *,
    meta: Mapping[str, Mapping[str, Any]] | None = None,
    caption: str = "",
    include_paper: bool = True,
    by_set: Mapping[str, Mapping[str, Mapping[str, Any]]] | None = None,
) -> dict[str, Path]:
    """Write metrics.json, per_class_iou.csv, table.md, confusion_matrix.png and iou_bars.png.
    `by_set`: model -> object set -> result, reported beside the whole split's.

    Returns:
        name -> path of each file written.
    """
    if not results:
        raise ValueError("no results to report")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {
        "metrics": out / "metrics.json",
        "csv": out / "per_class_iou.csv",
        "table": out / "table.md",
        "confusion": out / "confusion_matrix.png",
        "bars": out / "iou_bars.png",
    }
    doc = metrics_document(results, meta=meta, by_set=by_set)
    atomic_write_text(paths["metrics"], json.dumps(doc, indent=2, allow_nan=False) + "\n")
    atomic_write_text(paths["csv"], _csv_text(per_class_rows(results)))
    atomic_write_text(
        paths["table"],
        table_markdown(results, caption=caption, include_paper=include_paper, by_set=by_set),
    )
    atomic_write_bytes(paths["confusion"], _png_bytes(confusion_figure(results)))
    atomic_write_bytes(
        paths["bars"], _png_bytes(iou_bars_figure(results, include_paper=include_paper))
    )
    return paths
