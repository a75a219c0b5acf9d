"""Headless Chromium for the tests: where it is, and a tiny DevTools client over a pipe.

:func:`find_chromium` and :func:`ensure_chromium` locate (or install with apt-get) Debian's
``chromium``. :class:`Browser` starts one headless Chromium with ``--remote-debugging-pipe``
(the DevTools protocol as NUL-terminated JSON on file descriptors 3 and 4, no network port and
no dependency beyond the standard library), opens pages at a given viewport and evaluates
JavaScript in them. :data:`LAYOUT_PROBE` is the measurement the report's and the site's tests
make in the browser: the page's width against the viewport, the elements that stick out of
the viewport, the tables and code blocks wider than their box and what the reader sees of raw
``<!-- ... -->`` markers.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
import time

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--disable-extensions", "--mute-audio"]


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        path = shutil.which(name)
        if path:
            return path
    return None


def ensure_chromium():
    """Path of a headless-capable Chromium, installed with apt-get when absent.

    Returns ``(path, None)``, or ``(None, reason)`` when it is absent and cannot be installed
    (the caller fails with the reason: the rendering is part of what the project promises).
    """
    path = find_chromium()
    if path:
        return path, None
    if shutil.which("apt-get") is None:
        return None, ("chromium is not installed and apt-get is not available: install "
                      "Debian's 'chromium' package to run the browser tests")
    prefix = [] if os.geteuid() == 0 else ["sudo", "-n"]
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    log = []
    for cmd in (["apt-get", "update", "-qq"], ["apt-get", "install", "-y", "-qq", "chromium"]):
        r = subprocess.run(prefix + cmd, capture_output=True, text=True, env=env, timeout=900)
        log.append(r.stdout[-2000:] + r.stderr[-2000:])
        if r.returncode != 0 and cmd[1] == "install":
            return None, (f"could not install chromium with apt-get: {' '.join(prefix + cmd)} "
                          f"exited {r.returncode}:\n" + "\n".join(log))
    path = find_chromium()
    return (path, None) if path else (None, "apt-get install chromium succeeded but no "
                                            "chromium executable is on PATH")


class BrowserError(RuntimeError):
    pass


class Browser:
    """One headless Chromium driven through the DevTools protocol on a pipe.

    Parameters
    ----------
    executable : str
        The Chromium binary.
    width, height : int
        The viewport [CSS px] of every page opened.

    Examples
    --------
    >>> with Browser(find_chromium()) as b:                           # doctest: +SKIP
    ...     b.open("file:///tmp/page.html")
    ...     b.evaluate("document.documentElement.scrollWidth")
    """

    def __init__(self, executable: str, width: int = 1400, height: int = 900,
                 timeout: float = 60.0):
        self.width, self.height, self.timeout = width, height, timeout
        self._profile = tempfile.mkdtemp(prefix="tr-chromium-")
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()

        def fds():  # the child reads commands on 3 and writes answers on 4
            a, b = os.dup(to_child_r), os.dup(from_child_w)  # (either may be 3 or 4 already)
            os.dup2(a, 3)
            os.dup2(b, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)

        self._proc = subprocess.Popen(
            [executable, *FLAGS, f"--user-data-dir={self._profile}",
             f"--window-size={width},{height}", "--remote-debugging-pipe", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
            preexec_fn=fds, close_fds=False)  # (the fds Python opens are not inherited)
        os.close(to_child_r)
        os.close(from_child_w)
        self._buf = b""
        self._id = 0
        self._events: list[dict] = []
        target = self._call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self._session = self._call("Target.attachToTarget",
                                   {"targetId": target, "flatten": True})["sessionId"]
        self._call("Page.enable", session=True)
        self._call("Emulation.setDeviceMetricsOverride",
                   {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False},
                   session=True)

    # -- the protocol --------------------------------------------------------------------------
    def _read(self, deadline):
        while b"\0" not in self._buf:
            if time.monotonic() > deadline:
                raise BrowserError(f"chromium did not answer within {self.timeout:g} s")
            chunk = os.read(self._from_child, 1 << 20)
            if not chunk:
                err = self._proc.stderr.read().decode(errors="replace")[-3000:] \
                    if self._proc.poll() is not None else ""
                raise BrowserError(f"chromium closed its pipe: {err}")
            self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def _call(self, method, params=None, session=False):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = self._session
        os.write(self._to_child, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + self.timeout
        while True:
            reply = self._read(deadline)
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self._events.append(reply)

    def _wait_event(self, method):
        deadline = time.monotonic() + self.timeout
        while True:
            for i, ev in enumerate(self._events):
                if ev.get("method") == method:
                    del self._events[: i + 1]
                    return ev
            self._events.clear()
            self._events.append(self._read(deadline))

    # -- pages ---------------------------------------------------------------------------------
    def open(self, url: str) -> None:
        """Load ``url`` and wait for its load event."""
        self._events.clear()
        res = self._call("Page.navigate", {"url": url}, session=True)
        if res.get("errorText"):
            raise BrowserError(f"{url}: {res['errorText']}")
        self._wait_event("Page.loadEventFired")

    def evaluate(self, expression: str):
        """The value of a JavaScript expression in the open page (JSON-serialisable)."""
        res = self._call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                              "awaitPromise": True}, session=True)
        if "exceptionDetails" in res:
            raise BrowserError(f"{expression[:80]}...: {res['exceptionDetails']}")
        return res["result"].get("value")

    def layout(self, url: str) -> dict:
        """:data:`LAYOUT_PROBE` of ``url``."""
        self.open(url)
        return self.evaluate(LAYOUT_PROBE)

    def close(self) -> None:
        if self._proc.poll() is None:
            try:
                self._call("Browser.close")
            except (BrowserError, OSError):
                pass
            try:
                self._proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._proc.kill()
                self._proc.wait()
        for fd in (self._to_child, self._from_child):
            try:
                os.close(fd)
            except OSError:
                pass
        self._proc.stderr.close()
        shutil.rmtree(self._profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


#: JavaScript measuring a loaded page: ``width`` (documentElement.scrollWidth) against
#: ``viewport`` (innerWidth) [CSS px]; ``sticking_out``: the outermost elements whose right
#: edge passes the viewport (tag, class, width, start of their text); ``wide_tables``: tables
#: wider than the box they sit in, and whether that box scrolls them (``scrolls``); ``clipped``:
#: code blocks whose text is wider than their box; ``markers``: raw ``<!--`` or
#: ``BEGIN/END GENERATED`` text a reader sees.
LAYOUT_PROBE = r"""
(() => {
  const vw = window.innerWidth, out = {width: document.documentElement.scrollWidth,
                                       viewport: vw, sticking_out: [], wide_tables: [],
                                       clipped: [], markers: []};
  const text = e => (e.innerText || e.textContent || "").replace(/\s+/g, " ").trim().slice(0, 80);
  const scrolls = e => { for (let p = e.parentElement; p; p = p.parentElement) {
      const s = getComputedStyle(p);
      if (/(auto|scroll)/.test(s.overflowX) && p.clientWidth < e.getBoundingClientRect().width + 0.5)
        return true;
      if (p === document.body) return false; } return false; };
  // an element whose box a scrolling or clipping ancestor inside the viewport holds
  const held = e => { for (let p = e.parentElement; p && p !== document.body; p = p.parentElement) {
      if (getComputedStyle(p).overflowX !== "visible" && p.getBoundingClientRect().right <= vw + 0.5)
        return true; } return false; };
  for (const e of document.body.querySelectorAll("*")) {
    const r = e.getBoundingClientRect(), up = e.parentElement;
    if (r.right > vw + 0.5 && r.width > 0 && getComputedStyle(e).visibility !== "hidden"
        && !(up && up !== document.body && up.getBoundingClientRect().right > vw + 0.5) && !held(e))
      out.sticking_out.push({tag: e.tagName.toLowerCase(), cls: String(e.className).slice(0, 60),
                             right: Math.round(r.right), text: text(e)});
  }
  for (const t of document.body.querySelectorAll("table")) {
    const box = t.parentElement, w = t.getBoundingClientRect().width;
    if (w > box.clientWidth + 0.5)
      out.wide_tables.push({width: Math.round(w), box: box.clientWidth, scrolls: scrolls(t),
                            text: text(t)});
  }
  for (const p of document.body.querySelectorAll("pre")) {
    if (p.scrollWidth > p.clientWidth + 1)
      out.clipped.push({width: p.scrollWidth, box: p.clientWidth, text: text(p)});
  }
  const seen = document.body.innerText;
  for (const m of seen.matchAll(/<!--|-->|(BEGIN|END) GENERATED/g))
    out.markers.push(seen.slice(Math.max(0, m.index - 30), m.index + 50).replace(/\s+/g, " "));
  return out;
})()
"""
