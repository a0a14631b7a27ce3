"""Pictures without a display: render() gives the image `swept render`
writes for the same model and view, as an array of the image's own memory."""

import struct
import zlib

import numpy as np
import pytest

import swept
from conftest import run_cli

pytestmark = pytest.mark.skipif(not swept.HAVE_RENDER, reason="built without the renderer")

VASE = """\
bspline2 profile 12 3 6 [0.2 0] [0.9 0.1] [0.5 0.8] [0.35 1.2] [0.6 1.8] [0.65 2]
srev vase 24 profile
"""


def read_png(path):
    """The RGBA pixels of an 8-bit RGBA PNG, decoded with zlib (filters 0-4)."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and color == 6
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = 4 * width
    out = np.zeros((height, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=y * (stride + 1) + 1).astype(np.int32)
        cur = np.zeros(stride, dtype=np.int32)
        for x in range(stride):
            a = cur[x - 4] if x >= 4 else 0
            b = prev[x]
            c = prev[x - 4] if x >= 4 else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + p) & 0xFF
        out[y] = cur
        prev = cur
    return out.reshape(height, width, 4).astype(np.uint8)


def test_render_equals_the_command_line(tmp_path):
    (tmp_path / "vase.swp").write_text(VASE)
    m = swept.Model.load(tmp_path / "vase.swp")
    image = swept.render(m, width=96, height=72)
    assert image.shape == (72, 96, 4) and image.dtype == np.uint8
    assert image.base is not None and not isinstance(image.base, np.ndarray)  # the image's own memory
    run_cli("render", tmp_path / "vase.swp", "-o", tmp_path / "cli.png", "--size", "96x72", "-q")
    np.testing.assert_array_equal(read_png(tmp_path / "cli.png"), image)
    swept.render_png(m, tmp_path / "py.png", width=96, height=72)
    np.testing.assert_array_equal(read_png(tmp_path / "py.png"), image)


def test_render_of_each_kind_of_thing():
    profile = swept.BSpline([[0.2, 0], [0.9, 0.1], [0.5, 0.8], [0.6, 1.8]], steps=8)
    surface = swept.Revolution(profile, steps=24)
    background = swept.render(swept.Mesh(np.zeros((3, 3)), np.zeros((0, 3))), width=32, height=24, show="surfaces")
    for item in (surface, profile, surface.build(), [surface.build()], swept.Text("A")):
        image = swept.render(item, width=64, height=48, show="surfaces,curves")
        assert image.shape == (48, 64, 4)
        assert np.count_nonzero(np.any(image != image[0, 0], axis=2)) > 50  # something was drawn
    assert np.all(background == background[0, 0])
    with pytest.raises(TypeError):
        swept.render("vase")
    with pytest.raises(ValueError):
        swept.render(surface, width=0)
    with pytest.raises(ValueError):
        swept.render(surface, show="sparkles")
