"""The safety layer: the swept footprint within the stopping distance, from one frame's depth."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planning.drive import DriveLimits
from planning.safety import arc_poses, check, obstacle_xy, points_from_depth, stopping_distance
from planning.settings import SafetyConfig
from planning.testing import pinhole, render_points
from planning.transforms import camera_mount

SIZE = (160, 120)
K = pinhole(*SIZE, np.deg2rad(100))  # wide, so that the sweep beside the robot is in view
P = np.hstack([K, np.zeros((3, 1))])
T_ROBOT_CAM = camera_mount(0.25, 0.0, (0.1, 0.0))  # 25 cm up, level, 10 cm ahead of the axle
LIMITS = DriveLimits(max_v=0.5, max_accel=1.0)
RADIUS, BAND, COLUMNS = 0.18, (0.05, 0.5), (0, SIZE[0])
CFG = SafetyConfig()


def frame(boxes, *, floor=True):
    """(points in the robot frame, disparity-validity image) of an ideal camera: NaN where the
    ray sees nothing."""
    pts = render_points(K, SIZE, T_ROBOT_CAM, np.asarray(boxes).reshape(-1, 6), floor=floor)
    disparity = np.where(np.isfinite(pts[:, 2]), 1.0, np.nan).astype(np.float32)
    ok = np.isfinite(pts).all(axis=1)
    robot = (T_ROBOT_CAM[:3, :3] @ pts[ok].T).T + T_ROBOT_CAM[:3, 3]
    return robot, disparity.reshape(SIZE[1], SIZE[0])


def verdict(v, omega, boxes, *, disparity=None, floor=True, config=CFG):
    pts, disp = frame(boxes, floor=floor)
    return check(v, omega, obstacles_xy=obstacle_xy(pts, BAND),
                 disparity=disp if disparity is None else disparity,
                 P_rect=P, T_robot_rect=T_ROBOT_CAM, radius=RADIUS, min_depth=0.3,
                 columns=COLUMNS, limits=LIMITS, dt=0.1, config=config)


@given(st.floats(0.0, 2.0), st.floats(0.0, 2.0))
def test_stopping_distance_grows_with_speed_and_covers_braking(v1, v2):
    lo, hi = sorted((v1, v2))
    assert stopping_distance(lo, LIMITS, CFG, 0.1) <= stopping_distance(hi, LIMITS, CFG, 0.1)
    assert stopping_distance(hi, LIMITS, CFG, 0.1) >= hi * hi / 2 + CFG.margin - 1e-12


@given(st.floats(0.05, 1.0), st.floats(-2.0, 2.0).filter(lambda w: abs(w) > 1e-3))
def test_arc_poses_lie_on_the_commanded_circle(v, omega):
    poses = arc_poses(v, omega, 0.6)
    r = v / omega
    np.testing.assert_allclose(np.hypot(poses[:, 0], poses[:, 1] - r), abs(r), atol=1e-9)
    np.testing.assert_allclose(poses[:, 2], np.arange(len(poses)) * 0.05 / r, atol=1e-9)


@given(st.integers(0, 2**32 - 1))
def test_points_from_depth_project_back_onto_their_pixels_within_the_range(seed):
    rng = np.random.default_rng(seed)
    depth = rng.uniform(0.05, 1.0, (SIZE[1], SIZE[0])).astype(np.float32)
    depth[rng.random(depth.shape) < 0.2] = np.nan
    pts = points_from_depth(depth, K, (0.15, 0.3))
    inside = (depth >= 0.15) & (depth < 0.3)
    assert len(pts) == np.count_nonzero(inside)
    uvw = pts @ K.T
    u, v = uvw[:, 0] / uvw[:, 2], uvw[:, 1] / uvw[:, 2]
    np.testing.assert_allclose(np.column_stack([v, u]), np.argwhere(inside), atol=1e-6)
    np.testing.assert_allclose(pts[:, 2], depth[inside], rtol=1e-6)


def test_an_obstacle_in_the_swept_footprint_stops_the_robot():
    wall = [0.45, 0.6, -0.5, 0.5, 0.0, 0.5]  # its face 0.45 m from the axle
    stop = verdict(0.5, 0.0, wall)
    assert stop.stop and stop.reason == "obstacle ahead" and stop.points >= CFG.min_points
    assert stop.distance == pytest.approx(0.5 * 0.2 + 0.125 + CFG.margin)
    slow = verdict(0.05, 0.0, wall)  # creeping: the wall is beyond the stopping distance
    assert not slow.stop and slow.points == 0


def test_an_obstacle_beside_the_arc_or_on_the_floor_does_not_stop_it():
    beside = [0.35, 0.6, 0.25, 0.8, 0.0, 0.5]  # left of the footprint (radius + margin 0.23)
    assert not verdict(0.5, 0.0, beside).stop
    assert verdict(0.5, 1.2, beside).stop  # ...but turning into it does
    overhead = [0.45, 0.6, -0.5, 0.5, 0.6, 0.9]  # above the robot's height
    assert not verdict(0.5, 0.0, overhead).stop


def test_no_valid_depth_on_the_floor_ahead_stops_it():
    pts, disp = frame(np.zeros((0, 6)))
    assert not verdict(0.3, 0.0, np.zeros((0, 6))).stop
    blind = disp.copy()
    blind[SIZE[1] // 2:, :] = np.nan  # the lower half (the floor ahead) has no depth
    stop = verdict(0.3, 0.0, np.zeros((0, 6)), disparity=blind)
    assert stop.stop and stop.reason == "no valid depth ahead" and stop.invalid > 0.9
    bx, by = stop.blind_xy.T  # the floor it could not see: under the footprint, ahead
    assert len(bx) >= 8 and (bx > 0.3).all() and (np.abs(by) <= RADIUS + 1e-9).all()
    # columns the matcher cannot measure (its left band) say nothing
    band = disp.copy()
    band[:, : SIZE[0] // 2 + 20] = np.nan
    pts_ok = check(0.3, 0.0, obstacles_xy=obstacle_xy(pts, BAND), disparity=band, P_rect=P,
                   T_robot_rect=T_ROBOT_CAM, radius=RADIUS, min_depth=0.3,
                   columns=(SIZE[0] // 2 + 20, SIZE[0]), limits=LIMITS, dt=0.1, config=CFG)
    assert not pts_ok.stop and (math.isnan(pts_ok.invalid) or pts_ok.invalid == 0.0)


def test_turning_in_place_reversing_and_a_disabled_layer_are_not_checked():
    wall = [0.3, 0.5, -0.5, 0.5, 0.0, 0.5]
    assert verdict(0.5, 0.0, wall).stop
    assert not verdict(0.0, 1.0, wall).stop
    assert not verdict(-0.2, 0.0, wall).stop
    assert not verdict(0.5, 0.0, wall, config=SafetyConfig(enabled=False)).stop
