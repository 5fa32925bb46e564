#!/usr/bin/env python3
"""Random scenes wider than the ctest generator, packed and checked, by hand.

    tools/stress_scenes.py SEED COUNT [--bin build/afpack] [--dir /tmp/afpack-stress] [--family touching|fine|extreme]

Domains: rectangles of aspect up to 8, circles, regular polygons, stars, C and L shapes,
annuli, boxes with up to 9 holes (circles, squares, triangles); scales 1e-3 to 1e3 and
offsets up to 1e6. Shapes: regular 3-12-gons (some jittered), random convex polygons,
ellipses, superellipses, rectangles of aspect up to 4, mixes of up to three; size ratios
up to 5. Every method; kernels filtered, exact and fast. Each scene is packed with
`afpack pack` and reported with its exit code, particles, density, certification and
room left. A line starts with FAIL where a filtered or exact packing is not certified,
a front form stopped before max_particles with room left, the density is outside (0, 1),
or there is no report (any error but "no particle fits in the domain" or, for the
heuristics, "placed none of the" polygons of their list: a mesh that cannot be built is one). Exit 1 if any line
failed. `--family touching`: MULTIPOLYGONs whose polygons touch at points, meshed (see
touching_scene). `--family fine`: boundaries finer than the particles (see fine_scene).
`--family extreme`: tight domains, corridors, sieves; needles and slivers (see extreme_scene).
"""
import json, math, os, random, subprocess, sys


def circle(cx, cy, r, k, ccw=True):
    pts = [(cx + r * math.cos(2 * math.pi * i / k), cy + r * math.sin(2 * math.pi * i / k)) for i in range(k)]
    return pts if ccw else pts[::-1]


def pick_method(R, s, methods, kernels, tilt, limits, front_limit):
    """The method, kernel, gravity (heuristics: tilted up to `tilt` radians), max_particles
    and seed of scene s."""
    s["method"] = R.choice(methods)
    s["kernel"] = R.choice(kernels)
    if s["method"] in ("gravity", "density"):
        a = R.uniform(-tilt, tilt)
        s["gravity"] = [math.sin(a), -math.cos(a)]
    s["max_particles"] = limits.get(s["method"], front_limit)
    s["seed"] = R.randint(1, 10**6)


def scene(R):
    sc = R.choice([1, 1, 1, 0.001, 0.05, 20, 1000])
    off = R.choice([(0, 0), (0, 0), (1e4, -3e3), (1e6, 1e6), (-250.5, 77.25)])
    T = lambda p: (off[0] + sc * p[0], off[1] + sc * p[1])
    kind = R.choice(["rect", "circle", "regular", "star", "C", "L", "annulus", "holes", "holes"])
    holes = []
    if kind == "rect":
        w = R.uniform(15, 40)
        h = max(6, w / R.choice([1, 2, 4, 8]) if R.random() < 0.5 else w * R.uniform(0.5, 1))
        outer = [(0, 0), (w, 0), (w, h), (0, h)]
    elif kind == "circle":
        outer = circle(0, 0, R.uniform(8, 20), R.choice([16, 48, 128]))
    elif kind == "regular":
        outer = circle(0, 0, R.uniform(10, 22), R.randint(3, 9))
    elif kind == "star":
        k, r = R.randint(5, 14), R.uniform(12, 22)
        outer = []
        for j in range(2 * k):
            rr = r if j % 2 == 0 else r * R.uniform(0.5, 0.8)
            outer.append((rr * math.cos(math.pi * j / k), rr * math.sin(math.pi * j / k)))
    elif kind == "C":
        r1 = R.uniform(14, 22); r0 = r1 * R.uniform(0.4, 0.6); a0 = R.uniform(0.3, 1.0); k = 40
        span = 2 * math.pi - 2 * a0
        outer = [(r1 * math.cos(a0 + span * j / k), r1 * math.sin(a0 + span * j / k)) for j in range(k + 1)]
        outer += [(r0 * math.cos(a0 + span * (k - j) / k), r0 * math.sin(a0 + span * (k - j) / k)) for j in range(k + 1)]
    elif kind == "L":
        a = R.uniform(20, 35); b = a * R.uniform(0.3, 0.6)
        outer = [(0, 0), (a, 0), (a, b), (b, b), (b, a), (0, a)]
    elif kind == "annulus":
        r1 = R.uniform(14, 22)
        outer = circle(0, 0, r1, 64)
        holes = [circle(0, 0, r1 * R.uniform(0.3, 0.6), R.choice([12, 64]), False)]
    else:
        w = R.uniform(25, 45)
        outer = [(0, 0), (w, 0), (w, w), (0, w)]
        cells = [(x, y) for x in range(1, 5) for y in range(1, 5)]
        R.shuffle(cells)
        for (x, y) in cells[:R.randint(1, 9)]:
            cx, cy = x * w / 5 + R.uniform(-1, 1), y * w / 5 + R.uniform(-1, 1)
            r = R.uniform(1.0, w / 14)
            hk = R.choice(["circle", "square", "tri"])
            if hk == "circle": holes.append(circle(cx, cy, r, R.choice([8, 24, 64]), False))
            elif hk == "square": holes.append([(cx - r, cy - r), (cx - r, cy + r), (cx + r, cy + r), (cx + r, cy - r)])
            else: holes.append(circle(cx, cy, r, 3, False))
    ring = lambda pts: "(" + ",".join("%.17g %.17g" % T(p) for p in pts + [pts[0]]) + ")"
    s = {"domain": {"wkt": "POLYGON(" + ",".join([ring(outer)] + [ring(h) for h in holes]) + ")"}}
    smin = sc * R.uniform(0.6, 1.4)
    smax = smin * R.choice([1, 1.2, 2, 3, 5])
    shapes = []
    for _ in range(R.randint(1, 3)):
        t = R.choice(["regular", "regular", "random_convex", "ellipse", "superellipse", "rectangle"])
        if t == "regular":
            k = R.randint(3, 12)
            sh = {"type": "regular", "vertices": k}
            if R.random() < 0.3: sh["jitter"] = R.uniform(0, min(10, 170 / k))
        elif t == "random_convex": sh = {"type": "random_convex", "min_vertices": 3, "max_vertices": R.randint(4, 10)}
        elif t == "ellipse": sh = {"type": "ellipse", "aspect": R.uniform(1.1, 3), "vertices": R.choice([12, 24])}
        elif t == "superellipse": sh = {"type": "superellipse", "aspect": R.uniform(1, 2), "m": R.uniform(2.5, 6), "vertices": 24}
        else: sh = {"type": "rectangle", "aspect": R.uniform(1, 4)}
        sh["fraction"] = R.uniform(0.2, 1)
        shapes.append(sh)
    s["particles"] = {"shapes": shapes, "size": {"distribution": "uniform", "min": smin, "max": smax},
                      "rotation": {"distribution": "uniform", "min": 0, "max": 360}}
    pick_method(R, s, ["closed", "closed", "open", "open", "gravity", "density"],
                ["filtered", "filtered", "filtered", "exact", "fast"], 0.6, {"density": 250, "gravity": 500}, 1500)
    return s


def touching_scene(R):
    """MULTIPOLYGONs whose polygons touch at points (two bugs of the mesh lived there):
    boxes meeting at a corner, a checkerboard, triangles on a box's corners, a hole
    touching its outer ring at a vertex; meshed at a weld of 1e-9, 1e-4 or 1e-2, with
    diffusion solved on the mesh."""
    w, h = R.uniform(8, 16), R.uniform(8, 16)
    kind = R.choice(["corner", "tri", "holetouch", "grid"])
    holes = {}
    if kind == "corner":
        regs = [[(0, 0), (w, 0), (w, h), (0, h)], [(w, h), (2 * w, h), (2 * w, 2 * h), (w, 2 * h)]]
    elif kind == "tri":
        regs = [[(0, 0), (w, 0), (w, h), (0, h)], [(w, 0), (2 * w, 0), (1.5 * w, 0.8 * h)],
                [(w, h), (1.6 * w, 1.1 * h), (w, 1.8 * h)]]
    elif kind == "grid":
        regs = [[(i * w, j * h), ((i + 1) * w, j * h), ((i + 1) * w, (j + 1) * h), (i * w, (j + 1) * h)]
                for i in range(3) for j in range(3) if (i + j) % 2 == 0]
    else:
        regs = [[(0, 0), (w, 0), (w, h), (0, h)]]
        holes[0] = [[(w, h / 2), (0.7 * w, 0.4 * h), (0.7 * w, 0.6 * h)]]
    ring = lambda pts: "(" + ",".join("%.17g %.17g" % p for p in pts + [pts[0]]) + ")"
    wkt = "MULTIPOLYGON(" + ",".join("(" + ",".join([ring(r)] + [ring(q) for q in holes.get(k, [])]) + ")"
                                     for k, r in enumerate(regs)) + ")"
    smin = R.uniform(0.3, 0.8)
    shape = R.choice([{"type": "regular", "vertices": R.randint(3, 9)},
                      {"type": "random_convex", "min_vertices": 3, "max_vertices": 8},
                      {"type": "rectangle", "aspect": R.uniform(1, 3)}])
    s = {"domain": {"wkt": wkt},
         "particles": {"shapes": [shape], "size": {"distribution": "uniform", "min": smin, "max": smin * R.choice([1.2, 2, 4])},
                       "rotation": {"distribution": "uniform", "min": 0, "max": 360}},
         "method": R.choice(["closed", "open", "gravity", "density"]), "kernel": R.choice(["filtered", "filtered", "exact"])}
    s["max_particles"] = 100 if s["method"] == "density" else 800
    s["seed"] = R.randint(1, 10**6)
    s["effects"] = [{"type": "diffusion", "conductivity": {"particle": 1, "void": 0.1}, "source": "1", "boundary": {"dirichlet": 0}}]
    s["outputs"] = ["particles.wkt", "mesh"]
    s["mesh"] = {"weld_tolerance": R.choice([1e-9, 1e-4, 1e-2])}
    return s


def fine_scene(R):
    """Boundaries finer than the particles, packed as their chords (domain/simplify.h):
    circles and ellipses of 2 000-20 000 vertices, wiggly and noisy rings (the noise below
    or above the chords' tolerance), boxes with fine round or star holes, two fine circles
    touching at a point; scales and offsets as scene(); half of them meshed with
    diffusion (the particles welded to the wall across the chords' departure)."""
    sc = R.choice([1, 1, 0.01, 100])
    off = R.choice([(0, 0), (0, 0), (3e4, -1e4)])
    T = lambda p: (off[0] + sc * p[0], off[1] + sc * p[1])
    kind = R.choice(["circle", "ellipse", "wiggly", "noisy", "holes", "touching"])
    k = R.choice([2000, 6000, 20000]) if kind in ("circle", "ellipse") else R.choice([1500, 4000])
    rad = R.uniform(12, 25)
    def ring_of(cx, cy, r, n, ccw, f=None, e=1.0):
        pts = []
        for i in range(n):
            t = 2 * math.pi * i / n
            rr = r * (1 + (f(t) if f else 0))
            pts.append((cx + rr * math.cos(t), cy + e * rr * math.sin(t)))
        return pts if ccw else pts[::-1]
    polys = []
    if kind == "circle": polys = [[ring_of(0, 0, rad, k, True)]]
    elif kind == "ellipse": polys = [[ring_of(0, 0, rad, k, True, e=R.uniform(0.3, 0.8))]]
    elif kind == "wiggly":
        a, f = R.uniform(0.001, 0.02), R.randint(5, 40)
        polys = [[ring_of(0, 0, rad, k, True, lambda t: a * math.sin(f * t))]]
    elif kind == "noisy":
        amp = R.choice([1e-6, 1e-5, 1e-4])
        polys = [[ring_of(0, 0, rad, k, True, lambda t: amp * (2 * R.random() - 1))]]
    elif kind == "holes":
        w = 2 * rad
        outer = [(0, 0), (w, 0), (w, w), (0, w)]
        hs = []
        for j in range(R.randint(1, 4)):
            cx, cy = w * (0.25 + 0.5 * (j % 2)), w * (0.25 + 0.5 * (j // 2))
            if R.random() < 0.5: hs.append(ring_of(cx, cy, w / 10, R.choice([500, 2000]), False))
            else:
                a = R.uniform(0.05, 0.2)
                hs.append(ring_of(cx, cy, w / 10, 2000, False, lambda t: a * math.sin(5 * t)))
        polys = [[outer] + hs]
    else:
        polys = [[ring_of(0, 0, rad, k, True)], [ring_of(2 * rad, 0, rad, k, True)]]
        # rotate the second so that the shared point (rad, 0) is not its vertex 0
        polys[1][0] = polys[1][0][k // 2 + 7:] + polys[1][0][:k // 2 + 7]
    ring = lambda pts: "(" + ",".join("%.17g %.17g" % T(p) for p in pts + [pts[0]]) + ")"
    wkt = "MULTIPOLYGON(" + ",".join("(" + ",".join(ring(r) for r in pl) + ")" for pl in polys) + ")"
    smin = sc * R.uniform(0.6, 1.4)
    t = R.choice(["regular", "rectangle", "random_convex", "ellipse"])
    sh = {"type": t}
    if t == "regular": sh["vertices"] = R.randint(3, 10)
    elif t == "rectangle": sh["aspect"] = R.uniform(1, 4)
    elif t == "random_convex": sh.update({"min_vertices": 3, "max_vertices": 8})
    else: sh.update({"aspect": R.uniform(1.1, 3), "vertices": 16})
    s = {"domain": {"wkt": wkt},
         "particles": {"shapes": [sh], "size": {"distribution": "uniform", "min": smin, "max": smin * R.choice([1, 1.5, 3])},
                       "rotation": {"distribution": "uniform", "min": 0, "max": 360}},
         "method": R.choice(["closed", "open", "gravity", "density"]), "kernel": R.choice(["filtered", "filtered", "exact", "fast"])}
    s["max_particles"] = {"density": 80, "gravity": 300}.get(s["method"], 1500)
    s["seed"] = R.randint(1, 10**6)
    if R.random() < 0.5 and s["kernel"] != "fast":
        s["effects"] = [{"type": "diffusion", "conductivity": {"particle": 1, "void": 0.1}, "source": "1", "boundary": {"dirichlet": 0}}]
        s["outputs"] = ["particles.wkt", "mesh"]
    return s


def extreme_scene(R):
    """Extremes of shape and room: domains hardly bigger than the particles (regular
    polygons of inradius 1-4 radii, boxes of 1.5-3 radii), zigzag corridors 2-5 radii
    wide, sieves (boxes with grids of square, round and triangular holes 2-5 radii apart),
    sharp stars, holes touching the outer ring and each other at vertices; needles
    (rectangles of aspect 4-12), ellipses of aspect 3-8, sliver triangles (angles of 1-9
    degrees), random point clouds, 3- to 40-gons, size ratios up to 10, gravity turned up
    to 70 degrees; offsets up to 2e5; 40 % meshed with diffusion (a sliver void between
    two corners a hair apart made the VEM matrix indefinite, twenty-second session)."""
    kind = R.choice(["tight", "corridor", "sieve", "spike", "touchhole", "tinybox"])
    holes = []
    if kind == "tight":
        outer = circle(0, 0, R.uniform(1.05, 4), R.choice([3, 4, 5, 6, 7, 32]))
    elif kind == "corridor":
        w, n, L = R.uniform(2.1, 5), R.randint(2, 5), R.uniform(8, 20)
        bot = [(i * L, (i % 2) * L * R.uniform(0.3, 0.9)) for i in range(n + 1)]
        outer = bot + [(x, y + w) for (x, y) in bot[::-1]]
    elif kind == "sieve":
        g, hs, m = R.uniform(2.2, 5), R.uniform(0.5, 3), R.randint(2, 5)
        W = m * (g + hs) + g
        outer = [(0, 0), (W, 0), (W, W), (0, W)]
        for i in range(m):
            for j in range(m):
                x0, y0 = g + i * (g + hs), g + j * (g + hs)
                if R.random() < 0.5: holes.append([(x0, y0), (x0, y0 + hs), (x0 + hs, y0 + hs), (x0 + hs, y0)])
                else: holes.append(circle(x0 + hs / 2, y0 + hs / 2, hs / 2, R.choice([3, 5, 16]), False))
    elif kind == "spike":
        k, r1 = R.randint(3, 9), R.uniform(8, 15)
        r0 = r1 * R.uniform(0.15, 0.4)
        outer = [((r1 if j % 2 == 0 else r0) * math.cos(math.pi * j / k), (r1 if j % 2 == 0 else r0) * math.sin(math.pi * j / k))
                 for j in range(2 * k)]
    elif kind == "touchhole":
        W = R.uniform(10, 20)
        outer = [(0, 0), (W, 0), (W, W), (0, W)]
        holes = [[(0.6 * W, 0.65 * W), (0.6 * W, 0.35 * W), (W, W / 2)], [(0.6 * W, 0.65 * W), (0.3 * W, 0.9 * W), (0.3 * W, 0.7 * W)]]
    else:
        a = R.uniform(1.5, 3)
        b = a * R.uniform(1, 6)
        outer = [(0, 0), (b, 0), (b, a), (0, a)]
    off = R.choice([(0, 0), (1e5, -2e5), (3.25, 7.5)])
    ring = lambda pts: "(" + ",".join("%.17g %.17g" % (off[0] + p[0], off[1] + p[1]) for p in pts + [pts[0]]) + ")"
    s = {"domain": {"wkt": "POLYGON(" + ",".join([ring(outer)] + [ring(h) for h in holes]) + ")"}}
    shapes = []
    for _ in range(R.randint(1, 3)):
        t = R.choice(["needle", "ellipse", "sliver", "regular", "random_convex", "cloud"])
        if t == "needle": sh = {"type": "rectangle", "aspect": R.uniform(4, 12)}
        elif t == "ellipse": sh = {"type": "ellipse", "aspect": R.uniform(3, 8), "vertices": R.choice([8, 16, 40])}
        elif t == "sliver": sh = {"type": "polygon", "points": [[0, 0], [1, 0], [R.uniform(0, 1), R.uniform(0.02, 0.15)]]}
        elif t == "regular": sh = {"type": "regular", "vertices": R.choice([3, 4, 5, 12, 40])}
        elif t == "random_convex": sh = {"type": "random_convex", "min_vertices": 3, "max_vertices": R.randint(3, 12)}
        else: sh = {"type": "polygon", "points": [[R.uniform(-1, 1), R.uniform(-1, 1)] for _ in range(R.randint(3, 9))]}
        sh["fraction"] = R.uniform(0.2, 1)
        shapes.append(sh)
    s["particles"] = {"shapes": shapes, "size": {"distribution": "uniform", "min": 1 / R.choice([1, 1.5, 3, 6, 10]), "max": 1}}
    pick_method(R, s, ["closed", "open", "gravity", "density"], ["filtered", "filtered", "exact"], 1.2,
                {"density": 150, "gravity": 400}, 3000)
    if R.random() < 0.4:
        s["effects"] = [{"type": "diffusion", "conductivity": {"particle": 1, "void": 0.1}, "source": "1", "boundary": {"dirichlet": 0}}]
        s["outputs"] = ["particles.wkt", "mesh"]
    return s


def main():
    args = sys.argv[1:]
    opt = {"--bin": "build/afpack", "--dir": "/tmp/afpack-stress", "--family": "default"}
    pos = []
    while args:
        a = args.pop(0)
        if a in opt and args: opt[a] = args.pop(0)
        else: pos.append(a)
    if len(pos) != 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    seed, count = int(pos[0]), int(pos[1])
    R = random.Random(seed)
    os.makedirs(opt["--dir"], exist_ok=True)
    failed = 0
    for i in range(count):
        s = {"touching": touching_scene, "fine": fine_scene, "extreme": extreme_scene}.get(opt["--family"], scene)(R)
        name = "s%d_%03d" % (seed, i)
        path = os.path.join(opt["--dir"], name + ".json")
        out = os.path.join(opt["--dir"], name)
        with open(path, "w") as f: json.dump(s, f)
        try:  # a hang is a failure of this scene, not the end of the run
            p = subprocess.run([opt["--bin"], "pack", path, "--out", out, "--quiet"], capture_output=True, text=True, timeout=300)
        except subprocess.TimeoutExpired:
            print("FAIL %s %s/%s timed out after 300 s" % (name, s["method"], s["kernel"]))
            failed += 1
            continue
        try:
            r = json.load(open(os.path.join(out, "report.json")))
        except Exception:
            # Clear errors, as they should be: nothing of the distribution fits, or none of
            # a heuristic's list (each polygon tried once, in its drawn orientation: a
            # short list in a tight domain).
            if p.returncode == 2 and ("no particle fits in the domain" in p.stderr or
                                      "heuristic placed none of the" in p.stderr):
                print("%s rc=2 %s/%s no particle fits" % (name, s["method"], s["kernel"]))
                continue
            print("FAIL %s rc=%d %s/%s no report: %s" % (name, p.returncode, s["method"], s["kernel"], p.stderr.strip()[-200:]))
            failed += 1
            continue
        bad = (s["kernel"] != "fast" and not r["certified"]) or not (0 < r["density"] < 1) or \
              (s["method"] in ("closed", "open") and r.get("room_left") and r["particles"] < s["max_particles"])
        failed += bad
        print("%s%s rc=%d %s/%s particles=%d density=%.3f certified=%s room_left=%s time=%.2f" % (
            "FAIL " if bad else "", name, p.returncode, s["method"], s["kernel"], r["particles"], r["density"],
            r["certified"], r.get("room_left"), r["time_s"]))
    print("%d scenes, %d failed" % (count, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
