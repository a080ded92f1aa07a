#!/usr/bin/env python3
"""Writes assets/demo.json and assets/demo-brush.json: the painting that shows off the
method (scattered drops, a contour ring, a flooded pool) and a push stroke through it.
Deterministic; rerun after changing it and commit the output."""
import json
import math
import os
import random

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets")
rng = random.Random(2026)
xs, ys = [], []

def add(x, y):
    xs.append(round(x, 3))
    ys.append(round(y, 3))

# Scattered drops, upper left: single particles that find each other.
for _ in range(400):
    add(rng.uniform(60, 460), rng.uniform(60, 360))
# A contour ring, upper right: one particle every 5 units along a circle (between L2 and
# d2, so that with S8 within d2 it stays a ring of water).
cx, cy, r = 900, 230, 150
n = int(2 * math.pi * r / 5)
for i in range(n):
    a = 2 * math.pi * i / n
    add(cx + r * math.cos(a), cy + r * math.sin(a))
# A wavy contour line along the bottom, spacing 5.
x = 80.0
while x < 1200:
    add(x, 640 + 40 * math.sin(x / 70))
    x += 5
# A flooded pool, lower left: a dense patch that merges at once and beads.
for i in range(24):
    for j in range(12):
        add(200 + i * 4 + rng.uniform(-0.5, 0.5), 450 + j * 4 + rng.uniform(-0.5, 0.5))

painting = {
    "format": "waterpaint", "version": 2,
    "canvas": {"width": 1280, "height": 800},
    "params": {"first_action_distance": 12, "second_action_distance": 6,
               "first_rest_distance": 5, "second_rest_distance": 3,
               "stiffness": 10, "interval": 0.1, "particle_radius": 2,
               "cohesion": "second_action_distance"},
    "particles": {"x": xs, "y": ys, "region": list(range(len(xs)))},
}
with open(os.path.join(root, "demo.json"), "w") as f:
    json.dump(painting, f)
    f.write("\n")

# A push stroke from left to right through the ring, one sample a step.
samples = [{"step": s, "x": 700 + s * 16, "y": 230, "radius": 20, "mode": "push"}
           for s in range(25)]
with open(os.path.join(root, "demo-brush.json"), "w") as f:
    json.dump({"samples": samples}, f, indent=1)
    f.write("\n")
print(f"assets/demo.json: {len(xs)} particles")
