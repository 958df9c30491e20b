"""The shortest path for the robot among a scenario's obstacles, by code independent of the
planner under test: a visibility graph in continuous space, not a grid, not A*.

Every footprint (:mod:`sim.scenario.footprints`: walls and static obstacles) is inflated by the
robot's radius into a convex polygon that circumscribes its exact rounded outline (the
Minkowski sum with a regular :data:`SIDES`-gon around the disc: at most r·(1/cos(π/SIDES) - 1)
too far out, 1 mm for a 0.2 m robot). The shortest path between two points avoiding convex
polygons runs through polygon vertices; the graph joins every pair of points (start, goal and
the vertices outside every polygon) whose segment enters no polygon's interior (a separating-
axis test), and Dijkstra (:func:`scipy.sparse.csgraph.shortest_path`) finds the way. A footprint
whose inflation already holds the start or the goal (a wall the robot starts beside) is left
out: the robot cannot be asked to avoid what it stands in.

SPL (:func:`sim.episodes.metrics.spl`) scores a driven path against :func:`shortest_length`
minus the goal tolerance: the shortest path that *ends in the goal's disc*.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path
from scipy.spatial import ConvexHull

from sim.scenario.footprints import Footprint, footprints
from sim.scenario.schema import ScenarioSpec

#: Sides of the polygon that circumscribes the robot's disc.
SIDES = 32
#: Slack of the interior tests, m: a segment grazing an edge or a vertex is outside.
EPS = 1e-9


def inflated_polygon(fp: Footprint, radius: float) -> np.ndarray:
    """(K, 2) counter-clockwise vertices of the footprint grown by ``radius`` (circumscribed)."""
    angles = (np.arange(SIDES) + 0.5) * 2 * math.pi / SIDES
    if fp[0] == "cylinder":
        _, cx, cy, r = fp
        rc = (r + radius) / math.cos(math.pi / SIDES)
        return np.column_stack([cx + rc * np.cos(angles), cy + rc * np.sin(angles)])
    _, cx, cy, yaw, hx, hy = fp
    c, s = math.cos(yaw), math.sin(yaw)
    corners = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]]) @ np.array(
        [[c, s], [-s, c]]) + [cx, cy]
    disc = radius / math.cos(math.pi / SIDES) * np.column_stack([np.cos(angles),
                                                                np.sin(angles)])
    points = (corners[:, None, :] + disc[None, :, :]).reshape(-1, 2)
    return points[ConvexHull(points).vertices]  # counter-clockwise


def _halfplanes(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Outward unit normals (K, 2) and offsets (K,) of a CCW polygon: inside is n·x < d."""
    edges = np.roll(poly, -1, axis=0) - poly
    normals = np.column_stack([edges[:, 1], -edges[:, 0]])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return normals, np.einsum("ij,ij->i", normals, poly)


def _inside(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(N,) whether each point lies strictly inside the polygon."""
    normals, d = _halfplanes(poly)
    return np.all(points @ normals.T < d - EPS, axis=1)


def _blocked(a: np.ndarray, b: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(M,) whether segment a[i]-b[i] enters the polygon's interior (no separating axis)."""
    normals, d = _halfplanes(poly)
    pa, pb = a @ normals.T, b @ normals.T                     # (M, K)
    separated = np.any(np.minimum(pa, pb) >= d - EPS, axis=1)
    direction = b - a
    m = np.column_stack([-direction[:, 1], direction[:, 0]])  # the segment's normal
    length = np.linalg.norm(m, axis=1, keepdims=True)
    m = m / np.where(length > 0, length, 1.0)
    side = poly @ m.T - np.einsum("ij,ij->i", m, a)           # (K, M)
    separated |= np.all(side >= -EPS, axis=0) | np.all(side <= EPS, axis=0)
    return ~separated


def shortest_length(spec: ScenarioSpec, start_xy, goal_xy, radius: float) -> float:
    """Length (m) of the shortest path of a disc of ``radius`` from start to goal among the
    scenario's walls and static obstacles; +inf when there is none."""
    start, goal = (np.asarray(p, np.float64)[:2] for p in (start_xy, goal_xy))
    ends = np.vstack([start, goal])
    polys = [p for p in (inflated_polygon(fp, radius) for fp in footprints(spec))
             if not _inside(ends, p).any()]
    x0, x1, y0, y1 = spec.world.bounds
    nodes = np.vstack([ends, *polys]) if polys else ends
    keep = ((nodes[:, 0] > x0) & (nodes[:, 0] < x1) & (nodes[:, 1] > y0) & (nodes[:, 1] < y1))
    for poly in polys:  # vertices in the room and in no polygon
        keep &= ~_inside(nodes, poly)
    keep[:2] = True
    nodes = nodes[keep]
    i, j = np.triu_indices(len(nodes), k=1)
    lo, hi = np.minimum(nodes[i], nodes[j]), np.maximum(nodes[i], nodes[j])
    free = np.ones(len(i), bool)
    for poly in polys:  # only the segments whose bounding box meets the polygon's
        near = free & np.all(lo < poly.max(axis=0), axis=1) & np.all(hi > poly.min(axis=0),
                                                                       axis=1)
        free[near] = ~_blocked(nodes[i[near]], nodes[j[near]], poly)
    i, j = i[free], j[free]
    weights = np.linalg.norm(nodes[i] - nodes[j], axis=1)
    graph = csr_matrix((weights, (i, j)), shape=(len(nodes), len(nodes)))
    dist = shortest_path(graph, directed=False, indices=0)
    return float(dist[1])
