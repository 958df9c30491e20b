"""The command line's contract on bad input, for the table-driven tests of every command.

A bad input (a missing or broken file, a value out of range, an output location that cannot be
written) must end with exit status 2 and exactly one line on stderr that names the culprit, no
traceback, nothing on stdout that claims success, and no file created or changed anywhere under
the folder the command ran in.

Each table row is a :class:`Case`; :func:`check_bad_input` runs it as a user would, in a fresh
``stereonav`` process (so OpenCV's and libjpeg's own writes to stderr count too).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

ENV = {**os.environ, "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}


@dataclass(frozen=True)
class Case:
    """One bad input. argv: the arguments after ``stereonav`` (paths relative to the folder the
    command runs in); message: a regex the one stderr line must match (search); setup: makes the
    inputs in that folder before the run; fsize: the run's RLIMIT_FSIZE in bytes, a disk that
    fills up (a write past it fails with EFBIG, "File too large"; Python ignores SIGXFSZ)."""

    id: str
    argv: tuple[str, ...]
    message: str
    setup: Callable[[Path], None] | None = None
    fsize: int | None = None


def tree(folder: Path) -> dict[str, tuple[int, int]]:
    """Every file and folder below ``folder``: relative path -> (size, mtime_ns) of a file,
    (0, 0) of a folder (a folder's mtime changes when a staged file is created and dropped)."""
    out = {}
    for p in sorted(folder.rglob("*")):
        st = p.lstat()
        out[str(p.relative_to(folder))] = (0, 0) if p.is_dir() else (st.st_size, st.st_mtime_ns)
    return out


def run_stereonav(argv: tuple[str, ...] | list[str], cwd: Path, timeout: float = 120,
                  fsize: int | None = None) -> subprocess.CompletedProcess[str]:
    """``stereonav ARGV`` in ``cwd`` as a separate process (files limited to ``fsize``
    bytes when given)."""
    def limit() -> None:
        import resource

        resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))

    return subprocess.run([sys.executable, "-m", "stereo.console", *argv], cwd=cwd, env=ENV,
                          capture_output=True, text=True, timeout=timeout,
                          preexec_fn=None if fsize is None else limit)


def check_bad_input(case: Case, folder: Path) -> str:
    """Run ``case`` in ``folder`` and assert the contract; returns the stderr line."""
    if case.setup is not None:
        case.setup(folder)
    before = tree(folder)
    proc = run_stereonav(case.argv, folder, fsize=case.fsize)
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert "Traceback" not in proc.stderr, proc.stderr
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert len(lines) == 1, proc.stderr
    assert re.search(case.message, lines[0]), lines[0]
    assert tree(folder) == before, "the command created or changed files"
    return lines[0]
