"""Generate test scenes + brush scripts."""
import json, math, random, os

DEF = {"first_action_distance": 12, "second_action_distance": 6,
       "first_rest_distance": 5, "second_rest_distance": 3,
       "stiffness": 10, "interval": 0.1, "particle_radius": 2}

W, H = 800, 600


def painting(xs, ys, rs, params=DEF, step=0, cohesion=None):
    """A version-1 file (no cohesion: read as unbounded) unless cohesion is given."""
    if cohesion is not None:
        params = dict(params, cohesion=cohesion)
    return {"format": "waterpaint", "version": 1 if cohesion is None else 2,
            "canvas": {"width": W, "height": H},
            "params": params, "step": step,
            "particles": {"x": xs, "y": ys, "region": rs}}


class B:
    def __init__(self, rnd):
        self.xs, self.ys, self.rs = [], [], []
        self.nid = 0
        self.rnd = rnd

    def add(self, x, y, reg=None):
        if reg is None:
            reg = self.nid
            self.nid += 1
        self.xs.append(x); self.ys.append(y); self.rs.append(reg)

    def newreg(self):
        self.nid += 1
        return self.nid - 1

    def scatter(self, n, x0=20, y0=20, x1=W - 20, y1=H - 20):
        for _ in range(n):
            self.add(self.rnd.uniform(x0, x1), self.rnd.uniform(y0, y1))

    def pool(self, n, cx, cy, rad, shared=False):
        reg = self.newreg() if shared else None
        for _ in range(n):
            a = self.rnd.uniform(0, 2 * math.pi)
            d = rad * math.sqrt(self.rnd.random())
            self.add(cx + d * math.cos(a), cy + d * math.sin(a), reg)

    def row(self, n, x0, y0, spacing, ang=0.0, shared=False):
        reg = self.newreg() if shared else None
        for k in range(n):
            self.add(x0 + k * spacing * math.cos(ang), y0 + k * spacing * math.sin(ang), reg)

    def coincident(self, m, x, y, shared=False):
        reg = self.newreg() if shared else None
        for _ in range(m):
            self.add(x, y, reg)

    def shuffle(self):
        idx = list(range(len(self.xs)))
        self.rnd.shuffle(idx)
        self.xs = [self.xs[i] for i in idx]
        self.ys = [self.ys[i] for i in idx]
        self.rs = [self.rs[i] for i in idx]


def brushes(rnd, nsteps, pts, nsamp):
    out = []
    for _ in range(nsamp):
        st = rnd.randrange(nsteps)
        mode = rnd.choice(["push", "push", "paint", "paint", "erase"])
        if pts and rnd.random() < 0.7:
            i = rnd.randrange(len(pts))
            x = pts[i][0] + rnd.uniform(-8, 8)
            y = pts[i][1] + rnd.uniform(-8, 8)
        else:
            x = rnd.uniform(0, W); y = rnd.uniform(0, H)
        s = {"step": st, "x": x, "y": y, "mode": mode}
        if mode == "push":
            s["radius"] = rnd.uniform(4, 25)
        elif mode == "erase":
            s["radius"] = rnd.uniform(3, 15)
        out.append(s)
    # list order not sorted by step on purpose for some; keep list order semantics
    return out


def scene(seed, kind, params=DEF):
    rnd = random.Random(seed)
    b = B(rnd)
    if kind == "scatter":
        b.scatter(rnd.randint(200, 1000))
    elif kind == "pools":
        for _ in range(rnd.randint(3, 8)):
            b.pool(rnd.randint(30, 120), rnd.uniform(60, W - 60), rnd.uniform(60, H - 60),
                   rnd.uniform(8, 30), shared=rnd.random() < 0.5)
        b.scatter(rnd.randint(50, 150))
    elif kind == "rows":
        d1, d2 = params["first_action_distance"], params["second_action_distance"]
        for _ in range(rnd.randint(5, 15)):
            sp = rnd.uniform(d2 + 0.01, d1 - 0.01)
            b.row(rnd.randint(10, 40), rnd.uniform(20, W / 2), rnd.uniform(20, H - 20), sp,
                  ang=rnd.choice([0.0, rnd.uniform(0, math.pi)]), shared=rnd.random() < 0.3)
        b.scatter(rnd.randint(20, 100))
    elif kind == "coinc":
        for _ in range(rnd.randint(20, 60)):
            b.coincident(rnd.randint(2, 6), rnd.uniform(20, W - 20), rnd.uniform(20, H - 20),
                         shared=rnd.random() < 0.5)
        b.scatter(rnd.randint(100, 300))
        b.pool(50, W / 2, H / 2, 15)
    elif kind == "mixed":
        b.scatter(rnd.randint(100, 300))
        for _ in range(3):
            b.pool(rnd.randint(20, 80), rnd.uniform(60, W - 60), rnd.uniform(60, H - 60),
                   rnd.uniform(5, 25), shared=rnd.random() < 0.5)
        b.row(30, 100, 100, (params["first_action_distance"] + params["second_action_distance"]) / 2)
        for _ in range(10):
            b.coincident(3, rnd.uniform(20, W - 20), rnd.uniform(20, H - 20))
        # shared region spread far apart (will split/contract)
        reg = b.newreg()
        for _ in range(20):
            b.add(rnd.uniform(20, W - 20), rnd.uniform(20, H - 20), reg)
        b.shuffle()
    elif kind == "dense":
        b.pool(rnd.randint(200, 600), W / 2, H / 2, 60)
    # make region ids non-contiguous, arbitrary
    perm = {}
    rs = []
    for r in b.rs:
        if r not in perm:
            perm[r] = rnd.randint(0, 10 ** 6)
        rs.append(perm[r])
    pts = list(zip(b.xs, b.ys))
    samples = brushes(rnd, 25, pts, rnd.randint(10, 40))
    return painting(b.xs, b.ys, rs, params), {"samples": samples}


def main():
    os.makedirs("scenes", exist_ok=True)
    variants = [
        DEF,
        {"first_action_distance": 20, "second_action_distance": 9, "first_rest_distance": 6,
         "second_rest_distance": 2, "stiffness": 50, "interval": 0.1, "particle_radius": 3},  # alpha 0.5
        {"first_action_distance": 8, "second_action_distance": 5, "first_rest_distance": 4.5,
         "second_rest_distance": 1, "stiffness": 2, "interval": 0.2, "particle_radius": 1.5},
        {"first_action_distance": 12.5, "second_action_distance": 6.25, "first_rest_distance": 5.5,
         "second_rest_distance": 3.5, "stiffness": 1, "interval": 0.05, "particle_radius": 4},
    ]
    names = []
    kinds = ["scatter", "pools", "rows", "coinc", "mixed", "dense"]
    seed = 1
    for k in kinds:
        for vi in (0, 0):
            names.append((f"{k}_d{seed}", k, DEF, seed)); seed += 1
    for vi, v in enumerate(variants[1:], 1):
        for k in ("pools", "rows", "mixed"):
            names.append((f"{k}_v{vi}_{seed}", k, v, seed)); seed += 1
    for name, k, v, s in names:
        p, br = scene(s, k, v)
        with open(f"scenes/{name}.json", "w") as f:
            json.dump(p, f)
        with open(f"scenes/{name}.brush.json", "w") as f:
            json.dump(br, f)
        print(name, len(p["particles"]["x"]), len(br["samples"]))


if __name__ == "__main__":
    main()
