import json, subprocess, sys, os, time
import sim

CLI = os.environ.get("WPCLI", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "release", "src", "cli", "waterpaint-cli"))


def load(path):
    with open(path) as f:
        return json.load(f)


def cli_run(inp, brush, n, stepper, out):
    cmd = [CLI, "simulate", inp, "--steps", str(n), "--stepper", stepper, "-o", out]
    if brush:
        cmd[5:5] = ["--brush", brush]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{cmd}: rc={p.returncode} {p.stderr}")
    d = load(out)["particles"]
    return d["x"], d["y"], sim.canon(d["region"]), p.stdout.strip()


def compare(mine, theirs, tol=1e-6):
    mx, my, mr = mine
    tx, ty, tr = theirs[:3]
    if len(mx) != len(tx):
        return f"count mine={len(mx)} cli={len(tx)}"
    worst = 0.0; wi = -1
    for i in range(len(mx)):
        e = max(abs(mx[i] - tx[i]), abs(my[i] - ty[i]))
        if e > worst:
            worst, wi = e, i
    msgs = []
    if worst > tol:
        msgs.append(f"pos maxerr={worst:.3g} at particle {wi}")
    if mr != tr:
        nd = sum(1 for a, b in zip(mr, tr) if a != b)
        msgs.append(f"partition differs ({nd} labels; regions mine={len(set(mr))} cli={len(set(tr))})")
    return "; ".join(msgs) if msgs else None, worst


def main(names, steps=(1, 5, 25), steppers=("reference", "fast")):
    os.makedirs("out", exist_ok=True)
    tot = ok = 0
    for name in names:
        inp = f"scenes/{name}.json"
        br = f"scenes/{name}.brush.json"
        p = load(inp)
        P = sim.Params(p["params"], p["version"])
        st = sim.State(p["particles"]["x"], p["particles"]["y"], p["particles"]["region"])
        samples = load(br)["samples"]
        t0 = time.time()
        snaps = sim.run(st, P, samples, max(steps), set(steps))
        t1 = time.time()
        for n in steps:
            for stp in steppers:
                theirs = cli_run(inp, br, n, stp, f"out/{name}.{n}.{stp}.json")
                r = compare(snaps[n], theirs)
                tot += 1
                if isinstance(r, tuple) and r[0] is None:
                    ok += 1
                    print(f"OK   {name} n={n} {stp} maxerr={r[1]:.2g} np={len(theirs[0])} nreg={len(set(theirs[2]))}")
                else:
                    print(f"FAIL {name} n={n} {stp}: {r}")
        print(f"   (python {t1-t0:.1f}s)", flush=True)
    print(f"{ok}/{tot} agreed")
    return ok, tot


if __name__ == "__main__":
    names = sys.argv[1:]
    main(names)
