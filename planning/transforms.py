"""Rigid transforms between the robot's frames (REP-103 world and robot, OpenCV camera).

``T_a_b`` is a (4, 4) float64 homogeneous matrix taking points in frame b to frame a. World and
robot frames: x forward, y left, z up; camera frames: OpenCV (x right, y down, z forward).
"""

from __future__ import annotations

import math

import numpy as np

R_ROBOT_CAM_LEVEL = np.array([[0.0, 0.0, 1.0],
                              [-1.0, 0.0, 0.0],
                              [0.0, -1.0, 0.0]])
"""Rotation of a level, forward-looking OpenCV camera in the robot frame (columns: the camera's
x right, y down, z forward expressed in robot axes)."""


def rot_z(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_y(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def homogeneous(R: np.ndarray, t: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = t
    return T


def pose_matrix(pose: np.ndarray) -> np.ndarray:
    """T_world_robot from a planar pose (x, y, yaw), m and rad."""
    x, y, yaw = (float(v) for v in pose)
    return homogeneous(rot_z(yaw), np.array([x, y, 0.0]))


def camera_mount(height: float, pitch: float = 0.0, offset: tuple[float, float] = (0.0, 0.0),
                 yaw: float = 0.0) -> np.ndarray:
    """T_robot_cam of a camera ``height`` m above the floor at ``offset`` (x, y) on the robot,
    turned left by ``yaw`` and pitched *down* by ``pitch`` (rad)."""
    R = rot_z(yaw) @ rot_y(pitch) @ R_ROBOT_CAM_LEVEL
    return homogeneous(R, np.array([offset[0], offset[1], height]))


def transform_points(T_a_b: np.ndarray, points_b: np.ndarray) -> np.ndarray:
    """(N, 3) points in frame b -> (N, 3) float64 points in frame a."""
    p = np.asarray(points_b, np.float64)
    return p @ T_a_b[:3, :3].T + T_a_b[:3, 3]


def back_project(u: np.ndarray, v: np.ndarray, z: np.ndarray, K: np.ndarray) -> np.ndarray:
    """(N, 3) camera-frame points (OpenCV axes, m) of pixels (u, v) at z-depths z (m), through
    the intrinsics K ((3, 3)); u, v, z: (N,) each."""
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    return np.stack([(u - cx) / fx * z, (v - cy) / fy * z, z], axis=1)


def invert(T_a_b: np.ndarray) -> np.ndarray:
    """T_b_a."""
    R = T_a_b[:3, :3]
    return homogeneous(R.T, -R.T @ T_a_b[:3, 3])



def arc_step(pose: np.ndarray, ds: float, dyaw: float) -> np.ndarray:
    """(x, y, yaw) advanced by ``ds`` m along its heading while turning ``dyaw`` rad, along the
    exact arc of constant curvature (a straight line for dyaw ~ 0); yaw wrapped to [-π, π]."""
    x, y, yaw = (float(v) for v in pose)
    if abs(dyaw) < 1e-9:
        x, y = x + ds * np.cos(yaw), y + ds * np.sin(yaw)
    else:
        r = ds / dyaw
        x += r * (np.sin(yaw + dyaw) - np.sin(yaw))
        y -= r * (np.cos(yaw + dyaw) - np.cos(yaw))
    return np.array([x, y, math.remainder(yaw + dyaw, math.tau)])


def nearest_arc(step: np.ndarray) -> tuple[float, float]:
    """(ds, dyaw) of the arc (:func:`arc_step`) nearest a planar step (dx, dy, dyaw) in the
    robot's frame: its turn, and the length of the arc whose chord is the step projected onto
    the chord's direction (half the turn off the heading). A differential drive moves only
    along such arcs: the step's sideways part is dropped."""
    dx, dy, dyaw = (float(v) for v in step)
    half = dyaw / 2
    chord = dx * math.cos(half) + dy * math.sin(half)
    return (chord * half / math.sin(half) if abs(half) > 1e-9 else chord), dyaw


def relative_pose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Planar poses (..., 3) (x, y, yaw) -> the pose of b in a's frame (inv(a)·b), (..., 3),
    yaw wrapped to [-π, π]."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    dx, dy = b[..., 0] - a[..., 0], b[..., 1] - a[..., 1]
    dyaw = np.remainder(b[..., 2] - a[..., 2] + np.pi, 2 * np.pi) - np.pi
    return np.stack([c * dx + s * dy, -s * dx + c * dy, dyaw], axis=-1)


def compose_pose(a: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Planar pose a (3,) followed by d (3,) in a's frame (a·d), yaw wrapped to [-π, π]."""
    x, y, yaw = (float(v) for v in a)
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([x + c * d[0] - s * d[1], y + s * d[0] + c * d[1],
                     math.remainder(yaw + float(d[2]), math.tau)])


def planar_pose(T_world_robot: np.ndarray) -> np.ndarray:
    """(x, y, yaw) of a (4, 4) pose: its translation's x, y and the heading of its x axis."""
    T = np.asarray(T_world_robot, np.float64)
    return np.array([T[0, 3], T[1, 3], np.arctan2(T[1, 0], T[0, 0])])
