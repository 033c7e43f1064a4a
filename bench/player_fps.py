"""The report player's frame rate in headless Chromium (issue 25: at least 30 frames per second with 1600
robots x 2 variants). Opens a report, plays each named player (default: every one) and times
requestAnimationFrame callbacks for a few seconds, each showing the next kept frame (both variants
drawn); also times a seek (one frame drawn) alone.

usage: player_fps.py REPORT_DIR/index.html [SECONDS]"""

import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "common"))
from cdp import Chromium  # noqa: E402

MEASURE = r"""
new Promise(function (done) {
  // Every animation frame shows the next kept frame, so each callback is one drawn frame.
  var p = window.polywall.players[%s], times = [], stop = performance.now() + %f;
  p.pause(); p.seek(0);
  function tick(t) {
    times.push(t);
    p.seek(((p.state().frame + 1) %% p.d.frames) * p.d.every);
    if (t < stop) { requestAnimationFrame(tick); return; }
    var gaps = times.slice(1).map(function (t, i) { return t - times[i]; }).sort(function (a, b) { return a - b; });
    var t0 = performance.now(), n = 30;
    for (var k = 0; k < n; ++k) p.seek((k %% p.d.frames) * p.d.every);
    done({robots: p.d.robots, variants: p.d.variants.length, callbacks: times.length,
          fps: 1000 * (times.length - 1) / (times[times.length - 1] - times[0]),
          median_gap_ms: gaps[Math.floor(gaps.length / 2)], worst_gap_ms: gaps[gaps.length - 1],
          draw_ms: (performance.now() - t0) / n});
  }
  requestAnimationFrame(tick);
})
"""

page = os.path.abspath(sys.argv[1])
seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 4.0
with Chromium(1400, 1000) as c:
    c.open("file://" + page)
    for name in c.js("Object.keys(window.polywall.players)"):
        c.js("document.getElementById(window.polywall.players[%s].d.element).scrollIntoView()" % json.dumps(name))
        r = c.js(MEASURE % (json.dumps(name), seconds * 1000))
        print("%s: %d robots x %d variants: %.1f frames/s (median gap %.1f ms, worst %.1f ms), a frame drawn in %.2f ms"
              % (name, r["robots"], r["variants"], r["fps"], r["median_gap_ms"], r["worst_gap_ms"], r["draw_ms"]))
    problems = c.console_problems()
    if problems:
        print("console:", problems)
