"""Mapping and replanning: point clouds and poses in, a safe path to the goal out.

The closed loop, :class:`planning.stack.NavigationStack`, calls it once per frame between the
stereo pipeline and the follower (:mod:`planning.follow`): :meth:`Navigator.update` with the
point cloud ((N, 3), camera frame) and the camera's pose, then :meth:`Navigator.plan` from the
robot's pose; an empty path (no safe path) makes the follower brake to a stop.

Planning happens on the inflated map (cells within the robot's inscribed radius of an obstacle
are blocked; unknown cells too unless ``allow_unknown``) with the nav2 decaying cost added (A*)
or without it (``use_cost=False``: jump point search). The path is kept while it stays valid:
:meth:`Navigator.plan` replans from the robot's cell only when the goal changes, a segment of
the remaining smoothed path now touches a blocked cell, or the robot strayed more than
``max_deviation`` from it; ``replans`` counts them.

Why no D* Lite: it pays when a large search must be repeated after small map changes. Here a
replan is needed only when the path is blocked (not every frame), the robot's start moves every
time, the changes come in bursts of thousands of cells per frame near the robot (log-odds
updates in the field of view), and a full A* on a 20 m x 20 m map at 5 cm takes a few ms
(``tests/benchmarks/test_bench_planning.py``), below a frame's budget.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np

from planning.astar import astar
from planning.astar import warm_up as warm_up_astar
from planning.costmap import cost_map, obstacle_distance, planning_cost
from planning.grid import GridSpec, OccupancyMap
from planning.movers import MoverTracker
from planning.occupancy import LogOddsMap, UpdateStats
from planning.settings import NavigatorConfig
from planning.smoothing import polyline_free, shortcut
from stereo.errors import PlanningError

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class Plan:
    """The navigator's answer to one :meth:`Navigator.plan` call.

    status: ``"ok"`` (a path), ``"provisional"`` (a path through far obstacle cells, to look
        at them from nearer: ``look_closer_range``), ``"no_path"`` (goal unreachable on the
        current map) or ``"goal_blocked"`` (the goal cell is an obstacle or inflated); the robot
        should stop on either of the last two (``path_xy`` is then empty).
    path_xy: (N, 2) float64 smoothed waypoints, world x, y, m, from the planning start cell's
        centre to the goal cell's centre.
    cells: (M, 2) int64 the grid path (row, col) it was smoothed from.
    length: path length along path_xy, m. replanned: whether this call searched anew, and
    why (``reason``: "goal changed", "blocked", "deviated", "no path yet" or "").
    plan_time: seconds spent searching in this call (0 when the path was kept).
    """

    status: str
    path_xy: np.ndarray
    cells: np.ndarray
    length: float
    replanned: bool
    reason: str
    plan_time: float

    @property
    def ok(self) -> bool:
        """A path to follow (``"ok"`` or ``"provisional"``)."""
        return self.status in ("ok", "provisional")


def warm_up() -> None:
    """Compile (or load from numba's cache) every kernel the navigator uses, so that the first
    frame's timing is the work's and not the JIT's."""
    warm_up_astar()
    m = LogOddsMap(GridSpec(0.1, (0.0, 0.0), (4, 4)))
    m.update(np.array([[0.0, 0.0, 1.0]], np.float32), np.eye(4))
    shortcut(np.array([[0, 0], [1, 1], [2, 2]]), np.zeros((3, 3), bool))


def _empty(status: str, reason: str, replanned: bool, plan_time: float) -> Plan:
    return Plan(status, np.zeros((0, 2)), np.zeros((0, 2), np.int64), 0.0, replanned, reason,
                plan_time)


def _distance_to_polyline(p: np.ndarray, xy: np.ndarray) -> tuple[float, int]:
    """Distance from point p to the polyline and the index of the nearest segment's start."""
    if len(xy) == 1:
        return float(np.hypot(*(p - xy[0]))), 0
    a, b = xy[:-1], xy[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab),
                                                              1e-18), 0.0, 1.0)
    d = np.hypot(*(a + t[:, None] * ab - p).T)
    i = int(np.argmin(d))
    return float(d[i]), i


class Navigator:
    """Fuses point clouds into a :class:`planning.occupancy.LogOddsMap` and keeps a path.

    grid: the world map's geometry.
    """

    def __init__(self, grid: GridSpec, config: NavigatorConfig | None = None) -> None:
        self.grid = grid
        self.config = config or NavigatorConfig()
        self.map = LogOddsMap(grid, self.config.occupancy)
        self.replans = 0
        self._plan: Plan | None = None
        self._goal_cell: tuple[int, int] | None = None
        self._blocked: np.ndarray | None = None
        self._flank: np.ndarray | None = None
        self._unknown: np.ndarray | None = None
        self._near_unknown: np.ndarray | None = None
        self._near_flank: np.ndarray | None = None
        self._cost: np.ndarray | None = None
        self._distance: np.ndarray | None = None
        self.movers = (MoverTracker(grid, self.config.movers) if self.config.movers.enabled
                       else None)
        self.predicted = np.zeros(grid.shape, bool)
        self._outline = self._footprint_outline()
        warm_up()

    # -- mapping -------------------------------------------------------------------------------
    def update(self, points_cam: np.ndarray, *, T_world_cam: np.ndarray,
               pose: np.ndarray | None = None, t: float | None = None,
               depth: np.ndarray | None = None, K: np.ndarray | None = None) -> UpdateStats:
        """Fuse one point cloud ((N, 3), m, camera frame) seen from T_world_cam ((4, 4) the
        camera's pose in the world), and with the frame's depth image and camera matrix its
        floor's boundaries (:meth:`planning.occupancy.LogOddsMap.update`); with the robot's
        pose (x, y, yaw), also clear its footprint; with the frame's time t (s), track moving
        obstacles (:mod:`planning.movers`): :attr:`predicted` is where they go next, an
        obstacle to the planner."""
        tracking = self.movers is not None and t is not None
        was_free = self.map.free if tracking else None
        stats = self.map.update(points_cam, T_world_cam, depth=depth, K=K)
        if tracking:  # fresh hits: cells that read free before this frame (something moved in)
            hits = self.map.hits
            self.movers.update(hits, hits & was_free, t, T_world_cam[:2, 3])
            self.predicted = self.movers.predicted(t)
        if pose is not None and self.config.clear_footprint:
            self.map.clear_disc(np.asarray(pose, float)[:2], self.config.inflation.inscribed_radius)
        self.invalidate()
        return stats

    def forget_path(self) -> None:
        """Drop the current path: the next :meth:`plan` searches anew."""
        self._plan = None

    def invalidate(self) -> None:
        """Recompute the inflated map on the next plan (after editing ``map.log_odds``
        directly; :meth:`update` does this itself)."""
        self._blocked = None

    def occupancy(self) -> OccupancyMap:
        """The current tri-state map."""
        return self.map.occupancy()

    @property
    def blocked(self) -> np.ndarray:
        """(rows, cols) bool: where the robot's centre may not go (inflated obstacles, and
        unknown cells unless allowed)."""
        self._refresh()
        return self._blocked

    @property
    def flank(self) -> np.ndarray:
        """(rows, cols) bool: unknown cells within ``unknown_margin`` of an occupied one (an
        obstacle's unseen flank, the far side of a wall)."""
        self._refresh()
        return self._flank

    @property
    def near_unknown(self) -> np.ndarray:
        """(rows, cols) bool: cells within the inscribed radius of an unknown cell (the robot's
        centre there means its footprint touches unknown space)."""
        self._refresh()
        return self._near_unknown

    def _refresh(self) -> None:
        if self._blocked is not None:
            return
        occ = self.map.occupancy()
        cfg = self.config
        obstacles = occ.occupied | self.predicted
        d = obstacle_distance(obstacles, self.grid, surface_xy=self.map.surface_xy,
                              max_distance=max(cfg.inflation.inflation_radius,
                                               cfg.unknown_margin))
        radius = cfg.inflation.inscribed_radius + 1e-9
        blocked = d <= radius
        if not cfg.allow_unknown:
            blocked |= occ.unknown
        flank = occ.unknown & (d <= cfg.unknown_margin + 1e-9)
        self._blocked, self._flank, self._unknown = blocked, flank, occ.unknown
        self._distance = d
        self._near_unknown = obstacle_distance(occ.unknown, self.grid) <= radius
        self._near_flank = (obstacle_distance(flank, self.grid) <= radius if flank.any()
                            else np.zeros_like(flank))
        cost = None
        if cfg.use_cost:
            cost = planning_cost(cost_map(obstacles, self.grid, cfg.inflation, distance=d),
                                 cfg.inflation.cost_weight)
            if cfg.unknown_cost > 0:
                cost += cfg.unknown_cost * occ.unknown
            if cfg.flank_cost > 0 and flank.any():
                cost += cfg.flank_cost * self._near_flank
            if cfg.inflation.turn_cost > 0:
                cost += cfg.inflation.turn_cost * (d <= cfg.inflation.turning_radius + 1e-9)
        self._cost = cost

    def occupied_within(self, xy: np.ndarray, radius: float) -> bool:
        """Whether the map holds an obstacle within ``radius`` m of the world point ``xy``
        (measured from the centre of its cell; True off the map)."""
        self._refresh()
        rc = self.grid.world_to_cell(np.asarray(xy, float)[:2])
        if not self.grid.contains(rc):
            return True
        return bool(self._distance[rc[0], rc[1]] <= radius + 1e-9)

    def mark_occupied(self, xy_world: np.ndarray) -> None:
        """Mark the cells holding the (K, 2) world points (m) occupied, as one hit would
        (later frames that see the floor there clear them), and replan."""
        cells = self.grid.world_to_cell(np.asarray(xy_world, float).reshape(-1, 2))
        cells = cells[self.grid.contains(cells)]
        if not len(cells):
            return
        occ = self.config.occupancy
        lo = self.map.log_odds
        lo[cells[:, 0], cells[:, 1]] = np.maximum(lo[cells[:, 0], cells[:, 1]], occ.log_odds_hit)
        self.invalidate()
        self.forget_path()

    def forget(self, pose: np.ndarray, radius: float, *, half_angle: float = math.pi,
               min_range: float = 0.0) -> None:
        """Forget the map (unknown again) in the wedge within ``min_range``..``radius`` m of
        the robot at ``pose`` (x, y, yaw) and within ``half_angle`` rad of its heading (the
        cameras' view, where the next frame maps the place anew), and the path: nav2's "clear
        the costmap around the robot"."""
        x, y, yaw = (float(v) for v in np.asarray(pose, float)[:3])
        self.map.set_disc((x, y), radius, 0.0, heading=yaw, half_angle=half_angle,
                          min_range=min_range)
        self.invalidate()
        self.forget_path()

    def _ahead(self, pose: np.ndarray, path_xy: np.ndarray) -> np.ndarray:
        """(K, 2) int64 cells every half cell along the next ``look_ahead`` m of ``path_xy``
        from the robot's projection onto it (inside the grid)."""
        xy = np.asarray(pose, float)[:2]
        _, i = _distance_to_polyline(xy, path_xy)
        if len(path_xy) > 1:
            a, b = path_xy[i], path_xy[i + 1]
            t = float(np.clip((xy - a) @ (b - a) / max(float((b - a) @ (b - a)), 1e-18), 0, 1))
            pts = np.vstack([a + t * (b - a), path_xy[i + 1:]])
        else:
            pts = path_xy
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        s = np.arange(0.0, min(self.config.look_ahead, cum[-1]) + 1e-9, self.grid.resolution / 2)
        cells = self.grid.world_to_cell(np.column_stack([np.interp(s, cum, pts[:, 0]),
                                                         np.interp(s, cum, pts[:, 1])]))
        return cells[self.grid.contains(cells)]

    def speed_limit(self, pose: np.ndarray, path_xy: np.ndarray) -> float:
        """Fraction of the top speed the robot may keep on ``path_xy`` from ``pose``: 1, or
        ``unknown_speed`` while its footprint swept along the next ``look_ahead`` m touches
        unknown cells or the path is provisional."""
        cfg = self.config
        if cfg.unknown_speed >= 1.0 or len(path_xy) == 0:
            return 1.0
        if self._plan is not None and self._plan.status == "provisional":
            return cfg.unknown_speed
        if cfg.look_ahead <= 0:
            return 1.0
        cells = self._ahead(pose, path_xy)
        return cfg.unknown_speed if bool(self.near_unknown[cells[:, 0], cells[:, 1]].any()) \
            else 1.0

    def sweep_blocked(self, pose: np.ndarray, v: float, omega: float, horizon: float) -> bool:
        """Whether the robot's footprint, driven at (v, ω) (m/s, rad/s) from ``pose`` for
        ``horizon`` s, enters a cell the map holds occupied that the footprint at ``pose`` does
        not already cover: beside and behind the robot, out of the cameras' view, only the map
        knows what a turning corner would strike. The footprint's outline
        (:meth:`_footprint_outline`) is checked at every tenth of the horizon.
        """
        outline, covers = self._outline
        t = np.linspace(horizon / 10, horizon, 10)
        yaw = omega * t  # poses along the arc, in the frame of the robot at ``pose``
        straight = abs(omega) < 1e-9
        with np.errstate(divide="ignore", invalid="ignore"):
            px = np.where(straight, v * t, v * np.sin(yaw) / omega)
            py = np.where(straight, 0.0, v * (1.0 - np.cos(yaw)) / omega)
        cs, sn = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        bx = px[:, None] + cs * outline[:, 0] - sn * outline[:, 1]
        by = py[:, None] + sn * outline[:, 0] + cs * outline[:, 1]
        new = ~covers(bx, by)  # what the footprint covers now it cannot strike
        if not new.any():
            return False
        x0, y0, yaw0 = (float(q) for q in np.asarray(pose, float)[:3])
        cw, sw = math.cos(yaw0), math.sin(yaw0)
        xy = np.column_stack([x0 + cw * bx[new] - sw * by[new], y0 + sw * bx[new] + cw * by[new]])
        cells = self.grid.world_to_cell(xy)
        cells = cells[self.grid.contains(cells)]
        return bool((self.map.log_odds[cells[:, 0], cells[:, 1]]
                     > self.map.config.occupied_threshold).any())

    def _footprint_outline(self):
        """The robot's outline, (K, 2) robot-frame x, y (m) every half cell, and a test of which
        robot-frame points (x, y arrays) lie within its footprint grown by half a cell: the
        rectangle the inscribed and circumscribed radii describe about the point the robot
        turns on, or a disc for a round robot."""
        infl = self.config.inflation
        w, r = infl.inscribed_radius, infl.turning_radius
        half = self.grid.resolution / 2
        a = math.sqrt(max(r * r - w * w, 0.0))
        if a <= half:
            phi = np.linspace(0.0, math.tau, max(8, math.ceil(math.tau * w / half)),
                              endpoint=False)
            return (w * np.column_stack([np.cos(phi), np.sin(phi)]),
                    lambda x, y: np.hypot(x, y) <= w + half)
        xs = np.linspace(-a, a, max(2, math.ceil(2 * a / half)))
        ys = np.linspace(-w, w, max(2, math.ceil(2 * w / half)))
        outline = np.concatenate([np.column_stack([xs, np.full(len(xs), side)])
                                  for side in (w, -w)]
                                 + [np.column_stack([np.full(len(ys), end), ys])
                                    for end in (a, -a)])
        return outline, lambda x, y: (np.abs(x) <= a + half) & (np.abs(y) <= w + half)

    def flank_ahead(self, pose: np.ndarray, path_xy: np.ndarray) -> np.ndarray | None:
        """(2,) world x, y (m) of the unseen flank the footprint will touch first along the next
        ``look_ahead`` m of ``path_xy`` (the mean of the flank cells within reach of that
        point), or None when it touches none."""
        if self.config.look_ahead <= 0 or len(path_xy) == 0:
            return None
        self._refresh()
        cells = self._ahead(pose, path_xy)
        touching = self._near_flank[cells[:, 0], cells[:, 1]]
        if not touching.any():
            return None
        first = self.grid.cell_to_world(cells[int(np.argmax(touching))])
        rc = np.argwhere(self._flank)
        xy = self.grid.cell_to_world(rc)
        reach = self.config.inflation.inscribed_radius + self.grid.resolution
        near = np.hypot(*(xy - first).T) <= reach
        return xy[near].mean(axis=0) if near.any() else first

    # -- planning ------------------------------------------------------------------------------
    def plan(self, pose: np.ndarray, goal_xy: np.ndarray) -> Plan:
        """The path from the robot at ``pose`` (x, y, yaw) to ``goal_xy`` (world, m): the
        current one while valid, else a new one from the robot's cell. A robot standing in a
        blocked cell plans from the nearest free cell. Raises :class:`PlanningError` when the
        robot or goal is off the map."""
        self._refresh()
        blocked = self._blocked
        xy = np.asarray(pose, float)[:2]
        robot = tuple(int(v) for v in self.grid.world_to_cell(xy))
        goal = tuple(int(v) for v in self.grid.world_to_cell(np.asarray(goal_xy, float)))
        for name, cell, where in (("robot", robot, xy), ("goal", goal, goal_xy)):
            if not bool(self.grid.contains(np.array(cell))):
                x, y = (float(v) for v in np.asarray(where, float)[:2])
                x0, x1, y0, y1 = (float(v) for v in self.grid.extent)
                raise PlanningError(f"{name} at ({x:.3f}, {y:.3f}) m is outside the map "
                                    f"(x {x0:g}..{x1:g}, y {y0:g}..{y1:g} m)")
        reason = self._why_replan(xy, goal)
        if not reason:
            kept = self._plan
            return Plan(kept.status, kept.path_xy, kept.cells, kept.length, False, "", 0.0)
        t0 = time.perf_counter()
        path = None if blocked[goal] else astar(blocked, robot, goal, cost=self._cost, snap=True)
        status = "ok"
        if path is None:
            status = "provisional"
            path = self._look_closer(xy, robot, goal)
        elapsed = time.perf_counter() - t0
        self.replans += 1
        self._goal_cell = goal
        if path is None:
            self._plan = None
            if blocked[goal]:
                return _empty("goal_blocked", reason, True, elapsed)
            logger.info("replan (%s): no path from %s to %s", reason, robot, goal)
            return _empty("no_path", reason, True, elapsed)
        smooth = shortcut(path.cells, self._shortcut_blocked(path.cells))
        path_xy = self.grid.cell_to_world(smooth)
        length = float(np.hypot(*np.diff(path_xy, axis=0).T).sum())
        self._plan = Plan(status, path_xy, path.cells, length, True, reason, elapsed)
        logger.debug("replan (%s): %s, %.2f m, %d expanded, %.1f ms", reason, status, length,
                     path.expanded, elapsed * 1e3)
        return self._plan

    def _look_closer(self, xy: np.ndarray, robot: tuple[int, int], goal: tuple[int, int]):
        """The provisional A* path (``look_closer_range``): through blocked cells beyond the
        range at ``look_closer_cost`` each, or None (disabled, or no way even so)."""
        cfg = self.config
        if cfg.look_closer_range <= 0:
            return None
        waived = self._far(xy) & self._blocked
        if not cfg.allow_unknown:
            waived &= ~self._unknown  # unknown space stays out of bounds
        blocked = self._blocked & ~waived
        if blocked[goal]:
            return None  # a goal within the range (or unknown, not allowed) stays blocked
        base = np.zeros(self.grid.shape) if self._cost is None else self._cost
        return astar(blocked, robot, goal, cost=np.where(waived, cfg.look_closer_cost, base),
                     snap=True)

    def _far(self, xy: np.ndarray) -> np.ndarray:
        """(rows, cols) bool: cells whose centre lies beyond ``look_closer_range`` of ``xy``."""
        g = self.grid
        x = g.origin[0] + (np.arange(g.shape[1]) + 0.5) * g.resolution - xy[0]
        y = g.origin[1] + (np.arange(g.shape[0]) + 0.5) * g.resolution - xy[1]
        return np.hypot(x[None, :], y[:, None]) > self.config.look_closer_range

    def _shortcut_blocked(self, cells: np.ndarray) -> np.ndarray:
        """Where a shortcut of the A* path ``cells`` may not pass: blocked cells, and unknown
        cells or cells costlier than ``max_shortcut_cost``, that the path itself avoided (so
        smoothing keeps A*'s preference for seen floor and its clearance from obstacles, and a
        provisional path crosses far obstacles only where A* did)."""
        if self._cost is None:
            out = self._blocked.copy()
        else:
            out = self._blocked | (self._cost > self.config.max_shortcut_cost) | self._unknown
        out[cells[:, 0], cells[:, 1]] = False
        return out

    def _why_replan(self, xy: np.ndarray, goal: tuple[int, int]) -> str:
        plan = self._plan
        if plan is None:
            return "no path yet"
        if goal != self._goal_cell:
            return "goal changed"
        if plan.status == "provisional":
            return "provisional"  # each frame: a way may have opened, or the range moved on
        deviation, seg = _distance_to_polyline(xy, plan.path_xy)
        if deviation > self.config.max_deviation:
            return "deviated"
        if not polyline_free(self._blocked, self.grid.world_to_continuous(plan.path_xy[seg:])):
            return "blocked"
        return ""
