#!/usr/bin/python3
"""A polywall command killed with SIGKILL at random moments leaves nothing that looks finished.

usage: kill_test.py POLYWALL SCENARIO WORKDIR run|render|report|sweep [--seed S] [--kills K]
       kill_test.py POLYWALL SCENARIO WORKDIR ffmpeg
       kill_test.py POLYWALL SCENARIO WORKDIR stream

stream: `polywall run` killed while its frames and step rows are streaming (the temporaries of each
method's trajectory.npy, tracked.csv and series.csv exist and grow) leaves only temporary names, and those
hold their headers and what was written so far; the next run into the folder removes them and finishes.

ffmpeg: `polywall render --video` whose ffmpeg child is killed mid-video exits 1, says how ffmpeg ended,
and leaves no .mp4 under its final name (nor its temporary).

The command runs once uninterrupted (the reference), then K times killed at moments drawn uniformly over
the reference's duration, each into the same folder (which holds the previous rerun's complete outputs, as
a real folder would). After each kill:
  - every file under a final name is complete: JSON parses, a .npy has its full shape, a PNG has every
    chunk with a good CRC up to IEND, an .mp4 opens in ffprobe, HTML ends with </html>, CSV rows agree;
  - the folder has no status.json claiming success, unless the command had already finished or had not yet
    claimed the folder (then the folder is the previous run's, byte for byte);
  - rerunning the same command succeeds and gives the reference's bytes. The only parts compared loosely
    are wall times ("seconds" in JSON and CSV, "N s" in HTML), which no two runs share. (For sweep,
    SCENARIO is the sweep file.)
"""
import argparse
import json
import os
import random
import re
import shutil
import signal
import struct
import subprocess
import sys
import time
import zlib

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from polywall_cli import run_polywall  # noqa: E402 (after the path it comes from)


def command(polywall, scenario, kind):
    out = ["--out", "out"]
    if kind == "run":
        return [polywall, "run", scenario, *out, "--quiet"]
    if kind == "render":
        return [polywall, "render", scenario, *out, "--snapshots", "--video", "out/video.mp4", "--side-by-side",
                "--every", "2", "--size", "160x120", "--quiet"]
    if kind == "sweep":
        return [polywall, "sweep", scenario, *out, "--jobs", "2", "--quiet"]
    return [polywall, "report", scenario, *out, "--no-video", "--quiet"]


def is_temp(name):
    return re.search(r"\.tmp-\d+$", name) is not None or name == ".polywall.lock"


def final_files(folder):
    for root, _, names in os.walk(folder):
        for n in names:
            if not is_temp(n):
                yield os.path.join(root, n)


def check_png(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "no PNG signature"
    at = 8
    while True:
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        crc, = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        assert len(body) == length and zlib.crc32(kind + body) == crc, f"chunk {kind} damaged"
        at += 12 + length
        if kind == b"IEND":
            return


def check_complete(path):
    """Raises when the file under this final name is not whole."""
    data = open(path, "rb").read()
    if path.endswith(".json"):
        json.loads(data)
    elif path.endswith(".npy"):
        a = np.load(path)
        assert a.ndim == 3 and a.shape[2] == 2 and np.isfinite(a).all(), f"shape {a.shape}"
    elif path.endswith(".png"):
        check_png(data)
    elif path.endswith(".mp4"):
        subprocess.run(["ffprobe", "-v", "error", "-show_entries", "format=duration", path], check=True,
                       capture_output=True)
    elif path.endswith(".html"):
        assert data.rstrip().endswith(b"</html>"), "no </html>"
    elif path.endswith(".csv"):
        rows = data.decode().splitlines()
        assert data.endswith(b"\n") and len({r.count(",") for r in rows}) == 1, "ragged rows"


def without_times(path, data):
    if path.endswith(".json"):
        def strip(v):
            if isinstance(v, dict):
                return {k: strip(x) for k, x in v.items() if k != "seconds"}
            return [strip(x) for x in v] if isinstance(v, list) else v
        return json.dumps(strip(json.loads(data)), sort_keys=True).encode()
    if path.endswith(".html"):
        return re.sub(rb"[0-9.e-]+ s\b", b"N s", data)
    if path.endswith(".csv"):
        rows = [r.split(b",") for r in data.splitlines()]
        if rows and b"seconds" in rows[0]:
            at = rows[0].index(b"seconds")
            rows = [r[:at] + r[at + 1:] for r in rows]
        return b"\n".join(b",".join(r) for r in rows)
    return data


def snapshot(folder):
    return {os.path.relpath(p, folder): without_times(p, open(p, "rb").read()) for p in final_files(folder)}


def finished_ok(folder):
    try:
        return json.load(open(os.path.join(folder, "status.json")))["exit_status"] == 0
    except FileNotFoundError:
        return False


def children(pid):
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return [int(c) for c in f.read().split()]
    except FileNotFoundError:
        return []


def kill_ffmpeg(polywall, scenario):
    # Many frames, so that polywall is still sending when its encoder dies.
    long = json.load(open(scenario))
    long["steps"], long["snapshots"] = 5000, [0]
    json.dump(long, open("long.json", "w"))
    cmd = [polywall, "render", "long.json", "--out", "out", "--video", "out/video.mp4", "--side-by-side", "--every",
           "1", "--size", "64x48", "--quiet"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ffmpeg = None
    deadline = time.monotonic() + 60
    while ffmpeg is None and p.poll() is None and time.monotonic() < deadline:
        for c in children(p.pid):
            if open(f"/proc/{c}/comm").read().strip() == "ffmpeg":
                ffmpeg = c
        time.sleep(0.01)
    if ffmpeg is None:
        p.kill()
        out, err = p.communicate()
        sys.exit(f"FAIL: no ffmpeg child appeared (exit {p.returncode}):\n{err}")
    time.sleep(0.3)  # mid-video: frames have gone through
    os.kill(ffmpeg, signal.SIGKILL)
    out, err = p.communicate(timeout=120)
    print(f"polywall exited {p.returncode} after its ffmpeg (pid {ffmpeg}) was killed:\n{err}")
    left = sorted(n for n in os.listdir("out") if n.startswith("video.mp4"))
    problems = []
    if p.returncode != 1:
        problems.append(f"exit {p.returncode}, expected 1")
    if "killed by signal 9" not in err:
        problems.append("the message does not say how ffmpeg ended")
    if left:
        problems.append(f"left {left}")
    for f in problems:
        print("FAIL:", f)
    sys.exit(1 if problems else 0)


def kill_streaming(polywall, scenario):
    # Enough steps that the run is still streaming its frames when it is killed.
    long = json.load(open(scenario))
    long["steps"], long["snapshots"] = 400000, [0]
    json.dump(long, open("long.json", "w"))
    cmd = [polywall, "run", "long.json", "--out", "out", "--quiet"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    streamed = ("trajectory.npy", "tracked.csv", "series.csv")
    temps = {}
    deadline = time.monotonic() + 60
    # Mid-run: each streamed file of both methods has one temporary, holding rows past its header.
    while p.poll() is None and time.monotonic() < deadline:
        temps = {(m, f): [n for n in os.listdir(f"out/{m}") if n.startswith(f + ".tmp-")]
                 for m in ("potential", "polygon_wall") if os.path.isdir(f"out/{m}") for f in streamed}
        if len(temps) == 6 and all(len(t) == 1 and os.path.getsize(f"out/{m}/{t[0]}") > 4096
                                   for (m, _), t in temps.items()):
            break
        time.sleep(0.005)
    problems = []
    if p.poll() is not None:
        problems.append(f"the run ended (exit {p.returncode}) before it was seen streaming: {p.stderr.read()}")
    p.send_signal(signal.SIGKILL)
    p.wait()
    finals = sorted(os.path.relpath(f, "out") for f in final_files("out"))
    print(f"killed while streaming; temporaries {temps}; final names {finals}")
    if finals:
        problems.append(f"files under final names after the kill: {finals}")
    # kill_tiny.json tracks robot 5, the middle one of the 3 x 3 swarm: its neighbours are 2, 4, 6 and 8.
    headers = {"tracked.csv": b"step,d5_2,d5_4,d5_6,d5_8,d5_wall\n",
               "series.csv": b"step,min_pair_distance,min_wall_distance,formation_rms\n0,"}
    for (m, f), t in temps.items():
        if len(t) != 1:
            problems.append(f"out/{m}/{f}: temporaries {t} while streaming, expected one")
            continue
        data = open(f"out/{m}/{t[0]}", "rb").read()
        if f == "trajectory.npy":
            if not data.startswith(b"\x93NUMPY") or b"'shape': (400001, 9, 2)" not in data[:128]:
                problems.append(f"out/{m}/{t[0]} does not start with the header of the whole array")
        elif not data.startswith(headers[f]) or data.count(b"\n") < 100:
            problems.append(f"out/{m}/{t[0]} does not start with its header and a hundred rows: {data[:80]!r}")
    again = subprocess.run(cmd, capture_output=True, text=True)
    left = sorted(os.path.relpath(os.path.join(r, n), "out") for r, _, ns in os.walk("out") for n in ns
                  if is_temp(n) and n != ".polywall.lock")
    if again.returncode != 0:
        problems.append(f"the rerun failed ({again.returncode}): {again.stderr}")
    elif left or np.load("out/potential/trajectory.npy", mmap_mode="r").shape != (400001, 9, 2):
        problems.append(f"the rerun left temporaries {left} or a trajectory of the wrong shape")
    else:
        for f in ("tracked.csv", "series.csv"):
            rows = open(f"out/polygon_wall/{f}", "rb").read().count(b"\n")
            if rows != 400002:
                problems.append(f"the rerun's polygon_wall/{f} has {rows} lines, expected a header and 400001 rows")
    for f in problems:
        print("FAIL:", f)
    sys.exit(1 if problems else 0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("polywall")
    ap.add_argument("scenario")
    ap.add_argument("workdir")
    ap.add_argument("kind", choices=["run", "render", "report", "sweep", "ffmpeg", "stream"])
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--kills", type=int, default=10)
    a = ap.parse_args()
    if a.kind in ("ffmpeg", "stream"):
        polywall, scenario = os.path.abspath(a.polywall), os.path.abspath(a.scenario)
        shutil.rmtree(a.workdir, ignore_errors=True)
        os.makedirs(a.workdir)
        os.chdir(a.workdir)
        (kill_ffmpeg if a.kind == "ffmpeg" else kill_streaming)(polywall, scenario)
    seed = a.seed if a.seed is not None else random.SystemRandom().randrange(1 << 32)
    print(f"kill_test {a.kind}: seed {seed} (rerun with --seed {seed})", flush=True)
    rng = random.Random(seed)
    cmd = command(os.path.abspath(a.polywall), os.path.abspath(a.scenario), a.kind)
    shutil.rmtree(a.workdir, ignore_errors=True)
    os.makedirs(a.workdir)
    os.chdir(a.workdir)

    t0 = time.monotonic()
    code, out, err = run_polywall(*cmd)
    duration = time.monotonic() - t0
    assert code == 0, f"the uninterrupted {a.kind} failed:\n{out}{err}"
    os.rename("out", "reference")
    expected = snapshot("reference")
    assert finished_ok("reference") and expected, "the reference left no successful status.json"
    print(f"  reference: {len(expected)} files in {duration:.2f} s", flush=True)

    failures = []
    for i in range(a.kills):
        moment = rng.uniform(0, duration)
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(moment)
        killed = p.poll() is None
        if killed:
            p.send_signal(signal.SIGKILL)
        p.wait()
        state = "killed" if killed else "had finished"
        for f in final_files("out"):
            try:
                check_complete(f)
            except Exception as e:  # noqa: BLE001 - any failure to read is the finding
                failures.append(f"kill {i} at {moment:.3f} s: {f} is incomplete ({e!r})")
        # A success status may only be the previous run's, untouched: the kill came before the command
        # claimed the folder (while it loaded its scenario).
        if killed and finished_ok("out") and snapshot("out") != expected:
            failures.append(f"kill {i} at {moment:.3f} s: status.json claims success after the kill")
        code, _, err = run_polywall(*cmd)
        if code != 0:
            failures.append(f"kill {i}: the rerun failed ({code}):\n{err}")
            continue
        got = snapshot("out")
        differ = sorted(k for k in set(got) | set(expected) if got.get(k) != expected.get(k))
        if differ:
            failures.append(f"kill {i} at {moment:.3f} s: the rerun differs from the reference in {differ}")
        print(f"  kill {i}: {state} at {moment:.3f} s; rerun {'identical' if not differ else 'DIFFERS'}",
              flush=True)
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
