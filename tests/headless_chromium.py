"""Open a local HTML page in headless Chromium and report what a reader would see.

Talks the DevTools protocol over ``--remote-debugging-pipe`` (NUL-separated JSON on the
browser's fds 3 and 4), so console messages, uncaught exceptions and failed loads are events, not
scraped log lines. Used by the report test; no third-party client needed.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import select
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--remote-debugging-pipe"]

# Evaluated in the page once loaded: what rendered.
_PROBE = r"""JSON.stringify({
  tables: document.querySelectorAll('table').length,
  rows: document.querySelectorAll('tr').length,
  images: document.images.length,
  broken: Array.from(document.images).filter(i => !i.complete || i.naturalWidth === 0)
               .map(i => i.alt || i.src.slice(0, 40)),
  external: Array.from(document.querySelectorAll('[src],[href]'))
               .map(e => e.getAttribute('src') || e.getAttribute('href'))
               .filter(u => !u.startsWith('data:') && !u.startsWith('#')
                            && !/^[\w.-]+\.html$/.test(u)),
})"""


def find_chromium() -> str | None:
    return next((p for p in map(shutil.which, ("chromium", "chromium-browser")) if p), None)


@dataclass
class PageReport:
    tables: int = 0
    rows: int = 0
    images: int = 0
    broken: list[str] = field(default_factory=list)
    external: list[str] = field(default_factory=list)  # but links to pages beside this one
    errors: list[str] = field(default_factory=list)  # console errors, exceptions, failed loads


class _Pipe:
    def __init__(self, write_fd: int, read_fd: int):
        self.w, self.r = write_fd, read_fd
        self.buf = b""
        self.next_id = 0
        self.events: list[dict] = []

    def send(self, method: str, params: dict | None = None, session: str | None = None) -> int:
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.w, json.dumps(msg).encode() + b"\0")
        return self.next_id

    def _read(self, deadline: float) -> dict:
        while b"\0" not in self.buf:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.r], [], [], left)[0]:
                raise TimeoutError("chromium did not answer in time")
            chunk = os.read(self.r, 1 << 20)
            if not chunk:
                raise EOFError("chromium closed the pipe")
            self.buf += chunk
        raw, self.buf = self.buf.split(b"\0", 1)
        return json.loads(raw)

    def call(self, method: str, params: dict | None = None, session: str | None = None,
             timeout: float = 30.0) -> dict:
        want = self.send(method, params, session)
        deadline = time.monotonic() + timeout
        while True:
            msg = self._read(deadline)
            if msg.get("id") == want:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            self.events.append(msg)

    def wait_event(self, method: str, timeout: float = 30.0) -> dict:
        deadline = time.monotonic() + timeout
        for i, ev in enumerate(self.events):
            if ev.get("method") == method:
                return self.events.pop(i)
        while True:
            msg = self._read(deadline)
            if msg.get("method") == method:
                return msg
            self.events.append(msg)


def _errors(events: list[dict]) -> list[str]:
    out = []
    for ev in events:
        m, p = ev.get("method"), ev.get("params", {})
        if m == "Runtime.exceptionThrown":
            out.append("exception: " + p["exceptionDetails"].get("text", ""))
        elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console: " + " ".join(str(a.get("value", a.get("description", "")))
                                              for a in p.get("args", [])))
        elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
            out.append("log: " + p["entry"].get("text", ""))
    return out


def open_page(page: Path, profile_dir: Path, timeout: float = 60.0) -> PageReport:
    """Load ``page`` (a local file) in headless Chromium and report tables, images and errors."""
    exe = find_chromium()
    if exe is None:
        raise FileNotFoundError("chromium is not installed")
    # fds >= 10, so bash's "3<&N 4>&M" never overwrites one of its own sources (dash cannot
    # redirect fds above 9: hence bash).
    fds = []
    for fd in (*os.pipe(), *os.pipe()):
        fds.append(fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10))
        os.close(fd)
    to_browser_r, to_browser_w, from_browser_r, from_browser_w = fds
    cmd = ["bash", "-c", f'exec "$0" "$@" 3<&{to_browser_r} 4>&{from_browser_w}', exe, *FLAGS,
           f"--user-data-dir={profile_dir}", "about:blank"]
    proc = subprocess.Popen(cmd, pass_fds=(to_browser_r, from_browser_w),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(to_browser_r)
    os.close(from_browser_w)
    pipe = _Pipe(to_browser_w, from_browser_r)
    try:
        targets = pipe.call("Target.getTargets", timeout=timeout)["targetInfos"]
        target = next(t["targetId"] for t in targets if t["type"] == "page")
        session = pipe.call("Target.attachToTarget", {"targetId": target, "flatten": True})[
            "sessionId"]
        for domain in ("Runtime", "Log", "Page"):
            pipe.call(f"{domain}.enable", session=session)
        pipe.call("Page.navigate", {"url": page.resolve().as_uri()}, session=session)
        pipe.wait_event("Page.loadEventFired", timeout=timeout)
        probe = pipe.call("Runtime.evaluate", {"expression": _PROBE, "returnByValue": True},
                          session=session)
        data = json.loads(probe["result"]["value"])
        report = PageReport(**data, errors=_errors(pipe.events))
        with contextlib.suppress(EOFError, TimeoutError, RuntimeError):
            pipe.call("Browser.close", timeout=5)
        return report
    finally:
        os.close(to_browser_w)
        os.close(from_browser_r)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
