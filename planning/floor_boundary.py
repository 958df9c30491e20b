"""Obstacles stereo cannot see but the floor gives away: where the seen floor ends below a region
with no depth.

A textureless wall or panel gives the matcher nothing to hold on to: its face has no depth, and
a map fed only by points never learns it is there. The floor in front of it is seen, though, up
to the line where the face stands on it. So, image column by column, from the bottom row up:
where a run of at least :data:`MIN_FLOOR_ROWS` floor pixels (depth within ``floor_height`` of the
floor plane) is followed by pixels with no depth spanning at least as many rows as a vertical
face ``floor_boundary_height`` m tall would at that distance (f_y·h/Z), something stands at the
floor's last seen point and hides the floor behind it. Unless the floor shows again farther
away above the blank run (then the blank was a patch of the floor itself, too plain to match),
that point, raised into the map's obstacle band, is an obstacle point
(:class:`~planning.settings.OccupancyConfig` ``floor_boundary_height``; 0: off). Faces with
depth are mapped by their own points; these add only where depth is missing.
"""

from __future__ import annotations

import numba
import numpy as np

from planning.settings import OccupancyConfig

#: Floor pixels, in one column, directly below the blank run that a floor boundary needs.
MIN_FLOOR_ROWS = 5
#: Neighbouring columns' boundaries belong to one face's foot within this fraction of depth.
NEIGHBOUR_DEPTH = 0.05


@numba.njit(cache=True)
def _floor_height(R, t, plane, fx, fy, cx, cy, u, r, z):  # pragma: no cover - compiled
    """World x, y of pixel (u, r) at z-depth z and its height above the floor plane."""
    x, y = (u - cx) * z / fx, (r - cy) * z / fy
    wx = R[0, 0] * x + R[0, 1] * y + R[0, 2] * z + t[0]
    wy = R[1, 0] * x + R[1, 1] * y + R[1, 2] * z + t[1]
    wz = R[2, 0] * x + R[2, 1] * y + R[2, 2] * z + t[2]
    return wx, wy, wz - (plane[0] * wx + plane[1] * wy + plane[2])


@numba.njit(cache=True)
def _boundaries(depth, fx, fy, cx, cy, R, t, plane, floor_h, face_h, z_lo, z_hi
                ):  # pragma: no cover - compiled
    """Per column, the first floor boundary from the bottom up: world x, y (the middle of the
    floor between the last floor pixel and where the next row's ray would meet the floor) and
    its z-depth; NaN where there is none."""
    rows, cols = depth.shape
    found = np.full((cols, 3), np.nan)
    for u in range(cols):
        run = 0  # floor pixels in a row below, ending at (last_r, u)
        last_r, last_z = -1, 0.0
        blank = 0
        for r in range(rows - 1, -1, -1):
            z = depth[r, u]
            if np.isfinite(z):
                _, _, h = _floor_height(R, t, plane, fx, fy, cx, cy, u, r, z)
                if h < floor_h:
                    run = 1 if blank > 0 else run + 1
                    last_r, last_z, blank = r, z, 0
                else:
                    last_r, run, blank = -1, 0, 0
                continue
            if last_r < 0:
                continue
            blank += 1
            if blank < fy * face_h / last_z or run < MIN_FLOOR_ROWS:
                continue
            # the first pixel with depth above the blank run: floor farther away = a plain
            # patch of floor, not a face
            k = r - 1
            while k >= 0 and not np.isfinite(depth[k, u]):
                k -= 1
            if k >= 0:
                _, _, h = _floor_height(R, t, plane, fx, fy, cx, cy, u, k, depth[k, u])
                if h < floor_h and depth[k, u] > last_z:
                    last_r, run, blank = -1, 0, 0
                    continue
            if z_lo <= last_z <= z_hi:
                ax, ay, _ = _floor_height(R, t, plane, fx, fy, cx, cy, u, last_r, last_z)
                # the next row's ray, o + s·d, meets the floor z = a·x + b·y + c at s
                dx = R[0, 0] * (u - cx) / fx + R[0, 1] * (last_r - 1 - cy) / fy + R[0, 2]
                dy = R[1, 0] * (u - cx) / fx + R[1, 1] * (last_r - 1 - cy) / fy + R[1, 2]
                dz = R[2, 0] * (u - cx) / fx + R[2, 1] * (last_r - 1 - cy) / fy + R[2, 2]
                down = plane[0] * dx + plane[1] * dy - dz
                s = (t[2] - plane[0] * t[0] - plane[1] * t[1] - plane[2]) / down \
                    if down > 0 else -1.0
                bx, by = (t[0] + s * dx, t[1] + s * dy) if s > 0 else (ax, ay)
                found[u, 0], found[u, 1], found[u, 2] = 0.5 * (ax + bx), 0.5 * (ay + by), last_z
            break  # the face hides what lies above it
    return found


def floor_boundary_points(depth: np.ndarray, K: np.ndarray, T_world_cam: np.ndarray,
                          plane: tuple[float, float, float], config: OccupancyConfig
                          ) -> np.ndarray:
    """Obstacle points where the seen floor ends below a region with no depth (module
    docstring), at most one per image column: (M, 3) float32, m, in the camera frame of
    ``depth``, on the floor between its last seen point and where the next row would have met
    it, raised to the middle of the obstacle band. A column's boundary counts only beside a
    neighbour's within :data:`NEIGHBOUR_DEPTH` of its depth: the foot of a face is a line
    across the image, and a lone one is the edge of a silhouette (floor seen past a face's
    side, hidden above by the face, which stands nearer).

    depth: (H, W) z-depth, m, NaN = none; K: (3, 3) its camera matrix; T_world_cam: (4, 4) the
    camera's pose in the world; plane: the floor z = a·x + b·y + c, world frame. Empty when
    ``config.floor_boundary_height`` is 0.
    """
    if config.floor_boundary_height <= 0:
        return np.zeros((0, 3), np.float32)
    T = np.asarray(T_world_cam, np.float64)
    K = np.asarray(K, np.float64)
    plane = np.asarray(plane, np.float64)
    found = _boundaries(np.ascontiguousarray(depth, np.float32), K[0, 0], K[1, 1], K[0, 2],
                        K[1, 2], np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]),
                        plane, config.floor_height, config.floor_boundary_height,
                        config.min_depth, config.max_depth)
    z = found[:, 2]
    with np.errstate(invalid="ignore"):
        near = np.abs(np.diff(z)) <= NEIGHBOUR_DEPTH * np.fmin(z[1:], z[:-1])
    keep = np.zeros(len(z), bool)
    keep[1:] |= near
    keep[:-1] |= near
    x, y = found[keep, 0], found[keep, 1]
    height = plane[0] * x + plane[1] * y + plane[2] + 0.5 * (config.floor_height
                                                             + config.robot_height)
    world = np.column_stack([x, y, height])
    return ((world - T[:3, 3]) @ T[:3, :3]).astype(np.float32)
