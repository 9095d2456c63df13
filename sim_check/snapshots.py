"""PNG snapshots of a trial, drawn from the physics states its attempts recorded.

Each attempt keeps the state at the end of its phases (`AttemptResult.phase_states`); a snapshot
restores such a state and renders it, so the picture is what the trial did, never a second run of
an attempt. `snapshot`: the frame with Ω's ROI and point, then each method's executed grasp,
lifted. `failure_snapshot` (half size): the frame with Ω, then the attempt that explains a failed
trial (`sim_check.results.best_attempt`) after the squeeze and at its end, labelled with why it
failed and the trial's histogram of attempt causes.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import cv2
import numpy as np

from gtd.io import write_png
from sim_check.results import best_attempt

if TYPE_CHECKING:
    from sim_check.grasp.scene import Frame, TrialRenderer
    from sim_check.grasp.search import PlanResult
    from sim_check.spec import TrialSpec
    from sim_check.vision.analysis import Omega


def _label(img: np.ndarray, lines: Sequence[str]) -> np.ndarray:
    img = np.ascontiguousarray(img)
    for i, text in enumerate(lines):
        # large enough to read at half size (the failure snapshots)
        org = (10, 34 + 34 * i)
        cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, 0.9, (255, 255, 255), 5)
        cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, 0.9, (0, 0, 0), 2)
    return img


def _omega_panel(frame: Frame, omega: Omega) -> np.ndarray:
    pic = frame.image.copy()
    x, y, w, h = omega.roi
    cv2.rectangle(pic, (x, y), (x + w - 1, y + h - 1), (255, 255, 0), 2)
    cv2.circle(pic, tuple(int(v) for v in omega.point), 6, (255, 0, 255), -1)
    return _label(pic, [f"s* = {omega.grasp_type}"])


CAUSE_TEXT = {
    "no_contact": "no contact: the fingers closed on nothing",
    "slipped": "slipped: touched, but did not come up with the hand",
    "strict": "held, failed the strict push test",
    "other_lifted": "another object came up with it",
    "held": "held, passed the strict test",
}


def _phase_image(
    renderer: TrialRenderer, states: dict[str, np.ndarray], *phases: str
) -> np.ndarray | None:
    """The image of the first of `phases` that the attempt reached, or None."""
    for phase in phases:
        if phase in states:
            return renderer.render_state(states[phase])
    return None


def failure_snapshot(
    spec: TrialSpec, frame: Frame, omega: Omega, res: PlanResult, renderer: TrialRenderer
) -> None:
    """`snapshots/failures/METHOD_HAND_OBJECT_TT.png` of one method's failed trial."""
    best = best_attempt(res)
    panels = [_omega_panel(frame, omega)]
    dark = frame.image // 3
    if best is None:
        panels += [_label(dark.copy(), [f"{res.method}: no attempt passed the pre-filter"])] * 2
    else:
        squeezed = _phase_image(renderer, best.phase_states, "squeezed")
        end = _phase_image(renderer, best.phase_states, "pushed", "lifted", "squeezed")
        hist = ", ".join(f"{k} {v}" for k, v in sorted(Counter(r.cause for r in res.tried).items()))
        panels.append(
            _label(
                dark.copy() if squeezed is None else squeezed,
                [
                    f"{res.method}: best of {len(res.tried)} attempts",
                    f"after the squeeze: {best.grasp.grasp_type}",
                ],
            )
        )
        lines = [CAUSE_TEXT.get(best.cause, best.cause), f"rise {1000 * best.rise:.0f} mm"]
        if best.tested:
            lines.append(
                f"push: moved {1000 * best.moved:.0f} mm, turned {math.degrees(best.turned):.0f} deg"
            )
        panels.append(_label(dark.copy() if end is None else end, [*lines, hist]))
    name = f"{res.method}_{spec.hand}_{spec.object}_{spec.trial:02d}.png"
    strip = np.concatenate(panels, axis=1)
    half = cv2.resize(
        strip, (strip.shape[1] // 2, strip.shape[0] // 2), interpolation=cv2.INTER_AREA
    )
    write_png(Path(str(spec.failure_dir)) / name, half)


def snapshot(
    spec: TrialSpec,
    frame: Frame,
    omega: Omega,
    plans: Sequence[PlanResult],
    renderer: TrialRenderer,
) -> None:
    """`snapshots/HAND_OBJECT_TT.png`: the frame with Ω, then each method's executed grasp at
    the end of its lift (darkened frame: no grasp held)."""
    panels = [_omega_panel(frame, omega)]
    for res in plans:
        img = None
        if res.best is not None:
            img = _phase_image(renderer, res.best.phase_states, "lifted")
        img = np.ascontiguousarray(frame.image // 3 if img is None else img)
        label = f"{res.method}: {'held' if res.success else 'no grasp'} after {res.attempts}"
        cv2.putText(img, label, (10, 30), cv2.FONT_HERSHEY_SIMPLEX, 0.9, (0, 0, 0), 2)
        panels.append(img)
    out = Path(str(spec.snapshot_dir)) / f"{spec.hand}_{spec.object}_{spec.trial:02d}.png"
    write_png(out, np.concatenate(panels, axis=1))
