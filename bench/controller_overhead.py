"""What a Python controller costs polywall a step, besides the controller itself: simulate(controller=f)
with an f that returns a preallocated array, on the paper's diamond (N = 1600), timed per step, less f's
own time measured inside it; beside polygon_wall's own step on the same machine.

    PYTHONPATH=build/python /usr/bin/python3 bench/controller_overhead.py [STEPS]
"""

import pathlib
import sys
import time

import numpy as np

import polywall

SOURCE = pathlib.Path(__file__).resolve().parents[1]


def main(steps=300):
    steps = int(steps)
    sc = polywall.load_scenario(str(SOURCE / "scenarios" / "paper-diamond.json"))
    u = np.zeros((sc.robots, 2))
    inside = [0.0]

    def f(state):
        t = time.perf_counter()
        out = u
        inside[0] += time.perf_counter() - t
        return out

    best = float("inf")
    for _ in range(3):
        inside[0] = 0.0
        t0 = time.perf_counter()
        polywall.simulate(sc, controller=f, name="idle", steps=steps, save_every=steps)
        best = min(best, (time.perf_counter() - t0 - inside[0]) / (steps + 1))
    t0 = time.perf_counter()
    polywall.simulate(sc, "polygon_wall", steps=steps, save_every=steps, threads=1)
    builtin = (time.perf_counter() - t0) / (steps + 1)
    print(f"N = {sc.robots}: a controller step costs {best * 1e6:.1f} us besides f "
          f"(the whole step: pairs, walls, formation, goal, views, the call, the check, the metrics); "
          f"polygon_wall's own step {builtin * 1e6:.1f} us")


if __name__ == "__main__":
    main(*sys.argv[1:])
