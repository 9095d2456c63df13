"""One trial: both methods share scene, budget and pre-filter; a checkpoint gives the prior through
the network; Ω's region is the analysis's."""

import numpy as np

import sim_check.grasp.baseline as baseline
import sim_check.grasp.ours as ours
import sim_check.vision.analysis as analysis
from models import build_model, save_checkpoint
from sim_check.grasp.search import Budget, TableFilter
from sim_check.results import EXTRA_FIELDS, FIELDS
from sim_check.spec import TrialSpec
from sim_check.trial import frame_omega, run_trial, trial_scene


def test_baseline_and_ours_share_the_scene_budget_prefilter_and_ranking(monkeypatch):
    calls = []
    real = ours.search

    def spy(scene, candidates, **kw):
        f = kw["prefilter"]
        calls.append(
            (
                kw["method"],
                id(scene),
                scene.state_key(),
                kw["budget"],
                kw["config"],
                type(f),
                f.clearance,
            )
        )
        return real(scene, candidates, **kw)

    monkeypatch.setattr(ours, "search", spy)
    monkeypatch.setattr(baseline, "search", spy)
    spec = TrialSpec("gripper", "tomato_soup_can", 0, 3, True, None, Budget(2, 2), None, 320, 240)
    result = run_trial(spec)
    rows = result.rows()
    assert [c[0] for c in calls] == ["prior", "baseline"]
    assert calls[0][1:] == calls[1][1:]
    assert calls[0][3] == Budget(2, 2) and calls[0][5] is TableFilter
    # p lies in the region the planner read, which lies in the part
    omega = result.perception.omega
    assert omega.region[omega.point[1], omega.point[0]] and not (omega.region & ~omega.part).any()
    assert [r["method"] for r in rows] == ["prior", "baseline"]
    for r in rows:
        assert set(r) == set(FIELDS) | set(EXTRA_FIELDS)
        assert 1 <= int(r["attempts"]) <= 2 and r["success"] in (0, 1)
        assert r["attempts_total"] <= 2 and r["feasible"] <= 2
        assert r["success_strict"] <= r["success"]
    assert rows[0]["grasp_type"] == "large_wrap"  # the can's mantle dominates the oracle ROI
    # the next-ranked types are analysed only for the turns of --switch-after (off here)
    assert result.perception.alternatives == ()
    seen = frame_omega(result.frame, trial_scene(spec), None, with_alternatives=True)
    assert seen.omega == omega and seen.alternatives
    assert omega.grasp_type not in [a.grasp_type for a in seen.alternatives]


def test_a_checkpoint_gives_the_prior_through_the_network(tmp_path, monkeypatch):
    model = build_model("lraspp_mobilenet_v3", num_classes=6)
    path = tmp_path / "tiny.pt"
    save_checkpoint(
        path, model=model, model_name="lraspp_mobilenet_v3", model_kwargs={"num_classes": 6}
    )
    seen = []
    real = analysis.visual_analysis

    def spy(image, probs, **kw):
        result = real(image, probs, **kw)
        seen.append((probs, kw.get("thresholds"), result[0][0]))
        return result

    monkeypatch.setattr(analysis, "visual_analysis", spy)
    spec = TrialSpec("gripper", "apple", 0, 0, False, str(path), Budget(1), None, 160, 120)
    rows = run_trial(spec).rows()
    ((probs, thresholds, omega),) = seen
    # the network's soft maps, not the oracle's 0/1 masks, with the checkpoint's thresholds
    assert probs.shape == (6, 120, 160) and thresholds is not None
    assert not np.isin(probs, (0.0, 1.0)).all()
    assert rows[0]["grasp_type"] == omega.grasp_type
    assert (rows[0]["point_x"], rows[0]["point_y"]) == tuple(omega.point)
    assert rows[0]["vision_seconds"] > 0


def test_a_given_target_is_omegas_roi_in_clutter():
    """`--target given`: ours gets the target's box, as a detector's, so Ω's point is on it."""
    from gtd.objects import YCB6
    from sim_check.trial import target_box

    spec = TrialSpec(
        "gripper", "banana", 0, 2, True, None, Budget(1), None, 160, 120,
        clutter=3, pool=YCB6, target="given",
    )  # fmt: skip
    result = run_trial(spec)
    scene_box = target_box(result.frame, _scene_of(spec))
    assert result.perception.omega.roi == scene_box and result.perception.saliency is None
    assert result.on_target and result.rows()[0]["roi_on_target"] == 1


def _scene_of(spec):
    from sim_check.trial import trial_scene

    scene = trial_scene(spec)
    scene.reset()
    return scene


def test_the_roi_mask_keeps_the_roi_off_the_table_s_far_edge(monkeypatch):
    # a development frame whose most salient region is the table's far edge against the backdrop
    # (docs/results/sim_check/planner_dev/roi_depth): the mask puts Ω's point on the tea cup
    import sim_check.spec
    from sim_check.grasp.scene import Frame, start_frame
    from sim_check.spec import object_names
    from sim_check.trial import point_on_target

    object_names("tune")
    # the tea cup's place among the objects a `--objects tune` run registers (other tests
    # register more objects, which would move the placement)
    monkeypatch.setattr(sim_check.spec, "object_index", lambda name: 24)
    spec = TrialSpec("shadow", "tea_cup", 0, 1, True, None, Budget(1), None, placement="table")
    scene = trial_scene(spec)
    frame = Frame(**start_frame(scene))
    paper = frame_omega(frame, scene, None, roi_mask="none").omega
    masked = frame_omega(frame, scene, None).omega
    assert paper.point[1] < 20 and not point_on_target(frame, scene, paper.point)
    assert point_on_target(frame, scene, masked.point)
