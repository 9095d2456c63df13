"""The search both planners share: try candidate grasps under one budget and rank the held ones.

`search` runs the candidates an iterator yields, skipping those the kinematic pre-filter
(`TableFilter`) rejects without an attempt, until `Budget.n_feasible` grasps held (pushing each as
it is found, with the settling strict test, `AttemptConfig.push_settle`, and stopping at the
first that withstands it) or `Budget.max_attempts`
attempts are spent; `rank_held` orders the held grasps (those that withstood the push first, then
by the force-closure LP margin and the Ferrari-Canny epsilon of their contacts) and the first is
the grasp executed; `confirm_strict` then runs its strict test in full, the one a trial reports.
`local_search_candidates` is our neighbourhood of a pre-grasp over
S = {d, alpha, beta, gamma}, nearest first.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections import Counter
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field

import numpy as np

from sim_check.grasp.attempt import (
    AttemptConfig,
    AttemptResult,
    attempt_key,
    execute,
    strict_test,
    table_clearance,
    with_quality,
)
from sim_check.grasp.geometry import Grasp, perturb
from sim_check.grasp.scene import TrialScene


@dataclass(frozen=True)
class Budget:
    """What a search may spend.

    Attributes:
        max_attempts: attempt budget (40 in the paper); the same for both methods.
        n_feasible: go on until this many held grasps (1: stop at the first, as the paper counts),
            or until one passes the strict test; every attempt after the first held one counts too.
    """

    max_attempts: int = 40
    n_feasible: int = 1


PAPER_BUDGET = Budget()
"""40 attempts, stopping at the first held grasp (the paper's count)."""


@dataclass(frozen=True)
class PlanResult:
    """Outcome of a search.

    Attributes:
        method: "prior" or "baseline".
        success: a feasible grasp was found.
        attempts: attempts until the first feasible grasp (the budget when none was found).
        seconds: wall time of the search.
        feasible: the feasible attempts ranked best first by (fc_margin, epsilon).
        tried: every attempt in order.
        checks: kinematic pre-filter checks made (`TableFilter`; no attempt, not counted in
            `attempts`).
        rejected: candidates the pre-filter skipped.
        seconds_first: wall time until the first feasible grasp was found (the plan an
            unranked search, `n_feasible` 1, would return); NaN when none was found.
    """

    method: str
    success: bool
    attempts: int
    seconds: float
    feasible: tuple[AttemptResult, ...] = field(default=())
    tried: tuple[AttemptResult, ...] = field(default=())
    checks: int = 0
    rejected: int = 0
    seconds_first: float = math.nan

    @property
    def best(self) -> AttemptResult | None:
        """The best-ranked feasible grasp, if any: the one executed."""
        return self.feasible[0] if self.feasible else None

    @property
    def first(self) -> AttemptResult | None:
        """The first feasible grasp found, if any (what an unranked search would execute)."""
        return next((r for r in self.tried if r.success), None)


def rank_held(feasible: list[AttemptResult]) -> tuple[AttemptResult, ...]:
    """Held grasps best first: those that passed the strict test (when it ran), then by the
    force-closure margin and the Ferrari-Canny epsilon of their contacts.

    The contacts' quality (`with_quality`) is computed only where it decides the order: for the
    grasps of a strict result that more than one grasp shares. A lone grasp, or the one that
    passed among those that failed, comes first without it."""
    groups = Counter(r.strict for r in feasible)
    rated = [with_quality(r) if groups[r.strict] > 1 else r for r in feasible]
    return tuple(
        sorted(
            rated,
            key=lambda r: (r.strict, _or_low(r.fc_margin), _or_low(r.epsilon)),
            reverse=True,
        )
    )


def _or_low(value: float) -> float:
    """A quality not computed (NaN) sorts as the lowest: it is never compared with one that is."""
    return -math.inf if math.isnan(value) else value


def _replaced(plan: PlanResult, old: AttemptResult, new: AttemptResult) -> PlanResult:
    """The plan with attempt `old` replaced by `new` in `feasible` and `tried` alike (so that
    the first feasible grasp and the executed one stay the same object where they were)."""
    return dataclasses.replace(
        plan,
        feasible=tuple(new if r is old else r for r in plan.feasible),
        tried=tuple(new if r is old else r for r in plan.tried),
    )


def search(
    scene: TrialScene,
    candidates: Iterable[Grasp],
    *,
    method: str,
    budget: Budget = PAPER_BUDGET,
    config: AttemptConfig | None = None,
    started: float | None = None,
    prefilter: TableFilter | None = None,
    max_rejected: int = 2000,
    strict: bool = True,
    on_attempt: Callable[[AttemptResult], None] | None = None,
) -> PlanResult:
    """Try grasps from an iterator until `n_feasible` are feasible or the budget is spent.

    Every candidate the pre-filter passes is an attempt and counts against the budget; those it
    rejects are skipped without an attempt, and so is a candidate whose attempt was already
    made (`attempt_key`: from the reset scene it would end as it ended), without a check (the
    same rules for every method).

    Args:
        scene: the trial scene.
        candidates: iterator of `Grasp`s.
        method: label of the result ("prior" or "baseline").
        budget: attempts and held grasps (`Budget`); with `strict` the search also stops at the
            first held grasp that passes the strict test.
        config: attempt settings.
        started: `time.perf_counter()` when planning began (default: now), for `seconds`.
        prefilter: the kinematic check (`TableFilter`); None: every candidate is attempted.
        max_rejected: stop after this many rejected or repeated candidates in a row (an endless
            generator whose every pose is rejected).
        strict: run the strict test on every held grasp as it is found, from its kept held
            state, stop at the first that passes, and rank those that passed first
            (`rank_held`).
        on_attempt: called with every attempt's result (after its strict test), before the
            next candidate is taken.

    Returns:
        The plan result; `attempts` counts attempts up to the first feasible grasp.
    """
    t0 = time.perf_counter() if started is None else started
    max_attempts, n_feasible = budget.max_attempts, budget.n_feasible
    tried: list[AttemptResult] = []
    feasible: list[AttemptResult] = []
    first = None
    seconds_first = math.nan
    streak = 0
    made: set[tuple[object, ...]] = set()
    for grasp in candidates:
        if len(tried) >= max_attempts or streak >= max_rejected:
            break
        key = attempt_key(scene, grasp)
        if key in made:
            streak += 1
            continue
        if prefilter is not None and not prefilter(grasp):
            streak += 1
            continue
        streak = 0
        made.add(key)
        res = execute(scene, grasp, config=config, strict=False)
        if res.success:
            if first is None:
                first = len(tried) + 1
                seconds_first = time.perf_counter() - t0
            if strict:
                # every held grasp gets the strict test from its kept held state, so that the
                # grasp executed is one that withstands it when any does; the first that does
                # ends the search, as the ranking would put it before every grasp that fails
                res = strict_test(scene, res, config=config)
            feasible.append(res)
        tried.append(res)
        if on_attempt is not None:
            on_attempt(res)
        if len(feasible) >= n_feasible or (feasible and feasible[-1].strict):
            break
    ranked = rank_held(feasible)
    rated = {id(r.grip): r for r in ranked if r.grip is not None}
    tried = [rated.get(id(r.grip), r) if r.grip is not None else r for r in tried]
    return PlanResult(
        method,
        bool(feasible),
        first if first is not None else max_attempts,
        time.perf_counter() - t0,
        ranked,
        tuple(tried),
        prefilter.checks if prefilter is not None else 0,
        prefilter.rejected if prefilter is not None else 0,
        seconds_first,
    )


def confirm_strict(
    scene: TrialScene, plan: PlanResult, *, config: AttemptConfig | None = None
) -> PlanResult:
    """The plan with what a trial reports of its executed grasp: the strict test run in full,
    every direction its whole `push_s` (`AttemptConfig.push_settle` off), from the grasp's kept
    held state, and the quality of its contacts (`with_quality`).

    The search screens held grasps with the settling test (a direction ends once the object
    rests in the hand) and rates their contacts only where the ranking needs it, which is
    planning; the `success_strict`, `fc_margin` and `epsilon` a trial reports come from here,
    run after planning as `success_dgb` is. The grasp is replaced in `feasible` and `tried`
    alike (the first feasible grasp stays the same object).
    """
    cfg = config or AttemptConfig()
    best = plan.best
    if best is None:
        return plan
    full = with_quality(best)
    if best.tested and cfg.push_settle:
        full = strict_test(
            scene,
            dataclasses.replace(
                full,
                tested=False,
                strict=False,
                steps=best.steps - best.phase_steps.get("push", 0),
            ),
            config=dataclasses.replace(cfg, push_settle=False),
        )
    return _replaced(plan, best, full)


class TableFilter:
    """The kinematic pre-filter both methods share: a candidate whose palm, at its pre-grasp in
    the open pre-shape, comes closer than `clearance` to the table is skipped, without an attempt.

    It counts every check (`checks`, also those `clear_pregrasp` makes while choosing our tilt)
    and every rejection (`rejected`), which results.csv reports per method.
    """

    def __init__(self, scene: TrialScene, *, clearance: float = 0.005) -> None:
        self.scene = scene
        self.clearance = clearance
        self.checks = 0
        self.rejected = 0
        self._last: tuple[Grasp, bool] | None = None

    def gap(self, grasp: Grasp) -> float:
        """The palm-table distance of a grasp (`table_clearance`), counted as a check."""
        self.checks += 1
        return table_clearance(self.scene, grasp)

    def __call__(self, grasp: Grasp) -> bool:
        """True if the grasp clears the table (an attempt may run)."""
        ok = self.gap(grasp) >= self.clearance
        self.rejected += not ok
        self._last = (grasp, ok)
        return ok

    def passed(self, grasp: Grasp) -> bool:
        """Whether the last check was of `grasp` and passed it (`search` then attempted it)."""
        return self._last is not None and self._last[0] is grasp and self._last[1]


SEARCH_STEPS = (0.01, math.radians(15), math.radians(15), math.radians(45))
"""Unit steps of the local search over S = (d, alpha, beta, gamma): metres, then radians."""


def local_search_candidates(
    base: Grasp,
    pivot: np.ndarray,
    *,
    rng: np.random.Generator,
    steps: tuple[float, float, float, float] = SEARCH_STEPS,
    levels: tuple[int, int, int, int] = (2, 2, 2, 2),
    accept: Callable[[Grasp], bool] | None = None,
) -> Iterator[Grasp]:
    """The pre-grasp, then its neighbours on a grid over S = (d, alpha, beta, gamma), nearest first.

    The grid has `levels[i]` steps of `steps[i]` either side of the pre-grasp in each coordinate
    (gamma also 180 degrees: the palm turned about its normal); candidates come in order of their
    L1 distance from the pre-grasp counted in steps, ties in random order (`rng`), so the search
    tries small corrections before large ones and never repeats a pose.

    Args:
        base: the pre-grasp.
        pivot: (3,) surface point p' the palm rotates about.
        rng: random generator (ties).
        steps: unit step of d (m), alpha, beta, gamma (radians).
        levels: steps either side per coordinate.
        accept: optional filter (e.g. the hand clears the table); rejected poses are skipped
            without an attempt.

    Yields:
        `Grasp`s, the pre-grasp first.
    """
    axes = [np.arange(-n, n + 1) for n in levels]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 4).astype(np.float64)
    values = grid * np.asarray(steps)
    cost = np.abs(grid).sum(axis=1)
    # the palm turned by 180 degrees about its normal (thumb side swapped), as far as gamma = 0
    flip = values.copy()
    flip[:, 3] += math.pi
    values = np.concatenate([values, flip])
    cost = np.concatenate([cost, cost + levels[3]])
    order = np.lexsort((rng.random(len(cost)), cost))
    # gamma +-180 degrees is reached from both sides: each pose once, at its lower cost
    key = np.round(values, 9)
    key[:, 3] = np.round(np.mod(values[:, 3], 2 * math.pi), 6) % round(2 * math.pi, 6)
    _, first = np.unique(key[order], axis=0, return_index=True)
    order = order[np.sort(first)]
    for d, alpha, beta, gamma in values[order]:
        cand = perturb(
            base, pivot, d=float(d), alpha=float(alpha), beta=float(beta), gamma=float(gamma)
        )
        if accept is None or accept(cand):
            yield cand
