"""Fake cameras that see the simulated world: frames served from a folder the simulator wrote.

The seam between ``sim`` and ``hardware`` is this folder layout (``hardware`` never imports
``sim``)::

    DIR/left/<name>.png     the left camera's frames (any image format), natural name order
    DIR/right/<name>.png    the right camera's, the same names
    DIR/poses.jsonl         optional: per frame a JSON object; ``t_left`` and ``t_right`` (s)
                            of the first line give the right camera's skew

``stereonav calib-session`` (one pair per view) and ``stereonav render`` / ``stereonav episode
--frames`` (one pair per frame, with poses.jsonl) write it. :class:`FolderFrames` checks the
layout; :class:`FolderBackend` makes the fake Picamera2 pair of :mod:`hardware.fakes` serve it:

- ``per_press``: view ``n`` from the ``n``-th button press on (``pi calib``: one pair per
  simulated press);
- otherwise the folder is a world replayed from the moment the command starts recording (``pi
  stream``, ``pi live``): at the configured frame rate, with sensor timestamps, the right camera
  shifted by the folder's skew. A reader that falls behind misses frames as on the rig; past
  the last frame the cameras show the last one (the commands ask no more frames than the
  folder has).
"""

from __future__ import annotations

import bisect
import json
import logging
import os
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hardware.fakes import FakeBackend
from stereo.calibration_images import IMAGE_SUFFIXES, natural_key
from stereo.errors import ImageSizeError, InputFileError
from stereo.io import read_image

logger = logging.getLogger(__name__)

SIDES = ("left", "right")
TIMES_NAME = "poses.jsonl"
#: Longest wait of the simulated button for the cameras to show the current view, s.
PRESS_WAIT_S = 10.0


def _images(folder: Path) -> dict[str, Path]:
    return {p.name: p for p in folder.iterdir()
            if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES}


@dataclass(frozen=True)
class FolderFrames:
    """The frame pairs of a simulated camera folder (see the module docstring).

    names: the shared file names in frame order; skew_s: t_right - t_left, s (0 without
    poses.jsonl); size: (width, height) px of every image (checked on the first pair).
    """

    folder: Path
    names: tuple[str, ...]
    skew_s: float
    size: tuple[int, int]

    @classmethod
    def open(cls, folder: str | os.PathLike[str]) -> FolderFrames:
        """Check the layout: left/ and right/ with the same image names; InputFileError (or
        ImageSizeError) naming the folder otherwise."""
        root = Path(folder)
        if not root.is_dir():
            raise InputFileError(f"{root}: fake camera folder not found" if not root.exists()
                                 else f"{root}: not a folder (--fake-from)")
        missing = [s for s in SIDES if not (root / s).is_dir()]
        if missing:
            raise InputFileError(
                f"{root}: no {' or '.join(f'{s}/' for s in missing)} folder: --fake-from "
                "expects left/ and right/ with images of the same names (the output of "
                "stereonav calib-session, render or episode --frames)")
        left, right = (_images(root / s) for s in SIDES)
        if not left and not right:
            raise InputFileError(f"{root}: no images in left/ and right/ (--fake-from)")
        if left.keys() != right.keys():
            alone = sorted(left.keys() ^ right.keys(), key=natural_key)
            raise InputFileError(
                f"{root}: {len(left)} left and {len(right)} right images, "
                f"{len(alone)} without a partner of the same name ({alone[0]} first): the "
                "cameras must see the same frames")
        names = tuple(sorted(left, key=natural_key))
        first = {s: read_image(root / s / names[0]) for s in SIDES}
        (h, w), (hr, wr) = first["left"].shape[:2], first["right"].shape[:2]
        if (h, w) != (hr, wr):
            raise ImageSizeError(f"{root}: left/{names[0]} is {w}x{h} px but right/{names[0]} "
                                 f"is {wr}x{hr} px")
        return cls(root, names, _skew(root / TIMES_NAME), (w, h))

    def __len__(self) -> int:
        return len(self.names)

    def require(self, count: int, asked: str) -> None:
        """Refuse a command that asks for more pairs than the folder holds."""
        if count > len(self):
            raise InputFileError(f"{self.folder}: {len(self)} frame pairs, fewer than "
                                 f"{asked} asks for ({count})")

    def check_size(self, size: tuple[int, int], field: str) -> None:
        """The camera must be configured for the folder's image size."""
        if tuple(size) != self.size:
            raise ImageSizeError(f"{self.folder}: frames are {self.size[0]}x{self.size[1]} px "
                                 f"but {field} is {size[0]}x{size[1]}")

    def image(self, side: str, index: int) -> np.ndarray:
        """Frame ``index`` (clipped to the last) of ``side``, (H, W, 3) uint8 RGB."""
        if index >= len(self.names):
            logger.warning("%s: past its last frame (%d): showing it again", self.folder,
                           len(self.names) - 1)
        return read_image(self.folder / side / self.names[min(index, len(self.names) - 1)])


def _skew(path: Path) -> float:
    """t_right - t_left of the first record of ``path``, s (0 without the file or the times)."""
    if not path.is_file():
        return 0.0
    with path.open(encoding="utf-8") as f:
        line = f.readline()
    try:
        record = json.loads(line)
        return float(record["t_right"]) - float(record["t_left"])
    except (ValueError, KeyError, TypeError):
        raise InputFileError(f"{path}:1: expected a JSON object with numbers t_left and "
                             f"t_right, s") from None


class FolderBackend(FakeBackend):
    """Fake cameras serving ``frames``; ``cameras`` maps side -> camera number.

    per_press: a frame exposed after the n-th button press (and before the next) shows view n
    (:meth:`press`; pi calib): chosen by its exposure time, not by when it is read, so the two
    cameras' frames of one instant show one view however late either is read; and press
    again only once every camera has delivered a frame exposed after the last press (a user
    waits for the feedback: on a loaded machine the capture of view n is never shown view
    n + 1). Otherwise
    the folder is a world that starts at :attr:`world_start_ns` (set it when the command starts
    consuming frames: the recording's start; until then, and before it, frame 0 shows): a frame
    exposed t s after it shows folder frame floor(t·fps), the right camera's exposure taken
    back by the folder's skew, so both cameras see the same world frame at one time.
    """

    def __init__(self, frames: FolderFrames, cameras: dict[str, int], *,
                 per_press: bool = False) -> None:
        super().__init__(cameras=max(cameras.values()) + 1, scene=self._image,
                         start_offset_s={cameras["right"]: frames.skew_s}
                         if "right" in cameras else None)
        self.frames = frames
        self.side_of = {num: side for side, num in cameras.items()}
        self.per_press = per_press
        self.presses = 0
        self.world_start_ns: int | None = None
        self._pressed_ns: list[int] = []  # monotonic ns of each press
        self._seen: set[int] = set(cameras.values())  # cameras that showed the current view
        self._shown = threading.Condition()

    def press(self) -> None:
        """The next view (called just before each simulated button press), once every camera
        has shown the current one in a frame exposed after its press."""
        with self._shown:
            if not self._shown.wait_for(lambda: self._seen >= set(self.side_of),
                                        timeout=PRESS_WAIT_S):
                logger.warning("fake button: pressed again after %.0f s without a frame of "
                               "view %d from every camera", PRESS_WAIT_S, self.presses - 1)
            self.presses += 1
            self._pressed_ns.append(time.monotonic_ns())
            self._seen = set()

    def frame_of(self, camera: int, k: int, exposed_ns: int, period_ns: int) -> int:
        if self.per_press:
            with self._shown:
                after = bisect.bisect_right(self._pressed_ns, exposed_ns)  # presses before it
                if after == len(self._pressed_ns):
                    self._seen.add(camera)
                    self._shown.notify_all()
                return max(after - 1, 0)
        if self.world_start_ns is None:
            return 0
        since = exposed_ns - self.start_delay_ns(camera) - self.world_start_ns
        return max(since // period_ns, 0)

    def _image(self, camera: int, index: int, size: tuple[int, int]) -> np.ndarray:
        return self.frames.image(self.side_of[camera], index)
