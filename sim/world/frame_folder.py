"""The simulator's frame folder: stereo frames with their exact truth, one file per frame and
stream, as ``stereonav render`` and ``stereonav episode --frames`` write it::

    left/NNNNNN.png, right/NNNNNN.png   images as the rig's lens model delivers them (RGB)
    depth/NNNNNN.pfm                    z-depth of the rectified left camera, m (inf = none)
    disparity/NNNNNN.pfm                f·B/Z in the rectified left image, px (inf = none)
    poses.jsonl                         per frame: index, t_left, t_right, x, y, yaw,
                                        T_world_cam, and what an episode's agent sent on it

NNNNNN is the frame's index. The Pi tools' fake cameras serve such a folder (``stereonav pi
stream --fake-from``: the seam between ``sim`` and ``hardware`` is this layout).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from stereo.atomic import write_text_atomic
from stereo.datasets import write_pair
from stereo.io import write_image, write_pfm
from stereo.rectify import Rectifier

POSES_NAME = "poses.jsonl"


class FrameFolder:
    """Writes frames (:class:`sim.world.rig.SimFrame`, with truth) into ``folder`` (new or
    staged by the caller); :meth:`close` writes poses.jsonl."""

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        self._poses: list[str] = []

    def write(self, frame: Any, **extra: Any) -> None:
        """One frame; ``extra`` goes into its poses.jsonl record (JSON values)."""
        name = f"{frame.index:06d}"
        write_image(self.folder / "left" / f"{name}.png", frame.left)
        write_image(self.folder / "right" / f"{name}.png", frame.right)
        write_pfm(self.folder / "depth" / f"{name}.pfm", frame.truth.depth)
        write_pfm(self.folder / "disparity" / f"{name}.pfm", frame.truth.disparity)
        x, y, yaw = (float(v) for v in frame.truth.pose)
        self._poses.append(json.dumps({
            "index": frame.index, "t_left": frame.t_left, "t_right": frame.t_right,
            "x": x, "y": y, "yaw": yaw, "T_world_cam": frame.truth.T_world_cam.tolist(),
            **extra}))

    def close(self) -> None:
        write_text_atomic(self.folder / POSES_NAME, "".join(p + "\n" for p in self._poses))


class BenchmarkExport:
    """Writes frames (with truth) into ``folder`` in a public benchmark's layout
    (:func:`stereo.datasets.write_pair`: ``middlebury``, ``kitti`` or ``eth3d``), the images
    rectified through the rig's calibration so that they and the truth line up as the
    benchmarks' do. Frame NNNNNN is scene ``NNNNNN`` (``NNNNNN_10`` in KITTI)."""

    def __init__(self, folder: str | Path, layout: str, calibration: Any) -> None:
        self.folder, self.layout = Path(folder), layout
        self._rectifier = Rectifier(calibration)
        P1, P2 = calibration.P1, calibration.P2
        self._geometry = {"focal": float(P1[0, 0]), "baseline": calibration.rectified_baseline,
                          "principal": (float(P1[0, 2]), float(P2[0, 2]), float(P1[1, 2]))}

    def write(self, frame: Any) -> None:
        left, right = self._rectifier.rectify(frame.left, frame.right)
        write_pair(self.folder, self.layout, f"{frame.index:06d}", left, right,
                   frame.truth.disparity, **self._geometry)

    def close(self) -> None:
        """Nothing left to write (each frame is complete)."""
