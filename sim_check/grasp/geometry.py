"""Grasp geometry: palm frames, grasps about a surface point, and what depth says of a surface.

Pure functions of numbers, depth images and a `gtd.camera.Camera`: no physics. A `Grasp` is a palm
pose with a grasp type; `grasp_at` puts the palm's contact point (the hand's site `palm_centre`) at a
distance from a surface point along the approach, `perturb` moves it over S = (d, alpha, beta,
gamma) about a pivot, `tilted_towards_table` turns the approach towards straight down. From depth:
the surface point and normal at a pixel (`surface_normal`), and of a region of pixels its points,
principal axis and top (`region_points`, `region_axis`, `region_top`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from gtd.camera import Camera


@dataclass(frozen=True)
class Grasp:
    """A palm pose with a grasp type.

    Attributes:
        grasp_type: name from `gtd.taxonomy.GRASP_TYPES` (pre-shape and fingers).
        position: (3,) palm contact point (the hand's site `palm_centre`, the centre of the palm's
            contact surface) in world (m) at the pre-grasp.
        rotation: (3, 3) palm orientation; column 2 is the approach direction (into the object).
        target: (3,) where the guarded approach ends at the latest (the palm contact point on the
            surface); None: at `position`.
        ctrl: the open pose, (actuator, value) pairs: ours carries its fitted pre-shape's (one of
            `sim_check.grasp.hands.PreShape.opposed` where the fit took it); None: the grasp
            type's pre-shape (the baseline).
    """

    grasp_type: str
    position: np.ndarray
    rotation: np.ndarray
    target: np.ndarray | None = None
    ctrl: tuple[tuple[str, float], ...] | None = None


def rotation_about(axis: int, angle: float) -> np.ndarray:
    """(3, 3) rotation by `angle` radians about coordinate axis 0 (x), 1 (y) or 2 (z)."""
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = np.eye(3)
    r[i, i] = r[j, j] = c
    r[i, j], r[j, i] = -s, s
    return r


def palm_frame(approach: np.ndarray, axis: np.ndarray | None = None) -> np.ndarray:
    """Palm rotation (3, 3) with z along `approach` and y as close to `axis` as possible.

    Args:
        approach: (3,) direction into the object.
        axis: (3,) preferred palm y up to sign (e.g. the axis of a cylinder to wrap); None or
            parallel to `approach`: world z, or world x if that is parallel too. The sign is
            chosen so that y points down (or is horizontal).
    """
    z = np.asarray(approach, dtype=np.float64)
    z = z / np.linalg.norm(z)
    for cand in (axis, (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)):
        if cand is None:
            continue
        y = np.asarray(cand, dtype=np.float64)
        y = y - z * (y @ z)
        if np.linalg.norm(y) > 1e-3:
            break
    y = y / np.linalg.norm(y)
    if y[2] > 1e-6:  # y points down where it can: the Shadow thumb (at -y) then stays off the table
        y = -y
    return np.stack([np.cross(y, z), y, z], axis=1)


def grasp_at(
    grasp_type: str,
    point: np.ndarray,
    rotation: np.ndarray,
    offset: float,
    shift: float = 0.0,
    side: float = 0.0,
    *,
    guarded: bool = False,
    ctrl: tuple[tuple[str, float], ...] | None = None,
) -> Grasp:
    """The grasp whose palm faces `point` along rotation's z at distance `offset`.

    Args:
        grasp_type: the grasp type.
        point: (3,) surface point.
        rotation: (3, 3) palm orientation (column 2: approach direction).
        offset: distance d of the palm contact point from the surface along the approach.
        shift: where on the palm the point lands: `shift` metres along the palm's x (towards the
            fingers) from the palm contact point (a pre-shape's `shift`; 0 for the baseline).
        side: and `side` metres along the palm's y (a pre-shape's `side`; 0 for the baseline).
        guarded: the approach goes on past the pre-grasp towards the surface point until the
            first touch (the baseline's stand-off pre-grasp); False: it ends at the pre-grasp.
        ctrl: the open pose (`Grasp.ctrl`); None: the grasp type's.
    """
    point = np.asarray(point, dtype=np.float64)
    rotation = np.asarray(rotation, dtype=np.float64)
    on_surface = point - shift * rotation[:, 0] - side * rotation[:, 1]
    return Grasp(
        grasp_type,
        on_surface - offset * rotation[:, 2],
        rotation,
        on_surface if guarded else None,
        ctrl,
    )


def palm_offsets(grasp: Grasp, pivot: np.ndarray) -> tuple[float, float, float]:
    """Where `pivot` lies in the grasp's palm frame: (offset along z, shift along x, side along
    y), the arguments that `grasp_at` rebuilds the grasp from about that pivot."""
    rel = np.asarray(pivot, dtype=np.float64) - grasp.position
    return (
        float(rel @ grasp.rotation[:, 2]),
        float(rel @ grasp.rotation[:, 0]),
        float(rel @ grasp.rotation[:, 1]),
    )


def perturb(
    grasp: Grasp, pivot: np.ndarray, *, d: float, alpha: float, beta: float, gamma: float
) -> Grasp:
    """Move a grasp by S = (d, alpha, beta, gamma): rotate the palm about its own x, y, z axes
    (radians) pivoting at `pivot` (the surface point), then shift it by d back along the approach."""
    rot = (
        grasp.rotation
        @ rotation_about(2, gamma)
        @ rotation_about(1, beta)
        @ rotation_about(0, alpha)
    )
    offset, shift, side = palm_offsets(grasp, pivot)
    return grasp_at(
        grasp.grasp_type,
        pivot,
        rot,
        offset + d,
        shift,
        side,
        guarded=grasp.target is not None,
        ctrl=grasp.ctrl,
    )


def tilted_towards_table(grasp: Grasp, pivot: np.ndarray, angle: float) -> Grasp:
    """The grasp with its approach direction turned by `angle` (radians) towards straight down,
    pivoting about `pivot`; the palm's y axis keeps as close to its old direction as it can.

    Used when the hand at the surface normal would reach into the table (a low side face):
    approaching more from above keeps it clear."""
    z = grasp.rotation[:, 2]
    down = np.array([0.0, 0.0, -1.0])
    axis = np.cross(z, down)
    if np.linalg.norm(axis) < 1e-9 or angle == 0.0:
        return grasp
    axis /= np.linalg.norm(axis)
    # Rodrigues rotation of the whole palm frame about `axis` (world)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    turn_max = math.acos(float(np.clip(z @ down, -1.0, 1.0)))
    a = min(angle, turn_max)
    r = np.eye(3) + math.sin(a) * k + (1 - math.cos(a)) * (k @ k)
    rot = r @ grasp.rotation
    return grasp_at(
        grasp.grasp_type,
        pivot,
        rot,
        *palm_offsets(grasp, pivot),
        guarded=grasp.target is not None,
        ctrl=grasp.ctrl,
    )


def surface_normal(
    depth: np.ndarray, xy: tuple[float, float], camera: Camera, *, radius: int = 6
) -> tuple[np.ndarray, np.ndarray]:
    """Surface point and normal at a pixel from depth.

    Fits a plane (PCA) to the back-projected pixels within `radius` of `xy`, keeping those within
    1.5 cm of the centre point so that a neighbouring surface does not tilt the fit. Where fewer
    than 3 such points lie in the window (a sliver of the object at the frame's edge or behind a
    depth edge), the window grows to 2 and 4 times `radius` before giving up.

    Args:
        depth: (H, W) float32 metres, 0 unknown.
        xy: pixel (x = column, y = row).
        camera: camera of `depth`.
        radius: half-size of the window in pixels.

    Returns:
        point (3,) and unit normal (3,) in world, the normal facing the camera.

    Raises:
        ValueError: fewer than 3 depth points near the pixel in the largest window.
    """
    for r in (radius, 2 * radius, 4 * radius):
        fit = _plane_at(depth, xy, camera, radius=r)
        if fit is not None:
            return fit
    raise ValueError(f"too few depth points within {4 * radius} px of pixel {xy} for a normal")


def _plane_at(
    depth: np.ndarray, xy: tuple[float, float], camera: Camera, *, radius: int
) -> tuple[np.ndarray, np.ndarray] | None:
    """`surface_normal` in one window; None where it holds fewer than 3 points near the centre."""
    h, w = depth.shape
    x0, y0 = round(float(xy[0])), round(float(xy[1]))
    ys, xs = np.mgrid[
        max(0, y0 - radius) : min(h, y0 + radius + 1), max(0, x0 - radius) : min(w, x0 + radius + 1)
    ]
    pts = camera.backproject(depth, np.stack([xs.ravel(), ys.ravel()], axis=1))
    valid = np.isfinite(pts).all(axis=1)
    if not valid.any():
        return None
    pts = pts[valid]
    d2 = ((xs.ravel()[valid] - x0) ** 2 + (ys.ravel()[valid] - y0) ** 2).astype(np.float64)
    centre = pts[np.argmin(d2)]
    pts = pts[np.linalg.norm(pts - centre, axis=1) < 0.015]
    if len(pts) < 3:
        return None
    _, _, vt = np.linalg.svd(pts - pts.mean(axis=0), full_matrices=False)
    normal = vt[2]
    cam_pos, _ = camera.pose()
    if normal @ (cam_pos - centre) < 0:
        normal = -normal
    return centre, normal / np.linalg.norm(normal)


def region_points(depth: np.ndarray, region: np.ndarray, camera: Camera) -> np.ndarray | None:
    """(N, 3) world points of up to about 3000 of `region`'s pixels with known depth; None when
    fewer than 10 pixels or points."""
    ys, xs = np.nonzero(region)
    if len(xs) < 10:
        return None
    step = max(1, len(xs) // 3000)
    pts = camera.backproject(depth, np.stack([xs[::step], ys[::step]], axis=1))
    pts = pts[np.isfinite(pts).all(axis=1)]
    return pts if len(pts) >= 10 else None


def region_axis(depth: np.ndarray, region: np.ndarray, camera: Camera) -> np.ndarray | None:
    """Principal axis (3,) in world of the back-projected pixels of a region, or None if empty.

    Args:
        depth: (H, W) float32 metres.
        region: (H, W) bool, e.g. the Ω grasp-type region inside the ROI.
        camera: camera of `depth`.
    """
    pts = region_points(depth, region, camera)
    if pts is None:
        return None
    _, _, vt = np.linalg.svd(pts - pts.mean(axis=0), full_matrices=False)
    return vt[0]


def region_top(
    depth: np.ndarray, region: np.ndarray, camera: Camera, *, band: float = 0.01
) -> np.ndarray | None:
    """Centre (3,) in world of the highest part of a region: the mean of its back-projected points
    within `band` metres of its highest point (e.g. the visible lid of a can); None if empty."""
    pts = region_points(depth, region, camera)
    if pts is None:
        return None
    return pts[pts[:, 2] >= pts[:, 2].max() - band].mean(axis=0)


def middle_move(points: np.ndarray | None, point: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The move (3,) of `point` along the unit `axis` to the middle of the extent along it of
    the part whose points are `points` (no move without points)."""
    if points is None:
        return np.zeros(3)
    t = (points - point) @ axis
    return 0.5 * float(t.min() + t.max()) * axis


def footprint_move(
    points: np.ndarray | None, point: np.ndarray, rotation: np.ndarray
) -> np.ndarray:
    """The move (3,) of `point` along the horizontal x and y axes of `rotation` (a palm frame
    facing down) to the middle of the extent (2nd to 98th percentile) of `points` along each:
    the middle of the part's footprint as depth shows it (no move without points)."""
    if points is None:
        return np.zeros(3)
    move = np.zeros(3)
    for axis in (rotation[:, 0], rotation[:, 1]):
        flat = np.array([axis[0], axis[1], 0.0])
        if np.linalg.norm(flat) < 1e-6:
            continue
        flat /= np.linalg.norm(flat)
        lo, hi = np.percentile((points - point) @ flat, [2, 98])
        move += 0.5 * float(lo + hi) * flat
    return move


@dataclass(frozen=True)
class PartGeometry:
    """A part as depth and its mask show it (`measure_part`), in the table frame (z up, the
    table's top at z = 0), metres.

    Attributes:
        axis: (3,) unit principal axis of the part's points (the axis a wrap lies along).
        length: extent of the points along `axis` (2nd to 98th percentile).
        width: extent across `axis` as the camera sees it: along the direction perpendicular to
            the axis and the line of sight (the silhouette's width; the depth extent shows only
            the near half of a round part).
        height: the part's top above the table (its highest points, `region_top`'s band).
        top: (3,) centre of the part's highest points (`region_top`).
        depth: the part's vertical extent as seen (top to its lowest visible point).
    """

    axis: np.ndarray
    length: float
    width: float
    height: float
    top: np.ndarray
    depth: float = 0.0


def measure_part(
    depth: np.ndarray, mask: np.ndarray, camera: Camera, *, band: float = 0.01
) -> PartGeometry | None:
    """What a pre-shape needs to know of a part, from depth and the part's mask only (the same
    for a model's mask and the oracle's): its axis, length, width across the axis and height.

    Args:
        depth: (H, W) float32 metres.
        mask: (H, W) bool, the part's pixels (Ω's `part`, or its `region`).
        camera: camera of `depth`.
        band: as `region_top`.

    Returns:
        The measures, or None when fewer than 10 pixels of the mask have depth.
    """
    pts = region_points(depth, mask, camera)
    return None if pts is None else part_geometry(pts, camera, band=band)


def part_geometry(pts: np.ndarray, camera: Camera, *, band: float = 0.01) -> PartGeometry:
    """`measure_part`'s measures of a part's back-projected points (`region_points`), for a
    caller that needs the points too.

    Args:
        pts: (N, 3) world points, N >= 10.
        camera: the camera they were seen from (the width is measured across its line of sight).
        band: as `region_top`.
    """
    centre = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - centre, full_matrices=False)
    axis = vt[0]
    cam_pos, _ = camera.pose()
    sight = centre - np.asarray(cam_pos, dtype=np.float64)
    across = np.cross(axis, sight)
    if np.linalg.norm(across) < 1e-9:  # the axis along the line of sight: the next PCA axis
        across = vt[1]
    across = across / np.linalg.norm(across)

    def extent(direction: np.ndarray) -> float:
        lo, hi = np.percentile(pts @ direction, [2.0, 98.0])
        return float(hi - lo)

    top = pts[pts[:, 2] >= pts[:, 2].max() - band].mean(axis=0)
    return PartGeometry(
        axis=axis,
        length=extent(axis),
        width=extent(across),
        height=float(pts[:, 2].max()),
        top=top,
        depth=extent(np.array([0.0, 0.0, 1.0])),
    )


def section(
    part: PartGeometry,
    points: np.ndarray | None,
    centre: np.ndarray,
    line: np.ndarray,
    *,
    band: float,
    span: float,
    tolerance: float = 0.01,
) -> PartGeometry | None:
    """The part as the digits of a grasp from above meet it: its points within `band` of the
    vertical plane through `centre` along the horizontal part of `line`, and within `span` of
    `centre` along it. Where the part's highest points lie outside that band (more than
    `tolerance` above the band's highest point: a post or a fin beside the grip), the part
    with the band's top (at `centre`'s x and y) and visible depth, measured as `measure_part`
    measures them; else None (the part as measured).
    """
    flat = np.array([line[0], line[1], 0.0])
    if points is None or np.linalg.norm(flat) < 1e-6:
        return None
    flat /= np.linalg.norm(flat)
    across = np.array([-flat[1], flat[0], 0.0])
    rel = points - centre
    inside = points[(np.abs(rel @ across) <= band) & (np.abs(rel @ flat) <= span)]
    if len(inside) < 10 or inside[:, 2].max() >= points[:, 2].max() - tolerance:
        return None
    z = inside[:, 2]
    lo, hi = np.percentile(z, [2.0, 98.0])
    top = np.array([centre[0], centre[1], float(z[z >= z.max() - tolerance].mean())])
    return dataclasses.replace(part, height=float(z.max()), top=top, depth=float(hi - lo))
