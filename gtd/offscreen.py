"""Offscreen MuJoCo rendering on a CPU: the OpenGL backend probe and `OffscreenRenderer`.

`OffscreenRenderer` draws a model's camera 0 into RGB, depth (metres along the optical axis) and
geom ids (MuJoCo's segmentation rendering, one geom per pixel); `masks_from_geom_ids` turns geom ids
into grasp-type masks. Multisampling should be off in the model (`offsamples="0"`) so RGB, depth and
segmentation agree pixel for pixel. Both the synthetic-data renderer (`gtd.synthetic_render`) and the
grasping trial (`sim_check.grasp.scene`) render through it.

Offscreen OpenGL: EGL (Mesa llvmpipe on a CPU) first, OSMesa second, chosen by probing each in a
subprocess the first time a renderer is made (a process cannot switch PyOpenGL platforms once one is
loaded); `MUJOCO_GL=egl|osmesa` puts that one first.
"""

from __future__ import annotations

import functools
import importlib
import importlib.util
import os
import subprocess
import sys
from collections.abc import Callable
from typing import Any

import mujoco
import numpy as np

from gtd.errors import GtdError
from gtd.masks import unpack_masks
from gtd.taxonomy import NUM_CLASSES

SYSTEM_PACKAGES = {
    "egl": "libegl1 libgl1 libgl1-mesa-dri",
    "osmesa": "libosmesa6",
}
"""Debian packages that provide each offscreen OpenGL backend (Mesa; llvmpipe renders on the CPU)."""


class RenderError(GtdError, RuntimeError):
    """Offscreen rendering is unavailable or failed; the message says what to install."""


# ---------------------------------------------------------------------------------------------
# offscreen OpenGL backend

_PROBE = """
import os, sys
b = sys.argv[1]
os.environ["MUJOCO_GL"] = b
os.environ["PYOPENGL_PLATFORM"] = b
import mujoco
if b == "egl":
    from mujoco.egl import GLContext
else:
    from mujoco.osmesa import GLContext
c = GLContext(16, 16)
c.make_current()
m = mujoco.MjModel.from_xml_string("<mujoco><visual><global offwidth='16' offheight='16'/></visual></mujoco>")
r = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_100)
r.free()
c.free()
"""


@functools.cache
def gl_backend() -> str:
    """Choose the offscreen OpenGL backend for this process: "egl" or "osmesa".

    Honours a backend already loaded in this process, then `GTD_GL_BACKEND` (set for child
    processes once a parent has probed), then probes `MUJOCO_GL` (if egl/osmesa) and the others in
    subprocesses. The choice is exported to `MUJOCO_GL`, `PYOPENGL_PLATFORM` and `GTD_GL_BACKEND`.

    Raises:
        RenderError: no backend works; the message names the Debian packages to install.
    """
    if "OpenGL" in sys.modules:  # PyOpenGL already bound to a platform; only that one can work
        return os.environ.get("PYOPENGL_PLATFORM", os.environ.get("MUJOCO_GL", "egl")).lower()
    inherited = os.environ.get("GTD_GL_BACKEND")
    if inherited in SYSTEM_PACKAGES:
        return _export_backend(inherited)
    requested = os.environ.get("MUJOCO_GL", "").lower()
    order = [requested] if requested in SYSTEM_PACKAGES else []
    order += [b for b in ("egl", "osmesa") if b not in order]
    return _export_backend(choose_backend(order, probe=_probe_backend))


def choose_backend(order: list[str], *, probe: Callable[[str], str | None]) -> str:
    """The first backend in `order` for which `probe` reports no error.

    Args:
        order: backend names to try.
        probe: returns None when the backend works, else a one-line reason.

    Raises:
        RenderError: none works; the message lists each reason and the Debian packages to install.
    """
    failures = []
    for backend in order:
        reason = probe(backend)
        if reason is None:
            return backend
        failures.append(f"{backend}: {reason}")
    packages = " ".join(SYSTEM_PACKAGES[b] for b in SYSTEM_PACKAGES)
    raise RenderError(
        "no offscreen OpenGL backend works (" + "; ".join(failures) + "). "
        f"Install Mesa's EGL or OSMesa, e.g. `apt-get install {packages}`, "
        "or set MUJOCO_GL to a backend that works on this machine."
    )


def _probe_backend(backend: str) -> str | None:
    """Create a context and a MuJoCo render context with `backend` in a fresh interpreter."""
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    try:
        result = subprocess.run(
            [sys.executable, "-c", _PROBE, backend],
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
    except subprocess.TimeoutExpired:
        return "timed out"
    if result.returncode == 0:
        return None
    return (result.stderr.strip().splitlines() or ["unknown error"])[-1]


def _export_backend(backend: str) -> str:
    os.environ["MUJOCO_GL"] = backend
    os.environ["PYOPENGL_PLATFORM"] = backend
    os.environ["GTD_GL_BACKEND"] = backend
    return backend


@functools.cache
def _load_triton_first() -> None:
    """Import triton (torch's compiler, which bundles its own LLVM) before the first GL context:
    Mesa's software drivers load their LLVM with the context, and libtriton loaded after it
    crashes the process (a segfault the first time torch builds a model after a render). In
    this order both load; 0.2 s, once per process, where triton is installed."""
    if importlib.util.find_spec("triton") is not None:
        importlib.import_module("triton")


def _gl_context(width: int, height: int) -> Any:
    backend = gl_backend()
    _load_triton_first()
    try:
        if backend == "egl":
            from mujoco.egl import GLContext
        elif backend == "osmesa":
            from mujoco.osmesa import GLContext
        else:
            from mujoco.rendering.classic.gl_context import GLContext
        ctx = GLContext(width, height)
        ctx.make_current()
    except Exception as e:
        pkg = SYSTEM_PACKAGES.get(backend, "an OpenGL driver")
        raise RenderError(
            f"cannot create an offscreen OpenGL context with MUJOCO_GL={backend} ({e}); "
            f"install `apt-get install {pkg}` or try MUJOCO_GL=osmesa"
        ) from None
    return ctx


class OffscreenRenderer:
    """An OpenGL context and MuJoCo render context for one model; renders RGB, depth and geom ids.

    Use as a context manager (or call `close`) so the GL resources are freed deterministically.
    """

    def __init__(self, model: mujoco.MjModel, *, width: int, height: int) -> None:
        self.model = model
        self.width, self.height = width, height
        self._gl = _gl_context(width, height)
        try:
            self._con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100)
        except Exception as e:
            self._gl.free()
            raise RenderError(
                f"MuJoCo cannot start OpenGL rendering with {gl_backend()}: {e}"
            ) from None
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        self._con.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=max(1000, 2 * model.ngeom))
        self._option = mujoco.MjvOption()
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._camera.fixedcamid = 0
        self._rect = mujoco.MjrRect(0, 0, width, height)

    def render(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Render the model's camera 0 in the state `data`.

        Returns:
            image (H, W, 3) uint8 RGB; depth (H, W) float32 metres along the optical axis, 0 where
            nothing was hit; geom_ids (H, W) int32 model geom id per pixel, -1 for none.
        """
        if self._con is None:
            raise RenderError("render called after close")
        self._gl.make_current()
        m, scn, h, w = self.model, self._scene, self.height, self.width
        mujoco.mjv_updateScene(
            m, data, self._option, None, self._camera, mujoco.mjtCatBit.mjCAT_ALL, scn
        )
        scn.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        scn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
        scn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0
        rgb = np.empty((h, w, 3), np.uint8)
        raw_depth = np.empty((h, w), np.float32)
        mujoco.mjr_render(self._rect, scn, self._con)
        mujoco.mjr_readPixels(rgb, raw_depth, self._rect, self._con)
        scn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
        scn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
        seg = np.empty((h, w, 3), np.uint8)
        mujoco.mjr_render(self._rect, scn, self._con)
        mujoco.mjr_readPixels(seg, None, self._rect, self._con)
        scn.flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
        scn.flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0

        # segmentation colour = scene geom index + 1 (0 = background); map it to model geom ids
        lut = np.full(scn.ngeom + 1, -1, np.int32)
        for i in range(scn.ngeom):
            g = scn.geoms[i]
            if g.segid >= 0 and g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                lut[g.segid + 1] = g.objid
        seg32 = seg.astype(np.int32)
        segid = seg32[..., 0] | (seg32[..., 1] << 8) | (seg32[..., 2] << 16)
        geom_ids = lut[np.minimum(segid, scn.ngeom)]
        depth = _linear_depth(raw_depth, m)
        # OpenGL rows start at the bottom
        return rgb[::-1].copy(), depth[::-1].copy(), geom_ids[::-1].copy()

    def close(self) -> None:
        """Free the render and GL contexts (idempotent)."""
        if getattr(self, "_con", None) is not None:
            self._gl.make_current()
            self._con.free()
            self._con = None
            self._gl.free()

    def __enter__(self) -> OffscreenRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _linear_depth(raw: np.ndarray, model: mujoco.MjModel) -> np.ndarray:
    """Reversed-Z depth buffer values (1 = near, 0 = far) -> metres; far (nothing hit) -> 0."""
    extent = model.stat.extent
    near = np.float64(np.float32(model.vis.map.znear * extent))
    far = np.float64(np.float32(model.vis.map.zfar * extent))
    c = -(far + near) / (far - near) * -0.5 - 0.5
    dcoef = -(2 * far * near) / (far - near) * -0.5
    depth = dcoef / (raw.astype(np.float64) + c)
    return np.where(raw > 0, depth, 0.0).astype(np.float32)


def masks_from_geom_ids(geom_ids: np.ndarray, geom_bits: np.ndarray) -> np.ndarray:
    """Grasp-type masks from a geom-id image: each pixel gets its geom's part bits.

    Args:
        geom_ids: (H, W) int, model geom id per pixel, -1 for none.
        geom_bits: (ngeom,) uint8 grasp-type bits per geom.

    Returns:
        (6, H, W) bool.
    """
    lut = np.concatenate([[0], geom_bits]).astype(np.uint8)
    packed = lut[geom_ids + 1]
    masks, _ = unpack_masks(packed)
    return masks[:NUM_CLASSES]
