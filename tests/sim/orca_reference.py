#!/usr/bin/env python3
"""An independent implementation of docs/model.md's ORCA method (section "Extension: ORCA, the field's
standard baseline (a third method)"), to check the C++ core against.

It shares no code with polywall: plain Python over each robot, every neighbour found by looking at all
robots, every edge by looking at all edges, the preferred velocity u_f + u_g summed with NumPy. Usage:

  orca_reference.py SCENARIO STEPS                    print the fallback count and the closest pair
  orca_reference.py SCENARIO STEPS --compare POLYWALL run `POLYWALL run --method orca` and compare every
                                                      saved position and the fallback's metrics
  ... --whole                                         the same over arrays, for a whole paper-scale run
  ... --save FRAMES.npy                               also save every frame
"""
import json
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from polywall_cli import run_polywall  # noqa: E402 (after the path it comes from)

# docs/model.md, "How exact": positions within 1e-9 over the first 300 steps anywhere.
POSITION_TOL = 1e-9
EPS = 1e-5  # RVO2's RVO_EPSILON, docs/model.md "Units, state, update"


def det(a, b):
    return a[0] * b[1] - a[1] * b[0]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1])


def scale(s, a):
    return (s * a[0], s * a[1])


def norm2(a):
    return a[0] * a[0] + a[1] * a[1]


def unit(a):
    inv = 1.0 / math.sqrt(norm2(a))
    return (a[0] * inv, a[1] * inv)


def perp(d):
    return (-d[1], d[0])


def left_of(a, b, c):
    return det(sub(a, c), sub(b, a))


def orca_defaults(sc):
    o = dict(sc.get("methods", {}).get("orca", {}))
    c, s = sc["control"], sc["swarm"]
    o.setdefault("time_horizon", 20.0)
    o.setdefault("time_horizon_obst", 20.0)
    o.setdefault("neighbor_dist", 2 * s["spacing"])
    o.setdefault("max_neighbors", 10)
    o.setdefault("max_speed", 2 * c["alpha"] * 2 * c["k_g"] * abs(c["x_goal"] - s["front_x"]))
    o.setdefault("radius", 1.1 * s["robot_radius"])
    return o


def polygons(sc):
    """Every polygon's vertices counter-clockwise, each vertex with its point, next, previous, direction and
    whether it is convex, numbered globally; and the circles as (centre, radius), in file order."""
    verts, circles = [], []
    for ob in sc["obstacles"]:
        if ob["type"] == "circle":
            circles.append((tuple(ob["center"]), ob["radius"]))
            continue
        v = [tuple(map(float, x)) for x in ob["vertices"]]
        if sum(det(v[k], v[(k + 1) % len(v)]) for k in range(len(v))) < 0:
            v = v[::-1]
        base, n = len(verts), len(v)
        for k in range(n):
            verts.append({"P": v[k], "next": base + (k + 1) % n, "prev": base + (k - 1) % n})
        for k in range(n):
            g = verts[base + k]
            g["D"] = unit(sub(verts[g["next"]]["P"], g["P"]))
            g["convex"] = left_of(verts[g["prev"]]["P"], g["P"], verts[g["next"]]["P"]) >= 0
    return verts, circles


def edge_lines(p, v, verts, o, lines):
    r, tau = o["radius"], o["time_horizon_obst"]
    rng = tau * o["max_speed"] + r
    found = []
    for g, G in enumerate(verts):
        a, b = G["P"], verts[G["next"]]["P"]
        if not left_of(a, b, p) < 0:
            continue
        e = sub(b, a)
        t = dot(sub(p, a), e) / norm2(e)
        d2 = norm2(sub(p, a)) if t < 0 else norm2(sub(p, b)) if t > 1 else norm2(sub(p, add(a, scale(t, e))))
        if d2 < rng * rng:
            found.append((d2, g))
    ir = 1.0 / tau
    for _, g in sorted(found):
        o1, o2 = g, verts[g]["next"]
        a1, a2 = sub(verts[o1]["P"], p), sub(verts[o2]["P"], p)
        if any(det(sub(scale(ir, a1), q), d) - ir * r >= -EPS and det(sub(scale(ir, a2), q), d) - ir * r >= -EPS
               for q, d in lines):
            continue
        d1sq, d2sq, rr = norm2(a1), norm2(a2), r * r
        e = sub(verts[o2]["P"], verts[o1]["P"])
        s = dot(scale(-1.0, a1), e) / norm2(e)
        dl2 = norm2(sub(scale(-1.0, a1), scale(s, e)))
        cv = lambda k: verts[k]["convex"]  # noqa: E731
        D = lambda k: verts[k]["D"]  # noqa: E731
        if s < 0 and d1sq <= rr:
            if cv(o1):
                lines.append(((0.0, 0.0), unit(perp(a1))))
            continue
        if s > 1 and d2sq <= rr:
            if cv(o2) and det(a2, D(o2)) >= 0:
                lines.append(((0.0, 0.0), unit(perp(a2))))
            continue
        if 0 <= s <= 1 and dl2 <= rr:
            lines.append(((0.0, 0.0), scale(-1.0, D(o1))))
            continue

        def legs(a, asq):
            leg = math.sqrt(asq - rr)
            inv = 1.0 / asq
            return ((a[0] * leg - a[1] * r) * inv, (a[0] * r + a[1] * leg) * inv), \
                   ((a[0] * leg + a[1] * r) * inv, (-a[0] * r + a[1] * leg) * inv)

        if s < 0 and dl2 <= rr:
            if not cv(o1):
                continue
            o2 = o1
            left, right = legs(a1, d1sq)
        elif s > 1 and dl2 <= rr:
            if not cv(o2):
                continue
            o1 = o2
            left, right = legs(a2, d2sq)
        else:
            left = legs(a1, d1sq)[0] if cv(o1) else scale(-1.0, D(o1))
            right = legs(a2, d2sq)[1] if cv(o2) else D(o1)
        lf = rf = False
        back = scale(-1.0, D(verts[o1]["prev"]))
        if cv(o1) and det(left, back) >= 0:
            left, lf = back, True
        if cv(o2) and det(right, D(o2)) <= 0:
            right, rf = D(o2), True
        lc, rc = scale(ir, sub(verts[o1]["P"], p)), scale(ir, sub(verts[o2]["P"], p))
        w = sub(rc, lc)
        same = o1 == o2
        t = 0.5 if same else dot(sub(v, lc), w) / norm2(w)
        tl, tr = dot(sub(v, lc), left), dot(sub(v, rc), right)
        rir = r * ir
        if (t < 0 and tl < 0) or (same and tl < 0 and tr < 0):
            u = unit(sub(v, lc))
            lines.append((add(lc, scale(rir, u)), (u[1], -u[0])))
            continue
        if t > 1 and tr < 0:
            u = unit(sub(v, rc))
            lines.append((add(rc, scale(rir, u)), (u[1], -u[0])))
            continue
        inf = math.inf
        dc = inf if (t < 0 or t > 1 or same) else norm2(sub(v, add(lc, scale(t, w))))
        dl = inf if tl < 0 else norm2(sub(v, add(lc, scale(tl, left))))
        dr = inf if tr < 0 else norm2(sub(v, add(rc, scale(tr, right))))
        if dc <= dl and dc <= dr:
            d = scale(-1.0, D(o1))
            lines.append((add(lc, scale(rir, perp(d))), d))
        elif dl <= dr:
            if not lf:
                lines.append((add(lc, scale(rir, perp(left))), left))
        elif not rf:
            d = scale(-1.0, right)
            lines.append((add(rc, scale(rir, perp(d))), d))


def pair_line(v, a, b, R, iT, f):
    asq, RR = norm2(a), R * R
    if asq > RR:
        w = sub(b, scale(iT, a))
        wsq, wa = norm2(w), dot(w, a)
        if wa < 0 and wa * wa > RR * wsq:
            wl = math.sqrt(wsq)
            n = scale(1.0 / wl, w)
            d, u = (n[1], -n[0]), scale(R * iT - wl, n)
        else:
            leg = math.sqrt(asq - RR)
            inv = 1.0 / asq
            if det(a, w) > 0:
                d = ((a[0] * leg - a[1] * R) * inv, (a[0] * R + a[1] * leg) * inv)
            else:
                d = (-((a[0] * leg + a[1] * R) * inv), -((-a[0] * R + a[1] * leg) * inv))
            u = sub(scale(dot(b, d), d), b)
    else:
        w = sub(b, a)
        wl = math.sqrt(norm2(w))
        n = scale(1.0 / wl, w)
        d, u = (n[1], -n[0]), scale(R - wl, n)
    return (add(v, scale(f, u)), d)


def lp1(lines, n, M, opt, direction):
    q, d = lines[n]
    c = dot(q, d)
    disc = c * c + M * M - norm2(q)
    if disc < 0:
        return None
    sq = math.sqrt(disc)
    tl, tr = -c - sq, -c + sq
    for qm, dm in lines[:n]:
        den, num = det(d, dm), det(dm, sub(q, qm))
        if abs(den) <= EPS:
            if num < 0:
                return None
            continue
        t = num / den
        if den >= 0:
            tr = min(tr, t)
        else:
            tl = max(tl, t)
        if tl > tr:
            return None
    if direction:
        return add(q, scale(tr if dot(opt, d) > 0 else tl, d))
    t = dot(d, sub(opt, q))
    return add(q, scale(min(max(t, tl), tr), d))


def lp2(lines, M, opt, direction):
    if direction:
        x = scale(M, opt)
    elif norm2(opt) > M * M:
        x = scale(M, unit(opt))
    else:
        x = opt
    for n, (q, d) in enumerate(lines):
        if det(d, sub(q, x)) > 0:
            y = lp1(lines, n, M, opt, direction)
            if y is None:
                return n, x
            x = y
    return len(lines), x


def lp3(lines, n_obst, n_fail, M, x):
    dist = 0.0
    for n in range(n_fail, len(lines)):
        q, d = lines[n]
        if not det(d, sub(q, x)) > dist:
            continue
        proj = list(lines[:n_obst])
        for qm, dm in lines[n_obst:n]:
            D = det(d, dm)
            if abs(D) <= EPS:
                if dot(d, dm) > 0:
                    continue
                pt = scale(0.5, add(q, qm))
            else:
                pt = add(q, scale(det(dm, sub(q, qm)) / D, d))
            proj.append((pt, unit(sub(dm, d))))
        count, y = lp2(proj, M, perp(d), True)
        if count == len(proj):
            x = y
        dist = det(d, sub(q, x))
    return x


def preferred(sc, p, edges, xg):
    c, d = sc["control"], sc["swarm"]["spacing"]
    u = np.zeros_like(p)
    for i, j, off in edges:  # per robot in R, L, F, B order: the sum differs from polywall's by rounding only
        D = p[i] - p[j]
        dist = math.sqrt(D @ D)
        w = math.exp(-abs(dist - d)) if c.get("weights", "exponential") == "exponential" else 1.0
        u[i] += (-c["epsilon"] * (w * (dist <= c["sensor_range"]))) * (D - np.array(off))
    u[:, 0] += -c["alpha"] * 2 * c["k_g"] * (p[:, 0] - xg)
    return u


def lattice(sc):
    m, n, d = sc["swarm"]["rows"], sc["swarm"]["cols"], sc["swarm"]["spacing"]
    p, edges = [], []
    for i in range(m * n):
        c, r = i // m + 1, i % m + 1
        p.append((sc["swarm"]["front_x"] - (c - 1) * d, sc["swarm"]["bottom_y"] + (r - 1) * d))
        for ok, cc, rr, off in ((r > 1, c, r - 1, (0, d)), (r < m, c, r + 1, (0, -d)),
                                (c > 1, c - 1, r, (-d, 0)), (c < n, c + 1, r, (d, 0))):
            if ok:
                edges.append((i, (cc - 1) * m + rr - 1, off))
    xg = np.array([sc["control"]["x_goal"] - (i // m) * d for i in range(m * n)])
    return np.array(p, float), edges, xg


def obstacle_lines(pi, vi, verts, circles, o):
    """A robot's obstacle lines: its polygons' edges, then the circles within reach nearest first."""
    M, r = o["max_speed"], o["radius"]
    rng = o["time_horizon_obst"] * M + r
    lines = []
    edge_lines(pi, vi, verts, o, lines)
    near = sorted((math.sqrt(norm2(sub(c, pi))) - R, k) for k, (c, R) in enumerate(circles))
    for s, k in near:
        if s < rng:
            c, R = circles[k]
            lines.append(pair_line(vi, sub(c, pi), vi, R + r, 1.0 / o["time_horizon_obst"], 1.0))
    return lines


def solve(lines, n_obst, M, pref):
    """LP2 from the preferred velocity, LP3 when it fails: (velocity, 1 if LP3 ran, the largest violation
    of a robot line LP3 accepted)."""
    n_fail, x = lp2(lines, M, pref, False)
    if n_fail == len(lines):
        return x, 0, 0.0
    x = lp3(lines, n_obst, n_fail, M, x)
    return x, 1, max([0.0] + [det(d, sub(q, x)) for q, d in lines[n_obst:]])


def simulate(sc, steps):
    o = orca_defaults(sc)
    verts, circles = polygons(sc)
    p, edges, xg = lattice(sc)
    v = np.zeros_like(p)
    N = len(p)
    frames = [p.copy()]
    fallback, worst = 0, 0.0
    M, r = o["max_speed"], o["radius"]
    for _ in range(steps):
        pref = preferred(sc, p, edges, xg)
        new = np.zeros_like(p)
        for i in range(N):
            pi, vi = tuple(p[i]), tuple(v[i])
            lines = obstacle_lines(pi, vi, verts, circles, o)
            n_obst = len(lines)
            cand = sorted((norm2(sub(tuple(p[j]), pi)), j) for j in range(N) if j != i)
            kept = [(d2, j) for d2, j in cand if d2 < o["neighbor_dist"] ** 2][: o["max_neighbors"]]
            for _, j in kept:
                lines.append(pair_line(vi, sub(tuple(p[j]), pi), sub(vi, tuple(v[j])), r + r,
                                       1.0 / o["time_horizon"], 0.5))
            new[i], fell_back, violation = solve(lines, n_obst, M, tuple(pref[i]))
            fallback += fell_back
            worst = max(worst, violation)
        v = new
        p = p + v
        frames.append(p.copy())
    return np.array(frames), fallback, worst


def pair_lines_vec(v, a, b, R, iT, f):
    """pair_line over arrays of pairs (rows), the same arithmetic element by element."""
    ax, ay, bx, by = a[:, 0], a[:, 1], b[:, 0], b[:, 1]
    asq, RR = ax * ax + ay * ay, R * R
    with np.errstate(invalid="ignore", divide="ignore"):
        wx, wy = bx - iT * ax, by - iT * ay
        wsq, wa = wx * wx + wy * wy, wx * ax + wy * ay
        cut = (asq > RR) & (wa < 0) & (wa * wa > RR * wsq)
        leg_case = (asq > RR) & ~cut
        wl = np.sqrt(wsq)
        nx, ny = wx * (1.0 / wl), wy * (1.0 / wl)
        leg = np.sqrt(asq - RR)
        inv = 1.0 / asq
        left = ax * wy - ay * wx > 0
        lx = np.where(left, (ax * leg - ay * R) * inv, -((ax * leg + ay * R) * inv))
        ly = np.where(left, (ax * R + ay * leg) * inv, -((-ax * R + ay * leg) * inv))
        bd = bx * lx + by * ly
        ox, oy = bx - ax, by - ay  # overlapping: w = b - a
        ol = np.sqrt(ox * ox + oy * oy)
        mx, my = ox * (1.0 / ol), oy * (1.0 / ol)
    dx = np.where(cut, ny, np.where(leg_case, lx, my))
    dy = np.where(cut, -nx, np.where(leg_case, ly, -mx))
    ux = np.where(cut, (R * iT - wl) * nx, np.where(leg_case, bd * lx - bx, (R - ol) * mx))
    uy = np.where(cut, (R * iT - wl) * ny, np.where(leg_case, bd * ly - by, (R - ol) * my))
    return np.stack([v[:, 0] + f * ux, v[:, 1] + f * uy], 1), np.stack([dx, dy], 1)


def simulate_whole(sc, steps):
    """simulate() for a whole paper-scale run: the same rules, with the robots' distances, their pair
    lines and the preferred input computed over arrays. Each robot's obstacle lines and its programs stay
    the scalar functions above, run only for robots with an obstacle in reach or a line the preferred
    velocity breaks (LP2 returns the start point untouched for the others). Returns what simulate() does."""
    o = orca_defaults(sc)
    verts, circles = polygons(sc)
    p, edges, xg = lattice(sc)
    c, d = sc["control"], sc["swarm"]["spacing"]
    ei = np.array([e[0] for e in edges])
    ej = np.array([e[1] for e in edges])
    eoff = np.array([e[2] for e in edges], float)
    exponential = c.get("weights", "exponential") == "exponential"
    v = np.zeros_like(p)
    N = len(p)
    frames = [p.copy()]
    fallback, worst = 0, 0.0
    M, r, maxn = o["max_speed"], o["radius"], o["max_neighbors"]
    rng = o["time_horizon_obst"] * M + r
    nd2 = o["neighbor_dist"] ** 2
    # Robots farther than reach from every obstacle's box (with a margin) have no obstacle line.
    boxes = [(np.min(np.array(ob["vertices"], float), 0), np.max(np.array(ob["vertices"], float), 0))
             for ob in sc["obstacles"] if ob["type"] != "circle"]
    boxes += [(np.array(cc) - R, np.array(cc) + R) for cc, R in circles]
    for _ in range(steps):
        D = p[ei] - p[ej]
        dist = np.sqrt(D[:, 0] * D[:, 0] + D[:, 1] * D[:, 1])
        w = np.exp(-np.abs(dist - d)) if exponential else np.ones_like(dist)
        terms = (-c["epsilon"] * (w * (dist <= c["sensor_range"])))[:, None] * (D - eoff)
        pref = np.zeros_like(p)
        np.add.at(pref, ei, terms)  # in the edges' order, as preferred() sums them
        pref[:, 0] += -c["alpha"] * 2 * c["k_g"] * (p[:, 0] - xg)
        # Neighbours: every pair within neighbor_dist, each robot's sorted by (d2, j), the first maxn.
        gx = p[None, :, 0] - p[:, None, 0]
        gy = p[None, :, 1] - p[:, None, 1]
        d2 = gx * gx + gy * gy
        np.fill_diagonal(d2, np.inf)
        ii, jj = np.nonzero(d2 < nd2)
        dd = d2[ii, jj]
        order = np.lexsort((jj, dd, ii))
        ii, jj = ii[order], jj[order]
        first = np.searchsorted(ii, np.arange(N + 1))
        keep = np.arange(len(ii)) - first[ii] < maxn
        ii, jj = ii[keep], jj[keep]
        first = np.searchsorted(ii, np.arange(N + 1))
        q, dl = pair_lines_vec(v[ii], p[jj] - p[ii], v[ii] - v[jj], r + r, 1.0 / o["time_horizon"], 0.5)
        # LP2's start point, and whether any robot line breaks it.
        o2 = pref[:, 0] ** 2 + pref[:, 1] ** 2
        with np.errstate(invalid="ignore", divide="ignore"):
            inv = 1.0 / np.sqrt(o2)
        big = o2 > M * M
        x0 = np.where(big[:, None], pref * inv[:, None] * M, pref)
        broken = dl[:, 0] * (q[:, 1] - x0[ii, 1]) - dl[:, 1] * (q[:, 0] - x0[ii, 0]) > 0
        scalar = np.zeros(N, bool)
        scalar[ii[broken]] = True
        for lo, hi in boxes:
            out = np.maximum(np.maximum(lo - p, p - hi), 0)
            scalar |= out[:, 0] ** 2 + out[:, 1] ** 2 < (rng * 1.01) ** 2
        new = x0.copy()
        for i in np.nonzero(scalar)[0]:
            pi, vi = tuple(p[i]), tuple(v[i])
            lines = obstacle_lines(pi, vi, verts, circles, o)
            n_obst = len(lines)
            lines += [(tuple(q[t]), tuple(dl[t])) for t in range(first[i], first[i + 1])]
            new[i], fell_back, violation = solve(lines, n_obst, M, tuple(pref[i]))
            fallback += fell_back
            worst = max(worst, violation)
        v = new
        p = p + v
        frames.append(p.copy())
    return np.array(frames), fallback, worst


def main():
    scenario, steps = sys.argv[1], int(sys.argv[2])
    sc = json.load(open(scenario))
    frames, fallback, worst = (simulate_whole if "--whole" in sys.argv else simulate)(sc, steps)
    print(f"orca: {fallback} robot-steps through LP3, largest robot-line violation {worst!r}")
    if "--save" in sys.argv:  # every frame, for measuring a whole run by metric
        np.save(sys.argv[sys.argv.index("--save") + 1], frames)
    if "--compare" in sys.argv:
        exe = sys.argv[sys.argv.index("--compare") + 1]
        with tempfile.TemporaryDirectory() as out:
            code, _, err = run_polywall(exe, "run", scenario, "--method", "orca", "--steps", steps, "--out", out,
                                        "--quiet")
            if code != 0:
                sys.exit(f"FAIL: polywall run exited {code}:\n{err}")
            theirs = np.load(os.path.join(out, "orca", "trajectory.npy"))
            metrics = json.load(open(os.path.join(out, "orca", "metrics.json")))
        if theirs.shape != frames.shape:
            sys.exit(f"FAIL: polywall saved {theirs.shape}, this model {frames.shape}")
        gap = np.abs(theirs - frames).max()
        print(f"largest position difference over {steps} steps: {gap:.3e}")
        if gap > POSITION_TOL:
            sys.exit(f"FAIL: positions differ by {gap:.3e} > {POSITION_TOL}")
        if metrics["orca"]["fallback_steps"] != fallback:
            sys.exit(f"FAIL: polywall counts {metrics['orca']['fallback_steps']} LP3 robot-steps, this model "
                     f"{fallback}")
        if abs(metrics["orca"]["max_penetration"] - worst) > POSITION_TOL:
            sys.exit(f"FAIL: polywall's largest violation {metrics['orca']['max_penetration']} vs {worst}")
        print("ok")


if __name__ == "__main__":
    main()
