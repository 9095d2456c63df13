"""Transitional re-exports of the modules gtd/render.py was split into (removed in the next commit)."""

from gtd.labelme import labelme_from_masks
from gtd.offscreen import (
    SYSTEM_PACKAGES,
    OffscreenRenderer,
    RenderError,
    choose_backend,
    gl_backend,
    masks_from_geom_ids,
)
from gtd.synthetic_render import RenderedSample, SceneModel, SceneRenderer, template_xml
from gtd.synthetic_scene import (
    Distractor,
    Light,
    Look,
    Placement,
    Scene,
    SceneConfig,
    intrinsics,
    look_at_quat,
    sample_rng,
    sample_scene,
    scene_record,
)

__all__ = [
    "SYSTEM_PACKAGES",
    "Distractor",
    "Light",
    "Look",
    "OffscreenRenderer",
    "Placement",
    "RenderError",
    "RenderedSample",
    "Scene",
    "SceneConfig",
    "SceneModel",
    "SceneRenderer",
    "choose_backend",
    "gl_backend",
    "intrinsics",
    "labelme_from_masks",
    "look_at_quat",
    "masks_from_geom_ids",
    "sample_rng",
    "sample_scene",
    "scene_record",
    "template_xml",
]
