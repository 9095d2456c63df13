"""The six grasp types: one ordered definition used for bit order, channel order and colours."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np

from gtd.errors import ConfigError


class Family(Enum):
    """Power grasps use fingers and palm; precision grasps use the fingertips."""

    POWER = "power"
    PRECISION = "precision"


@dataclass(frozen=True)
class GraspType:
    """One grasp type of the taxonomy.

    Attributes:
        name: identifier used in labels, configs and reports.
        index: channel index in `masks`/`probs` and bit index in mask PNGs.
        family: power (palm involved) or precision (fingertips only).
        colour: RGB colour for drawing.
        fingers: fingers that close (thumb, index, middle, ring, little); palm contact for power.
        description: one line for people.
    """

    name: str
    index: int
    family: Family
    colour: tuple[int, int, int]
    fingers: tuple[str, ...]
    description: str


_ALL_FINGERS = ("thumb", "index", "middle", "ring", "little")

TAXONOMY: tuple[GraspType, ...] = (
    GraspType(
        "large_wrap",
        0,
        Family.POWER,
        (230, 25, 75),
        _ALL_FINGERS,
        "all fingers and palm wrap a large cylinder; palm faces the object's axis",
    ),
    GraspType(
        "small_wrap",
        1,
        Family.POWER,
        (60, 180, 75),
        _ALL_FINGERS,
        "all fingers and palm wrap a thin cylinder such as a handle",
    ),
    GraspType(
        "power",
        2,
        Family.POWER,
        (0, 130, 200),
        _ALL_FINGERS,
        "palm on a rounded surface, all fingers closed around it",
    ),
    GraspType(
        "pinch",
        3,
        Family.PRECISION,
        (245, 130, 48),
        ("thumb", "index"),
        "thumb and index fingertip",
    ),
    GraspType(
        "precision",
        4,
        Family.PRECISION,
        (145, 30, 180),
        ("thumb", "index", "middle", "ring"),
        "thumb and three to four fingertips",
    ),
    GraspType(
        "tripod",
        5,
        Family.PRECISION,
        (70, 240, 240),
        ("thumb", "index", "middle"),
        "thumb, index and middle fingertips",
    ),
)

GRASP_TYPES: tuple[str, ...] = tuple(t.name for t in TAXONOMY)
NUM_CLASSES = len(GRASP_TYPES)
IGNORE_BIT = 7
"""Bit 7 of a mask PNG marks pixels excluded from training and evaluation."""

COLOURS = np.array([t.colour for t in TAXONOMY], dtype=np.uint8)
"""(6, 3) uint8 RGB, one row per grasp type in taxonomy order."""


def class_index(name: str) -> int:
    """Return the channel index of a grasp type name.

    Raises:
        ValueError: if `name` is not a grasp type; the message lists the valid names.
    """
    try:
        return GRASP_TYPES.index(name)
    except ValueError:
        raise ConfigError(
            f"unknown grasp type {name!r}; expected one of {', '.join(GRASP_TYPES)}"
        ) from None
