"""Independent transcription of the method (docs/method.md) (stdlib only), written without reading src/."""
import math


class Params:
    def __init__(self, d, version=2):
        self.d1 = float(d["first_action_distance"])
        self.d2 = float(d["second_action_distance"])
        self.L1 = float(d["first_rest_distance"])
        self.L2 = float(d["second_rest_distance"])
        self.k = float(d["stiffness"])
        self.dt = float(d["interval"])
        self.rp = float(d["particle_radius"])
        self.alpha = self.k * self.dt * self.dt
        # S8's range: version-1 files have no field and were simulated unbounded.
        self.cohesion = "unbounded" if version < 2 else d["cohesion"]
        if self.cohesion not in ("second_action_distance", "unbounded"):
            raise ValueError(self.cohesion)


class State:
    def __init__(self, xs, ys, regions):
        self.x = [float(v) for v in xs]
        self.y = [float(v) for v in ys]
        # relabel regions 0.. by first appearance
        self.r = canon(regions)
        self.next_id = (max(self.r) + 1) if self.r else 0


def canon(regions):
    m = {}
    out = []
    for v in regions:
        if v not in m:
            m[v] = len(m)
        out.append(m[v])
    return out


def spring(x, y, a, b, L, alpha):
    """p_a -= alpha (D-L) u, p_b += alpha (D-L) u, u=(p_a-p_b)/D, (1,0) if D<1e-12."""
    dx = x[a] - x[b]
    dy = y[a] - y[b]
    D = math.sqrt(dx * dx + dy * dy)
    if D < 1e-12:
        ux, uy = 1.0, 0.0
    else:
        ux, uy = dx / D, dy / D
    s = alpha * (D - L)
    x[a] -= s * ux
    y[a] -= s * uy
    x[b] += s * ux
    y[b] += s * uy


def phase1(st, P):
    x, y, r = st.x, st.y, st.r
    n = len(x)
    members = {}
    for i, reg in enumerate(r):
        members.setdefault(reg, []).append(i)
    d1, d2, L1, L2, al = P.d1, P.d2, P.L1, P.L2, P.alpha
    sqrt = math.sqrt
    for i in range(n - 1):
        for j in range(i + 1, n):
            dx = x[i] - x[j]
            dy = y[i] - y[j]
            D = sqrt(dx * dx + dy * dy)  # S1
            if r[i] == r[j]:  # S2 -> S8, only while D < d2 unless unbounded
                if P.cohesion == "unbounded" or D < d2:
                    spring(x, y, i, j, L2, al)
                continue
            if D >= d1:  # S3
                continue
            merge = False
            if D <= L1:  # S4 -> S7
                merge = True
            else:
                spring(x, y, i, j, L1, al)  # S5
                dx = x[i] - x[j]
                dy = y[i] - y[j]
                D2 = sqrt(dx * dx + dy * dy)  # S6
                if D2 < d2:
                    merge = True
            if merge:  # S7
                ri, rj = r[i], r[j]
                si, sj = len(members[ri]), len(members[rj])
                if si < sj or si == sj:
                    small, big = ri, rj  # i's region takes j's ID (also tie)
                else:
                    small, big = rj, ri
                for m in members[small]:
                    r[m] = big
                members[big].extend(members[small])
                del members[small]


def phase2(st, P, samples):
    al, rp = P.alpha, P.rp
    for s in samples:
        mode = s["mode"]
        cx, cy = float(s["x"]), float(s["y"])
        if mode == "push":
            rb = float(s["radius"])
            x, y = st.x, st.y
            for i in range(len(x)):
                dx = x[i] - cx
                dy = y[i] - cy
                D = math.sqrt(dx * dx + dy * dy)
                if D > rb + rp:  # S10
                    continue
                if D < rb:  # S11 -> S14
                    if D < 1e-12:
                        ux, uy = 1.0, 0.0
                    else:
                        ux, uy = dx / D, dy / D
                    x[i] = cx + rb * ux
                    y[i] = cy + rb * uy
                elif D > rb:  # S12 -> S13
                    f = al * (D - rb)
                    x[i] -= f * (dx / D)
                    y[i] -= f * (dy / D)
                # D == rb: nothing
        elif mode == "paint":
            st.x.append(cx)
            st.y.append(cy)
            st.r.append(st.next_id)
            st.next_id += 1
        elif mode == "erase":
            rb = float(s["radius"])
            keep = []
            for i in range(len(st.x)):
                dx = st.x[i] - cx
                dy = st.y[i] - cy
                if math.sqrt(dx * dx + dy * dy) < rb:
                    continue
                keep.append(i)
            st.x = [st.x[i] for i in keep]
            st.y = [st.y[i] for i in keep]
            st.r = [st.r[i] for i in keep]
        else:
            raise ValueError(mode)


def phase3(st, P):
    x, y, r = st.x, st.y, st.r
    n = len(x)
    d2 = P.d2
    members = {}
    for i, reg in enumerate(r):
        members.setdefault(reg, []).append(i)
    newr = [-1] * n
    nid = 0
    for reg, mem in members.items():
        unseen = set(mem)
        for start in mem:
            if start not in unseen:
                continue
            unseen.discard(start)
            stack = [start]
            while stack:
                a = stack.pop()
                newr[a] = nid
                xa, ya = x[a], y[a]
                found = []
                for b in unseen:
                    dx = xa - x[b]
                    dy = ya - y[b]
                    if math.sqrt(dx * dx + dy * dy) < d2:
                        found.append(b)
                for b in found:
                    unseen.discard(b)
                    stack.append(b)
            nid += 1
    st.r = newr
    st.next_id = nid


def step(st, P, samples):
    phase1(st, P)
    phase2(st, P, samples)
    phase3(st, P)


def run(st, P, brush_samples, nsteps, snapshots=()):
    out = {}
    for s in range(nsteps):
        smp = [b for b in brush_samples if int(b["step"]) == s]
        step(st, P, smp)
        if (s + 1) in snapshots:
            out[s + 1] = (list(st.x), list(st.y), canon(st.r))
    return out
