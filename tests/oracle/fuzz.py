import json, random, sys
from gen import scene, DEF
rnd = random.Random(int(sys.argv[1]))
names=[]
for t in range(int(sys.argv[2])):
    if rnd.random() < 0.3:
        P = DEF
    else:
        L2 = rnd.uniform(0.5, 4); L1 = L2 + rnd.uniform(0.1, 4); d2 = L1 + rnd.uniform(0.1, 4); d1 = d2 + rnd.uniform(0.1, 10)
        dt = rnd.choice([0.1, 0.05, 0.2, 0.5, 1/3]); amax = 0.5
        a = rnd.choice([amax, rnd.uniform(0.01, amax)])
        k = a / (dt*dt)
        if k*dt*dt > 0.5: k = 0.5/(dt*dt) * 0.999
        P = {"first_action_distance": d1, "second_action_distance": d2, "first_rest_distance": L1,
             "second_rest_distance": L2, "stiffness": k, "interval": dt, "particle_radius": rnd.uniform(0.5, 5)}
    kind = rnd.choice(["scatter","pools","rows","coinc","mixed","dense"])
    s = rnd.randrange(10**6)
    p, br = scene(s, kind, P)
    # heavier brushing
    extra = scene(s+1, kind, P)[1]["samples"]
    br["samples"] += extra
    name = f"fz{sys.argv[1]}_{t}_{kind}"
    json.dump(p, open(f"scenes/{name}.json","w")); json.dump(br, open(f"scenes/{name}.brush.json","w"))
    names.append(name)
print(" ".join(names))
