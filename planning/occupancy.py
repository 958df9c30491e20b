"""Occupancy mapping from stereo point clouds: a log-odds world grid fused frame by frame.

Each :meth:`LogOddsMap.update` takes one point cloud in the camera frame (OpenCV axes, m) and the
camera's pose in the world, T_world_cam (= T_world_robot @ T_robot_cam, see
:mod:`planning.transforms`), and

1. keeps points whose depth z_cam lies in [min_depth, max_depth] (default 0.3-4.5 m, the DE-CV
   report's working range) and transforms them to the world frame;
2. measures each point's height above the floor: world z, or the height above a floor plane
   fitted to the frame's low points (``fit_floor``, for a pitched or tilted camera whose pose is
   not exact); points below ``floor_height`` are floor, points above ``robot_height`` are ignored
   (the robot passes under them), the rest are obstacle points;
3. bins points into cells (the grid convention of :mod:`planning.grid`; points off the map are
   dropped). A cell with at least
   ``min_points`` obstacle points is *hit* this frame; that per-cell binning is the
   downsampling: rays are cast once per distinct cell, not per point, so the cost of the rays is
   bounded by the number of cells in view (a few thousand) however dense the cloud;
4. casts a 2-D ray from the camera to the centre of every hit or floor cell (Amanatides-Woo
   traversal, compiled): cells it passes are *missed* (seen free), so obstacles that moved away
   are cleared; floor cells are missed too;
5. adds ``log_odds_hit`` to every hit cell and ``log_odds_miss`` to every other missed cell (once
   per frame, however many points or rays: hit wins), clamped to [log_odds_min, log_odds_max].
   With ``opaque_points`` a cell holding that many obstacle points this frame is not missed
   either, hit or not.
   With ``near_memory`` a cell holding obstacle evidence nearer than that to the camera is not
   missed: an obstacle nearer than the matcher measures gives no depth, and the rays to what
   seems to lie beyond it (mismatches) would clear it, as a pillar beside a robot turning on
   the spot once was.
   With the depth-error model (``OccupancyConfig.focal_baseline`` set: the stack sets it from its
   calibration) a hit cell whose points, at mean depth Z, are uncertain by
   ΔZ = Z²·Δd/(f·B) along the ray gets ``log_odds_hit / max(1, 2·ΔZ/cell)``: its evidence is
   shared over the cells the ±ΔZ interval spans, so a far, noisy hit needs several frames to
   become an obstacle while a near one counts in full. (Keeping the cells within ΔZ in front
   of a hit from being seen free was measured too: it lowered precision and did not raise
   recall.)
6. with the frame's depth image (``depth``, ``K``) and ``floor_boundary_height``, first adds
   to the cloud an obstacle point where the seen floor ends below a region with no depth
   (:mod:`planning.floor_boundary`: a textureless face hides the floor behind it), fused as
   steps 1-5 fuse the others;
7. keeps where, inside each hit cell, its obstacle points lie: ``surface_xy``, the running mean
   (weighted by each frame's evidence, over at most ``surface_memory`` frames) of the points' world
   x, y. A cell is 5 cm wide; a wall face that falls just inside a cell would otherwise count as
   lying at the cell's centre, up to 3.5 cm nearer than it is, which closes a door with a few cm
   of play (:func:`planning.costmap.obstacle_distance` measures clearance to these points).

A cell is occupied above ``occupied_threshold``, free below ``free_threshold``, unknown between
(log-odds 0 = never seen).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numba
import numpy as np

from planning.floor_boundary import floor_boundary_points
from planning.grid import GridSpec, OccupancyMap
from planning.settings import OccupancyConfig
from planning.transforms import transform_points

if TYPE_CHECKING:
    from stereo.stereo_calibration import StereoCalibration

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class UpdateStats:
    """What one frame contributed: points received and kept, cells hit and missed, and the
    floor plane used, (a, b, c) with floor height z = a·x + b·y + c in the world frame."""

    points: int
    kept: int
    hit_cells: int
    missed_cells: int
    floor_plane: tuple[float, float, float]


@numba.njit(cache=True, nogil=True)
def _fuse(log_odds, points, R, t, plane, cam_rc, origin, res, depth_lo, depth_hi, floor_h,
          robot_h, min_points, l_hit, l_miss, l_min, l_max, error_per_m, surface_xy,
          surface_weight, surface_memory, near_memory, opaque,
          frame_hits):  # pragma: no cover - compiled
    """Steps 1-5 and 7 of the module docstring, in place on ``log_odds``, ``surface_xy`` and
    ``surface_weight``; ``frame_hits`` (all False on entry) is set True at the frame's hit
    cells. Returns (kept, hits, misses).

    error_per_m: Δd / (f·B), 1/m: a point at depth z is uncertain by ΔZ = z²·error_per_m along
    its ray (:func:`stereo.geometry.depth_error`; 0: exact points). opaque: a cell with this many
    obstacle points is not missed (``OccupancyConfig.opaque_points``).
    """
    rows, cols = log_odds.shape
    n = points.shape[0]
    cell = np.empty(n, np.int64)  # flat cell index of each point, -1 = dropped
    obstacle = np.zeros(n, np.bool_)
    world_xy = np.empty((n, 2), np.float64)
    r_lo, r_hi, c_lo, c_hi = rows, -1, cols, -1
    kept = 0
    for i in range(n):
        cell[i] = -1
        x, y, z = points[i, 0], points[i, 1], points[i, 2]
        if not (z >= depth_lo and z <= depth_hi) or not (np.isfinite(x) and np.isfinite(y)):
            continue
        wx = R[0, 0] * x + R[0, 1] * y + R[0, 2] * z + t[0]
        wy = R[1, 0] * x + R[1, 1] * y + R[1, 2] * z + t[1]
        wz = R[2, 0] * x + R[2, 1] * y + R[2, 2] * z + t[2]
        h = wz - (plane[0] * wx + plane[1] * wy + plane[2])
        if h > robot_h:
            continue
        c = int(np.floor((wx - origin[0]) / res))
        r = int(np.floor((wy - origin[1]) / res))
        if r < 0 or r >= rows or c < 0 or c >= cols:
            continue
        kept += 1
        cell[i] = r * cols + c
        world_xy[i, 0], world_xy[i, 1] = wx, wy
        obstacle[i] = h >= floor_h
        r_lo, r_hi, c_lo, c_hi = min(r_lo, r), max(r_hi, r), min(c_lo, c), max(c_hi, c)
    if kept == 0:
        return 0, 0, 0
    cr, cc = cam_rc[0], cam_rc[1]
    r_lo = max(0, min(r_lo, int(np.floor(cr))))
    r_hi = min(rows - 1, max(r_hi, int(np.floor(cr))))
    c_lo = max(0, min(c_lo, int(np.floor(cc))))
    c_hi = min(cols - 1, max(c_hi, int(np.floor(cc))))
    wr, wc = r_hi - r_lo + 1, c_hi - c_lo + 1
    hits = np.zeros((wr, wc), np.int32)
    floor = np.zeros((wr, wc), np.bool_)
    depth_sum = np.zeros((wr, wc), np.float64)  # of the cell's obstacle points, for its ΔZ
    xy_sum = np.zeros((wr, wc, 2), np.float64)  # of the same points' world x, y
    for i in range(n):
        if cell[i] >= 0:
            r = cell[i] // cols - r_lo
            c = cell[i] % cols - c_lo
            if obstacle[i]:
                hits[r, c] += 1
                depth_sum[r, c] += points[i, 2]
                xy_sum[r, c, 0] += world_xy[i, 0]
                xy_sum[r, c, 1] += world_xy[i, 1]
            else:
                floor[r, c] = True
    missed = np.zeros((wr, wc), np.bool_)
    weight = np.ones((wr, wc), np.float64)
    for er in range(wr):
        for ec in range(wc):
            is_hit = hits[er, ec] >= min_points
            if not (is_hit or floor[er, ec]):
                continue
            if not is_hit:
                missed[er, ec] = True
            # Amanatides-Woo from the camera to the target cell's centre (window coordinates)
            sr, sc = cr - r_lo, cc - c_lo
            dr, dc = er + 0.5 - sr, ec + 0.5 - sc
            if is_hit:  # ±ΔZ along the ray in cells, ΔZ·L/z = z·error_per_m·L (L: the ray)
                spread = (depth_sum[er, ec] / hits[er, ec] * error_per_m
                          * np.sqrt(dr * dr + dc * dc))
                weight[er, ec] = 1.0 / max(1.0, 2.0 * spread)  # shared over ±ΔZ
            r, c = int(np.floor(sr)), int(np.floor(sc))
            step_r = 1 if dr > 0 else -1
            step_c = 1 if dc > 0 else -1
            t_dr = abs(1.0 / dr) if dr != 0 else np.inf
            t_dc = abs(1.0 / dc) if dc != 0 else np.inf
            t_r = ((r + (step_r > 0)) - sr) / dr if dr != 0 else np.inf
            t_c = ((c + (step_c > 0)) - sc) / dc if dc != 0 else np.inf
            for _ in range(abs(er - r) + abs(ec - c) + 2):
                if r == er and c == ec:
                    break
                if 0 <= r < wr and 0 <= c < wc:
                    missed[r, c] = True
                if t_r < t_c:
                    r += step_r
                    t_r += t_dr
                else:
                    c += step_c
                    t_c += t_dc
    n_hit, n_miss = 0, 0
    for er in range(wr):
        for ec in range(wc):
            gr, gc = er + r_lo, ec + c_lo
            if hits[er, ec] >= min_points:
                w = weight[er, ec]
                log_odds[gr, gc] = min(l_max, log_odds[gr, gc] + l_hit * w)
                old = surface_weight[gr, gc]
                for k in range(2):
                    mean = xy_sum[er, ec, k] / hits[er, ec]
                    surface_xy[gr, gc, k] = (mean if old == 0.0 else
                                             (surface_xy[gr, gc, k] * old + mean * w) / (old + w))
                surface_weight[gr, gc] = min(surface_memory, old + w)
                frame_hits[gr, gc] = True
                n_hit += 1
            elif missed[er, ec] and hits[er, ec] < opaque:
                if near_memory > 0 and log_odds[gr, gc] > 0 and res * np.hypot(
                        er + 0.5 - (cr - r_lo), ec + 0.5 - (cc - c_lo)) < near_memory:
                    continue  # an obstacle too near to be measured is not seen through
                log_odds[gr, gc] = max(l_min, log_odds[gr, gc] + l_miss)
                n_miss += 1
    return kept, n_hit, n_miss


def fit_floor_plane(points_world: np.ndarray, band: float, inlier: float,
                    min_points: int = 50) -> tuple[float, float, float]:
    """Least-squares floor plane z = a·x + b·y + c through the points within ``band`` m of
    z = 0, refitted once on the points within ``inlier`` m of the first fit. Returns (0, 0, 0)
    (the world floor) when fewer than ``min_points`` candidates exist."""
    p = points_world[np.abs(points_world[:, 2]) < band]
    plane = np.zeros(3)
    for _ in range(2):
        if len(p) < min_points:
            return 0.0, 0.0, 0.0
        A = np.column_stack([p[:, 0], p[:, 1], np.ones(len(p))])
        plane = np.linalg.lstsq(A, p[:, 2], rcond=None)[0]
        p = p[np.abs(A @ plane - p[:, 2]) < inlier]
    return float(plane[0]), float(plane[1]), float(plane[2])


def for_rig(config: OccupancyConfig, calibration: StereoCalibration) -> OccupancyConfig:
    """The map settings a stack believing ``calibration`` fuses with: ``config`` with the
    depth-error model's f·B (``focal_baseline``) from the rectified rig."""
    return config.model_copy(
        update={"focal_baseline": calibration.focal * calibration.rectified_baseline})


class LogOddsMap:
    """A world occupancy grid fused from point clouds.

    grid: the map's geometry; log_odds: (rows, cols) float64, 0 = unknown (see the module
    docstring for the update rule and the thresholds); surface_xy: (rows, cols, 2) float64,
    world x, y (m) of the obstacle points each cell was hit by (step 7), NaN where no point has
    fallen (a cell set by hand, e.g. from a true map, is taken to be hit at its centre);
    surface_weight: (rows, cols) the evidence behind it (0: none).
    """

    def __init__(self, grid: GridSpec, config: OccupancyConfig | None = None) -> None:
        self.grid = grid
        self.config = config or OccupancyConfig()
        self.log_odds = np.zeros(grid.shape, np.float64)
        self.surface_xy = np.full((*grid.shape, 2), np.nan)
        self.surface_weight = np.zeros(grid.shape, np.float64)
        self.hits = np.zeros(grid.shape, bool)

    def update(self, points_cam: np.ndarray, T_world_cam: np.ndarray, *,
               depth: np.ndarray | None = None, K: np.ndarray | None = None) -> UpdateStats:
        """Fuse one point cloud.

        points_cam: (N, 3) float, m, OpenCV camera frame; NaN/inf rows are ignored.
        T_world_cam: (4, 4) pose of that camera in the world frame.
        depth, K: the frame's (H, W) z-depth (m, NaN = none) in that camera and its (3, 3)
        camera matrix, for the floor's boundaries (step 6; without them, none).
        Afterwards ``hits`` ((rows, cols) bool) holds the cells this frame hit.
        """
        cfg = self.config
        pts = np.ascontiguousarray(points_cam, np.float32)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise ValueError(f"points_cam must be (N, 3), got {pts.shape}")
        T = np.asarray(T_world_cam, np.float64)
        plane = (0.0, 0.0, 0.0)
        if cfg.fit_floor and len(pts):
            sub = pts[:: max(1, len(pts) // 20000)]
            sub = sub[np.isfinite(sub).all(axis=1) & (sub[:, 2] >= cfg.min_depth)
                      & (sub[:, 2] <= cfg.max_depth)]
            plane = fit_floor_plane(transform_points(T, sub), cfg.floor_fit_band,
                                    cfg.floor_height)
        if depth is not None and cfg.floor_boundary_height > 0:
            if K is None:
                raise ValueError("floor boundaries from a depth image need its camera matrix K")
            pts = np.concatenate([pts, floor_boundary_points(depth, K, T, plane, cfg)])
        cam_rc = (T[1, 3] - self.grid.origin[1], T[0, 3] - self.grid.origin[0])
        self.hits = np.zeros(self.grid.shape, bool)
        kept, hits, misses = _fuse(
            self.log_odds, pts, np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]),
            np.array(plane), np.array(cam_rc) / self.grid.resolution,
            np.array(self.grid.origin, np.float64), float(self.grid.resolution),
            cfg.min_depth, cfg.max_depth, cfg.floor_height, cfg.robot_height, cfg.min_points,
            cfg.log_odds_hit, cfg.log_odds_miss, cfg.log_odds_min, cfg.log_odds_max,
            cfg.depth_error_per_m, self.surface_xy, self.surface_weight,
            float(cfg.surface_memory), cfg.near_memory, cfg.opaque_count, self.hits)
        return UpdateStats(len(pts), int(kept), int(hits), int(misses), plane)

    def clear_disc(self, center_xy: np.ndarray, radius: float) -> None:
        """Mark the cells whose centres lie within ``radius`` m of ``center_xy`` as free at the
        clamp (e.g. the robot's own footprint: it stands there)."""
        self.set_disc(center_xy, radius, self.config.log_odds_min)

    def set_disc(self, center_xy: np.ndarray, radius: float, log_odds: float, *,
                 heading: float = 0.0, half_angle: float = np.pi,
                 min_range: float = 0.0) -> None:
        """Set the log-odds of the cells whose centres lie within ``min_range``..``radius`` m of
        ``center_xy`` (world x, y, m) and within ``half_angle`` rad of ``heading`` (rad; the
        default: the whole disc); 0 forgets them (unknown)."""
        g = self.grid
        center_xy = np.asarray(center_xy, np.float64)[:2]
        lo = np.maximum(g.world_to_cell(center_xy - radius), 0)
        hi = np.minimum(g.world_to_cell(center_xy + radius) + 1, g.shape)
        if (hi <= lo).any():
            return
        rr, cc = np.mgrid[lo[0]:hi[0], lo[1]:hi[1]]
        xy = g.cell_to_world(np.stack([rr, cc], axis=-1))
        dx, dy = xy[..., 0] - center_xy[0], xy[..., 1] - center_xy[1]
        rng = np.hypot(dx, dy)
        inside = (rng <= radius) & (rng >= min_range)
        if half_angle < np.pi:
            inside &= np.abs(np.angle(np.exp(1j * (np.arctan2(dy, dx) - heading)))) <= half_angle
        self.log_odds[rr[inside], cc[inside]] = log_odds

    @property
    def occupied(self) -> np.ndarray:
        """(rows, cols) bool."""
        return self.log_odds > self.config.occupied_threshold

    @property
    def free(self) -> np.ndarray:
        """(rows, cols) bool."""
        return self.log_odds < self.config.free_threshold

    def occupancy(self) -> OccupancyMap:
        """The tri-state map (a copy)."""
        occupied = self.occupied
        return OccupancyMap(self.grid, occupied, ~(occupied | self.free))
