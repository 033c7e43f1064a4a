#!/usr/bin/python3
"""`make bench-compare`: polywall against what a user would otherwise write, on the same scenario.

The other side is MODEL.md in NumPy, with SciPy's cKDTree finding the repulsion pairs each step (the
obstacle terms come from tests/sim/reference_model.py, the independent implementation the tests check
polywall against). Both sides measure what polywall measures every step: the closest pair, the pair
collisions, the nearest wall and the formation error. Usage:

  compare_numpy.py POLYWALL SCENARIO [--method M] [--steps K]

Prints each side's steps/s, end to end (polywall: the whole `polywall run` command, start-up and files
included; NumPy: its loop, imports and the scenario read excluded), by wall clock and by CPU time, and
their ratios; then checks that
both ended at the same positions (MODEL.md: within 1e-9), so that the two did the same work.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "sim"))
import reference_model  # noqa: E402  (MODEL.md's lattice, signed distance and eq. 25, in NumPy)

# MODEL.md allows skipping repulsion pairs past about 7 sigma_c; polywall skips past 6 (sim/forces.h).
CUTOFF_SIGMAS = 6.0


def simulate(sc, method, steps):
    """MODEL.md's synchronous step, `steps` times, with per-step metrics. Returns the final positions."""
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
    theirs_final = simulate(sc, args.method, args.steps)
    theirs, theirs_cpu = time.perf_counter() - t0, time.process_time() - c0

    # Both sides run `steps` steps and measure steps + 1 states.
    print(f"{sc['name']}, {args.method}, {n} robots, {args.steps} steps, one thread each")
    # CPU time too: on a shared machine it says more than the wall clock.
    print(f"  {'':28} {'wall clock':>22} {'CPU time':>22}")
    for name, wall, cpu in (("polywall run (end to end)", ours, ours_cpu),
                            ("NumPy + SciPy cKDTree", theirs, theirs_cpu)):
        print(f"  {name:28} {args.steps / wall:11.0f} steps/s ({wall:6.2f} s) "
              f"{args.steps / cpu:7.0f} steps/s ({cpu:6.2f} s)")
    print(f"  {'ratio':28} {theirs / ours:19.1f}x {theirs_cpu / ours_cpu:21.1f}x")
    gap = np.abs(final - theirs_final).max()
    print(f"  largest position difference {gap:10.1e}")
    if gap > reference_model.POSITION_TOL:
        sys.exit(f"FAIL: the two differ by {gap:.1e} > {reference_model.POSITION_TOL}: not the same model")


if __name__ == "__main__":
    main()
