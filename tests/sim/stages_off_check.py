#!/usr/bin/env python3
"""A step stage that is off changes no bit (ARCHITECTURE.md, "One step"): control.safety "none" or
{"filter": "none"}, control.guidance "straight" or {"field": "straight"}, control.liveness "none" or
{"rule": "none"}, and any key missing, give the
same trajectory.npy bytes as polywall wrote before the filter and the field existed (the SHA-256 below were
taken from the build of main at f7f8826, the commit before both), for both methods and both collision laws;
and such a run writes neither correction.npy nor field.npy.

  stages_off_check.py POLYWALL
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
# Each variant: a label and the control keys it sets ({} leaves both keys out).
VARIANTS = {
    "missing": {},
    "safety none": {"safety": "none"},
    "safety filter none": {"safety": {"filter": "none"}},
    "guidance straight": {"guidance": "straight"},
    "guidance field straight": {"guidance": {"field": "straight"}},
    "liveness none": {"liveness": "none"},
    "liveness rule none": {"liveness": {"rule": "none"}},
}


def main():
    exe = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted({n for n, _ in BEFORE}):
            sc = json.load(open(os.path.join(APP, name)))
            for label, keys in VARIANTS.items():
                body = json.loads(json.dumps(sc))
                body["control"].update(keys)
                path = os.path.join(tmp, f"{label.replace(' ', '_')}-{name}")
                json.dump(body, open(path, "w"))
                out = path + ".out"
                code, _, err = run_polywall(exe, "run", path, "--out", out, "--quiet")
                if code != 0:
                    sys.exit(f"FAIL: polywall run {name} ({label}) exited {code}:\n{err}")
                for method in ("potential", "polygon_wall"):
                    digest = hashlib.sha256(open(os.path.join(out, method, "trajectory.npy"), "rb").read()).hexdigest()
                    ok = digest == BEFORE[(name, method)]
                    print(f"{name} {method} {label}: {'same bytes' if ok else 'DIFFERENT'}")
                    if not ok:
                        failures.append((name, method, label))
                    if os.path.exists(os.path.join(out, method, "correction.npy")):
                        failures.append((name, method, label + ": wrote correction.npy"))
                if os.path.exists(os.path.join(out, "field.npy")):
                    failures.append((name, label + ": wrote field.npy"))
    if failures:
        sys.exit(f"FAIL: {failures}")
    print("ok")


if __name__ == "__main__":
    main()
