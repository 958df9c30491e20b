"""The failure classification rule on synthetic maps and paths (sim.episodes.diagnosis): where
the map mattered, what counts as wrong there, and the order of the classes."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.grid import GridSpec
from planning.testing import footprint
from sim.episodes.diagnosis import FAILURE_METRICS, classify, map_evidence, swept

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


def _evidence(final, ever, driven):
    return map_evidence(final, ever, TRUTH, GRID, np.asarray(driven, float), GOAL, RADIUS)


def test_an_obstacle_the_map_never_held_and_the_robot_drove_into_is_missed_and_hit():
    driven = [[0.5, 0.0], [3.1, 0.0]]  # into the box
    empty = np.zeros(GRID.shape, bool)
    missed = _evidence(empty, empty, driven)
    assert missed.wrong and missed.missed_hit > 0 and not missed.blocked
    assert missed.missed_at[0] == pytest.approx(3.0, abs=0.15)
    # the map held the box at some step (then the footprint clearing erased it): not missed
    assert not _evidence(empty, TRUTH, driven).wrong
    # held a cell too near (stereo's depth error): still found
    assert not _evidence(empty, np.roll(TRUTH, -1, axis=1), driven).wrong
    # a true obstacle the robot never came near does not matter, seen or not
    assert not _evidence(empty, empty, [[0.5, 0.0], [2.0, 1.5]]).wrong


@pytest.mark.parametrize(("gap", "hit"), [(0.01, False), (-0.12, True)])
def test_only_an_obstacle_inside_the_robots_disc_was_hit(gap, hit):
    """Driving past the box's side with the disc's edge ``gap`` m from it: grazing it by grid
    rounding is no hit, overlapping it by half the robot is."""
    y = 0.3 + RADIUS + gap
    empty = np.zeros(GRID.shape, bool)
    assert _evidence(empty, empty, [[0.5, y], [5.0, y]]).wrong is hit


def test_what_the_body_touched_at_the_contact_point_counts_as_hit():
    """The disc along the path stays clear of the box, a corner of the body touched its face:
    the face's cells there were never in the map (missed and hit), or they were (not)."""
    y = 0.3 + RADIUS + 0.01
    driven = np.array([[0.5, y], [3.2, y]])
    empty = np.zeros(GRID.shape, bool)
    kwargs = {"contact_xy": (3.2, 0.3)}
    missed = map_evidence(empty, empty, TRUTH, GRID, driven, GOAL, RADIUS, **kwargs)
    assert missed.wrong and 0 < missed.missed_hit <= 15  # the cells within 2 cells of it
    assert missed.missed_at[1] == pytest.approx(0.25, abs=0.06)
    assert not map_evidence(empty, TRUTH, TRUTH, GRID, driven, GOAL, RADIUS, **kwargs).wrong


def test_false_obstacles_matter_when_they_cut_the_robot_off():
    driven = [[0.5, 0.0], [1.0, 0.0]]
    phantom = footprint(GRID, np.array([[1.5, 1.6, -2.0, 2.0, 0.0, 0.5]]))  # across the room
    blocked = _evidence(TRUTH | phantom, TRUTH, driven)
    assert blocked.wrong and blocked.blocked and blocked.missed_hit == 0
    assert blocked.false_cells == int(phantom.sum())
    assert blocked.false_at[0] == pytest.approx(1.55, abs=0.05)
    assert "false obstacle cells in its final map around (1.5" in blocked.describe()
    assert "cut it off from the goal" in blocked.describe()
    # a false obstacle the robot can go around: wrong, but not where it mattered
    aside = footprint(GRID, np.array([[1.5, 1.6, -0.5, 0.5, 0.0, 0.5]]))
    open_way = _evidence(TRUTH | aside, TRUTH, driven)
    assert open_way.false_cells > 0 and not open_way.blocked and not open_way.wrong
    # the true obstacle drawn a cell too wide is not a false one
    assert _evidence(np.roll(TRUTH, 1, axis=1) | TRUTH, TRUTH, driven).false_cells == 0
    # a goal the true map cannot reach either: the false obstacles are not what stopped it
    walled = footprint(GRID, np.array([[4.0, 4.2, -2.0, 2.0, 0.0, 0.5]]))
    assert not map_evidence(TRUTH | walled | phantom, TRUTH | walled, TRUTH | walled, GRID,
                            np.asarray(driven, float), GOAL, RADIUS).blocked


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
