#!/usr/bin/env python3
"""An independent NumPy implementation of ../shared/MODEL.md, to check the C++ core against.

It shares no code with polywall: all-pairs repulsion, per-edge polygon distance and an even-odd inside
test, written straight from MODEL.md. Usage:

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

# MODEL.md: the grid sum must match the exact sum within 1e-9 in positions over a whole run.
POSITION_TOL = 1e-9


def lattice(sc):
    m, n, d = sc["swarm"]["rows"], sc["swarm"]["cols"], sc["swarm"]["spacing"]
    ids = np.arange(1, m * n + 1)
    col, row = (ids - 1) // m + 1, (ids - 1) % m + 1
    p = np.stack([sc["swarm"]["front_x"] - (col - 1) * d, sc["swarm"]["bottom_y"] + (row - 1) * d], 1)
    edges = []  # (i, j, d_j): robot i, neighbour j, offset d_j of MODEL.md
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


def simulate(sc, method, steps):
    c, d, r = sc["control"], sc["swarm"]["spacing"], sc["swarm"]["robot_radius"]
    p, edges, xg = lattice(sc)
    I = np.array([e[0] for e in edges], int)
    J = np.array([e[1] for e in edges], int)
    O = np.array([e[2] for e in edges], float).reshape(-1, 2)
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
            return p, worst, grazes
        p = p + u


def main():
    scenario, method, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
    sc = json.load(open(scenario))
    final, (clearance, step, robot), grazes = simulate(sc, method, steps)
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
        print("ok")


if __name__ == "__main__":
    main()
