"""Moving obstacles: tracks and their predicted sweep against discs moved along known
velocities, what must not become a mover (still or jittering blobs, walls, far blobs, boxes
only seen from new sides), and a box pushed across the cameras' view through the navigator."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.grid import GridSpec
from planning.movers import MoverTracker, arc_positions, evasive_command, time_to_contact
from planning.navigator import Navigator
from planning.settings import MoversConfig, NavigatorConfig
from planning.testing import pinhole, render_points
from planning.transforms import arc_step, camera_mount, pose_matrix

GRID = GridSpec(0.05, (-1.0, -3.0), (120, 160))  # x -1..7, y -3..3
DT = 0.1
CAMERA = np.array([2.5, 0.0])  # only its range matters here


def disc(centre, radius=0.2, grid=GRID):
    rc = np.stack(np.mgrid[0:grid.shape[0], 0:grid.shape[1]], axis=-1)
    return np.hypot(*(grid.cell_to_world(rc) - centre).transpose(2, 0, 1)) <= radius


def drive(tracker, shapes, fresh=True):
    """Feed one frame per shape (bool grids), DT apart; fresh: the cells new since the last
    frame read free before it (as when the floor there was seen)."""
    previous = np.zeros(GRID.shape, bool)
    for k, hits in enumerate(shapes):
        tracker.update(hits, hits & ~previous if fresh else np.zeros_like(hits), k * DT, CAMERA)
        previous = hits
    return (len(shapes) - 1) * DT


@settings(deadline=None, max_examples=30)
@given(st.floats(0.3, 1.5), st.floats(-math.pi, math.pi))
def test_a_disc_moving_at_constant_velocity_is_tracked_and_its_way_ahead_predicted(speed,
                                                                                   heading):
    v = speed * np.array([math.cos(heading), math.sin(heading)])
    start = np.array([2.5, 0.0]) - v * 0.7  # passes the camera, stays on the map
    tracker = MoverTracker(GRID)
    t = drive(tracker, [disc(start + v * k * DT) for k in range(15)])
    (xy, velocity, radius, _), = tracker.moving()
    assert np.hypot(*(velocity - v)) <= 0.05 * speed + 0.02
    now = start + v * t
    assert np.hypot(*(xy - now)) <= 0.03 and 0.2 <= radius <= 0.3
    predicted = tracker.predicted(t)
    horizon = tracker.config.horizon
    for s in (0.0, 0.5, 1.0):  # where it is now, halfway, at the horizon
        assert predicted[tuple(GRID.world_to_cell(now + v * s * horizon))]
    behind = now - v / speed * (radius + tracker.config.margin + 0.1)
    assert not predicted[tuple(GRID.world_to_cell(behind))]


def test_a_still_blob_whose_cells_jitter_is_no_mover():
    rng = np.random.default_rng(0)
    tracker = MoverTracker(GRID)
    drive(tracker, [disc(np.array([1.5, 0.3]) + rng.normal(0, 0.025, 2)) for _ in range(20)])
    assert tracker.tracks and not tracker.moving()
    assert not tracker.predicted(1.9).any()


def test_a_box_seen_from_new_sides_hits_no_free_cells_and_is_no_mover():
    tracker = MoverTracker(GRID)
    drive(tracker, [disc(np.array([1.0 + 0.03 * k, 0.0])) for k in range(15)], fresh=False)
    assert not tracker.moving()


def front_arc(centre, radius=0.2, camera=(-1.0, 0.0)):
    """The cells of a disc's near side, two cells deep, as the cameras at ``camera`` map it."""
    away = (centre - np.asarray(camera)) / np.hypot(*(centre - np.asarray(camera)))
    return disc(centre, radius) & ~disc(centre + away * 0.1, radius)


#: What gen-moving-v7 asks of a mover (every field else its default).
STRICT = MoversConfig(min_cells=8, min_fresh_share=0.1)


@pytest.mark.parametrize("speed", [0.2, 0.4])
def test_a_person_seen_as_its_front_arc_is_a_mover_under_the_strict_thresholds(speed):
    v = np.array([0.0, -speed])
    tracker = MoverTracker(GRID, STRICT)
    drive(tracker, [front_arc(np.array([2.0, 0.6]) + v * k * DT) for k in range(15)])
    (_, velocity, _, _), = tracker.moving()
    assert np.hypot(*(velocity - v)) <= 0.05


def test_a_run_of_single_cell_hits_is_a_mover_only_without_min_cells():
    """Depth noise hits one free cell a frame, each within the gate of the last: a track that
    moves, made of views no person gives (gen-moving-v6: 35 of the 95 moving tracks that lay
    off every person and cart in the nav suite)."""
    frames = [np.zeros(GRID.shape, bool) for _ in range(15)]
    for k, frame in enumerate(frames):
        frame[tuple(GRID.world_to_cell(np.array([1.5, 0.8 - 0.03 * k])))] = True
    for config, moving in ((MoversConfig(), True), (STRICT, False)):
        tracker = MoverTracker(GRID, config)
        drive(tracker, frames)
        assert bool(tracker.moving()) == moving


def test_a_box_that_seems_to_slide_with_few_fresh_cells_is_no_mover_with_a_fresh_share():
    """A box's face seen from a changing angle shifts its blob at 0.3 m/s while the cells it
    hits were unknown or occupied before, bar one in twenty that read free through depth noise:
    enough fresh cells in number, too few in share."""
    rng = np.random.default_rng(1)
    frames = [disc(np.array([1.5, 0.8 - 0.03 * k])) for k in range(15)]
    fresh = [f & (rng.random(f.shape) < 0.05) for f in frames]
    for config, moving in ((MoversConfig(), True), (STRICT, False)):
        tracker = MoverTracker(GRID, config)
        for k, (hits, new) in enumerate(zip(frames, fresh, strict=True)):
            tracker.update(hits, new, k * DT, CAMERA)
        assert bool(tracker.moving()) == moving


def test_walls_and_blobs_beyond_range_are_not_tracked():
    wall = np.zeros(GRID.shape, bool)
    tracker = MoverTracker(GRID)
    shapes = []
    for k in range(15):
        wall = np.zeros(GRID.shape, bool)
        rc = GRID.world_to_cell(np.array([[1.5 + 0.05 * k, -0.8], [1.5 + 0.05 * k, 0.8]]))
        wall[rc[0, 0]:rc[1, 0] + 1, rc[0, 1]] = True
        shapes.append(wall | disc(np.array([5.5 + 0.05 * k, 2.5])))  # 1.6 m long; 3.9 m away
    drive(tracker, shapes)
    assert not tracker.tracks


def test_a_mover_leaving_the_view_half_seen_keeps_its_velocity():
    v = np.array([0.0, -0.4])
    tracker = MoverTracker(GRID)
    shapes = [disc(np.array([1.5, 0.6]) + v * k * DT) for k in range(15)]
    x = GRID.cell_to_world(np.stack(np.mgrid[0:GRID.shape[0], 0:GRID.shape[1]], -1))[..., 0]
    for k in range(10, 15):  # the last half second, its near half only: the view's edge
        shapes[k] = shapes[k] & (x < 1.5)
    drive(tracker, shapes)
    (_, velocity, _, _), = tracker.moving()
    assert np.hypot(*(velocity - v)) <= 0.04


def test_a_mover_first_seen_larger_than_it_is_gets_a_fit_once_that_view_is_a_window_old():
    """A person first seen merged with what stood beside it (one blob twice its size), then
    alone: the large view must not leave every later one partial (gen-moving-v4:11, seed 0,
    walked into the robot tracked for 6 s and never fitted)."""
    v = np.array([0.0, -0.35])
    tracker = MoverTracker(GRID)
    shapes = [disc(np.array([1.5, 0.6]) + v * k * DT) for k in range(25)]
    shapes[0] = disc(np.array([1.5, 0.6]), radius=0.4)
    t = drive(tracker, shapes)
    (xy, velocity, _, _), = tracker.moving()
    assert np.hypot(*(velocity - v)) <= 0.04
    assert np.hypot(*(xy - (np.array([1.5, 0.6]) + v * t))) <= 0.03


def test_a_box_pushed_across_the_view_blocks_the_navigator_where_it_goes():
    """A 0.3 m box slides across the view at 0.4 m/s, 2 m ahead of a still robot: the cells
    it will cover within the horizon are blocked before it gets there; a box that stands still
    blocks only its own cells' surroundings."""
    K = pinhole(200, 150, np.deg2rad(80))
    mount = camera_mount(0.3, 0.3, (0.08, 0.0))
    pose = np.zeros(3)
    T = pose_matrix(pose) @ mount

    def box(y):
        return np.array([[1.85, 2.15, y - 0.15, y + 0.15, 0.0, 0.5]])

    for speed in (0.4, 0.0):
        nav = Navigator(GRID, NavigatorConfig(movers=MoversConfig(enabled=True)))
        for k in range(15):
            y = 0.8 - speed * k * DT
            nav.update(render_points(K, (200, 150), T, box(y)), T_world_cam=T, pose=pose,
                       t=k * DT)
        ahead = GRID.world_to_cell(np.array([2.0, y - 0.45]))  # its centre in 1.1 s at 0.4 m/s
        assert nav.blocked[tuple(ahead)] == (speed > 0)
        assert nav.predicted.any() == (speed > 0)


def test_a_mover_out_of_view_is_predicted_where_it_went_within_a_disc_grown_by_spread():
    v = np.array([0.5, 0.0])
    frames = [disc(np.array([0.5, 0.0]) + v * k * DT) for k in range(15)]
    later = 4.0  # s after it was last seen
    for spread in (0.0, 0.1):
        tracker = MoverTracker(GRID, MoversConfig(spread=spread, memory=10.0))
        t = drive(tracker, frames)
        (xy, velocity, radius, seen), = tracker.moving()
        now = xy + velocity * (t + later - seen)
        assert np.hypot(*(now - (np.array([0.5, 0.0]) + v * (t + later)))) <= 0.1
        grown = radius + tracker.config.margin + spread * later
        predicted = tracker.predicted(t + later)
        beside = np.array([0.0, 1.0])  # across its way, where the sweep is only as wide as it
        assert predicted[tuple(GRID.world_to_cell(now + (grown - 0.06) * beside))]
        assert not predicted[tuple(GRID.world_to_cell(now + (grown + 0.06) * beside))]


def _first_contact(a, v, r, xy, reach, horizon, step=1e-4):
    """Time of first contact by plain sampling (inf within the horizon: none)."""
    times = np.arange(0.0, horizon + step, step)
    gap = np.hypot(*(a + times[:, None] * v - xy).T) - (r + reach)
    hit = np.flatnonzero(gap <= 0)
    return times[hit[0]] if len(hit) else math.inf


@settings(deadline=None, max_examples=60)
@given(st.floats(0.3, 3.0), st.floats(-math.pi, math.pi), st.floats(0.1, 1.0),
       st.floats(-math.pi, math.pi))
def test_time_to_contact_is_when_a_disc_moving_on_first_touches_the_still_robot(
        distance, bearing, speed, heading):
    a = distance * np.array([math.cos(bearing), math.sin(bearing)])
    v = speed * np.array([math.cos(heading), math.sin(heading)])
    xy, reach, r, horizon = np.zeros(2), 0.25, 0.2, 3.0
    expected = _first_contact(a, v, r, xy, reach, horizon)
    got = time_to_contact([(a, v, r)], xy, reach, horizon)
    if math.isinf(expected):
        assert math.isinf(got) or got > horizon - 1e-3
    else:
        assert abs(got - expected) <= 2e-4


def test_no_discs_or_a_disc_walking_away_never_make_contact():
    assert math.isinf(time_to_contact([], np.zeros(2), 0.3, 2.0))
    away = (np.array([1.0, 0.0]), np.array([0.4, 0.0]), 0.2)
    assert math.isinf(time_to_contact([away], np.zeros(2), 0.3, 2.0))
    here = (np.array([0.3, 0.0]), np.array([0.4, 0.0]), 0.2)
    assert time_to_contact([here], np.zeros(2), 0.3, 2.0) == 0.0


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_an_evasive_command_steps_out_of_a_crossing_movers_way(side):
    """A person 1.2 m to one side walks straight at a still robot facing +x: the robot gets out
    of its way (it does not flee along the person's path, nor stand still) and keeps clear of it
    over the horizon; with every move blocked it stands still."""
    person = (np.array([0.0, side * 1.2]), np.array([0.0, -side * 0.4]), 0.3)
    pose, goal, reach, horizon = np.zeros(3), np.array([4.0, 0.0]), 0.3, 1.5
    kwargs = {"reach": reach, "horizon": horizon, "max_v": 0.5, "max_omega": 1.5}
    v, omega = evasive_command([person], pose, goal, blocked=lambda ev: False, **kwargs)
    assert v > 0
    times = np.linspace(0.0, horizon, 50)
    xy = arc_positions(pose, v, omega, times)
    gap = np.hypot(*(xy - (person[0] + times[:, None] * person[1])).T) - person[2] - reach
    assert gap.min() > 0
    later = (person[0] + horizon * person[1], person[1], person[2])
    assert time_to_contact([later], xy[-1], reach, horizon) > horizon
    assert evasive_command([person], pose, goal, blocked=lambda ev: True, **kwargs) == (0, 0)


@pytest.mark.parametrize("max_turn, escapes", [(0.0, False), (math.pi / 2, True)])
def test_a_robot_facing_a_wall_turns_away_from_a_person_walking_up_behind_it(max_turn, escapes):
    """A robot 0.3 m from a wall, facing it, with nothing seen behind it to back into, and a
    person walking straight at its back: no command held as it is gets out of the way, so with
    ``max_turn`` 0 it stands and is walked into; turning first and then driving along the wall
    keeps it clear (closed loop: a command every DT, the robot moved along the exact arc and the
    person along its line, every gap measured against both)."""
    reach, horizon, max_v, max_omega, wall_x = 0.3, 1.5, 0.5, 1.5, 0.3
    person, speed, radius = np.array([-2.0, 0.0]), np.array([0.4, 0.0]), 0.3
    pose = np.zeros(3)

    def blocked(ev):
        times = np.linspace(0.0, horizon, 31)
        xy = ev.positions(pose, max_omega, times)
        return ev.v < 0 or bool((xy[:, 0] + reach > wall_x).any())

    gaps = []
    for _ in range(int(5.0 / DT)):
        v, omega = evasive_command([(person, speed, radius)], pose, np.array([0.0, 3.0]),
                                   reach=reach, horizon=horizon, max_v=max_v,
                                   max_omega=max_omega, blocked=blocked, max_turn=max_turn)
        pose = arc_step(pose, v * DT, omega * DT)
        person = person + speed * DT
        gaps.append(float(np.hypot(*(pose[:2] - person))) - radius - reach)
        assert pose[0] + reach <= wall_x + 1e-9
    assert (min(gaps) > 0) == escapes


@settings(deadline=None, max_examples=40)
@given(st.floats(-2.0, 2.0), st.floats(0.0, 3.0), st.floats(-1.5, 1.5))
def test_arc_positions_follow_the_arc_that_the_exact_step_takes(v, t, omega):
    pose = np.array([0.3, -0.2, 0.7])
    xy = arc_positions(pose, v, omega, np.array([t]))[0]
    assert np.allclose(xy, arc_step(pose, v * t, omega * t)[:2], atol=1e-9)
