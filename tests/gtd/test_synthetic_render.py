"""Tests for gtd.synthetic_scene and gtd.synthetic_render: exact masks, determinism, geometry, physics."""

import dataclasses

import mujoco
import numpy as np
import pytest

from gtd.camera import Camera
from gtd.objects import OBJECTS, part_grasp_bits
from gtd.synthetic_render import SyntheticRenderer
from gtd.synthetic_scene import (
    Look,
    Placement,
    SceneConfig,
    intrinsics,
    sample_rng,
    sample_scene,
)
from gtd.taxonomy import NUM_CLASSES

TINY = SceneConfig(width=64, height=48)


@pytest.fixture(scope="module")
def tiny():
    with SyntheticRenderer(TINY) as r:
        yield r


@pytest.fixture(scope="module")
def small():
    with SyntheticRenderer(SceneConfig(width=160, height=120)) as r:
        yield r


def _bits_by_name(model: mujoco.MjModel) -> np.ndarray:
    """Grasp-type bits per geom worked out from geom names alone ("{object}_{k}/{part}")."""
    bits = np.zeros(model.ngeom, np.uint8)
    for g in range(model.ngeom):
        name = model.geom(g).name
        if "/" not in name:
            continue
        instance, part = name.split("/")
        obj = instance.rsplit("_", 1)[0]
        if obj in OBJECTS:
            bits[g] = part_grasp_bits(OBJECTS[obj])[part]
    return bits


def _first_index_with(renderer, predicate, seed=0):
    for i in range(50):
        if predicate(sample_scene(sample_rng(seed, i), renderer.config)):
            return i
    raise AssertionError("no such scene in 50 draws")


def test_masks_agree_with_mujoco_segmentation(tiny):
    """Two images: geom ids equal mujoco.Renderer's segmentation; masks are the parts' bits."""
    model = tiny.scene_model.model
    by_name = _bits_by_name(model)
    np.testing.assert_array_equal(tiny.scene_model.geom_bits, by_name)
    with_distractors = _first_index_with(
        tiny, lambda s: len(s.distractors) >= 2 and len(s.placements) >= 2
    )
    for index in (0, with_distractors):
        sample = tiny.render(seed=0, index=index)
        with mujoco.Renderer(model, TINY.height, TINY.width) as ref:
            ref.enable_segmentation_rendering()
            ref.update_scene(tiny.scene_model.data, camera="cam")
            seg = ref.render()
        ref_ids = np.where(seg[..., 1] == mujoco.mjtObj.mjOBJ_GEOM, seg[..., 0], -1)
        np.testing.assert_array_equal(sample.geom_ids, ref_ids)
        expected = np.where(ref_ids >= 0, by_name[np.maximum(ref_ids, 0)], 0)
        for k in range(NUM_CLASSES):
            np.testing.assert_array_equal(sample.masks[k], (expected >> k) & 1 == 1)
        assert sample.masks.any()
        # unlabelled geoms (table, floor, distractors) carry no label
        names = np.array([model.geom(g).name for g in range(model.ngeom)])
        visible = np.unique(sample.geom_ids[sample.geom_ids >= 0])
        for g in visible:
            labelled = sample.masks[:, sample.geom_ids == g].any()
            assert labelled == (not names[g].startswith(("table", "floor", "distractor"))), names[g]
    assert any(n.startswith("distractor") for n in names[visible]), "a distractor should be in view"


def test_rendering_is_deterministic_for_a_seed(tiny):
    a = tiny.render(seed=3, index=7)
    tiny.render(seed=3, index=8)  # state from another image must not leak
    b = tiny.render(seed=3, index=7)
    for field in ("image", "depth", "masks", "geom_ids"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    assert a.scene == b.scene
    c = tiny.render(seed=4, index=7)
    assert not np.array_equal(a.image, c.image)
    assert sample_scene(sample_rng(5, 1), TINY) == sample_scene(sample_rng(5, 1), TINY)
    assert sample_scene(sample_rng(5, 1), TINY) != sample_scene(sample_rng(5, 2), TINY)


def test_outputs_have_the_documented_types(tiny):
    s = tiny.render(seed=0, index=2)
    assert s.image.shape == (48, 64, 3) and s.image.dtype == np.uint8
    assert s.depth.shape == (48, 64) and s.depth.dtype == np.float32
    assert s.masks.shape == (NUM_CLASSES, 48, 64) and s.masks.dtype == bool
    assert (s.depth >= 0).all() and np.isfinite(s.depth).all()
    assert (s.depth[s.masks.any(axis=0)] > 0.1).all()  # labelled surfaces have a depth


@pytest.mark.parametrize("name", list(OBJECTS))
def test_every_object_renders_with_its_labels(small, name):
    """Each object alone under the camera: visible, and only its own parts' labels appear."""
    base = sample_scene(sample_rng(0, 0), small.config)
    spec = OBJECTS[name]
    placement = Placement(
        instance=f"{name}_0",
        object=name,
        pos=(0.0, 0.0, 0.0),
        quat=(1.0, 0.0, 0.0, 0.0),
        rgba={p.name: (0.8, 0.5, 0.3, 1.0) for p in spec.parts},
        look=Look(-1, 1.0, 0.2, 0.2),
    )
    scene = dataclasses.replace(
        base,
        placements=(placement,),
        distractors=(),
        camera=dataclasses.replace(
            base.camera, **_pose(Camera.look_at((0.3, -0.3, 0.45), (0.0, 0.0, 0.03)))
        ),
    )
    s = small.render_scene(scene)
    allowed = 0
    for b in part_grasp_bits(spec).values():
        allowed |= b
    seen = 0
    for k in range(NUM_CLASSES):
        if s.masks[k].any():
            seen |= 1 << k
    assert seen != 0 and seen & ~allowed == 0
    assert s.masks.any(axis=0).sum() >= 20


def _pose(camera):
    return {"pos": camera.pos, "forward": camera.forward, "roll": camera.roll}


def test_depth_and_intrinsics_back_project_onto_the_table(small):
    """Pixels of the table top, back-projected with the intrinsics and depth, lie at z = 0 (to
    1e-5 m; half a pixel off in cx or 1 % off in fx gives errors of 1e-4 m and more here)."""
    s = small.render(seed=1, index=1)
    k = intrinsics(small.config)
    model = small.scene_model.model
    top = model.geom("table/top").id
    rows, cols = np.nonzero(s.geom_ids == top)
    assert rows.size > 100
    z = s.depth[rows, cols].astype(np.float64)
    cam_xyz = np.stack([(cols - k["cx"]) / k["fx"] * z, -(rows - k["cy"]) / k["fy"] * z, -z])
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.asarray(s.scene.camera.quat, np.float64))
    world = rot.reshape(3, 3) @ cam_xyz + np.asarray(s.scene.camera.pos)[:, None]
    np.testing.assert_allclose(world[2], 0.0, atol=1e-5)
    # the scene's own Camera back-projects the same way
    points = s.scene.camera.backproject(s.depth, np.stack([cols, rows], axis=1))
    np.testing.assert_allclose(points, world.T, atol=1e-9)


def test_intrinsics_follow_fovy():
    k = intrinsics(SceneConfig(width=640, height=480, fovy=90.0))
    assert k["fy"] == pytest.approx(240.0) and k["fx"] == pytest.approx(240.0)
    assert (k["cx"], k["cy"]) == (319.5, 239.5)


def test_scene_steps_without_mujoco_warnings(tiny):
    index = _first_index_with(tiny, lambda s: len(s.placements) >= 3 and len(s.distractors) >= 1)
    scene = sample_scene(sample_rng(0, index), TINY)
    sm = tiny.scene_model
    sm.apply(scene)
    model, data = sm.model, sm.data
    start = {p.instance: np.array(p.pos) for p in scene.placements}
    for _ in range(250):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning), [w.number for w in data.warning]
    assert np.isfinite(data.qpos).all()
    for p in scene.placements:
        if p.quat[1:3] == (0.0, 0.0):  # standing objects (yaw only) stay where they were put
            adr = model.jnt_qposadr[model.joint(f"{p.instance}/joint").id]
            assert np.linalg.norm(data.qpos[adr : adr + 3] - start[p.instance]) < 0.01, p.object


def test_scenes_vary_and_respect_the_config():
    cfg = SceneConfig(
        objects=("mug", "banana"), max_objects=3, max_distractors=0, instances_per_object=1
    )
    scenes = [sample_scene(sample_rng(0, i), cfg) for i in range(30)]
    for s in scenes:
        assert 1 <= len(s.placements) <= 2 and not s.distractors
        assert {p.object for p in s.placements} <= {"mug", "banana"}
        assert len({p.instance for p in s.placements}) == len(s.placements)
    assert len({s.camera.pos for s in scenes}) == 30
    assert any(s.shadows for s in scenes) and not all(s.shadows for s in scenes)


def test_config_is_validated():
    with pytest.raises(ValueError, match="unknown objects"):
        SceneConfig(objects=("mug", "teapot"))
    with pytest.raises(ValueError, match="min_objects"):
        SceneConfig(min_objects=3, max_objects=2)
    with pytest.raises(ValueError, match="too small"):
        SceneConfig(width=4)


def test_experiment_layout_shows_one_object_as_the_grasping_experiment_sees_it():
    """The "experiment" layout's constants are those of sim_check's trial scene, and its scenes hold
    one standing object near the centre, seen from around the experiment's camera."""
    from gtd.objects import YCB6
    from gtd.synthetic_scene import (
        EXPERIMENT_DISTANCE,
        EXPERIMENT_ELEVATION,
        EXPERIMENT_LOOKAT,
        EXPERIMENT_TABLE_HALF,
        EXPERIMENT_XY,
    )
    from sim_check import experiment
    from sim_check.grasp import scene as trial

    cam = trial.trial_camera()
    target = np.asarray(EXPERIMENT_LOOKAT)
    ref_pos, ref_forward = np.asarray(cam.pos), np.asarray(cam.forward)
    assert np.linalg.norm(ref_pos - target) == pytest.approx(EXPERIMENT_DISTANCE)
    assert np.degrees(np.arcsin(-ref_forward[2])) == pytest.approx(EXPERIMENT_ELEVATION)
    assert np.cross(ref_forward, target - ref_pos) == pytest.approx(np.zeros(3), abs=1e-9)
    assert trial.TABLE_HALF[:2] == EXPERIMENT_TABLE_HALF and cam.fovy == SceneConfig().fovy
    xy, _ = experiment.placement(0, "banana", 3)
    assert max(map(abs, xy)) <= EXPERIMENT_XY
    config = SceneConfig(width=64, height=48, objects=YCB6, layout="experiment")
    assert config.to_dict()["layout"] == "experiment" and "layout" not in SceneConfig().to_dict()
    seen = set()
    for i in range(40):
        scene = sample_scene(sample_rng(5, i), config)
        assert len(scene.placements) == 1 and not scene.distractors
        (p,) = scene.placements
        seen.add(p.object)
        assert max(abs(p.pos[0]), abs(p.pos[1])) <= EXPERIMENT_XY + 0.02
        assert p.quat[1] == p.quat[2] == 0.0  # standing: a turn about z only
        assert np.linalg.norm(np.asarray(scene.camera.pos) - ref_pos) < 0.12
        angle = np.degrees(np.arccos(np.clip(np.dot(scene.camera.forward, ref_forward), -1, 1)))
        assert angle < 16
    assert seen == set(YCB6)
    with pytest.raises(ValueError, match="layout 'shelf'"):
        SceneConfig(layout="shelf")


# the options that carry a model over to photos: textures, field of view, blur, JPEG, distractors
RANDOMISED = {
    "extra_textures": 8,
    "texture_probability": 1.0,
    "fovy_jitter": 8.0,
    "max_blur": 2.0,
    "jpeg_probability": 1.0,
    "experiment_distractors": 3,
    "experiment_spread": 1.5,
}


def test_later_options_leave_existing_draws_and_records_unchanged():
    """A config without the later options draws the scenes it drew before they existed (the
    options draw last and only when on) and records no new key in dataset.yaml."""
    base = SceneConfig(width=64, height=48, layout="experiment")
    assert not set(RANDOMISED) & set(base.to_dict())
    on = dataclasses.replace(base, fovy_jitter=5.0, max_blur=1.0, jpeg_probability=0.5)
    for i in range(5):
        a, b = sample_scene(sample_rng(1, i), base), sample_scene(sample_rng(1, i), on)
        assert a.placements == b.placements and a.lights == b.lights
        assert a.camera.pos == b.camera.pos and a.camera.fovy == base.fovy
        assert a.blur == 0 and a.jpeg_quality == 0
    assert on.to_dict()["max_blur"] == 1.0


def test_randomised_scenes_vary_fovy_blur_jpeg_and_add_distractors():
    from gtd.objects import YCB6

    cfg = SceneConfig(width=64, height=48, objects=YCB6, layout="experiment", **RANDOMISED)
    scenes = [sample_scene(sample_rng(2, i), cfg) for i in range(30)]
    fovys = [s.camera.fovy for s in scenes]
    assert min(fovys) >= 37 and max(fovys) <= 53 and len(set(fovys)) == 30
    assert all(0 <= s.blur <= 2 for s in scenes) and len({s.blur for s in scenes}) == 30
    assert all(30 <= s.jpeg_quality <= 95 for s in scenes)
    assert any(s.distractors for s in scenes)
    assert all(len(s.distractors) <= 3 and len(s.placements) == 1 for s in scenes)
    looks = [p.look.texture for s in scenes for p in s.placements] + [
        s.table_look.texture for s in scenes
    ]
    assert all(t >= 0 for t in looks) and any(t >= 40 for t in looks)  # procedural ones used
    assert cfg.to_dict()["experiment_distractors"] == 3


def test_randomised_render_keeps_exact_masks_and_varies_the_pixels():
    """Blur and JPEG change the image only: masks still come from segmentation, distractors carry
    no label, the procedural textures reach the GL context, and the camera's fovy is used."""
    from gtd.objects import YCB6

    cfg = SceneConfig(width=64, height=48, objects=YCB6, layout="experiment", **RANDOMISED)
    with SyntheticRenderer(cfg) as r:
        i = _first_index_with(r, lambda s: bool(s.distractors))
        sample = r.render(seed=0, index=i)
        plain = r.render_scene(dataclasses.replace(sample.scene, blur=0.0, jpeg_quality=0))
        assert np.array_equal(sample.masks, plain.masks)
        assert not np.array_equal(sample.image, plain.image)
        bits = r.scene_model.geom_bits
        labelled = sample.masks.any(0)
        assert np.array_equal(labelled, bits[np.maximum(sample.geom_ids, 0)].astype(bool))
        assert r.scene_model.model.cam_fovy[0] == pytest.approx(sample.scene.camera.fovy)
        tex = r.scene_model._tex[40]
        m = r.scene_model.model
        n = int(m.tex_width[tex] * m.tex_height[tex] * m.tex_nchannel[tex])
        assert m.tex_data[m.tex_adr[tex] : m.tex_adr[tex] + n].std() > 5  # not the flat placeholder


def test_procedural_textures_are_fixed_and_varied():
    from gtd.synthetic_render import procedural_texture

    a = [procedural_texture(np.random.default_rng(3), size=32) for _ in range(2)]
    assert np.array_equal(a[0], a[1]) and a[0].shape == (32, 32, 3) and a[0].dtype == np.uint8
    rng = np.random.default_rng(4)
    many = [procedural_texture(rng, size=32) for _ in range(8)]
    assert all(t.std() > 1 for t in many)
    assert len({t.tobytes() for t in many}) == 8


def test_scene_record_names_each_objects_set():
    from gtd.objects import HOUSEHOLD, YCB6
    from gtd.synthetic_scene import image_object_set, scene_record

    cfg = SceneConfig(width=64, height=48, objects=(YCB6[0], HOUSEHOLD[0]), max_objects=2)
    sets = set()
    for i in range(20):
        scene = sample_scene(sample_rng(0, i), cfg)
        rec = scene_record(scene)
        assert [o["object_set"] for o in rec["objects"]] == [
            OBJECTS[p.object].category for p in scene.placements
        ]
        assert rec["object_set"] == image_object_set(scene)
        sets.add(rec["object_set"])
    assert sets == {"ycb6", "household", "mixed"}


def test_later_options_are_validated():
    for bad in (
        {"extra_textures": -1},
        {"texture_probability": 1.5},
        {"fovy_jitter": 44.0},
        {"max_blur": -1.0},
        {"jpeg_probability": 2.0},
        {"experiment_distractors": -1},
        {"experiment_spread": 0.0},
    ):
        with pytest.raises(ValueError):
            SceneConfig(**bad)
