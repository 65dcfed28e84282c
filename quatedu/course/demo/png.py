"""The PNG of what Agg last rendered, written for speed: a live demo sends one on every step."""

import struct
import zlib

import numpy as np

#: zlib level of the PNG: 1 encodes several times faster than the default, a little larger.
PNG_COMPRESSION = 1


def png_of_canvas(figure):
    """What Agg last rendered of the figure, as PNG bytes (never bbox_inches="tight": that renders twice).

    Written here rather than by Pillow, which tries five filters on every row: a figure is
    mostly flat colour, which zlib packs as well unfiltered, in a third of the time.
    """
    pixels = np.asarray(figure.canvas.buffer_rgba())
    height, width, _ = pixels.shape
    rows = np.empty((height, 1 + 3 * width), np.uint8)  # each row: filter type 0 (none), then its pixels
    rows[:, 0] = 0
    rows[:, 1:].reshape(height, width, 3)[...] = pixels[..., :3]  # RGB (no transparency), copied once
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8 bits, RGB, deflate, no interlace
    return b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib.compress(rows, PNG_COMPRESSION)) \
        + _chunk(b"IEND", b"")


def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
