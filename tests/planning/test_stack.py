"""The one per-frame loop: camera mount, frame intervals, dead reckoning, a step with and without
perception, and the helpers the live display uses."""

import math
import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planning.drive import DriveLimits
from planning.grid import GridSpec
from planning.mount import CameraMount
from planning.safety import obstacle_xy
from planning.settings import NavigatorConfig
from planning.stack import (
    STAGES,
    DeadReckoning,
    PoseSource,
    build_stack,
    frame_interval,
    nearest_obstacle,
    path_heading,
)
from planning.testing import RecordingDrive
from planning.transforms import pose_matrix, rot_z
from stereo.frame import StereoFrame
from stereo.matcher_config import MatcherConfig
from stereo.testing import slanted_plane_pair

SIZE, FOCAL, BASELINE, DISPARITY = (160, 120), 200.0, 0.2, 20.0
WALL_Z = FOCAL * BASELINE / DISPARITY  # 2 m in front of the left camera
MATCHER = MatcherConfig(backend="sgbm", num_disparities=32, block_size=5)
GRID = GridSpec(0.05, (-1.025, -2.525), (101, 101))  # x, y in ±2.5 m about (1.5, 0): (0, 0) a
#                                                      cell centre, so straight ahead heads 0


def test_mount_places_the_left_camera_and_its_rectified_frame():
    mount = CameraMount(x=0.1, y=0.03, height=0.3, pitch=0.2)
    T = mount.T_robot_cam()
    np.testing.assert_allclose(T[:3, 3], [0.1, 0.03, 0.3])  # the optical centre
    # OpenCV z (forward) is the robot's x pitched down; x (right) is the robot's -y.
    np.testing.assert_allclose(T[:3, :3] @ [0, 0, 1], [math.cos(0.2), 0, -math.sin(0.2)],
                               atol=1e-12)
    np.testing.assert_allclose(T[:3, :3] @ [1, 0, 0], [0, -1, 0], atol=1e-12)
    R1 = rot_z(0.01) @ np.array([[1, 0, 0], [0, math.cos(0.02), -math.sin(0.02)],
                                 [0, math.sin(0.02), math.cos(0.02)]])
    T_rect = mount.T_robot_rect(R1)
    np.testing.assert_array_equal(T_rect[:3, 3], T[:3, 3])  # same centre, turned by R1
    p_cam = np.array([0.3, -0.2, 2.0])
    np.testing.assert_allclose(T_rect[:3, :3] @ (R1 @ p_cam), T[:3, :3] @ p_cam, atol=1e-12)
    np.testing.assert_array_equal(mount.T_robot_rect(np.eye(3)), T)


def test_frame_interval_counts_the_first_frame_as_nominal_and_rounds_to_microseconds():
    assert frame_interval(5.0, None, 0.1) == 0.1
    assert 0.3 - 0.2 != 0.1 and frame_interval(0.3, 0.2, 0.05) == 0.1
    assert frame_interval(3 * 0.1, 2 * 0.1, 0.05) == 0.1
    assert frame_interval(1.0, 1.0000004, 0.1) == 0.0  # never negative
    assert frame_interval(2.0334, 2.0, 0.1) == pytest.approx(0.0334, abs=1e-15)


def _frame(t):
    blank = np.zeros((2, 2, 3), np.uint8)
    return StereoFrame(blank, blank, t, t)


def test_dead_reckoning_integrates_the_commands_sent_on_arcs():
    drive = RecordingDrive()
    dr = DeadReckoning(drive, start=(1.0, 0.0, math.pi / 2))
    assert isinstance(dr, PoseSource)
    np.testing.assert_array_equal(dr.pose(_frame(10.0)), [1.0, 0.0, math.pi / 2])
    dr.command(0.5, 0.0)
    np.testing.assert_allclose(dr.pose(_frame(10.2)), [1.0, 0.1, math.pi / 2], atol=1e-12)
    dr.command(0.5, 1.0)  # a quarter circle of radius 0.5 in pi/2 s
    np.testing.assert_allclose(dr.pose(_frame(10.2 + math.pi / 2)), [0.5, 0.6, math.pi],
                               atol=1e-6)
    dr.stop()
    assert drive.commands == [(0.5, 0.0), (0.5, 1.0)] and drive.stopped
    np.testing.assert_allclose(dr.pose(_frame(20.0)), [0.5, 0.6, math.pi], atol=1e-6)
    own = DeadReckoning()  # no drive: the commands are only remembered (the simulator's agent)
    own.pose(_frame(0.0))
    np.testing.assert_array_equal(own.pose(_frame(1.0)), np.zeros(3))  # never commanded
    own.command(0.5, 0.0)
    np.testing.assert_allclose(own.pose(_frame(2.0)), [0.5, 0.0, 0.0], atol=1e-12)


@given(st.lists(st.tuples(st.floats(-0.5, 0.5), st.floats(-1.5, 1.5)), min_size=1, max_size=8))
def test_dead_reckoning_with_limits_follows_the_drives_trapezoidal_ramp(commands):
    """Against the drive's set-point stepped every 1 ms toward each command at max_accel and
    max_alpha (the simulated AGV's controller, at 4x its physics rate) and integrated along
    the way: the distance and the turn agree to a millimetre and 0.1°."""
    limits = DriveLimits(max_accel=1.0, max_alpha=3.0)
    dr = DeadReckoning(limits=limits)
    dr.pose(_frame(0.0))
    x = y = yaw = v = w = 0.0
    h = 1e-3
    for k, (cv, cw) in enumerate(commands):
        dr.command(cv, cw)
        for _ in range(100):  # one 0.1 s frame
            v += min(max(cv - v, -limits.max_accel * h), limits.max_accel * h)
            w += min(max(cw - w, -limits.max_alpha * h), limits.max_alpha * h)
            x, y, yaw = x + v * h * math.cos(yaw), y + v * h * math.sin(yaw), yaw + w * h
        got = dr.pose(_frame(0.1 * (k + 1)))
    assert np.hypot(got[0] - x, got[1] - y) < 1e-3
    assert abs(math.remainder(got[2] - yaw, math.tau)) < math.radians(0.1)
    jumping = DeadReckoning()  # without limits the command holds from the frame on: 25 cm
    jumping.pose(_frame(0.0))
    jumping.command(0.5, 0.0)
    ramped = DeadReckoning(limits=limits)
    ramped.pose(_frame(0.0))
    ramped.command(0.5, 0.0)
    assert jumping.pose(_frame(0.5))[0] == pytest.approx(0.25)
    assert ramped.pose(_frame(0.5))[0] == pytest.approx(0.25 - 0.5 * 0.5 / 2)  # 0.5 s to 0.5 m/s


def test_a_step_sees_the_wall_places_the_camera_and_times_every_stage():
    pair = slanted_plane_pair(SIZE, d0=DISPARITY, du=0.0, dv=0.0, focal=FOCAL,
                              baseline=BASELINE, seed=0)
    mount = CameraMount(x=0.08, y=0.0, height=0.25)
    stack = build_stack(GRID, (1.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                        navigator=NavigatorConfig(), calibration=pair.calibration,
                        matcher=MATCHER, mount=mount)
    pose = np.array([0.0, 0.0, 0.0])
    first = stack.step(StereoFrame(pair.left, pair.right, 7.0, 7.0, index=3), pose)
    assert first.index == 3 and first.t == 7.0 and first.dt == 0.1
    assert first.nearest_obstacle == pytest.approx(WALL_Z + 0.08, rel=0.03)
    np.testing.assert_array_equal(first.T_world_cam,
                                  pose_matrix(pose) @ mount.T_robot_rect(pair.calibration.R1))
    assert set(first.timings) == {*STAGES, "total"}
    assert first.timings["total"] >= sum(first.timings[s] for s in STAGES)
    assert first.plan.ok and first.heading == pytest.approx(0.0, abs=1e-9)
    assert first.command.v == pytest.approx(DriveLimits().max_accel * 0.1)  # one period
    assert first.occupancy.occupied.any() and first.replans == 1
    assert re.fullmatch(r"frame     3  nearest obstacle  2\.\d\d m  heading   \+0\.0°  plan ok "
                        r"\(no path yet\)  v \+0\.10 m/s  ω \+0\.00 rad/s  tracking  \d+ ms",
                        str(first))
    later = stack.step(StereoFrame(pair.left, pair.right, 7.05, 7.05, index=4), pose)
    assert later.dt == 0.05 and not later.plan.replanned


@pytest.mark.parametrize("near", [None, 0.15])
def test_the_safety_layer_sees_nearer_than_the_map_when_told_to(near):
    # a wall 0.2 m from the camera: nearer than the map fuses (0.3 m), not in the cloud, but in
    # the matcher's range
    pair = slanted_plane_pair(SIZE, d0=20.0, du=0.0, dv=0.0, focal=FOCAL, baseline=0.02, seed=0)
    navigator = NavigatorConfig.model_validate({"safety": {"min_depth": near}})
    stack = build_stack(GRID, (1.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                        navigator=navigator, calibration=pair.calibration, matcher=MATCHER,
                        mount=CameraMount(x=0.08, y=0.0, height=0.25))
    step = stack.step(StereoFrame(pair.left, pair.right, 0.0, 0.0), np.zeros(3))
    if near is None:
        assert step.nearest_obstacle > 0.3 + 0.08 and not step.safety.stop
    else:
        assert step.nearest_obstacle == pytest.approx(0.2 + 0.08, rel=0.03)
        assert step.safety.stop and step.safety.reason == "obstacle ahead"
        assert step.command.v == 0.0


def test_without_perception_the_known_map_stays_and_the_plan_avoids_it():
    occupied = np.zeros(GRID.shape, bool)
    occupied[38:62, 50:54] = True  # a wall across x ~ 1.5..1.7 m, y -0.6..0.6 m
    stack = build_stack(GRID, (3.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                        navigator=NavigatorConfig(), known_occupied=occupied)
    with pytest.raises(ValueError, match="time"):
        stack.step(None, np.zeros(3))
    steps = [stack.step(None, np.zeros(3), t=0.1 * k) for k in range(3)]
    for k, s in enumerate(steps):
        assert s.index == k and s.stereo is None and s.T_world_cam is None
        assert math.isinf(s.nearest_obstacle)
        assert set(s.timings) == {"pose", "plan", "follow", "total"}
        np.testing.assert_array_equal(s.occupancy.occupied, occupied)
    cells = GRID.world_to_cell(steps[0].plan.path_xy)
    assert steps[0].plan.ok and not occupied[cells[:, 0], cells[:, 1]].any()
    assert abs(steps[0].heading) > math.radians(5)  # round the wall's end
    with pytest.raises(ValueError, match="calibration"):
        build_stack(GRID, (3.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                    navigator=NavigatorConfig())


def test_nearest_obstacle_ignores_floor_and_overhead_points():
    pts = np.array([[1.0, 0.0, 0.01], [3.0, 4.0, 0.2], [0.5, 0.0, 0.9], [6.0, 8.0, 0.3]])
    assert nearest_obstacle(obstacle_xy(pts, (0.05, 0.5))) == pytest.approx(5.0)
    assert nearest_obstacle(obstacle_xy(pts[:1], (0.05, 0.5))) == math.inf


def test_path_heading_is_relative_to_the_robot_and_left_positive():
    path = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]])
    assert path_heading(np.array([0.0, 0.0, 0.0]), path, 0.5) == pytest.approx(math.pi / 4)
    assert path_heading(np.array([0.0, 0.0, math.pi / 2]), path, 0.5) == pytest.approx(
        -math.pi / 4)
    assert math.isnan(path_heading(np.zeros(3), np.zeros((0, 2)), 0.5))


def test_a_step_runs_blas_on_one_thread_and_gives_the_threads_back():
    """OpenBLAS's workers spin for about 0.1 s after each product, on the core the matcher's
    threads need: within a step BLAS has one thread, outside it what the caller set."""
    from threadpoolctl import threadpool_info, threadpool_limits

    class Probe:
        def __init__(self):
            self.threads = []

        def pose(self, frame, stereo):
            self.threads += [i["num_threads"] for i in threadpool_info()
                             if i["user_api"] == "blas"]
            return np.zeros(3)

        def command(self, v, omega):
            pass

    stack = build_stack(GRID, (3.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                        navigator=NavigatorConfig(), known_occupied=np.zeros(GRID.shape, bool))
    probe = Probe()
    with threadpool_limits(limits=2, user_api="blas"):
        stack.step(None, probe, t=0.0)
        after = [i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"]
    assert probe.threads and set(probe.threads) == {1}
    assert set(after) == {2}
