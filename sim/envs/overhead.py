"""A top-down picture of an episode: the map, the robot, its goal and paths (RGB uint8).

Used by :meth:`sim.envs.env.StereoNavEnv.render` and the episode video. World +y points up in the
picture (as in ROS map images), +x to the right.
"""

from __future__ import annotations

import cv2
import numpy as np

from planning.grid import OccupancyMap

FREE = (245, 245, 245)
OBSTACLE = (60, 60, 60)
SEEN = (230, 80, 80)          # cells the estimated map calls occupied
UNSEEN = (205, 205, 215)      # cells the estimated map does not know
DRIVEN = (40, 90, 230)
PLANNED = (20, 170, 60)
ROBOT = (255, 150, 0)
GOAL = (0, 170, 0)


def draw_overhead(truth_map: OccupancyMap, *, pose: np.ndarray, robot_radius: float,
                  goal_xy: np.ndarray, goal_tolerance: float,
                  driven_xy: np.ndarray | None = None, planned_xy: np.ndarray | None = None,
                  estimate: OccupancyMap | None = None, size: int = 480) -> np.ndarray:
    """The picture, (H, W, 3) uint8 RGB whose longer side is about ``size`` px.

    pose: (x, y, yaw) m, rad. goal_xy: (2,) m. driven_xy, planned_xy: (N, 2) world paths, m.
    estimate: an estimated map on the same grid, drawn under the truth (occupied red, unknown
    blue-grey); true obstacles are drawn dark grey on top.
    """
    grid = truth_map.grid
    rows, cols = grid.shape
    scale = max(1, round(size / max(rows, cols)))
    base = np.empty((rows, cols, 3), np.uint8)
    base[:] = FREE
    if estimate is not None:
        base[estimate.unknown] = UNSEEN
        base[estimate.occupied] = SEEN
    base[truth_map.occupied] = OBSTACLE
    img = np.ascontiguousarray(cv2.resize(base[::-1], (cols * scale, rows * scale),
                                          interpolation=cv2.INTER_NEAREST))
    px_per_m = scale / grid.resolution
    shift = 4  # sub-pixel drawing precision: coordinates ×16

    def to_px(xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        u = (xy[:, 0] - grid.origin[0]) * px_per_m
        v = rows * scale - (xy[:, 1] - grid.origin[1]) * px_per_m
        return np.round(np.column_stack([u, v]) * (1 << shift)).astype(np.int32)

    def radius(m: float) -> int:
        return max(1 << shift, round(m * px_per_m * (1 << shift)))

    thick = max(1, scale // 2)
    cv2.circle(img, tuple(to_px(goal_xy)[0]), radius(goal_tolerance), GOAL, thick,
               cv2.LINE_AA, shift)
    for path, colour in ((planned_xy, PLANNED), (driven_xy, DRIVEN)):
        if path is not None and len(path) > 1:
            cv2.polylines(img, [to_px(path)], False, colour, thick, cv2.LINE_AA, shift)
    x, y, yaw = (float(v) for v in np.asarray(pose)[:3])
    centre = to_px([x, y])[0]
    nose = to_px([x + robot_radius * np.cos(yaw), y + robot_radius * np.sin(yaw)])[0]
    cv2.circle(img, tuple(centre), radius(robot_radius), ROBOT, -1, cv2.LINE_AA, shift)
    cv2.line(img, tuple(centre), tuple(nose), (0, 0, 0), thick, cv2.LINE_AA, shift)
    return img
