"""The own-data journey on a tiny set, end to end: label photos through the annotation server's
HTTP API, import the labelme files into a dataset, split it, fine-tune with `--config own`,
evaluate, export, and run the model card's ONNX snippet with only onnxruntime, numpy and OpenCV."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch

pytest.importorskip("onnxruntime")
pytest.importorskip("onnx")

H, W = 60, 80
TYPES = ("power", "pinch")


def _photo(i: int) -> tuple[np.ndarray, list[list[float]], str]:
    """A photo (H, W, 3) RGB of one box on a textured table, its outline (x, y) and its type."""
    rng = np.random.default_rng(i)
    image = np.clip(rng.normal(110, 12, (H, W, 3)), 0, 255).astype(np.uint8)
    x0, y0 = int(rng.integers(5, 30)), int(rng.integers(5, 20))
    x1, y1 = x0 + int(rng.integers(20, 40)), y0 + int(rng.integers(15, 30))
    kind = TYPES[i % 2]
    colour = (200, 40, 40) if kind == "power" else (40, 60, 210)
    cv2.rectangle(image, (x0, y0), (x1, y1), colour, thickness=-1)
    return image, [[x0, y0], [x1, y0], [x1, y1], [x0, y1]], kind


@pytest.mark.slow
def test_own_data_walkthrough(tmp_path: Path) -> None:
    from annotate.store import prepare_root
    from eval.cli import main as eval_main
    from gtd.cli import main as data_main
    from models import build_model, load_predictor, save_checkpoint
    from models.export import main as export_main
    from tests.annotate.live_server import serving
    from tests.models.test_export import run_card_snippet
    from train.train import main as train_main

    # 1. photos in a folder, labelled through gtd-annotate's HTTP API
    photos = tmp_path / "photos"
    (photos / "images").mkdir(parents=True)
    shapes = {}
    for i in range(12):
        image, outline, kind = _photo(i)
        cv2.imwrite(
            str(photos / "images" / f"photo{i:02d}.png"), cv2.cvtColor(image, cv2.COLOR_RGB2BGR)
        )
        shapes[f"photo{i:02d}"] = (outline, kind)
    root, _ = prepare_root(photos)
    with serving(root) as live:
        status, listing = live.get_json("/api/images")
        assert status == 200 and len(listing["images"]) == 12
        for image_id, (outline, kind) in shapes.items():
            doc = {
                "version": "5.5.0",
                "flags": {"review": "accepted"},
                "shapes": [
                    {
                        "label": kind,
                        "points": outline,
                        "group_id": None,
                        "shape_type": "polygon",
                        "flags": {},
                    }
                ],
                "imagePath": f"{image_id}.png",
                "imageData": None,
                "imageHeight": H,
                "imageWidth": W,
            }
            assert live.put_json(f"/api/labels/{image_id}", doc)[0] == 200
        status, listing = live.get_json("/api/images")
        assert all(item["labelled"] for item in listing["images"])

    # 2. import the labelme files into a new dataset, 3. split it
    data = tmp_path / "own"
    assert data_main(["import-labelme", str(root / "labels"), str(data)]) == 0
    assert data_main(["validate", str(data)]) == 0
    assert (
        data_main(
            [
                "split",
                str(data),
                "--status",
                "accepted",
                "--test-fraction",
                "0.25",
                "--val-fraction",
                "0.25",
            ]
        )
        == 0
    )

    # 4. fine-tune with the own recipe from a start checkpoint, a few steps
    start = tmp_path / "start.pt"
    torch.manual_seed(0)
    save_checkpoint(
        start,
        model=build_model("lraspp_mobilenet_v3", in_channels=3).eval(),
        model_name="lraspp_mobilenet_v3",
        model_kwargs={"in_channels": 3},
        input_size=(48, 64),
    )
    run = tmp_path / "run"
    rc = train_main(
        ["--config", "own", "--data", str(data), "--out", str(run), "--weights", str(start),
         "model.name=lraspp_mobilenet_v3", "data.size=[48,64]", "data.workers=0",
         "steps=6", "steps_per_image=0", "eval_every=3", "batch_size=2", "log_images=0"]
    )  # fmt: skip
    assert rc == 0
    config = (run / "config.yaml").read_text()
    assert str(start) in config and "init_sha256" in config
    assert json.loads((run / "start_metrics.json").read_text())["split"] == "val"

    # 5. evaluate on test
    assert (
        eval_main(
            [
                "--checkpoint",
                str(run / "best.pt"),
                "--data",
                str(data),
                "--out",
                str(tmp_path / "eval"),
                "--no-progress",
            ]
        )
        == 0
    )
    metrics = json.loads((tmp_path / "eval" / "metrics.json").read_text())
    assert metrics["split"] == "test" and metrics["num_images"] == 3

    # 6. export at the training size; 7. the card's snippet gives the checkpoint's probabilities
    export = tmp_path / "export"
    assert export_main([str(run / "best.pt"), "--out", str(export), "--format", "onnx"]) == 0
    card = json.loads((export / "model.json").read_text())
    assert card["input"]["run_size"] == [48, 64]
    assert card["training"]["provenance"]["init"] == str(start)
    predictor = load_predictor(run / "best.pt")
    photo = photos / "images" / "photo00.png"
    probs, _ = run_card_snippet(export, tmp_path, photo)
    image = cv2.cvtColor(cv2.imread(str(photo)), cv2.COLOR_BGR2RGB)
    np.testing.assert_allclose(probs, predictor.probs(image), rtol=0, atol=1e-4)
