"""The live loop on a recorded folder: depth, nearest obstacle, heading, motors, and the CLI."""

import math
import re

import numpy as np
import pytest
import yaml
from gpiozero.pins.mock import MockFactory, MockPWMPin

from hardware.camera_config import LiveConfig, MotorConfig
from hardware.live import LiveLoop, nearest_obstacle, path_heading, rectified_mount, run_live
from hardware.motors import GpioDrive
from hardware.replay import FolderSource
from stereo.console import main
from stereo.io import write_image
from stereo.matcher_config import MatcherConfig
from stereo.pipeline import StereoPipeline
from stereo.stereo_calibration import save_calibration
from stereo.testing import slanted_plane_pair

SIZE, FOCAL, BASELINE, DISPARITY = (160, 120), 200.0, 0.2, 20.0
WALL_Z = FOCAL * BASELINE / DISPARITY  # 2 m in front of the left camera
MATCHER = MatcherConfig(backend="sgbm", num_disparities=32, block_size=5)
LIVE = LiveConfig(camera_mount_height=0.25, camera_offset=(0.08, 0.0), map_extent=5.0)


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    """A recorded folder of a wall facing the robot 2 m ahead, and its calibration file."""
    root = tmp_path_factory.mktemp("wall")
    pairs = [slanted_plane_pair(SIZE, d0=DISPARITY, du=0.0, dv=0.0, focal=FOCAL,
                                baseline=BASELINE, seed=i) for i in range(4)]
    for i, pair in enumerate(pairs):
        write_image(root / "left" / f"{i:06d}.png", pair.left)
        write_image(root / "right" / f"{i:06d}.png", pair.right)
    save_calibration(pairs[0].calibration, root / "calib.yaml")
    return root, pairs[0].calibration


def test_nearest_obstacle_ignores_floor_and_overhead_points():
    pts = np.array([[1.0, 0.0, 0.01], [3.0, 4.0, 0.2], [0.5, 0.0, 0.9], [6.0, 8.0, 0.3]])
    assert nearest_obstacle(pts, 0.05, 0.5) == pytest.approx(5.0)
    assert nearest_obstacle(pts[:1], 0.05, 0.5) == math.inf


def test_path_heading_is_relative_to_the_robot_and_left_positive():
    path = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]])
    assert path_heading(np.array([0.0, 0.0, 0.0]), path, 0.5) == pytest.approx(math.pi / 4)
    assert path_heading(np.array([0.0, 0.0, math.pi / 2]), path, 0.5) == pytest.approx(
        -math.pi / 4)
    assert math.isnan(path_heading(np.zeros(3), np.zeros((0, 2)), 0.5))


def test_rectified_mount_of_an_ideal_rig_is_the_camera_mount(recording):
    _, calib = recording
    T = rectified_mount(LIVE, calib)
    np.testing.assert_allclose(T[:3, 3], [0.08, 0.0, 0.25])
    np.testing.assert_allclose(T[:3, :3] @ [0, 0, 1], [1, 0, 0], atol=1e-9)  # z_cam = forward


def test_loop_sees_the_wall_at_its_distance_and_plans_around_it(recording):
    root, calib = recording
    loop = LiveLoop(StereoPipeline(calib, MATCHER), LIVE, goal_xy=(4.0, 0.0))
    with FolderSource(root) as src:
        steps = list(run_live(src, loop))
    assert len(steps) == 4
    for s in steps:
        assert s.nearest_obstacle == pytest.approx(WALL_Z + 0.08, rel=0.03)
        assert s.plan.ok
        assert abs(s.heading) > math.radians(10)  # the goal is behind the wall: go round it
        np.testing.assert_array_equal(s.pose, np.zeros(3))  # no drive: the robot stays
    assert steps[0].plan.replanned and not steps[-1].plan.replanned


def test_goal_before_the_wall_is_straight_ahead(recording):
    root, calib = recording
    loop = LiveLoop(StereoPipeline(calib, MATCHER), LIVE, goal_xy=(1.0, 0.0))
    step = next(run_live(FolderSource(root), loop))
    assert step.heading == pytest.approx(0.0, abs=1e-9)
    assert step.plan.path_xy[0] == pytest.approx([0.0, 0.0])


def test_loop_drives_the_gpio_motors_and_stops_them_at_the_end(recording):
    root, calib = recording
    pins = MockFactory(pin_class=MockPWMPin)
    motors = MotorConfig(command_timeout_s=60.0)  # frames may take long on a loaded machine
    with GpioDrive(motors, pin_factory=pins) as drive:
        loop = LiveLoop(StereoPipeline(calib, MATCHER), LIVE, goal_xy=(1.0, 0.0),
                        limits=motors.limits, drive=drive)
        seen = []
        for step in run_live(FolderSource(root, fps=10.0), loop):
            seen.append((step.command.v, pins.pin(4).state, pins.pin(17).state))
        assert seen[0][0] == 0.0  # from rest, no time has passed yet
        assert all(v > 0 for v, _, _ in seen[1:])
        assert seen[-1][1] > 0 and seen[-1][2] > 0  # both wheels forward
        assert loop.pose[0] > 0  # dead reckoning moved the robot forward
        assert pins.pin(4).state == 0 and pins.pin(17).state == 0  # stopped when it ended


def test_pi_live_on_a_recording_prints_distance_and_heading(recording, tmp_path, capsys):
    root, _ = recording
    cfg = tmp_path / "pi.yaml"
    cfg.write_text(yaml.safe_dump({"motors": {}, "live": {"map_extent": 5.0}}))
    matcher = tmp_path / "matcher.yaml"
    matcher.write_text(yaml.safe_dump(MATCHER.model_dump()))
    args = ["pi", "live", "--config", str(cfg), "--calib", str(root / "calib.yaml"),
            "--matcher", str(matcher), "--replay", str(root), "--frames", "2",
            "--goal", "4,0.5"]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "live: observing (no --motors), goal 4,0.5 m" in out
    lines = [ln for ln in out.splitlines() if ln.startswith("frame")]
    assert len(lines) == 2
    nearest = float(re.search(r"nearest obstacle +([0-9.]+) m", lines[0]).group(1))
    assert nearest == pytest.approx(WALL_Z + 0.08, rel=0.03)
    assert re.search(r"heading +[+-]\d+\.\d°", lines[0])
    assert "plan ok (no path yet)" in lines[0]
    assert main([*args, "--motors", "--fake"]) == 0
    assert "live: driving" in capsys.readouterr().out


def test_pi_live_refuses_motors_without_a_motor_section(recording, capsys):
    root, _ = recording
    assert main(["pi", "live", "--calib", str(root / "calib.yaml"), "--replay", str(root),
                 "--motors", "--fake"]) == 2
    assert "--motors needs a 'motors' section" in capsys.readouterr().err
