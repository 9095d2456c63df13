"""Tests for gtd.objects: the object set's labels, sizes, masses and MJCF."""

import math

import mujoco
import numpy as np
import pytest

from gtd.object_files import registered_objects
from gtd.objects import (
    HOUSEHOLD,
    OBJECTS,
    YCB6,
    ObjectSpec,
    Part,
    footprint_radius,
    object_body_xml,
    object_bounds,
    part_bounds,
    part_grasp_bits,
    part_masses,
    part_volume,
)
from gtd.taxonomy import GRASP_TYPES, class_index


def test_sets_have_the_documented_members():
    assert len(HOUSEHOLD) == 12 and len(set(HOUSEHOLD)) == 12
    assert YCB6 == ("tomato_soup_can", "tuna_fish_can", "banana", "apple", "orange", "chips_can")
    # other tests of the session may have registered objects from files
    assert set(HOUSEHOLD) | set(YCB6) == set(OBJECTS) - {s.name for s in registered_objects()}
    assert all(OBJECTS[n].category == "household" for n in HOUSEHOLD)
    assert all(OBJECTS[n].category == "ycb6" for n in YCB6)


@pytest.mark.parametrize("name", list(OBJECTS))
def test_every_part_has_a_non_empty_label_set(name):
    spec = OBJECTS[name]
    assert spec.parts
    bits = part_grasp_bits(spec)
    assert set(bits) == {p.name for p in spec.parts}
    for p in spec.parts:
        assert p.grasp_types and p.grasp_types <= set(GRASP_TYPES)
        assert bits[p.name] == sum(1 << class_index(t) for t in p.grasp_types)
        assert 1 <= bits[p.name] < 64


def test_every_grasp_type_is_afforded_by_some_part():
    used = {t for o in OBJECTS.values() for p in o.parts for t in p.grasp_types}
    assert used == set(GRASP_TYPES)


def test_design_examples_of_part_labels():
    mug = {p.name: p.grasp_types for p in OBJECTS["mug"].parts}
    assert mug["body"] == {"large_wrap"} and mug["handle"] == {"small_wrap", "pinch"}
    assert OBJECTS["small_ball"].parts[0].grasp_types == {"tripod", "precision"}
    assert OBJECTS["large_ball"].parts[0].grasp_types == {"power"}
    bottle = {p.name: p.grasp_types for p in OBJECTS["bottle"].parts}
    assert "large_wrap" in bottle["body"] and {"precision", "tripod"} <= bottle["cap"]


# docs/design.md section 9: diameter (or thickness) and height/length in mm, mass in g
YCB_SIZES = {
    "tomato_soup_can": (66, 101, 349),
    "tuna_fish_can": (85, 33, 171),
    "banana": (36, 190, 66),
    "apple": (75, None, 68),
    "orange": (73, None, 47),
    "chips_can": (75, 250, 205),
}


@pytest.mark.parametrize("name", YCB6)
def test_ycb_objects_have_their_real_size_and_mass(name):
    diameter, length, grams = YCB_SIZES[name]
    spec = OBJECTS[name]
    lo, hi = object_bounds(spec)
    extent = (hi - lo) * 1000
    assert spec.mass == pytest.approx(grams / 1000)
    if name == "banana":  # lies along x: thickness is its height, length its x extent
        assert extent[2] == pytest.approx(diameter, abs=0.5)
        assert extent[0] == pytest.approx(length, abs=0.5)
    else:
        assert extent[0] == pytest.approx(diameter, abs=0.5)
        assert extent[1] == pytest.approx(diameter, abs=0.5)
        if length is not None:
            assert extent[2] == pytest.approx(length, abs=0.5)


@pytest.mark.parametrize("name", list(OBJECTS))
def test_objects_rest_on_their_frame_origin(name):
    lo, hi = object_bounds(OBJECTS[name])
    assert lo[2] == pytest.approx(0.0, abs=1e-9)
    assert footprint_radius(OBJECTS[name]) >= max(abs(lo[0]), abs(hi[0]), abs(lo[1]), abs(hi[1]))


def test_part_volume_and_bounds_of_known_shapes():
    box = Part("b", "box", (0.1, 0.2, 0.3), grasp_types=frozenset({"power"}))
    assert part_volume(box) == pytest.approx(8 * 0.1 * 0.2 * 0.3)
    cyl = Part(
        "c",
        "cylinder",
        (0.1, 0.5),
        (1.0, 0.0, 0.0),
        (math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0),
        frozenset({"power"}),
    )  # axis along x
    lo, hi = part_bounds(cyl)
    np.testing.assert_allclose(lo, [0.5, -0.1, -0.1], atol=1e-12)
    np.testing.assert_allclose(hi, [1.5, 0.1, 0.1], atol=1e-12)
    cap = Part("k", "capsule", (0.1, 0.2), grasp_types=frozenset({"power"}))
    assert part_volume(cap) == pytest.approx(math.pi * 0.01 * 0.4 + 4 / 3 * math.pi * 0.001)
    np.testing.assert_allclose(part_bounds(cap)[1], [0.1, 0.1, 0.3], atol=1e-12)


def test_invalid_parts_and_objects_are_rejected():
    ok = frozenset({"pinch"})
    with pytest.raises(ValueError, match="geom"):
        Part("p", "cone", (0.1,), grasp_types=ok)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="3 positive sizes"):
        Part("p", "box", (0.1, 0.1), grasp_types=ok)
    with pytest.raises(ValueError, match="at least one grasp type"):
        Part("p", "sphere", (0.1,))
    with pytest.raises(ValueError, match="unknown grasp type"):
        Part("p", "sphere", (0.1,), grasp_types=frozenset({"grab"}))
    part = Part("p", "sphere", (0.1,), grasp_types=ok)
    with pytest.raises(ValueError, match="unique"):
        ObjectSpec("o", (part, part), mass=1.0, friction=1.0, category="household")
    with pytest.raises(ValueError, match="positive"):
        ObjectSpec("o", (part,), mass=0.0, friction=1.0, category="household")


def _world(*bodies: str) -> str:
    return (
        '<mujoco><option timestep="0.002"/><worldbody><geom name="floor" type="plane" size="5 5 0.1"/>'
        + "".join(bodies)
        + "</worldbody></mujoco>"
    )


def test_body_xml_compiles_with_named_geoms_mass_and_friction():
    spec = OBJECTS["mug"]
    model = mujoco.MjModel.from_xml_string(
        _world(object_body_xml(spec, name="cup", pos=(0.0, 0.0, 0.0), rgba=(1, 0, 0, 1)))
    )
    body = model.body("cup")
    assert model.body_mass[body.id] == pytest.approx(spec.mass)
    assert (model.body_inertia[body.id] > 0).all()
    for p in spec.parts:
        g = model.geom(f"cup/{p.name}")
        assert g.bodyid[0] == body.id
        assert g.friction[0] == pytest.approx(spec.friction)
        np.testing.assert_allclose(g.rgba, [1, 0, 0, 1])
    assert model.njnt == 1 and model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    masses = part_masses(spec)
    assert sum(masses.values()) == pytest.approx(spec.mass)
    fixed = mujoco.MjModel.from_xml_string(
        _world(object_body_xml(spec, name="cup", pos=(0, 0, 0), free=False))
    )
    assert fixed.njnt == 0
    with pytest.raises(ValueError, match="name"):
        object_body_xml(spec, name="a/b", pos=(0, 0, 0))


def test_every_object_rests_stably_without_warnings():
    """All objects dropped at rest on a plane: 0.4 s of physics, no warnings, no drift."""
    names = list(OBJECTS)
    bodies = [
        object_body_xml(OBJECTS[n], name=n, pos=(0.4 * (i % 6), 0.4 * (i // 6), 0.0))
        for i, n in enumerate(names)
    ]
    model = mujoco.MjModel.from_xml_string(_world(*bodies))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    start = data.qpos.copy()
    for _ in range(200):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning)
    for n in names:
        adr = model.jnt_qposadr[model.joint(f"{n}/joint").id]
        drift = np.linalg.norm(data.qpos[adr : adr + 3] - start[adr : adr + 3])
        assert drift < 0.005, f"{n} moved {drift:.4f} m"
