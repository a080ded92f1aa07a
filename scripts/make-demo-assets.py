#!/usr/bin/env python3
"""Writes assets/demo.json and assets/demo-brush.json with the command line of a build:
the painting the app opens with and the README's first picture, made the way an artist
makes one: a contour picture seeded into rows of water (assets/contour-flower.png), drops
set down with the dropper (two of them inked), two lines drawn
out of drops with the needle, and a pool just flooded, on a blue-grey card where clear water
reads at the app's fitted zoom. The painting keeps its history, so the app's replay shows it
being made. assets/demo-brush.json is a push stroke through the pool (scripts/run).
Deterministic; rerun after changing it or the method, and commit the output.
Usage: scripts/make-demo-assets.py [BUILD_DIR]"""
import json
import math
import os
import subprocess
import sys
import tempfile

root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "release")
cli = os.path.join(build, "src", "cli", "waterpaint-cli")
assets = os.path.join(root, "assets")


def run(*args):
    subprocess.run([cli, *args], check=True, stdout=subprocess.DEVNULL)


samples = []
# Drops, upper right, of 10 to 100 particles (each stays one drop: larger ones set down at
# once break into several, method.md), each set down at its own step.
for k, (x, y, n) in enumerate([(760, 130, 100), (900, 150, 70), (1010, 110, 50),
                               (1110, 170, 30), (830, 250, 60), (1180, 90, 15), (950, 240, 10),
                               (690, 230, 20)]):
    samples.append({"step": 2 * k, "x": x, "y": y, "mode": "drop", "particles": n})
# Two inked drops side by side, blue and yellow.
samples.append({"step": 16, "x": 1020, "y": 320, "mode": "drop", "particles": 80,
                "color": "#2860C8"})
samples.append({"step": 18, "x": 1062, "y": 320, "mode": "drop", "particles": 80,
                "color": "#F0C020"})
# Needle lines: a drop, then the needle dragged out of it, 5 units a step.
for x0, y0, dx, dy in [(660, 420, 1, 0.3), (1180, 400, -0.25, 1)]:
    samples.append({"step": 20, "x": x0, "y": y0, "mode": "drop", "particles": 70})
    norm = math.hypot(dx, dy)
    ux, uy = dx / norm, dy / norm
    for s in range(18):
        samples.append({"step": 40 + s, "x": round(x0 + 5 * s * ux, 2),
                        "y": round(y0 + 5 * s * uy, 2), "radius": 8, "mode": "pull",
                        "dx": round(5 * ux, 3), "dy": round(5 * uy, 3)})
# A pool, lower middle: a flooded ellipse on the paint brush's lattice, laid last.
pool_step = 74
for i in range(-30, 31):
    for j in range(-12, 13):
        if (i / 30) ** 2 + (j / 12) ** 2 <= 1:
            samples.append({"step": pool_step, "x": 700 + 4 * i, "y": 650 + 4 * j,
                            "mode": "paint"})
steps = pool_step + 4

with tempfile.TemporaryDirectory() as tmp:
    seeded = os.path.join(tmp, "seeded.json")
    # Two contour pictures, at the left, one canvas unit a picture pixel: a flower, and a fish
    # below it (seeded on its own, its particles then added after the flower's, its regions
    # numbered after the flower's).
    painting = None
    for picture, top in [("contour-flower.png", 100), ("contour-fish.png", 430)]:
        run("seed", os.path.join(assets, picture), "--spacing", "5", "--width", "1280",
            "--height", "800", "--scale", "1", "--left", "30", "--top", str(top), "-o", seeded)
        part = json.load(open(seeded))
        if painting is None:
            painting = part
            continue
        water, more = painting["particles"], part["particles"]
        first = max(water["region"]) + 1
        water["x"] += more["x"]
        water["y"] += more["y"]
        water["region"] += [first + r for r in more["region"]]
    # The blue-grey card (render/looks.h's "coloured"), and no underlay: the picture seeded
    # is not drawn under the water.
    painting["sheet"] = {"color": [0.55, 0.66, 0.74], "texture": 0.45}
    json.dump(painting, open(seeded, "w"))
    brush = os.path.join(tmp, "brush.json")
    json.dump({"samples": samples}, open(brush, "w"))
    run("simulate", seeded, "--steps", str(steps), "--brush", brush, "-o",
        os.path.join(assets, "demo.json"))

# A push stroke from left to right through the pool, one sample a step.
push = [{"step": s, "x": 580 + s * 10, "y": 650, "radius": 20, "mode": "push"} for s in range(25)]
with open(os.path.join(assets, "demo-brush.json"), "w") as f:
    json.dump({"samples": push}, f, indent=1)
    f.write("\n")
info = subprocess.run([cli, "info", os.path.join(assets, "demo.json")], check=True,
                      capture_output=True, text=True).stdout.strip()
print(f"assets/demo.json: {info}")
