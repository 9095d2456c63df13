"""labelme's own examples (Debian's `labelme-examples`) as fixtures: files no one here wrote.

Every example folder imports with the label maps under `tests/gtd/data/`; the masks of the
tutorial image agree with the `label.png` that labelme's `labelme_json_to_dataset` made; labelme's
COCO export imports with `_background_: []`. CI installs the package (`.ci/run`).
"""

from pathlib import Path

import numpy as np
import PIL.Image
import pytest

from gtd.coco import import_coco
from gtd.convert import import_labelme
from gtd.dataset import list_ids, read_masks, read_sample, validate_dataset
from gtd.label_map import read_label_map
from gtd.taxonomy import class_index

EXAMPLES = Path("/usr/share/doc/labelme-examples/examples")
MAPS = Path(__file__).parent / "data"
# the folders of labelme JSON files, and how many each holds
FOLDERS = {
    "bbox_detection/data_annotated": 3,
    "classification/data_annotated": 2,
    "instance_segmentation/data_annotated": 3,
    "semantic_segmentation/data_annotated": 3,
    "primitives": 1,
    "tutorial": 1,
    "video_annotation/data_annotated": 5,
}

pytestmark = pytest.mark.skipif(
    not EXAMPLES.is_dir(),
    reason="Debian's labelme-examples is not installed (apt-get install labelme-examples; "
    ".ci/run installs it)",
)


def test_the_folders_hold_every_labelme_example():
    found = sorted(
        str(p.relative_to(EXAMPLES))
        for p in EXAMPLES.rglob("*.json")
        if "dataset_coco" not in str(p)
    )
    assert len(found) == sum(FOLDERS.values()) == 18
    assert all(str(Path(f).parent) in FOLDERS for f in found)


@pytest.mark.parametrize("folder", sorted(FOLDERS))
def test_every_example_imports_with_the_map(tmp_path, folder):
    root = tmp_path / "ds"
    result = import_labelme(
        EXAMPLES / folder, root, label_map=read_label_map(MAPS / "labelme_examples.yaml")
    )
    assert result.problems == []
    assert result.imported == FOLDERS[folder] == len(list_ids(root))
    assert validate_dataset(root) == []


def test_without_a_map_object_labels_are_named(tmp_path):
    result = import_labelme(EXAMPLES / "tutorial", tmp_path / "ds")
    (problem,) = result.problems
    assert problem.path == str(EXAMPLES / "tutorial" / "apc2016_obj3.json")
    assert "label 'shelf' is not a grasp type" in problem.reason and "--map" in problem.reason


def test_tutorial_masks_match_labelmes_label_png(tmp_path):
    # each object label to a grasp type of its own, so the import's masks separate the labels
    label_map = read_label_map(MAPS / "apc2016_one_type_each.yaml")
    result = import_labelme(EXAMPLES / "tutorial", tmp_path / "ds", label_map=label_map)
    assert result.imported == 1
    sample = read_sample(tmp_path / "ds", "apc2016_obj3")
    # the image is the embedded imageData (its imagePath names the JSON itself)
    assert sample.image.shape == (907, 1210, 3)
    out = EXAMPLES / "tutorial" / "apc2016_obj3_json"
    names = (out / "label_names.txt").read_text().split()
    label_png = np.asarray(PIL.Image.open(out / "label.png"))  # class indices into names
    # label.png lets the last shape win where shapes overlap; we keep every shape's pixels, so
    # compare with our masks composed in the file's shape order the same way
    order = [s["label"] for s in _shapes(EXAMPLES / "tutorial" / "apc2016_obj3.json")]
    masks = {label: sample.masks[class_index(label_map.rules[label][0])] for label in order}
    for i, label in enumerate(order):
        later = np.zeros_like(masks[label])
        for other in order[i + 1 :]:
            later |= masks[other]
        ours, theirs = masks[label] & ~later, label_png == names.index(label)
        iou = (ours & theirs).sum() / (ours | theirs).sum()
        assert iou >= 0.99, (label, iou)


def _shapes(path):
    import json

    return json.loads(path.read_text())["shapes"]


def test_primitives_every_shape_type_gives_its_pixels(tmp_path):
    label_map = read_label_map(MAPS / "primitives.yaml")
    import_labelme(EXAMPLES / "primitives", tmp_path / "ds", label_map=label_map)
    masks = read_masks(tmp_path / "ds", "primitives")[0]
    for s in _shapes(EXAMPLES / "primitives" / "primitives.json"):
        pts = np.asarray(s["points"])
        # a vertex, or for lines (drawn without caps) the middle of the first segment
        (x, y) = np.round(pts[:2].mean(0) if s["shape_type"] in ("line", "linestrip") else pts[0])
        x, y = int(x), int(y)
        assert masks[class_index(label_map.rules[s["label"]][0]), y, x], s["label"]
    point = masks[class_index("tripod")]
    assert abs(point.sum() - np.pi * 5.5**2) < 10  # labelme's point: a disc of radius 5


def test_labelmes_coco_export_imports_with_background_ignored(tmp_path):
    coco = EXAMPLES / "instance_segmentation" / "data_dataset_coco" / "annotations.json"
    label_map = read_label_map(MAPS / "labelme_examples.yaml")
    assert label_map.rules["_background_"] == ()
    counts = import_coco(coco, tmp_path / "coco", label_map=label_map)
    assert counts["images"] == 3 and counts["annotations"] + counts["ignored"] == 12
    assert validate_dataset(tmp_path / "coco") == []
    # the same bottle, from labelme's JSON: polygons filled with the outline (labelme) against
    # pixel centres inside (COCO), so they differ by about the boundary pixels
    import_labelme(
        EXAMPLES / "instance_segmentation" / "data_annotated", tmp_path / "lm", label_map=label_map
    )
    lw = class_index("large_wrap")
    a = read_masks(tmp_path / "coco", "2011_000003")[0][lw]
    b = read_masks(tmp_path / "lm", "2011_000003")[0][lw]
    assert a.sum() > 500 and (a & ~b).sum() == 0 and (a & b).sum() / (a | b).sum() > 0.9
