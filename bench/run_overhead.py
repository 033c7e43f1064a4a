#!/usr/bin/python3
"""`make bench-run-overhead`: what `polywall run` costs beyond its steps, on the paper diamond.

Each round runs, back to back:
  - `polywall run SCENARIO --method M --save-every K --threads 1`, the whole command as a user starts it
    (start-up, scenario, output folder, every file written), its CPU time from the kernel (wait4);
  - the same K steps through the Python module's simulate() (the run's in-memory path, as the
    benchmark's whole runs step it), its CPU time measured around the call, in one process that has
    simulated once before, so warm as a benchmark is.
It prints each round's figures and their ratio, then the median ratio and the ratio of the fastest of
each (the sample the load disturbed least). CPU time, not wall time: on a shared machine the load
stretches the wall clock of both far more than their CPU time, though it moves CPU time too. Usage:

  run_overhead.py POLYWALL PYTHON_MODULE_DIR SCENARIO [--method M] [--rounds R]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def run_cpu(cmd):
    """CPU seconds (user + system) of the command, which must succeed."""
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    err = p.stderr.read().decode()
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)} failed: {err}")
    return usage.ru_utime + usage.ru_stime


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("polywall")
    ap.add_argument("module_dir")
    ap.add_argument("scenario")
    ap.add_argument("--method", default="polygon_wall")
    ap.add_argument("--rounds", type=int, default=10)
    a = ap.parse_args()
    sys.path.insert(0, a.module_dir)
    import polywall  # noqa: E402 (from the build tree)

    sc = polywall.load_scenario(a.scenario)
    with tempfile.TemporaryDirectory() as out:
        cmd = [a.polywall, "run", a.scenario, "--method", a.method, "--save-every", str(sc.steps),
               "--threads", "1", "--quiet", "--out", out]
        polywall.simulate(sc, a.method, save_every=sc.steps, threads=1)  # warm-up, not counted
        runs, steps = [], []
        for i in range(a.rounds):
            runs.append(run_cpu(cmd))
            t = time.process_time()
            polywall.simulate(sc, a.method, save_every=sc.steps, threads=1)
            steps.append(time.process_time() - t)
            print(f"round {i + 1}: polywall run {runs[-1] * 1e3:.0f} ms CPU, its {sc.steps} steps "
                  f"{steps[-1] * 1e3:.0f} ms CPU: {runs[-1] / steps[-1]:.3f}x", flush=True)
    median = statistics.median(r / s for r, s in zip(runs, steps))
    print(f"polywall run / its steps, {a.method}, N = {sc.robots}, {sc.steps} steps, {a.rounds} rounds: "
          f"median {median:.3f}x, fastest {min(runs) * 1e3:.0f} / {min(steps) * 1e3:.0f} ms = "
          f"{min(runs) / min(steps):.3f}x (load average {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
