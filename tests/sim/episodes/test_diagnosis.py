"""The failure classification rule on synthetic maps and paths (sim.episodes.diagnosis): where
the map mattered, what counts as wrong there, and the order of the classes."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.grid import GridSpec
from planning.testing import footprint
from sim.episodes.diagnosis import (
    FAILURE_METRICS,
    classify,
    map_evidence,
    route_ahead,
    swept,
)
from sim.episodes.metrics import path_length

GRID = GridSpec.covering((0.0, 6.0), (-2.0, 2.0), 0.05)
RADIUS = 0.2
#: A box across the straight line from (0.5, 0) to the goal (5.5, 0), footprint 3.0..3.4 m.
BOX = np.array([[3.0, 3.4, -0.3, 0.3, 0.0, 0.5]])
TRUTH = footprint(GRID, BOX)
GOAL = np.array([5.5, 0.0])


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    t = np.clip(((p - a) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    return np.hypot(*(a + t[:, None] * ab - p).T)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(0.2, 5.8), st.floats(-1.8, 1.8)), min_size=1, max_size=5),
       st.floats(0.06, 0.5))
def test_swept_is_every_cell_within_the_radius_of_the_polyline(points, radius):
    path = np.array(points)
    centres = GRID.cell_to_world(np.stack(np.indices(GRID.shape), -1).reshape(-1, 2))
    if len(path) == 1:
        d = np.hypot(*(centres - path[0]).T)
    else:
        d = np.min([_segment_distance(centres, a, b) for a, b in itertools.pairwise(path)],
                   axis=0)
    mask = swept(GRID, path, radius).reshape(-1)
    # the sampling every half cell and the cell-centre inflation agree with the exact distance
    # up to the half cell the samples stand for
    assert mask[d <= radius - GRID.resolution].all()
    assert not mask[d > radius + GRID.resolution].any()


def test_route_ahead_is_the_start_of_the_true_maps_shortest_path():
    start = np.array([0.5, 0.0])
    full = route_ahead(TRUTH, GRID, start, GOAL, RADIUS, 100.0)
    assert np.allclose(full[0], start) and np.allclose(full[-1], GOAL)
    assert path_length(full) > 5.0  # around the box, not through it
    short = route_ahead(TRUTH, GRID, start, GOAL, RADIUS, 1.5)
    assert path_length(short) == pytest.approx(1.5)
    assert np.allclose(short[:-1], full[:len(short) - 1])
    walled = TRUTH | footprint(GRID, np.array([[4.0, 4.2, -2.0, 2.0, 0.0, 0.5]]))
    assert len(route_ahead(walled, GRID, start, GOAL, RADIUS, 2.0)) == 0


def _evidence(final, ever, driven, ahead):
    return map_evidence(final, ever, TRUTH, GRID, np.asarray(driven, float),
                        np.asarray(ahead, float), RADIUS)


def test_an_obstacle_the_map_never_held_and_the_robot_drove_into_is_missed_and_hit():
    driven = [[0.5, 0.0], [3.1, 0.0]]  # into the box
    empty = np.zeros(GRID.shape, bool)
    missed = _evidence(empty, empty, driven, [])
    assert missed.wrong and missed.missed_hit > 0 and missed.false_blocking == 0
    assert missed.missed_at[0] == pytest.approx(3.0, abs=0.15)
    # the map held the box at some step (then the footprint clearing erased it): not missed
    held = _evidence(empty, TRUTH, driven, [])
    assert not held.wrong
    # held a cell too near (stereo's depth error): still found
    near = np.roll(TRUTH, -1, axis=1)
    assert not _evidence(empty, near, driven, []).wrong
    # a true obstacle the robot never came near does not matter, seen or not
    assert not _evidence(empty, empty, [[0.5, 0.0], [2.0, 1.5]], []).wrong


def test_a_false_obstacle_matters_on_the_route_ahead_only():
    ahead = route_ahead(TRUTH, GRID, np.array([1.0, 0.0]), GOAL, RADIUS, 4.5)
    driven = [[0.5, 0.0], [1.0, 0.0]]
    phantom = footprint(GRID, np.array([[1.5, 1.6, -1.0, 1.0, 0.0, 0.5]]))  # across the room
    blocked = _evidence(TRUTH | phantom, TRUTH, driven, ahead)
    assert blocked.wrong and blocked.false_blocking > 0 and blocked.missed_hit == 0
    assert blocked.false_at[0] == pytest.approx(1.55, abs=0.05)
    aside = footprint(GRID, np.array([[1.5, 1.6, 1.5, 1.9, 0.0, 0.5]]))  # far off the route
    assert not _evidence(TRUTH | aside, TRUTH, driven, ahead).wrong
    # the true obstacle itself, or its rim a cell too wide, is not a false one
    rim = np.roll(TRUTH, 1, axis=1) | TRUTH
    assert not _evidence(rim, TRUTH, driven, ahead).wrong
    assert "false obstacle cells lay on the route ahead around (1.5" in blocked.describe()


@pytest.mark.parametrize(("oracle", "calibration", "wrong", "expected"), [
    (False, False, True, "planning/control"),   # the oracle fails too: whatever the map
    (False, True, True, "planning/control"),
    (True, True, False, "calibration"),         # the stack believed another rig
    (True, True, True, "calibration"),
    (True, False, True, "perception"),
    (True, False, False, "planning/control"),   # the map was right where it mattered
])
def test_classify(oracle, calibration, wrong, expected):
    assert classify(oracle_success=oracle, calibration_differs=calibration,
                    map_wrong=wrong) == expected
    assert expected in FAILURE_METRICS
