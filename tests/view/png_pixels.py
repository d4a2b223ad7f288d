"""A minimal PNG reader (8-bit RGB/RGBA, not interlaced: what Chromium's screenshots are) for pixel checks."""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {2: 3, 6: 4}   # colour type -> samples per pixel


@dataclass
class Image:
    width: int
    height: int
    channels: int
    rows: list[bytes]

    def pixel(self, x: int, y: int) -> tuple[int, int, int]:
        row, at = self.rows[y], x * self.channels
        return row[at], row[at + 1], row[at + 2]

    def pixels(self, box: tuple[int, int, int, int] | None = None, step: int = 1):
        """(r, g, b) of every `step`-th pixel in box = (left, top, right, bottom)."""
        left, top, right, bottom = box or (0, 0, self.width, self.height)
        for y in range(top, bottom, step):
            row = self.rows[y]
            for x in range(left, right, step):
                at = x * self.channels
                yield row[at], row[at + 1], row[at + 2]


def read_png(data: bytes) -> Image:
    if not data.startswith(SIGNATURE):
        raise ValueError("not a PNG")
    at, header, chunks = len(SIGNATURE), None, []
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        at += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError("PNG without IHDR")
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in CHANNELS or interlace:
        raise ValueError(f"unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    channels = CHANNELS[colour]
    raw = zlib.decompress(b"".join(chunks))
    return Image(width, height, channels, unfilter(raw, width * channels, height, channels))


def unfilter(raw: bytes, stride: int, height: int, bpp: int) -> list[bytes]:
    rows: list[bytes] = []
    previous = bytes(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        if kind == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 0xFF
        elif kind == 2:
            line = bytearray((a + b) & 0xFF for a, b in zip(line, previous))
        elif kind == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + previous[i]) >> 1)) & 0xFF
        elif kind == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = previous[i]
                c = previous[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        elif kind != 0:
            raise ValueError(f"bad PNG filter {kind}")
        previous = bytes(line)
        rows.append(previous)
    return rows


def variance(image: Image, box: tuple[int, int, int, int] | None = None, step: int = 2) -> float:
    """Variance of the grey level over the box (0 for a blank, single-colour picture)."""
    values = [(r * 299 + g * 587 + b * 114) / 1000 for r, g, b in image.pixels(box, step)]
    mean = sum(values) / len(values)
    return sum((v - mean) ** 2 for v in values) / len(values)


def count(image: Image, test, box: tuple[int, int, int, int] | None = None, step: int = 1) -> int:
    """How many pixels satisfy test(r, g, b)."""
    return sum(1 for r, g, b in image.pixels(box, step) if test(r, g, b))
