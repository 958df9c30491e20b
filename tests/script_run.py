"""Run a user's script in a subprocess, as a user would: this checkout importable, a timeout,
and every process it started (workers hung in native code included) killed when it is over."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: Long enough for a slow CI machine, short enough that a hang fails instead of stalling.
TIMEOUT_S = 90


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def run_script(path: Path, text: str, *args: str, timeout: float = TIMEOUT_S
               ) -> subprocess.CompletedProcess:
    """Write ``text`` to ``path`` and run it with ``args`` (cwd: its folder). Fails the test
    when it runs past ``timeout`` or leaves a process behind; returns the finished process."""
    path.write_text(text)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])}
    proc = subprocess.Popen([sys.executable, str(path), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=path.parent, env=env,
                            start_new_session=True)
    name = " ".join([path.name, *args])
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        pytest.fail(f"{name} hung for {timeout} s:\n{err}")
    # Helpers (a forkserver, multiprocessing's resource tracker) exit once the script has;
    # a process of its group still there after that is a worker that never exited.
    deadline = time.monotonic() + 10
    while _group_alive(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    if _group_alive(proc.pid):
        os.killpg(proc.pid, signal.SIGKILL)
        pytest.fail(f"{name} left processes behind:\n{err}")
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)
