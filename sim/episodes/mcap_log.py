"""Frames, stereo outputs, maps, paths and poses as ROS 2 messages in an MCAP file (``episode
--mcap``, ``render --mcap``), for Foxglove and ``ros2 bag play``; written with ``mcap`` and
``mcap-ros2-support`` (the ``sim`` extra), staged and published atomically like the other
recordings.

Topics (``PREFIX`` is ``/seed_N`` when one file holds several episodes), stamped with the
simulation time of the frame:

- ``/stereo/left/image_raw``, ``/stereo/right/image_raw``: ``sensor_msgs/Image`` rgb8;
- ``/stereo/left/camera_info``, ``/stereo/right/camera_info``: ``sensor_msgs/CameraInfo`` of
  the rig (plumb_bob, R1/R2 and P1/P2 of the calibration);
- ``/stereo/disparity`` (px) and ``/stereo/depth`` (m, z): ``sensor_msgs/Image`` 32FC1, NaN =
  none, in ``camera_left`` (the rectified left camera, OpenCV axes);
- ``/stereo/points``: ``sensor_msgs/PointCloud2`` x, y, z float32 and rgb (packed), in
  ``camera_left``;
- ``/map``: ``nav_msgs/OccupancyGrid`` in ``world`` (100 occupied, 0 free, -1 unknown; rows
  along +y as :mod:`planning.grid` has them, which is ROS's order);
- ``/path/planned``, ``/path/driven``: ``nav_msgs/Path`` in ``world``;
- ``/tf``: ``tf2_msgs/TFMessage``: ``world`` → ``base_link`` (the robot's pose) and
  ``base_link`` → ``camera_left``.
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path
from typing import Any

import numpy as np

from stereo.atomic import StagedOutput, discard, publish, staged_path

_SEPARATOR = "=" * 80
#: ROS 2 message definitions (rosidl text), by type.
MSGS = {
    "builtin_interfaces/Time": "int32 sec\nuint32 nanosec",
    "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id",
    "sensor_msgs/Image": "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\n"
                         "uint8 is_bigendian\nuint32 step\nuint8[] data",
    "sensor_msgs/RegionOfInterest": "uint32 x_offset\nuint32 y_offset\nuint32 height\n"
                                    "uint32 width\nbool do_rectify",
    "sensor_msgs/CameraInfo": "std_msgs/Header header\nuint32 height\nuint32 width\n"
                              "string distortion_model\nfloat64[] d\nfloat64[9] k\n"
                              "float64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\n"
                              "sensor_msgs/RegionOfInterest roi",
    "sensor_msgs/PointField": "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\n"
                              "uint8 INT32=5\nuint8 UINT32=6\nuint8 FLOAT32=7\nuint8 FLOAT64=8\n"
                              "string name\nuint32 offset\nuint8 datatype\nuint32 count",
    "sensor_msgs/PointCloud2": "std_msgs/Header header\nuint32 height\nuint32 width\n"
                               "sensor_msgs/PointField[] fields\nbool is_bigendian\n"
                               "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense",
    "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z",
    "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z",
    "geometry_msgs/Quaternion": "float64 x\nfloat64 y\nfloat64 z\nfloat64 w",
    "geometry_msgs/Pose": "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation",
    "geometry_msgs/PoseStamped": "std_msgs/Header header\ngeometry_msgs/Pose pose",
    "geometry_msgs/Transform": "geometry_msgs/Vector3 translation\n"
                               "geometry_msgs/Quaternion rotation",
    "geometry_msgs/TransformStamped": "std_msgs/Header header\nstring child_frame_id\n"
                                      "geometry_msgs/Transform transform",
    "nav_msgs/MapMetaData": "builtin_interfaces/Time map_load_time\nfloat32 resolution\n"
                            "uint32 width\nuint32 height\ngeometry_msgs/Pose origin",
    "nav_msgs/OccupancyGrid": "std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data",
    "nav_msgs/Path": "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses",
    "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms",
}
#: The message type of each topic.
TOPICS = {
    "/stereo/left/image_raw": "sensor_msgs/Image", "/stereo/right/image_raw": "sensor_msgs/Image",
    "/stereo/left/camera_info": "sensor_msgs/CameraInfo",
    "/stereo/right/camera_info": "sensor_msgs/CameraInfo",
    "/stereo/disparity": "sensor_msgs/Image", "/stereo/depth": "sensor_msgs/Image",
    "/stereo/points": "sensor_msgs/PointCloud2", "/map": "nav_msgs/OccupancyGrid",
    "/path/planned": "nav_msgs/Path", "/path/driven": "nav_msgs/Path",
    "/tf": "tf2_msgs/TFMessage",
}
_FIELD_TYPE = re.compile(r"^([a-z_0-9]+/[A-Za-z0-9]+)", re.MULTILINE)


def msgdef(datatype: str) -> str:
    """The full definition text of a type: its own, then each type it uses (``MSG:`` blocks),
    as ROS 2 bags store it."""
    seen: list[str] = []
    todo = [datatype]
    while todo:
        for dep in _FIELD_TYPE.findall(MSGS[todo.pop()]):
            if dep not in seen:
                seen.append(dep)
                todo.append(dep)
    return MSGS[datatype] + "".join(f"\n{_SEPARATOR}\nMSG: {d}\n{MSGS[d]}" for d in seen)


def _stamp(t: float) -> dict[str, int]:
    ns = round(t * 1e9)
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def _quaternion(R: np.ndarray) -> dict[str, float]:
    """Unit quaternion (x, y, z, w) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return {"x": x, "y": y, "z": z, "w": w}


def _pose_matrix(pose: np.ndarray) -> np.ndarray:
    x, y, yaw = (float(v) for v in pose)
    T = np.eye(4)
    T[:2, :2] = [[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
    T[:2, 3] = (x, y)
    return T


class McapLog(StagedOutput):
    """An MCAP file of ROS 2 messages (module docstring: topics), published on :meth:`close`."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        from mcap_ros2.writer import Writer

        self.path = Path(path)
        self._tmp = staged_path(self.path, suffix=".mcap")
        self._file = open(self._tmp, "wb")  # noqa: SIM115 (closed in close/abort)
        self._writer = Writer(self._file)
        self._schemas: dict[str, Any] = {}
        self._driven: list[tuple[float, np.ndarray]] = []

    def _write(self, topic: str, t: float, message: dict, prefix: str = "") -> None:
        datatype = TOPICS[topic]
        if datatype not in self._schemas:
            self._schemas[datatype] = self._writer.register_msgdef(
                datatype.replace("/", "/msg/"), msgdef(datatype))
        ns = round(t * 1e9)
        self._writer.write_message(f"/{prefix.strip('/')}{topic}" if prefix else topic,
                                   self._schemas[datatype], message, log_time=ns,
                                   publish_time=ns)

    @staticmethod
    def _image(t: float, frame_id: str, img: np.ndarray) -> dict:
        h, w = img.shape[:2]
        if img.dtype == np.uint8:
            encoding, data = "rgb8", np.ascontiguousarray(img)
        else:
            encoding, data = "32FC1", np.ascontiguousarray(img, "<f4")
        return {"header": {"stamp": _stamp(t), "frame_id": frame_id}, "height": h, "width": w,
                "encoding": encoding, "is_bigendian": 0, "step": data.strides[0],
                "data": data.tobytes()}

    def log_frame(self, frame: Any, *, disparity: np.ndarray | None = None,
                  depth: np.ndarray | None = None, points_cam: np.ndarray | None = None,
                  colors: np.ndarray | None = None, prefix: str = "") -> None:
        """One stereo frame (with truth: its calibration, pose and camera pose): images, camera
        infos and tf; the disparity (px), depth (m) and point cloud ((N, 3) m and (N, 3) uint8
        RGB, rectified left camera) given."""
        t, truth = float(frame.t_left), frame.truth
        calib = truth.calibration
        w, h = calib.image_size
        for side, img, K, D, R, P in (("left", frame.left, calib.K1, calib.D1, calib.R1,
                                       calib.P1),
                                      ("right", frame.right, calib.K2, calib.D2, calib.R2,
                                       calib.P2)):
            frame_id = f"camera_{side}"
            self._write(f"/stereo/{side}/image_raw", t, self._image(t, frame_id, img), prefix)
            self._write(f"/stereo/{side}/camera_info", t, {
                "header": {"stamp": _stamp(t), "frame_id": frame_id}, "height": h, "width": w,
                "distortion_model": "plumb_bob",
                "d": [float(v) for v in np.ravel(D)[:5]] + [0.0] * max(0, 5 - np.size(D)),
                "k": np.ravel(K).tolist(), "r": np.ravel(R).tolist(),
                "p": np.ravel(P).tolist(), "binning_x": 0, "binning_y": 0,
                "roi": {"x_offset": 0, "y_offset": 0, "height": 0, "width": 0,
                        "do_rectify": False}}, prefix)
        for topic, img in (("/stereo/disparity", disparity), ("/stereo/depth", depth)):
            if img is not None:
                self._write(topic, t, self._image(t, "camera_left", img), prefix)
        if points_cam is not None:
            self._write("/stereo/points", t, self._cloud(t, points_cam, colors), prefix)
        T_world_base = _pose_matrix(truth.pose)
        T_base_cam = np.linalg.inv(T_world_base) @ truth.T_world_cam
        self._write("/tf", t, {"transforms": [
            self._transform(t, "world", "base_link", T_world_base),
            self._transform(t, "base_link", "camera_left", T_base_cam)]}, prefix)
        self._driven.append((t, np.asarray(truth.pose, np.float64)))
        self._write("/path/driven", t, self._path(t, [(s, p[:2], p[2])
                                                       for s, p in self._driven]), prefix)

    @staticmethod
    def _transform(t: float, parent: str, child: str, T: np.ndarray) -> dict:
        x, y, z = (float(v) for v in T[:3, 3])
        return {"header": {"stamp": _stamp(t), "frame_id": parent}, "child_frame_id": child,
                "transform": {"translation": {"x": x, "y": y, "z": z},
                              "rotation": _quaternion(T[:3, :3])}}

    @staticmethod
    def _cloud(t: float, points: np.ndarray, colors: np.ndarray | None) -> dict:
        n = len(points)
        rec = np.zeros(n, np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<u4")]))
        for i, axis in enumerate("xyz"):
            rec[axis] = points[:, i]
        if colors is not None:
            c = np.asarray(colors, np.uint32)
            rec["rgb"] = (c[:, 0] << 16) | (c[:, 1] << 8) | c[:, 2]
        fields = [{"name": name, "offset": 4 * i, "datatype": 7, "count": 1}
                  for i, name in enumerate(("x", "y", "z", "rgb"))]
        return {"header": {"stamp": _stamp(t), "frame_id": "camera_left"}, "height": 1,
                "width": n, "fields": fields, "is_bigendian": False, "point_step": 16,
                "row_step": 16 * n, "data": rec.tobytes(), "is_dense": True}

    @staticmethod
    def _path(t: float, poses: list[tuple[float, np.ndarray, float]]) -> dict:
        def pose(s: float, xy: np.ndarray, yaw: float) -> dict:
            return {"header": {"stamp": _stamp(s), "frame_id": "world"}, "pose": {
                "position": {"x": float(xy[0]), "y": float(xy[1]), "z": 0.0},
                "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2),
                                "w": math.cos(yaw / 2)}}}

        return {"header": {"stamp": _stamp(t), "frame_id": "world"},
                "poses": [pose(*p) for p in poses]}

    def log_plan(self, t: float, path_xy: np.ndarray, prefix: str = "") -> None:
        """The planned path ((N, 2) world x, y, m) at time ``t``."""
        self._write("/path/planned", t, self._path(t, [(t, xy, 0.0) for xy in path_xy]), prefix)

    def log_map(self, t: float, occupancy: Any, prefix: str = "") -> None:
        """An :class:`planning.grid.OccupancyMap` as ``nav_msgs/OccupancyGrid``."""
        grid = occupancy.grid
        data = np.where(occupancy.occupied, 100, np.where(occupancy.unknown, -1, 0))
        rows, cols = grid.shape
        self._write("/map", t, {"header": {"stamp": _stamp(t), "frame_id": "world"}, "info": {
            "map_load_time": _stamp(t), "resolution": float(grid.resolution), "width": cols,
            "height": rows, "origin": {
                "position": {"x": float(grid.origin[0]), "y": float(grid.origin[1]), "z": 0.0},
                "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}},
            "data": data.astype(np.int8).ravel().tolist()}, prefix)

    def new_episode(self) -> None:
        """The driven path starts again (a new episode in the same file)."""
        self._driven = []

    def close(self) -> None:
        self._writer.finish()
        self._file.close()
        publish(self._tmp, self.path)

    def abort(self) -> None:
        self._file.close()
        discard(self._tmp)
