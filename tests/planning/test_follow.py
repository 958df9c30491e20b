"""Pure pursuit on a simulated unicycle: reaches the goal, respects every limit, stops safely."""

import numpy as np
import pytest

from planning.drive import DriveLimits
from planning.follow import FollowerConfig, PurePursuit

LIMITS = DriveLimits(max_v=0.5, max_omega=1.5, max_accel=1.0, max_alpha=3.0)


def step(pose, v, omega, dt):
    x, y, yaw = pose
    return np.array([x + v * np.cos(yaw) * dt, y + v * np.sin(yaw) * dt, yaw + omega * dt])


def cross_track(p, path):
    a, b = path[:-1], path[1:]
    t = np.clip(((p - a) * (b - a)).sum(1) / ((b - a) ** 2).sum(1), 0, 1)
    return np.hypot(*(a + t[:, None] * (b - a) - p).T).min()


@pytest.mark.parametrize("start_yaw", [0.0, np.pi / 2, np.pi])
def test_follows_an_l_shaped_path_within_limits(start_yaw):
    path = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.5]])
    f = PurePursuit(LIMITS, FollowerConfig(lookahead=0.3))
    pose, dt = np.array([0.0, 0.0, start_yaw]), 0.05
    cmds, errors = [], []
    for _ in range(400):
        cmd = f.command(pose, path, dt)
        cmds.append((cmd.v, cmd.omega))
        if cmd.status == "reached" and abs(cmd.v) < 1e-9 and abs(cmd.omega) < 1e-9:
            break
        pose = step(pose, cmd.v, cmd.omega, dt)
        errors.append(cross_track(pose[:2], path))
    else:
        pytest.fail(f"goal not reached: pose {pose}")
    assert np.hypot(*(pose[:2] - path[-1])) <= 0.1
    c = np.array([(0.0, 0.0), *cmds])
    assert np.all(np.abs(c[:, 0]) <= LIMITS.max_v + 1e-12)
    assert np.all(np.abs(c[:, 1]) <= LIMITS.max_omega + 1e-12)
    assert np.all(np.abs(np.diff(c[:, 0])) <= LIMITS.max_accel * dt + 1e-12)
    assert np.all(np.abs(np.diff(c[:, 1])) <= LIMITS.max_alpha * dt + 1e-12)
    assert (c[:, 0] >= -1e-12).all()  # never reverses
    assert max(errors) < 0.3


def test_no_path_brakes_to_a_stop_at_the_acceleration_limit():
    f = PurePursuit(LIMITS)
    f.reset(v=0.5, omega=1.0)
    vs = []
    for _ in range(20):
        cmd = f.command(np.zeros(3), np.zeros((0, 2)), 0.1)
        assert cmd.status == "stopping"
        vs.append((cmd.v, cmd.omega))
    vs = np.array(vs)
    np.testing.assert_allclose(vs[:5, 0], [0.4, 0.3, 0.2, 0.1, 0.0], atol=1e-12)
    assert (vs[5:] == 0).all() and vs[3, 1] == 0.0


def test_turns_in_place_towards_a_goal_behind():
    f = PurePursuit(LIMITS)
    cmd = f.command(np.array([0.0, 0.0, 0.0]), np.array([[0.0, 0.0], [-2.0, 0.1]]), 1.0)
    assert cmd.status == "turning" and cmd.v == 0.0 and cmd.omega > 0
