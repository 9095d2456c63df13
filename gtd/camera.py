"""The pinhole camera shared by the synthetic renderer and the grasping experiment.

A `Camera` is a MuJoCo camera: it sits at `pos` and looks along `forward` (its -z axis) with its
y axis up (world z up, then turned by `roll` about the viewing direction) and x to the right.
Pixels are square, MuJoCo's field of view `fovy` is vertical, and pixel centres lie at integer
coordinates, so fx = fy = (H / 2) / tan(fovy / 2) and the principal point is the image centre
((W - 1) / 2, (H - 1) / 2). Depth is the distance along the optical axis in metres.

Image points are (x, y) = (column, row), as OpenCV and labelme write them; world points are
(x, y, z) metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np


def pinhole_intrinsics(*, width: int, height: int, fovy: float) -> dict[str, float]:
    """Pinhole intrinsics {fx, fy, cx, cy} in pixels of a MuJoCo camera, pixel centres at integers.

    Args:
        width, height: image size in pixels.
        fovy: vertical field of view in degrees.
    """
    f = height / 2 / math.tan(math.radians(fovy) / 2)
    return {"fx": f, "fy": f, "cx": (width - 1) / 2, "cy": (height - 1) / 2}


@dataclass(frozen=True)
class Camera:
    """A pinhole camera in the world: pose, field of view and image size.

    Make one with `Camera.look_at` (a position and a target) or `Camera.orbit` (a target and
    MuJoCo's `mjvCamera` distance, azimuth and elevation).

    Attributes:
        pos: (x, y, z) camera centre in the world (m).
        forward: unit viewing direction (x, y, z); not vertical.
        roll: radians about the viewing direction (0: image y axis in the plane of world z).
        fovy: vertical field of view in degrees.
        width, height: image size in pixels.
    """

    pos: tuple[float, float, float]
    forward: tuple[float, float, float]
    roll: float = 0.0
    fovy: float = 45.0
    width: int = 640
    height: int = 480

    @classmethod
    def look_at(
        cls,
        pos: np.ndarray | tuple[float, float, float],
        target: np.ndarray | tuple[float, float, float],
        *,
        roll: float = 0.0,
        fovy: float = 45.0,
        width: int = 640,
        height: int = 480,
    ) -> Camera:
        """A camera at `pos` looking at `target` ((3,) world points, not straight above each other)."""
        forward = np.asarray(target, np.float64) - np.asarray(pos, np.float64)
        forward /= np.linalg.norm(forward)
        return cls(_t3(pos), _t3(forward), roll, fovy, width, height)

    @classmethod
    def orbit(
        cls,
        lookat: tuple[float, float, float],
        *,
        distance: float,
        azimuth: float,
        elevation: float,
        fovy: float = 45.0,
        width: int = 640,
        height: int = 480,
    ) -> Camera:
        """A camera `distance` metres from `lookat`, in MuJoCo's `mjvCamera` convention.

        Args:
            lookat: (x, y, z) world point at the image centre (m).
            distance: from `lookat` to the camera (m).
            azimuth: degrees about world z of the viewing direction.
            elevation: degrees of the viewing direction; negative looks down.
        """
        az, el = math.radians(azimuth), math.radians(elevation)
        forward = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
        pos = np.asarray(lookat, dtype=np.float64) - distance * forward
        return cls(_t3(pos), _t3(forward), 0.0, fovy, width, height)

    def rotation(self) -> np.ndarray:
        """(3, 3) float64 camera-to-world rotation; columns = camera x (right), y (up), z
        (backwards), as MuJoCo cameras."""
        forward = np.asarray(self.forward, np.float64)
        right = np.cross(forward, np.array([0.0, 0.0, 1.0]))
        right /= np.linalg.norm(right)
        up = np.cross(right, forward)
        if self.roll:
            c, s = math.cos(self.roll), math.sin(self.roll)
            right, up = c * right + s * up, -s * right + c * up
        return np.column_stack([right, up, -forward])

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Camera position (3,) and rotation (3, 3) (see `rotation`) in the world."""
        return np.asarray(self.pos, np.float64), self.rotation()

    @property
    def quat(self) -> tuple[float, float, float, float]:
        """Orientation (w, x, y, z) of the MuJoCo camera (`cam_quat`)."""
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, self.rotation().reshape(-1))
        return (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3]))

    def intrinsics(self) -> dict[str, float]:
        """Pinhole intrinsics {fx, fy, cx, cy} in pixels (see `pinhole_intrinsics`)."""
        return pinhole_intrinsics(width=self.width, height=self.height, fovy=self.fovy)

    def matrix(self) -> np.ndarray:
        """(3, 3) float64 intrinsic matrix K (OpenCV convention)."""
        k = self.intrinsics()
        return np.array([[k["fx"], 0, k["cx"]], [0, k["fy"], k["cy"]], [0, 0, 1]])

    def project(self, points: np.ndarray) -> np.ndarray:
        """Pixel coordinates of world points (the inverse of `backproject`).

        Args:
            points: (N, 3) world points (m), in front of the camera.

        Returns:
            (N, 2) float64 (x, y) = (column, row).
        """
        pos, rot = self.pose()
        cam = (np.asarray(points, dtype=np.float64).reshape(-1, 3) - pos) @ rot
        z = -cam[:, 2]
        k = self.intrinsics()
        return np.stack(
            [k["fx"] * cam[:, 0] / z + k["cx"], -k["fy"] * cam[:, 1] / z + k["cy"]], axis=1
        )

    def backproject(self, depth: np.ndarray, xy: np.ndarray) -> np.ndarray:
        """World points of image pixels from a depth image this camera took.

        Args:
            depth: (H, W) float32 depth in metres (z along the optical axis); 0 = unknown.
            xy: (N, 2) pixel coordinates (x = column, y = row), integers or floats; each is read
                at its nearest pixel.

        Returns:
            (N, 3) float64 world points; rows with unknown depth are NaN.
        """
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        cols = np.clip(np.rint(xy[:, 0]).astype(int), 0, depth.shape[1] - 1)
        rows = np.clip(np.rint(xy[:, 1]).astype(int), 0, depth.shape[0] - 1)
        z = depth[rows, cols].astype(np.float64)
        k = self.intrinsics()
        # OpenCV camera frame (x right, y down, z forward) -> MuJoCo camera frame (y up, z backwards)
        x = (xy[:, 0] - k["cx"]) * z / k["fx"]
        y = (xy[:, 1] - k["cy"]) * z / k["fy"]
        pts_cam = np.stack([x, -y, -z], axis=1)
        pos, rot = self.pose()
        out = pos + pts_cam @ rot.T
        out[~(z > 0)] = np.nan
        return out

    def mjcf(self, *, name: str = "cam") -> str:
        """The MJCF `<camera>` element that puts a MuJoCo camera at this pose and field of view."""
        rot = self.rotation()
        xyaxes = " ".join(f"{v:.6g}" for v in (*rot[:, 0], *rot[:, 1]))
        x, y, z = self.pos
        return (
            f'<camera name="{name}" pos="{x:.6g} {y:.6g} {z:.6g}" xyaxes="{xyaxes}" '
            f'fovy="{self.fovy:.6g}"/>'
        )


def _t3(v: np.ndarray | tuple[float, float, float]) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))
