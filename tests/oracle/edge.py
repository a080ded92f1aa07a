"""Hand-made edge scenes: exact thresholds, brush boundaries, off-canvas, nonzero start step."""
import json, os, random, math
from gen import painting, DEF, B, brushes, W, H

os.makedirs("scenes", exist_ok=True)


def dump(name, p, br):
    """Each scene three times: as a version-1 file (unbounded), and as version 2 with
    either cohesion."""
    for suffix, cohesion in (("", None), ("_d2", "second_action_distance"), ("_unb", "unbounded")):
        q = dict(p)
        if cohesion is not None:
            q["version"] = 2
            q["params"] = dict(p["params"], cohesion=cohesion)
        json.dump(q, open(f"scenes/{name}{suffix}.json", "w"))
        json.dump(br, open(f"scenes/{name}{suffix}.brush.json", "w"))
        print(name + suffix, len(p["particles"]["x"]), len(br["samples"]))


# alpha = 0.25 exactly (k=1, dt=0.5); same-region pair at D=10 -> 0.5*10+0.5*2 = 6 == d2 -> split
PX = {"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5,
      "second_rest_distance": 2, "stiffness": 1, "interval": 0.5, "particle_radius": 2}
xs, ys, rs = [], [], []
# pairs, far apart from each other (>1000 apart would be out of canvas; ok use 100 spacing)
def pair(x, y, dx, dy, same, rid):
    xs.extend([x, x + dx]); ys.extend([y, y + dy])
    rs.extend([rid, rid] if same else [rid, rid + 1])
rid = 0
k = 0
cases = [(10, 0, True), (0, 10, True), (6, 8, True), (9.999, 0, True), (10.001, 0, True),
         (12, 0, False), (11.999, 0, False), (5, 0, False), (3, 4, False), (5.0001, 0, False),
         (0, 0, False), (0, 0, True), (7, 0, False), (6, 0, False),
         # S8 at d2 = 6 with the default cohesion: just inside, exactly at, just beyond
         (6, 0, True), (5.999, 0, True), (6.001, 0, True), (3.6, 4.8, True)]
for dx, dy, same in cases:
    pair(50 + 60 * (k % 10), 50 + 60 * (k // 10), dx, dy, same, rid)
    rid += 2; k += 1
# brush targets: particles at exact distances from brush centres
br = []
bx, by = 100, 400
for i, (dx, dy) in enumerate([(0, 0), (3, 4), (6, 8), (5, 0), (4, 0), (7, 0), (2.5, 0), (0, 6.9999)]):
    xs.append(bx + 60 * i + dx); ys.append(by + dy); rs.append(1000 + i)
    br.append({"step": 0, "x": bx + 60 * i, "y": by, "radius": 5, "mode": "push"})
# paint twice at same spot then push it, same step
br.append({"step": 1, "x": 300, "y": 300, "mode": "paint"})
br.append({"step": 1, "x": 300, "y": 300, "mode": "paint"})
br.append({"step": 1, "x": 300, "y": 300, "radius": 4, "mode": "push"})
# erase exactly at distance radius (kept) and inside (removed)
xs.extend([500, 504, 503.9]); ys.extend([500, 500, 500]); rs.extend([2000, 2001, 2002])
br.append({"step": 2, "x": 500, "y": 500, "radius": 4, "mode": "erase"})
# off-canvas
xs.extend([1, -5, 799, 805]); ys.extend([1, 3, 599, 610]); rs.extend([3000, 3001, 3002, 3003])
br.append({"step": 0, "x": 4, "y": 4, "radius": 6, "mode": "push"})
br.append({"step": 3, "x": -20, "y": -30, "mode": "paint"})
br.append({"step": 3, "x": 810, "y": 590, "radius": 20, "mode": "push"})
dump("edge_thresh", painting(xs, ys, rs, PX), {"samples": br})
dump("edge_thresh_def", painting(xs, ys, rs, DEF), {"samples": br})

# nonzero start step; brushes at steps 0..4
rnd = random.Random(99)
b = B(rnd); b.pool(150, 400, 300, 30); b.scatter(150)
pts = list(zip(b.xs, b.ys))
p = painting(b.xs, b.ys, b.rs, DEF, step=7)
dump("startstep", p, {"samples": brushes(rnd, 5, pts, 30)})

# big scenes near 1000
for s, kind in ((201, "scatter"), (202, "dense"), (203, "mixed")):
    rnd = random.Random(s)
    b = B(rnd)
    if kind == "scatter":
        b.scatter(1000)
    elif kind == "dense":
        b.pool(1000, 400, 300, 90)
    else:
        b.scatter(400)
        for _ in range(4):
            b.pool(120, rnd.uniform(80, 720), rnd.uniform(80, 520), 25, shared=True)
        b.row(60, 50, 550, 9.0)
        for _ in range(20):
            b.coincident(4, rnd.uniform(20, 780), rnd.uniform(20, 580), shared=rnd.random() < 0.5)
        b.shuffle()
    pts = list(zip(b.xs, b.ys))
    dump(f"big_{kind}_{s}", painting(b.xs, b.ys, b.rs, DEF), {"samples": brushes(rnd, 25, pts, 60)})

# erase everything, then paint into empty
rnd = random.Random(7)
b = B(rnd); b.pool(200, 400, 300, 20)
br = [{"step": 0, "x": 400, "y": 300, "radius": 500, "mode": "erase"},
      {"step": 0, "x": 400, "y": 300, "mode": "paint"},
      {"step": 0, "x": 402, "y": 300, "mode": "paint"},
      {"step": 1, "x": 401, "y": 300, "radius": 3, "mode": "push"},
      {"step": 2, "x": 410, "y": 300, "mode": "paint"}]
dump("erase_all", painting(b.xs, b.ys, b.rs, DEF), {"samples": br})

# boundary scene 2 (alpha = 0.25): isolated erase boundary, observable S6 boundary
xs, ys, rs = [], [], []
# S6: a(0) region A, b(1) region B, c(2) region B far away; D(a,b)=7 -> 6 after S5 -> no merge
xs += [100, 107, 300]; ys += [100, 100, 100]; rs += [1, 2, 2]
# S6 just inside: D=6.999 -> merge -> a then springs with c (S8)
xs += [100, 106.999, 300]; ys += [200, 200, 200]; rs += [3, 4, 4]
# erase boundary, isolated particles
xs += [600, 700, 650]; ys += [500, 500, 400]; rs += [10, 11, 12]
br = [{"step": 0, "x": 596, "y": 500, "radius": 4, "mode": "erase"},
      {"step": 0, "x": 700, "y": 503.9999, "radius": 4, "mode": "erase"},
      {"step": 0, "x": 653, "y": 404, "radius": 5, "mode": "erase"}]
# phase-3 boundary: same region pair at 10 -> 6 exactly (split) and 3-chain
xs += [100, 110, 400, 409.9, 420]; ys += [400, 400, 400, 400, 400]; rs += [20, 20, 21, 21, 22]
dump("edge_bound", painting(xs, ys, rs, PX), {"samples": br})
