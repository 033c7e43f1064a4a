#!/usr/bin/env python3
"""control.guidance = "straight", {"field": "straight"} and no control.guidance at all give the paper's goal
term bit for bit: the same trajectory.npy bytes as polywall gave before the navigation field existed (the
SHA-256 below were taken from the build of main at f7f8826, the commit before it, as safety_none_check.py
does), for both methods and both collision laws; and no field.npy is written.

  guidance_straight_check.py POLYWALL
"""
import hashlib
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from polywall_cli import run_polywall  # noqa: E402 (after the path it comes from)
from safety_none_check import APP, BEFORE  # noqa: E402 (the same commit's bytes)


def main():
    exe = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted({n for n, _ in BEFORE}):
            sc = json.load(open(os.path.join(APP, name)))
            variants = {"missing": dict(sc), "straight": json.loads(json.dumps(sc)),
                        "field straight": json.loads(json.dumps(sc))}
            variants["straight"]["control"]["guidance"] = "straight"
            variants["field straight"]["control"]["guidance"] = {"field": "straight"}
            for label, body in variants.items():
                path = os.path.join(tmp, f"{label.replace(' ', '_')}-{name}")
                json.dump(body, open(path, "w"))
                out = path + ".out"
                code, _, err = run_polywall(exe, "run", path, "--out", out, "--quiet")
                if code != 0:
                    sys.exit(f"FAIL: polywall run {name} ({label}) exited {code}:\n{err}")
                for method in ("potential", "polygon_wall"):
                    digest = hashlib.sha256(open(os.path.join(out, method, "trajectory.npy"), "rb").read()).hexdigest()
                    ok = digest == BEFORE[(name, method)]
                    print(f"{name} {method} guidance {label}: {'same bytes' if ok else 'DIFFERENT'}")
                    if not ok:
                        failures.append((name, method, label))
                if os.path.exists(os.path.join(out, "field.npy")):
                    failures.append((name, label + ": wrote field.npy"))
    if failures:
        sys.exit(f"FAIL: {failures}")
    print("ok")


if __name__ == "__main__":
    main()
