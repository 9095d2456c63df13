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
from gtd.object_files import BUILTIN_SETS, resolve_objects
from gtd.objects import HOUSEHOLD, OBJECTS, YCB6, footprint_radius, object_bounds
from sim_check.grasp.attempt import AttemptConfig
from sim_check.grasp.ours import FALLBACK, SWITCH_AFTER
from sim_check.grasp.search import Budget
from sim_check.vision.support import ROI_MASK, ROI_MASKS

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


TARGETS = ("saliency", "given", "none")
"""`--target`: what the methods are told of the target (`SimCheckConfig.target`)."""


PLACEMENTS = ("centre", "table")
"""`--placement`: "centre" (the object within 6 cm of the table centre, the fixed camera and
light) or "table" (anywhere in `TABLE_AREA`, any yaw, the camera pose jittered, the light drawn:
`table_view`)."""


@dataclass(frozen=True)
class SimCheckConfig:
    """The settings of a `gtd-sim-check` experiment (every one also a command-line option).

    Attributes:
        hand: shadow, barrett or gripper.
        objects: ycb6, household, or a comma-separated list of object names.
        trials: trials per object (random placements).
        seed: experiment seed: 0-9 development (tuning allowed), 100 and up report seeds.
        clutter: K objects on the table: the target and K - 1 others around it.
        placement: "centre" or "table" (`PLACEMENTS`): where the objects stand, and whether the
            camera pose and the light vary from trial to trial.
        occlusion: in clutter, the tallest other object stands between the camera and the
            target, covering part of it (`sim_check.occlusion`; the `occluded` column).
        target: what ours is told of the target: "saliency" (nothing, VOCUS2's ROI picks an
            object) or "given" (the target's box is the ROI, as `gtd-analyze --roi` takes a
            detector's box); the baseline samples the target either way. "none": neither is
            told; ours plans on VOCUS2's ROI, the baseline samples every visible object, and
            lifting any one object alone succeeds.
        max_attempts: attempt budget of both methods.
        n_feasible: both methods search on to this many held grasps, or to the first that
            passes the strict test, and execute the best-ranked.
        switch_after: ours gives each of Ω's predicted grasp types, s* first, this many
            attempts in turn (`sim_check.grasp.ours.plan`); 0: s* alone, as the paper.
        fallback: "power": once a held grasp of ours fails the strict test, or `STALL`
            attempts held nothing (`sim_check.grasp.ours`), its search alternates power grasps
            around Ω with the rest; "none": no fallback.
        roi_mask: "support": VOCUS2's most salient region is looked for only on what depth
            shows standing on the table (`sim_check.vision.support`); "none": on the whole
            image, as the paper.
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
    placement: str = "centre"
    occlusion: bool = False
    target: str = "saliency"
    max_attempts: int = 40
    n_feasible: int = 3
    switch_after: int = SWITCH_AFTER
    fallback: str = FALLBACK
    roi_mask: str = ROI_MASK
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
    if cfg.placement not in PLACEMENTS:
        raise ExperimentError(f"--placement {cfg.placement!r}: choose from {', '.join(PLACEMENTS)}")
    if cfg.occlusion and cfg.clutter < 2:
        raise ExperimentError("--occlusion needs --clutter 2 or more")
    if cfg.seed < 0:
        raise ExperimentError(f"--seed must be >= 0, got {cfg.seed}")
    if cfg.switch_after < 0:
        raise ExperimentError(f"--switch-after must be >= 0, got {cfg.switch_after}")
    if cfg.fallback not in FALLBACKS:
        raise ExperimentError(f"--fallback {cfg.fallback!r}: choose from {', '.join(FALLBACKS)}")
    if cfg.roi_mask not in ROI_MASKS:
        raise ExperimentError(f"--roi-mask {cfg.roi_mask!r}: choose from {', '.join(ROI_MASKS)}")
    if cfg.snapshots < 0:
        raise ExperimentError("--snapshots must be >= 0")
    if cfg.failure_snapshots not in (0, 1, 2):
        raise ExperimentError("--failure-snapshots must be 0, 1 or 2")
    if not (math.isfinite(cfg.attempt.push_k) and cfg.attempt.push_k > 0):
        raise ExperimentError("--push-k must be > 0")
    object_names(cfg.objects)


def object_set(arg: str, name: str) -> str:
    """The set an object was run as part of: `--objects` itself when it names a set (ycb6,
    household, train, tune, test), else the object's own set (`ObjectSpec.category`, the stem of
    its object file, as `gtd-synth` records it for `gtd-eval`'s IoU per object set)."""
    if arg in OBJECT_SETS or arg in BUILTIN_SETS:
        return arg
    return OBJECTS[name].category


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
        target: "saliency" (Ω's ROI from VOCUS2), "given" (the target's box) or "none"
            (neither method is told the target; any one object lifted alone succeeds).
        placement: "centre" or "table" (`PLACEMENTS`).
        occlusion: the tallest clutter object hides part of the target (`sim_check.occlusion`).
        switch_after: ours' attempts per grasp type in turn (`SimCheckConfig.switch_after`).
        fallback: ours' grasp type after a weak held grasp or a stall, or None (`SimCheckConfig.fallback`).
        roi_mask: where VOCUS2's ROI is looked for (`SimCheckConfig.roi_mask`).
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
    placement: str = "centre"
    occlusion: bool = False
    switch_after: int = SWITCH_AFTER
    fallback: str | None = FALLBACK
    roi_mask: str = ROI_MASK


FALLBACKS = ("none", "power")
"""`--fallback` choices."""

TABLE_AREA = ((-0.14, 0.10), (-0.14, 0.14))
"""`--placement table`: the (x, y) ranges (m) the object's centre is drawn from, a 24 x 28 cm
area of the table in front of the camera (which looks from +x; the table reaches 0.8 m). Both
planners were checked to approach objects at its corners with the Shadow hand
(docs/grasping.md, "Placements")."""


def object_index(name: str) -> int:
    """The object's place among the registered objects' sorted names: the per-object part of
    every trial's random-number seed. Objects registered from files take places too, so a run's
    draws depend on which objects its command registered (the same for every shard and worker
    of one command)."""
    return sorted(OBJECTS).index(name)


def placement(
    seed: int, obj: str, trial: int, *, kind: str = "centre"
) -> tuple[tuple[float, float], float]:
    """The random pose of a trial's object: (x, y) and any yaw. "centre": (x, y) within 6 cm of
    the table centre; "table": anywhere in `TABLE_AREA`."""
    if kind == "table":
        rng = np.random.default_rng([seed, object_index(obj), trial, 4])
        x, y = (float(rng.uniform(lo, hi)) for lo, hi in TABLE_AREA)
        return (x, y), float(rng.uniform(0, 2 * math.pi))
    rng = np.random.default_rng([seed, object_index(obj), trial, 0])
    xy = rng.uniform(-0.06, 0.06, size=2)
    return (float(xy[0]), float(xy[1])), float(rng.uniform(0, 2 * math.pi))


@dataclass(frozen=True)
class View:
    """A trial's camera pose (as `gtd.camera.Camera.orbit`) and light.

    Attributes:
        lookat: world point at the image centre (m).
        distance: camera to `lookat` (m).
        azimuth, elevation: degrees, as `mjvCamera`.
        light_pos: position of the scene's one light (m); it points at the table centre.
        diffuse: its diffuse intensity (grey).
        ambient: the headlight's ambient intensity (grey).
    """

    lookat: tuple[float, float, float] = (0.0, 0.0, 0.04)
    distance: float = 0.5
    azimuth: float = 180.0
    elevation: float = -50.0
    light_pos: tuple[float, float, float] = (0.3, 0.3, 1.2)
    diffuse: float = 0.6
    ambient: float = 0.35


TABLE_VIEW = View(distance=0.6)
"""`--placement table`: the view the camera pose is jittered about (`VIEW_JITTER`); it looks at
the object, from 10 cm further than the fixed view (`View()`) so that the tallest object stays
whole in the frame under every jitter (tested)."""


VIEW_JITTER = {"lookat": 0.03, "distance": 0.05, "azimuth": 15.0, "elevation": 7.0}
"""`--placement table`: the camera's jitter, uniform +- these (m, m, degrees, degrees)."""


def table_view(seed: int, obj: str, trial: int) -> View:
    """The camera pose and light of a `--placement table` trial: `TABLE_VIEW` aimed at the
    object (its placement, half its height) within `VIEW_JITTER`'s lookat jitter, distance,
    azimuth and elevation jittered; the light anywhere 1-1.4 m above a point within 0.6 m of the
    table centre, diffuse 0.35-0.8 and ambient 0.2-0.45."""
    rng = np.random.default_rng([seed, object_index(obj), trial, 5])
    j, d = VIEW_JITTER, TABLE_VIEW
    (x, y), _ = placement(seed, obj, trial, kind="table")
    dx, dy = (float(v) for v in rng.uniform(-j["lookat"], j["lookat"], size=2))
    height = float(object_bounds(OBJECTS[obj])[1][2])
    lx, ly = (float(v) for v in rng.uniform(-0.6, 0.6, size=2))
    return View(
        lookat=(x + dx, y + dy, height / 2),
        distance=d.distance + float(rng.uniform(-j["distance"], j["distance"])),
        azimuth=d.azimuth + float(rng.uniform(-j["azimuth"], j["azimuth"])),
        elevation=d.elevation + float(rng.uniform(-j["elevation"], j["elevation"])),
        light_pos=(lx, ly, float(rng.uniform(1.0, 1.4))),
        diffuse=float(rng.uniform(0.35, 0.8)),
        ambient=float(rng.uniform(0.2, 0.45)),
    )


CLUTTER_GAP = (0.02, 0.05)
"""Free space (m) between the footprint discs of the target and each clutter object."""


CLUTTER_SECTOR = math.radians(60)
"""Clutter objects keep out of this half-angle about the target-to-camera direction (+x): they
stand beside or behind the target, never hiding it from the camera."""


def clutter(
    seed: int, obj: str, trial: int, k: int, pool: Sequence[str], *, kind: str = "centre"
) -> tuple[tuple[str, tuple[float, float], float], ...]:
    """The K - 1 other objects of a cluttered trial: (name, (x, y), yaw) each.

    Drawn from `pool` without the target (without repeats while the pool lasts), each at a random
    bearing from the target outside the camera's sector (`CLUTTER_SECTOR`), its footprint disc
    `CLUTTER_GAP` from the target's and clear of the others' (`gtd.objects.footprint_radius`): no
    object touches another at the start. `kind` is the target's `placement`.

    Raises:
        ExperimentError: no free spot after many draws.
    """
    if k <= 1:
        return ()
    rng = np.random.default_rng([seed, object_index(obj), trial, 3])
    names = [n for n in pool if n != obj] or [n for n in OBJECTS if n != obj]
    picks = list(rng.permutation(names))
    while len(picks) < k - 1:
        picks += list(rng.permutation(names))
    (x0, y0), _ = placement(seed, obj, trial, kind=kind)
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
