"""gtd-sim-check --vision-only and the oracle's s* in results.csv (sim_check.vision_check)."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gtd.objects import OBJECTS
from gtd.taxonomy import GRASP_TYPES

# torchvision (and triton with it) must load before any Mesa EGL context exists
from sim_check.experiment import main
from sim_check.grasp.search import Budget
from sim_check.results import EXTRA_FIELDS, FIELDS, read_results
from sim_check.spec import TrialSpec, placement
from sim_check.trial import trial_rows
from sim_check.vision_check import VISION_FIELDS, compare_frame, vision_summary
from tests.tiny_data import make_checkpoint


class _Stub:
    """A predictor stand-in returning fixed maps (what `analyze_image` needs of a Predictor)."""

    def __init__(self, maps: np.ndarray) -> None:
        self.maps = maps.astype(np.float32)
        self.thresholds = np.full(6, 0.5, np.float32)

    def probs(self, image: np.ndarray, depth: Any = None, *, size: Any = "trained") -> np.ndarray:
        return self.maps


@pytest.fixture(scope="module")
def frame_and_scene() -> tuple[dict[str, np.ndarray], Any]:
    from sim_check.grasp.hands import get_hand
    from sim_check.grasp.scene import TrialScene, start_frame, trial_camera

    xy, yaw = placement(3, "tomato_soup_can", 0)
    scene = TrialScene(
        get_hand("gripper"),
        OBJECTS["tomato_soup_can"],
        xy=xy,
        yaw=yaw,
        camera=trial_camera(width=320, height=240),
    )
    frame = start_frame(scene)
    return frame, scene


def test_the_oracle_against_itself_and_against_a_wrong_model(frame_and_scene: Any) -> None:
    from sim_check.grasp.scene import oracle_masks

    frame, scene = frame_and_scene
    truth = oracle_masks(frame["geom"], scene)
    same = compare_frame(frame, scene, _Stub(truth))  # type: ignore[arg-type]
    assert same["grasp_type"] == same["oracle_grasp_type"] == "large_wrap"
    assert same["point_error_mm"] == 0.0 and same["roi_on_object"] == 1
    # a model that calls the whole object "tripod" and puts its mass in a far corner of the ROI
    wrong = np.zeros_like(truth, dtype=np.float32)
    on_object = truth.any(axis=0)
    wrong[5] = on_object
    ys, xs = np.nonzero(on_object)
    wrong[5, ys.min() : ys.min() + 4, xs.min() : xs.max() + 1] = 0.0
    other = compare_frame(frame, scene, _Stub(wrong))  # type: ignore[arg-type]
    assert other["grasp_type"] == "tripod" and other["oracle_grasp_type"] == "large_wrap"
    assert other["model"].roi == other["oracle"].roi  # one ROI for both
    # and a model whose maps sit off the object: its point is far from the oracle's
    shifted = np.roll(truth, 60, axis=2).astype(np.float32)
    far = compare_frame(frame, scene, _Stub(shifted))  # type: ignore[arg-type]
    assert far["point_error_mm"] > 20


def test_a_model_choosing_either_of_the_oracles_tied_types_agrees() -> None:
    from sim_check.grasp.hands import get_hand
    from sim_check.grasp.scene import TrialScene, oracle_masks, start_frame, trial_camera

    # the apple's body carries power and precision on the same pixels: the oracle's scores tie
    scene = TrialScene(
        get_hand("gripper"), OBJECTS["apple"], camera=trial_camera(width=320, height=240)
    )
    frame = start_frame(scene)
    truth = oracle_masks(frame["geom"], scene).astype(np.float32)
    precision_only = truth.copy()
    precision_only[2] = 0.0  # the model sees precision where the labels say power and precision
    result = compare_frame(frame, scene, _Stub(precision_only))  # type: ignore[arg-type]
    assert result["oracle_grasp_type"] == "power"
    assert result["oracle_tied_types"] == ("power", "precision")
    assert result["grasp_type"] == "precision"
    row = {**result, "oracle_tied_types": "|".join(result["oracle_tied_types"])}
    s = vision_summary([row])
    assert s["agreement"] == 1.0 and s["agreement_strict"] == 0.0
    # p on the apple's body, which affords precision: accepted, on the object
    assert result["accepted"] == 1 and result["on_object"] == 1
    assert s["accepted_rate"] == 1.0 and s["on_object_rate"] == 1.0


def test_a_point_is_accepted_only_for_the_types_of_the_part_under_it() -> None:
    from sim_check.grasp.hands import get_hand
    from sim_check.grasp.scene import TrialScene, start_frame, trial_camera
    from sim_check.vision_check import point_checks

    scene = TrialScene(
        get_hand("gripper"), OBJECTS["mug"], camera=trial_camera(width=320, height=240)
    )
    frame = start_frame(scene)
    for part, gid in zip(scene.obj.parts, scene.object_geoms, strict=True):
        ys, xs = np.nonzero(frame["geom"] == gid)
        if len(xs) == 0:
            continue
        p = (int(xs[len(xs) // 2]), int(ys[len(ys) // 2]))
        for t in GRASP_TYPES:
            checks = point_checks(frame["geom"], scene, p, t)
            assert checks == {"accepted": int(t in part.grasp_types), "on_object": 1}
    table = np.nonzero(~np.isin(frame["geom"], scene.object_geoms))
    off = (int(table[1][0]), int(table[0][0]))
    assert point_checks(frame["geom"], scene, off, "power") == {"accepted": 0, "on_object": 0}


def test_summary_counts() -> None:
    rows = [
        {
            "grasp_type": "power",
            "oracle_grasp_type": "power",
            "point_error_mm": 5.0,
            "roi_on_object": 1,
        },
        {
            "grasp_type": "pinch",
            "oracle_grasp_type": "power",
            "point_error_mm": 30.0,
            "roi_on_object": 0,
        },
        {
            "grasp_type": "power",
            "oracle_grasp_type": "power",
            "point_error_mm": "",
            "roi_on_object": 1,
        },
    ]
    s = vision_summary(rows)
    assert s["frames"] == 3 and s["agreement"] == pytest.approx(2 / 3)
    assert s["agreement_strict"] == pytest.approx(2 / 3)
    # the second frame's oracle had pinch tied with power: pinch agrees, but not strictly
    rows[1]["oracle_tied_types"] = "power|pinch"
    s = vision_summary(rows)
    assert s["agreement"] == 1.0 and s["agreement_strict"] == pytest.approx(2 / 3)
    assert s["median_point_error_mm"] == pytest.approx(17.5)
    assert s["within_20mm"] == pytest.approx(1 / 3) and s["roi_hit_rate"] == pytest.approx(2 / 3)


@pytest.fixture(scope="module")
def tiny_checkpoint(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("ckpt") / "tiny.pt"
    make_checkpoint(path, seed=None, input_size=(60, 80))
    return path


def test_vision_only_cli(
    tiny_checkpoint: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "vision"
    args = ["--hand", "gripper", "--objects", "apple,banana", "--trials", "2", "--width", "160",
            "--height", "120", "--seed", "5", "--out", str(out)]  # fmt: skip
    assert main([*args, "--checkpoint", str(tiny_checkpoint), "--vision-only"]) == 0
    printed = capsys.readouterr().out
    assert (
        "s* agreement" in printed and "median point error" in printed and "ROI hit rate" in printed
    )
    assert "s* accepted" in printed and "p on the object" in printed
    with (out / "vision.csv").open() as f:
        reader = csv.DictReader(f)
        rows = list(reader)
    assert tuple(reader.fieldnames or ()) == VISION_FIELDS
    assert [(r["object"], r["trial"]) for r in rows] == [
        ("apple", "0"), ("apple", "1"), ("banana", "0"), ("banana", "1")
    ]  # fmt: skip
    for r in rows:
        assert r["grasp_type"] in GRASP_TYPES and r["oracle_grasp_type"] in GRASP_TYPES
        assert r["roi_on_object"] in ("0", "1")
        assert r["accepted"] in ("0", "1") and r["on_object"] in ("0", "1")
        assert r["object_set"] == "ycb6"  # both are YCB objects, run as a list of names
        assert r["point_error_mm"] == "" or float(r["point_error_mm"]) >= 0
    doc = json.loads((out / "vision.json").read_text())
    assert doc["summary"]["frames"] == 4 and doc["model"]["input_size"] == [60, 80]
    assert not (out / "results.csv").exists()  # no physics ran
    assert main([*args, "--oracle-prior", "--vision-only"]) == 2
    assert "give --checkpoint" in capsys.readouterr().err


def test_results_record_the_oracles_grasp_type(tiny_checkpoint: Path, tmp_path: Path) -> None:
    spec = TrialSpec(
        "gripper", "apple", 0, 0, False, str(tiny_checkpoint), Budget(1), None, 160, 120
    )
    rows = trial_rows(spec)
    assert set(rows[0]) == set(FIELDS) | set(EXTRA_FIELDS)
    assert rows[0]["oracle_grasp_type"] in GRASP_TYPES and rows[1]["oracle_grasp_type"] == ""
    oracle = trial_rows(TrialSpec("gripper", "apple", 0, 0, True, None, Budget(1), None, 160, 120))
    assert oracle[0]["oracle_grasp_type"] == oracle[0]["grasp_type"]
    assert rows[0]["oracle_grasp_type"] == oracle[0]["grasp_type"]  # the same frame and ROI
    # a results.csv written before the column existed still resumes
    old = tmp_path / "results.csv"
    fields = [f for f in FIELDS if f != "oracle_grasp_type"]
    with old.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    back = read_results(old)
    assert [r["oracle_grasp_type"] for r in back] == ["", ""]
