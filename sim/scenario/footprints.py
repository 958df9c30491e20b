"""The floor plan of a scenario: what a robot can hit, where, at a given time. Numpy only.

World frame REP-103, grid convention of :mod:`planning.grid` (rows along +y, columns along +x).
A footprint is ``("box", cx, cy, yaw, half_x, half_y)`` or ``("cylinder", cx, cy, radius)``, m.
Only what could hit the robot counts: objects whose bottom lies below ``max_height`` (default:
the robot's camera mount); a table top above it is not an obstacle, its legs are.

- :func:`footprints`: the walls' and static obstacles' footprints, and the moving obstacles'
  at a time ``t`` when one is given; :func:`truth_occupancy` rasterises them (a cell is occupied
  when a footprint overlaps it with positive area: boxes at any yaw by the separating-axis test,
  cylinders by the distance from the circle's centre to the cell).
- :func:`obstacle_xy`: where a moving obstacle's scripted path (:class:`~sim.scenario.schema.
  ObstaclePath`) has it at time t; :func:`footprint_distance`: the distance from points to a
  footprint.
- :func:`robot_radius`: the disc about the robot's origin that holds the AGV;
  :func:`robot_half_width`: half the band it sweeps driving straight; :func:`robot_footprints`
  and :func:`footprint_clearance`: the AGV's own boxes at a pose and their gap to the others.

The true maps of :mod:`sim.world.truth_map`, the scene's mocap bodies (:mod:`sim.world.scene`),
the oracle and the room generator (:mod:`sim.scenario.generator`) all take their geometry from
here.
"""

from __future__ import annotations

import math

import numpy as np

from planning.grid import GridSpec
from sim.scenario.schema import AgvSpec, BoxObstacle, CylinderObstacle, ScenarioSpec

#: Footprints: ("box", cx, cy, yaw, half_x, half_y) or ("cylinder", cx, cy, radius).
Footprint = tuple
#: Overlaps thinner than this (m) do not count: a footprint edge on a cell edge touches only.
EPS_M = 1e-9


def robot_radius(agv: AgvSpec) -> float:
    """Radius (m) of the smallest disc about the robot's origin (the axle midpoint) that holds
    the chassis and the wheels: the footprint the planner inflates obstacles by."""
    length, width = agv.footprint
    chassis = math.hypot(abs(agv.chassis_x) + length / 2, width / 2)
    wheels = math.hypot(agv.wheel_radius, agv.wheel_base / 2 + agv.wheel_width / 2)
    return max(chassis, wheels)


def robot_half_width(agv: AgvSpec) -> float:
    """Half the width (m) of the band the robot sweeps driving straight: the chassis' or the
    wheels' outer faces, whichever reach farther from its centre line."""
    return max(agv.footprint[1] / 2, agv.wheel_base / 2 + agv.wheel_width / 2)


def robot_footprints(agv: AgvSpec, pose: np.ndarray) -> list[Footprint]:
    """The AGV's chassis and wheels as box footprints (world frame, m) with the robot at
    ``pose`` (x, y, yaw of its axle midpoint)."""
    x, y, yaw = (float(v) for v in pose)
    c, s = math.cos(yaw), math.sin(yaw)
    parts = [(agv.chassis_x, 0.0, agv.footprint[0] / 2, agv.footprint[1] / 2)]
    parts += [(0.0, side * agv.wheel_base / 2, agv.wheel_radius, agv.wheel_width / 2)
              for side in (1.0, -1.0)]
    return [("box", x + c * px - s * py, y + s * px + c * py, yaw, a, b) for px, py, a, b in parts]


def footprint_clearance(robot: list[Footprint], others: list[Footprint],
                        step: float = 0.005) -> float:
    """The gap (m) between the robot's box footprints and the others (0 where they touch or
    overlap; +inf without others): the least distance from points every ``step`` m along the
    robot's outlines, so within about ``step``/2 of the exact gap."""
    if not others:
        return math.inf
    outline = []
    for _, cx, cy, yaw, a, b in robot:
        n_a, n_b = max(2, math.ceil(2 * a / step) + 1), max(2, math.ceil(2 * b / step) + 1)
        u, v = np.linspace(-a, a, n_a), np.linspace(-b, b, n_b)
        local = np.vstack([np.column_stack([u, np.full(n_a, b)]),
                           np.column_stack([u, np.full(n_a, -b)]),
                           np.column_stack([np.full(n_b, a), v]),
                           np.column_stack([np.full(n_b, -a), v])])
        c, s = math.cos(yaw), math.sin(yaw)
        outline.append(local @ np.array([[c, s], [-s, c]]) + (cx, cy))
    pts = np.vstack(outline)
    centres = np.array([fp[1:3] for fp in others], np.float64)
    if any((footprint_distance(r, centres) == 0).any() for r in robot):
        return 0.0  # an obstacle's centre under the robot: its outline may lie wholly inside
    return float(min(footprint_distance(fp, pts).min() for fp in others))


def obstacle_xy(ob: BoxObstacle | CylinderObstacle, t: float | np.ndarray) -> np.ndarray:
    """(x, y) of the obstacle's centre at time(s) ``t`` s: (2,) for a scalar, (N, 2) for (N,).

    A static obstacle stays at its pose. A moving one runs at ``path.speed`` along the polyline
    pose → waypoints, then back to the pose (``loop``) or back through the waypoints in reverse
    (``pingpong``), round and round; yaw is constant."""
    t_arr = np.asarray(t, np.float64)
    start = np.array([ob.pose.x, ob.pose.y])
    if ob.path is None:
        return np.broadcast_to(start, (*t_arr.shape, 2)).copy()
    pts = np.vstack([start, np.asarray(ob.path.waypoints, np.float64)])
    pts = np.vstack([pts, start]) if ob.path.mode == "loop" else np.vstack([pts, pts[-2::-1]])
    seg = np.hypot(*np.diff(pts, axis=0).T)
    total = float(seg.sum())
    if total <= 0.0:
        return np.broadcast_to(start, (*t_arr.shape, 2)).copy()
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.mod(ob.path.speed * t_arr, total)
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    frac = np.where(seg[i] > 0, (s - cum[i]) / np.where(seg[i] > 0, seg[i], 1.0), 0.0)
    return pts[i] + frac[..., None] * (pts[i + 1] - pts[i])


def obstacle_footprint(ob: BoxObstacle | CylinderObstacle,
                       xy: np.ndarray | None = None) -> Footprint:
    """The obstacle's footprint with its centre at ``xy`` (default: its pose)."""
    x, y = (ob.pose.x, ob.pose.y) if xy is None else (float(xy[0]), float(xy[1]))
    if isinstance(ob, BoxObstacle):
        return ("box", x, y, ob.pose.yaw, ob.size[0] / 2, ob.size[1] / 2)
    return ("cylinder", x, y, ob.radius)


def wall_footprints(spec: ScenarioSpec) -> list[Footprint]:
    """The four walls' footprints (none when ``walls.enabled`` is false)."""
    if not spec.walls.enabled:
        return []
    x0, x1, y0, y1 = spec.world.bounds
    t = spec.walls.thickness
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    hx, hy = (x1 - x0) / 2 + t, (y1 - y0) / 2 + t
    return [("box", cx, y1 + t / 2, 0.0, hx, t / 2), ("box", cx, y0 - t / 2, 0.0, hx, t / 2),
            ("box", x1 + t / 2, cy, 0.0, t / 2, hy), ("box", x0 - t / 2, cy, 0.0, t / 2, hy)]


def footprints(spec: ScenarioSpec, max_height: float | None = None, *,
               t: float | None = None, static: bool = True) -> list[Footprint]:
    """Footprints on the floor (world frame, m) of what the robot can hit: with ``static``,
    the walls and the static obstacles; with a time ``t`` (s), the moving obstacles where their
    paths have them then (without, none of them)."""
    top = spec.agv.camera.height if max_height is None else max_height
    out: list[Footprint] = wall_footprints(spec) if static else []
    for ob in spec.obstacles:
        if ob.z >= top:
            continue
        if ob.path is None and static:
            out.append(obstacle_footprint(ob))
        elif ob.path is not None and t is not None:
            out.append(obstacle_footprint(ob, obstacle_xy(ob, t)))
    return out


def map_grid(spec: ScenarioSpec, resolution: float) -> GridSpec:
    """The grid of ``resolution`` m covering the room and its walls."""
    x0, x1, y0, y1 = spec.world.bounds
    t = spec.walls.thickness if spec.walls.enabled else 0.0
    return GridSpec.covering((x0 - t, x1 + t), (y0 - t, y1 + t), resolution)


def mark(occ: np.ndarray, grid: GridSpec, fp: Footprint) -> None:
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


def rasterize(fps: list[Footprint], grid: GridSpec) -> np.ndarray:
    """(rows, cols) bool: the cells any of the footprints overlaps."""
    occ = np.zeros(grid.shape, bool)
    for fp in fps:
        mark(occ, grid, fp)
    return occ


def truth_occupancy(spec: ScenarioSpec, grid: GridSpec | float, *,
                    max_height: float | None = None) -> tuple[np.ndarray, GridSpec]:
    """Occupied cells of ``grid`` (or of :func:`map_grid` at that resolution, m): the walls and
    the static obstacles (moving obstacles are not on the true map; :func:`footprints` with a
    time has them).

    Returns (occupied: (rows, cols) bool indexed [row, col] as in planning.grid, the grid).
    """
    if not isinstance(grid, GridSpec):
        grid = map_grid(spec, float(grid))
    return rasterize(footprints(spec, max_height), grid), grid


def footprint_distance(fp: Footprint, xy: np.ndarray) -> np.ndarray:
    """Distance (m) from points ``xy`` ((N, 2) or (2,), world frame) to the footprint: 0 inside,
    else to its boundary. Returns (N,) float64 (or a scalar array for one point)."""
    p = np.asarray(xy, np.float64)
    if fp[0] == "cylinder":
        _, cx, cy, r = fp
        return np.maximum(np.hypot(p[..., 0] - cx, p[..., 1] - cy) - r, 0.0)
    _, cx, cy, yaw, a, b = fp
    dx, dy = p[..., 0] - cx, p[..., 1] - cy
    c, s = math.cos(yaw), math.sin(yaw)
    u = np.maximum(np.abs(dx * c + dy * s) - a, 0.0)
    v = np.maximum(np.abs(-dx * s + dy * c) - b, 0.0)
    return np.hypot(u, v)
