#!/usr/bin/env python3
"""An independent NumPy implementation of docs/model.md, to check the C++ core against.

It shares no code with polywall: all-pairs repulsion, per-edge polygon distance and an even-odd inside
test, written straight from docs/model.md; with control.safety on, the safety filter, its QP solved by
enumerating its candidate points. Usage:

  reference_model.py SCENARIO METHOD STEPS           print the minimum wall clearance and where
  reference_model.py SCENARIO METHOD STEPS --compare POLYWALL
                                                    run `POLYWALL run` and compare final positions
"""
import json
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from polywall_cli import run_polywall  # noqa: E402 (after the path it comes from)

# docs/model.md: the grid sum must match the exact sum within 1e-9 in positions over a whole run.
POSITION_TOL = 1e-9


def lattice(sc):
    m, n, d = sc["swarm"]["rows"], sc["swarm"]["cols"], sc["swarm"]["spacing"]
    ids = np.arange(1, m * n + 1)
    col, row = (ids - 1) // m + 1, (ids - 1) % m + 1
    p = np.stack([sc["swarm"]["front_x"] - (col - 1) * d, sc["swarm"]["bottom_y"] + (row - 1) * d], 1)
    edges = []  # (i, j, d_j): robot i, neighbour j, offset d_j of docs/model.md
    for i in range(m * n):
        c, r = col[i], row[i]
        for ok, cc, rr, off in ((r > 1, c, r - 1, (0, d)), (r < m, c, r + 1, (0, -d)),
                                (c > 1, c - 1, r, (-d, 0)), (c < n, c + 1, r, (d, 0))):
            if ok:
                edges.append((i, (cc - 1) * m + rr - 1, off))
    xg = sc["control"]["x_goal"] - (col - 1) * d
    return p.astype(float), edges, xg


def signed_distance(p, ob):
    if ob["type"] == "circle":
        v = p - np.array(ob["center"])
        length = np.linalg.norm(v, axis=1)
        return length - ob["radius"], v / length[:, None]
    verts = np.array(ob["vertices"], float)
    best, near = np.full(len(p), np.inf), np.zeros_like(p)
    inside = np.zeros(len(p), bool)
    for k in range(len(verts)):
        a, b = verts[k], verts[(k + 1) % len(verts)]
        e = b - a
        t = np.clip(((p - a) @ e) / (e @ e), 0, 1)
        q = a + t[:, None] * e
        dist = np.linalg.norm(p - q, axis=1)
        closer = dist < best
        best, near[closer] = np.where(closer, dist, best), q[closer]
        if a[1] != b[1]:
            crosses = (a[1] > p[:, 1]) != (b[1] > p[:, 1])
            inside ^= crosses & (p[:, 0] < a[0] + (p[:, 1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
    s = np.where(inside, -best, best)
    n = np.where(inside[:, None], near - p, p - near) / best[:, None]
    return s, n


def centre_and_size(ob):
    # The scenario format's defaults: a polygon's area centroid, and its mean centre-vertex distance.
    if ob["type"] == "circle":
        return np.array(ob["center"], float), ob.get("size", ob["radius"])
    v = np.array(ob["vertices"], float)
    w = v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]
    c = np.array(ob["center"], float) if "center" in ob else (w[:, None] * (v + np.roll(v, -1, 0))).sum(0) / (3 * w.sum())
    return c, ob.get("size", np.linalg.norm(v - c, axis=1).mean())


def potential(p, ob, pot, alpha, r):
    c, size = centre_and_size(ob)
    v = c - p
    theta = np.arctan2(np.abs(v[:, 1]), v[:, 0])
    delta = np.abs(pot.get("theta_s", np.pi / 2) - theta)
    sigma = pot["k_sigma"] * size / r * delta
    a, b = pot["sigma_o"] + sigma, pot["sigma_o"] - sigma
    dx, dy = p[:, 0] - c[0], p[:, 1] - c[1]
    ok = np.abs(b) >= 1e-12
    b = np.where(ok, b, 1.0)
    V = pot["k_o"] * np.exp(pot["k_theta"] * delta) * np.exp(-(dx / a) ** 2 - (dy / b) ** 2)
    return np.where(ok[:, None], alpha * V[:, None] * np.stack([2 * dx / a**2, 2 * dy / b**2], 1), 0)


# ---- The safety filter (docs/model.md, "Extension: a safety filter") ----
# The QP is solved by enumeration, not incrementally as polywall does: the optimum of a strictly convex
# objective over half-planes is u_nom itself, its projection onto one row's line, or the vertex of two
# rows' lines; the nearest of those that holds every row is it.
SAFETY_DEFAULTS = {"gamma": 0.3, "pair_margin": 2.2, "wall_margin": 1.2}  # margins in units of r
FEASIBLE_TOL = 1e-12


def safety_def(sc):
    f = sc["control"].get("safety", "none")
    if f == "none" or f.get("filter") == "none":
        return None
    r, d = sc["swarm"]["robot_radius"], sc["swarm"]["spacing"]
    out = {"gamma": f.get("gamma", 0.3), "pair_margin": f.get("pair_margin", 2.2 * r),
           "wall_margin": f.get("wall_margin", 1.2 * r), "pair_range": f.get("pair_range", d),
           "wall_range": f.get("wall_range", d)}
    out["max_step"] = f.get("max_step", min((out["pair_range"] - out["pair_margin"]) / 2,
                                            out["wall_range"] - out["wall_margin"]))
    return out


def safety_rows(p, i, sc, f):
    """Robot i's rows (A, b), A . u >= b: walls, the speed octagon, pairs, as docs/model.md lists them."""
    A, b = [], []
    for ob in sc["obstacles"]:
        if ob["type"] == "circle":
            v = p[i] - np.array(ob["center"], float)
            s = np.linalg.norm(v) - ob["radius"]
            if 0 <= s < f["wall_range"]:
                A.append(v / np.linalg.norm(v))
                b.append(-f["gamma"] * max(s - f["wall_margin"], 0))
            continue
        if signed_distance(p[i:i + 1], ob)[0][0] < 0:
            continue
        verts = np.array(ob["vertices"], float)
        for k in range(len(verts)):
            a0, e = verts[k], verts[(k + 1) % len(verts)] - verts[k]
            q = a0 + np.clip((p[i] - a0) @ e / (e @ e), 0, 1) * e
            dist = np.linalg.norm(p[i] - q)
            if 0 < dist < f["wall_range"]:
                A.append((p[i] - q) / dist)
                b.append(-f["gamma"] * max(dist - f["wall_margin"], 0))
    for q in range(8):
        A.append(-np.array([np.cos(q * np.pi / 4), np.sin(q * np.pi / 4)]))
        b.append(-f["max_step"] * np.cos(np.pi / 8))
    for j in range(len(p)):
        dij = p[i] - p[j]
        if j != i and np.linalg.norm(dij) < f["pair_range"]:
            A.append(2 * dij)
            b.append(-(f["gamma"] / 2) * max(dij @ dij - f["pair_margin"] ** 2, 0))
    return np.array(A), np.array(b)


def safety_solve(A, b, v):
    cands = [v]
    n2 = (A**2).sum(1)
    cands += list(v + ((b - A @ v) / n2)[:, None] * A)
    for k in range(len(A)):
        for j in range(k + 1, len(A)):
            M = np.array([A[k], A[j]])
            if abs(np.linalg.det(M)) > 1e-14 * np.sqrt(n2[k] * n2[j]):
                cands.append(np.linalg.solve(M, [b[k], b[j]]))
    cands = np.array(cands)
    scale = np.sqrt(n2)[None, :] * np.maximum(1, np.linalg.norm(cands, axis=1))[:, None]
    ok = ((cands @ A.T) - b[None, :] >= -FEASIBLE_TOL * scale).all(1)
    cost = np.where(ok, ((cands - v) ** 2).sum(1), np.inf)
    return cands[np.argmin(cost)]


def safety_filter(p, u, sc, f):
    return np.array([safety_solve(*safety_rows(p, i, sc, f), u[i]) for i in range(len(p))])


def simulate(sc, method, steps):
    c, d, r = sc["control"], sc["swarm"]["spacing"], sc["swarm"]["robot_radius"]
    p, edges, xg = lattice(sc)
    I = np.array([e[0] for e in edges], int)
    J = np.array([e[1] for e in edges], int)
    O = np.array([e[2] for e in edges], float).reshape(-1, 2)
    safety = safety_def(sc)
    largest_correction = 0.0  # of |u - u_nom|, with the filter on
    worst = (np.inf, -1, -1)
    grazes = []  # (step, robot id) of every robot-step with s < r
    for k in range(steps + 1):
        u = np.zeros_like(p)
        D = p[I] - p[J]
        dist = np.linalg.norm(D, axis=1)
        w = np.exp(-np.abs(dist - d)) if c.get("weights", "exponential") == "exponential" else np.ones_like(dist)
        np.add.at(u, I, -c["epsilon"] * (w * (dist <= c["sensor_range"]))[:, None] * (D - O))
        u[:, 0] += -c["alpha"] * 2 * c["k_g"] * (p[:, 0] - xg)
        diff = p[:, None, :] - p[None, :, :]
        d2 = (diff**2).sum(-1)
        kernel = np.exp(-d2 / c["sigma_c"] ** 2) * (d2 <= c["sensor_range"] ** 2)
        np.fill_diagonal(kernel, 0)
        u += c["alpha"] * 2 * c["k_c"] / c["sigma_c"] ** 2 * (kernel[:, :, None] * diff).sum(1)
        nearest = np.full(len(p), np.inf)
        for ob in sc["obstacles"]:
            s, n = signed_distance(p, ob)
            nearest = np.minimum(nearest, s)
            if method == "polygon_wall":
                W = sc["methods"]["polygon_wall"]
                u += np.where((s < W["H"])[:, None], W["k_w"] * (W["H"] - s)[:, None] * n, 0)
            else:
                u += potential(p, ob, sc["methods"]["potential"], c["alpha"], r)
        if len(sc["obstacles"]) and nearest.min() < worst[0]:
            worst = (nearest.min(), k, int(nearest.argmin()) + 1)
        grazes += [(k, int(i) + 1) for i in np.flatnonzero(nearest < r)]
        if k == steps:
            return p, worst, grazes, largest_correction
        if safety:
            filtered = safety_filter(p, u, sc, safety)
            largest_correction = max(largest_correction, np.linalg.norm(filtered - u, axis=1).max())
            u = filtered
        p = p + u


def main():
    scenario, method, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
    sc = json.load(open(scenario))
    final, (clearance, step, robot), grazes, largest_correction = simulate(sc, method, steps)
    print(f"{method}: minimum wall clearance {clearance!r} at step {step}, robot {robot}")
    print(f"robot-steps closer than r to a wall: {len(grazes)}, robots {sorted({i for _, i in grazes})}")
    if "--compare" in sys.argv:
        exe = sys.argv[sys.argv.index("--compare") + 1]
        with tempfile.TemporaryDirectory() as out:
            code, _, err = run_polywall(exe, "run", scenario, "--method", method, "--steps", steps, "--out", out,
                                        "--quiet")
            if code != 0:
                sys.exit(f"FAIL: polywall run exited {code}:\n{err}")
            theirs = np.load(os.path.join(out, method, "trajectory.npy"))[-1]
            metrics = json.load(open(os.path.join(out, method, "metrics.json")))
        gap = np.abs(theirs - final).max()
        print(f"largest position difference after {steps} steps: {gap:.3e}")
        if gap > POSITION_TOL:
            sys.exit(f"FAIL: positions differ by {gap:.3e} > {POSITION_TOL}")
        if len(sc["obstacles"]) and abs(metrics["robot_obstacle"]["min_distance"] - clearance) > POSITION_TOL:
            sys.exit(f"FAIL: polywall's clearance {metrics['robot_obstacle']['min_distance']} vs {clearance}")
        counted = (metrics["robot_obstacle"]["collision_robot_steps"], metrics["robot_obstacle"]["collision_robots"])
        if len(sc["obstacles"]) and counted != (len(grazes), len({i for _, i in grazes})):
            sys.exit(f"FAIL: polywall counts {counted} wall-collision robot-steps and robots, this model "
                     f"{len(grazes), len({i for _, i in grazes})}")
        if safety_def(sc):
            theirs = metrics["safety"]["correction_max"]
            print(f"largest filter correction {largest_correction!r}, polywall's {theirs!r}")
            if abs(theirs - largest_correction) > POSITION_TOL:
                sys.exit(f"FAIL: polywall's largest correction {theirs} vs {largest_correction}")
        print("ok")


if __name__ == "__main__":
    main()
