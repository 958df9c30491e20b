"""Replay recorded ``left/`` and ``right/`` image folders as a frame source.

The seeds' offline runs read numbered images from PATH_L and PATH_R; :class:`FolderSource`
does the same for the whole stack. Pairs are the file names present in both folders, in natural
order (names with no partner are logged and skipped). Timestamps come from the recording's
index when there is one — ``DIR/index.jsonl`` of a paired recording (``t_left``, ``t_right``),
or ``left/index.jsonl`` and ``right/index.jsonl`` of a one-Pi stereo stream (``t``) — and
otherwise from the frame number (the digits of the name, else the position) at a nominal fps.

Only files inside the recording are read: an index ``file`` that is absolute, has a ``..`` or
resolves outside its folder (:func:`hardware.recording.recording_file`), and an image that is a
symlink resolving outside its ``left/`` or ``right/`` folder, raise InputFileError naming them.
"""

from __future__ import annotations

import json
import logging
import math
import os
import re
from pathlib import Path

import numpy as np

from hardware.recording import INDEX_NAME, read_index_lines, recording_file
from stereo.calibration_images import find_pairs
from stereo.errors import ImageSizeError, InputFileError
from stereo.frame import FrameSourceBase, StereoFrame
from stereo.io import read_image

logger = logging.getLogger(__name__)


def _times_by_name(folder: Path) -> dict[str, tuple[float | None, float | None]]:
    """{file name: (t_left, t_right)} from whichever index the recording has."""
    index = folder / INDEX_NAME
    if index.exists():
        out: dict[str, tuple[float | None, float | None]] = {}
        for n, r in read_index_lines(index):
            if "file" in r:
                for side in ("left", "right"):  # a paired name is the same on both sides
                    recording_file(folder / side, r["file"], index, n)
                out[r["file"]] = (_time(r, "t_left", index, n), _time(r, "t_right", index, n))
        return out
    times: dict[str, list[float | None]] = {}
    for k, side in enumerate(("left", "right")):
        index = folder / side / INDEX_NAME
        if index.exists():
            for n, r in read_index_lines(index):
                recording_file(folder / side, r.get("file"), index, n)
                times.setdefault(r["file"], [None, None])[k] = _time(r, "t", index, n)
    return {name: (t[0], t[1]) for name, t in times.items()}


def _start_time(folder: Path) -> float | None:
    """When the recording started on its frames' clock, s: ``pairing.json``'s ``start_t`` (a
    paired recording) or ``left/stream.json``'s (a one-Pi stereo stream); None when unknown."""
    for meta in (folder / "pairing.json", folder / "left" / "stream.json"):
        if meta.is_file():
            try:
                value = json.loads(meta.read_text(encoding="utf-8")).get("start_t")
            except (OSError, ValueError, AttributeError):
                raise InputFileError(f"{meta}: not a JSON object") from None
            return _time({"start_t": value}, "start_t", meta, 1)
    return None


def _time(record: dict, key: str, index: Path, line: int, what: str = "a finite time in s",
          ) -> float | None:
    """A record's time field in s (None when absent); anything but a finite number is refused
    (``what`` it should be, in the message)."""
    value = record.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float) \
            or not math.isfinite(value):
        raise InputFileError(f"{index}:{line}: {key} {value!r} is not {what}")
    return float(value)


def _inside_side_folders(pairs) -> None:
    """Refuse an image that is a symlink resolving outside its left/ or right/ folder."""
    roots: dict[Path, Path] = {}
    for pair in pairs:
        for path in (pair.left, pair.right):
            parent = path.parent
            root = roots.setdefault(parent, parent.resolve())
            target = path.resolve()
            if not target.is_relative_to(root):
                raise InputFileError(f"{path}: a link that resolves outside the recording "
                                     f"folder {parent} (replay reads only the recording's "
                                     "own files)")


class FolderSource(FrameSourceBase):
    """Stereo frames from ``folder/left/NAME`` and ``folder/right/NAME``.

    fps: the nominal frame rate used for frames without recorded timestamps, Hz.
    Frames are (H, W, 3) uint8 RGB; a pair whose images differ in size raises ImageSizeError.
    ``len()`` is the number of pairs; ``read()`` raises StopIteration after the last.
    """

    def __init__(self, folder: str | os.PathLike[str], *, fps: float = 30.0) -> None:
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise InputFileError(f"{self.folder}: recording folder not found")
        discovery = find_pairs(self.folder)
        for path, why in discovery.unmatched:
            logger.warning("%s skipped: %s", path, why)
        _inside_side_folders(discovery.pairs)
        self.pairs = discovery.pairs
        self.unmatched = discovery.unmatched
        self.fps = float(fps)
        self._times = _times_by_name(self.folder)
        self.start_t = _start_time(self.folder)
        self._next = 0

    def __len__(self) -> int:
        return len(self.pairs)

    def frame_number(self, position: int) -> int:
        """The number in the pair's name (``000123.jpg`` -> 123), else its position."""
        digits = re.findall(r"\d+", Path(self.pairs[position].name).stem)
        return int(digits[-1]) if digits else position

    def read(self) -> StereoFrame:
        if self._next >= len(self.pairs):
            raise StopIteration
        k = self._next
        self._next += 1
        pair = self.pairs[k]
        left, right = read_image(pair.left), read_image(pair.right)
        if left.shape != right.shape:
            raise ImageSizeError(f"{pair.left} is {left.shape[1]}x{left.shape[0]} px but "
                                 f"{pair.right} is {right.shape[1]}x{right.shape[0]} px")
        number = self.frame_number(k)
        t_nominal = number / self.fps
        t_left, t_right = self._times.get(pair.name, (None, None))
        return StereoFrame(left, right,
                           t_nominal if t_left is None else float(t_left),
                           t_nominal if t_right is None else float(t_right), index=number)


class PoseLog:
    """A pose source that reads where the robot was from a file instead of dead reckoning: one
    JSON object per line with a time ``t`` (or ``t_left``), s since the recording started, and
    ``x``, ``y`` (m) and ``yaw`` (rad) — ``stereonav render``'s and ``episode --frames``'
    poses.jsonl, or a motion-capture export in that form. A frame's pose is the latest one at
    or before its time since ``start_t`` (the recording's start on the frames' clock,
    :attr:`FolderSource.start_t`; None: the first frame's time)."""

    def __init__(self, path: str | os.PathLike[str], start_t: float | None = None) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise InputFileError(f"{self.path}: pose file not found (--poses)")
        rows = []
        for n, record in read_index_lines(self.path):
            key = "t" if "t" in record else "t_left"
            values = [_time(record, k, self.path, n, "a finite number")
                      for k in (key, "x", "y", "yaw")]
            if any(v is None for v in values):
                raise InputFileError(f"{self.path}:{n}: expected numbers t (s), x, y (m) and "
                                     "yaw (rad)")
            rows.append(values)
        if not rows:
            raise InputFileError(f"{self.path}: no poses")
        rows.sort(key=lambda r: r[0])
        table = np.array(rows, np.float64)
        self._t, self._poses = table[:, 0], table[:, 1:]
        self.start_t = start_t

    def pose(self, frame: StereoFrame, stereo: object = None) -> np.ndarray:
        if self.start_t is None:
            self.start_t = frame.t_left
        k = np.searchsorted(self._t, frame.t_left - self.start_t + 1e-6, side="right") - 1
        return self._poses[max(int(k), 0)].copy()
