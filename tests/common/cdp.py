"""Headless Chromium driven over the DevTools protocol (--remote-debugging-pipe: JSON messages ending in a
NUL byte on fds 3 and 4), with no package beyond the standard library: the report player's tests and its
frame-rate benchmark load a page, call its JavaScript, send real mouse and wheel input, and see every
request and console message the page makes."""

import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time


class ChromiumError(RuntimeError):
    pass


class Chromium:
    def __init__(self, width=1400, height=1000, timeout=120.0):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="polywall-cdp-")
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()
        # Chromium reads commands on fd 3 and writes replies on fd 4: bash puts the pipes there (dash takes no fd above 9).
        ends = [fcntl.fcntl(fd, fcntl.F_DUPFD, 100) for fd in (to_chrome_r, from_chrome_w)]
        for fd in (to_chrome_r, from_chrome_w):
            os.close(fd)
        self.log = open(os.path.join(self.profile, "chromium.log"), "w+")
        args = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--no-first-run", "--hide-scrollbars", "--remote-debugging-pipe",
                "--window-size=%d,%d" % (width, height), "--user-data-dir=" + self.profile, "about:blank"]
        try:
            self.proc = subprocess.Popen(
                ["/bin/bash", "-c", 'exec "$@" 3<&%d 4>&%d %d<&- %d>&-' % (ends[0], ends[1], ends[0], ends[1]), "sh"]
                + args, stdin=subprocess.DEVNULL, stdout=self.log, stderr=subprocess.STDOUT, pass_fds=ends)
        finally:
            for fd in ends:
                os.close(fd)
        if shutil.which("chromium") is None:
            raise ChromiumError("chromium is not installed (make deps installs it)")
        self._buffer = b""
        self._next_id = 0
        self.events = []  # every event message, in order
        targets = self.call("Target.getTargets")["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(domain + ".enable", session=True)

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._from_chrome], [], [], left)[0]:
                raise ChromiumError("chromium did not answer in time; its log:\n" + self.log_text())
            chunk = os.read(self._from_chrome, 1 << 20)
            if not chunk:
                raise ChromiumError("chromium closed the pipe; its log:\n" + self.log_text())
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, session=False, **params):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = self.session
        os.write(self._to_chrome, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + self.timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise ChromiumError("%s failed: %s" % (method, reply["error"]))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_event(self, method, timeout=60.0):
        deadline = time.monotonic() + timeout
        for e in self.events:
            if e["method"] == method:
                return e
        while True:
            e = self._read_message(deadline)
            if "method" in e:
                self.events.append(e)
                if e["method"] == method:
                    return e

    def open(self, url):
        self.events = [e for e in self.events if e["method"] != "Page.loadEventFired"]  # only this page's
        self.call("Page.navigate", session=True, url=url)
        self.wait_event("Page.loadEventFired")

    def js(self, expression):
        """The value of a JavaScript expression (awaited when it is a promise), as JSON."""
        r = self.call("Runtime.evaluate", session=True, expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise ChromiumError("%s threw: %s" % (expression, json.dumps(r["exceptionDetails"])[:2000]))
        return r["result"].get("value")

    def mouse(self, kind, x, y, button="left", **extra):
        """A real input event at viewport (x, y): kind is mousePressed, mouseReleased, mouseMoved or mouseWheel."""
        params = {"type": kind, "x": x, "y": y, "button": button if kind != "mouseMoved" else "none"}
        if kind in ("mousePressed", "mouseReleased"):
            params["clickCount"] = 1
        params.update(extra)
        self.call("Input.dispatchMouseEvent", session=True, **params)

    def requests(self):
        return [e["params"]["request"]["url"] for e in self.events if e["method"] == "Network.requestWillBeSent"]

    def console_problems(self):
        """Console errors and warnings, uncaught exceptions and browser log errors, as text."""
        out = []
        for e in self.events:
            p = e["params"]
            if e["method"] == "Runtime.consoleAPICalled" and p["type"] in ("error", "warning", "assert"):
                out.append("console.%s: %s" % (p["type"], " ".join(str(a.get("value", a.get("description"))) for a in p["args"])))
            elif e["method"] == "Runtime.exceptionThrown":
                out.append("exception: " + json.dumps(p["exceptionDetails"])[:500])
            elif e["method"] == "Log.entryAdded" and p["entry"]["level"] in ("error", "warning"):
                out.append("log: " + p["entry"]["text"])
        return out

    def log_text(self):
        self.log.flush()
        self.log.seek(0)
        return self.log.read()[-4000:]

    def close(self):
        try:
            self.proc.terminate()
            self.proc.wait(timeout=10)
        except Exception:
            self.proc.kill()
        os.close(self._to_chrome)
        os.close(self._from_chrome)
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
