"""Synthetic labelled samples: the MJCF scene template, compiled once, and its renderer.

One scene template (table, floor, lights, a camera, a pool of object instances and distractor slots)
is compiled once per process, together with one OpenGL context. Each sample then draws a random
scene (`gtd.synthetic_scene.sample_scene`) and writes it into the model's runtime fields (poses,
colours, materials, textures, lights, camera, geom visibility), so no recompilation or GL context
creation happens per image and every sample depends only on (seed, index, config), whichever
process renders it.

Labels come from MuJoCo's segmentation rendering: every pixel shows one geom, and a geom named
`{instance}/{part}` carries its part's grasp-type bits (`gtd.objects.part_grasp_bits`). Masks are
therefore exact for the visible surface; multisampling is off so RGB, depth and segmentation agree
pixel for pixel, and mask bit 7 (ignore) is never set. Distractors, the table and the floor carry no
label.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import mujoco
import numpy as np

from gtd.objects import OBJECTS, object_assets_xml, object_body_xml, part_grasp_bits
from gtd.offscreen import OffscreenRenderer, masks_from_geom_ids
from gtd.synthetic_scene import (
    N_TEXTURES,
    Look,
    SceneConfig,
    SyntheticScene,
    sample_rng,
    sample_scene,
)

_PARK = np.array([30.0, 30.0, 1.0])  # where unused instances wait, far outside any view
_TABLE_THICKNESS = 0.03
_TABLE_HEIGHT = 0.75
_N_LIGHTS = 4
_HIDDEN_GROUP = 5  # geom group the default mjvOption does not draw


def _texture_bank_xml(extra: int = 0) -> str:
    """A fixed bank of MuJoCo builtin 2-D textures (checker, gradient, flat; some with edge, cross
    or random-speckle marks). Per image a material picks one, with a random repetition per metre,
    and the geom colour tints it, so appearance varies without recompiling the model."""
    rng = np.random.default_rng(
        20190060
    )  # fixed: the bank is part of the renderer, not of a dataset
    lines = []
    builtins = ["checker", "gradient", "flat"]
    for i in range(N_TEXTURES):
        kind = builtins[i % 3]
        rgb1, rgb2 = _bank_colours(rng)
        mark = ["none", "none", "edge", "cross", "random"][int(rng.integers(5))]
        marks = ""
        if mark != "none":
            markrgb = " ".join(f"{v:.3f}" for v in rng.uniform(0, 1, 3))
            marks = f' mark="{mark}" markrgb="{markrgb}"'
            if mark == "random":
                marks += f' random="{rng.uniform(0.02, 0.3):.3f}"'
        lines.append(
            f'<texture name="tex_{i}" type="2d" builtin="{kind}" rgb1="{rgb1}" rgb2="{rgb2}"{marks} '
            f'width="128" height="128"/>'
        )
    for i in range(N_TEXTURES, N_TEXTURES + extra):
        # placeholders whose pixels `SceneModel` replaces with `procedural_texture` images
        lines.append(
            f'<texture name="tex_{i}" type="2d" builtin="flat" rgb1="1 1 1" rgb2="1 1 1" '
            f'width="{_PROC_SIZE}" height="{_PROC_SIZE}"/>'
        )
    lines.append(
        '<texture name="sky" type="skybox" builtin="gradient" rgb1="0.6 0.65 0.7" rgb2="0.15 0.15 0.18" '
        'width="256" height="256"/>'
    )
    return "\n".join(lines)


_PROC_SIZE = 128
_PROC_SEED = 20190061  # fixed: like the builtin bank, part of the renderer


def procedural_texture(rng: np.random.Generator, *, size: int = _PROC_SIZE) -> np.ndarray:
    """A (size, size, 3) uint8 image texture: fractal value noise, stripes, blobs or speckle in
    two to three random colours, the surfaces that photos have and flat builtin textures lack."""
    kind = int(rng.integers(4))

    def fractal(octaves: int) -> np.ndarray:
        out = np.zeros((size, size), np.float32)
        for o in range(octaves):
            cells = 2 ** (o + 2)
            grid = rng.uniform(0, 1, (cells, cells)).astype(np.float32)
            out += cv2.resize(grid, (size, size), interpolation=cv2.INTER_CUBIC) / 2**o
        out -= out.min()
        return out / max(float(out.max()), 1e-6)

    if kind == 0:  # clouds, wood, marble-like noise
        t = fractal(int(rng.integers(3, 6)))
    elif kind == 1:  # stripes bent by noise
        yy, xx = np.mgrid[0:size, 0:size].astype(np.float32) / size
        a = rng.uniform(0, np.pi)
        freq = rng.uniform(2, 12)
        u = np.cos(a) * xx + np.sin(a) * yy + rng.uniform(0.0, 0.3) * fractal(3)
        t = 0.5 + 0.5 * np.sin(2 * np.pi * freq * u)
    elif kind == 2:  # blobs: thresholded noise
        t = (fractal(3) > rng.uniform(0.35, 0.65)).astype(np.float32)
        t = cv2.GaussianBlur(t, (0, 0), rng.uniform(0.5, 2.0))
    else:  # fine speckle over a gradient
        t = 0.6 * rng.uniform(0, 1, (size, size)).astype(np.float32) + 0.4 * fractal(2)
    colours = rng.uniform(0, 1, (3, 3)).astype(np.float32)
    # two colours blended by t, a third one mixed in by a second noise field
    img = colours[0] * (1 - t[..., None]) + colours[1] * t[..., None]
    mix = fractal(2)[..., None] * rng.uniform(0.0, 0.5)
    img = img * (1 - mix) + colours[2] * mix
    return np.clip(img * 255 + 0.5, 0, 255).astype(np.uint8)


def _bank_colours(rng: np.random.Generator) -> tuple[str, str]:
    # mostly light greys so the geom colour shows through the tint; some coloured patterns
    if rng.uniform() < 0.6:
        a, b = rng.uniform(0.75, 1.0), rng.uniform(0.2, 0.8)
        c1, c2 = np.full(3, a), np.full(3, b)
    else:
        c1, c2 = rng.uniform(0.3, 1.0, 3), rng.uniform(0.0, 0.7, 3)
    return " ".join(f"{v:.3f}" for v in c1), " ".join(f"{v:.3f}" for v in c2)


def template_xml(config: SceneConfig) -> str:
    """MJCF of the scene template: floor, table, lights, camera, object pool, distractor slots.

    Every object in `config.objects` has `instances_per_object` instances (bodies `{object}_{k}`
    with free joints, geoms `{object}_{k}/{part}`), parked far away until a scene uses them.
    """
    w, h = config.width, config.height
    instances = [
        (f"{n}_{k}", n) for n in config.objects for k in range(config.instances_per_object)
    ]
    assets = [_texture_bank_xml(config.extra_textures)]
    meshes = object_assets_xml(OBJECTS[n] for n in config.objects)
    if meshes:
        assets.append(meshes)
    mats = ["table", "floor", *(i for i, _ in instances)]
    mats += [f"distractor_{j}" for j in range(config.slots)]
    for m in mats:
        assets.append(
            f'<material name="mat_{m}" texture="tex_0" texuniform="true" rgba="1 1 1 1"/>'
        )
    bodies = []
    for k, (inst, name) in enumerate(instances):
        park = _PARK + np.array([0.6 * k, 0.0, 0.0])
        bodies.append(
            object_body_xml(OBJECTS[name], name=inst, pos=_t3(park), material=f"mat_{inst}")
        )
    for j in range(config.slots):
        park = _PARK + np.array([0.0, 0.6 * (j + 1), 0.0])
        bodies.append(
            f'<body name="distractor_{j}" pos="{park[0]} {park[1]} {park[2]}">'
            f'<geom name="distractor_{j}/geom" type="box" size="0.05 0.05 0.05" '
            f'material="mat_distractor_{j}" rgba="0.6 0.6 0.6 1"/></body>'
        )
    lights = "\n".join(
        f'<light name="light_{i}" pos="0 0 2" dir="0 0 -1" type="spot" castshadow="false"/>'
        for i in range(_N_LIGHTS)
    )
    leg = 0.025
    legs = "\n".join(
        f'<geom name="table/leg_{i}" type="box" size="{leg} {leg} {(_TABLE_HEIGHT - _TABLE_THICKNESS) / 2}" '
        f'pos="0 0 {-_TABLE_THICKNESS - (_TABLE_HEIGHT - _TABLE_THICKNESS) / 2}" material="mat_table" rgba="0.6 0.6 0.6 1"/>'
        for i in range(4)
    )
    # extent fixes znear/zfar (fractions of it): 1 cm to 50 m, whatever the parked bodies span
    return f"""<mujoco model="gtd_synth">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <size memory="20M"/>
  <statistic extent="2" center="0 0 0.2"/>
  <visual>
    <global offwidth="{w}" offheight="{h}" fovy="{config.fovy}"/>
    <quality offsamples="0" shadowsize="{1024 if config.shadow_probability > 0 else 0}"/>
    <map znear="0.005" zfar="25" shadowclip="1.5"/>
    <headlight ambient="0.2 0.2 0.2" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
  </visual>
  <asset>
{chr(10).join(assets)}
  </asset>
  <worldbody>
{lights}
    <camera name="cam" pos="0 -1 1" quat="1 0 0 0" fovy="{config.fovy}"/>
    <geom name="floor" type="plane" size="6 6 0.1" pos="0 0 {-_TABLE_HEIGHT}" material="mat_floor" rgba="0.6 0.6 0.6 1"/>
    <body name="table">
      <geom name="table/top" type="box" size="0.6 0.5 {_TABLE_THICKNESS / 2}" pos="0 0 {-_TABLE_THICKNESS / 2}" material="mat_table" rgba="0.6 0.6 0.6 1"/>
{legs}
    </body>
{chr(10).join(bodies)}
  </worldbody>
</mujoco>
"""


class SceneModel:
    """The compiled template and the mapping from geoms to grasp-type bits.

    Attributes:
        config: the scene configuration.
        model: the MjModel (its runtime fields are rewritten by `apply`).
        data: the MjData.
        geom_bits: (ngeom,) uint8, the grasp-type bits of each geom (0 = unlabelled).
    """

    def __init__(self, config: SceneConfig) -> None:
        self.config = config
        self.xml = template_xml(config)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.geom_bits = np.zeros(m.ngeom, np.uint8)
        self._instance_geoms: dict[str, list[tuple[int, str]]] = {}
        self._instance_qpos: dict[str, int] = {}
        self._textured: set[int] = set()  # geoms that keep their own texture and colour
        for name in config.objects:
            bits = part_grasp_bits(OBJECTS[name])
            textured = {p.name for p in OBJECTS[name].parts if p.mesh and p.mesh.texture}
            for k in range(config.instances_per_object):
                inst = f"{name}_{k}"
                geoms = []
                for part, b in bits.items():
                    gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"{inst}/{part}")
                    self.geom_bits[gid] = b
                    geoms.append((gid, part))
                    if part in textured:
                        self._textured.add(gid)
                self._instance_geoms[inst] = geoms
                jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{inst}/joint")
                self._instance_qpos[inst] = int(m.jnt_qposadr[jid])
        self._mat = {
            mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_MATERIAL, i)[4:]: i for i in range(m.nmat)
        }
        self._tex = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TEXTURE, f"tex_{i}")
            for i in range(config.n_textures)
        ]
        # before any GL context exists, so the renderer uploads these pixels
        tex_rng = np.random.default_rng(_PROC_SEED)
        for tid in self._tex[N_TEXTURES:]:
            adr, n = int(m.tex_adr[tid]), _PROC_SIZE * _PROC_SIZE * int(m.tex_nchannel[tid])
            pixels = procedural_texture(tex_rng)
            if int(m.tex_nchannel[tid]) == 4:
                pixels = np.concatenate([pixels, np.full_like(pixels[..., :1], 255)], axis=-1)
            m.tex_data[adr : adr + n] = pixels.reshape(-1)
        self._table_geoms = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n)
            for n in ("table/top", *(f"table/leg_{i}" for i in range(4)))
        ]
        self._floor_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor")
        self._distractor_body = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"distractor_{j}")
            for j in range(config.slots)
        ]
        self._distractor_geom = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"distractor_{j}/geom")
            for j in range(config.slots)
        ]
        # template values that `apply` restores before each scene, so no state leaks between images
        self._defaults = {
            name: getattr(m, name).copy()
            for name in (
                "geom_group",
                "geom_rgba",
                "geom_type",
                "geom_size",
                "geom_pos",
                "body_pos",
                "body_quat",
                "mat_texid",
                "mat_texrepeat",
                "mat_specular",
                "mat_shininess",
                "light_active",
                "light_pos",
                "light_dir",
                "light_diffuse",
                "light_ambient",
                "light_specular",
                "light_cutoff",
                "light_exponent",
                "light_castshadow",
                "cam_pos",
                "cam_quat",
                "cam_fovy",
            )
        }

    def apply(self, scene: SyntheticScene) -> None:
        """Show `scene`: write its poses, colours, materials, lights and camera into the model and
        run forward kinematics. Unused instances and distractor slots are hidden."""
        m, d = self.model, self.data
        for name, value in self._defaults.items():
            getattr(m, name)[:] = value
        mujoco.mj_resetData(m, d)
        hidden = set(self._instance_geoms)
        for p in scene.placements:
            hidden.discard(p.instance)
            adr = self._instance_qpos[p.instance]
            d.qpos[adr : adr + 3] = p.pos
            d.qpos[adr + 3 : adr + 7] = p.quat
            for gid, part in self._instance_geoms[p.instance]:
                if gid not in self._textured:
                    m.geom_rgba[gid] = p.rgba[part]
            self._set_look(self._mat[p.instance], p.look, self._tex)
        for inst in hidden:
            for gid, _ in self._instance_geoms[inst]:
                m.geom_group[gid] = _HIDDEN_GROUP
        for j, (bid, gid) in enumerate(
            zip(self._distractor_body, self._distractor_geom, strict=True)
        ):
            if j >= len(scene.distractors):
                m.geom_group[gid] = _HIDDEN_GROUP
                continue
            dis = scene.distractors[j]
            m.body_pos[bid] = dis.pos
            m.body_quat[bid] = dis.quat
            m.geom_type[gid] = (
                mujoco.mjtGeom.mjGEOM_BOX if dis.geom == "box" else mujoco.mjtGeom.mjGEOM_CYLINDER
            )
            m.geom_size[gid] = dis.size
            m.geom_rgba[gid] = dis.rgba
            self._set_look(self._mat[f"distractor_{j}"], dis.look, self._tex)
        # table: top resized, legs moved under its corners
        tx, ty = scene.table_size
        top, legs = self._table_geoms[0], self._table_geoms[1:]
        m.geom_size[top, :2] = (tx, ty)
        for gid, (sx, sy) in zip(legs, ((1, 1), (1, -1), (-1, 1), (-1, -1)), strict=True):
            m.geom_pos[gid, :2] = (sx * (tx - 0.06), sy * (ty - 0.06))
        for gid in self._table_geoms:
            m.geom_rgba[gid] = scene.table_rgba
        self._set_look(self._mat["table"], scene.table_look, self._tex)
        m.geom_rgba[self._floor_geom] = scene.floor_rgba
        self._set_look(self._mat["floor"], scene.floor_look, self._tex)
        for i, light in enumerate(scene.lights[:_N_LIGHTS]):
            m.light_active[i] = 1
            m.light_pos[i] = light.pos
            m.light_dir[i] = light.dir
            m.light_diffuse[i] = light.diffuse
            m.light_ambient[i] = light.ambient
            m.light_specular[i] = light.specular
            m.light_cutoff[i] = light.cutoff
            m.light_exponent[i] = light.exponent
            m.light_castshadow[i] = int(i == 0 and scene.shadows)
        m.light_active[len(scene.lights) :] = 0
        m.vis.headlight.ambient[:] = scene.headlight[0]
        m.vis.headlight.diffuse[:] = scene.headlight[1]
        m.cam_pos[0] = scene.camera.pos
        m.cam_quat[0] = scene.camera.quat
        m.cam_fovy[0] = scene.camera.fovy
        mujoco.mj_forward(m, d)

    def _set_look(self, mat: int, look: Look, bank: list[int]) -> None:
        m = self.model
        m.mat_texid[mat, mujoco.mjtTextureRole.mjTEXROLE_RGB] = (
            bank[look.texture] if look.texture >= 0 else -1
        )
        m.mat_texrepeat[mat] = (look.repeat, look.repeat)
        m.mat_specular[mat] = look.specular
        m.mat_shininess[mat] = look.shininess


@dataclass(frozen=True)
class RenderedSample:
    """One rendered, labelled image.

    Attributes:
        image: (H, W, 3) uint8 RGB (with sensor noise).
        depth: (H, W) float32 metres along the optical axis, 0 = nothing hit.
        masks: (6, H, W) bool grasp-type masks of the visible surface.
        geom_ids: (H, W) int32 model geom id per pixel, -1 for none.
        scene: the random scene it shows.
    """

    image: np.ndarray
    depth: np.ndarray
    masks: np.ndarray
    geom_ids: np.ndarray
    scene: SyntheticScene


class SyntheticRenderer:
    """Renders labelled samples for one `SceneConfig`: template model + offscreen renderer.

    Example:
        with SyntheticRenderer(SceneConfig(width=64, height=48)) as r:
            sample = r.render(seed=0, index=3)
    """

    def __init__(self, config: SceneConfig) -> None:
        self.config = config
        self.scene_model = SceneModel(config)
        self.renderer = OffscreenRenderer(
            self.scene_model.model, width=config.width, height=config.height
        )

    def render_scene(
        self, scene: SyntheticScene, *, rng: np.random.Generator | None = None
    ) -> RenderedSample:
        """Render a given scene; `rng` draws the sensor noise (none without it)."""
        self.scene_model.apply(scene)
        image, depth, geom_ids = self.renderer.render(self.scene_model.data)
        masks = masks_from_geom_ids(geom_ids, self.scene_model.geom_bits)
        if scene.blur > 0:  # optics first: defocus and motion soften, then the sensor adds noise
            image = cv2.GaussianBlur(image, (0, 0), scene.blur)
        if rng is not None and scene.noise > 0:
            # luminance noise, one draw per pixel for all channels (a third of the cost of per-channel)
            noise = np.rint(
                np.float32(scene.noise) * rng.standard_normal(image.shape[:2], dtype=np.float32)
            )
            image = np.clip(image + noise.astype(np.int16)[..., None], 0, 255).astype(np.uint8)
        if scene.jpeg_quality > 0:
            ok, buf = cv2.imencode(
                ".jpg", image[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, scene.jpeg_quality]
            )
            decoded = cv2.imdecode(buf, cv2.IMREAD_COLOR) if ok else None
            if decoded is not None:
                image = np.ascontiguousarray(decoded[..., ::-1])
        return RenderedSample(image, depth, masks, geom_ids, scene)

    def render(self, *, seed: int, index: int) -> RenderedSample:
        """Render sample `index` of the dataset with `seed` (the same pixels in any process).

        A scene in which no labelled pixel is visible is redrawn (up to 5 times) from the same
        generator, so the result stays a function of (seed, index).
        """
        rng = sample_rng(seed, index)
        for _ in range(5):
            scene = sample_scene(rng, self.config)
            sample = self.render_scene(scene, rng=rng)
            if sample.masks.any():
                break
        return sample

    def close(self) -> None:
        """Free the GL resources."""
        self.renderer.close()

    def __enter__(self) -> SyntheticRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _t3(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))
