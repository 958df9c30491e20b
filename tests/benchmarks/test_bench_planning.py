"""Planning benchmarks: A* against pyastar2d (C++), the occupancy update, a replan.

``make bench`` prints each figure as a ratio to a reference measured in the same run.
"""

from __future__ import annotations

import numpy as np
import pyastar2d

from planning.astar import astar, warm_up
from planning.grid import GridSpec
from planning.navigator import Navigator
from planning.occupancy import LogOddsMap
from planning.settings import NavigatorConfig
from planning.testing import pinhole, random_grid, render_points, room
from planning.transforms import camera_mount, pose_matrix

OCCUPANCY_BUDGET_S = 0.010


def test_astar_1000x1000_random_25pct_against_pyastar2d(report, timings):
    occ = random_grid(1000, 1000, 0.25, seed=0)
    weights = np.where(occ, np.inf, 1.0).astype(np.float32)
    goal = (999, 999)
    warm_up()
    out = {}

    def ours():
        out["jps"] = astar(occ, (0, 0), goal)

    def plain():
        out["astar"] = astar(occ, (0, 0), goal, algorithm="astar")

    def reference():
        out["pyastar2d"] = pyastar2d.astar_path(weights, (0, 0), goal, allow_diagonal=True)

    s = timings({"ours": ours, "plain": plain, "pyastar2d": reference}, repeat=9, warmup=1)
    jps, a = out["jps"], out["astar"]
    assert jps is not None and abs(jps.cost - a.cost) < 1e-9
    report("astar 1000x1000 25% corner-to-corner (JPS, numba)", s.median("ours") * 1e3, "ms",
           s.median("pyastar2d") * 1e3, target=2.0, ratio=s.ratio("ours", "pyastar2d"))
    report("astar 1000x1000 25% corner-to-corner (plain A*, numba)", s.median("plain") * 1e3,
           "ms", s.median("pyastar2d") * 1e3, ratio=s.ratio("plain", "pyastar2d"))
    report("astar 1000x1000 25% nodes expanded (JPS jump points vs plain A*)", jps.expanded,
           "nodes", a.expanded)


def test_occupancy_update_640x480(report, timings):
    K = pinhole(640, 480, np.deg2rad(70))
    boxes = np.array([[1.5, 1.9, -0.3, 0.1, 0.0, 0.3], [2.5, 2.7, 0.6, 1.2, 0.0, 0.45],
                      [3.5, 4.0, -1.5, -0.8, 0.0, 0.2]])
    T = pose_matrix(np.zeros(3)) @ camera_mount(0.5, 0.35, (0.1, 0.0))
    pts = render_points(K, (640, 480), T, boxes)
    grid = GridSpec(0.05, (-10.0, -10.0), (400, 400))
    m = LogOddsMap(grid)
    m.update(pts, T)

    def numpy_binning():
        """Reference: numpy only transforms the cloud and counts points per cell (no rays,
        no fusion); elementwise, so that no BLAS threads compete with the timed kernel."""
        R, t = T[:3, :3], T[:3, 3]
        p = pts.astype(np.float64)
        x = p[:, 0] * R[0, 0] + p[:, 1] * R[0, 1] + p[:, 2] * R[0, 2] + t[0]
        y = p[:, 0] * R[1, 0] + p[:, 1] * R[1, 1] + p[:, 2] * R[1, 2] + t[1]
        ok = np.isfinite(x) & np.isfinite(y)
        rc = grid.world_to_cell(np.stack([x[ok], y[ok]], axis=-1))
        inside = grid.contains(rc)
        np.bincount(rc[inside, 0] * grid.shape[1] + rc[inside, 1], minlength=400 * 400)

    s = timings({"update": lambda: m.update(pts, T), "numpy": numpy_binning}, repeat=21)
    report("occupancy update 640x480 cloud vs 10 ms budget", s.median("update") * 1e3, "ms",
           OCCUPANCY_BUDGET_S * 1e3, target=1.0)
    report("occupancy update 640x480 cloud vs numpy transform + per-cell binning only",
           s.median("update") * 1e3, "ms", s.median("numpy") * 1e3,
           ratio=s.ratio("update", "numpy"))


def test_navigator_replan_20m_map(report, timings):
    occ = room(400, 400, 15, seed=4)
    grid = GridSpec(0.05, (0.0, 0.0), occ.shape)
    nav = Navigator(grid, NavigatorConfig())
    nav.map.log_odds[:] = np.where(occ, 2.0, -1.0)
    nav.invalidate()
    free = np.argwhere(~nav.blocked)
    start_xy, goal_xy = grid.cell_to_world(free[0]), grid.cell_to_world(free[-1])
    pose = np.array([*start_xy, 0.0])
    weights = np.where(nav.blocked, np.inf, 1.0).astype(np.float32)

    def replan():
        nav.invalidate()  # inflation and cost map recomputed, then a fresh search
        nav.forget_path()
        assert nav.plan(pose, goal_xy).ok

    s = timings({"replan": replan, "pyastar2d": lambda: pyastar2d.astar_path(
        weights, tuple(free[0]), tuple(free[-1]), allow_diagonal=True)}, repeat=9)
    report("navigator replan 400x400 (inflation + cost map + A* + smoothing)",
           s.median("replan") * 1e3, "ms", s.median("pyastar2d") * 1e3,
           ratio=s.ratio("replan", "pyastar2d"))
