"""The set name `gtd-sim-check` records per object (sim_check.spec.object_set)."""

from __future__ import annotations

from sim_check.spec import object_names, object_set


def test_object_set_names_the_split_sets_and_each_objects_own_set() -> None:
    for arg in ("tune", "test", "ycb6"):
        assert {object_set(arg, n) for n in object_names(arg)} == {arg}
    # a list of names: each object's own set (the stem of its object file)
    names = object_names("vase,banana")
    assert [object_set("vase,banana", n) for n in names] == ["test", "ycb6"]
