"""The player of a report of 4 and of 6 contenders in headless Chromium (report/player.js): a colour mode is
offered when any contender holds its quantity (pressure: an MPS contender; correction: a filtered one),
chosen here with the keyboard on the real <select>; a contender without it is drawn in the plain robot
colour with a note in its panel, one with it in the colour map. Screenshots are left in WORK_DIR.

usage: contenders_player_test.py POLYWALL WORK_DIR SMALL_SCENARIO.json"""

import base64
import json
import os
import shutil
import subprocess
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from cdp import Chromium  # noqa: E402

POLYWALL, WORK, SMALL = sys.argv[1:4]
ROBOT = (0x1F, 0x56, 0xA0)  # player.js COLOURS.robot, the plain colour
DARK = 128                  # a channel below this on every channel: the note's text (COLOURS.outline, #404040)
NOTE_PIXELS = 10            # dark pixels that make a note, where the top-left corner is otherwise page
SUBPIXEL = 1.0              # px: layout rounding, not a table past the page

FOUR = [
    {"name": "polygon_wall"},
    {"name": "pw-mps", "method": "polygon_wall", "control": {"collision": {"law": "mps"}}},
    {"name": "pw-safe", "method": "polygon_wall", "control": {"safety": {"filter": "barrier"}}},
    {"name": "potential"},
]
SIX = FOUR + [
    {"name": "pw-mps-safe", "method": "polygon_wall",
     "control": {"collision": {"law": "mps"}, "safety": {"filter": "barrier"}}},
    {"name": "potential-safe", "method": "potential", "control": {"safety": {"filter": "barrier"}}},
]
# Which contenders hold each quantity, in order.
HOLDS = {"pressure": lambda c: "mps" in c["name"], "correction": lambda c: "safe" in c["name"]}


def polywall(*args):
    r = subprocess.run([POLYWALL, *args, "--quiet"], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError("polywall %s failed (%d): %s" % (" ".join(args), r.returncode, r.stderr))


class ContendersPlayerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        with open(SMALL) as f:
            base = json.load(f)
        base["steps"] = 120
        base["snapshots"] = [0, 60, 120]
        cls.files = []
        for name, contenders in (("four", FOUR), ("six", SIX)):
            s = dict(base, name="contenders-" + name, contenders=contenders)
            path = os.path.join(WORK, name + ".json")
            with open(path, "w") as f:
                json.dump(s, f)
            cls.files.append((s["name"], contenders))
        cls.report = os.path.join(WORK, "report")
        polywall("report", *(os.path.join(WORK, n + ".json") for n in ("four", "six")), "--runs",
                 os.path.join(WORK, "runs"), "--out", cls.report, "--no-video")
        cls.chromium = Chromium(1400, 2000)
        cls.chromium.open("file://" + os.path.abspath(os.path.join(cls.report, "index.html")))

    @classmethod
    def tearDownClass(cls):
        cls.chromium.close()

    def js(self, expression):
        return self.chromium.js(expression)

    def player(self, name):
        return "window.polywall.players[%s]" % json.dumps(name)

    def choose(self, name, mode):
        """Focus the player's colour <select> and press the arrow keys until `mode` is chosen: real key
        events, so the page's own change handler runs."""
        p = self.player(name)
        modes = self.js(p + ".state().modes")
        self.js(p + ".modeSelect.scrollIntoView({block: 'center'}); " + p + ".modeSelect.focus()")
        now = modes.index(self.js(p + ".state().mode"))
        key = "ArrowDown" if modes.index(mode) > now else "ArrowUp"
        for _ in range(abs(modes.index(mode) - now)):
            for kind in ("keyDown", "keyUp"):
                self.chromium.call("Input.dispatchKeyEvent", session=True, type=kind, key=key, code=key,
                                   windowsVirtualKeyCode=40 if key == "ArrowDown" else 38)
        self.assertEqual(self.js(p + ".state().mode"), mode)

    def canvas_pixels(self, name, variant):
        """The whole canvas of `variant` as an (h, w, 4) array."""
        el = self.js(self.player(name) + ".d.element")
        data = self.js("(function(){var c=document.querySelectorAll('#%s canvas')[%d];"
                       "var t=document.createElement('canvas'); t.width=c.width; t.height=c.height;"
                       "var g=t.getContext('2d',{willReadFrequently:true}); g.drawImage(c,0,0);"
                       "return [c.width, c.height, Array.from(g.getImageData(0,0,c.width,c.height).data)];})()"
                       % (el, variant))
        w, h, px = data
        return np.array(px, dtype=np.uint8).reshape(h, w, 4)

    def screenshot(self, path):
        shot = self.chromium.call("Page.captureScreenshot", session=True, captureBeyondViewport=True)
        with open(os.path.join(WORK, path), "wb") as f:
            f.write(base64.b64decode(shot["data"]))

    def test_a_mode_is_offered_when_any_contender_holds_it(self):
        for name, contenders in self.files:
            s = self.js(self.player(name) + ".state()")
            self.assertEqual(s["variants"], [c["name"] for c in contenders])
            self.assertEqual(s["modes"], ["plain", "speed", "correction", "pressure"], name)

    def test_every_table_fits_the_page(self):
        """Six contenders on a 1400-pixel-wide page: no table (the summary, the metrics, the parameters,
        the contenders) reaches past the body's content box, not even inside a box that scrolls it, and the
        page does not scroll sideways."""
        body, over, page = self.js("""(function () {
            var b = document.body, s = getComputedStyle(b), r = b.getBoundingClientRect();
            var right = r.right - parseFloat(s.paddingRight), over = [];
            document.querySelectorAll('table').forEach(function (t) {
              var q = t.getBoundingClientRect();
              if (q.right > right + %g) over.push([t.className, Math.round(q.right)]);
            });
            return [right, over, document.documentElement.scrollWidth - innerWidth];
        })()""" % SUBPIXEL)
        self.assertGreater(self.js("document.querySelectorAll('table.summary').length"), 0)
        self.assertEqual(over, [], "tables wider than the page's %d px" % body)
        self.assertLessEqual(page, 0)

    def test_play_is_clicked_and_every_contender_follows(self):
        for name, contenders in self.files:
            p = self.player(name)
            self.js(p + ".seek(0)")
            r = self.js("(function(){var b=%s.playButton; b.scrollIntoView({block:'center'});"
                        "var q=b.getBoundingClientRect(); return [q.left+q.width/2, q.top+q.height/2];})()" % p)
            for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
                self.chromium.mouse(kind, round(r[0]), round(r[1]))
            self.assertTrue(self.js(p + ".state().playing"), name)
            self.js("new Promise(function (r) { setTimeout(r, 400); })")
            for kind in ("mousePressed", "mouseReleased"):
                self.chromium.mouse(kind, round(r[0]), round(r[1]))
            s = self.js(p + ".state()")
            self.assertFalse(s["playing"], name)
            self.assertGreater(s["step"], 0, name)
            self.assertEqual(len(s["variants"]), len(contenders))

    def test_contenders_without_it_are_plain_with_a_note(self):
        for name, contenders in self.files:
            p = self.player(name)
            self.js(p + ".seek(60)")
            for mode in ("pressure", "correction", "plain"):
                self.choose(name, mode)
                s = self.js(p + ".state()")
                lacks = [mode != "plain" and not HOLDS[mode](c) for c in contenders]
                self.assertEqual(s["plain"], lacks, "%s, %s" % (name, mode))
                for v, c in enumerate(contenders):
                    img = self.canvas_pixels(name, v)
                    plain = int(np.all(img[:, :, :3] == ROBOT, axis=2).sum())
                    # The note's text, top left (player.js drawVariant): nothing else there is that dark.
                    has_note = int(np.all(img[5:21, 6:120, :3] < DARK, axis=2).sum()) > NOTE_PIXELS
                    where = "%s, %s, %s" % (name, mode, c["name"])
                    if mode == "plain" or lacks[v]:
                        self.assertGreater(plain, 20, where + ": robots in the plain colour")
                    else:
                        self.assertEqual(plain, 0, where + ": robots in the colour map, none plain")
                    self.assertEqual(has_note, lacks[v], where + ": a note where the quantity is missing")
                if mode == "pressure":
                    self.screenshot("%s-pressure.png" % name)
        self.assertEqual(self.chromium.console_problems(), [])


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
