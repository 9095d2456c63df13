"""What a `gtd-sim-check` trial is: the experiment's settings, seeds, placements and clutter.

`SimCheckConfig` holds the settings an experiment is run with (a dataclass loaded like the
training config: a YAML file with `key=value` overrides, unknown keys an error, the resolved config
saved beside the results as `config.yaml`), `AttemptConfig` among them. `TrialSpec` is one trial
of it, picklable for worker processes. Where a trial's objects stand depends on the seed, the
object and the trial only (`placement`, `clutter`), so every method, shard and rerun sees the
same scene.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from gtd.config import load_config
from gtd.errors import GtdError
from gtd.object_files import resolve_objects
from gtd.objects import HOUSEHOLD, OBJECTS, YCB6, footprint_radius
from sim_check.grasp.attempt import AttemptConfig
from sim_check.grasp.search import Budget

OBJECT_SETS = {"ycb6": YCB6, "household": HOUSEHOLD}


DEVELOPMENT_SEEDS = range(0, 10)
"""Seeds the planner may be tuned on (the development seeds)."""


REPORT_SEED_MIN = 100
"""Report seeds are this and above: Table 2 runs use them, no tuning ever looks at them."""


PUSH_K = 2.0
"""Strict test: the external force is this many times the object's weight."""


class ExperimentError(GtdError):
    """Bad options or an output folder that belongs to another experiment."""


def seed_kind(seed: int) -> str:
    """ "development" (0-9, tuning allowed), "report" (100 and up, never tuned on) or "other"."""
    if seed in DEVELOPMENT_SEEDS:
        return "development"
    return "report" if seed >= REPORT_SEED_MIN else "other"


TARGETS = ("saliency", "given")
"""`--target`: what ours is told of the target (`SimCheckConfig.target`)."""


@dataclass(frozen=True)
class SimCheckConfig:
    """The settings of a `gtd-sim-check` experiment (every one also a command-line option).

    Attributes:
        hand: shadow, barrett or gripper.
        objects: ycb6, household, or a comma-separated list of object names.
        trials: trials per object (random placements).
        seed: experiment seed: 0-9 development (tuning allowed), 100 and up report seeds.
        clutter: K objects on the table: the target and K - 1 others around it.
        target: what ours is told of the target: "saliency" (nothing, VOCUS2's ROI picks an
            object) or "given" (the target's box is the ROI, as `gtd-analyze --roi` takes a
            detector's box); the baseline samples the target either way.
        max_attempts: attempt budget of both methods.
        n_feasible: both methods search on to this many held grasps, or to the first that
            passes the strict test, and execute the best-ranked.
        width: frame width (pixels).
        height: frame height (pixels).
        snapshots: trials per object with PNG snapshots.
        failure_snapshots: PNGs of failed trials: 1 ours, 2 ours and the baseline, 0 none.
        attempt: timing and thresholds of an attempt (`AttemptConfig`; `attempt.push_k` is
            `--push-k`).
    """

    hand: str = "shadow"
    objects: str = "ycb6"
    trials: int = 10
    seed: int = 0
    clutter: int = 1
    target: str = "saliency"
    max_attempts: int = 40
    n_feasible: int = 3
    width: int = 640
    height: int = 480
    snapshots: int = 1
    failure_snapshots: int = 1
    attempt: AttemptConfig = field(default_factory=AttemptConfig)

    @property
    def budget(self) -> Budget:
        """The attempt budget of both methods."""
        return Budget(self.max_attempts, self.n_feasible)


def load_sim_config(
    config: str | os.PathLike[str] | None = None, *, overrides: Sequence[str] = ()
) -> SimCheckConfig:
    """`SimCheckConfig` from a YAML file (None: the defaults) and `key=value` overrides (dotted
    keys for `attempt`), checked (`check_sim_config`).

    Raises:
        gtd.errors.ConfigError: file problems, unknown keys, wrong types.
        ExperimentError: values out of range.
    """
    cfg = load_config(SimCheckConfig, config, overrides=overrides)
    check_sim_config(cfg)
    return cfg


def check_sim_config(cfg: SimCheckConfig) -> None:
    """Refuse settings no experiment can run with, before anything is written.

    Raises:
        ExperimentError: naming the option.
    """
    from sim_check.grasp.hands import HAND_NAMES

    if cfg.hand not in HAND_NAMES:
        raise ExperimentError(f"--hand {cfg.hand!r}: choose from {', '.join(HAND_NAMES)}")
    for name in ("trials", "max_attempts", "n_feasible", "clutter"):
        if getattr(cfg, name) < 1:
            raise ExperimentError(f"--{name.replace('_', '-')} must be >= 1")
    for name in ("width", "height"):
        if not 32 <= getattr(cfg, name) <= 4096:
            raise ExperimentError(f"--{name} must be 32 to 4096 pixels, got {getattr(cfg, name)}")
    if cfg.target not in TARGETS:
        raise ExperimentError(f"--target {cfg.target!r}: choose from {', '.join(TARGETS)}")
    if cfg.seed < 0:
        raise ExperimentError(f"--seed must be >= 0, got {cfg.seed}")
    if cfg.snapshots < 0:
        raise ExperimentError("--snapshots must be >= 0")
    if cfg.failure_snapshots not in (0, 1, 2):
        raise ExperimentError("--failure-snapshots must be 0, 1 or 2")
    if not (math.isfinite(cfg.attempt.push_k) and cfg.attempt.push_k > 0):
        raise ExperimentError("--push-k must be > 0")
    object_names(cfg.objects)


def object_set(arg: str, name: str) -> str:
    """The set an object was run as part of: `--objects` itself when it names a set, else the
    first built-in set (`OBJECT_SETS`) holding the object, else ""."""
    if arg in OBJECT_SETS:
        return arg
    return next((k for k, names in OBJECT_SETS.items() if name in names), "")


def object_names(arg: str) -> tuple[str, ...]:
    """The objects of `--objects`: set names (`OBJECT_SETS`, the object-level split), object
    files (FILE.yaml, registered in `gtd.objects.OBJECTS`) and object names, comma-separated.

    Raises:
        GtdError: an unknown name or a bad object file.
    """
    names = resolve_objects(arg, groups=OBJECT_SETS)
    for name in names:
        footprint_radius(OBJECTS[name])  # validates the spec early
    return names


@dataclass(frozen=True)
class TrialSpec:
    """Everything one trial needs (picklable, for worker processes).

    Attributes:
        hand: hand name.
        object: object name.
        trial: trial index.
        seed: experiment seed.
        oracle: use ground-truth masks instead of a model.
        checkpoint: model checkpoint path (when not oracle).
        budget: attempt budget and held grasps of both methods (`Budget`).
        snapshot_dir: folder for this trial's PNGs, or None.
        width, height: frame size.
        attempt: attempt settings of both methods (`AttemptConfig`, the strict test's force
            among them).
        clutter: K, the number of objects on the table (the target and K - 1 others, `clutter`).
        pool: the object set the other objects come from.
        failure_dir: folder for the snapshots of failed trials (the best attempt and why it
            failed), or None.
        failure_methods: the methods whose failed trials get one.
        target: "saliency" (Ω's ROI from VOCUS2) or "given" (the target's box).
    """

    hand: str
    object: str
    trial: int
    seed: int
    oracle: bool
    checkpoint: str | None
    budget: Budget
    snapshot_dir: str | None
    width: int = 640
    height: int = 480
    attempt: AttemptConfig = field(default_factory=AttemptConfig)
    clutter: int = 1
    pool: tuple[str, ...] = ()
    failure_dir: str | None = None
    failure_methods: tuple[str, ...] = ("prior", "baseline")
    target: str = "saliency"


def placement(seed: int, obj: str, trial: int) -> tuple[tuple[float, float], float]:
    """The random pose of a trial's object: (x, y) within 6 cm of the table centre and any yaw."""
    rng = np.random.default_rng([seed, sorted(OBJECTS).index(obj), trial, 0])
    xy = rng.uniform(-0.06, 0.06, size=2)
    return (float(xy[0]), float(xy[1])), float(rng.uniform(0, 2 * math.pi))


CLUTTER_GAP = (0.02, 0.05)
"""Free space (m) between the footprint discs of the target and each clutter object."""


CLUTTER_SECTOR = math.radians(60)
"""Clutter objects keep out of this half-angle about the target-to-camera direction (+x): they
stand beside or behind the target, never hiding it from the camera."""


def clutter(
    seed: int, obj: str, trial: int, k: int, pool: Sequence[str]
) -> tuple[tuple[str, tuple[float, float], float], ...]:
    """The K - 1 other objects of a cluttered trial: (name, (x, y), yaw) each.

    Drawn from `pool` without the target (without repeats while the pool lasts), each at a random
    bearing from the target outside the camera's sector (`CLUTTER_SECTOR`), its footprint disc
    `CLUTTER_GAP` from the target's and clear of the others' (`gtd.objects.footprint_radius`): no
    object touches another at the start.

    Raises:
        ExperimentError: no free spot after many draws.
    """
    if k <= 1:
        return ()
    rng = np.random.default_rng([seed, sorted(OBJECTS).index(obj), trial, 3])
    names = [n for n in pool if n != obj] or [n for n in OBJECTS if n != obj]
    picks = list(rng.permutation(names))
    while len(picks) < k - 1:
        picks += list(rng.permutation(names))
    (x0, y0), _ = placement(seed, obj, trial)
    r0 = footprint_radius(OBJECTS[obj])
    placed: list[tuple[str, tuple[float, float], float]] = []
    discs = [(x0, y0, r0)]
    for name in picks[: k - 1]:
        r = footprint_radius(OBJECTS[str(name)])
        for _ in range(500):
            bearing = rng.uniform(CLUTTER_SECTOR, 2 * math.pi - CLUTTER_SECTOR)
            dist = r0 + r + rng.uniform(*CLUTTER_GAP)
            x, y = x0 + dist * math.cos(bearing), y0 + dist * math.sin(bearing)
            if all(math.hypot(x - a, y - b) > c + r + CLUTTER_GAP[0] for a, b, c in discs[1:]):
                break
        else:
            raise ExperimentError(f"no free spot for clutter object {name} around {obj}")
        discs.append((x, y, r))
        placed.append((str(name), (float(x), float(y)), float(rng.uniform(0, 2 * math.pi))))
    return tuple(placed)
