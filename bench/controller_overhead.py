"""What a Python controller costs polywall a step, besides the controller itself (docs/python.md, "Your own
controller"; the issue's budget is 20 us at N = 1600):

    overhead = (a step of simulate(controller=f)) - (a step of bookkeeping alone)

on the paper's diamond (N = 1600), in CPU time (the least of several runs: the machine's other work
adds to a step, never takes away). f returns a preallocated array (its own few
instructions are too small to time inside it, so they count as overhead); "bookkeeping alone" is
polywall_bench's BM_BookkeepingStep (bench/controller_bench.cpp): the same run with a C++ law that
returns the same array, so it holds everything a step does besides the law (the metrics' pairs and
obstacle distances, the recorder, the frame, the advance). A controller step is timed as the difference
of two run lengths, so the run's set-up and finish drop out. Also timed: f reading every helper of the
state, which are measured only when read.

    make bench-own-method
    PYTHONPATH=build/python /usr/bin/python3 bench/controller_overhead.py build/bench/polywall_bench
"""

import json
import pathlib
import subprocess
import sys
import time

import numpy as np

import polywall

SOURCE = pathlib.Path(__file__).resolve().parents[1]
DRIFT = 0.005  # bench/controller_bench.cpp's kDrift: the same input on both sides
SHORT, LONG = 100, 400
REPEATS = 9


def bookkeeping_us(bench):
    out = subprocess.run([str(bench), "--benchmark_filter=BM_BookkeepingStep", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["benchmarks"][0]["us_per_step"]


def controller_us(sc, f):
    """CPU microseconds a step of simulate(controller=f): the best of REPEATS."""
    def run(steps):
        t0 = time.process_time()
        polywall.simulate(sc, controller=f, name="bench", steps=steps, save_every=steps)
        return time.process_time() - t0
    return 1e6 * min((run(LONG) - run(SHORT)) / (LONG - SHORT) for _ in range(REPEATS))


def main(bench=SOURCE / "build" / "bench" / "polywall_bench"):
    sc = polywall.load_scenario(str(SOURCE / "scenarios" / "paper-diamond.json"))
    u = np.zeros((sc.robots, 2))
    u[:, 0] = DRIFT

    def fixed(state):  # its own time is too small to time inside it: counted as overhead
        return u

    def reads_all(state):
        for name in ("formation", "goal", "wall_distance", "wall_normal", "neighbour_start",
                     "neighbour_index"):
            getattr(state, name)
        return u

    base = bookkeeping_us(bench)
    step = controller_us(sc, fixed)
    every = controller_us(sc, reads_all)
    print(f"N = {sc.robots}: a controller step {step:.1f} us (f's own time included), bookkeeping alone "
          f"{base:.1f} us: overhead {step - base:.1f} us a step (budget 20 us); with f reading every "
          f"helper, {every - base:.1f} us (the helpers' measuring included)")


if __name__ == "__main__":
    main(*sys.argv[1:])
