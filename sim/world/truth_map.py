"""The ground-truth obstacle map of a scenario, computed from its geometry (not by rendering).

World frame REP-103, grid convention of :mod:`planning.grid` (rows along +y, columns along +x).
A cell is occupied when the footprint of a wall or an obstacle overlaps it with positive area
(boxes at any yaw, by the separating-axis test; cylinders by the distance from the circle's
centre to the cell), counting only what could hit the robot: objects whose bottom lies below
``max_height`` (default: the top of the AGV, its camera mount). The robot itself and the
calibration target are not obstacles.

:func:`obstacle_distance` turns the map into the distance to the nearest obstacle and
:func:`clearance_along` the robot disc's clearance along a trajectory (negative = overlap),
accurate to about half a cell.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from planning import costmap
from planning.grid import GridSpec
from sim.scenario.schema import BoxObstacle, ScenarioSpec

#: Footprints: ("box", cx, cy, yaw, half_x, half_y) or ("cylinder", cx, cy, radius).
Footprint = tuple
#: Overlaps thinner than this (m) do not count: a footprint edge on a cell edge touches only.
EPS_M = 1e-9


def footprints(spec: ScenarioSpec, max_height: float | None = None) -> list[Footprint]:
    """The walls' and obstacles' footprints on the floor (world frame, m)."""
    top = spec.agv.camera.height if max_height is None else max_height
    out: list[Footprint] = []
    if spec.walls.enabled:
        x0, x1, y0, y1 = spec.world.bounds
        t = spec.walls.thickness
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        hx, hy = (x1 - x0) / 2 + t, (y1 - y0) / 2 + t
        out += [("box", cx, y1 + t / 2, 0.0, hx, t / 2), ("box", cx, y0 - t / 2, 0.0, hx, t / 2),
                ("box", x1 + t / 2, cy, 0.0, t / 2, hy), ("box", x0 - t / 2, cy, 0.0, t / 2, hy)]
    for ob in spec.obstacles:
        if ob.z >= top:
            continue
        p = ob.pose
        if isinstance(ob, BoxObstacle):
            out.append(("box", p.x, p.y, p.yaw, ob.size[0] / 2, ob.size[1] / 2))
        else:
            out.append(("cylinder", p.x, p.y, ob.radius))
    return out


def map_grid(spec: ScenarioSpec, resolution: float) -> GridSpec:
    """The grid of ``resolution`` m covering the room and its walls."""
    x0, x1, y0, y1 = spec.world.bounds
    t = spec.walls.thickness if spec.walls.enabled else 0.0
    return GridSpec.covering((x0 - t, x1 + t), (y0 - t, y1 + t), resolution)


def _mark(occ: np.ndarray, grid: GridSpec, fp: Footprint) -> None:
    """Set the cells of ``occ`` that ``fp`` overlaps, looking only at its bounding box."""
    res, h = grid.resolution, grid.resolution / 2
    if fp[0] == "box":
        _, bx, by, yaw, a, b = fp
        c, s = abs(np.cos(yaw)), abs(np.sin(yaw))
        ex, ey = a * c + b * s, a * s + b * c  # half extents of the axis-aligned bounding box
    else:
        _, bx, by, r = fp
        ex = ey = r
    ox, oy = grid.origin
    rows, cols = grid.shape
    c0 = max(int(np.floor((bx - ex - ox) / res)), 0)
    c1 = min(int(np.ceil((bx + ex - ox) / res)), cols)
    r0 = max(int(np.floor((by - ey - oy) / res)), 0)
    r1 = min(int(np.ceil((by + ey - oy) / res)), rows)
    if c0 >= c1 or r0 >= r1:
        return
    dx = (ox + (np.arange(c0, c1) + 0.5) * res - bx)[None, :]
    dy = (oy + (np.arange(r0, r1) + 0.5) * res - by)[:, None]
    if fp[0] == "box":
        cy_, sy_ = np.cos(yaw), np.sin(yaw)
        u = dx * cy_ + dy * sy_  # cell centre in the box's axes
        v = -dx * sy_ + dy * cy_
        hit = ((np.abs(dx) < h + ex - EPS_M) & (np.abs(dy) < h + ey - EPS_M)
               & (np.abs(u) < a + h * (c + s) - EPS_M) & (np.abs(v) < b + h * (c + s) - EPS_M))
    else:
        qx = np.maximum(np.abs(dx) - h + EPS_M, 0.0)
        qy = np.maximum(np.abs(dy) - h + EPS_M, 0.0)
        hit = qx**2 + qy**2 < (r - EPS_M) ** 2
    occ[r0:r1, c0:c1] |= hit


def truth_occupancy(spec: ScenarioSpec, grid: GridSpec | float, *,
                    max_height: float | None = None) -> tuple[np.ndarray, GridSpec]:
    """Occupied cells of ``grid`` (or of :func:`map_grid` at that resolution, m).

    Returns (occupied: (rows, cols) bool indexed [row, col] as in planning.grid, the grid).
    """
    if not isinstance(grid, GridSpec):
        grid = map_grid(spec, float(grid))
    occ = np.zeros(grid.shape, bool)
    for fp in footprints(spec, max_height):
        _mark(occ, grid, fp)
    return occ, grid


def obstacle_distance(occupied: np.ndarray, grid: GridSpec) -> np.ndarray:
    """Distance from each cell centre to the nearest occupied cell's boundary, m.

    occupied: (rows, cols) bool ground truth. Returns (rows, cols) float64: the centre-to-centre
    distance of :func:`planning.costmap.obstacle_distance` less half a cell (0 inside
    obstacles; +inf everywhere on a map without obstacles). Cells off the map count as free.
    """
    d = costmap.obstacle_distance(occupied, grid)
    return np.where(np.asarray(occupied, bool), 0.0, np.maximum(d - 0.5 * grid.resolution, 0.0))


def clearance_along(xy: np.ndarray, distance: np.ndarray, grid: GridSpec,
                    robot_radius: float) -> np.ndarray:
    """Clearance of the robot's disc at each trajectory point, m.

    xy: (N, 2) robot positions in the world frame, m; distance: (rows, cols) from
    :func:`obstacle_distance`. Bilinear interpolation between cell centres; points off the map
    take the nearest edge value. Returns (N,) float64 = distance − robot_radius.
    """
    xy = np.asarray(xy, np.float64).reshape(-1, 2)
    if np.isinf(distance).all():
        return np.full(len(xy), np.inf)
    col = (xy[:, 0] - grid.origin[0]) / grid.resolution - 0.5
    row = (xy[:, 1] - grid.origin[1]) / grid.resolution - 0.5
    d = ndimage.map_coordinates(distance, np.stack([row, col]), order=1, mode="nearest")
    return d - robot_radius
