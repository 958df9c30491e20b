"""Why a failed episode failed: perception, planning/control or calibration (pure functions: no
simulator, no renderer).

When an agent that sees (the stereo agent) fails — a collision, leaving the world, the time
limit; not the step cap of a trimmed run — :func:`sim.episodes.runner.run_episode` reruns the
same seed with the oracle (the same navigator and follower on the true map) and
:func:`classify` decides, in this order:

1. ``planning/control`` when the oracle fails too: the planner fails without any perception
   error;
2. ``calibration`` when the stack believes a calibration whose rectification differs from the
   rig's (a sweep's ``baseline_error``, ``camera_yaw`` or ``principal_point`` it was not told
   about, or the scenario's ``agent.calibration``) and the oracle succeeds; a ``capture_skew``
   is a timing error, not a calibration one: its failures fall to the rules below;
3. ``perception`` when the agent's map was wrong where it mattered (:func:`map_evidence`);
4. ``planning/control`` otherwise: the map was right where it mattered.

Where it mattered (:func:`map_evidence`, on the true map's grid, one-cell match tolerance as
:func:`sim.episodes.metrics.occupancy_scores`):

- missed obstacles that were hit: true obstacle cells at the collision's contact point (within
  two cells) or inside the disc the robot swept along its driven path (its radius less one cell
  diagonal, so that grid rounding never counts an obstacle the disc only came near; the body's
  corners touch things the disc barely overlaps, hence the contact point) that the agent's map
  never held occupied at any step. Any step, since the navigator clears the cells under the
  robot on every pose update: at a collision its final map has forgotten what it ran into.
- false obstacles that blocked: the cells the agent's final map holds occupied with no true
  obstacle near cut the robot off: from where it ended the true map has a path to the goal for
  the robot's radius, the true map with those cells added has none.

Both are yes/no questions about the episode, not thresholds: noise that thickens an obstacle by a
cell or two is common in successful episodes and counts only when it closes the way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planning import costmap
from planning.grid import GridSpec
from sim.episodes.metrics import near, optimal_path

#: The failure classes, and the per-episode metric that is 1.0 for each.
FAILURE_METRICS = {"perception": "failure_perception", "planning/control": "failure_planning",
                   "calibration": "failure_calibration"}


def swept(grid: GridSpec, path_xy: np.ndarray, radius: float) -> np.ndarray:
    """(rows, cols) bool: cells whose centre lies within ``radius`` m of the centre of a cell the
    polyline ``path_xy`` crosses ((N, 2) world x, y, m; sampled every half cell), i.e. within
    ``radius`` of the polyline up to a cell. Empty for an empty path."""
    path = np.asarray(path_xy, np.float64).reshape(-1, 2)
    mask = np.zeros(grid.shape, bool)
    if len(path) == 0:
        return mask
    step = grid.resolution / 2
    seg = np.diff(path, axis=0)
    n = np.maximum(1, np.ceil(np.hypot(*seg.T) / step).astype(np.int64))
    first = np.repeat(np.arange(len(seg)), n)
    t = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    points = np.vstack([path[first] + t[:, None] * seg[first], path[-1:]])
    rc = grid.world_to_cell(points)
    inside = ((rc >= 0) & (rc < np.asarray(grid.shape))).all(axis=1)
    mask[rc[inside, 0], rc[inside, 1]] = True
    return costmap.inflate(mask, grid, radius)


@dataclass(frozen=True)
class MapEvidence:
    """What the agent's map got wrong where it mattered (see the module docstring).

    missed_hit: true obstacle cells at the contact point or inside the robot's swept disc its map
    never held;
    false_cells: cells its final map held occupied with no true obstacle near; blocked: those
    cut the robot off from the goal (a true path exists, none with them); missed_at, false_at:
    the mean world (x, y) of those cells, m (None when none).
    """

    missed_hit: int
    false_cells: int
    blocked: bool
    missed_at: tuple[float, float] | None
    false_at: tuple[float, float] | None

    @property
    def wrong(self) -> bool:
        """The map was wrong where it mattered."""
        return self.missed_hit > 0 or self.blocked

    def describe(self) -> str:
        def where(at: tuple[float, float] | None) -> str:
            return "" if at is None else f" around ({at[0]:.2f}, {at[1]:.2f}) m"

        cut = (f"{where(self.false_at)} cut it off from the goal" if self.blocked
               else " left a way to the goal open")
        return (f"{self.missed_hit} true obstacle cells it ran into or swept were never in "
                f"its map{where(self.missed_at)}; {self.false_cells} false obstacle cells in its "
                f"final map{cut}")


def map_evidence(final_occupied: np.ndarray, ever_occupied: np.ndarray,
                 truth_occupied: np.ndarray, grid: GridSpec, driven_xy: np.ndarray,
                 goal_xy: np.ndarray, robot_radius: float, *,
                 contact_xy: tuple[float, float] | None = None,
                 tolerance_cells: int = 1) -> MapEvidence:
    """The agent's map against the true map where it mattered (all maps (rows, cols) bool on
    ``grid``): final_occupied, its map at the end; ever_occupied, cells it held occupied at any
    step; driven_xy: (N, 2) robot positions, m, the last where it ended; goal_xy: m;
    robot_radius: m; contact_xy: where it collided, m (None: no collision)."""
    truth = np.asarray(truth_occupied, bool)
    driven = np.asarray(driven_xy, np.float64).reshape(-1, 2)
    disc = max(robot_radius - np.sqrt(2.0) * grid.resolution, 0.0)
    hit = swept(grid, driven, disc)
    if contact_xy is not None:
        hit |= swept(grid, np.asarray(contact_xy, np.float64), 2 * grid.resolution)
    missed = truth & ~near(ever_occupied, tolerance_cells) & hit
    false = np.asarray(final_occupied, bool) & ~near(truth, tolerance_cells)
    blocked = bool(false.any()) and (
        optimal_path(truth, grid, driven[-1], goal_xy, robot_radius) is not None
        and optimal_path(truth | false, grid, driven[-1], goal_xy, robot_radius) is None)

    def centre(cells: np.ndarray) -> tuple[float, float] | None:
        if not cells.any():
            return None
        x, y = grid.cell_to_world(np.argwhere(cells)).mean(axis=0)
        return float(x), float(y)

    return MapEvidence(int(missed.sum()), int(false.sum()), blocked, centre(missed),
                       centre(false))


def classify(*, oracle_success: bool, calibration_differs: bool, map_wrong: bool) -> str:
    """The failure class of a failed episode of an agent that sees (the rule of the module
    docstring); one of :data:`FAILURE_METRICS`."""
    if not oracle_success:
        return "planning/control"
    if calibration_differs:
        return "calibration"
    return "perception" if map_wrong else "planning/control"
