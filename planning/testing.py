"""Small exact worlds for testing and benchmarking the planners.

- Boxes on the floor z = 0 seen by a pinhole camera: the point cloud an ideal stereo camera
  would measure and the boxes' true footprint on a grid. boxes: (B, 6) float,
  (x_min, x_max, y_min, y_max, z_min, z_max) in the world frame, m.
- Occupancy grids: perfect mazes, rooms with rectangular obstacles, random noise.
- :class:`RecordingDrive`: a :class:`planning.drive.Drive` that keeps every command.
"""

from __future__ import annotations

import numpy as np

from planning.grid import GridSpec


def pinhole(width: int, height: int, hfov: float) -> np.ndarray:
    """(3, 3) K for an image of width x height px with a horizontal field of view (rad)."""
    f = (width / 2) / np.tan(hfov / 2)
    return np.array([[f, 0.0, (width - 1) / 2], [0.0, f, (height - 1) / 2], [0.0, 0.0, 1.0]])


def render_points(K: np.ndarray, size: tuple[int, int], T_world_cam: np.ndarray,
                  boxes: np.ndarray, *, floor: bool = True) -> np.ndarray:
    """The first surface (box or floor) along every pixel's ray.

    size: (width, height) px. Returns (H·W, 3) float32 points in the OpenCV camera frame, m;
    NaN rows for pixels that see nothing.
    """
    w, h = size
    u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    d_cam = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u)],
                     axis=-1).reshape(-1, 3)  # z = 1: the ray parameter t is the z-depth
    d = d_cam @ T_world_cam[:3, :3].T
    o = T_world_cam[:3, 3]
    t = np.full(len(d), np.inf)
    if floor:
        with np.errstate(divide="ignore", invalid="ignore"):
            tf = -o[2] / d[:, 2]
        t = np.where((d[:, 2] < 0) & (tf > 0), tf, t)
    boxes = np.asarray(boxes, np.float64).reshape(-1, 6)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
    for b in boxes:
        lo, hi = b[[0, 2, 4]], b[[1, 3, 5]]
        with np.errstate(invalid="ignore"):
            t1, t2 = (lo - o) * inv, (hi - o) * inv
        t_near = np.fmax.reduce(np.fmin(t1, t2), axis=1)  # fmin/fmax skip the NaNs of 0 * inf
        t_far = np.fmin.reduce(np.fmax(t1, t2), axis=1)
        hit = (t_near <= t_far) & (t_near > 0)
        t = np.where(hit & (t_near < t), t_near, t)
    pts = d_cam * t[:, None]
    pts[~np.isfinite(t)] = np.nan
    return pts.astype(np.float32)


def footprint(grid: GridSpec, boxes: np.ndarray) -> np.ndarray:
    """(rows, cols) bool: cells whose centre lies inside some box's (x, y) rectangle."""
    xy = grid.cell_to_world(np.stack(np.indices(grid.shape), axis=-1))
    out = np.zeros(grid.shape, bool)
    for b in np.asarray(boxes, np.float64).reshape(-1, 6):
        out |= ((xy[..., 0] >= b[0]) & (xy[..., 0] <= b[1])
                & (xy[..., 1] >= b[2]) & (xy[..., 1] <= b[3]))
    return out


def maze(n_rows: int, n_cols: int, corridor: int, wall: int, seed: int) -> np.ndarray:
    """(R, C) bool occupancy of a perfect maze (one path between any two places) of
    n_rows x n_cols maze cells, corridors ``corridor`` grid cells wide between walls ``wall``
    cells thick; carved by a seeded depth-first search."""
    rng = np.random.default_rng(seed)
    pitch = corridor + wall
    occ = np.ones((n_rows * pitch + wall, n_cols * pitch + wall), bool)

    def open_between(a: tuple[int, int], b: tuple[int, int]) -> None:
        (r0, r1), (c0, c1) = sorted((a[0], b[0])), sorted((a[1], b[1]))
        occ[wall + r0 * pitch: wall + r1 * pitch + corridor,
            wall + c0 * pitch: wall + c1 * pitch + corridor] = False

    seen = np.zeros((n_rows, n_cols), bool)
    seen[0, 0] = True
    open_between((0, 0), (0, 0))
    stack = [(0, 0)]
    while stack:
        r, c = stack[-1]
        nbrs = [(r + dr, c + dc) for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 0 <= r + dr < n_rows and 0 <= c + dc < n_cols and not seen[r + dr, c + dc]]
        if not nbrs:
            stack.pop()
            continue
        nxt = nbrs[int(rng.integers(len(nbrs)))]
        seen[nxt] = True
        open_between((r, c), nxt)
        stack.append(nxt)
    return occ


def room(rows: int, cols: int, n_boxes: int, seed: int) -> np.ndarray:
    """(rows, cols) bool: a walled room with ``n_boxes`` seeded rectangular obstacles."""
    rng = np.random.default_rng(seed)
    occ = np.zeros((rows, cols), bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    for _ in range(n_boxes):
        h, w = rng.integers(3, max(4, rows // 4)), rng.integers(3, max(4, cols // 4))
        r, c = rng.integers(1, rows - h - 1), rng.integers(1, cols - w - 1)
        occ[r:r + h, c:c + w] = True
    return occ


def random_grid(rows: int, cols: int, density: float, seed: int) -> np.ndarray:
    """(rows, cols) bool with each cell occupied with probability ``density``, corners free."""
    occ = np.random.default_rng(seed).random((rows, cols)) < density
    occ[0, 0] = occ[-1, -1] = False
    return occ


class RecordingDrive:
    """A :class:`planning.drive.Drive` that keeps every (v, ω) in :attr:`commands` and whether
    :meth:`stop` was called."""

    def __init__(self) -> None:
        self.commands: list[tuple[float, float]] = []
        self.stopped = False

    def command(self, v: float, omega: float) -> None:
        self.commands.append((v, omega))

    def stop(self) -> None:
        self.stopped = True
