"""gtd.bounded: JSON with bounded nesting and numbers, typed numbers, image IDs."""

from __future__ import annotations

import pytest

from gtd.bounded import (
    MAX_ID_BYTES,
    NotFinite,
    ValueRefused,
    finite,
    id_problem,
    integer,
    is_number,
    json_depth,
    loads_json,
)
from gtd.errors import DatasetError, LimitError


def test_depth_ignores_brackets_in_strings() -> None:
    assert json_depth(b'{"a": [[1], "[[[[["], {"b": "]]"}]}') == 3
    assert json_depth(b'"\\"[["') == 0
    assert json_depth(b"[]" * 1000) == 1


def test_loads_json_refuses_deep_nesting_and_long_integers() -> None:
    assert loads_json(b'{"a": [1, 2.5, "x"]}', source="f") == {"a": [1, 2.5, "x"]}
    with pytest.raises(LimitError, match="nested 100000 deep"):
        loads_json(b"[" * 100_000 + b"]" * 100_000, source="f")
    with pytest.raises(LimitError, match="5000 digits"):
        loads_json(b"[" + b"9" * 5000 + b"]", source="f")
    assert loads_json(b"[" + b"9" * 40 + b"]", source="f") == [int("9" * 40)]


@pytest.mark.parametrize("text", [b"[NaN]", b"[Infinity]", b"[-Infinity]", b"[1e400]"])
def test_loads_json_refuses_non_finite_numbers(text: bytes) -> None:
    with pytest.raises(NotFinite):
        loads_json(text, source="f")


@pytest.mark.parametrize("text", [b"{", b"\xff", b"", b"[1,]"])
def test_loads_json_names_the_source(text: bytes) -> None:
    with pytest.raises(DatasetError, match=r"^body: "):
        loads_json(text, source="body")


def test_numbers() -> None:
    assert is_number(3) and is_number(2.5) and not is_number(True) and not is_number("1")
    assert not is_number(10**400) and not is_number(float("nan"))
    assert finite(2, "x", lo=0, hi=3) == 2.0
    for bad in (10**400, float("inf"), None, True, 4):
        with pytest.raises(ValueRefused, match="'x' must be a finite number"):
            finite(bad, "x", lo=0, hi=3)
    assert integer(5, "n", lo=0, hi=9) == 5
    for bad in (5.0, True, 10, -1, 10**400):
        with pytest.raises(ValueRefused, match="'n' must be an integer"):
            integer(bad, "n", lo=0, hi=9)


@pytest.mark.parametrize("good", ["img_001", "a b", "IMG-2.v2", "ünïcode", "x" * MAX_ID_BYTES])
def test_ids_accepted(good: str) -> None:
    assert id_problem(good) is None


@pytest.mark.parametrize(
    "bad",
    [
        "",
        ".",
        "..",
        ".x",
        "a/b",
        "a\\b",
        "a\x00",
        " x",
        "x ",
        "x\n",
        "x" * 201,
        "é" * 101,
        "\ud800",
    ],
)
def test_ids_refused(bad: str) -> None:
    assert id_problem(bad) is not None
