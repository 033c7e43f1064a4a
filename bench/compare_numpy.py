#!/usr/bin/python3
"""`make bench-compare`: polywall against what a user would otherwise write, on the same scenario.

The other sides are docs/model.md in Python, written two ways: in NumPy, with SciPy's cKDTree finding the
repulsion pairs each step (the obstacle terms come from tests/sim/reference_model.py, the independent
implementation the tests check polywall against); and in Numba, the strongest Python a user would write,
one compiled loop over robots with a cell list for the pairs. Each side measures what polywall measures
every step: the closest pair, the pair collisions, the nearest wall and the formation error. Usage:

  compare_numpy.py POLYWALL SCENARIO [--method M] [--steps K]

Prints each side's steps/s (polywall: the whole `polywall run` command, start-up and files included;
NumPy and Numba: their loops, imports and the scenario read excluded, and Numba's compile time excluded
and printed apart), by wall clock and by CPU time, and their times over polywall's; then checks that all
three ended at the same positions (docs/model.md: within 1e-9), so that they did the same work.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import numba  # Debian's python3-numba
import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "sim"))
import reference_model  # noqa: E402  (docs/model.md's lattice, signed distance and eq. 25, in NumPy)

# docs/model.md allows skipping repulsion pairs past about 7 sigma_c; polywall skips past 6 (sim/forces.h).
CUTOFF_SIGMAS = 6.0


def simulate(sc, method, steps):
    """docs/model.md's synchronous step, `steps` times, with per-step metrics. Returns the final positions."""
    c, d, r = sc["control"], sc["swarm"]["spacing"], sc["swarm"]["robot_radius"]
    p, edges, xg = reference_model.lattice(sc)
    # Each formation edge once (i -> row r+1 or column c+1), its term applied to both ends.
    once = [(i, j, off) for i, j, off in edges if j > i]
    I, J = np.array([e[0] for e in once]), np.array([e[1] for e in once])
    O = np.array([e[2] for e in once], float).reshape(-1, 2)
    n = len(p)
    cut = min(c["sensor_range"], CUTOFF_SIGMAS * c["sigma_c"])
    gain = c["alpha"] * 2 * c["k_c"] / c["sigma_c"] ** 2
    reach = max(cut, 2 * r)
    series = {"min_pair": [], "collisions": [], "min_wall": [], "formation_rms": []}
    for k in range(steps + 1):
        u = np.zeros_like(p)
        D = p[I] - p[J]
        dist = np.linalg.norm(D, axis=1)
        w = np.exp(-np.abs(dist - d)) if c.get("weights", "exponential") == "exponential" else np.ones_like(dist)
        e = c["epsilon"] * (w * (dist <= c["sensor_range"]))[:, None] * (D - O)
        u[:, 0] -= np.bincount(I, e[:, 0], n) - np.bincount(J, e[:, 0], n)
        u[:, 1] -= np.bincount(I, e[:, 1], n) - np.bincount(J, e[:, 1], n)
        u[:, 0] += -c["alpha"] * 2 * c["k_g"] * (p[:, 0] - xg)
        pairs = cKDTree(p).query_pairs(reach, output_type="ndarray")
        a, b = pairs[:, 0], pairs[:, 1]
        diff = p[a] - p[b]
        d2 = (diff**2).sum(1)
        f = (gain * np.exp(-d2 / c["sigma_c"] ** 2) * (d2 <= cut * cut))[:, None] * diff
        u[:, 0] += np.bincount(a, f[:, 0], n) - np.bincount(b, f[:, 0], n)
        u[:, 1] += np.bincount(a, f[:, 1], n) - np.bincount(b, f[:, 1], n)
        nearest = np.full(n, np.inf)
        for ob in sc["obstacles"]:
            s, normal = reference_model.signed_distance(p, ob)
            nearest = np.minimum(nearest, s)
            if method == "polygon_wall":
                W = sc["methods"]["polygon_wall"]
                u += np.where((s < W["H"])[:, None], W["k_w"] * (W["H"] - s)[:, None] * normal, 0)
            else:
                u += reference_model.potential(p, ob, sc["methods"]["potential"], c["alpha"], r)
        series["min_pair"].append(np.sqrt(d2.min()) if len(d2) else np.inf)
        series["collisions"].append(int((d2 < (2 * r) ** 2).sum()))
        series["min_wall"].append(nearest.min())
        series["formation_rms"].append(np.sqrt(((D - O) ** 2).sum(1).mean()))
        if k == steps:
            return p
        p = p + u


# ---- The Numba side: the same step, compiled, the repulsion pairs from a cell list. ----------------------


@numba.njit(cache=False)
def _polygon_distance(x, y, verts, start, stop):
    """The signed distance and outward normal of docs/model.md's polygon (edges start..stop-1 of `verts`)."""
    best, nx, ny, inside = np.inf, 0.0, 0.0, False
    count = stop - start
    for k in range(count):
        ax, ay = verts[start + k, 0], verts[start + k, 1]
        bx, by = verts[start + (k + 1) % count, 0], verts[start + (k + 1) % count, 1]
        ex, ey = bx - ax, by - ay
        t = ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)
        t = min(max(t, 0.0), 1.0)
        qx, qy = ax + t * ex, ay + t * ey
        dist = np.sqrt((x - qx) ** 2 + (y - qy) ** 2)
        if dist < best:
            best, nx, ny = dist, qx, qy
        if ay != by and ((ay > y) != (by > y)) and x < ax + (y - ay) * (bx - ax) / (by - ay):
            inside = not inside
    if inside:
        return -best, (nx - x) / best, (ny - y) / best
    return best, (x - nx) / best, (y - ny) / best


@numba.njit(cache=False)
def _simulate_numba(p, I, J, O, xg, steps, eps, exponential, sensor, d, alpha_kg, gain, sigma2, cut, r,
                    kind, verts, starts, circles, centres, sizes, polygon_wall, k_w, H, pot, alpha):
    n = p.shape[0]
    p = p.copy()
    u = np.zeros_like(p)
    series = np.zeros((steps + 1, 4))
    reach = max(cut, 2 * r)
    head = np.empty(0, np.int64)
    nxt = np.empty(n, np.int64)
    for k in range(steps + 1):
        u[:, :] = 0.0
        # Formation (eq. 8-10): each edge once, applied to both ends.
        err2 = 0.0
        for e in range(I.shape[0]):
            i, j = I[e], J[e]
            dx, dy = p[i, 0] - p[j, 0], p[i, 1] - p[j, 1]
            dist = np.sqrt(dx * dx + dy * dy)
            w = np.exp(-abs(dist - d)) if exponential else 1.0
            if dist > sensor:
                w = 0.0
            ex, ey = eps * w * (dx - O[e, 0]), eps * w * (dy - O[e, 1])
            u[i, 0] -= ex
            u[i, 1] -= ey
            u[j, 0] += ex
            u[j, 1] += ey
            err2 += (dx - O[e, 0]) ** 2 + (dy - O[e, 1]) ** 2
        for i in range(n):
            u[i, 0] += -alpha_kg * (p[i, 0] - xg[i])
        # Repulsion: a cell list of side `reach`, each pair once from the lower cell scan.
        x0, y0 = p[:, 0].min(), p[:, 1].min()
        nx_ = int((p[:, 0].max() - x0) / reach) + 1
        ny_ = int((p[:, 1].max() - y0) / reach) + 1
        if head.shape[0] < nx_ * ny_:
            head = np.empty(nx_ * ny_, np.int64)
        head[: nx_ * ny_] = -1
        cx = np.empty(n, np.int64)
        cy = np.empty(n, np.int64)
        for i in range(n):
            cx[i] = min(int((p[i, 0] - x0) / reach), nx_ - 1)
            cy[i] = min(int((p[i, 1] - y0) / reach), ny_ - 1)
            c = cx[i] * ny_ + cy[i]
            nxt[i] = head[c]
            head[c] = i
        min_d2, collisions = np.inf, 0
        for i in range(n):
            for gx in range(max(cx[i] - 1, 0), min(cx[i] + 2, nx_)):
                for gy in range(max(cy[i] - 1, 0), min(cy[i] + 2, ny_)):
                    j = head[gx * ny_ + gy]
                    while j >= 0:
                        if j > i:
                            dx, dy = p[i, 0] - p[j, 0], p[i, 1] - p[j, 1]
                            d2 = dx * dx + dy * dy
                            if d2 <= reach * reach:
                                min_d2 = min(min_d2, d2)
                                if d2 < 4 * r * r:
                                    collisions += 1
                                if d2 <= cut * cut:
                                    f = gain * np.exp(-d2 / sigma2)
                                    u[i, 0] += f * dx
                                    u[i, 1] += f * dy
                                    u[j, 0] -= f * dx
                                    u[j, 1] -= f * dy
                        j = nxt[j]
        # Obstacles: the polygon wall (eq. 25) or the potential, and the nearest wall.
        nearest_all = np.inf
        for i in range(n):
            x, y = p[i, 0], p[i, 1]
            for o in range(kind.shape[0]):
                if kind[o] == 0:
                    s, nxv, nyv = _polygon_distance(x, y, verts, starts[o], starts[o + 1])
                else:
                    vx, vy = x - circles[o, 0], y - circles[o, 1]
                    length = np.sqrt(vx * vx + vy * vy)
                    s, nxv, nyv = length - circles[o, 2], vx / length, vy / length
                nearest_all = min(nearest_all, s)
                if polygon_wall:
                    if s < H:
                        u[i, 0] += k_w * (H - s) * nxv
                        u[i, 1] += k_w * (H - s) * nyv
                else:
                    k_o, sigma_o, k_sigma, k_theta, theta_s = pot[0], pot[1], pot[2], pot[3], pot[4]
                    vx, vy = centres[o, 0] - x, centres[o, 1] - y
                    delta = abs(theta_s - np.arctan2(abs(vy), vx))
                    sigma = k_sigma * sizes[o] / r * delta
                    a, b = sigma_o + sigma, sigma_o - sigma
                    if abs(b) >= 1e-12:
                        dx, dy = x - centres[o, 0], y - centres[o, 1]
                        V = k_o * np.exp(k_theta * delta) * np.exp(-(dx / a) ** 2 - (dy / b) ** 2)
                        u[i, 0] += alpha * V * 2 * dx / a**2
                        u[i, 1] += alpha * V * 2 * dy / b**2
        series[k, 0] = np.sqrt(min_d2)
        series[k, 1] = collisions
        series[k, 2] = nearest_all
        series[k, 3] = np.sqrt(err2 / max(I.shape[0], 1))
        if k == steps:
            break
        for i in range(n):
            p[i, 0] += u[i, 0]
            p[i, 1] += u[i, 1]
    return p, series


def numba_inputs(sc, method):
    """simulate()'s inputs as flat arrays for _simulate_numba (the obstacles: polygons' vertices end to end)."""
    c, d, r = sc["control"], sc["swarm"]["spacing"], sc["swarm"]["robot_radius"]
    p, edges, xg = reference_model.lattice(sc)
    once = [(i, j, off) for i, j, off in edges if j > i]
    I = np.array([e[0] for e in once], np.int64)
    J = np.array([e[1] for e in once], np.int64)
    O = np.array([e[2] for e in once], float).reshape(-1, 2)
    obstacles = sc["obstacles"]
    kind = np.array([0 if ob["type"] == "polygon" else 1 for ob in obstacles], np.int64)
    polygons = [np.array(ob["vertices"], float) for ob in obstacles if ob["type"] == "polygon"]
    verts = np.concatenate(polygons) if polygons else np.zeros((0, 2))
    starts, at = [0], 0
    for ob in obstacles:  # obstacle o's vertices are verts[starts[o]:starts[o + 1]] (none for a circle)
        at += len(ob["vertices"]) if ob["type"] == "polygon" else 0
        starts.append(at)
    circles = np.array([[*ob["center"], ob["radius"]] if ob["type"] == "circle" else [0.0, 0.0, 1.0]
                        for ob in obstacles], float).reshape(-1, 3)
    shapes = [reference_model.centre_and_size(ob) for ob in obstacles]
    centres = np.array([s[0] for s in shapes], float).reshape(-1, 2)
    sizes = np.array([s[1] for s in shapes], float)
    pot = sc["methods"].get("potential", {})
    pot = np.array([pot.get("k_o", 0.0), pot.get("sigma_o", 1.0), pot.get("k_sigma", 0.0),
                    pot.get("k_theta", 0.0), pot.get("theta_s", np.pi / 2)])
    W = sc["methods"].get("polygon_wall", {})
    cut = min(c["sensor_range"], CUTOFF_SIGMAS * c["sigma_c"])
    return (p, I, J, O, xg.astype(float)), dict(
        eps=c["epsilon"], exponential=c.get("weights", "exponential") == "exponential", sensor=c["sensor_range"],
        d=d, alpha_kg=c["alpha"] * 2 * c["k_g"], gain=c["alpha"] * 2 * c["k_c"] / c["sigma_c"] ** 2,
        sigma2=c["sigma_c"] ** 2, cut=cut, r=r, kind=kind, verts=verts, starts=np.array(starts, np.int64),
        circles=circles, centres=centres, sizes=sizes, polygon_wall=method == "polygon_wall",
        k_w=W.get("k_w", 0.0), H=W.get("H", 0.0), pot=pot, alpha=c["alpha"])


def simulate_numba(sc, method, steps):
    """The Numba side: compiles on a one-step run first, then times `steps` steps. Returns (final positions,
    compile seconds, wall seconds, CPU seconds)."""
    (p, I, J, O, xg), kw = numba_inputs(sc, method)
    t0 = time.perf_counter()
    _simulate_numba(p, I, J, O, xg, 1, **kw)
    compile_time = time.perf_counter() - t0
    t0, c0 = time.perf_counter(), time.process_time()
    final, _ = _simulate_numba(p, I, J, O, xg, steps, **kw)
    return final, compile_time, time.perf_counter() - t0, time.process_time() - c0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("polywall")
    ap.add_argument("scenario")
    ap.add_argument("--method", default="polygon_wall", choices=["potential", "polygon_wall"])
    ap.add_argument("--steps", type=int, default=3000)
    args = ap.parse_args()
    sc = json.load(open(args.scenario))
    n = sc["swarm"]["rows"] * sc["swarm"]["cols"]

    with tempfile.TemporaryDirectory() as out:
        t0, c0 = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([args.polywall, "run", args.scenario, "--method", args.method, "--steps", str(args.steps),
                        "--save-every", str(args.steps), "--threads", "1", "--out", out, "--quiet"], check=True)
        ours, c1 = time.perf_counter() - t0, resource.getrusage(resource.RUSAGE_CHILDREN)
        ours_cpu = (c1.ru_utime + c1.ru_stime) - (c0.ru_utime + c0.ru_stime)
        final = np.load(os.path.join(out, args.method, "trajectory.npy"))[-1]
    t0, c0 = time.perf_counter(), time.process_time()
    numpy_final = simulate(sc, args.method, args.steps)
    numpy_wall, numpy_cpu = time.perf_counter() - t0, time.process_time() - c0
    numba_final, compile_time, numba_wall, numba_cpu = simulate_numba(sc, args.method, args.steps)

    # Each side runs `steps` steps and measures steps + 1 states; the ratios are the other side's time over
    # polywall's (how many times slower it is).
    print(f"{sc['name']}, {args.method}, {n} robots, {args.steps} steps, one thread each")
    # CPU time too: on a shared machine it says more than the wall clock.
    print(f"  {'':32} {'wall clock':>22} {'CPU time':>22} {'vs polywall':>18}")
    for name, wall, cpu in (("polywall run (end to end)", ours, ours_cpu),
                            ("NumPy + SciPy cKDTree", numpy_wall, numpy_cpu),
                            ("Numba + cell list (compiled)", numba_wall, numba_cpu)):
        print(f"  {name:32} {args.steps / wall:11.0f} steps/s ({wall:6.2f} s) "
              f"{args.steps / cpu:7.0f} steps/s ({cpu:6.2f} s) {wall / ours:8.1f}x {cpu / ours_cpu:6.1f}x")
    print(f"  (Numba's compile time, excluded above: {compile_time:.1f} s)")
    worst = 0.0
    for name, a, b in (("polywall - NumPy", final, numpy_final), ("polywall - Numba", final, numba_final),
                       ("NumPy - Numba", numpy_final, numba_final)):
        gap = np.abs(a - b).max()
        worst = max(worst, gap)
        print(f"  largest position difference, {name:17} {gap:10.1e}")
    if worst > reference_model.POSITION_TOL:
        sys.exit(f"FAIL: two sides differ by {worst:.1e} > {reference_model.POSITION_TOL}: not the same model")

if __name__ == "__main__":
    main()
