"""The page's assisted polygons, brush, duplicate/relabel keys, depth view, review status, broken
label files and 1,000-polygon images, in a real headless Chromium (same setup as test_page.py)."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from annotate.store import Preannotation
from gtd.dataset import encode_depth
from gtd.io import write_png
from gtd.masks import rasterize_shape
from gtd.taxonomy import class_index
from tests.annotate.browser import (
    SETTLED,
    click,
    client,
    draw,
    mask_counts,
    open_page,
    saved,
    settle,
    state,
)
from tests.annotate.live_server import (
    RECT_A,
    SCENE_H,
    SCENE_W,
    FakePredictor,
    Live,
    grid_doc,
    iou,
    scene,
    serving,
)
from tests.tiny_data import make_image_dataset

pytestmark = pytest.mark.browser


@pytest.fixture
def context(browser: Any) -> Iterator[Any]:
    context = browser.new_context(viewport={"width": 1200, "height": 800})
    yield context
    context.close()


def new_page(context: Any, url: str) -> tuple[Any, list[str]]:
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    open_page(page, url)
    return page, errors


def drag(page: Any, a: tuple[float, float], b: tuple[float, float], *, steps: int = 6) -> None:
    page.mouse.move(*client(page, *a))
    page.mouse.down()
    page.mouse.move(*client(page, *b), steps=steps)
    page.mouse.up()


@pytest.fixture
def scene_server(tmp_path: Path) -> Iterator[Live]:
    root = make_image_dataset(tmp_path / "ds", ids=("scene", "scene2"))
    image, _, _ = scene()
    write_png(root / "images" / "scene.png", image)
    write_png(root / "images" / "scene2.png", image)
    with serving(root) as live:
        yield live


def test_assisted_polygon_box_then_refine(context: Any, scene_server: Live) -> None:
    page, errors = new_page(context, scene_server.url)
    page.evaluate("gtdAnnotate.setView(4, 20, 20)")  # the 160x120 scene fits the canvas
    _, disc, square = scene()
    page.keyboard.press("4")  # pinch
    page.keyboard.press("Control+b")
    assert state(page, "mode") == "assist"
    drag(page, (25, 25), (95, 95))
    page.wait_for_function(
        "() => gtdAnnotate.state.shapes.length === 1 && !gtdAnnotate.state.assistPending"
    )
    shape = state(page, "shapes")[0]
    assert shape["label"] == "pinch" and 3 <= len(shape["points"]) <= 40
    assert iou(shape["points"], disc) > 0.9
    assert state(page, "selected") == 0
    settle(page)
    assert iou(saved(scene_server.root, "scene")["shapes"][0]["points"], disc) > 0.9

    # A box over both objects, then a click on the square and a Shift+click on the disc.
    drag(page, (20, 20), (145, 100))
    page.wait_for_function(
        "() => gtdAnnotate.state.shapes.length === 2 && !gtdAnnotate.state.assistPending"
    )
    click(page, 120, 55)
    page.keyboard.down("Shift")
    click(page, 60, 60)
    page.keyboard.up("Shift")
    page.wait_for_function(
        "() => !gtdAnnotate.state.assistPending && gtdAnnotate.state.assist.negative.length === 1"
    )
    assert state(page, "assist.positive") == [[120, 55]]
    points = state(page, "shapes")[1]["points"]
    assert iou(points, square) > 0.85 and iou(points, disc) < 0.05
    page.keyboard.press("Enter")  # keep it: edit mode, ready to edit
    assert state(page, "mode") == "edit" and state(page, "assist") is None
    settle(page)
    assert len(saved(scene_server.root, "scene")["shapes"]) == 2
    # One Ctrl+Z per applied result (the two quick clicks gave one): the refinement, then the
    # second polygon itself.
    page.keyboard.press("Control+z")
    assert len(state(page, "shapes")) == 2 and iou(state(page, "shapes")[1]["points"], disc) > 0.85
    page.keyboard.press("Control+z")
    assert len(state(page, "shapes")) == 1
    page.keyboard.press("?")
    help_text = page.inner_text("#help")
    assert (
        "Ctrl+B" in help_text.replace("\n", "").replace(" ", "") and "assisted polygon" in help_text
    )
    assert errors == []


def test_assist_by_grasp_type_uses_the_model(context: Any, tmp_path: Path) -> None:
    def tripod_here(image: np.ndarray) -> np.ndarray:
        probs = np.zeros((6, *image.shape[:2]), np.float32)
        probs[class_index("tripod"), 30:80, 20:100] = 0.9
        return probs

    root = make_image_dataset(tmp_path / "ds", ids=("scene",))
    write_png(root / "images" / "scene.png", scene()[0])
    pre = Preannotation(predictor=FakePredictor(tripod_here), threshold=0.5)
    with serving(root, preannotation=pre) as live:
        page, errors = new_page(context, live.url)
        page.evaluate("gtdAnnotate.setView(4, 20, 20)")
        assert page.locator("#assist-model-label").is_visible()
        page.check("#assist-model")
        page.keyboard.press("6")  # tripod
        page.keyboard.press("Control+b")
        drag(page, (40, 10), (140, 110))
        page.wait_for_function(
            "() => gtdAnnotate.state.shapes.length === 1 && !gtdAnnotate.state.assistPending"
        )
        shape = state(page, "shapes")[0]
        truth = np.zeros((SCENE_H, SCENE_W), bool)
        truth[30:80, 40:100] = True  # the tripod map cut to the box
        assert shape["label"] == "tripod" and iou(shape["points"], truth) == 1.0
        assert errors == []


def test_brush_adds_and_erases_on_the_selected_polygon(context: Any, tmp_path: Path) -> None:
    with serving(make_image_dataset(tmp_path / "ds")) as live:
        page, errors = new_page(context, live.url)
        page.keyboard.press("3")
        draw(page, RECT_A)
        page.keyboard.press("e")
        click(page, 20, 20)
        page.keyboard.press("b")
        assert state(page, "mode") == "brush"
        page.keyboard.press("[")  # 6 -> 5 (rounded to halves)
        assert state(page, "brushRadius") == 5
        page.keyboard.down("Shift")
        drag(page, (25, 2), (25, 38), steps=12)
        page.keyboard.up("Shift")
        page.wait_for_function("() => gtdAnnotate.state.shapes.length === 2")
        settle(page)
        shapes = saved(live.root)["shapes"]
        assert [s["label"] for s in shapes] == ["power", "power"]
        counts, _ = mask_counts(live.root)
        assert (
            counts[class_index("power")] < 31 * 21 - 9 * 21 + 5
        )  # a band about 10 px wide is gone
        # Paint outwards from the left piece.
        page.keyboard.press("e")
        click(page, 14, 20)
        page.keyboard.press("b")
        drag(page, (10, 20), (2, 45), steps=10)
        settle(page)
        after = saved(live.root)["shapes"]
        assert len(after) == 2
        grown = [rasterize_shape(np.asarray(s["points"]), height=60, width=80) for s in after]
        assert any(m[45, 2] and m[20, 12] and not m[20, 35] for m in grown)
        assert all(s["shape_type"] == "polygon" for s in after)
        assert errors == []


def test_duplicate_as_another_type_and_relabel(context: Any, tmp_path: Path) -> None:
    with serving(make_image_dataset(tmp_path / "ds")) as live:
        page, errors = new_page(context, live.url)
        page.keyboard.press("1")
        draw(page, RECT_A)
        page.keyboard.press("e")
        click(page, 20, 20)
        page.keyboard.press("Control+d")  # large_wrap -> small_wrap copy, selected
        assert [s["label"] for s in state(page, "shapes")] == ["large_wrap", "small_wrap"]
        assert state(page, "selected") == 1
        page.keyboard.press("Shift+Digit4")  # and the same region as pinch
        page.keyboard.press("6")  # relabel the selected copy: pinch -> tripod
        settle(page)
        shapes = saved(live.root)["shapes"]
        assert [s["label"] for s in shapes] == ["large_wrap", "small_wrap", "tripod"]
        assert all(s["points"] == RECT_A for s in shapes)
        counts, masks = mask_counts(live.root)
        for name in ("large_wrap", "small_wrap", "tripod"):
            assert counts[class_index(name)] == 31 * 21
        assert (masks[0] == masks[class_index("tripod")]).all()
        page.keyboard.press("Control+z")  # the relabel is one step
        assert state(page, "shapes")[2]["label"] == "pinch"
        assert errors == []


def test_depth_view_toggles(context: Any, tmp_path: Path) -> None:
    root = make_image_dataset(tmp_path / "ds")
    depth = np.full((60, 80), 0.6, np.float32)
    depth[:, 40:] = 1.8
    write_png(root / "depth" / "img_a.png", encode_depth(depth, depth_scale=0.001))
    with serving(root) as live:
        page, errors = new_page(context, live.url)

        def pixel(x: int, y: int) -> list[int]:
            cx, cy = page.evaluate(
                f"(() => {{ const q = gtdAnnotate.imageToClient({x}, {y}); const r = "
                "document.getElementById('canvas').getBoundingClientRect(); return [q.x - r.left, q.y - r.top]; })()"
            )
            return page.evaluate(
                f"(() => {{ gtdAnnotate.render(); const c = document.getElementById('canvas'); const d = "
                f"window.devicePixelRatio || 1; return Array.from(c.getContext('2d').getImageData({cx} * d, {cy} * d, 1, 1).data); }})()"
            )

        rgb = pixel(10, 30)
        assert page.inner_text("#view-mode") == "RGB"
        page.keyboard.press("v")
        page.wait_for_function("() => gtdAnnotate.state.viewMode === 'depth'")
        near, far = pixel(10, 30), pixel(70, 30)
        assert near[0] > near[2] and far[2] > far[0] and near != rgb
        page.keyboard.press("v")
        page.wait_for_function("() => gtdAnnotate.state.viewMode === 'blend'")
        blend = pixel(10, 30)
        assert all(
            min(a, b) - 2 <= c <= max(a, b) + 2
            for a, b, c in zip(rgb[:3], near[:3], blend[:3], strict=True)
        )
        page.keyboard.press("v")
        page.wait_for_function("() => gtdAnnotate.state.viewMode === 'rgb'")
        page.keyboard.press("d")  # img_b has no depth: the view falls back to RGB
        page.wait_for_function("() => gtdAnnotate.state.currentId === 'img_b'")
        assert page.locator("#view-mode").is_disabled()
        page.keyboard.press("v")
        assert "no depth" in page.inner_text("#status")
        assert errors == []


def test_review_status_filter_and_progress(context: Any, tmp_path: Path) -> None:
    with serving(make_image_dataset(tmp_path / "ds")) as live:
        page, errors = new_page(context, live.url)
        draw(page, RECT_A)
        settle(page)
        assert page.input_value("#review") == "labelled"
        page.select_option("#review", "accepted")
        settle(page)
        assert saved(live.root)["flags"] == {"review": "accepted"}
        assert page.inner_text("#progress-text") == "1 / 3 labelled, 1 accepted"
        page.keyboard.press("d")
        page.wait_for_function("() => gtdAnnotate.state.currentId === 'img_b'")
        assert page.input_value("#review") == "todo"
        page.select_option(
            "#review", "needs_review"
        )  # looked at, nothing drawn, needs a second look
        settle(page)
        assert saved(live.root, "img_b") == {
            **saved(live.root, "img_b"),
            "shapes": [],
            "flags": {"review": "needs_review"},
        }
        page.select_option("#filter-status", "accepted")
        assert page.locator("#image-list li").evaluate_all("els => els.map(e => e.dataset.id)") == [
            "img_a"
        ]
        assert "accepted (1)" in page.inner_text("#filter-status")
        page.select_option("#filter-status", "todo")
        assert page.locator("#image-list li").evaluate_all("els => els.map(e => e.dataset.id)") == [
            "img_c"
        ]
        page.reload()
        page.evaluate("gtdAnnotate.ready")
        statuses = page.locator("#image-list li").evaluate_all(
            "els => els.map(e => e.dataset.status)"
        )
        assert statuses == ["accepted", "needs_review", "todo"]
        assert errors == []


def test_broken_label_file_is_kept_until_replacing_is_asked(context: Any, tmp_path: Path) -> None:
    root = make_image_dataset(tmp_path / "ds")
    (root / "labels" / "img_a.json").write_text('{"shapes": [oops')
    with serving(root) as live:
        page, errors = new_page(context, live.url)
        assert (
            page.locator('#image-list li[data-id="img_a"]').get_attribute("class")
            == "labelled problem"
        )
        page.evaluate("gtdAnnotate.openImage('img_a')")
        assert "invalid JSON" in page.inner_text("#status")
        assert state(page, "readOnly") is True
        draw(page, RECT_A)  # refused: nothing to save
        assert (root / "labels" / "img_a.json").read_text() == '{"shapes": [oops'
        page.once("dialog", lambda d: d.accept())
        page.click("#replace-file")
        assert state(page, "readOnly") is False
        draw(page, RECT_A)
        settle(page)
        assert [s["label"] for s in saved(root)["shapes"]] == ["large_wrap"]
        assert not page.locator("#replace-file").is_visible()
        assert errors == []


def test_a_thousand_polygons_render_and_edit(context: Any, tmp_path: Path) -> None:
    """Time to render 1,000 polygons and the frame time while dragging a vertex among them are
    measured and printed (no timing is asserted; bench/bench_annotate.py compares them); what is
    asserted is that the drag repaints from the cached layer and the edit is saved."""
    height, width = 480, 640
    root = make_image_dataset(tmp_path / "ds", ids=("big",))
    write_png(root / "images" / "big.png", np.full((height, width, 3), 128, np.uint8))
    big = grid_doc(1000, width=width, height=height)
    (root / "labels" / "big.json").write_text(json.dumps(big))
    with serving(root, max_body=8 << 20) as live:
        page, errors = new_page(context, live.url)
        assert page.locator("#shape-list li").count() == 1000
        first_render = page.evaluate(
            """async () => {
                const t0 = performance.now();
                await gtdAnnotate.openImage('big');
                await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
                return { ms: performance.now() - t0, frame: gtdAnnotate.state.renderStats.lastMs };
            }"""
        )
        page.evaluate("gtdAnnotate.setView(1.5, 20, 20)")
        page.keyboard.press("e")
        target = big["shapes"][500]["points"][0]
        click(page, *target)  # selects the polygon whose vertex this is (or one on top of it)
        selected = state(page, "selected")
        assert selected >= 0
        vertex = state(page, f"shapes[{selected}].points[0]")
        page.evaluate(
            "Object.assign(gtdAnnotate.state.renderStats, {frames: 0, full: 0, maxMs: 0, totalMs: 0})"
        )
        page.mouse.move(*client(page, *vertex))
        page.mouse.down()
        for k in range(1, 31):
            page.mouse.move(*client(page, vertex[0] + k * 0.5, vertex[1] + k * 0.3))
            page.wait_for_function(f"() => gtdAnnotate.state.renderStats.frames >= {k}")
        page.mouse.up()
        stats = state(page, "renderStats")
        print(
            f"\n1000 polygons: open+first render {first_render['ms']:.1f} ms (frame {first_render['frame']:.1f} ms); "
            f"drag: {stats['frames']} frames, mean {stats['totalMs'] / stats['frames']:.2f} ms, max {stats['maxMs']:.2f} ms, "
            f"{stats['full']} full repaints"
        )
        assert stats["frames"] >= 30
        assert stats["full"] <= 2  # the 999 others came from the cached layer
        page.wait_for_function(SETTLED)
        moved = saved(root, "big")["shapes"][selected]["points"][0]
        assert moved == pytest.approx([vertex[0] + 15, vertex[1] + 9], abs=0.6)
        assert len(saved(root, "big")["shapes"]) == 1000
        assert errors == []


def test_scribble_and_new_images_on_the_page(context: Any, scene_server: Live) -> None:
    page, errors = new_page(context, scene_server.url)
    page.evaluate("gtdAnnotate.setView(4, 20, 20)")
    page.keyboard.press("Control+b")
    drag(page, (20, 20), (145, 100))  # around the disc and the square
    page.wait_for_function(
        "() => gtdAnnotate.state.shapes.length === 1 && !gtdAnnotate.state.assistPending"
    )
    # Alt+drag scribbles on the square: the request carries it, the polygon follows it.
    requests: list[Any] = []
    page.on("request", lambda r: requests.append(r) if "/api/assist/" in r.url else None)
    page.keyboard.down("Alt")
    drag(page, (112, 50), (128, 60))
    page.keyboard.up("Alt")
    page.wait_for_function("() => !gtdAnnotate.state.assistPending")
    settle(page)
    assert json.loads(requests[-1].post_data)["scribble"][0]["erase"] is False
    _, _, square = scene()
    assert iou(state(page, "shapes")[0]["points"], square) > 0.8
    # A photo added to images/ while the page is open appears when the tab gets the focus.
    write_png(scene_server.root / "images" / "late.png", scene()[0])
    page.evaluate("window.dispatchEvent(new Event('focus'))")
    page.wait_for_function("() => gtdAnnotate.state.images.some((x) => x.id === 'late')")
    assert page.locator("#image-list li[data-id='late']").count() == 1
    assert errors == []
