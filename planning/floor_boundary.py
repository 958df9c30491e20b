"""Obstacles stereo cannot see but the floor gives away: where the seen floor ends below a region
with no depth.

A textureless wall or panel gives the matcher nothing to hold on to: its face has no depth, and
a map fed only by points never learns it is there. The floor in front of it is seen, though, up
to the line where the face stands on it. So, image column by column, from the bottom row up:
where a run of at least :data:`MIN_FLOOR_ROWS` floor pixels (points within ``floor_height`` of
the floor plane, above or below, and whose depth is within two rows' step of the floor's along
their ray, give or take three times the depth-error model's ΔZ: a mismatch on a face, a
periodic texture's, can lie near the floor's height far off) is followed by pixels with
no depth spanning at least as many rows as a vertical face ``floor_boundary_height`` m tall
would at that distance (f_y·h/Z), something stands at the floor's last seen point and hides the
floor behind it. Unless the floor shows again above the blank run (then the blank was a patch
of the floor itself, too plain to match; a face lower than the cameras, which lets them see the
floor beyond it, looks exactly the same and is left to the safety layer) or the blank is an
occlusion (left of a nearer surface, within its disparity: floor the right camera cannot see;
with the map's ``focal_baseline``), that point, raised into the map's obstacle band, is an
obstacle point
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
#: Blank rows above the floor's end checked for an occlusion by a nearer surface to the right.
OCCLUSION_ROWS = 3


@numba.njit(cache=True, nogil=True)
def _world(R, t, plane, fx, fy, cx, cy, u, r, z):  # pragma: no cover - compiled
    """World x, y of pixel (u, r) at z-depth z and its height above the floor plane."""
    x, y = (u - cx) * z / fx, (r - cy) * z / fy
    wx = R[0, 0] * x + R[0, 1] * y + R[0, 2] * z + t[0]
    wy = R[1, 0] * x + R[1, 1] * y + R[1, 2] * z + t[1]
    wz = R[2, 0] * x + R[2, 1] * y + R[2, 2] * z + t[2]
    return wx, wy, wz - (plane[0] * wx + plane[1] * wy + plane[2])


@numba.njit(cache=True, nogil=True)
def _floor_depth(R, t, plane, fx, fy, cx, cy, u, r):  # pragma: no cover - compiled
    """z-depth at which pixel (u, r)'s ray meets the floor plane (inf: it never does)."""
    dx = R[0, 0] * (u - cx) / fx + R[0, 1] * (r - cy) / fy + R[0, 2]
    dy = R[1, 0] * (u - cx) / fx + R[1, 1] * (r - cy) / fy + R[1, 2]
    dz = R[2, 0] * (u - cx) / fx + R[2, 1] * (r - cy) / fy + R[2, 2]
    down = plane[0] * dx + plane[1] * dy - dz  # per unit of z-depth, toward the floor
    above = t[2] - (plane[0] * t[0] + plane[1] * t[1] + plane[2])
    return above / down if down > 0 and above > 0 else np.inf


@numba.njit(cache=True, nogil=True)
def _occluded(depth, u, r, focal_baseline, k_max):  # pragma: no cover - compiled
    """Whether the right camera's view of pixel (u, r) may be hidden by a nearer surface to its
    right in the same row: one with disparity d >= k at column u + k (k <= k_max)."""
    for k in range(1, min(k_max, depth.shape[1] - 1 - u) + 1):
        z = depth[r, u + k]
        if np.isfinite(z) and z > 0 and focal_baseline / z >= k:
            return True
    return False


@numba.njit(cache=True, nogil=True)
def _boundaries(depth, fx, fy, cx, cy, R, t, plane, floor_h, error_per_m, focal_baseline, face_h,
                z_lo, z_hi):  # pragma: no cover - compiled
    """Per column, the first floor boundary from the bottom up: world x, y (the middle of the
    floor between the last floor pixel and where the next row's ray would meet the floor) and
    its z-depth; NaN where there is none."""
    rows, cols = depth.shape
    found = np.full((cols, 3), np.nan)
    for u in range(cols):
        run = 0  # floor pixels in a row below, ending at (last_r, u)
        last_r, last_z = -1, 0.0
        blank = 0
        below = _floor_depth(R, t, plane, fx, fy, cx, cy, u, rows)
        for r in range(rows - 1, -1, -1):
            z, here = depth[r, u], _floor_depth(R, t, plane, fx, fy, cx, cy, u, r)
            step, below = abs(here - below), here  # the floor's depth from one row to the next
            if np.isfinite(z):
                _, _, h = _world(R, t, plane, fx, fy, cx, cy, u, r, z)
                if abs(h) < floor_h and abs(z - here) <= 2.0 * step + 3.0 * error_per_m * z * z:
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
            # the first pixel with depth above the blank run: floor there = a plain patch of
            # floor (or a face too low to hide the floor beyond, which looks the same), or,
            # nearer than the run's end, a mismatch
            k = r - 1
            while k >= 0 and not np.isfinite(depth[k, u]):
                k -= 1
            if k >= 0:
                _, _, h = _world(R, t, plane, fx, fy, cx, cy, u, k, depth[k, u])
                if abs(h) < floor_h:
                    last_r, run, blank = -1, 0, 0
                    continue
            # a blank strip left of a nearer surface is the floor the right camera cannot see
            # behind it (an occlusion), not a face
            shadow, k = False, 1
            while focal_baseline > 0 and not shadow and k <= min(OCCLUSION_ROWS, last_r):
                shadow = _occluded(depth, u, last_r - k, focal_baseline,
                                   int(focal_baseline / z_lo) + 1)
                k += 1
            if z_lo <= last_z <= z_hi and not shadow:
                ax, ay, _ = _world(R, t, plane, fx, fy, cx, cy, u, last_r, last_z)
                bx, by = ax, ay
                z_next = _floor_depth(R, t, plane, fx, fy, cx, cy, u, last_r - 1)
                if np.isfinite(z_next):  # where the next row's ray would have met the floor
                    bx, by, _ = _world(R, t, plane, fx, fy, cx, cy, u, last_r - 1, z_next)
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
                        plane, config.floor_height, config.depth_error_per_m,
                        config.focal_baseline or 0.0, config.floor_boundary_height,
                        max(config.min_depth, 1e-3), config.max_depth)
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
