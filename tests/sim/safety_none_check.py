#!/usr/bin/env python3
"""control.safety = "none", and no control.safety at all, give the paper's step bit for bit: the same
trajectory.npy bytes as polywall gave before the filter existed (the SHA-256 below were taken from the
build of main at f7f8826, the commit before it), for both methods and both collision laws.

  safety_none_check.py POLYWALL
"""
import hashlib
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from polywall_cli import run_polywall  # noqa: E402 (after the path it comes from)

APP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "app")
BEFORE = {
    ("small.json", "potential"): "6533e33abb30695b79a9dd95022a2f8fcb87d4f9ff217902fd4ab4e09374fda7",
    ("small.json", "polygon_wall"): "0e7dfc7bb4b4c35939436fd14b006e5e9b528325b925eb9a6998eadaffca8589",
    ("small-mps.json", "potential"): "6917d0e7969044bfaac91cdfdcdf4407de6691a244aec629327293180aaa1285",
    ("small-mps.json", "polygon_wall"): "135433e5d9408e388dc24025fe11f28c5479437b96bb79f2348729fc7a3b580c",
}


def main():
    exe = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted({n for n, _ in BEFORE}):
            sc = json.load(open(os.path.join(APP, name)))
            variants = {"missing": dict(sc), "none": json.loads(json.dumps(sc)),
                        "filter none": json.loads(json.dumps(sc))}
            variants["none"]["control"]["safety"] = "none"
            variants["filter none"]["control"]["safety"] = {"filter": "none"}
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
                    print(f"{name} {method} safety {label}: {'same bytes' if ok else 'DIFFERENT'}")
                    if not ok:
                        failures.append((name, method, label))
                    if os.path.exists(os.path.join(out, method, "correction.npy")):
                        failures.append((name, method, label + ": wrote correction.npy"))
    if failures:
        sys.exit(f"FAIL: {failures}")
    print("ok")


if __name__ == "__main__":
    main()
