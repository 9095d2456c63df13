"""gtd.io's EXIF orientation: sizes and pixels as browsers and labelme show them."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image, ImageOps

from gtd.io import decode_image, exif_orientation, image_header_size, orient


def encoded(image: np.ndarray, orientation: int | None, fmt: str) -> bytes:
    im = Image.fromarray(image)
    exif = im.getexif()
    if orientation is not None:
        exif[0x0112] = orientation
    out = io.BytesIO()
    im.save(out, fmt, exif=exif)
    return out.getvalue()


@pytest.mark.parametrize("orientation", range(1, 9))
def test_orientation_matches_pillow(orientation: int) -> None:
    image = np.random.default_rng(orientation).integers(0, 255, (4, 6, 3), dtype=np.uint8)
    data = encoded(image, orientation, "PNG")
    want = np.asarray(ImageOps.exif_transpose(Image.open(io.BytesIO(data))).convert("RGB"))
    assert exif_orientation(data) == orientation
    np.testing.assert_array_equal(decode_image(data), want)
    np.testing.assert_array_equal(orient(image, orientation), want)
    assert image_header_size(data) == want.shape[:2]


def test_no_or_bad_orientation_changes_nothing() -> None:
    image = np.zeros((4, 6, 3), np.uint8)
    for data in (encoded(image, None, "PNG"), encoded(image, 9, "PNG"), b"junk"):
        assert exif_orientation(data) == 1
    data = encoded(image, None, "JPEG")
    assert image_header_size(data) == (4, 6) == decode_image(data).shape[:2]
    assert orient(image, 1) is image
