"""The live loop on a recorded folder: depth, nearest obstacle, heading, motors, and the CLI."""

import math
import re

import numpy as np
import pytest
import yaml
from gpiozero.pins.mock import MockFactory, MockPWMPin

from hardware.camera_config import LiveConfig, MotorConfig
from hardware.live import LiveLoop, run_live
from hardware.motors import GpioDrive
from hardware.replay import FolderSource
from planning.mount import CameraMount
from planning.settings import PoseConfig
from planning.testing import RecordingDrive
from sim.envs.env import StereoNavEnv
from sim.episodes.agents import StereoAgent, agent_config
from stereo.console import main
from stereo.io import write_image
from stereo.matcher_config import MatcherConfig
from stereo.stereo_calibration import save_calibration
from stereo.testing import slanted_plane_pair

SIZE, FOCAL, BASELINE, DISPARITY = (160, 120), 200.0, 0.2, 20.0
WALL_Z = FOCAL * BASELINE / DISPARITY  # 2 m in front of the left camera
MATCHER = MatcherConfig(backend="sgbm", num_disparities=32, block_size=5)
LIVE = LiveConfig(camera=CameraMount(x=0.08, y=0.0, height=0.25), map_extent=5.0)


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


def test_loop_sees_the_wall_at_its_distance_and_plans_around_it(recording):
    root, calib = recording
    loop = LiveLoop(calib, LIVE, goal_xy=(4.0, 0.0), frame_period=1 / 30, matcher=MATCHER)
    with FolderSource(root) as src:
        steps = list(run_live(src, loop))
    assert len(steps) == 4
    for s in steps:
        assert s.nearest_obstacle == pytest.approx(WALL_Z + 0.08, rel=0.03)
        assert s.plan.ok
        assert abs(s.heading) > math.radians(5)  # the goal is behind the wall: go round it
        np.testing.assert_array_equal(s.pose, np.zeros(3))  # no drive: the robot stays
    assert steps[0].plan.replanned and not steps[-1].plan.replanned


def test_goal_before_the_wall_is_straight_ahead(recording):
    root, calib = recording
    loop = LiveLoop(calib, LIVE, goal_xy=(1.0, 0.0), frame_period=1 / 30, matcher=MATCHER)
    step = next(run_live(FolderSource(root), loop))
    assert step.heading == pytest.approx(0.0, abs=1e-9)
    assert step.plan.path_xy[0] == pytest.approx([0.0, 0.0])


def test_loop_drives_the_gpio_motors_and_stops_them_at_the_end(recording):
    root, calib = recording
    pins = MockFactory(pin_class=MockPWMPin)
    motors = MotorConfig(command_timeout_s=60.0)  # frames may take long on a loaded machine
    with GpioDrive(motors, pin_factory=pins) as drive:
        loop = LiveLoop(calib, LIVE, goal_xy=(1.0, 0.0), frame_period=0.1, matcher=MATCHER,
                        limits=motors.limits, drive=drive)
        seen, poses = [], []
        for step in run_live(FolderSource(root, fps=10.0), loop):
            seen.append((step.command.v, pins.pin(4).state, pins.pin(17).state))
            poses.append(step.pose)
        # From rest, the first frame counts one nominal period: the speed ramps by max_accel.
        assert seen[0][0] == pytest.approx(motors.limits.max_accel * 0.1)
        assert all(v > seen[0][0] for v, _, _ in seen[1:])
        assert seen[-1][1] > 0 and seen[-1][2] > 0  # both wheels forward
        np.testing.assert_array_equal(poses[0], np.zeros(3))
        # Dead reckoning: the speed ramps from rest to the first command at max_accel over the
        # 0.1 s to the next frame (it is reachable in that time): half of it, on average.
        np.testing.assert_allclose(poses[1], [seen[0][0] / 2 * 0.1, 0.0, 0.0], atol=1e-12)
        assert poses[-1][0] > poses[1][0]
        assert pins.pin(4).state == 0 and pins.pin(17).state == 0  # stopped when it ended


class ReplayedPoses:
    """A pose source that gives frame i the i-th recorded pose."""

    def __init__(self, poses):
        self.poses = poses

    def pose(self, frame, stereo=None):
        return self.poses[frame.index]


def test_live_loop_on_a_recorded_episode_sends_the_stereo_agents_commands(tmp_path):
    """One loop: the frames of a simulated episode, written to a folder and replayed through
    FolderSource and LiveLoop with the episode's poses, give the stereo agent's (v, ω) bit for
    bit (same calibration, mount, grid, navigator and follower settings). A box 1 m ahead makes
    the agent steer round it as its map grows, so the commands depend on the frames' maps."""
    env = StereoNavEnv("box-1m-v0", width=160, height=120, randomize=False)
    obs, _ = env.reset(seed=0)
    task = env.task
    agent = StereoAgent(task)
    sim_commands, poses = [], []
    for k in range(30):
        write_image(tmp_path / "left" / f"{k:06d}.png", obs["left"])
        write_image(tmp_path / "right" / f"{k:06d}.png", obs["right"])
        action = agent.act(obs)
        sim_commands.append((agent.trace.command.v, agent.trace.command.omega))
        poses.append(agent.trace.pose)
        obs, _, terminated, truncated, _ = env.step(action)
        assert not (terminated or truncated)
    env.close()
    assert env.driven[-1][0] > 0.3 and agent.trace.replans >= 1  # it drove, and planned
    assert max(abs(w) for _, w in sim_commands) > 0.1  # round the box

    cfg = LiveConfig(camera=task.scenario.agv.camera,
                     **{**dict(agent_config(task)), "pose": PoseConfig(source="commands")})
    # the Pi's live config runs the scenario's agent (its poses replayed: the Pi has no truth)
    assert cfg.resolve() == agent.config.model_copy(update={"pose": cfg.pose})
    drive = RecordingDrive()
    loop = LiveLoop(agent.calibration, cfg, task.goal_xy, frame_period=task.control_dt,
                    limits=task.limits, drive=drive,
                    pose_source=ReplayedPoses(poses), grid=task.truth_map.grid)
    with FolderSource(tmp_path, fps=1 / task.control_dt) as source:
        steps = list(run_live(source, loop))
    assert len(steps) == 30 and drive.stopped
    assert np.array_equal(np.array(drive.commands), np.array(sim_commands))
    assert np.array_equal(steps[-1].occupancy.occupied, agent.trace.occupancy.occupied)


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


def test_live_pose_visual_odometry_runs_the_simulators_vo_on_the_stacks_output(recording):
    """live.pose: visual_odometry builds the VO of planning.odometry on the stack's own
    rectified frames. The recording's four walls have unrelated textures: nothing tracks from
    one to the next, so every later frame's motion is the fallback's (dead reckoning of a robot
    without a drive: none)."""
    from planning.odometry import VisualOdometry

    root, calib = recording
    cfg = LIVE.model_copy(update={"pose": PoseConfig(source="visual_odometry")})
    loop = LiveLoop(calib, cfg, goal_xy=(1.0, 0.0), frame_period=1 / 30, matcher=MATCHER)
    assert isinstance(loop.pose_source, VisualOdometry)
    with FolderSource(root) as src:
        steps = list(run_live(src, loop))
    assert len(steps) == 4 and loop.pose_source.fallbacks == 3
    for s in steps:
        np.testing.assert_allclose(s.pose, np.zeros(3), atol=1e-3)
