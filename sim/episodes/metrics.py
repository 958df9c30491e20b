"""Episode and per-frame metrics as pure functions (no simulator, no renderer).

Navigation (per episode):

- ``path_length``: length of a polyline of (x, y) world positions, m.
- ``spl``: Success weighted by Path Length (Anderson et al. 2018, "On Evaluation of Embodied
  Navigation Agents"): ``S · l / max(p, l)`` with ``l`` the optimal path length and ``p`` the
  length actually driven; the runner takes ``l`` from code independent of the planner under
  test (:func:`sim.scenario.geodesic.shortest_length`: a visibility graph in continuous
  space, minus the goal tolerance).
- ``summarize_latency``: mean and 95th percentile per pipeline stage, ms.

Perception (per frame), the occupancy map against the ground-truth map:

- ``fov_mask``: grid cells a camera can see — inside the image, within the range band and,
  when the true depth is given, not hidden behind a nearer surface.
- ``occupancy_scores``: IoU, precision and recall of an estimated occupied grid against the
  truth, restricted to a mask, with a match tolerance (stereo depth error grows with Z², so
  an obstacle seen a cell too near is still found).

Undefined values (no cells to score) are NaN; aggregation skips them.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import numpy as np
from scipy import ndimage

from planning import costmap
from planning.astar import astar
from planning.grid import GridSpec
from planning.smoothing import shortcut


def path_length(xy: np.ndarray) -> float:
    """xy: (N, 2) world positions, m -> total polyline length, m (0 for N < 2)."""
    xy = np.asarray(xy, np.float64).reshape(-1, 2)
    if len(xy) < 2:
        return 0.0
    return float(np.sum(np.hypot(*np.diff(xy, axis=0).T)))


def spl(success: bool, optimal_length: float, actual_length: float) -> float:
    """Success weighted by (normalised inverse) path length, in [0, 1].

    optimal_length: shortest feasible path from start to goal, m (l); actual_length: the path
    driven, m (p). Returns ``l / max(p, l)`` on success, 0 otherwise; an optimum of 0 (start at
    the goal) with success gives 1.
    """
    if not success:
        return 0.0
    denom = max(actual_length, optimal_length)
    return 1.0 if denom <= 0.0 else float(optimal_length / denom)


def optimal_path(occupied: np.ndarray, grid: GridSpec, start_xy: np.ndarray,
                 goal_xy: np.ndarray, robot_radius: float) -> np.ndarray | None:
    """Shortest collision-free path for the robot's centre from start to goal: (N, 2) world
    x, y, m, from the exact start to the exact goal; None when no path exists.

    occupied: (rows, cols) bool ground truth. The map is inflated by ``robot_radius``
    (:func:`planning.costmap.inflate`), A* (8-connected, no corner cutting) runs from the start
    cell to the goal cell (snapped to the nearest free cell when the inflation covers them) and
    the path is shortened by line-of-sight smoothing.
    """
    blocked = costmap.inflate(np.asarray(occupied, bool), grid, robot_radius)
    start, goal = (tuple(int(v) for v in grid.world_to_cell(np.asarray(p, np.float64)))
                   for p in (start_xy, goal_xy))
    path = astar(blocked, start, goal, snap=True)
    if path is None:
        return None
    cells = shortcut(path.cells, blocked)
    return np.vstack([np.asarray(start_xy, np.float64)[None, :2],
                      grid.cell_to_world(cells)[1:-1], np.asarray(goal_xy, np.float64)[None, :2]])


def summarize_latency(samples: Mapping[str, Iterable[float]]) -> dict[str, float]:
    """samples: stage name -> durations in s. Returns ``latency_<stage>_ms`` (mean) and
    ``latency_<stage>_p95_ms`` per stage that has samples, plus ``latency_total_ms`` (the sum of
    the stage means)."""
    out: dict[str, float] = {}
    total = 0.0
    for stage, values in samples.items():
        v = np.asarray(list(values), np.float64) * 1e3
        if v.size == 0:
            continue
        out[f"latency_{stage}_ms"] = float(v.mean())
        out[f"latency_{stage}_p95_ms"] = float(np.percentile(v, 95))
        total += float(v.mean())
    if out:
        out["latency_total_ms"] = total
    return out


def aggregate_frames(frames: Sequence[Mapping[str, float]]) -> dict[str, float]:
    """Per-frame metric dicts -> ``<name>_mean`` over the frames where the value is finite, and
    ``<name>_min`` / ``<name>_max`` for the same. Keys absent from every frame are omitted."""
    keys = sorted({k for f in frames for k in f})
    out: dict[str, float] = {}
    for k in keys:
        v = np.asarray([f[k] for f in frames if k in f], np.float64)
        v = v[np.isfinite(v)]
        if v.size == 0:
            out[f"{k}_mean"] = float("nan")
            continue
        out[f"{k}_mean"] = float(v.mean())
        out[f"{k}_min"] = float(v.min())
        out[f"{k}_max"] = float(v.max())
    return out


def fov_mask(grid: GridSpec, K: np.ndarray, image_size: tuple[int, int],
             T_world_cam: np.ndarray, *, min_range: float = 0.3, max_range: float = 4.5,
             heights: Sequence[float] = (0.05, 0.3), depth: np.ndarray | None = None,
             occlusion_tolerance: float | None = None) -> np.ndarray:
    """Grid cells a pinhole camera observes, as a (rows, cols) bool mask.

    A cell is in view when a point at its centre, at any of ``heights`` (world z, m), projects
    inside the image (K: (3, 3) intrinsics of the image the depth belongs to; image_size:
    (w, h) px; T_world_cam: (4, 4) camera pose, OpenCV axes) with z-depth in
    [min_range, max_range] m. With ``depth`` ((h, w) float32 true z-depth, m, NaN = no surface)
    a point also has to be no farther than the surface seen at its pixel plus
    ``occlusion_tolerance`` (default: one cell diagonal): cells hidden behind nearer surfaces
    (the inside and back of a box) are not in view.
    """
    w, h = image_size
    rc = np.indices(grid.shape).reshape(2, -1).T
    xy = grid.cell_to_world(rc)
    hs = np.asarray(heights, np.float64)
    pts = np.concatenate([np.repeat(xy, len(hs), axis=0),
                          np.tile(hs, len(xy))[:, None]], axis=1)
    T_cam_world = np.linalg.inv(np.asarray(T_world_cam, np.float64))
    p_cam = pts @ T_cam_world[:3, :3].T + T_cam_world[:3, 3]
    z = p_cam[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = (p_cam @ np.asarray(K, np.float64).T)[:, :2] / z[:, None]
    ok = (z >= min_range) & (z <= max_range) & np.isfinite(uv).all(axis=1)
    ok &= (uv[:, 0] >= 0) & (uv[:, 0] < w) & (uv[:, 1] >= 0) & (uv[:, 1] < h)
    if depth is not None:
        tol = (np.sqrt(2.0) * grid.resolution if occlusion_tolerance is None
               else occlusion_tolerance)
        idx = np.flatnonzero(ok)
        u = uv[idx, 0].astype(np.int64)
        v = uv[idx, 1].astype(np.int64)
        surface = np.asarray(depth)[v, u]
        hidden = np.isfinite(surface) & (z[idx] > surface + tol)
        ok[idx[hidden]] = False
    return ok.reshape(len(xy), len(hs)).any(axis=1).reshape(grid.shape)


def near(cells: np.ndarray, tolerance_cells: int) -> np.ndarray:
    """(rows, cols) bool: cells within ``tolerance_cells`` (Chebyshev) of a True cell."""
    cells = np.asarray(cells, bool)
    if tolerance_cells <= 0:
        return cells
    return ndimage.binary_dilation(cells, np.ones((2 * tolerance_cells + 1,) * 2, bool))


def occupancy_scores(estimated: np.ndarray, truth: np.ndarray, mask: np.ndarray, *,
                     tolerance_cells: int = 1) -> dict[str, float]:
    """Occupancy map quality inside ``mask`` (all (rows, cols) bool).

    iou: |E ∩ T| / |E ∪ T| cell by cell. precision: share of estimated occupied cells within
    ``tolerance_cells`` (Chebyshev) of a true obstacle cell; recall: share of true obstacle
    cells within ``tolerance_cells`` of an estimated one. NaN when the denominator is empty.
    """
    est = np.asarray(estimated, bool) & mask
    tru = np.asarray(truth, bool) & mask
    near_truth, near_est = near(truth, tolerance_cells), near(estimated, tolerance_cells)
    n_est, n_tru, n_union = int(est.sum()), int(tru.sum()), int((est | tru).sum())
    nan = float("nan")
    return {
        "occ_iou": float((est & tru).sum() / n_union) if n_union else nan,
        "occ_precision": float((est & near_truth).sum() / n_est) if n_est else nan,
        "occ_recall": float((tru & near_est).sum() / n_tru) if n_tru else nan,
    }
