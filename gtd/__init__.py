"""GTD core: grasp-type taxonomy, the `gtd-v1` dataset format and its IO, polygon rasterising,
labelme and COCO conversion, torch datasets and transforms, the household object set, the MuJoCo
scene renderer for synthetic data, and YAML config loading. Every other package imports this one."""

from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES

__all__ = ["GRASP_TYPES", "NUM_CLASSES"]
