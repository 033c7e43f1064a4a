"""The report's in-page player (report/player.js) in real headless Chromium, driven through its API and
through real mouse and wheel input over the DevTools protocol; positions are checked against the runs'
trajectory.npy, read here with NumPy, not through the player.

usage: player_test.py POLYWALL WORK_DIR SCENARIO.json MPS_SCENARIO.json"""

import base64
import json
import math
import re
import os
import shutil
import subprocess
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from cdp import Chromium  # noqa: E402

POLYWALL, WORK, SCENARIO, MPS_SCENARIO = sys.argv[1:5]
PINNED = (230, 0, 126)  # player.js COLOURS.pinned, #e6007e
PIXEL_TOLERANCE = 1.0   # the bound: a drawn robot within one pixel of its trajectory position
SAVE_EVERY = 5          # what `polywall report` keeps (report.cpp); the runs below keep the same


def polywall(*args):
    r = subprocess.run([POLYWALL, *args, "--quiet"], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError("polywall %s failed (%d): %s" % (" ".join(args), r.returncode, r.stderr))
    return r.stdout


def read_json(path):
    with open(path) as f:
        return json.load(f)


class PlayerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        cls.name, cls.mps_name = (read_json(f)["name"] for f in (SCENARIO, MPS_SCENARIO))
        runs = os.path.join(WORK, "runs")
        # Runs kept on disk first, so the report reuses them and the test reads the very same positions.
        polywall("run", SCENARIO, "--save-every", str(SAVE_EVERY), "--out", os.path.join(runs, cls.name))
        # The same scenario as two contenders, without and with the liveness stage (a short window, so that
        # it finds a robot within the 400 steps): the deadlock mode, offered for the one that holds it.
        live = read_json(SCENARIO)
        live["name"] = cls.live_name = live["name"] + "-liveness"
        live["contenders"] = [{"name": "plain", "method": "polygon_wall"},
                              {"name": "live", "method": "polygon_wall",
                               "control": {"safety": {"filter": "barrier"}, "liveness": {"window": 5, "hold": 10}}}]
        live_file = os.path.join(WORK, "liveness.json")
        with open(live_file, "w") as f:
            json.dump(live, f)
        polywall("run", live_file, "--save-every", str(SAVE_EVERY), "--out", os.path.join(runs, cls.live_name))
        cls.deadlock = np.load(os.path.join(runs, cls.live_name, "live", "deadlock.npy"))
        cls.report = os.path.join(WORK, "report")
        polywall("report", SCENARIO, MPS_SCENARIO, live_file, "--runs", runs, "--out", cls.report, "--no-video")
        cls.npy = {m: np.load(os.path.join(runs, cls.name, m, "trajectory.npy")) for m in ("potential", "polygon_wall")}
        cls.chromium = Chromium(1400, 1000)
        cls.chromium.open("file://" + os.path.abspath(os.path.join(cls.report, "index.html")))
        cls.p = "window.polywall.players[%s]" % json.dumps(cls.name)

    @classmethod
    def tearDownClass(cls):
        cls.chromium.close()

    def js(self, expression):
        return self.chromium.js(expression)

    def state(self):
        return self.js(self.p + ".state()")

    def world_to_canvas(self, xy):
        """The page's documented transform (player.js's header), from state() alone."""
        s = self.state()
        v, (w, h) = s["view"], s["canvas"]
        return ((xy[0] - v[0]) * w / (v[2] - v[0]), (v[3] - xy[1]) * h / (v[3] - v[1]))

    def canvas_box(self, variant):
        """The variant's canvas in viewport pixels (scrolled into view), and its backing store's size."""
        return self.js("(function(){var c=document.querySelectorAll('#%s canvas')[%d]; c.scrollIntoView({block:'center'});"
                       "var b=c.getBoundingClientRect(); return [b.left,b.top,b.width,b.height,c.width,c.height];})()"
                       % (self.element(), variant))

    def element(self):
        return self.js(self.p + ".d.element")

    def pixels(self, variant, x0, y0, w, h):
        """RGBA of a canvas window, as an (h, w, 4) array."""
        # Copied onto the test's own canvas first: reading the player's canvas back again and again would
        # have Chromium log a hint about willReadFrequently, and the console must stay clean.
        data = self.js("(function(){var c=document.querySelectorAll('#%s canvas')[%d];"
                       "var t=window.__probe||(window.__probe=document.createElement('canvas')); t.width=%d; t.height=%d;"
                       "var g=t.getContext('2d',{willReadFrequently:true}); g.drawImage(c,%d,%d);"
                       "return Array.from(g.getImageData(0,0,%d,%d).data);})()"
                       % (self.element(), variant, w, h, -x0, -y0, w, h))
        return np.array(data, dtype=np.uint8).reshape(h, w, 4)

    def drawn_centre(self, variant, near):
        """The centroid of the pinned robot's solid pixels within 20 px of `near` (canvas px)."""
        x0, y0 = int(near[0]) - 20, int(near[1]) - 20
        win = self.pixels(variant, x0, y0, 40, 40)
        ys, xs = np.nonzero(np.all(win[:, :, :3] == PINNED, axis=2))
        self.assertGreater(len(xs), 10, "no pinned robot drawn near %s" % (near,))
        return (x0 + xs.mean() + 0.5, y0 + ys.mean() + 0.5)

    def nearest_id(self, method, frame, xy):
        p = self.npy[method][frame]
        return int(np.argmin(np.hypot(p[:, 0] - xy[0], p[:, 1] - xy[1]))) + 1

    def test_1_one_player_per_scenario_and_the_modes_the_runs_hold(self):
        self.assertEqual(sorted(self.js("Object.keys(window.polywall.players)")),
                         sorted([self.name, self.mps_name, self.live_name]))
        s = self.state()
        self.assertEqual(s["variants"], ["potential", "polygon_wall"])
        self.assertEqual(s["modes"], ["plain", "speed"])
        mps = self.js("window.polywall.players[%s].state()" % json.dumps(self.mps_name))
        self.assertEqual(mps["modes"], ["plain", "speed", "pressure"])
        self.assertEqual(s["every"], SAVE_EVERY)  # a small run fits the budget at every kept step
        with open(os.path.join(self.report, "index.html")) as f:
            page = f.read()
        self.assertIn("S = %d steps" % s["every"], page)

    def test_2_seek_draws_each_robot_where_the_trajectory_puts_it(self):
        box = self.canvas_box(0)
        self.assertEqual(box[4], round(box[2]), "one backing pixel per CSS pixel in headless Chromium")
        self.js(self.p + ".reset()")
        for step in (0, 200, 395):
            self.js(self.p + ".seek(%d)" % step)
            self.assertEqual(self.state()["step"], step)
            for variant, method in enumerate(("potential", "polygon_wall")):
                for robot in (1, 7, 13, 25):
                    xy = self.npy[method][step // SAVE_EVERY][robot - 1]
                    self.js(self.p + ".pin(%d)" % robot)
                    expected = self.world_to_canvas(xy)
                    got = self.drawn_centre(variant, expected)
                    self.assertLessEqual(math.hypot(got[0] - expected[0], got[1] - expected[1]), PIXEL_TOLERANCE,
                                         "%s robot %d at step %d: drawn %s, trajectory %s" % (method, robot, step, got, expected))
        self.js(self.p + ".seek(203)")
        self.assertEqual(self.state()["step"], 205, "seek goes to the nearest kept frame")
        self.js(self.p + ".pin(null)")

    def test_3_wheel_zooms_about_the_cursor_and_a_drag_pans(self):
        self.js(self.p + ".reset(); " + self.p + ".pin(null); " + self.p + ".seek(200)")
        box = self.canvas_box(1)
        # Whole viewport pixels, as a mouse event's clientX and clientY are.
        cx, cy = round(box[0] + 300), round(box[1] + 200)
        lx, ly = cx - box[0], cy - box[1]
        before = self.state()
        v = before["view"]
        under = (v[0] + lx * (v[2] - v[0]) / before["canvas"][0], v[3] - ly * (v[3] - v[1]) / before["canvas"][1])
        self.chromium.mouse("mouseWheel", cx, cy, deltaX=0, deltaY=-500)
        after = self.state()
        w = after["view"]
        self.assertAlmostEqual((w[2] - w[0]) / (v[2] - v[0]), math.exp(-1.0), places=6)
        self.assertAlmostEqual(w[0] + lx * (w[2] - w[0]) / after["canvas"][0], under[0], places=6)
        self.assertAlmostEqual(w[3] - ly * (w[3] - w[1]) / after["canvas"][1], under[1], places=6)
        scale = after["canvas"][0] / (w[2] - w[0])
        self.chromium.mouse("mousePressed", cx, cy)
        for k in range(1, 6):
            self.chromium.mouse("mouseMoved", cx + 10 * k, cy + 6 * k, buttons=1)
        self.chromium.mouse("mouseReleased", cx + 50, cy + 30)
        panned = self.state()
        self.assertAlmostEqual(panned["view"][0], w[0] - 50 / scale, places=6)
        self.assertAlmostEqual(panned["view"][3], w[3] + 30 / scale, places=6)
        self.assertIsNone(panned["pinned"], "a drag is not a click")

    def test_4_zoom_then_click_pins_the_robot_under_the_cursor(self):
        step = 200
        self.js(self.p + ".seek(%d)" % step)
        for variant, method, robot in ((1, "polygon_wall", 12), (0, "potential", 18)):
            xy = self.npy[method][step // SAVE_EVERY][robot - 1]
            self.js(self.p + ".zoom(%f,%f,%f,%f)" % (xy[0] - 1.5, xy[1] - 1, xy[0] + 1.5, xy[1] + 1))
            px = self.world_to_canvas(xy)
            box = self.canvas_box(variant)
            at = (round(box[0] + px[0] + 0.7), round(box[1] + px[1] - 0.7))  # within the disc, off its centre
            self.chromium.mouse("mouseMoved", *at)
            self.chromium.mouse("mousePressed", *at)
            self.chromium.mouse("mouseReleased", *at)
            s = self.state()
            v = s["view"]
            clicked = (v[0] + (at[0] - box[0]) * (v[2] - v[0]) / s["canvas"][0], v[3] - (at[1] - box[1]) * (v[3] - v[1]) / s["canvas"][1])
            self.assertEqual(s["pinned"], self.nearest_id(method, step // SAVE_EVERY, clicked))
            self.assertEqual(s["pinned"], robot)
            self.assertEqual(self.js(self.p + ".robotAt(%f,%f,%d)" % (xy[0], xy[1], variant)), robot)
            readout = self.js("document.querySelector('#%s .pw-readout').textContent" % self.element())
            self.assertIn("robot %d (%s" % (robot, method), readout)
            # The readout's closest-neighbour distance, against the trajectory's.
            p = self.npy[method][step // SAVE_EVERY]
            d = np.hypot(p[:, 0] - xy[0], p[:, 1] - xy[1])
            d[robot - 1] = np.inf
            shown = float(re.search(r"closest neighbour ([0-9.]+)", readout).group(1))
            quantum = self.js(self.p + ".d.quantum")
            self.assertLessEqual(abs(shown - d.min()), 2 * math.sqrt(2) * quantum + 0.0005, readout)
        self.assertIsNone(self.js(self.p + ".robotAt(-1e6, -1e6)"))

    def test_5_play_advances_and_pause_stops(self):
        self.js(self.p + ".reset(); " + self.p + ".seek(0); " + self.p + ".play()")
        self.js("new Promise(function (r) { setTimeout(r, 600); })")
        self.js(self.p + ".pause()")
        s = self.state()
        self.assertFalse(s["playing"])
        self.assertGreater(s["step"], 0)
        self.js("new Promise(function (r) { setTimeout(r, 300); })")
        self.assertEqual(self.state()["step"], s["step"])

    def test_6_the_deadlock_mode_colours_who_is_deadlocked(self):
        p = "window.polywall.players[%s]" % json.dumps(self.live_name)
        s = self.js(p + ".state()")
        self.assertEqual(s["variants"], ["plain", "live"])
        self.assertIn("deadlock", s["modes"])
        self.js(p + ".modeSelect.value = 'deadlock'; " + p + ".modeSelect.dispatchEvent(new Event('change'))")
        frame, robot = (int(v[0]) for v in np.nonzero(self.deadlock))  # the first kept frame with one (frames x N)
        self.js(p + ".seek(%d)" % (frame * SAVE_EVERY))
        self.assertIsNone(self.js(p + ".bands(0)"), "the contender without the stage is drawn plain")
        bands = self.js("Array.from(%s.bands(1))" % p)
        held = {i for i, b in enumerate(bands) if b > 0}
        self.assertEqual(held, set(int(i) for i in np.nonzero(self.deadlock[frame])[0]))
        self.assertIn(robot, held)
        self.assertEqual(bands[robot], 31, "deadlocked: the colour map's bright end")
        self.assertIn("deadlocked", self.js(p + ".legend.textContent"))

    def test_9_no_network_and_a_clean_console(self):
        self.js(self.p + ".modeSelect.value = 'speed'; " + self.p + ".modeSelect.dispatchEvent(new Event('change'))")
        shot = self.chromium.call("Page.captureScreenshot", session=True)
        with open(os.path.join(WORK, "player.png"), "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        urls = self.chromium.requests()
        self.assertTrue(any(u.endswith("/assets/player.js") for u in urls), urls)
        for u in urls:
            self.assertTrue(u.startswith("file://") or u.startswith("data:"), "a network request: " + u)
        self.assertEqual(self.chromium.console_problems(), [])


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
