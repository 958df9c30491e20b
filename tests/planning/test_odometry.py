"""Pose sources and drift measures: wheel odometry against the exact arcs, visual odometry
against the simulator's true motion on rendered frames, the drift measures against hand-computed
values, and the bad configurations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from pydantic import ValidationError

from planning.odometry import VisualOdometry, WheelOdometry, trajectory_errors
from planning.settings import PoseConfig, VisualOdometryConfig
from planning.stack import DeadReckoning, PoseSource
from planning.transforms import arc_step, nearest_arc, relative_pose
from stereo.frame import StereoFrame


def _frame(t: float = 0.0) -> StereoFrame:
    blank = np.zeros((2, 2, 3), np.uint8)
    return StereoFrame(blank, blank, t, t)


def _straight(n: int = 21, step: float = 0.1) -> np.ndarray:
    return np.column_stack([np.arange(n) * step, np.zeros(n), np.zeros(n)])


def test_drift_of_a_trajectory_one_percent_long_is_one_percent_and_no_rotation():
    truth = _straight()  # 2 m in 0.1 m steps
    est = truth * [1.01, 1, 1]
    e = trajectory_errors(est, truth)
    x = truth[:, 0]
    assert e["pose_ate_m"] == pytest.approx(math.sqrt(np.mean((0.01 * x) ** 2)), rel=1e-12)
    assert e["pose_rpe_trans_pct"] == pytest.approx(1.0, rel=1e-9)
    assert e["pose_rpe_rot_deg_per_m"] == pytest.approx(0.0, abs=1e-12)


def test_drift_of_a_heading_turning_one_degree_per_metre_is_one_degree_per_metre():
    truth = _straight()
    est = truth.copy()
    est[:, 2] = np.radians(1.0) * truth[:, 0]  # positions right, heading drifting
    e = trajectory_errors(est, truth)
    assert e["pose_ate_m"] == 0.0
    assert e["pose_rpe_rot_deg_per_m"] == pytest.approx(1.0, rel=1e-9)
    # segment of L m from x0: the estimate sees the true step L rotated by -x0·1°/m
    segments = [(x0, L) for L in (0.5, 1.0, 2.0) for x0 in truth[:, 0] if x0 + L <= 2.0 + 1e-9]
    trans = [2 * abs(math.sin(np.radians(x0) / 2)) * L / L for x0, L in segments]
    assert e["pose_rpe_trans_pct"] == pytest.approx(100 * np.mean(trans), rel=1e-6)


def test_drift_of_a_path_shorter_than_the_shortest_segment_is_nan():
    e = trajectory_errors(_straight(4), _straight(4))
    assert e["pose_ate_m"] == 0.0 and math.isnan(e["pose_rpe_trans_pct"])


@given(st.lists(st.tuples(st.floats(-0.05, 0.05), st.floats(-0.3, 0.3)), min_size=1,
                max_size=20))
def test_wheel_odometry_integrates_ticks_along_the_exact_arcs(increments):
    """Ticks of 2^20 per revolution (exact to ~1e-7 m): wheel odometry ends where the arcs
    end."""
    radius, base, tpr = 0.05, 0.3, 2 ** 20
    counts = np.zeros(2)
    ticks = [np.zeros(2, np.int64)]
    pose = np.zeros(3)
    for ds, dphi in increments:
        counts += np.array([ds - dphi * base / 2, ds + dphi * base / 2]) / (
            2 * math.pi * radius) * tpr
        ticks.append(np.rint(counts).astype(np.int64))
        pose = arc_step(pose, ds, dphi)
    reading = iter(ticks)
    odo = WheelOdometry(lambda: next(reading), ticks_per_rev=tpr, wheel_radius=radius,
                        wheel_base=base)
    assert isinstance(odo, PoseSource)
    for _ in ticks:
        got = odo.pose(_frame())
    err = relative_pose(pose, got)
    assert np.hypot(err[0], err[1]) < 1e-5 and abs(err[2]) < 1e-5


class _Wheels:
    """An AGV whose wheels turn as told (what :class:`sim.world.encoders.SimEncoders` reads)."""

    wheel_radius, wheel_base = 0.05, 0.3

    def __init__(self) -> None:
        self.wheel_angles = np.zeros(2)

    def roll(self, ds: float, dphi: float) -> None:
        half = dphi * self.wheel_base / 2
        self.wheel_angles = self.wheel_angles + np.array([ds - half, ds + half]) / \
            self.wheel_radius


def _encoded(config, seed: int, steps=((0.05, 0.0),) * 20) -> np.ndarray:
    """The pose wheel odometry makes of the encoders' ticks after rolling ``steps``."""
    from sim.world.encoders import SimEncoders

    wheels = _Wheels()
    enc = SimEncoders(wheels, config, seed)
    odo = WheelOdometry(lambda: enc.ticks, ticks_per_rev=config.ticks_per_rev,
                        wheel_radius=wheels.wheel_radius, wheel_base=wheels.wheel_base)
    odo.pose(_frame())
    for ds, dphi in steps:
        wheels.roll(ds, dphi)
        enc.update()
    return odo.pose(_frame())


def test_simulated_encoders_are_seeded_unbiased_and_as_noisy_as_configured():
    from planning.settings import WheelOdometryConfig

    noisy = WheelOdometryConfig(ticks_per_rev=100_000, noise_per_m=0.02,
                                rotation_noise_per_m=0.01)
    np.testing.assert_array_equal(_encoded(noisy, 3), _encoded(noisy, 3))
    assert not np.array_equal(_encoded(noisy, 3), _encoded(noisy, 4))
    ends = np.array([_encoded(noisy, s) for s in range(300)])  # 1 m straight ahead
    n = len(ends)
    assert abs(ends[:, 0].mean() - 1.0) < 3 * 0.02 / math.sqrt(n)  # unbiased
    assert ends[:, 0].std() == pytest.approx(0.02, rel=0.2)  # sigma after 1 m
    assert abs(ends[:, 2].mean()) < 3 * 0.01 / math.sqrt(n)
    assert ends[:, 2].std() == pytest.approx(0.01, rel=0.2)
    slipping = WheelOdometryConfig(ticks_per_rev=100_000, slip=0.02)
    end = _encoded(slipping, 0, steps=((0.05, 0.05),) * 20)  # 1 m, turning 1 rad
    true = np.zeros(3)
    for _ in range(20):
        true = arc_step(true, 0.05, 0.05)
    assert end[2] == pytest.approx(1.02, abs=1e-3)  # the turn read 2 % long
    assert end[2] != pytest.approx(true[2], abs=1e-3)


def test_unknown_sources_and_negative_noise_are_refused():
    with pytest.raises(ValidationError, match="source"):
        PoseConfig(source="gps")
    with pytest.raises(ValidationError, match="noise_per_m"):
        PoseConfig(wheels={"noise_per_m": -0.01})
    with pytest.raises(ValidationError, match="slip"):
        PoseConfig(wheels={"slip": -0.02})


def test_the_pi_has_no_truth_and_wheel_odometry_there_needs_its_pins():
    from hardware.camera_config import LiveConfig

    assert LiveConfig().pose.source == "commands"
    with pytest.raises(ValidationError, match="simulator"):
        LiveConfig(pose={"source": "truth"})
    with pytest.raises(ValidationError, match="left_pins"):
        LiveConfig(pose={"source": "wheel_odometry"})


@given(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-math.pi, math.pi)),
       st.floats(-0.3, 0.3), st.floats(-1.0, 1.0), st.floats(-0.02, 0.02))
def test_the_arc_nearest_a_step_is_the_arc_itself_less_any_sideways_slip(start, ds, dyaw,
                                                                         slip):
    """An arc, measured from any pose, is found again exactly; a sideways slip across its
    chord changes neither its length nor its turn."""
    arc = relative_pose(start, arc_step(start, ds, dyaw))
    assert np.allclose(nearest_arc(arc), (ds, dyaw), atol=1e-9)
    c, s = math.cos(dyaw / 2), math.sin(dyaw / 2)
    slipped = arc + np.array([-s * slip, c * slip, 0.0])
    assert np.allclose(nearest_arc(slipped), (ds, dyaw), atol=1e-9)


@given(st.floats(-0.2, 0.2), st.floats(-0.05, 0.05), st.floats(-0.3, 0.3))
def test_the_planar_refinement_finds_a_planar_motion_from_a_rough_start(x, y, yaw):
    """Keyframe points seen after a known motion on the floor, from a camera pitched, offset
    and turned on the robot: refined from a start 2 cm and 0.6° off, the motion comes back
    exactly."""
    from planning.transforms import camera_mount

    K = np.array([[500.0, 0, 320, 0], [0, 500, 240, 0], [0, 0, 1, 0]])
    vo = VisualOdometry(K, camera_mount(0.3, 0.1, (0.08, 0.02), 0.01), VisualOdometryConfig(),
                        fallback=DeadReckoning())
    rng = np.random.default_rng(0)
    points = np.column_stack([rng.uniform(-1, 1, 200), rng.uniform(-0.5, 0.3, 200),
                              rng.uniform(1, 4, 200)])
    T = vo._camera_motion(np.array([x, y, yaw]))
    uvw = (points @ T[:3, :3].T + T[:3, 3]) @ vo.K.T
    start = vo._camera_motion(np.array([x + 0.02, y - 0.02, yaw + 0.01]))
    assert np.allclose(vo._refine_planar(points, uvw[:, :2] / uvw[:, 2:], start), T, atol=1e-9)


def _rendered_arcs(steps, scale, config):
    """VO over box-2m rendered after each (ds, dyaw) arc, its fallback reporting the arcs
    ``scale`` times as long and turned: [(true pose, VO's pose)], the VO."""
    from planning.settings import AGENT_MATCHER
    from sim.scenario.loading import load_scenario
    from sim.scenario.schema import Pose2D
    from sim.world.rig import SimStereoRig
    from stereo.pipeline import StereoPipeline

    spec = load_scenario("box-2m-v0")
    s = spec.start
    poses, commanded = [np.array([s.x, s.y, s.yaw])], [np.array([s.x, s.y, s.yaw])]
    for ds, dyaw in steps:
        poses.append(arc_step(poses[-1], ds, dyaw))
        commanded.append(arc_step(commanded[-1], scale * ds, scale * dyaw))
    reports = iter(commanded)

    class Commands:
        def pose(self, frame, stereo=None):
            return next(reports)

    out = []
    with SimStereoRig(spec, truth=False) as rig:
        pipeline = StereoPipeline(rig.calibration, AGENT_MATCHER)
        T_robot_rect = spec.agv.camera.T_robot_rect(rig.calibration.R1)
        vo = VisualOdometry(rig.calibration.P1, T_robot_rect, config, fallback=Commands(),
                            start=poses[0])
        for x, y, yaw in poses:
            rig.reset(Pose2D(x=x, y=y, yaw=yaw))
            frame = rig.read()
            out.append((rig.agv.pose, vo.pose(frame, pipeline.process(frame.left, frame.right))))
    return out, vo


def test_visual_odometry_distrusts_a_turn_its_fallback_disagrees_with():
    """The fallback reports a turn in place of 0.08 rad as 0.02: VO's own turn is set aside
    for the fallback's (a track locked a texture period off looks just like this)."""
    out, vo = _rendered_arcs([(0.0, 0.08)], 0.25, VisualOdometryConfig())
    assert vo.fallbacks == 1
    assert abs(relative_pose(out[0][1], out[1][1])[2] - 0.02) < 1e-9


@pytest.mark.parametrize("planar", [True, False], ids=["planar", "six-dof"])
def test_visual_odometry_recovers_the_simulators_motion_on_rendered_frames(planar):
    """box-2m rendered at 640x480 from the start and after known motions along arcs (forward,
    a turn in place, a curve): the motion VO finds from the stack's own rectified images and
    depth is the true one within 5 mm and 0.2° (a few per cent of the step), refined over the
    robot's planar motion or over all six degrees of freedom. The fallback (the commands, say)
    reports each arc 8 % long and turned (within what VO trusts it for), 1.6 cm and 0.4° off
    by the end: VO's own measure is what lands within the bounds."""
    out, vo = _rendered_arcs([(0.08, 0.0), (0.0, 0.08), (0.07, 0.06)], 1.08,
                             VisualOdometryConfig(planar=planar))
    for true, got in out:
        err = relative_pose(true, got)
        assert np.hypot(err[0], err[1]) < 0.005 and abs(np.degrees(err[2])) < 0.2
    assert vo.fallbacks == 0 and vo.inliers >= 50

