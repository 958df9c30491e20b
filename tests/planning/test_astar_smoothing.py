"""Line-of-sight shortcutting and the exact segment test."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.astar import astar, path_length
from planning.grid import GridSpec
from planning.smoothing import length_m, polyline_free, segment_free, shortcut, to_waypoints


def sampled_free(blocked, a, b, n=2000):
    """Independent check: dense samples along the segment all lie in free cells."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    p = np.floor(a + t * (b - a)).astype(int)
    p = np.clip(p, 0, np.array(blocked.shape) - 1)
    return not blocked[p[:, 0], p[:, 1]].any()


def test_segment_touching_rule():
    blocked = np.zeros((3, 3), bool)
    blocked[0, 1] = True
    # centre of (1, 0) to centre of (0, 1) passes exactly through corner (1, 1): touches (0, 1)
    assert not segment_free(blocked, np.array([1.5, 0.5]), np.array([0.5, 1.5]))
    assert segment_free(blocked, np.array([1.5, 0.5]), np.array([1.5, 2.5]))
    assert segment_free(blocked, np.array([2.5, 0.5]), np.array([0.5, 0.5]))  # vertical
    assert not segment_free(blocked, np.array([0.5, 0.5]), np.array([0.5, 2.5]))
    assert not segment_free(blocked, np.array([0.5, 0.5]), np.array([0.5, 3.5]))  # off-grid


@settings(max_examples=120)
@given(st.integers(2, 40), st.integers(2, 40), st.floats(0.0, 0.4), st.integers(0, 2**32 - 1))
def test_shortcut_keeps_validity_and_never_lengthens(rows, cols, density, seed):
    rng = np.random.default_rng(seed)
    occ = rng.random((rows, cols)) < density
    free = np.argwhere(~occ)
    if len(free) < 2:
        return
    start, goal = (tuple(int(v) for v in free[i]) for i in rng.integers(len(free), size=2))
    path = astar(occ, start, goal)
    if path is None:
        return
    assert polyline_free(occ, path.cells + 0.5)  # the A* moves satisfy the touching rule
    short = shortcut(path.cells, occ)
    assert (short[0] == path.cells[0]).all() and (short[-1] == path.cells[-1]).all()
    assert path_length(short) <= path.length + 1e-9
    # a subsequence of the original cells
    idx = [int(np.flatnonzero((path.cells == c).all(axis=1))[0]) for c in short]
    assert idx == sorted(idx)
    for a, b in zip(short[:-1] + 0.5, short[1:] + 0.5, strict=True):
        assert segment_free(occ, a, b)
        assert sampled_free(occ, a, b)


def test_shortcut_straightens_open_space_and_converts_to_metres():
    occ = np.zeros((20, 20), bool)
    path = astar(occ, (0, 0), (19, 7))
    short = shortcut(path.cells, occ)
    assert short.tolist() == [[0, 0], [19, 7]]
    g = GridSpec(0.05, (1.0, -2.0), (20, 20))
    wp = to_waypoints(short, g)
    np.testing.assert_allclose(wp, [[1.025, -1.975], [1.375, -1.025]])
    assert length_m(short, g) == np.hypot(19, 7) * 0.05


def test_world_to_continuous_matches_the_cell_convention():
    g = GridSpec(0.1, (-1.0, 2.0), (10, 20))
    xy = np.array([[-0.95, 2.05], [0.3, 2.75]])
    rc = g.world_to_continuous(xy)
    np.testing.assert_allclose(rc, [[0.5, 0.5], [7.5, 13.0]])
    np.testing.assert_array_equal(np.floor(rc).astype(int), g.world_to_cell(xy))
