"""The safety layer: a last check of each command against the current frame's depth, not the map.

The map can be wrong (a textureless wall gives no points, glare or darkness give too few, and a
cell may have been cleared since it was seen); the frame in hand is the freshest evidence. Before
a command (v, ω) with v > 0 is sent, :func:`check` follows the arc it drives for the stopping
distance (:func:`stopping_distance`: reaction plus braking at the drive's ``max_accel``, plus a
margin) and stops the robot when

- at least ``min_points`` points of the cloud (with, from ``min_depth`` on, the frame's points
  nearer than the map fuses: :func:`points_from_depth`) between the floor and the robot's
  height lie within the robot's inscribed radius (half the width it sweeps driving; plus
  margin) of that arc ("obstacle ahead"), or
- of the floor points sampled under the robot's footprint along the arc out to
  ``look_distance`` that the rectified left camera sees, more than ``max_invalid`` have no valid
  disparity ("no valid depth ahead": a textureless wall, glare or darkness in the way).

Turning in place and reversing are not checked: the cameras look forward (the planner keeps
paths where the robot can turn, :class:`planning.settings.InflationConfig`, and recovery only
spins or backs up where the map shows room). The stack (:mod:`planning.stack`) counts the
stops, marks the floor it could not see as obstacle in the map (so the planner goes round what
hides it: a textureless wall gives no points, only this) and starts a recovery
(:mod:`planning.recovery`) after a stop.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planning.drive import DriveLimits
from planning.settings import SafetyConfig
from planning.transforms import back_project

#: Spacing of the samples along the arc and across the footprint, m.
SAMPLE_STEP = 0.05
#: Fewer visible floor samples than this say nothing about the depth ahead.
MIN_FLOOR_SAMPLES = 8


@dataclass(frozen=True)
class SafetyVerdict:
    """stop: the command must not be sent; reason: "" (go), "obstacle ahead", "no valid
    depth ahead" or (the stack's check on the map, not this layer's) "map sweep"; points:
    obstacle points inside the swept footprint; invalid: fraction of the visible floor samples
    ahead without valid depth (nan when too few are visible);
    distance: the stopping distance checked, m; blind_xy: (K, 2) robot-frame x, y (m) of those
    samples without valid depth, where whatever hides the floor stands (or nearer)."""

    stop: bool
    reason: str
    points: int
    invalid: float
    distance: float
    blind_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))


GO = SafetyVerdict(False, "", 0, float("nan"), 0.0)


def stopping_distance(v: float, limits: DriveLimits, config: SafetyConfig, dt: float) -> float:
    """m travelled at speed v (m/s) before the robot stands: the reaction time plus one frame
    (``dt`` s) at v, braking at ``max_accel``, and the margin."""
    v = abs(float(v))
    return v * (config.reaction_time + dt) + v * v / (2.0 * limits.max_accel) + config.margin


def arc_poses(v: float, omega: float, length: float, step: float = SAMPLE_STEP) -> np.ndarray:
    """(K, 3) robot-frame poses (x, y, yaw) every ``step`` m along the arc of constant (v, ω)
    (v > 0) from the robot's origin, out to ``length`` m."""
    s = np.arange(0.0, length + 1e-9, step)
    kappa = omega / v
    yaw = kappa * s
    if abs(kappa) < 1e-9:
        return np.column_stack([s, np.zeros_like(s), yaw])
    return np.column_stack([np.sin(yaw) / kappa, (1.0 - np.cos(yaw)) / kappa, yaw])


def points_from_depth(depth: np.ndarray, K: np.ndarray, z_range: tuple[float, float]
                      ) -> np.ndarray:
    """(N, 3) float64 points, m, in the camera frame (OpenCV axes) of the pixels of the z-depth
    image ``depth`` ((H, W), m, NaN = unknown) whose depth lies in [near, far) of ``z_range``,
    back-projected through the intrinsics K ((3, 3))."""
    v, u = np.nonzero((depth >= z_range[0]) & (depth < z_range[1]))
    return back_project(u, v, depth[v, u].astype(np.float64), K)


def obstacle_xy(points_robot: np.ndarray, band: tuple[float, float]) -> np.ndarray:
    """(K, 2) float64 robot-frame x, y (m) of the points (N, 3) (robot frame, m) whose height
    lies in (floor, robot] of ``band``: what the robot would run into."""
    points_robot = np.asarray(points_robot, np.float64)
    z = points_robot[:, 2]
    return points_robot[(z > band[0]) & (z <= band[1]), :2]


def _points_in_sweep(xy: np.ndarray, poses: np.ndarray, reach: float) -> int:
    lo, hi = poses[:, :2].min(axis=0) - reach, poses[:, :2].max(axis=0) + reach
    xy = xy[((xy >= lo) & (xy <= hi)).all(axis=1)]
    if not len(xy):
        return 0
    d2 = ((xy[:, None, :] - poses[None, :, :2]) ** 2).sum(axis=-1).min(axis=1)
    return int(np.count_nonzero(d2 <= reach * reach))


def _blind_floor(disparity: np.ndarray, P_rect: np.ndarray, T_robot_rect: np.ndarray,
                 poses: np.ndarray, radius: float, min_depth: float,
                 columns: tuple[int, int]) -> tuple[float, np.ndarray]:
    """(fraction, (K, 2) robot-frame x, y) of the floor samples under the footprint along
    ``poses`` that the rectified camera sees (in the image columns the matcher measures, at
    least ``min_depth`` away) without a valid disparity; the fraction is nan when too few
    samples are in view."""
    across = np.arange(-radius, radius + 1e-9, SAMPLE_STEP)
    c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    x = poses[:, 0, None] - s[:, None] * across[None, :]
    y = poses[:, 1, None] + c[:, None] * across[None, :]
    floor = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size), np.ones(x.size)])
    cam = (np.linalg.inv(T_robot_rect) @ floor.T)[:3]
    seen = cam[2] >= min_depth
    uvw = np.asarray(P_rect, np.float64)[:, :3] @ cam[:, seen]
    u, v = np.floor(uvw[:2] / uvw[2]).astype(np.int64)
    h = disparity.shape[0]
    inside = (u >= columns[0]) & (u < columns[1]) & (v >= 0) & (v < h)
    if np.count_nonzero(inside) < MIN_FLOOR_SAMPLES:
        return float("nan"), np.zeros((0, 2))
    blind = ~np.isfinite(disparity[v[inside], u[inside]])
    return float(np.mean(blind)), floor[seen][inside][blind, :2]


def check(v: float, omega: float, *, obstacles_xy: np.ndarray, disparity: np.ndarray,
          P_rect: np.ndarray, T_robot_rect: np.ndarray, radius: float,
          min_depth: float, columns: tuple[int, int],
          limits: DriveLimits, dt: float, config: SafetyConfig) -> SafetyVerdict:
    """Whether the command (v, ω) (m/s, rad/s) is safe on this frame (module docstring).

    obstacles_xy: (K, 2) robot-frame x, y (m) of the frame's points between the floor and the
    robot's height (:func:`obstacle_xy`); disparity: (H, W) float32 px,
    NaN = invalid, of the rectified left image whose projection is P_rect ((3, 4)), the camera
    sitting at T_robot_rect ((4, 4)) in the robot frame; radius: the robot's inscribed radius, m;
    min_depth: nearest depth the matcher
    measures, m; columns: (first, stop) image columns where it can measure at all
    (:meth:`stereo.matcher_config.MatcherConfig.matchable_range`); dt: s per frame.
    """
    if not config.enabled or v <= 1e-3:
        return GO
    distance = stopping_distance(v, limits, config, dt)
    reach = radius + config.margin
    poses = arc_poses(v, omega, distance)
    n = _points_in_sweep(np.asarray(obstacles_xy, np.float64), poses, reach)
    ahead = arc_poses(v, omega, max(distance, config.look_distance))
    invalid, blind = _blind_floor(disparity, P_rect, T_robot_rect, ahead, radius, min_depth,
                                  columns)
    if n >= config.min_points:
        return SafetyVerdict(True, "obstacle ahead", n, invalid, distance)
    if invalid > config.max_invalid:
        return SafetyVerdict(True, "no valid depth ahead", n, invalid, distance, blind)
    return SafetyVerdict(False, "", n, invalid, distance)
