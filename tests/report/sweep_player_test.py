"""A sweep report's players (`polywall sweep --keep-trajectories --report`) in real headless Chromium: every
kept run's heat-map cell leads to its player, the cells sit where the run's axis values put them, and a
run's player draws its robots where its trajectory.npy (read here with NumPy) puts them.

usage: sweep_player_test.py POLYWALL WORK_DIR SWEEP.json"""

import json
import math
import os
import re
import shutil
import subprocess
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from cdp import Chromium  # noqa: E402

POLYWALL, WORK, SWEEP = sys.argv[1:4]
SAVE_EVERY = 2
PINNED = (230, 0, 126)  # player.js COLOURS.pinned


class SweepPlayerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        r = subprocess.run([POLYWALL, "sweep", SWEEP, "--out", WORK, "--keep-trajectories", "--save-every",
                            str(SAVE_EVERY), "--report", "--quiet"], capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            raise RuntimeError("polywall sweep failed (%d): %s" % (r.returncode, r.stderr))
        with open(os.path.join(WORK, "plan.json")) as f:
            cls.plan = json.load(f)
        cls.chromium = Chromium(1400, 1000)

    @classmethod
    def tearDownClass(cls):
        cls.chromium.close()

    def test_cells_lead_to_their_runs_players(self):
        c = self.chromium
        c.open("file://" + os.path.join(WORK, "report", "index.html"))
        maps = c.js("""Array.from(document.querySelectorAll('span.linked')).map(function (s) {
            var i = s.querySelector('img').getBoundingClientRect();
            return {alt: s.querySelector('img').alt, cells: Array.from(s.querySelectorAll('a')).map(function (a) {
              var b = a.getBoundingClientRect();
              return {href: a.getAttribute('href'), x: (b.left + b.width / 2 - i.left) / i.width,
                      y: (b.top + b.height / 2 - i.top) / i.height};
            })};
        })""")
        runs = {r["run_id"]: r for r in self.plan["runs"]}
        self.assertGreater(len(maps), 0, "no heat map links to a player")
        for m in maps:
            study = next(s for s in self.plan["studies"] if s["name"] in m["alt"])
            axes = list(study["axes"]) if isinstance(study["axes"], dict) else [a["path"] for a in study["axes"]]
            cells = []
            for cell in m["cells"]:
                run_id = re.search(r"run-([0-9a-f]+)\.html$", cell["href"]).group(1)
                self.assertEqual(runs[run_id]["study"], study["name"], m["alt"])
                v = runs[run_id]["values"]
                cells.append((v[axes[0]], v[axes[1]], cell["x"], cell["y"]))
            self.assertEqual(len(cells), sum(1 for r in self.plan["runs"] if r["study"] == study["name"]))
            # Columns left to right as the first axis grows; rows bottom to top as the second does.
            for a in cells:
                for b in cells:
                    if a[0] < b[0]:
                        self.assertLess(a[2], b[2], (m["alt"], a, b))
                    if a[0] == b[0]:
                        self.assertAlmostEqual(a[2], b[2], places=6)
                    if a[1] < b[1]:
                        self.assertGreater(a[3], b[3], (m["alt"], a, b))
        self.assertEqual([u for u in c.requests() if not (u.startswith("file://") or u.startswith("data:"))], [])
        self.assertEqual(c.console_problems(), [])

    def test_a_runs_player_draws_its_trajectory(self):
        run = self.plan["runs"][1]
        page = os.path.join(WORK, "report", "assets", "sweep-1-%s-run-%s.html" % (self.plan["name"], run["run_id"]))
        c = self.chromium
        c.open("file://" + page)
        p = "window.polywall.players[%s]" % json.dumps(run["run_id"])
        npy = np.load(os.path.join(WORK, "runs", run["run_id"][:2], run["run_id"], "trajectory.npy"))
        s = c.js(p + ".state()")
        self.assertEqual(s["variants"], [run["method"]])
        step = (len(npy) - 1) * SAVE_EVERY // 2 // s["every"] * s["every"]  # a kept frame halfway
        c.js(p + ".seek(%d); %s.pin(5)" % (step, p))
        s = c.js(p + ".state()")
        self.assertEqual(s["step"], step)
        xy = npy[step // SAVE_EVERY][4]
        v, (w, h) = s["view"], s["canvas"]
        ex, ey = (xy[0] - v[0]) * w / (v[2] - v[0]), (v[3] - xy[1]) * h / (v[3] - v[1])
        x0, y0 = int(ex) - 20, int(ey) - 20
        data = c.js("(function(){var c=document.querySelector('#player canvas'); var t=document.createElement('canvas');"
                    "t.width=40; t.height=40; var g=t.getContext('2d',{willReadFrequently:true}); g.drawImage(c,%d,%d);"
                    "return Array.from(g.getImageData(0,0,40,40).data);})()" % (-x0, -y0))
        win = np.array(data, dtype=np.uint8).reshape(40, 40, 4)
        ys, xs = np.nonzero(np.all(win[:, :, :3] == PINNED, axis=2))
        self.assertGreater(len(xs), 10)
        self.assertLessEqual(math.hypot(x0 + xs.mean() + 0.5 - ex, y0 + ys.mean() + 0.5 - ey), 1.0)
        self.assertEqual(c.console_problems(), [])


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
