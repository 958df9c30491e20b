"""MP4 videos of episodes, written atomically (a temporary file renamed on success)."""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np

from stereo.atomic import StagedOutput, discard, publish, staged_path
from stereo.errors import InputFileError


class VideoWriter(StagedOutput):
    """Write RGB frames of one size to an MP4 file (MPEG-4 part 2, OpenCV's FFmpeg backend).

    path: destination; fps: frames per second. Use as a context manager: the file appears under
    ``path`` only when the block ends without an error.
    """

    def __init__(self, path: str | os.PathLike[str], fps: float) -> None:
        self.path = Path(path)
        self.fps = float(fps)
        self._tmp = staged_path(self.path, suffix=".mp4")  # FFmpeg picks the container by suffix
        self._writer: cv2.VideoWriter | None = None
        self._size: tuple[int, int] | None = None
        self.frames = 0

    def write(self, rgb: np.ndarray) -> None:
        """rgb: (H, W, 3) uint8; every frame must have the first frame's size."""
        h, w = rgb.shape[:2]
        if self._writer is None:
            self._size = (w, h)
            self._writer = cv2.VideoWriter(str(self._tmp), cv2.VideoWriter_fourcc(*"mp4v"),
                                           self.fps, self._size)
            if not self._writer.isOpened():
                raise InputFileError(f"{self.path}: cannot write an MP4 video here "
                                     f"(OpenCV has no FFmpeg writer for it)")
        elif (w, h) != self._size:
            raise ValueError(f"video frame is {w}x{h}, the video is {self._size[0]}x"
                             f"{self._size[1]}")
        self._writer.write(np.ascontiguousarray(rgb[..., ::-1]))
        self.frames += 1

    def close(self) -> None:
        """Finish the file and move it onto ``path`` (nothing is written without frames)."""
        if self._writer is not None:
            self._writer.release()
            self._writer = None
            publish(self._tmp, self.path)
        else:
            self.abort()

    def abort(self) -> None:
        if self._writer is not None:
            self._writer.release()
            self._writer = None
        discard(self._tmp)

