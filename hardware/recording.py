"""The on-disk layout of a recording: numbered JPEGs, a JSON-lines index and a summary.

A camera's folder holds ``000000.jpg, 000001.jpg, ...``, ``index.jsonl`` with one line per saved
frame — ``{"seq": 12, "file": "000012.jpg", "t": 1234.567891}`` (t: sensor timestamp, s,
CLOCK_MONOTONIC of the Pi that recorded it) — and ``stream.json`` (camera, fps, the start
time on the same clock, and the final counts). The index is appended line by line as frames
arrive; a crash can only leave its last line incomplete, which readers skip. A paired
recording (``stereonav pi pair``) has ``left/``, ``right/`` and an ``index.jsonl`` whose lines
carry ``"t_left"`` and ``"t_right"``.

An index's ``file`` fields name files inside its own folder: readers refuse (InputFileError
naming the index, the line and the value) an absolute path, a ``..`` component and a symlink
that resolves outside the folder (:func:`recording_file`), so a crafted index cannot make
``stereonav pi pair`` copy, or a replay read, any other file.
"""

from __future__ import annotations

import json
import logging
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from stereo.atomic import write_text_atomic
from stereo.errors import InputFileError

logger = logging.getLogger(__name__)

INDEX_NAME = "index.jsonl"
META_NAME = "stream.json"


@dataclass(frozen=True)
class IndexEntry:
    """One saved frame: sequence number, file name (in the index's folder), time in s or None."""

    seq: int
    file: str
    t: float | None


class IndexWriter:
    """Append index lines to ``folder/index.jsonl``, flushed per line."""

    def __init__(self, folder: str | os.PathLike[str]) -> None:
        self.path = Path(folder) / INDEX_NAME
        self._f: IO[str] | None = open(self.path, "a", encoding="utf-8")  # noqa: SIM115

    def append(self, record: dict[str, Any]) -> None:
        assert self._f is not None, "index is closed"
        self._f.write(json.dumps(record, separators=(",", ":")) + "\n")
        self._f.flush()

    def close(self) -> None:
        if self._f is not None:
            self._f.flush()
            os.fsync(self._f.fileno())
            self._f.close()
            self._f = None


def recording_file(folder: str | os.PathLike[str], name: Any, index: str | os.PathLike[str],
                   line: int) -> Path:
    """``folder/name`` for the ``file`` field on line ``line`` of ``index``: a relative path that
    stays inside ``folder`` with symlinks resolved; anything else raises InputFileError naming
    the index, the line and the value (the folder itself may be a symlink)."""
    folder = Path(folder)
    where = f"{index}:{line}: file {name!r}"
    if not isinstance(name, str) or not name.strip() or "\0" in name:
        raise InputFileError(f"{where}: expected the name of a file in {folder}")
    if Path(name).is_absolute():
        raise InputFileError(f"{where} is an absolute path (an index names files inside its "
                             f"recording folder {folder})")
    if ".." in Path(name).parts:
        raise InputFileError(f"{where} leads outside the recording folder {folder} ('..')")
    try:
        root, target = folder.resolve(), (folder / name).resolve()
    except (OSError, RuntimeError) as exc:  # a symlink loop
        raise InputFileError(f"{where}: cannot be resolved ({exc})") from None
    if target == root:
        raise InputFileError(f"{where}: names the recording folder itself, not a file")
    if not target.is_relative_to(root):
        raise InputFileError(f"{where} is a link that resolves outside the recording folder "
                             f"{folder}")
    return folder / name


def read_index_lines(path: str | os.PathLike[str]) -> list[tuple[int, dict[str, Any]]]:
    """(line number, record) of each record of a JSON-lines index; an incomplete last line (a
    crash) is skipped."""
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise InputFileError(f"{p}: cannot read ({exc.strerror or exc})") from None
    records = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
            if not isinstance(rec, dict):
                raise ValueError("not an object")
        except ValueError:
            if n == len(lines):
                logger.warning("%s:%d: incomplete last line skipped", p, n)
                break
            raise InputFileError(f"{p}:{n}: not a JSON object: {line[:60]!r}") from None
        records.append((n, rec))
    return records


def read_index_records(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The records of a JSON-lines index; an incomplete last line (a crash) is skipped."""
    return [rec for _, rec in read_index_lines(path)]


def read_index(folder: str | os.PathLike[str]) -> list[IndexEntry]:
    """The frames of one camera's recording, from ``folder/index.jsonl`` (each ``file`` checked
    by :func:`recording_file`)."""
    path = Path(folder) / INDEX_NAME
    entries = []
    for n, rec in read_index_lines(path):
        try:
            t = rec.get("t")
            entry = IndexEntry(int(rec["seq"]), rec["file"], None if t is None else float(t))
        except (KeyError, TypeError, ValueError, OverflowError):
            shown = repr(rec) if len(repr(rec)) <= 80 else repr(rec)[:77] + "..."
            raise InputFileError(
                f"{path}:{n}: a record needs 'seq', 'file' and 't', got {shown}") from None
        if entry.t is not None and not math.isfinite(entry.t):
            raise InputFileError(f"{path}:{n}: t {entry.t!r} is not a finite time")
        recording_file(folder, entry.file, path, n)
        entries.append(entry)
    return entries


def write_meta(folder: str | os.PathLike[str], meta: dict[str, Any]) -> None:
    write_text_atomic(Path(folder) / META_NAME, json.dumps(meta, indent=2) + "\n")


def read_meta(folder: str | os.PathLike[str]) -> dict[str, Any] | None:
    """``folder/stream.json``, or None when there is none."""
    path = Path(folder) / META_NAME
    if not path.exists():
        return None
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InputFileError(f"{path}: not a readable JSON file ({exc})") from None
    if not isinstance(meta, dict):
        raise InputFileError(f"{path}: expected a JSON object")
    return meta


def ensure_new_recording(folder: str | os.PathLike[str]) -> Path:
    """Create ``folder`` for a new recording; one that already holds frames is an error."""
    p = Path(folder)
    if (p / INDEX_NAME).exists() or any(p.glob("*.jpg")):
        raise InputFileError(f"{p}: already holds a recording; choose another --out "
                             "(recordings are never overwritten)")
    p.mkdir(parents=True, exist_ok=True)
    return p
