"""Cross-check of A* against OMPL's asymptotically optimal sampling planners on the same map.

The inflated grid becomes an OMPL 2 problem: a 2-D ``RealVectorStateSpace`` over the map's
extent in metres. A state is valid when every cell touched by the square of half-width
``margin`` around it is free; motions are checked every ``motion_resolution`` cells (default
1/4 cell) and the margin is half that spacing, so a motion OMPL accepts is free under the exact
segment rule of :mod:`planning.smoothing` (which is checked again for every returned path).
RRT*, PRM* and BIT* each run with the path-length objective, for a time budget or (RRT* and
BIT*, :data:`REPRODUCIBLE`) for a number of iterations.

Determinism: OMPL draws every sampler's seed from one process-wide generator, which
``seed`` resets (``ompl.util.RNG.setSeed``) before the planners are built. A time budget still
makes the result depend on the machine's speed, so only a seeded, iteration-bounded run of the
reproducible planners repeats exactly. PRM* cannot: it grows its roadmap in time slices while a
second thread looks for solutions (and a Python termination condition deadlocks that thread).

Agreement: the smoothed A* path must be no longer than the best OMPL path plus
``tolerance = resolution · (1 + √2 · k)``, k the number of interior vertices of the smoothed
path. Rationale: smoothed vertices sit on cell centres, at least ½ cell from any blocked cell
along both axes, while OMPL may pass within ``margin`` of a blocked corner; moving a vertex by
δ changes a polyline's length by at most 2δ, and δ ≤ √2/2 cell per wrapped corner; the extra
resolution covers the two end cells.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np

from planning.astar import astar
from planning.grid import GridSpec
from planning.smoothing import length_m, polyline_free, shortcut
from stereo.errors import PlanningError

logger = logging.getLogger(__name__)

PLANNERS = ("RRTstar", "PRMstar", "BITstar")
#: The planners that can stop after a number of iterations (single-threaded): seeded, they repeat.
REPRODUCIBLE = ("RRTstar", "BITstar")


def ompl_seed(seed: int) -> int:
    """OMPL's seed for a job seed: a positive 32-bit integer (OMPL ignores 0)."""
    return int(seed) % (2**32 - 1) + 1


def _iteration_limit(n: int):
    """A termination condition that fires at the planner's (n+1)-th check: after n iterations."""
    import ompl.base as ob

    calls = [0]

    def done() -> bool:
        calls[0] += 1
        return calls[0] > n

    return ob.PlannerTerminationCondition(done)


@dataclass(frozen=True)
class PlannerResult:
    """One planner's answer. path_xy: (N, 2) world x, y, m (empty when unsolved); length in m;
    time in s; exact: the goal was reached; collision_free: under the exact segment rule."""

    name: str
    solved: bool
    exact: bool
    length: float
    time: float
    collision_free: bool
    path_xy: np.ndarray


@dataclass(frozen=True)
class CrossCheckResult:
    """A* (raw and smoothed) against every OMPL planner on one problem; lengths in m, times s.

    ``agrees``: some OMPL planner solved the problem exactly, A*'s paths and every OMPL path
    found are collision-free, and ``smoothed_length <= best_ompl_length + tolerance``; with no
    OMPL solution there is nothing to agree with, so it is False. ``rows()`` gives a table.
    """

    astar_length: float
    smoothed_length: float
    astar_time: float
    astar_expanded: int
    astar_path_xy: np.ndarray
    smoothed_xy: np.ndarray
    planners: tuple[PlannerResult, ...]
    tolerance: float
    astar_collision_free: bool

    @property
    def ompl_solved(self) -> bool:
        return any(p.exact for p in self.planners)

    @property
    def best_ompl_length(self) -> float:
        lengths = [p.length for p in self.planners if p.exact]
        return min(lengths) if lengths else math.inf

    @property
    def agrees(self) -> bool:
        return (self.ompl_solved and self.astar_collision_free
                and all(p.collision_free for p in self.planners if p.solved)
                and self.smoothed_length <= self.best_ompl_length + self.tolerance)

    HEADERS = ("planner", "length_m", "time_s", "exact", "collision_free")

    def rows(self) -> list[tuple[str, float, float, bool, bool]]:
        return ([("A*", self.astar_length, self.astar_time, True, self.astar_collision_free),
                 ("A* smoothed", self.smoothed_length, self.astar_time, True,
                  self.astar_collision_free)]
                + [(p.name, p.length, p.time, p.exact, p.collision_free)
                   for p in self.planners])


def _validity(blocked: np.ndarray, grid: GridSpec, margin: float):
    """A fast pure-Python validity test of a world (x, y) point: the cells touched by the
    square of half-width ``margin`` cells around it must all be free."""
    rows, cols = blocked.shape
    flat = bytes(np.ascontiguousarray(blocked, np.uint8).ravel())
    ox, oy = grid.origin
    inv = 1.0 / grid.resolution
    floor = math.floor

    def valid(x: float, y: float) -> bool:
        c, r = (x - ox) * inv, (y - oy) * inv
        r0, r1, c0, c1 = floor(r - margin), floor(r + margin), floor(c - margin), floor(c + margin)
        if r0 < 0 or c0 < 0 or r1 >= rows or c1 >= cols:
            return False
        return not (flat[r0 * cols + c0] or flat[r0 * cols + c1]
                    or flat[r1 * cols + c0] or flat[r1 * cols + c1])

    return valid


def _run_ompl(blocked: np.ndarray, grid: GridSpec, start_xy, goal_xy, names, time_budget: float,
              iterations: int | None, seed: int | None, motion_resolution: float,
              verbose: bool) -> list[PlannerResult]:
    import ompl.base as ob
    import ompl.geometric as og
    import ompl.util as ou

    ou.setLogLevel(ou.LOG_INFO if verbose else ou.LOG_NONE)
    if seed is not None:
        ou.RNG.setSeed(ompl_seed(seed))  # before any sampler exists: they draw seeds from it
    margin = motion_resolution / 2 + 1e-6
    valid = _validity(blocked, grid, margin)
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    x0, x1, y0, y1 = grid.extent
    bounds.setLow(0, x0)
    bounds.setHigh(0, x1)
    bounds.setLow(1, y0)
    bounds.setHigh(1, y1)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: valid(s[0], s[1]))
    si.setStateValidityCheckingResolution(motion_resolution * grid.resolution
                                          / si.getMaximumExtent())
    si.setup()
    start, goal = si.allocState(), si.allocState()
    start[0], start[1] = float(start_xy[0]), float(start_xy[1])
    goal[0], goal[1] = float(goal_xy[0]), float(goal_xy[1])
    results = []
    for name in names:
        pdef = ob.ProblemDefinition(si)
        pdef.setStartAndGoalStates(start, goal)
        pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
        planner = getattr(og, name)(si)
        planner.setProblemDefinition(pdef)
        planner.setup()
        t0 = time.perf_counter()
        status = planner.solve(time_budget if iterations is None
                               else _iteration_limit(iterations))
        elapsed = time.perf_counter() - t0
        solved = bool(status)
        exact = solved and pdef.hasExactSolution()
        if solved:
            path = pdef.getSolutionPath()
            xy = np.array([[s[0], s[1]] for s in path.getStates()], np.float64)
            length = float(path.length())
            free = polyline_free(blocked, grid.world_to_continuous(xy))
        else:
            xy, length, free = np.zeros((0, 2)), math.inf, True
        logger.info("%s: %s, %.3f m in %.2f s", name, status, length, elapsed)
        results.append(PlannerResult(name, solved, exact, length, elapsed, free, xy))
    return results


def cross_check(occupied_inflated: np.ndarray, grid: GridSpec, start_xy, goal_xy, *,
                time_budget: float = 1.0, iterations: int | None = None,
                seed: int | None = None, planners: tuple[str, ...] = PLANNERS,
                motion_resolution: float = 0.25, verbose: bool = False) -> CrossCheckResult:
    """Plan from ``start_xy`` to ``goal_xy`` (world m) on ``occupied_inflated`` ((R, C) bool,
    the grid the robot's centre must avoid) with A* (+ shortcutting) and each OMPL planner
    (``time_budget`` s each, or ``iterations`` iterations each: then only
    :data:`REPRODUCIBLE` planners). ``seed`` seeds OMPL; seeded and iteration-bounded, the
    result repeats exactly. OMPL starts and ends at the centres of A*'s start and goal cells.
    Raises :class:`PlanningError` when the start or goal is off the map or blocked, or when A*
    finds no path (then there is nothing to cross-check).
    """
    if iterations is not None:
        timed = [p for p in planners if p not in REPRODUCIBLE]
        if timed:
            raise ValueError(f"{', '.join(timed)} cannot stop after a number of iterations "
                             f"(only {', '.join(REPRODUCIBLE)} can)")
    blocked = np.asarray(occupied_inflated, bool)
    if blocked.shape != tuple(grid.shape):
        raise ValueError(f"grid shape {grid.shape} differs from the map's {blocked.shape}")
    s_rc = tuple(int(v) for v in grid.world_to_cell(np.asarray(start_xy, float)))
    g_rc = tuple(int(v) for v in grid.world_to_cell(np.asarray(goal_xy, float)))
    t0 = time.perf_counter()
    path = astar(blocked, s_rc, g_rc)
    if path is None:
        (sx, sy), (gx, gy) = (np.asarray(xy, float)[:2].tolist() for xy in (start_xy, goal_xy))
        raise PlanningError(f"no path from ({sx:.3f}, {sy:.3f}) to ({gx:.3f}, {gy:.3f}) m on the "
                            "inflated map")
    smooth = shortcut(path.cells, blocked)
    astar_time = time.perf_counter() - t0
    res = grid.resolution
    astar_free = polyline_free(blocked, path.cells + 0.5) and polyline_free(blocked, smooth + 0.5)
    a_xy, s_xy = grid.cell_to_world(path.cells), grid.cell_to_world(smooth)
    results = _run_ompl(blocked, grid, a_xy[0], a_xy[-1], planners, time_budget, iterations,
                        seed, motion_resolution, verbose)
    tolerance = res * (1.0 + math.sqrt(2.0) * max(len(smooth) - 2, 0))
    return CrossCheckResult(length_m(path.cells, grid), length_m(smooth, grid), astar_time,
                            path.expanded, a_xy, s_xy, tuple(results), tolerance, astar_free)
