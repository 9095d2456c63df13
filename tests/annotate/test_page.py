"""The annotation page in a real headless Chromium (Debian's `chromium`, driven by Playwright).

One browser per module; each test gets a fresh dataset, server and page. The view is set to 8
screen pixels per image pixel so that mouse clicks land on exact image coordinates.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from annotate.store import Preannotation
from gtd.taxonomy import class_index
from tests.annotate.browser import (
    SCALE,
    click,
    client,
    draw,
    mask_counts,
    open_page,
    saved,
    set_view,
    settle,
    state,
)
from tests.annotate.live_server import (
    RECT_A,
    RECT_B,
    FakePredictor,
    Live,
    serving,
    square_predictor,
)
from tests.tiny_data import make_image_dataset

pytestmark = pytest.mark.browser


@pytest.fixture
def preannotation() -> Preannotation | None:
    return None  # tests that need one parametrize this name


@pytest.fixture
def server(tmp_path: Path, preannotation: Preannotation | None) -> Iterator[Live]:
    with serving(make_image_dataset(tmp_path / "ds"), preannotation=preannotation) as live:
        yield live


@pytest.fixture
def page(browser: Any, server: Live) -> Iterator[Any]:
    context = browser.new_context(viewport={"width": 1200, "height": 800})
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    open_page(page, server.url)
    yield page
    context.close()
    assert errors == [], errors  # no uncaught JavaScript errors


def test_draw_overlapping_polygons_save_reload(page: Any, server: Live) -> None:
    page.keyboard.press("1")
    draw(page, RECT_A, close="enter")
    page.keyboard.press("4")
    draw(page, RECT_B, close="first")
    page.keyboard.press("Control+s")
    settle(page)
    assert "saved 2 polygons" in page.inner_text("#status")

    doc = saved(server.root)
    assert [s["label"] for s in doc["shapes"]] == ["large_wrap", "pinch"]
    assert [s["points"] for s in doc["shapes"]] == [RECT_A, RECT_B]
    assert doc["imagePath"] == "../images/img_a.png"
    counts, masks = mask_counts(server.root)
    assert counts[class_index("large_wrap")] == 31 * 21
    assert counts[class_index("pinch")] == 31 * 31
    assert (masks[class_index("large_wrap")] & masks[class_index("pinch")]).sum() == 11 * 11
    assert counts.sum() == 651 + 961

    page.reload()
    page.evaluate("gtdAnnotate.ready")
    assert state(page, "currentId") == "img_a"
    assert [s["label"] for s in state(page, "shapes")] == ["large_wrap", "pinch"]
    assert page.locator("#shape-list li").evaluate_all("els => els.map(e => e.dataset.label)") == [
        "large_wrap",
        "pinch",
    ]
    assert page.inner_text("#progress-text") == "1 / 3 labelled, 0 accepted"
    assert page.locator("#image-list li.labelled").count() == 1


def test_undo_redo_and_keyboard_navigation(page: Any, server: Live) -> None:
    page.keyboard.press("3")
    draw(page, [[5, 5], [25, 5], [25, 25], [5, 25]], close="dblclick")
    settle(page)
    assert [s["label"] for s in saved(server.root)["shapes"]] == ["power"]
    assert len(saved(server.root)["shapes"][0]["points"]) == 4
    assert mask_counts(server.root)[0][class_index("power")] == 21 * 21

    page.keyboard.press("Control+z")
    assert state(page, "shapes") == []
    settle(page)  # the undo is saved too
    assert saved(server.root)["shapes"] == [] and mask_counts(server.root)[0].sum() == 0
    page.keyboard.press("Control+Shift+z")
    settle(page)
    assert [s["label"] for s in saved(server.root)["shapes"]] == ["power"]

    # While drawing, Ctrl+Z takes back the last point and Esc drops the polygon.
    click(page, 50, 40)
    click(page, 60, 40)
    page.keyboard.press("Control+z")
    assert state(page, "drawing") == [[50, 40]]
    page.keyboard.press("Escape")
    assert state(page, "drawing") is None and len(state(page, "shapes")) == 1

    page.keyboard.press("d")
    page.wait_for_function("() => gtdAnnotate.state.currentId === 'img_b'")
    assert page.inner_text("#image-list li.current") == "img_b"
    assert state(page, "shapes") == []
    page.keyboard.press("d")
    page.wait_for_function("() => gtdAnnotate.state.currentId === 'img_c'")
    page.keyboard.press("d")  # last image: stays
    page.keyboard.press("a")
    page.wait_for_function("() => gtdAnnotate.state.currentId === 'img_b'")
    page.keyboard.press("a")
    page.wait_for_function("() => gtdAnnotate.state.currentId === 'img_a'")
    assert len(state(page, "shapes")) == 1

    # The wheel zooms about the cursor: the image point under it stays put.
    set_view(page)
    before = client(page, 30, 20)
    page.mouse.move(*before)
    page.mouse.wheel(0, -200)
    page.wait_for_function(f"() => gtdAnnotate.state.view.scale > {SCALE * 1.2}")
    assert client(page, 30, 20) == pytest.approx(before, abs=0.5)
    # The help overlay opens with ? and closes with Esc.
    page.keyboard.press("?")
    assert page.locator("#help").is_visible()
    page.keyboard.press("Escape")
    assert not page.locator("#help").is_visible()
    set_view(page)

    # D/A walk the filtered list: unlabelled images only.
    page.select_option("#filter-status", "todo")
    assert page.locator("#image-list li").evaluate_all("els => els.map(e => e.dataset.id)") == [
        "img_b",
        "img_c",
    ]
    page.locator("#canvas").focus()
    page.keyboard.press("d")
    page.wait_for_function("() => gtdAnnotate.state.currentId === 'img_b'")


def test_edit_vertices_relabel_hide_and_delete(page: Any, server: Live) -> None:
    draw(page, RECT_A)
    page.keyboard.press("e")
    click(page, 20, 20)  # inside: selects it
    assert state(page, "selected") == 0
    page.keyboard.press("6")  # relabel
    # Drag vertex (40, 30) to (50, 40).
    page.mouse.move(*client(page, 40, 30))
    page.mouse.down()
    page.mouse.move(*client(page, 45, 35), steps=2)
    page.mouse.move(*client(page, 50, 40), steps=2)
    page.mouse.up()
    # Click on the top edge adds a vertex there.
    click(page, 25, 10)
    settle(page)
    shape = saved(server.root)["shapes"][0]
    assert shape["label"] == "tripod"
    assert shape["points"] == [[10, 10], [25, 10], [40, 10], [50, 40], [10, 30]]

    page.keyboard.down("Shift")
    click(page, 25, 10)  # Shift+click deletes the vertex again
    page.keyboard.up("Shift")
    settle(page)
    assert saved(server.root)["shapes"][0]["points"] == [[10, 10], [40, 10], [50, 40], [10, 30]]

    # A hidden type cannot be selected; shown again, Delete removes the polygon.
    page.locator('.type[data-type="tripod"] input').uncheck()
    click(page, 20, 20)
    assert state(page, "selected") == -1
    page.locator('.type[data-type="tripod"] input').check()
    click(page, 20, 20)
    page.keyboard.press("Delete")
    settle(page)
    assert saved(server.root)["shapes"] == []


def test_refused_save_shows_the_server_message(page: Any, server: Live) -> None:
    def corrupt(route: Any) -> None:
        if route.request.method == "PUT":
            body = json.loads(route.request.post_data)
            body["shapes"][0]["label"] = "banana"
            route.continue_(post_data=json.dumps(body))
        else:
            route.continue_()

    page.route("**/api/labels/*", corrupt)
    draw(page, RECT_A)
    page.keyboard.press("Control+s")
    page.wait_for_function(
        "() => gtdAnnotate.state.lastError !== null && !gtdAnnotate.state.saving"
    )
    status = page.locator("#status")
    assert "'banana' is not a grasp type" in status.inner_text()
    assert status.get_attribute("class") == "error"
    assert not (server.root / "labels" / "img_a.json").exists()
    assert not (server.root / "masks" / "img_a.png").exists()


@pytest.mark.parametrize(
    "preannotation", [Preannotation(predictor=FakePredictor(square_predictor))]
)
def test_preannotate_button_proposes_and_accepts(page: Any, server: Live) -> None:
    page.click("#preannotate")
    page.wait_for_function("() => gtdAnnotate.state.proposals.length > 0")
    assert page.inner_text("#proposal-count") == "1 proposed"
    assert not (server.root / "labels" / "img_a.json").exists()  # nothing saved before accepting
    page.click("#accept-proposals")
    settle(page)
    doc = saved(server.root)
    assert [s["label"] for s in doc["shapes"]] == ["pinch"]
    counts, _ = mask_counts(server.root)
    assert counts[class_index("pinch")] == 20 * 30 and counts.sum() == 600
