"""Inflation by the robot's radius and the nav2-style cost map.

Distances are Euclidean from cell centres to the nearest obstacle (``scipy.ndimage.
distance_transform_edt`` between cell centres), in m; where the map knows where inside its cells
the obstacles' surfaces lie (:attr:`planning.occupancy.LogOddsMap.surface_xy`), near cells measure
to those points instead (:func:`obstacle_distance`).
Costs follow nav2's inflation layer (uint8): ``LETHAL`` on obstacle cells, ``INSCRIBED`` within
the robot's inscribed radius of one (the robot's centre there means a collision), then
``(INSCRIBED - 1)·exp(-cost_scaling_factor·(d - inscribed_radius))`` out to
``inflation_radius``, 0 beyond; ``NO_INFORMATION`` on unknown cells when a mask is given.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from planning.grid import GridSpec
from planning.settings import InflationConfig

FREE = 0
INSCRIBED = 253
LETHAL = 254
NO_INFORMATION = 255
_EPS = 1e-9  # m: a distance equal to a radius up to rounding counts as within it


def obstacle_distance(occupied: np.ndarray, grid: GridSpec, *,
                      surface_xy: np.ndarray | None = None,
                      max_distance: float = np.inf) -> np.ndarray:
    """(R, C) float64: distance from each cell centre to the nearest obstacle, m (inf
    everywhere when there is none).

    Without ``surface_xy``: to the nearest occupied cell's centre (0 on obstacles). With it,
    (R, C, 2) world x, y (m) of each occupied cell's surface (NaN: its centre), cells whose centre
    lies within ``max_distance`` (m) of one of those points measure to the nearest point; farther
    cells keep the centre distance."""
    occupied = np.asarray(occupied, bool)
    if not occupied.any():
        return np.full(occupied.shape, np.inf)
    d = ndimage.distance_transform_edt(~occupied) * grid.resolution
    if surface_xy is None:
        return d
    rc = np.argwhere(occupied)
    points = surface_xy[occupied]
    missing = np.isnan(points).any(axis=1)
    points[missing] = grid.cell_to_world(rc[missing])
    # a point lies in its cell, within half a diagonal of the centre the transform measured to
    near = d <= max_distance + grid.resolution * np.sqrt(0.5)
    centres = grid.cell_to_world(np.argwhere(near))
    exact, _ = cKDTree(points).query(centres, distance_upper_bound=max_distance + _EPS)
    d[near] = np.where(np.isfinite(exact), exact, d[near])
    return d


def inflate(occupied: np.ndarray, grid: GridSpec, radius: float) -> np.ndarray:
    """(R, C) bool: cells whose centre lies within ``radius`` m of an occupied cell's centre
    (including the occupied cells; up to 1e-9 m of rounding): where the robot's centre must
    not go."""
    return obstacle_distance(occupied, grid) <= radius + _EPS


def cost_map(occupied: np.ndarray, grid: GridSpec, config: InflationConfig | None = None, *,
             unknown: np.ndarray | None = None,
             distance: np.ndarray | None = None) -> np.ndarray:
    """(R, C) uint8 nav2 costs (see the module docstring). ``distance`` may pass a precomputed
    :func:`obstacle_distance`."""
    cfg = config or InflationConfig()
    d = obstacle_distance(occupied, grid) if distance is None else distance
    with np.errstate(over="ignore"):
        decay = (INSCRIBED - 1) * np.exp(-cfg.cost_scaling_factor
                                         * (d - cfg.inscribed_radius))
    costs = np.where(d <= cfg.inflation_radius + _EPS, decay, 0.0).astype(np.uint8)
    costs[d <= cfg.inscribed_radius + _EPS] = INSCRIBED
    costs[np.asarray(occupied, bool)] = LETHAL
    if unknown is not None:
        costs[np.asarray(unknown, bool) & (costs == FREE)] = NO_INFORMATION
    return costs


def planning_cost(costs: np.ndarray, weight: float = 1.0) -> np.ndarray:
    """(R, C) float64 A* entry costs from a cost map: inf on LETHAL and INSCRIBED cells,
    ``weight·c/(INSCRIBED - 1)`` elsewhere (NO_INFORMATION counts as free: whether unknown cells
    may be entered is A*'s ``allow_unknown``)."""
    c = costs.astype(np.float64)
    out = weight * c / (INSCRIBED - 1)
    out[costs == NO_INFORMATION] = 0.0
    out[(costs == LETHAL) | (costs == INSCRIBED)] = np.inf
    return out
