"""Tests for gtd.coco: COCO export/import that keeps overlapping grasp-type labels."""

import json
import warnings

import cv2
import numpy as np
import pytest
from pycocotools import mask as mask_util

from gtd.coco import export_coco, import_coco, polygons_to_mask, rle_decode, rle_encode
from gtd.dataset import create_dataset, list_ids, read_info, read_sample, write_sample
from gtd.io import DatasetError
from gtd.label_map import read_label_map
from gtd.labelme import LabelmeDoc, Shape, doc_from_polygons
from gtd.masks import rasterize_shape
from gtd.taxonomy import GRASP_TYPES, NUM_CLASSES, class_index


def _rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


def _image(h, w, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def _coco_rle_string(counts):
    """COCO's compressed RLE (maskApi.c rleToString), written out here from the algorithm."""
    out = []
    for i, x in enumerate(counts):
        if i > 2:
            x -= counts[i - 2]
        more = True
        while more:
            c = x & 0x1F
            x >>= 5
            more = (x != -1) if (c & 0x10) else (x != 0)
            if more:
                c |= 0x20
            out.append(chr(c + 48))
    return "".join(out)


# --- RLE ------------------------------------------------------------------------------------


def test_rle_encode_known_counts():
    mask = np.array([[0, 1, 1], [0, 1, 0]], bool)
    # column-major: 0 0 | 1 1 | 1 0 -> runs 2 zeros, 3 ones, 1 zero
    assert rle_encode(mask) == {"size": [2, 3], "counts": [2, 3, 1]}
    starts_on = np.array([[1, 0], [1, 0]], bool)
    assert rle_encode(starts_on)["counts"] == [0, 2, 2]  # the first run is always zeros
    assert rle_encode(np.zeros((2, 2), bool))["counts"] == [4]
    assert rle_encode(np.ones((2, 2), bool))["counts"] == [0, 4]


def test_rle_round_trip_random_masks():
    rng = np.random.default_rng(0)
    for h, w in [(1, 1), (3, 7), (17, 5), (32, 32)]:
        for p in (0.0, 0.1, 0.5, 1.0):
            mask = rng.random((h, w)) < p
            before = mask.copy()
            rle = rle_encode(mask)
            np.testing.assert_array_equal(mask, before)
            json.dumps(rle)  # plain JSON types
            np.testing.assert_array_equal(rle_decode(rle), mask)


def test_compressed_rle_literals_worked_by_hand():
    # counts [0, 4]: '0' + 0, '0' + 4
    np.testing.assert_array_equal(rle_decode({"size": [2, 2], "counts": "04"}), np.ones((2, 2)))
    # counts [3, 2, 5, 1]: from the fourth on, a count is stored as the delta to the one two
    # before (maskApi.c: `if (i > 2) x -= cnts[i - 2]`), so 1 is stored as 1 - 2 = -1, the
    # 5-bit group 31 with the sign bit 0x10 set -> chr(48 + 31) = 'O'
    mask = rle_decode({"size": [1, 11], "counts": "325O"})
    assert mask.astype(int).tolist() == [[0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1]]
    # 100 needs two 5-bit groups: 100 & 31 = 4 with the continuation bit -> 'T', then 3 -> '3'
    mask = rle_decode({"size": [10, 11], "counts": b"T3:"})  # 100 zeros, 10 ones (bytes too)
    assert mask.sum() == 10 and mask.ravel(order="F")[100:].all()


def test_compressed_rle_matches_the_coco_algorithm():
    rng = np.random.default_rng(1)
    for h, w in [(5, 4), (40, 30), (64, 48)]:
        mask = np.zeros((h, w), bool)
        mask[rng.integers(0, h) :, rng.integers(0, w) :] = True
        mask ^= rng.random((h, w)) < 0.05
        string = _coco_rle_string(rle_encode(mask)["counts"])
        np.testing.assert_array_equal(rle_decode({"size": [h, w], "counts": string}), mask)


def test_bad_rle_is_a_value_error():
    with pytest.raises(ValueError, match="RLE counts sum to 3, expected 4"):
        rle_decode({"size": [2, 2], "counts": [1, 2]})
    with pytest.raises(ValueError, match="end in the middle of a number"):
        rle_decode({"size": [2, 2], "counts": "P"})  # 'P' - 48 = 0x20: "more follows"
    with pytest.raises(ValueError):
        rle_decode({"size": [2, 2], "counts": [5, -1]})


# --- export / import ------------------------------------------------------------------------


def _overlap_dataset(root):
    """Three images: polygons that overlap, a circle and a mask-only image, and an unlabelled one."""
    create_dataset(root)
    doc = doc_from_polygons(
        [
            ("large_wrap", _rect(2, 2, 14, 10)),
            ("pinch", _rect(10, 6, 20, 16)),
            ("pinch", np.array([[1, 13], [6, 13], [3, 18]], float)),
        ],
        image_path="",
        height=20,
        width=24,
    )
    write_sample(root, "a", image=_image(20, 24, 0), labels=doc)
    circle = LabelmeDoc(
        shapes=[
            Shape(label="tripod", points=np.array([[8.0, 8.0], [12.0, 8.0]]), shape_type="circle"),
            Shape(label="power", points=_rect(4, 4, 12, 12)),
        ],
        image_path="",
        image_height=16,
        image_width=16,
    )
    write_sample(root, "b", image=_image(16, 16, 1), labels=circle)
    masks = np.zeros((NUM_CLASSES, 12, 10), bool)
    masks[class_index("small_wrap"), 2:9, 1:5] = True
    masks[class_index("precision"), 5:11, 3:9] = True
    write_sample(root, "c", image=_image(12, 10, 2), masks=masks)
    write_sample(root, "d", image=_image(8, 8, 3))
    return root


def test_export_writes_one_annotation_per_image_type_and_polygon(tmp_path):
    root = _overlap_dataset(tmp_path / "src")
    counts = export_coco(root, root / "coco.json")
    coco = json.loads((root / "coco.json").read_text())
    assert counts == {"images": 4, "annotations": 3 + 2 + 2}
    assert [c["name"] for c in coco["categories"]] == list(GRASP_TYPES)
    assert [c["id"] for c in coco["categories"]] == [1, 2, 3, 4, 5, 6]
    assert coco["categories"][0]["supercategory"] == "power"
    assert coco["categories"][3]["supercategory"] == "precision"
    images = {i["file_name"]: i for i in coco["images"]}
    assert images["images/a.png"] == {
        "id": 1,
        "file_name": "images/a.png",
        "width": 24,
        "height": 20,
    }
    assert images["images/d.png"]["width"] == 8
    by_image = {}
    for ann in coco["annotations"]:
        by_image.setdefault(ann["image_id"], []).append(ann)
    a = by_image[1]
    assert sorted(ann["category_id"] for ann in a) == [1, 4, 4]
    lw = next(ann for ann in a if ann["category_id"] == 1)
    # the polygon runs along the pixel edges: columns 2..14 and rows 2..10 span [2, 15] x [2, 11]
    assert lw["segmentation"] == [[2.0, 2.0, 2.0, 11.0, 15.0, 11.0, 15.0, 2.0]]
    assert lw["bbox"] == [2.0, 2.0, 13.0, 9.0] and lw["area"] == 13 * 9
    assert 11 * 11 in [ann["area"] for ann in a] and all(ann["iscrowd"] == 0 for ann in a)
    b = by_image[2]
    assert sorted(ann["category_id"] for ann in b) == [3, 6]  # power, tripod (a circle)
    assert all(isinstance(ann["segmentation"], list) for ann in b)
    c = by_image[3]
    assert [ann["category_id"] for ann in c] == [2, 5]
    assert all(isinstance(ann["segmentation"], list) for ann in c)
    assert c[0]["bbox"] == [1.0, 2.0, 4.0, 7.0] and c[0]["area"] == 28
    assert 4 not in by_image  # the unlabelled image is listed, with no annotations
    assert len({ann["id"] for ann in coco["annotations"]}) == len(coco["annotations"])


def test_export_import_round_trip_keeps_overlaps_pixel_exact(tmp_path):
    src = _overlap_dataset(tmp_path / "src")
    export_coco(src, tmp_path / "coco.json")
    counts = import_coco(tmp_path / "coco.json", tmp_path / "dst", images_dir=src)
    labels = counts.pop("labels")
    assert counts == {"images": 4, "annotations": 7, "ignored": 0, "crowd": 0, "renamed": {}}
    assert sum(labels.values()) == 7 and set(labels) <= set(GRASP_TYPES)
    dst = tmp_path / "dst"
    assert list_ids(dst) == list_ids(src)
    for sample_id in ("a", "b", "c"):
        before, after = read_sample(src, sample_id), read_sample(dst, sample_id)
        np.testing.assert_array_equal(after.image, before.image)
        np.testing.assert_array_equal(after.masks, before.masks)
    a = read_sample(dst, "a")
    lw, pi = class_index("large_wrap"), class_index("pinch")
    assert (a.masks[lw] & a.masks[pi]).sum() == 5 * 5  # cols 10..14, rows 6..10
    assert sorted(s.label for s in a.labels.shapes) == ["large_wrap", "pinch", "pinch"]
    # the pixels come back as labelme's polygon through the boundary pixels' centres
    lw_shape = next(s for s in a.labels.shapes if s.label == "large_wrap")
    assert sorted(map(tuple, lw_shape.points)) == sorted(map(tuple, _rect(2, 2, 14, 10)))
    # RLE annotations come back as traced polygons too, for labelme users
    c = read_sample(dst, "c")
    assert {s.label for s in c.labels.shapes} == {"small_wrap", "precision"}
    assert (src / "images" / "a.png").read_bytes() == (dst / "images" / "a.png").read_bytes()


def _coco_file(tmp_path, *, categories=None, annotations=None, images=None):
    image = _image(10, 12)
    cv2.imwrite(str(tmp_path / "img.jpg"), image[..., ::-1])
    coco = {
        "images": images
        if images is not None
        else [{"id": 7, "file_name": "img.jpg", "width": 12, "height": 10}],
        "annotations": annotations
        if annotations is not None
        else [{"id": 1, "image_id": 7, "category_id": 3, "segmentation": [[1, 1, 8, 1, 8, 6]]}],
        "categories": categories
        if categories is not None
        else [{"id": 3, "name": "pinch"}, {"id": 9, "name": "tripod"}],
    }
    path = tmp_path / "in.json"
    path.write_text(json.dumps(coco))
    return path


@pytest.mark.filterwarnings("ignore:__array__ implementation:DeprecationWarning")
def test_import_keeps_the_jpeg_and_maps_category_ids_by_name(tmp_path):
    path = _coco_file(tmp_path)
    rle = rle_encode(rasterize_shape(_rect(0, 0, 3, 3), height=10, width=12))
    rle["counts"] = _coco_rle_string(rle["counts"])  # compressed, as pycocotools writes it
    coco = json.loads(path.read_text())
    coco["annotations"].append({"id": 2, "image_id": 7, "category_id": 9, "segmentation": rle})
    path.write_text(json.dumps(coco))
    import_coco(path, tmp_path / "ds")
    assert (tmp_path / "ds" / "images" / "img.jpg").read_bytes() == (
        tmp_path / "img.jpg"
    ).read_bytes()
    s = read_sample(tmp_path / "ds", "img")
    reference = mask_util.decode(
        mask_util.merge(mask_util.frPyObjects([[1, 1, 8, 1, 8, 6]], 10, 12))
    )
    np.testing.assert_array_equal(s.masks[class_index("pinch")], reference.astype(bool))
    assert s.masks[class_index("tripod")].sum() == 16
    assert not s.masks[[0, 1, 2, 4]].any()


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (
            {"categories": [{"id": 1, "name": "person"}]},
            "in.json: category 1: label 'person' is not a grasp type.*--map",
        ),
        ({"categories": [{"name": "pinch"}]}, r"in.json: categories\[0\]: category .* has no 'id'"),
        (
            {
                "annotations": [
                    {"id": 5, "image_id": 7, "category_id": 4, "segmentation": [[1, 1, 2, 2, 3, 1]]}
                ]
            },
            "in.json: annotation 5 has unknown category_id 4",
        ),
        (
            {
                "annotations": [
                    {"id": 5, "image_id": 7, "category_id": 3, "segmentation": [[1, 1, 2, 2]]}
                ]
            },
            "annotation 5: polygon with fewer than 3 points",
        ),
        (
            {
                "annotations": [
                    {"id": 5, "image_id": 7, "category_id": 3, "segmentation": [[1, 1, 2]]}
                ]
            },
            "annotation 5: a polygon must be a flat list of x, y numbers",
        ),
        (
            {
                "annotations": [
                    {
                        "id": 5,
                        "image_id": 7,
                        "category_id": 3,
                        "segmentation": {"size": [10, 12], "counts": [3]},
                    }
                ]
            },
            r"annotation 5: bad RLE \(RLE counts sum to 3, expected 120\)",
        ),
        (
            {
                "annotations": [
                    {
                        "id": 5,
                        "image_id": 7,
                        "category_id": 3,
                        "segmentation": {"size": [2, 2], "counts": [4]},
                    }
                ]
            },
            r"annotation 5: RLE size \(2, 2\) differs",
        ),
        (
            {"annotations": [{"id": 5, "image_id": 7, "category_id": 3}]},
            "annotation 5: no segmentation",
        ),
        (
            {"images": [{"id": 7, "file_name": "gone.png"}]},
            "gone.png: image of COCO image id 7 not found",
        ),
        (
            {"images": [{"id": 7, "file_name": "img.jpg", "width": 5, "height": 10}]},
            "img.jpg: size 12x10 differs",
        ),
        (
            {"images": [{"file_name": "img.jpg"}]},
            r"in.json: images\[0\]: image entry needs 'id' and 'file_name'",
        ),
        ({"images": [3]}, "in.json: 'images' must be a list of objects"),
    ],
)
def test_import_errors_name_the_file_and_problem(tmp_path, kwargs, message):
    path = _coco_file(tmp_path, **kwargs)
    with pytest.raises(DatasetError, match=message):
        import_coco(path, tmp_path / "ds")


def test_import_rejects_non_coco_files(tmp_path):
    with pytest.raises(DatasetError, match=r"nope.json: file not found"):
        import_coco(tmp_path / "nope.json", tmp_path / "ds")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(DatasetError, match=r"bad.json: invalid JSON"):
        import_coco(tmp_path / "bad.json", tmp_path / "ds")
    (tmp_path / "other.json").write_text('{"images": []}')
    with pytest.raises(DatasetError, match=r"other.json: not COCO: needs"):
        import_coco(tmp_path / "other.json", tmp_path / "ds")


# --- what pycocotools reads back --------------------------------------------------------------


def _blob_dataset(root, n=3, h=24, w=32):
    """Masks of overlapping blobs with holes and diagonal touches, as rendered data has."""
    rng = np.random.default_rng(7)
    create_dataset(root)
    for i in range(n):
        masks = np.zeros((NUM_CLASSES, h, w), bool)
        for k in range(NUM_CLASSES):
            noise = cv2.GaussianBlur(rng.random((h, w)).astype(np.float32), (0, 0), 2.0)
            masks[k] = noise > np.quantile(noise, 0.7)
        masks[0, 10:14, 10:14] = False  # a hole
        masks[1, 0, 0] = masks[1, 1, 1] = True  # a diagonal touch at the corner
        write_sample(root, f"s{i}", image=_image(h, w, i), masks=masks)
    return root


@pytest.mark.filterwarnings("ignore:__array__ implementation:DeprecationWarning")
@pytest.mark.parametrize("rle", [False, True])
def test_pycocotools_reads_back_our_masks(tmp_path, rle):
    from pycocotools.coco import COCO

    root = _blob_dataset(tmp_path / "ds")
    export_coco(root, tmp_path / "out.json", rle=rle)
    coco = COCO(str(tmp_path / "out.json"))
    kinds = {type(a["segmentation"]) for a in coco.dataset["annotations"]}
    assert kinds == ({dict} if rle else {list})
    for img in coco.dataset["images"]:
        masks = read_sample(root, img["file_name"].split("/")[-1][:-4]).masks
        for k in range(NUM_CLASSES):
            back = np.zeros(masks.shape[1:], bool)
            for ann in coco.loadAnns(coco.getAnnIds(imgIds=img["id"], catIds=[k + 1])):
                back |= coco.annToMask(ann).astype(bool)
                assert ann["area"] == coco.annToMask(ann).sum()
            np.testing.assert_array_equal(back, masks[k])  # pixel-exact, both modes


def test_coco_polygons_trace_any_mask_exactly():
    from hypothesis import given, settings
    from hypothesis import strategies as st
    from hypothesis.extra.numpy import arrays

    from gtd.coco import mask_to_coco_polygons, polygons_to_mask

    @settings(max_examples=150, deadline=None)
    @given(arrays(np.bool_, st.tuples(st.integers(1, 12), st.integers(1, 12))))
    def exact(mask):
        polygons = mask_to_coco_polygons(mask)
        back = np.zeros_like(mask)
        for p in polygons:
            back |= polygons_to_mask([p], height=mask.shape[0], width=mask.shape[1])
        np.testing.assert_array_equal(back, mask)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # pycocotools' Cython on numpy 2
        exact()


def test_import_through_a_label_map(tmp_path):
    categories = [
        {"id": 0, "name": "_background_"},
        {"id": 3, "name": "mug"},
        {"id": 4, "name": "table"},
        {"id": 9, "name": "tripod"},
    ]
    annotations = [
        {"id": 1, "image_id": 7, "category_id": 3, "segmentation": [[1, 1, 8, 1, 8, 6]]},
        {"id": 2, "image_id": 7, "category_id": 4, "segmentation": [[0, 0, 11, 0, 11, 9]]},
        {"id": 3, "image_id": 7, "category_id": 9, "segmentation": [[0, 5, 4, 5, 4, 9]]},
    ]
    path = _coco_file(tmp_path, categories=categories, annotations=annotations)
    with pytest.raises(DatasetError, match=r"in\.json: category 0: label '_background_'.*--map"):
        import_coco(path, tmp_path / "ds")
    (tmp_path / "m.yaml").write_text("mug: [large_wrap, pinch]\ntable: []\n")
    partial = read_label_map(tmp_path / "m.yaml")  # no _background_ and no "*"
    with pytest.raises(DatasetError, match=r"'_background_' is not in the label map"):
        import_coco(path, tmp_path / "ds", label_map=partial)
    assert not (tmp_path / "ds").exists()
    (tmp_path / "m.yaml").write_text("_background_: []\nmug: [large_wrap, pinch]\ntable: []\n")
    m = read_label_map(tmp_path / "m.yaml")
    counts = import_coco(path, tmp_path / "ds", label_map=m)
    assert counts["annotations"] == 2 and counts["ignored"] == 1
    assert counts["labels"] == {"mug": 1, "table": 1, "tripod": 1}
    s = read_sample(tmp_path / "ds", "img")
    lw, pi, tr = (class_index(n) for n in ("large_wrap", "pinch", "tripod"))
    mug = polygons_to_mask([[1, 1, 8, 1, 8, 6]], height=10, width=12)
    np.testing.assert_array_equal(s.masks[lw], mug)
    np.testing.assert_array_equal(s.masks[pi], mug)
    assert s.masks[tr].any() and not s.masks[[1, 2, 4]].any()  # the table is ignored
    sources = {(x.label, x.extra.get("source_label")) for x in s.labels.shapes}
    assert sources == {("large_wrap", "mug"), ("pinch", "mug"), ("tripod", None)}
    (entry,) = read_info(tmp_path / "ds").extra["label_maps"]
    assert entry["sha256"] == m.sha256 and entry["source"] == "COCO import of in.json"


def test_file_names_whose_stems_the_split_files_cannot_hold_are_refused(tmp_path):
    path = _coco_file(tmp_path, images=[{"id": 7, "file_name": "img .jpg"}])
    with pytest.raises(
        DatasetError, match=r"images\[0\]: file_name 'img \.jpg'.*trailing whitespace"
    ):
        import_coco(path, tmp_path / "ds")
