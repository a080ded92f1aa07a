#!/usr/bin/env python3
"""Writes the contour pictures in assets/ (contour-*.png): outline drawings of the project's
own making, with thick lines, used by the tests and the demo. Python's standard library
only (PNG through zlib). Deterministic; rerun after changing it and commit the output."""
import math
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets")
W, H = 512, 384


class Sheet:
    """A grey sheet; strokes are stamped as discs every half pixel along a curve."""

    def __init__(self, ground=255, ink=0):
        self.ink = ink
        self.px = bytearray([ground]) * (W * H)

    def disc(self, cx, cy, r):
        for y in range(max(0, int(cy - r)), min(H, int(cy + r) + 2)):
            for x in range(max(0, int(cx - r)), min(W, int(cx + r) + 2)):
                if (x + 0.5 - cx) ** 2 + (y + 0.5 - cy) ** 2 <= r * r:
                    self.px[y * W + x] = self.ink

    def curve(self, f, width, samples=None):
        """f(t) for t in [0, 1] gives (x, y)."""
        length = sum(math.dist(f(i / 200), f((i + 1) / 200)) for i in range(200))
        n = samples or max(2, int(length * 2))
        for i in range(n + 1):
            x, y = f(i / n)
            self.disc(x, y, width / 2)

    def polyline(self, pts, width, closed=False):
        if closed:
            pts = pts + [pts[0]]
        for a, b in zip(pts, pts[1:]):
            self.curve(lambda t, a=a, b=b: (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])), width)

    def ellipse(self, cx, cy, rx, ry, width, turn=0.0):
        c, s = math.cos(turn), math.sin(turn)
        def f(t):
            a = 2 * math.pi * t
            x, y = rx * math.cos(a), ry * math.sin(a)
            return cx + c * x - s * y, cy + s * x + c * y
        self.curve(f, width)

    def save(self, name):
        raw = b"".join(b"\0" + bytes(self.px[y * W:(y + 1) * W]) for y in range(H))
        def chunk(kind, data):
            body = kind + data
            return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))
        png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0)) +
               chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
        with open(os.path.join(ROOT, name), "wb") as f:
            f.write(png)


def flower():
    s = Sheet()
    cx, cy = 256, 150
    s.ellipse(cx, cy, 34, 34, 6)
    for k in range(6):
        a = k * math.pi / 3
        s.ellipse(cx + 72 * math.cos(a), cy + 72 * math.sin(a), 40, 20, 6, a)
    s.curve(lambda t: (cx + 20 * math.sin(3 * t), 260 + 110 * t), 6)  # the stem
    s.ellipse(300, 320, 34, 12, 6, -0.5)  # a leaf
    s.save("contour-flower.png")


def fish():
    s = Sheet()
    # The body: two arcs meeting at the nose and at the tail.
    s.curve(lambda t: (110 + 260 * t, 192 - 95 * math.sin(math.pi * t)), 7)
    s.curve(lambda t: (110 + 260 * t, 192 + 95 * math.sin(math.pi * t)), 7)
    s.polyline([(370, 192), (450, 120), (450, 264)], 7, closed=True)  # the tail
    s.ellipse(170, 170, 9, 9, 5)  # the eye
    s.curve(lambda t: (215 + 10 * math.sin(math.pi * t), 130 + 124 * t), 5)  # the gill
    s.save("contour-fish.png")


def house():
    s = Sheet()
    s.polyline([(136, 170), (376, 170), (376, 350), (136, 350)], 8, closed=True)
    s.polyline([(116, 180), (256, 50), (396, 180)], 8)  # the roof
    s.polyline([(226, 350), (226, 260), (286, 260), (286, 350)], 6)  # the door
    s.polyline([(170, 200), (200, 200), (200, 240), (170, 240)], 5, closed=True)  # a window
    s.polyline([(185, 200), (185, 240)], 4)
    s.polyline([(170, 220), (200, 220)], 4)
    s.save("contour-house.png")


def circles():
    s = Sheet()
    for r in (40, 80, 120, 160):
        s.ellipse(256, 192, r, r, 5)
    s.save("contour-circles.png")


def spiral():
    # Light lines on a dark ground: the picture seeding must detect or be told to invert.
    s = Sheet(ground=20, ink=235)
    turns = 3.5
    s.curve(lambda t: (256 + (12 + 150 * t) * math.cos(2 * math.pi * turns * t),
                       192 + (12 + 150 * t) * math.sin(2 * math.pi * turns * t)), 6)
    s.save("contour-spiral.png")


if __name__ == "__main__":
    for make in (flower, fish, house, circles, spiral):
        make()
