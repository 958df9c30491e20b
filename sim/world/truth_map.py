"""The ground-truth obstacle map of a scenario, computed from its geometry (not by rendering).

World frame REP-103, grid convention of :mod:`planning.grid` (rows along +y, columns along +x).
:func:`truth_occupancy` (:mod:`sim.scenario.footprints`, re-exported here): a cell is occupied
when the footprint of a wall or a static obstacle overlaps it with positive area, counting only
what could hit the robot: objects whose bottom lies below ``max_height`` (default: the top of
the AGV, its camera mount). The robot itself, the calibration target and moving obstacles are
not on it.

:func:`obstacle_distance` turns the map into the distance to the nearest obstacle and
:func:`clearance_along` the robot disc's clearance along a trajectory (negative = overlap),
accurate to about half a cell.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from planning import costmap
from planning.grid import GridSpec
from sim.scenario.footprints import truth_occupancy

__all__ = ["clearance_along", "obstacle_distance", "truth_occupancy"]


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
