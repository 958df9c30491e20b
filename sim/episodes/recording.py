"""Rerun recordings of episodes (``.rrd`` files, opened with ``rerun out.rrd``).

Everything is logged on two timelines, ``sim_time`` (simulated seconds) and ``step``. Entities:

- ``world``: REP-103 axes (z up). ``world/map/truth`` (static) and ``world/map/estimate`` are
  grid maps with the ROS OccupancyGrid convention (0 free, 100 occupied, 255 unknown);
  ``world/robot`` is the robot pose with its footprint; ``world/camera`` the left camera's pose
  (OpenCV axes, pinhole with the rectified intrinsics) with its rectified image;
  ``world/points`` the point cloud in the world frame; ``world/path/planned`` and
  ``world/path/driven`` the paths; ``world/goal`` the goal.
- ``images/{left,right}``: the raw pair; ``images/disparity/{estimate,truth}`` colour-mapped
  disparity (turbo over [0, max disparity], black = invalid), all JPEG-compressed;
  ``images/depth/{estimate,truth}`` depth images (16-bit mm PNG, 0 = no surface).
- ``metrics/<name>``: one scalar time series per metric; ``events``: a text log of the
  recovery behaviours started, safety stops and giving up (:func:`sim.episodes.runner
  .step_event`).

The file is written beside its destination under a temporary name and renamed onto it only when
the recording is closed without error, so a crash never leaves a half-written ``.rrd``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

import cv2
import numpy as np

from planning.grid import OccupancyMap
from stereo.atomic import StagedOutput, discard, publish, staged_path
from stereo.frame import StereoFrame

#: At most this many points of a cloud are logged per frame (evenly strided).
MAX_POINTS = 20_000
#: JPEG quality of the logged colour images (the raw pair, colour-mapped disparity).
JPEG_QUALITY = 90


def grid_values(occupancy: OccupancyMap) -> np.ndarray:
    """(rows, cols) uint8 in the ROS OccupancyGrid convention: 0 free, 100 occupied, 255 unknown."""
    out = np.zeros(occupancy.grid.shape, np.uint8)
    out[occupancy.unknown] = 255
    out[occupancy.occupied] = 100
    return out


def colorize(values: np.ndarray, vmax: float) -> np.ndarray:
    """(H, W) float, NaN = invalid -> (H, W, 3) uint8 RGB, turbo over [0, vmax], invalid black."""
    v = np.asarray(values, np.float32)
    valid = np.isfinite(v)
    scaled = np.clip(np.where(valid, v, 0.0) * (255.0 / max(vmax, 1e-9)), 0, 255).astype(np.uint8)
    rgb = cv2.cvtColor(cv2.applyColorMap(scaled, cv2.COLORMAP_TURBO), cv2.COLOR_BGR2RGB)
    rgb[~valid] = 0
    return rgb


class EpisodeRecorder(StagedOutput):
    """Log one or more episodes to a ``.rrd`` file; use as a context manager.

    path: destination ``.rrd``; recording_id: fixed id (so the same episode gives the same
    recording identity); application_id: the name the viewer shows.
    """

    def __init__(self, path: str | os.PathLike[str], *, recording_id: str | None = None,
                 application_id: str = "stereonav") -> None:
        import rerun as rr

        self._rr = rr
        self.path = Path(path)
        self._tmp = staged_path(self.path)
        self._rec = rr.RecordingStream(application_id, recording_id=recording_id)
        self._rec.save(self._tmp)
        self._rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        self._max_disparity = 128.0
        self._closed = False

    # -- episode set-up -------------------------------------------------------------------
    def log_setup(self, *, truth_map: OccupancyMap, goal_xy: np.ndarray, robot_radius: float,
                  max_disparity: float = 128.0, prefix: str = "") -> None:
        """Static data of an episode: the ground-truth map, the goal, the robot's footprint.

        max_disparity: px, the top of the disparity colour scale. prefix: entity path prefix
        (e.g. ``"episode_1/"``) when several episodes share one recording.
        """
        rr = self._rr
        self._max_disparity = float(max_disparity)
        self._log_map(f"{prefix}world/map/truth", truth_map, static=True, opacity=1.0)
        gx, gy = (float(v) for v in np.asarray(goal_xy)[:2])
        self._rec.log(f"{prefix}world/goal",
                      rr.Points3D([[gx, gy, 0.02]], radii=0.06, colors=[[0, 200, 0]]),
                      static=True)
        self._rec.log(f"{prefix}world/robot/footprint",
                      rr.Cylinders3D(lengths=[0.05], radii=[robot_radius],
                                     centers=[[0.0, 0.0, 0.025]], colors=[[255, 160, 0]]),
                      static=True)

    def _log_map(self, entity: str, occupancy: OccupancyMap, *, static: bool,
                 opacity: float) -> None:
        rr = self._rr
        rows, cols = occupancy.grid.shape
        self._rec.log(entity, rr.GridMap(
            data=grid_values(occupancy).tobytes(),
            format=rr.components.ImageFormat(width=cols, height=rows, color_model="L",
                                             channel_datatype="U8"),
            cell_size=occupancy.grid.resolution,
            translation=[occupancy.grid.origin[0], occupancy.grid.origin[1], 0.0],
            colormap=rr.components.Colormap.RvizMap, opacity=opacity,
        ), static=static)

    # -- per step -------------------------------------------------------------------------
    def log_step(self, step: int, t: float, *, pose: np.ndarray, frame: StereoFrame | None = None,
                 K: np.ndarray | None = None, T_world_cam: np.ndarray | None = None,
                 disparity: np.ndarray | None = None, depth: np.ndarray | None = None,
                 points_world: np.ndarray | None = None, colors: np.ndarray | None = None,
                 occupancy: OccupancyMap | None = None, planned_xy: np.ndarray | None = None,
                 driven_xy: np.ndarray | None = None,
                 scalars: Mapping[str, float] | None = None, event: str = "",
                 prefix: str = "") -> None:
        """Log one step at simulated time ``t`` (s).

        pose: (x, y, yaw) robot pose, m and rad. frame: the raw pair and, when present, its
        truth (disparity, depth). K: (3, 3) rectified left intrinsics and T_world_cam: (4, 4)
        left camera pose (OpenCV axes) — the camera is drawn when both are given.
        disparity: (H, W) float32 px, depth: (H, W) float32 m (NaN = invalid): the estimates.
        points_world: (N, 3) float m with colors (N, 3) uint8. occupancy: the estimated map.
        planned_xy, driven_xy: (M, 2) world paths, m. scalars: metric name -> value.
        """
        rr, rec = self._rr, self._rec
        rec.set_time("step", sequence=int(step))
        rec.set_time("sim_time", duration=float(t))
        x, y, yaw = (float(v) for v in np.asarray(pose)[:3])
        rec.log(f"{prefix}world/robot", rr.Transform3D(
            translation=[x, y, 0.0], rotation_axis_angle=rr.RotationAxisAngle(
                axis=[0.0, 0.0, 1.0], radians=yaw)))
        if K is not None and T_world_cam is not None:
            T = np.asarray(T_world_cam, np.float64)
            h, w = (frame.left.shape[:2] if frame is not None
                    else (depth.shape if depth is not None else (0, 0)))
            rec.log(f"{prefix}world/camera",
                    rr.Transform3D(translation=T[:3, 3], mat3x3=T[:3, :3]),
                    rr.Pinhole(image_from_camera=np.asarray(K, np.float64), resolution=[w, h],
                               camera_xyz=rr.ViewCoordinates.RDF, image_plane_distance=0.3))
        if frame is not None:
            rec.log(f"{prefix}images/left", self._jpeg(frame.left))
            rec.log(f"{prefix}images/right", self._jpeg(frame.right))
            if frame.truth is not None:
                rec.log(f"{prefix}images/disparity/truth",
                        self._jpeg(colorize(frame.truth.disparity, self._max_disparity)))
                rec.log(f"{prefix}images/depth/truth", self._depth(frame.truth.depth))
        if disparity is not None:
            rec.log(f"{prefix}images/disparity/estimate",
                    self._jpeg(colorize(disparity, self._max_disparity)))
        if depth is not None:
            rec.log(f"{prefix}images/depth/estimate", self._depth(depth))
        if points_world is not None and len(points_world):
            stride = max(1, -(-len(points_world) // MAX_POINTS))
            rec.log(f"{prefix}world/points", rr.Points3D(
                np.asarray(points_world)[::stride],
                colors=None if colors is None else np.asarray(colors)[::stride], radii=0.01))
        if occupancy is not None:
            self._log_map(f"{prefix}world/map/estimate", occupancy, static=False, opacity=0.6)
        for name, xy, rgb in (("planned", planned_xy, (0, 120, 255)),
                              ("driven", driven_xy, (255, 60, 60))):
            if xy is not None and len(xy) > 1:
                xyz = np.column_stack([np.asarray(xy, np.float64)[:, :2],
                                       np.full(len(xy), 0.03)])
                rec.log(f"{prefix}world/path/{name}",
                        rr.LineStrips3D([xyz], colors=[rgb], radii=0.015))
        for name, value in (scalars or {}).items():
            if value is not None and np.isfinite(value):
                rec.log(f"{prefix}metrics/{name}", rr.Scalars([float(value)]))
        if event:
            rec.log(f"{prefix}events", rr.TextLog(event, level="WARN"))

    def _jpeg(self, rgb: np.ndarray):
        ok, buf = cv2.imencode(".jpg", np.ascontiguousarray(rgb[..., ::-1]),
                               [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
        assert ok, "OpenCV failed to encode a JPEG"
        return self._rr.EncodedImage(contents=buf.tobytes(), media_type="image/jpeg")

    def _depth(self, depth: np.ndarray):
        """Depth as 16-bit millimetres in a PNG (0 = no surface; saturates at 65.5 m)."""
        mm = np.nan_to_num(np.asarray(depth, np.float64) * 1e3, nan=0.0, posinf=0.0)
        ok, buf = cv2.imencode(".png", np.clip(np.round(mm), 0, 65535).astype(np.uint16))
        assert ok, "OpenCV failed to encode a PNG"
        return self._rr.EncodedDepthImage(blob=buf.tobytes(), media_type="image/png",
                                          meter=1000.0, colormap="turbo")

    # -- closing --------------------------------------------------------------------------
    def close(self) -> None:
        """Finish the file and move it onto ``path``; safe to call twice."""
        if self._closed:
            return
        self._closed = True
        self._rec.flush()
        self._rec.disconnect()
        publish(self._tmp, self.path)

    def abort(self) -> None:
        """Drop the recording: nothing is left under ``path`` or the temporary name."""
        if self._closed:
            return
        self._closed = True
        self._rec.disconnect()
        discard(self._tmp)

