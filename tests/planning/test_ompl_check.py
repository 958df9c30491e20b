"""A* (+ shortcutting) cross-checked against OMPL's RRT*, PRM* and BIT* on mazes and rooms.

A disagreement saves both paths as a picture (under pytest's tmp_path) and fails.
"""

import numpy as np
import pytest

from planning.costmap import inflate
from planning.figures import plot_paths
from planning.grid import GridSpec
from planning.ompl_check import PLANNERS, REPRODUCIBLE, cross_check
from planning.testing import maze, room
from stereo.errors import PlanningError

CASES = {
    "maze": maze(4, 5, 4, 1, seed=3),
    "room": room(50, 70, 6, seed=1),
    "room-inflated": room(50, 70, 4, seed=2),
}


@pytest.mark.parametrize("name", CASES)
def test_astar_agrees_with_ompl(name, tmp_path):
    occ = CASES[name]
    grid = GridSpec(0.05, (-1.0, 0.5), occ.shape)
    blocked = inflate(occ, grid, 0.06) if name.endswith("inflated") else occ
    free = np.argwhere(~blocked)
    start, goal = grid.cell_to_world(free[0]), grid.cell_to_world(free[-1])
    r = cross_check(blocked, grid, start, goal, time_budget=0.3)
    if not r.agrees or not r.ompl_solved:
        png = plot_paths(tmp_path / f"{name}.png", grid, blocked,
                         {"A* smoothed": r.smoothed_xy,
                          **{p.name: p.path_xy for p in r.planners}})
        pytest.fail(f"{name}: A* smoothed {r.smoothed_length:.3f} m vs best OMPL "
                    f"{r.best_ompl_length:.3f} m (+{r.tolerance:.3f} m); picture {png}")
    assert [p.name for p in r.planners] == list(PLANNERS)
    assert all(p.collision_free for p in r.planners) and r.astar_collision_free
    assert r.smoothed_length <= r.astar_length + 1e-12
    # OMPL's best is never far shorter than the discrete optimum (any-angle bound: octile
    # length is at most 8.3 % above the Euclidean one)
    assert r.best_ompl_length >= r.astar_length / 1.0824 - 2 * grid.resolution
    assert [row[0] for row in r.rows()][:2] == ["A*", "A* smoothed"]


def test_a_detour_is_a_disagreement(monkeypatch):
    """An A* whose smoothed path takes a detour through a far corner (free, but 2.5 m too
    long) must not agree with OMPL: the comparison of lengths, not a hand-edited result."""
    import planning.ompl_check as oc

    occ = np.zeros((30, 40), bool)
    grid = GridSpec(0.1, (0.0, 0.0), occ.shape)
    start, goal = grid.cell_to_world(np.array([[2, 2], [2, 37]]))
    honest = cross_check(occ, grid, start, goal, iterations=500, seed=0, planners=("RRTstar",))
    assert honest.agrees and honest.smoothed_length == pytest.approx(3.5)
    monkeypatch.setattr(oc, "shortcut", lambda cells, blocked: np.array(
        [cells[0], [27, 20], cells[-1]]))
    detour = cross_check(occ, grid, start, goal, iterations=500, seed=0, planners=("RRTstar",))
    assert detour.astar_collision_free and detour.ompl_solved
    assert detour.smoothed_length > detour.best_ompl_length + detour.tolerance
    assert not detour.agrees


def test_seeded_iteration_bounded_planners_repeat_exactly():
    occ = CASES["room"]
    grid = GridSpec(0.05, (-1.0, 0.5), occ.shape)
    free = grid.cell_to_world(np.argwhere(~occ))

    def lengths(seed):
        r = cross_check(occ, grid, free[0], free[-1], iterations=400, seed=seed,
                        planners=REPRODUCIBLE)
        assert r.ompl_solved
        return [(p.name, p.length, p.path_xy.tobytes()) for p in r.planners]

    first = lengths(3)
    assert [name for name, *_ in first] == ["RRTstar", "BITstar"]
    assert lengths(3) == first  # exactly, paths included
    assert lengths(4) != first  # the seed reaches the samplers


def test_prm_star_cannot_stop_after_iterations():
    occ = np.zeros((10, 10), bool)
    with pytest.raises(ValueError, match="PRMstar cannot stop after a number of iterations"):
        cross_check(occ, GridSpec(0.1, (0, 0), occ.shape), (0.05, 0.05), (0.95, 0.95),
                    iterations=10, planners=PLANNERS)


def test_no_ompl_solution_is_no_agreement():
    """With nothing solved there is nothing to agree with (it used to read as agreement)."""
    occ = room(30, 40, 2, seed=0)
    grid = GridSpec(0.1, (0.0, 0.0), occ.shape)
    free = grid.cell_to_world(np.argwhere(~occ))
    r = cross_check(occ, grid, free[0], free[-1], time_budget=0.2, planners=())
    assert r.astar_collision_free and not r.ompl_solved
    assert not r.agrees


def test_unreachable_goal_is_a_planning_error():
    occ = np.zeros((10, 10), bool)
    occ[:, 5] = True
    with pytest.raises(PlanningError, match="no path"):
        cross_check(occ, GridSpec(0.1, (0, 0), occ.shape), (0.05, 0.05), (0.95, 0.95))
