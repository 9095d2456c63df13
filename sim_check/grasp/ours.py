"""Our planner: the pre-grasp of Ω from depth, then the local search (docs/design.md section 9).

The grasp point p of Ω is back-projected with the depth image to the surface point p', the
surface normal n is fitted to the depth around it, and the palm is put at p' + d n, facing the
surface, with the grasp type's pre-shape (`sim_check.grasp.hands.PreShape`) and fingers. Offsets are
measured from each hand's palm contact point (the site `palm_centre`); a pre-shape's `shift` says
which spot of the palm (e.g. the Shadow hand's upper palm, where its fingers close) faces p'. For
wraps the palm's y axis (along which a wrapped cylinder lies) follows the principal axis of Ω's
region (its x instead for the pre-shapes with `along_x`). Pre-shapes with `top_down` face straight
down onto the top of Ω's whole part instead (`region_top`); those with `middle` move p' along the
part's axis to the part's middle, those with `centred` to the middle of the part's footprint.
Where the part's highest points then lie beside the band in which a grasp from above closes (a
post or a fin off the middle), its pre-shape is fitted to the part in that band and faces its top
(`sim_check.grasp.geometry.section`). When the palm would reach into the table (a low side face),
a pre-shape with `slide` first slides up, then the approach is tilted towards top-down and aimed
at the top of the region, or of that band (`clear_pregrasp`). The local search
(`sim_check.grasp.search`) then tries the pre-grasp's neighbours nearest first under the
baseline's budget and pre-filter; once a held grasp fails the strict test, or nothing held in
`STALL` attempts, or s*'s candidates run out, it alternates them with power grasps around the same
Ω (the power fallback, `with_fallback`), and with `switch_after`
it takes turns between Ω's predicted grasp types (`take_turns`).

`plan` takes Ω as it comes from the analysis (`Prior`: s*, p, and the region and part masks made
with the analysis's one threshold rule, so p lies in the region the planner reads).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from gtd.camera import Camera
from sim_check.grasp.attempt import AttemptConfig, AttemptResult, table_clearance
from sim_check.grasp.geometry import (
    Grasp,
    footprint_move,
    grasp_at,
    middle_move,
    palm_frame,
    palm_offsets,
    part_geometry,
    perturb,
    region_axis,
    region_points,
    region_top,
    rotation_about,
    section,
    surface_normal,
    tilted_towards_table,
)
from sim_check.grasp.hands import PreShape
from sim_check.grasp.preshapes import Fit, fit_preshape
from sim_check.grasp.scene import Frame, TrialScene
from sim_check.grasp.search import (
    PAPER_BUDGET,
    Budget,
    PlanResult,
    TableFilter,
    local_search_candidates,
    search,
)


class Prior(Protocol):
    """What the planner reads of Ω (`sim_check.vision.analysis.Omega` is one).

    Attributes:
        grasp_type: s*.
        point: p as (x, y) pixels.
        region: (H, W) bool, s*'s high pixels inside the ROI, or None.
        part: (H, W) bool, the whole part (connected components) the region lies on, or None.
    """

    @property
    def grasp_type(self) -> str: ...

    @property
    def point(self) -> tuple[int, int]: ...

    @property
    def region(self) -> np.ndarray | None: ...

    @property
    def part(self) -> np.ndarray | None: ...


def pregrasp(
    depth: np.ndarray,
    point_xy: tuple[float, float],
    grasp_type: str,
    camera: Camera,
    preshape: PreShape,
    *,
    region: np.ndarray | None = None,
    part: np.ndarray | None = None,
    turn: float = 0.0,
    top: np.ndarray | None = None,
) -> tuple[Grasp, np.ndarray]:
    """The pre-grasp of Ω: palm at p' + d n facing the surface.

    Args:
        depth: (H, W) float32 metres.
        point_xy: Ω's grasp point p as (x, y) pixels.
        grasp_type: Ω's s*.
        camera: camera of `depth`.
        preshape: the hand's pre-shape of s*: its `offset` (palm distance d along the normal),
            `shift` and `side` (the spot of the palm that faces p'), `along_x` (the palm's x,
            not its y, follows the region's principal axis), `top_down` (the palm faces straight
            down onto the top of `part`, `region_top`, instead of along the normal at p': near a
            rim the depth normal at p' mixes the lid's and the side's), `middle` (p', or the
            top, moves along the palm's y to the middle of `part`) and `centred` (the top
            moves to the middle of `part`'s footprint, `footprint_move`).
        region: (H, W) bool, pixels of the s* region (sets the palm's axes); optional.
        part: (H, W) bool, the whole part the region lies on (the ROI may cut the region to a
            strip of it); default `region`.
        turn: radians the palm turns about the approach once it faces the part
            (`sim_check.grasp.preshapes.Fit.turn`).
        top: the point a `top_down` pre-shape faces, instead of `part`'s highest points (the
            top of the part's `section` under the grip).

    Returns:
        (grasp, the surface point it faces (3,): p', or the part's top).
    """
    point, normal = surface_normal(depth, point_xy, camera)
    part = region if part is None else part
    if top is None and preshape.top_down and part is not None:
        top = region_top(depth, part, camera)
    if top is not None:
        point, normal = top, np.array([0.0, 0.0, 1.0])
    axis = region_axis(depth, region, camera) if region is not None else None
    if axis is not None and preshape.along_x:
        axis = np.cross(normal, axis)  # the palm's y across the part: its x along it
    rot = palm_frame(-normal, axis) @ rotation_about(2, turn)
    if preshape.middle and axis is not None and part is not None:
        point = point + middle_move(region_points(depth, part, camera), point, rot[:, 1])
    if preshape.centred and top is not None and part is not None:
        point = point + footprint_move(region_points(depth, part, camera), point, rot)
    grasp = grasp_at(
        grasp_type,
        point,
        rot,
        preshape.offset,
        preshape.shift,
        preshape.side,
        ctrl=preshape.ctrl,
    )
    return grasp, point


def clear_pregrasp(
    scene: TrialScene,
    grasp: Grasp,
    pivot: np.ndarray,
    *,
    top: np.ndarray | None = None,
    clearance: float = 0.005,
    step: float = math.radians(15),
    gap: Callable[[Grasp], float] | None = None,
    slide: float = 0.0,
    slide_step: float = 0.005,
) -> tuple[Grasp, np.ndarray]:
    """The pre-grasp tilted (in `step`s, up to straight down) until the hand clears the table.

    With `slide` > 0 (`PreShape.slide`, a wrap along an upright part) the pre-grasp first moves
    straight up in `slide_step`s, up to `slide`, keeping its approach: raised a little along
    the part, the part still lies in the hand. The approach along the surface normal is kept
    when it is clear; otherwise the first tilt towards a top-down approach whose pre-grasp
    keeps `clearance` from the table, trying the palm
    turned by 180 degrees about its normal as well (the thumb side then faces up). A tilted
    approach aims at `top` (the top of the grasp region, `region_top`) when given: coming more
    from above, the hand closes across the part rather than on its low side edge. When no tilt
    is clear, the clearest one. `gap` measures a candidate's clearance (default `table_clearance`;
    `TableFilter.gap` counts the checks).

    Returns:
        (pre-grasp, the surface point it pivots about).
    """
    best, best_gap = (grasp, pivot), -math.inf
    measure = gap if gap is not None else (lambda g: table_clearance(scene, g))
    for i in range(round(slide / slide_step) + 1 if slide > 0 else 0):
        up = np.array([0.0, 0.0, i * slide_step])
        target = None if grasp.target is None else grasp.target + up
        slid = Grasp(grasp.grasp_type, grasp.position + up, grasp.rotation, target, grasp.ctrl)
        if measure(slid) >= clearance:
            return slid, pivot + up
    for k in range(int(math.pi / 2 / step) + 1):
        tilted = tilted_towards_table(grasp, pivot, k * step)
        aim = pivot
        if k > 0 and top is not None:
            tilted = grasp_at(
                grasp.grasp_type,
                top,
                tilted.rotation,
                *palm_offsets(grasp, pivot),
                guarded=grasp.target is not None,
                ctrl=grasp.ctrl,
            )
            aim = np.asarray(top, dtype=np.float64)
        for flip in (0.0, math.pi):
            cand = perturb(tilted, aim, d=0.0, alpha=0.0, beta=0.0, gamma=flip)
            g = measure(cand)
            if g >= clearance:
                return cand, aim
            if g > best_gap:
                best, best_gap = (cand, aim), g
    return best


def on_object(mask: np.ndarray | None, whole: np.ndarray | None) -> np.ndarray | None:
    """`mask`'s pixels on `whole` (the object depth shows standing under Ω's point), where it
    has any there; else `mask` as it is (nothing stands there, or the mask misses it)."""
    if mask is None or whole is None:
        return mask
    inside = mask & whole
    return inside if inside.any() else mask


def prior_pregrasp(
    scene: TrialScene,
    depth: np.ndarray,
    omega: Prior,
    *,
    clearance: float = 0.005,
    gap: Callable[[Grasp], float] | None = None,
    standing: Callable[[tuple[float, float]], np.ndarray | None] | None = None,
) -> tuple[Grasp, np.ndarray]:
    """The pre-grasp our local search starts from: `pregrasp` with the hand's pre-shape for s*
    fitted to the part as depth and Ω's part mask show it (`measure_part`, `fit_preshape`: the
    same for a model's Ω and the oracle's; Ω's masks cut to the object depth shows standing
    under Ω's point, `on_object`), fitted again to the part under its digits where a
    grasp from above would close beside the part's highest points (`section`), and cleared of
    the table (`clear_pregrasp`: the pre-grasp slides up by at most the pre-shape's `slide`,
    then the approach tilts towards the top of Ω's region, or of that section).

    Args:
        scene: the trial scene (its camera took `depth`).
        depth: (H, W) float32 metres.
        omega: Ω (`Prior`).
        clearance: hand-table distance (m) a candidate must keep at its pre-grasp.
        gap: measures a candidate's table clearance (`TableFilter.gap` counts the checks).
        standing: the (H, W) mask of the object depth shows standing on the table at a pixel
            (`sim_check.vision.support.standing_object` on `depth`, which the trial passes),
            measured as a part is: the outline an opposed open pose must fit too
            (`fit_preshape`), and what Ω's region and part masks are cut to; None: not known.

    Returns:
        (pre-grasp, the surface point the search pivots about).
    """
    whole = standing(omega.point) if standing is not None else None
    # the part is one of the object's: a mask's pixels off it (on the table, behind) are not
    region, part = on_object(omega.region, whole), on_object(omega.part, whole)
    mask = part if part is not None else region
    points = region_points(depth, mask, scene.camera) if mask is not None else None
    measured = part_geometry(points, scene.camera) if points is not None else None
    object_points = region_points(depth, whole, scene.camera) if whole is not None else None
    outline = part_geometry(object_points, scene.camera) if object_points is not None else None
    fit = fit_preshape(scene.hand, omega.grasp_type, measured, outline=outline)

    def facing(fit: Fit, top: np.ndarray | None = None) -> tuple[Grasp, np.ndarray]:
        return pregrasp(
            depth,
            omega.point,
            fit.grasp_type,
            scene.camera,
            fit.preshape,
            region=region,
            part=part,
            turn=fit.turn,
            top=top,
        )

    base, pivot = facing(fit)
    top = region_top(depth, region, scene.camera) if region is not None else None
    if fit.closing is not None and measured is not None:
        local = section(
            measured,
            points,
            pivot,
            base.rotation @ np.asarray(fit.closing.line),
            band=fit.closing.band,
            span=fit.closing.span,
        )
        if local is not None:
            refit = fit_preshape(scene.hand, omega.grasp_type, local, outline=outline)
            if refit.grasp_type == fit.grasp_type:
                fit, top = refit, local.top  # the highest points lie beside the grip
                base, pivot = facing(fit, top)
    return clear_pregrasp(
        scene, base, pivot, top=top, clearance=clearance, gap=gap, slide=fit.preshape.slide
    )


SWITCH_AFTER = 0
"""Attempts the search gives one grasp type's neighbourhood before it turns to the next of Ω's
ranked types (`plan`'s `alternatives`), and back; 0: s* alone (the paper's search, and the
default: turns changed no trial's outcome in development, docs/grasping.md "Turns between grasp
types")."""


def take_turns(
    streams: Sequence[Iterator[Grasp]], *, attempted: Callable[[Grasp], bool], turn: int
) -> Iterator[Grasp]:
    """The candidates of `streams` in turn, each stream's until `turn` of them were attempted
    (`attempted(grasp)`, asked when the consumer takes the next: `TableFilter.passed` for
    `search`, whose pre-filter skips the others), then the next stream's; a stream that runs out
    leaves the rotation."""
    if turn < 1:
        raise ValueError(f"turn must be >= 1, got {turn}")
    live = list(streams)
    while live:
        for stream in list(live):
            taken = 0
            for grasp in stream:
                yield grasp
                taken += attempted(grasp)
                if taken == turn:
                    break
            else:
                live.remove(stream)


FALLBACK = "power"
"""The grasp type ours alternates with the rest once a held grasp fails the strict test, or
nothing held in `STALL` attempts (`plan`'s `fallback`; docs/grasping.md "The power fallback")."""
STALL = 20
"""Attempts without a held grasp after which ours' fallback starts: half of the paper's budget of
40 (in development ours' first held grasp came within 20 in 216 of 220 trials, within 25 in all)."""


@dataclass(frozen=True)
class Typed:
    """Ω's point, region and part under another grasp type (`plan`'s fallback)."""

    grasp_type: str
    point: tuple[int, int]
    region: np.ndarray | None
    part: np.ndarray | None


def with_fallback(
    primary: Iterator[Grasp], fallback: Iterator[Grasp], *, switch: Callable[[Grasp], bool]
) -> Iterator[Grasp]:
    """`primary`'s candidates until `switch(grasp)` (asked when the consumer takes the next) or
    until they run out, then `fallback`'s and the rest of `primary`'s in alternation, `fallback`
    first; a stream that runs out leaves the alternation."""
    for grasp in primary:
        yield grasp
        if switch(grasp):
            break
    live = [fallback, primary]
    while live:
        for stream in list(live):
            nxt = next(stream, None)
            if nxt is None:
                live.remove(stream)
            else:
                yield nxt


def plan(
    scene: TrialScene,
    frame: Frame,
    omega: Prior,
    *,
    rng: np.random.Generator,
    budget: Budget = PAPER_BUDGET,
    config: AttemptConfig | None = None,
    clearance: float = 0.005,
    alternatives: Sequence[Prior] = (),
    switch_after: int = SWITCH_AFTER,
    fallback: str | None = FALLBACK,
    standing: Callable[[tuple[float, float]], np.ndarray | None] | None = None,
) -> PlanResult:
    """Ours: the pre-grasp of Ω, then the local search over (d, alpha, beta, gamma).

    The pre-grasp faces the surface along its normal unless the hand would then reach into the
    table; it is then tilted towards a top-down approach (`clear_pregrasp`). The local search
    tries the neighbours of the pre-grasp nearest first and skips poses whose hand would touch
    the table (`TableFilter`, the baseline's filter too: a kinematic check, not an attempt; the
    tilt's checks are counted in `checks` as well). With `alternatives` (Ω of the next grasp
    types in Ω's ranking, `sim_check.vision.analysis.alternatives`) the search takes turns:
    `switch_after` attempts around s*'s pre-grasp, then as many around the next type's own
    pre-grasp (its p, its part, its pre-shape), and so on round; a type's pre-grasp is made
    only when its turn comes.

    Args:
        scene: the trial scene (its camera took `frame`).
        frame: the trial's frame (its depth).
        omega: Ω (`Prior`).
        rng: random generator of the local search (order of equally near neighbours).
        budget: attempts and held grasps (`Budget`, the baseline's too).
        config: attempt settings.
        clearance: hand-table distance (m) a candidate must keep at its pre-grasp.
        alternatives: Ω of the grasp types to turn to, in order.
        switch_after: attempts per turn; 0: s* alone (the paper's search).
        fallback: a grasp type (e.g. "power") whose pre-grasp around Ω's point and part the
            search alternates with the rest once a held grasp fails the strict test, once
            `STALL` attempts held nothing, or once the rest has no candidates left
            (`with_fallback`); None, or s* itself: no fallback.
        standing: the object depth shows standing on the table at a pixel (`prior_pregrasp`).
    """
    t0 = time.perf_counter()
    prefilter = TableFilter(scene, clearance=clearance)

    def around(prior: Prior) -> Iterator[Grasp]:
        try:
            base, pivot = prior_pregrasp(
                scene,
                frame.depth,
                prior,
                clearance=clearance,
                gap=prefilter.gap,
                standing=standing,
            )
        except ValueError:
            # depth shows too little around p' for a surface normal (p' on a sliver of the
            # object at the frame's edge): no pre-grasp of this type
            return
        yield from local_search_candidates(base, pivot, rng=rng)

    candidates = (
        take_turns(
            [around(p) for p in (omega, *alternatives)],
            attempted=prefilter.passed,
            turn=switch_after,
        )
        if switch_after > 0
        else around(omega)
    )
    last: list[AttemptResult] = []
    if fallback is not None and fallback != omega.grasp_type:

        def switch(grasp: Grasp) -> bool:
            res = last[-1] if last else None
            weak = res is not None and res.grasp is grasp and res.success and not res.strict
            return weak or (len(last) >= STALL and not any(r.success for r in last))

        other = Typed(fallback, omega.point, omega.region, omega.part)
        candidates = with_fallback(candidates, around(other), switch=switch)
    return search(
        scene,
        candidates,
        method="prior",
        budget=budget,
        config=config,
        started=t0,
        prefilter=prefilter,
        on_attempt=last.append,
    )
