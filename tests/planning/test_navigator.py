"""Navigator: mapping from synthetic clouds, keeping and replanning paths, and a closed loop
with the pure-pursuit follower on a simulated unicycle."""

import math

import numpy as np
import pytest

from planning.costmap import inflate
from planning.drive import DriveLimits
from planning.follow import PurePursuit
from planning.grid import GridSpec
from planning.navigator import Navigator
from planning.settings import InflationConfig, NavigatorConfig
from planning.smoothing import polyline_free
from planning.stack import build_stack
from planning.testing import footprint, pinhole, render_points
from planning.transforms import camera_mount, pose_matrix
from stereo.errors import PlanningError

K = pinhole(200, 150, np.deg2rad(80))  # small images keep the test fast: 2.6 cm at 3 m
SIZE = (200, 150)
MOUNT = camera_mount(0.3, 0.3, (0.08, 0.0))
GRID = GridSpec(0.05, (-1.0, -2.5), (100, 140))  # x -1..6, y -2.5..2.5
WALL = np.array([[1.501, 1.799, -0.899, 0.899, 0.0, 0.25]])


def look(nav, pose, boxes):
    pose = np.asarray(pose, float)
    pts = render_points(K, SIZE, pose_matrix(pose) @ MOUNT, boxes)
    return nav.update(pts, T_world_cam=pose_matrix(pose) @ MOUNT, pose=pose)


def nav_with(boxes, pose=(0.0, 0.0, 0.0), **cfg):
    nav = Navigator(GRID, NavigatorConfig(**cfg))
    look(nav, pose, boxes)
    return nav


def test_plans_around_a_seen_obstacle_and_keeps_the_path():
    nav = nav_with(WALL)
    goal = np.array([3.0, 0.0])
    p = nav.plan(np.zeros(3), goal)
    assert p.ok and p.replanned and p.reason == "no path yet" and nav.replans == 1
    truth = inflate(footprint(GRID, WALL), GRID, nav.config.inflation.inscribed_radius)
    assert polyline_free(truth, GRID.world_to_continuous(p.path_xy))
    assert p.length > 3.0 + 0.4  # a detour round the wall's end
    np.testing.assert_allclose(p.path_xy[-1], GRID.cell_to_world(GRID.world_to_cell(goal)))
    again = nav.plan(np.array([0.02, 0.0, 0.0]), goal)
    assert not again.replanned and nav.replans == 1
    np.testing.assert_array_equal(again.path_xy, p.path_xy)
    moved = nav.plan(np.zeros(3), np.array([3.0, 1.5]))
    assert moved.replanned and moved.reason == "goal changed" and nav.replans == 2


def test_replans_when_a_new_obstacle_blocks_the_path():
    nav = nav_with(np.zeros((0, 6)))
    goal = np.array([3.0, 0.0])
    first = nav.plan(np.zeros(3), goal)
    assert first.ok and abs(first.length - 3.0) < 0.06  # straight through the unknown/free
    box = np.array([[1.401, 1.749, -0.399, 0.399, 0.0, 0.25]])
    look(nav, (0.0, 0.0, 0.0), box)  # log-odds: cells seen free once need two hits
    assert nav.plan(np.zeros(3), goal).reason == ""
    look(nav, (0.0, 0.0, 0.0), box)
    p = nav.plan(np.zeros(3), goal)
    assert p.replanned and p.reason == "blocked" and nav.replans == 2
    assert polyline_free(nav.blocked, GRID.world_to_continuous(p.path_xy))


def test_replans_when_the_robot_strays():
    nav = nav_with(np.zeros((0, 6)))
    nav.plan(np.zeros(3), np.array([3.0, 0.0]))
    p = nav.plan(np.array([1.0, 0.6, 0.0]), np.array([3.0, 0.0]))
    assert p.replanned and p.reason == "deviated"


def test_goal_in_an_obstacle_unreachable_and_off_map():
    nav = nav_with(WALL, look_closer_range=0.0)
    assert nav.plan(np.zeros(3), np.array([1.65, 0.0])).status == "goal_blocked"
    nav = Navigator(GRID, NavigatorConfig(allow_unknown=False, look_closer_range=0.0))
    look(nav, (0.0, 0.0, 0.0), np.zeros((0, 6)))
    p = nav.plan(np.zeros(3), np.array([0.6, 1.9]))  # outside the view: unknown, not allowed
    assert p.status == "goal_blocked" and len(p.path_xy) == 0
    nav.map.log_odds[:] = -1.0  # all free but a wall across the whole map at x = 2.0..2.1 m
    nav.map.log_odds[:, 60:62] = 2.0
    nav.invalidate()
    p = nav.plan(np.zeros(3), np.array([3.0, 0.0]))
    assert p.status == "no_path" and p.replanned and len(p.path_xy) == 0
    with pytest.raises(PlanningError, match=r"goal at .* outside the map") as err:
        nav.plan(np.zeros(3), np.array([9.0, 0.0]))
    assert "goal at (9.000, 0.000) m is outside the map (x " in str(err.value)
    assert "np." not in str(err.value)  # plain numbers, not numpy's reprs


def test_update_of_an_empty_cloud_keeps_nothing():
    nav = Navigator(GRID)
    stats = nav.update(np.zeros((0, 3)), T_world_cam=pose_matrix(np.zeros(3)) @ MOUNT)
    assert stats.kept == 0


def test_closed_loop_reaches_the_goal_without_touching_the_obstacles():
    boxes = np.concatenate([WALL, [[3.0, 3.3, 0.2, 1.6, 0.0, 0.3]]])
    truth = footprint(GRID, boxes)
    robot_radius = 0.12  # physical; the planner inflates by its larger inscribed radius
    touching = inflate(truth, GRID, robot_radius)
    nav = Navigator(GRID, NavigatorConfig())
    follower = PurePursuit(DriveLimits(max_v=0.5, max_omega=1.5))
    pose, goal, dt = np.array([0.0, 0.0, 0.0]), np.array([4.5, 0.5]), 0.1
    for _ in range(300):
        look(nav, pose, boxes)
        plan = nav.plan(pose, goal)
        cmd = follower.command(pose, plan.path_xy, dt)
        if cmd.status == "reached":
            break
        pose = pose + dt * np.array([cmd.v * np.cos(pose[2]), cmd.v * np.sin(pose[2]),
                                     cmd.omega])
        rc = GRID.world_to_cell(pose[:2])
        assert not touching[rc[0], rc[1]], f"touched an obstacle at {pose}"
    else:
        pytest.fail(f"goal not reached, pose {pose}")
    assert np.hypot(*(pose[:2] - goal)) < 0.15
    assert 1 <= nav.replans < 60


def test_an_unseen_flank_is_not_cut_through():
    # a deep box seen face-on: only its front face is mapped, its sides are unknown
    box = np.array([[1.5, 2.3, -0.3, 0.3, 0.0, 0.3]])
    goal = np.array([3.0, 0.0])  # straight behind it
    truth = inflate(footprint(GRID, box), GRID, 0.18)

    def crosses_the_box(**cfg):
        nav = nav_with(box, **cfg)
        side = GRID.world_to_cell(np.array([1.9, -0.3]))
        assert nav.occupancy().unknown[side[0], side[1]]
        p = nav.plan(np.zeros(3), goal)
        assert p.ok
        return not polyline_free(truth, GRID.world_to_continuous(p.path_xy))

    assert crosses_the_box(unknown_margin=0.0, unknown_cost=0.0)  # the old failure
    assert not crosses_the_box(unknown_margin=0.8)  # a margin as deep as the box keeps clear
    assert not crosses_the_box(unknown_cost=1.0)  # or unknown space costly enough


def test_unknown_space_costs_more_than_seen_free_space():
    nav = Navigator(GRID, NavigatorConfig(unknown_cost=1.0))
    nav.map.log_odds[:] = 0.0  # unknown everywhere...
    free = GRID.world_to_cell(np.array([[0.0, 0.6], [3.0, 0.6]]))
    nav.map.log_odds[free[0, 0] - 2:free[0, 0] + 3, free[0, 1]:free[1, 1] + 1] = -1.0
    nav.map.log_odds[GRID.world_to_cell(np.array([0.0, 0.0]))[0]:free[0, 0] + 1,
                     free[0, 1] - 2:free[0, 1] + 3] = -1.0  # ...but an L of seen free floor
    nav.map.log_odds[GRID.world_to_cell(np.array([3.0, 0.0]))[0]:free[0, 0] + 1,
                     free[1, 1] - 2:free[1, 1] + 3] = -1.0
    nav.invalidate()
    via_free = nav.plan(np.zeros(3), np.array([3.0, 0.0]))
    assert via_free.ok and via_free.length > 3.5  # the detour over seen floor
    blind = Navigator(GRID, NavigatorConfig(unknown_cost=0.0))
    blind.map.log_odds[:] = nav.map.log_odds
    blind.invalidate()
    assert blind.plan(np.zeros(3), np.array([3.0, 0.0])).length < 3.1  # straight through


def test_the_robot_slows_where_its_footprint_will_touch_unknown_space():
    nav = Navigator(GRID, NavigatorConfig(unknown_speed=0.4, look_ahead=1.0))
    nav.map.log_odds[:] = -1.0
    nav.invalidate()
    path = np.array([[0.0, 0.0], [3.0, 0.0]])
    assert nav.speed_limit(np.zeros(3), path) == 1.0
    unknown = GRID.world_to_cell(np.array([0.9, 0.15]))
    nav.map.log_odds[unknown[0], unknown[1]] = 0.0  # within the footprint 0.9 m ahead
    nav.invalidate()
    assert nav.speed_limit(np.zeros(3), path) == 0.4
    assert nav.speed_limit(np.array([1.5, 0.0, 0.0]), path) == 1.0  # passed it


def test_flank_ahead_points_at_the_unseen_side_the_path_will_pass():
    nav = Navigator(GRID, NavigatorConfig(look_ahead=1.0))
    nav.map.log_odds[:] = -1.0  # seen free, but for a wall's end and the unknown behind it
    wall = GRID.world_to_cell(np.array([[1.0, 0.3], [1.0, 1.5]]))
    nav.map.log_odds[wall[0, 0]:wall[1, 0], wall[0, 1]] = 2.0
    nav.map.log_odds[wall[0, 0]:wall[1, 0], wall[0, 1] + 1:wall[0, 1] + 8] = 0.0
    nav.invalidate()
    past_the_end = np.array([[0.0, 0.15], [1.3, 0.15]])  # its footprint grazes the unknown
    target = nav.flank_ahead(np.array([0.0, 0.15, 0.0]), past_the_end)
    assert target is not None and nav.flank[tuple(GRID.world_to_cell(target))]
    assert 1.0 < target[0] < 1.5 and 0.25 < target[1] < 0.7
    assert nav.flank_ahead(np.zeros(3), np.array([[0.0, -0.5], [1.3, -0.5]])) is None
    assert nav.flank_ahead(np.zeros(3), np.array([[0.0, 0.15], [0.5, 0.15]])) is None  # short


def door_map(gap, roomy=True, turn_cost=20.0):
    """A known wall across the room at x = 2.0..2.1 m with a door ``gap`` m wide at y = 0 and,
    when ``roomy``, a second door 1.0 m wide at y = 2.0 m; for a robot 0.28 m wide that sweeps
    a disc 0.46 m across turning in place."""
    nav = Navigator(GRID, NavigatorConfig(inflation={
        "inscribed_radius": 0.14, "circumscribed_radius": 0.23, "inflation_radius": 0.53,
        "turn_cost": turn_cost}))
    xy = GRID.cell_to_world(np.stack(np.indices(GRID.shape), axis=-1))
    wall = (xy[..., 0] > 2.0) & (xy[..., 0] < 2.1) & (np.abs(xy[..., 1]) > gap / 2)
    if roomy:
        wall &= np.abs(xy[..., 1] - 2.0) > 0.5
    nav.map.log_odds[:] = np.where(wall, 2.0, -1.0)
    nav.invalidate()
    return nav


def dense(path_xy, step=0.01):
    """The polyline resampled every ``step`` m."""
    seg = np.hypot(*np.diff(path_xy, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    t = np.arange(0.0, s[-1], step)
    return np.column_stack([np.interp(t, s, path_xy[:, 0]), np.interp(t, s, path_xy[:, 1])])


GOAL_BEYOND = np.array([3.5, 0.0])


def test_a_door_narrower_than_the_turning_disc_is_passed_driving_straight_through_it():
    nav = door_map(0.4, roomy=False)  # narrower than the disc (0.46 m), wider than the robot
    p = nav.plan(np.zeros(3), GOAL_BEYOND)
    assert p.ok
    xy = dense(p.path_xy)
    near = np.abs(xy[:, 0] - 2.05) < 0.25  # where the jambs are within the turning radius
    assert near.any() and np.abs(xy[near, 1]).max() < 0.03  # centred in the door
    heading = np.arctan2(*np.diff(xy, axis=0)[:, ::-1].T)
    assert np.abs(heading[near[:-1] & near[1:]]).max() < np.deg2rad(5)  # heading through it
    round_robot = Navigator(GRID, NavigatorConfig(inflation={"inscribed_radius": 0.23},
                                                  look_closer_range=0.0))
    round_robot.map.log_odds[:] = nav.map.log_odds
    round_robot.invalidate()
    assert not round_robot.plan(np.zeros(3), GOAL_BEYOND).ok  # a robot as wide as the disc


def test_a_roomy_door_is_preferred_to_one_the_robot_cannot_turn_in():
    p = door_map(0.4).plan(np.zeros(3), GOAL_BEYOND)
    assert p.ok and p.path_xy[:, 1].max() > 1.5  # round by the 1 m door, 2 m from the line
    assert door_map(0.4, turn_cost=0.0).plan(np.zeros(3), GOAL_BEYOND).path_xy[:, 1].max() < 0.3


def test_a_far_obstacle_that_closes_the_way_is_approached_to_look_closer():
    """No way on the map, but the cells closing it are 2 m off (where stereo's depth error is
    4x what it is at 1 m): a provisional path through them, driven slowly, until they are
    within ``look_closer_range``; then they block as always."""
    nav = Navigator(GRID, NavigatorConfig())
    nav.map.log_odds[:] = -1.0
    nav.map.log_odds[:, 60:62] = 2.0  # a wall across the whole map at x = 2.0..2.1 m
    nav.map.log_odds[70:90, 70:80] = 2.0  # and a box beyond it, off the line to the goal
    nav.invalidate()
    goal = np.array([3.0, 0.0])
    p = nav.plan(np.zeros(3), goal)
    assert p.status == "provisional" and p.ok and p.replanned
    xy = dense(p.path_xy)
    assert np.abs(xy[:, 1]).max() < 0.06  # straight through the one crossing: the cheapest
    assert nav.speed_limit(np.zeros(3), p.path_xy) == nav.config.unknown_speed
    assert nav.plan(np.array([0.5, 0.0, 0.0]), goal).status == "provisional"  # every frame
    near = np.array([1.5, 0.0, 0.0])  # the wall in front is within range now: not crossed
    p = nav.plan(near, goal)
    crossing = dense(p.path_xy)
    crossing = crossing[(crossing[:, 0] > 1.95) & (crossing[:, 0] < 2.15)]
    assert p.status == "provisional" and len(crossing)
    assert np.hypot(*(crossing - near[:2]).T).min() > nav.config.look_closer_range
    nav.map.log_odds[:, 60:62] = -1.0  # seen free from nearer: a real path again
    nav.invalidate()
    assert nav.plan(near, goal).status == "ok"
    # a goal inside a far obstacle is approached too, one within the range is blocked
    boxed = Navigator(GRID, NavigatorConfig())
    boxed.map.log_odds[:] = -1.0
    boxed.map.log_odds[45:55, 75:85] = 2.0  # x 2.75..3.25, y -0.25..0.25
    boxed.invalidate()
    assert boxed.plan(np.zeros(3), goal).status == "provisional"
    assert boxed.plan(np.array([2.3, 0.0, 0.0]), goal).status == "goal_blocked"


def _beside_a_box(round_robot=False):
    """A robot at the origin facing +x, 0.3 m long and 0.36 m wide (a disc of 0.18 m when
    round), with a box's face 0.05 m beside its left side, mapped."""
    grid = GridSpec(0.05, (-2.0, -2.0), (80, 80))
    infl = InflationConfig(inscribed_radius=0.18,
                           circumscribed_radius=None if round_robot else math.hypot(0.3, 0.18))
    nav = Navigator(grid, NavigatorConfig(inflation=infl))
    nav.map.log_odds[:] = -1.0
    xy = grid.cell_to_world(np.stack(np.indices(grid.shape), axis=-1))
    box = (xy[..., 1] >= 0.25) & (xy[..., 1] <= 0.6) & (np.abs(xy[..., 0]) <= 0.2)
    nav.map.log_odds[box] = 2.0
    nav.invalidate()
    return nav


def test_a_long_robot_beside_a_box_may_drive_on_but_not_turn_its_corners_into_it():
    nav = _beside_a_box()
    pose = np.zeros(3)
    assert not nav.sweep_blocked(pose, 0.5, 0.0, 0.5)  # straight on, along its face
    assert not nav.sweep_blocked(pose, -0.2, 0.0, 0.5)
    for omega in (-1.5, 1.5):  # either way a corner swings into the box
        assert nav.sweep_blocked(pose, 0.0, omega, 0.5)
    assert nav.sweep_blocked(pose, 0.3, 1.5, 0.5)  # an arc toward it
    assert not nav.sweep_blocked(pose, 0.0, 0.1, 0.1)  # a corner moves 1 mm: not into the box
    disc = _beside_a_box(round_robot=True)
    assert not disc.sweep_blocked(pose, 0.0, 1.5, 0.5)  # turning, a disc sweeps only itself
    assert disc.sweep_blocked(pose, 0.4, 2.0, 0.5)  # a tight arc toward it


def test_the_stack_stops_a_turn_that_would_strike_a_box_beside_the_robot():
    occupied = _beside_a_box().map.occupied
    grid = GridSpec(0.05, (-2.0, -2.0), (80, 80))
    infl = InflationConfig(inscribed_radius=0.18, circumscribed_radius=math.hypot(0.3, 0.18))
    # the footprint's outline, against the box's true extent (x -0.225..0.225, y 0.225..0.625
    # m: its cells' outer edges)
    outline = np.array([[x, y] for x in np.linspace(-0.3, 0.3, 25) for y in (-0.18, 0.18)]
                       + [[x, y] for x in (-0.3, 0.3) for y in np.linspace(-0.18, 0.18, 15)])
    for horizon in (0.0, 0.5):
        stack = build_stack(grid, (-1.5, 0.5), limits=DriveLimits(), frame_period=0.1,
                            navigator=NavigatorConfig(inflation=infl, sweep_horizon=horizon),
                            known_occupied=occupied)
        pose, statuses, struck = np.zeros(3), [], False
        for k in range(40):
            step = stack.step(None, pose, t=0.1 * k)
            statuses.append(step.command.status)
            v, w = step.command.v, step.command.omega
            pose = pose + 0.1 * np.array([v * math.cos(pose[2]), v * math.sin(pose[2]), w])
            c, s = math.cos(pose[2]), math.sin(pose[2])
            xy = outline @ np.array([[c, s], [-s, c]]) + pose[:2]
            struck |= bool(((np.abs(xy[:, 0]) <= 0.225) & (xy[:, 1] >= 0.225)
                            & (xy[:, 1] <= 0.625)).any())
        triggers = [a.trigger for a in stack.recoveries.attempts]
        if horizon == 0.0:  # it turns toward the goal behind it, through the box
            assert struck and stack.safety_stops == 0
        else:  # stopped, and backed away from it first
            assert not struck and stack.safety_stops >= 1 and triggers[0] == "safety stop"
            assert "recovery: back_up" in statuses
