"""Property-based fuzzing of the readers of outside input: labelme JSON, COCO JSON, dataset.yaml,
`.npy`/`.npz` predictions and checkpoint metadata. Any input gives a result or a named error (`GtdError`), never another exception,
and stays within a memory bound (the pixel limit is lowered for these tests, and the peak of
traced allocations of every example is checked)."""

from __future__ import annotations

import base64
import io
import json
import resource
import shutil
import struct
import tempfile
import tracemalloc
import zlib
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gtd import io as gtd_io
from gtd.coco import import_coco
from gtd.dataset import DatasetInfo, parse_info, read_info
from gtd.errors import GtdError
from gtd.io import encode_png, write_png
from gtd.labelme import LabelmeDoc, doc_ignore, doc_masks, parse_labelme, read_labelme
from gtd.taxonomy import GRASP_TYPES

LIMIT = 1 << 14  # pixels: 128x128
PEAK_MB = 48  # per example, traced by tracemalloc (numpy and Python allocations)
SETTINGS = settings(
    max_examples=150,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)


@pytest.fixture(autouse=True, scope="module")
def low_limit():
    gtd_io.set_max_pixels(LIMIT)
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    yield
    gtd_io.set_max_pixels(None)
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss_before) / 1024
    assert grown_mb < 1024, f"the fuzzed readers grew the process by {grown_mb:.0f} MB"


def bounded(fn):
    """Run fn(); return its result or the GtdError it raised; fail on a memory peak above PEAK_MB."""
    tracemalloc.start()
    try:
        try:
            result = fn()
        except GtdError as e:  # the one acceptable failure: a named error
            assert str(e).strip()
            result = e
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak / 2**20 < PEAK_MB, f"peak {peak / 2**20:.1f} MB"
    return result


def png_header(width: int, height: int) -> bytes:
    """A PNG claiming width x height with a single row of data (a size bomb's header)."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", ihdr)
        + chunk(b"IDAT", zlib.compress(b"\x00" * (min(width, 4096) + 1)))
        + chunk(b"IEND", b"")
    )


# --- strategies ---------------------------------------------------------------------------


def mostly(valid, *others):
    """`valid` four times in five, else one of `others`, so that the deeper checks are reached
    as often as the first ones (`st.one_of` merges repeated branches, so it cannot weight)."""
    other = st.one_of(*others)
    return st.sampled_from([True, True, True, True, False]).flatmap(
        lambda good: valid if good else other
    )


json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(min_value=-(2**70), max_value=2**70)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=12),
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=20,
)
sizes = mostly(
    st.integers(1, 70),
    st.integers(-3, 0),
    st.sampled_from([129, 15000, 10**5, 2**31, 2**64]),
    json_values,
)
coordinates = st.one_of(
    st.floats(-50, 150),
    st.integers(-(10**7), 10**7),
    st.sampled_from([float("nan"), float("inf"), 1e308, 2**21]),
)
points = mostly(
    st.lists(st.lists(st.floats(-5, 80), min_size=2, max_size=2), min_size=1, max_size=8),
    st.lists(st.lists(coordinates, min_size=2, max_size=2), max_size=8),
    st.lists(st.lists(coordinates, max_size=3), max_size=4),
    json_values,
)
small_png = st.builds(
    lambda h, w, v: base64.b64encode(encode_png(np.full((h, w), v, np.uint8))).decode(),
    st.integers(1, 12),
    st.integers(1, 12),
    st.sampled_from([0, 255]),
)
bomb_png = st.builds(
    lambda w, h: base64.b64encode(png_header(w, h)).decode(),
    st.integers(0, 40000),
    st.integers(0, 40000),
)
base64_text = mostly(small_png, bomb_png, st.text(max_size=24), json_values)
shape_types = mostly(
    st.sampled_from(
        ["polygon", "rectangle", "circle", "line", "point", "linestrip", "points", "mask"]
    ),
    json_values,
)
shapes = st.fixed_dictionaries(
    {"label": mostly(st.sampled_from(GRASP_TYPES), json_values), "points": points},
    optional={
        "shape_type": shape_types,
        "mask": base64_text,
        "group_id": mostly(st.none() | st.integers(0, 5), json_values),
        "flags": mostly(st.sampled_from([{}, {"iscrowd": True}]), json_values),
        "description": mostly(st.text(max_size=8), json_values),
    },
)
labelme_docs = st.fixed_dictionaries(
    {
        "shapes": mostly(st.lists(shapes, max_size=3), json_values),
        "imageHeight": sizes,
        "imageWidth": sizes,
    },
    optional={
        "imagePath": mostly(st.sampled_from(["", "a.png", "..\\\\x\\\\y.jpg"]), json_values),
        "imageData": mostly(st.none(), base64_text),
        "version": mostly(st.just("5.5.0"), json_values),
        "flags": mostly(st.just({}), json_values),
    },
)


# --- labelme ------------------------------------------------------------------------------


def _use(doc: LabelmeDoc) -> None:
    """What the toolkit does with a parsed document: rasterise its shapes and crowd pixels."""
    masks, ignore = doc_masks(doc), doc_ignore(doc)
    assert masks.shape == (len(GRASP_TYPES), doc.image_height, doc.image_width)
    assert ignore.shape == masks.shape[1:]


@SETTINGS
@given(labelme_docs)
def test_labelme_reader_gives_a_document_or_a_named_error(obj):
    def run():
        doc = parse_labelme(obj, source="fuzz.json")
        _use(doc)
        return doc

    result = bounded(run)
    assert isinstance(result, LabelmeDoc | GtdError)
    if isinstance(result, GtdError):
        assert str(result).startswith("fuzz.json: ")


@pytest.mark.slow
@SETTINGS
@given(st.one_of(st.binary(max_size=300), labelme_docs.map(lambda d: json.dumps(d).encode())))
def test_labelme_files_give_a_document_or_a_named_error(tmp_path, data):
    path = tmp_path / "f.json"
    path.write_bytes(data)

    def run():
        doc = read_labelme(path)
        _use(doc)
        return doc

    result = bounded(run)
    if isinstance(result, GtdError):
        assert str(path) in str(result)


# --- COCO ---------------------------------------------------------------------------------

file_names = mostly(
    st.sampled_from(["img.png", "a/dup.png", "b/dup.png"]),
    st.sampled_from(["missing.png", "", ".hidden.png", "bomb.png", "empty.png", "../img.png"]),
    json_values,
)
rle_counts = st.one_of(
    st.lists(st.integers(0, 40), max_size=8).map(lambda c: [*c, max(0, 120 - sum(c))]),
    st.lists(st.integers(-3, 200), max_size=8),
    st.text(alphabet=[chr(c) for c in range(40, 130)], max_size=16),
    json_values,
)
rles = st.fixed_dictionaries(
    {
        "size": mostly(
            st.just([10, 12]), st.lists(st.integers(-1, 10**6), min_size=2, max_size=2), json_values
        ),
        "counts": rle_counts,
    }
)
segmentations = st.one_of(
    st.lists(st.lists(st.floats(-3, 20), min_size=6, max_size=12), min_size=1, max_size=3),
    st.lists(st.lists(coordinates, max_size=12), max_size=3),
    rles,
    rles,
    json_values,
)
small_ids = mostly(st.integers(0, 3), json_values)
coco_docs = st.fixed_dictionaries(
    {
        "images": mostly(
            st.lists(
                st.fixed_dictionaries(
                    {"id": small_ids, "file_name": file_names},
                    optional={
                        "width": mostly(st.just(12), sizes),
                        "height": mostly(st.just(10), sizes),
                    },
                ),
                max_size=3,
            ),
            json_values,
        ),
        "annotations": mostly(
            st.lists(
                st.fixed_dictionaries(
                    {
                        "image_id": small_ids,
                        "category_id": small_ids,
                        "segmentation": segmentations,
                    },
                    optional={
                        "id": mostly(st.integers(0, 9), json_values),
                        "iscrowd": mostly(st.sampled_from([0, 1]), st.just(2), json_values),
                    },
                ),
                max_size=4,
            ),
            json_values,
        ),
        "categories": mostly(
            st.lists(
                st.fixed_dictionaries(
                    {"id": small_ids, "name": mostly(st.sampled_from(GRASP_TYPES), json_values)}
                ),
                max_size=3,
            ),
            json_values,
        ),
    }
)


@pytest.fixture(scope="module")
def coco_images(tmp_path_factory):
    base = tmp_path_factory.mktemp("coco_images")
    image = np.random.default_rng(0).integers(0, 256, (10, 12, 3), dtype=np.uint8)
    for name in ("img.png", "a/dup.png", "b/dup.png"):
        write_png(base / name, image)
    (base / "bomb.png").write_bytes(png_header(30000, 30000))
    (base / "empty.png").write_bytes(b"")
    return base


def _import(base: Path, data: bytes):
    work = Path(tempfile.mkdtemp(dir=base.parent))
    try:
        (work / "in.json").write_bytes(data)
        root = work / "ds"
        result = bounded(lambda: import_coco(work / "in.json", root, images_dir=base))
        if isinstance(result, GtdError):
            assert not root.exists(), "a failed import must leave nothing behind"
        else:
            assert isinstance(result, dict)
            read_info(root)
        assert [p.name for p in work.iterdir() if ".import-" in p.name] == []
        return result
    finally:
        shutil.rmtree(work, ignore_errors=True)


@pytest.mark.slow
@SETTINGS
@given(coco_docs)
def test_coco_reader_gives_a_dataset_or_a_named_error(coco_images, doc):
    _import(coco_images, json.dumps(doc).encode())


@SETTINGS
@given(st.binary(max_size=300))
def test_coco_files_of_any_bytes_give_a_named_error(coco_images, data):
    result = _import(coco_images, data)
    assert isinstance(result, GtdError | dict)


# --- dataset.yaml -------------------------------------------------------------------------

info_values = st.one_of(
    json_values,
    st.just(list(GRASP_TYPES)),
    st.just("gtd-v1"),
    st.just("bitpacked-uint8-v1"),
    st.lists(st.integers(-2, 700), min_size=2, max_size=2),
    st.floats(allow_nan=True, allow_infinity=True),
)
info_docs = st.dictionaries(
    st.sampled_from(
        [
            "name",
            "version",
            "classes",
            "mask_encoding",
            "image_size",
            "depth_scale",
            "objects",
            "source",
            "licence",
            "intrinsics",
            "other",
        ]
    ),
    info_values,
)


@SETTINGS
@given(
    st.one_of(
        info_docs.map(lambda d: yaml.safe_dump(d)),
        st.text(max_size=200),
        st.just("a: &x [1, 2]\nb: *x\n"),
        st.just("!!python/object:os.system {}\n"),
    )
)
def test_dataset_yaml_reader_gives_info_or_a_named_error(text):
    result = bounded(lambda: parse_info(text, source="dataset.yaml"))
    assert isinstance(result, DatasetInfo | GtdError)
    if isinstance(result, DatasetInfo):
        assert result.classes == list(GRASP_TYPES)
        assert isinstance(result.depth_scale, float) and np.isfinite(result.depth_scale)
        assert result.image_size is None or all(type(v) is int and v > 0 for v in result.image_size)
    else:
        assert str(result).startswith("dataset.yaml: ")


@SETTINGS
@given(st.binary(max_size=200))
def test_dataset_yaml_files_of_any_bytes(tmp_path, data):
    (tmp_path / "dataset.yaml").write_bytes(data)
    result = bounded(lambda: read_info(tmp_path))
    assert isinstance(result, DatasetInfo | GtdError)


# --- .npy / .npz predictions ------------------------------------------------------------------

PRED_SHAPE = (6, 12, 16)
npy_dtypes = st.sampled_from(["<f4", "<f8", ">f4", "<f2", "<i8", "|u1", "|b1", "<c8", "|O"])
claimed_shapes = st.one_of(
    st.just(PRED_SHAPE),
    st.lists(mostly(st.integers(0, 20), st.sampled_from([10**5, 2**31, 2**40])), max_size=4).map(
        tuple
    ),
)


@st.composite
def npy_files(draw):
    """Bytes a predictions folder may hold under ID.npy: real arrays, headers claiming any shape
    over any payload, .npz archives, and junk."""
    kind = draw(st.sampled_from(["array", "header", "npz", "bytes"]))
    if kind == "bytes":
        return draw(st.binary(max_size=300))
    buf = io.BytesIO()
    if kind == "array":
        shape = draw(st.sampled_from([PRED_SHAPE, (6, 8, 8), (12, 16), (6, 12, 16, 1), ()]))
        values = draw(st.sampled_from([0.25, 0.0, 1.0, float("nan"), 3.0, -1.0]))
        dtype = draw(st.sampled_from(["<f4", "<f8", "<i4", "|b1"]))
        with np.errstate(invalid="ignore"):  # NaN cast to an integer dtype: any value will do
            array = np.full(shape, values).astype(dtype)
        np.save(buf, array, allow_pickle=False)
        data = buf.getvalue()
        cut = draw(st.one_of(st.none(), st.integers(0, len(data))))
        return data if cut is None else data[:cut]
    if kind == "npz":
        np.savez(buf, probs=np.zeros(PRED_SHAPE, np.float32))
        return buf.getvalue()
    header = {
        "descr": draw(npy_dtypes),
        "fortran_order": draw(st.booleans()),
        "shape": draw(claimed_shapes),
    }
    np.lib.format.write_array_header_1_0(buf, header)
    return buf.getvalue() + draw(st.binary(max_size=200))


@SETTINGS
@given(npy_files())
def test_npy_predictions_give_probabilities_or_a_named_error(tmp_path, data):
    """A header claiming (6, 100000, 100000) float64 in 200 bytes must not allocate 447 GiB."""
    from eval.inference import read_prediction
    from gtd.io import read_npy

    path = tmp_path / "te0.npy"
    path.write_bytes(data)
    result = bounded(lambda: read_prediction(path, shape=PRED_SHAPE[1:]))
    if not isinstance(result, GtdError):
        assert result.shape == PRED_SHAPE and result.dtype == np.float32
        assert np.isfinite(result).all() and result.min() >= 0 and result.max() <= 1
    result = bounded(lambda: read_npy(path))
    if not isinstance(result, GtdError):
        assert result.nbytes <= 64 * LIMIT * 16


# --- checkpoint metadata --------------------------------------------------------------------

CHILD_DATA_MB = 1536  # address space a checkpoint load may add (the tiny model needs ~50 MB)


def _in_child_with_memory_limit(fn):
    """Run fn() in a forked child whose data segment may grow by CHILD_DATA_MB at most
    (`RLIMIT_DATA`: an allocation sized by a file's header fails there instead of swapping);
    returns ("ok", repr), ("named", message) or ("other", repr) of what fn gave."""
    import multiprocessing
    import os

    def child(conn):
        with open(f"/proc/{os.getpid()}/status") as f:
            data_kb = next(int(line.split()[1]) for line in f if line.startswith("VmData:"))
        limit = (data_kb << 10) + (CHILD_DATA_MB << 20)
        resource.setrlimit(resource.RLIMIT_DATA, (limit, limit))
        try:
            conn.send(("ok", repr(fn())[:200]))
        except GtdError as e:
            conn.send(("named", str(e)))
        except BaseException as e:
            conn.send(("other", f"{type(e).__name__}: {e}"[:500]))
        finally:
            conn.close()

    ctx = multiprocessing.get_context("fork")
    parent, child_end = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=child, args=(child_end,))
    proc.start()
    child_end.close()
    got = parent.recv() if parent.poll(120) else ("other", "no answer in 120 s")
    proc.join(30)
    return got


@pytest.fixture(scope="module")
def tiny_checkpoint_dict(tmp_path_factory):
    import torch

    from models import read_checkpoint
    from tests.tiny_data import make_checkpoint

    path = tmp_path_factory.mktemp("ckpt") / "tiny.pt"
    make_checkpoint(path, input_size=(24, 32))
    ckpt = read_checkpoint(path)
    assert isinstance(ckpt["state_dict"], dict) and torch.is_tensor(
        next(iter(ckpt["state_dict"].values()))
    )
    return ckpt


metadata = st.fixed_dictionaries(
    {},
    optional={
        "input_size": mostly(
            st.lists(sizes, min_size=2, max_size=2),
            json_values,
            st.just([65536, 65536]),
            st.just([2**40, 1]),
        ),
        "config": st.one_of(
            json_values,
            st.fixed_dictionaries(
                {"data": st.fixed_dictionaries({"size": st.lists(sizes, max_size=3)})}
            ),
        ),
        "normalization": st.one_of(
            json_values,
            st.fixed_dictionaries(
                {
                    "mean": st.lists(coordinates, max_size=5),
                    "std": st.lists(coordinates, max_size=5),
                }
            ),
        ),
        "thresholds": st.one_of(json_values, st.lists(coordinates, max_size=7)),
        "class_names": st.one_of(json_values, st.just(list(GRASP_TYPES)[::-1])),
        "model_kwargs": st.one_of(
            json_values,
            st.fixed_dictionaries(
                {},
                optional={
                    "in_channels": sizes,
                    "num_classes": sizes,
                    "output_stride": sizes,
                    "weights": st.text(max_size=10),
                },
            ),
        ),
        "in_channels": sizes,
        "num_classes": sizes,
        "model_name": st.one_of(st.just("deeplab_resnet101"), st.text(max_size=10), json_values),
        "format_version": st.one_of(st.integers(-2, 5), json_values),
    },
)


@pytest.mark.slow  # a forked child per example: about a minute
@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(metadata)
def test_checkpoint_metadata_gives_a_predictor_or_a_named_error(
    tiny_checkpoint_dict, tmp_path, changes
):
    """Any checkpoint metadata loads into a `Predictor` that runs, or is a named error, within
    a memory bound: a declared input size of 65536x65536 must be refused, not allocated."""
    import torch

    from models import load_predictor

    path = tmp_path / "fuzzed.pt"
    torch.save({**tiny_checkpoint_dict, **changes}, path)

    def load_and_run():
        gtd_io.set_max_pixels(LIMIT)
        predictor = load_predictor(path)
        probs = predictor.probs(np.zeros((24, 32, 3), np.uint8))
        assert probs.shape == (6, 24, 32)
        return predictor

    outcome, detail = _in_child_with_memory_limit(load_and_run)
    assert outcome in ("ok", "named"), detail
    if outcome == "named":
        assert "fuzzed.pt" in detail or detail.strip(), detail
