#!/usr/bin/python3
"""`polywall sweep --merge` of 100,000 synthetic run results, against a merge written here independently.

Plans a sweep of two studies of 50,000 runs each (`--slurm 1000`, which writes plan.json and the shard
count without running anything), writes a synthetic metrics.json for every run into runs/<2 hex>/<id>/
(in another order than the plan's: ok runs with integers, binary fractions and nulls, diverged runs with
no metrics), and checks:
  - with runs missing, --merge exits 1 naming how many, the first indices and the shards (the first ten
    and how many more), and writes no results.csv;
  - with every run there, results.csv and timings.csv are byte for byte the ones built here from
    plan.json and the synthetic records, in plan order.
The metric columns are taken from the header of a real 12-run sweep over the same axis paths.

usage: merge_scale_test.py POLYWALL TESTS_SWEEP_DIR
"""
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

SWEEP = {
    "name": "merge-scale", "base": "tiny.json", "overrides": {"steps": 60, "tracked": []},
    "studies": [
        {"name": "wall", "method": "polygon_wall",
         "axes": {"methods.polygon_wall.k_w": {"from": 0.1, "to": 1.6, "num": 500},
                  "methods.polygon_wall.H": {"from": 0.5, "to": 2, "num": 100}}},
        {"name": "pot", "method": "potential",
         "axes": {"methods.potential.k_o": {"from": 200, "to": 1600, "num": 500, "scale": "log"},
                  "methods.potential.sigma_o": {"from": 1, "to": 3, "num": 100}}}]}
RUNS = 100_000
SHARDS = 1000


def fail(what):
    print(f"FAIL: {what}", file=sys.stderr)
    raise SystemExit(1)


def run(cmd, expect=0):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != expect:
        fail(f"{' '.join(cmd)} exited {r.returncode}, expected {expect}:\n{r.stdout}{r.stderr}")
    return r


def cell(v):
    """results.csv's cell: integers as they are, doubles in the shortest form that reads back (Python's
    repr is that too), without the '.0' that repr keeps and polywall does not; null as empty."""
    if v is None:
        return ""
    if isinstance(v, float):
        text = repr(v)
        return text[:-2] if text.endswith(".0") else text
    return str(v)


def at_key(record, key):
    for part in key.split("."):
        if not isinstance(record, dict) or part not in record:
            return None
        record = record[part]
    return record


def synthetic(index, run_id, metrics):
    if index % 97 == 5:
        return {"status": "diverged", "diverged_step": 3, "run_id": run_id, "seconds": index / 1024}
    record = {"status": "ok", "run_id": run_id, "seconds": index / 1024}
    for c, key in enumerate(metrics):
        if (index + c) % 13 == 0:
            value = None
        elif c % 3 == 0:
            value = (index * 31 + c) % 1000
        else:
            value = ((index * 7 + c) % 100_000) / 8  # binary fractions: exact in any language
        parts = key.split(".")
        at = record
        for p in parts[:-1]:
            at = at.setdefault(p, {})
        at[parts[-1]] = value
    return record


def metrics_path(out, run_id):
    return os.path.join(out, "runs", run_id[:2], run_id, "metrics.json")


def main():
    polywall, tests = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    work = tempfile.mkdtemp(prefix="polywall-merge-scale-")
    try:
        shutil.copy(os.path.join(tests, "tiny.json"), work)
        sweep = os.path.join(work, "merge-scale.json")
        with open(sweep, "w") as f:
            json.dump(SWEEP, f)
        tiny = os.path.join(work, "tiny")
        run([polywall, "sweep", os.path.join(tests, "tiny-sweep.json"), "--out", tiny, "--quiet"])
        with open(os.path.join(tiny, "results.csv")) as f:
            header = f.readline()
        columns = header.rstrip("\n").split(",")
        axes = ["methods.polygon_wall.k_w", "methods.polygon_wall.H", "methods.potential.k_o",
                "methods.potential.sigma_o"]
        if columns[:9] != ["index", "study", "method", "run_id", "status"] + axes:
            fail(f"unexpected header of the 12-run sweep: {header}")
        metrics = columns[9:]

        out = os.path.join(work, "out")
        run([polywall, "sweep", sweep, "--out", out, "--slurm", str(SHARDS), "--max-array-size", "1001",
             "--quiet"])
        with open(os.path.join(out, "plan.json")) as f:
            plan = json.load(f)
        runs = plan["runs"]
        if len(runs) != RUNS or [r["index"] for r in runs] != list(range(RUNS)):
            fail(f"plan.json: expected runs 0..{RUNS - 1} in order")

        # The records, written in a shuffled order, and the reference tables built beside them.
        order = list(range(RUNS))
        random.Random(26).shuffle(order)
        records = {}
        for i in order:
            r = runs[i]
            records[i] = synthetic(i, r["run_id"], metrics)
            path = metrics_path(out, r["run_id"])
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w") as f:
                json.dump(records[i], f)
        results = [header]
        timings = ["index,study,method,run_id,status,seconds\n"]
        for r in runs:
            rec = records[r["index"]]
            fixed = [str(r["index"]), r["study"], r["method"], r["run_id"], rec["status"]]
            values = [cell(r["values"].get(a)) if a in r["values"] else "" for a in axes]
            results.append(",".join(fixed + values + [cell(at_key(rec, m)) for m in metrics]) + "\n")
            timings.append(",".join(fixed + [cell(rec["seconds"])]) + "\n")

        # Runs missing: 30 runs of 30 shards (index 1001 k is in shard k of 1000), and run 12345 of 345.
        gone = [1001 * k for k in range(30)]
        for i in gone:
            os.rename(metrics_path(out, runs[i]["run_id"]), metrics_path(out, runs[i]["run_id"]) + ".away")
        r = run([polywall, "sweep", sweep, "--out", out, "--merge"], expect=1)
        first = ", ".join(str(i) for i in gone[:10])
        for want in [f"30 of {RUNS} runs are missing", "(30 shards: 0/1000, 1/1000, 2/1000",
                     "9/1000 and 20 more)", f"indices {first}, ..."]:
            if want not in r.stderr:
                fail(f"--merge with 30 runs missing does not say {want!r}:\n{r.stderr}")
        if os.path.exists(os.path.join(out, "results.csv")):
            fail("--merge with runs missing wrote results.csv")
        for i in gone:
            os.rename(metrics_path(out, runs[i]["run_id"]) + ".away", metrics_path(out, runs[i]["run_id"]))
        os.remove(metrics_path(out, runs[12345]["run_id"]))
        r = run([polywall, "sweep", sweep, "--out", out, "--merge"], expect=1)
        if f"1 of {RUNS} runs are missing" not in r.stderr or "(shards 345/1000): indices 12345;" not in r.stderr:
            fail(f"--merge with run 12345 missing does not name it and shard 345/1000:\n{r.stderr}")
        with open(metrics_path(out, runs[12345]["run_id"]), "w") as f:
            json.dump(records[12345], f)

        t0 = time.monotonic()
        run([polywall, "sweep", sweep, "--out", out, "--merge", "--quiet"])
        seconds = time.monotonic() - t0
        for name, want in [("results.csv", results), ("timings.csv", timings)]:
            with open(os.path.join(out, name)) as f:
                got = f.read()
            if got != "".join(want):
                lines = got.splitlines(keepends=True)
                bad = next((k for k in range(min(len(lines), len(want))) if lines[k] != want[k]), None)
                detail = (f"line {bad + 1}:\n  got  {lines[bad]}  want {want[bad]}" if bad is not None
                          else f"{len(lines)} lines, want {len(want)}")
                fail(f"{name} differs from the reference merge at {detail}")
        print(f"ok: {RUNS} runs merged in {seconds:.1f} s (plan included), results.csv and timings.csv equal "
              f"to the reference merge")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
