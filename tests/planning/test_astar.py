"""A* / JPS against an independent Dijkstra (scipy.sparse.csgraph) on the same graph."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse.csgraph import dijkstra

from planning.astar import SQRT2, astar, octile
from planning.testing import random_grid
from stereo.errors import PlanningError


def dijkstra_cost(passable: np.ndarray, cost: np.ndarray | None, start, goal) -> float:
    """Cost of the shortest 8-connected no-corner-cutting path, by scipy's Dijkstra."""
    rows, cols = passable.shape
    idx = np.arange(rows * cols).reshape(rows, cols)
    src, dst, w = [], [], []
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            if dr == dc == 0:
                continue
            r0, r1 = max(0, -dr), rows - max(0, dr)
            c0, c1 = max(0, -dc), cols - max(0, dc)
            ok = passable[r0:r1, c0:c1] & passable[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
            if dr and dc:  # both orthogonal neighbours must be passable
                ok &= passable[r0 + dr:r1 + dr, c0:c1] & passable[r0:r1, c0 + dc:c1 + dc]
            step = SQRT2 if dr and dc else 1.0
            enter = 0.0 if cost is None else cost[r0 + dr:r1 + dr, c0 + dc:c1 + dc][ok]
            src.append(idx[r0:r1, c0:c1][ok])
            dst.append(idx[r0 + dr:r1 + dr, c0 + dc:c1 + dc][ok])
            w.append(step + enter + np.zeros(int(ok.sum())))
    graph = sp.csr_matrix((np.concatenate(w), (np.concatenate(src), np.concatenate(dst))),
                          shape=(rows * cols, rows * cols))
    d = dijkstra(graph, indices=start[0] * cols + start[1])
    return float(d[goal[0] * cols + goal[1]])


def check_path(path, passable, cost, start, goal):
    cells = path.cells
    assert cells.dtype.kind == "i" and cells.shape[1] == 2
    assert tuple(cells[0]) == tuple(start) and tuple(cells[-1]) == tuple(goal)
    assert (cells >= 0).all() and (cells < passable.shape).all()
    assert passable[cells[:, 0], cells[:, 1]].all()
    d = np.diff(cells, axis=0)
    assert (np.abs(d).max(axis=1) == 1).all()  # connected, no repeated cell
    diag = (d[:, 0] != 0) & (d[:, 1] != 0)
    prev = cells[:-1]
    assert passable[prev[diag, 0] + d[diag, 0], prev[diag, 1]].all()  # no cut corners
    assert passable[prev[diag, 0], prev[diag, 1] + d[diag, 1]].all()
    recomputed = np.where(diag, SQRT2, 1.0).sum()
    if cost is not None:
        recomputed += cost[cells[1:, 0], cells[1:, 1]].sum()
    assert path.cost == pytest.approx(recomputed, rel=1e-12, abs=1e-9)


grids = st.tuples(st.integers(1, 24), st.integers(1, 24), st.floats(0.0, 0.5),
                  st.integers(0, 2**32 - 1))


@settings(max_examples=150)
@given(grids, st.sampled_from(["jps", "astar", "cost"]))
def test_cost_equals_dijkstra(grid, mode):
    rows, cols, density, seed = grid
    rng = np.random.default_rng(seed)
    occ = rng.random((rows, cols)) < density
    start = (int(rng.integers(rows)), int(rng.integers(cols)))
    goal = (int(rng.integers(rows)), int(rng.integers(cols)))
    occ[start] = occ[goal] = False
    cost = rng.random((rows, cols)) * 3.0 if mode == "cost" else None
    path = astar(occ, start, goal, cost=cost, algorithm="astar" if mode == "cost" else mode)
    expected = dijkstra_cost(~occ, cost, start, goal)
    if not np.isfinite(expected):
        assert path is None
        return
    assert path is not None
    assert path.cost == pytest.approx(expected, rel=1e-12, abs=1e-9)
    check_path(path, ~occ, cost, start, goal)


@settings(max_examples=40)
@given(st.integers(0, 2**32 - 1))
def test_mazes_and_rooms_match_dijkstra(seed):
    """Larger grids with long walls (more forced neighbours than random noise)."""
    rng = np.random.default_rng(seed)
    occ = np.zeros((40, 50), bool)
    for _ in range(8):
        if rng.random() < 0.5:
            r = rng.integers(40)
            occ[r, rng.integers(50) // 2: rng.integers(25, 51)] = True
        else:
            c = rng.integers(50)
            occ[rng.integers(40) // 2: rng.integers(20, 41), c] = True
    free = np.argwhere(~occ)
    start, goal = (tuple(int(v) for v in free[i]) for i in rng.integers(len(free), size=2))
    expected = dijkstra_cost(~occ, None, start, goal)
    for algorithm in ("jps", "astar"):
        path = astar(occ, start, goal, algorithm=algorithm)
        if not np.isfinite(expected):
            assert path is None
        else:
            assert path.cost == pytest.approx(expected, rel=1e-12)
            check_path(path, ~occ, None, start, goal)


@pytest.mark.parametrize("mode", ["jps", "cost"])
def test_open_lists_beyond_the_initial_heap_match_dijkstra(mode):
    """Searches whose heap grows past its initial 256 slots (the search hands back to grow it)."""
    rng = np.random.default_rng(1)
    if mode == "jps":
        occ, cost = random_grid(300, 300, 0.25, seed=1), None
    else:
        occ, cost = np.zeros((80, 80), bool), rng.random((80, 80)) * 10.0
    goal = (occ.shape[0] - 1, occ.shape[1] - 1)
    path = astar(occ, (0, 0), goal, cost=cost)
    assert path.cost == pytest.approx(dijkstra_cost(~occ, cost, (0, 0), goal), rel=1e-12)
    check_path(path, ~occ, cost, (0, 0), goal)


def test_empty_grid_cost_is_octile_and_deterministic():
    occ = np.zeros((30, 40), bool)
    a = astar(occ, (2, 3), (25, 37))
    assert a.cost == pytest.approx(octile((2, 3), (25, 37)))
    b = astar(occ.copy(), (2, 3), (25, 37))
    np.testing.assert_array_equal(a.cells, b.cells)
    assert a.expanded == b.expanded
    assert astar(occ, (4, 4), (4, 4)).cells.tolist() == [[4, 4]]


def test_wall_blocks_and_diagonal_gap_is_not_squeezed_through():
    occ = np.zeros((5, 5), bool)
    occ[:, 2] = True
    assert astar(occ, (0, 0), (0, 4)) is None
    occ = np.zeros((2, 2), bool)
    occ[0, 1] = occ[1, 0] = True  # only a corner-cutting diagonal would connect them
    assert astar(occ, (0, 0), (1, 1)) is None


def test_unknown_cells_are_passable_only_when_allowed():
    occ = np.zeros((3, 5), bool)
    unknown = np.zeros_like(occ)
    unknown[:, 2] = True
    assert astar(occ, (1, 0), (1, 4), unknown=unknown).cost == 4.0
    assert astar(occ, (1, 0), (1, 4), unknown=unknown, allow_unknown=False) is None
    with pytest.raises(PlanningError, match=r"goal cell \(row 1, col 2\) is in an unknown"):
        astar(occ, (1, 0), (1, 2), unknown=unknown, allow_unknown=False)


def test_bad_endpoints_are_named_and_can_snap():
    occ = np.zeros((4, 6), bool)
    occ[1, 1] = True
    with pytest.raises(PlanningError, match=r"start cell \(row 1, col 1\) is in an obstacle"):
        astar(occ, (1, 1), (3, 5))
    with pytest.raises(PlanningError, match=r"goal cell \(row 9, col 0\) is outside the 4x6"):
        astar(occ, (0, 0), (9, 0))
    path = astar(occ, (1, 1), (9, 0), snap=True)
    assert tuple(path.cells[0]) == (0, 1) and tuple(path.cells[-1]) == (3, 0)
    with pytest.raises(PlanningError, match="no free cell"):
        astar(np.ones((2, 2), bool), (0, 0), (1, 1), snap=True)


def test_cost_map_detours_around_expensive_cells():
    occ = np.zeros((3, 5), bool)
    cost = np.zeros((3, 5))
    cost[1, 1:4] = 10.0
    path = astar(occ, (1, 0), (1, 4), cost=cost)
    assert not (path.cells[:, 0] == 1)[1:-1].any()
    assert path.cost == pytest.approx(2 * SQRT2 + 2)
    cost[0, :] = cost[2, :] = np.inf
    assert astar(occ, (1, 0), (1, 4), cost=cost).cost == pytest.approx(4 + 30)
    with pytest.raises(ValueError, match="uniform"):
        astar(occ, (1, 0), (1, 4), cost=cost, algorithm="jps")


def test_reused_workspace_gives_the_results_of_a_fresh_one(monkeypatch):
    """Searches share a per-thread workspace stamped per search: a big search, a small one and
    a stamp that wraps around must leave no trace in the next result."""
    from planning import astar as astar_module

    big = random_grid(120, 90, 0.25, seed=3)
    small = random_grid(15, 20, 0.2, seed=4)
    for occ in (big, small):
        occ[0, 0] = occ[-1, -1] = False
    first = [astar(occ, (0, 0), (occ.shape[0] - 1, occ.shape[1] - 1)) for occ in (big, small)]
    monkeypatch.setattr(astar_module._WORKSPACE, "stamp", 2**31 - 4)
    again = [astar(occ, (0, 0), (occ.shape[0] - 1, occ.shape[1] - 1)) for occ in (small, big)]
    for a, b in zip(first, again[::-1], strict=True):
        assert a.cost == b.cost and a.expanded == b.expanded
        np.testing.assert_array_equal(a.cells, b.cells)


def test_kernels_run_as_plain_python_with_the_same_results():
    """NUMBA_DISABLE_JIT=1 (how the kernels are debugged) runs the same code as Python, the heap
    keys' bit cast included: same costs, cells and expansion counts."""
    code = ("import json; from planning.astar import astar; "
            "from planning.testing import random_grid; "
            "occ = random_grid(30, 40, 0.25, seed=5); occ[0, 0] = occ[-1, -1] = False; "
            "paths = [astar(occ, (0, 0), (29, 39), algorithm=a) for a in ('jps', 'astar')]; "
            "print(json.dumps([[p.cost, p.expanded, p.cells.tolist()] for p in paths]))")
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True, cwd=Path(__file__).resolve().parents[2]).stdout
    occ = random_grid(30, 40, 0.25, seed=5)
    occ[0, 0] = occ[-1, -1] = False
    for (cost, expanded, cells), algorithm in zip(json.loads(out), ("jps", "astar"), strict=True):
        path = astar(occ, (0, 0), (29, 39), algorithm=algorithm)
        assert (cost, expanded, cells) == (path.cost, path.expanded, path.cells.tolist())
