"""The gymnasium environment: API conformance, physics against commands, termination, seeding."""

import math
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import sim.envs.registration
from sim.envs.env import StereoNavEnv, robot_radius, velocity_action
from sim.envs.reward import reward_terms
from sim.envs.wrappers import DiscreteActions
from sim.scenario.schema import RewardConfig, ScenarioSpec
from stereo.config import parse_config
from stereo.errors import ConfigError

SMALL = {"rig": {"resolution": [64, 48]}}


def scenario(**fields) -> ScenarioSpec:
    data = {"world": {"bounds": [-1.0, 6.0, -3.0, 3.0]}, "goal": {"x": 5.0, "y": 2.0}, **SMALL}
    data.update(fields)
    return parse_config(ScenarioSpec, data, "test scenario")


def test_check_env_passes_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env = gym.make(sim.envs.registration.ENV_ID, scenario="box-2m-v0", width=64, height=48,
                       truth=True, render_mode="rgb_array")
        check_env(env.unwrapped)
        env.close()


def test_made_by_id_and_module_prefixed_id():
    env = gym.make("sim.envs.registration:stereonav/StereoNav-v0", scenario="empty-room-v0",
                   width=64, height=48)
    obs, _ = env.reset(seed=1)
    assert set(obs) == {"left", "right", "pose", "goal", "wheel_ticks"}
    assert obs["left"].shape == (48, 64, 3) and obs["left"].dtype == np.uint8
    assert isinstance(env.unwrapped, StereoNavEnv)
    env.close()


def integrate_commands(commands, limits, dt, ts):
    """Unicycle integration of the acceleration-limited set-point the AGV's controller follows."""
    x = y = th = sv = sw = 0.0
    poses = []
    for v, w in commands:
        for _ in range(round(dt / ts)):
            sv += float(np.clip(v - sv, -limits.max_accel * ts, limits.max_accel * ts))
            sw += float(np.clip(w - sw, -limits.max_alpha * ts, limits.max_alpha * ts))
            x += sv * math.cos(th) * ts
            y += sv * math.sin(th) * ts
            th += sw * ts
        poses.append((x, y, th))
    return np.array(poses)


def test_scripted_commands_drive_the_expected_path():
    """Ahead, turn on the spot, ahead, arc: physics follows the commanded (v, ω)."""
    spec = scenario()
    env = StereoNavEnv(spec, actions="si")
    env.reset(seed=0)
    commands = [(0.3, 0.0)] * 30 + [(0.0, 1.0)] * 16 + [(0.3, 0.0)] * 20 + [(0.2, 0.5)] * 20
    poses = []
    for v, w in commands:
        _, _, terminated, truncated, _ = env.step(np.array([v, w], np.float32))
        assert not (terminated or truncated)
        poses.append(env.pose.copy())
    expected = integrate_commands(commands, env.limits, env.control_dt, spec.world.timestep)
    poses = np.array(poses)
    travelled = np.cumsum(np.abs([v for v, _ in commands])) * env.control_dt
    position_error = np.hypot(*(poses[:, :2] - expected[:, :2]).T)
    assert (position_error <= 0.02 + 0.02 * travelled).all(), position_error.max()
    heading_error = np.abs(np.angle(np.exp(1j * (poses[:, 2] - expected[:, 2]))))
    assert heading_error.max() < 0.05
    env.close()


def test_actions_are_fractions_of_the_limits():
    env = StereoNavEnv(scenario())
    assert env.action_space.low.tolist() == [-1, -1] and env.action_space.high.tolist() == [1, 1]
    lim = env.limits
    a = velocity_action(lim.max_v / 2, -lim.max_omega, env.action_space, lim)
    np.testing.assert_allclose(a, [0.5, -1.0])
    si = StereoNavEnv(scenario(), actions="si")
    np.testing.assert_allclose(si.action_space.high, [lim.max_v, lim.max_omega])
    np.testing.assert_allclose(velocity_action(0.1, 0.2, si.action_space, lim), [0.1, 0.2])


def test_collision_terminates_and_names_the_obstacle():
    spec = scenario(obstacles=[{"type": "box", "name": "crate", "pose": {"x": 1.0, "y": 0.0},
                                "size": [0.3, 1.0, 0.5]}], goal={"x": 4.0, "y": 0.0})
    env = StereoNavEnv(spec)
    env.reset(seed=0)
    for _ in range(60):
        _, reward, terminated, truncated, info = env.step(np.array([1.0, 0.0], np.float32))
        if terminated:
            break
    assert terminated and not truncated
    assert info["collided"] and info["collision_with"] == "crate" and not info["success"]
    x, y = info["collision_xy"]
    assert x == pytest.approx(0.85, abs=0.03) and abs(y) < 0.2  # the crate's front face
    assert info["reward_collision"] == spec.reward.collision
    assert reward == pytest.approx(sum(v for k, v in info.items() if k.startswith("reward_")))
    assert env.collision.what == "crate" and not env.collision.moving
    assert not info["collision_moving"]
    # The episode ends as the chassis' front touches the crate's face, not after.
    front = env.pose[0] + spec.agv.chassis_x + spec.agv.footprint[0] / 2
    assert front == pytest.approx(0.85, abs=0.02)
    assert robot_radius(spec.agv) >= spec.agv.footprint[0] / 2 + abs(spec.agv.chassis_x)
    env.close()


def test_goal_terminates_with_success_and_time_limit_truncates():
    spec = scenario(goal={"x": 0.6, "y": 0.0}, reward={"goal": 5.0, "time": -1.0})
    env = StereoNavEnv(spec)
    env.reset(seed=0)
    total = 0.0
    for _ in range(40):
        _, reward, terminated, _, info = env.step(np.array([1.0, 0.0], np.float32))
        total += reward
        if terminated:
            break
    assert terminated and info["success"] and not info["collided"]
    assert info["distance_to_goal"] <= spec.episode.goal_tolerance
    assert info["reward_goal"] == 5.0
    # Progress terms add up to the distance gained, time terms to the time spent.
    assert total == pytest.approx(1.0 * (0.6 - info["distance_to_goal"]) - info["sim_time"] + 5.0)
    short = StereoNavEnv(scenario(episode={"time_limit": 0.5}))
    short.reset(seed=0)
    flags = [short.step(np.zeros(2, np.float32))[2:4] for _ in range(5)]
    assert flags[-1] == (False, True) and all(f == (False, False) for f in flags[:-1])
    env.close()
    short.close()


def test_same_seed_same_episode_and_variants_follow_the_seed():
    def run(seed):
        env = StereoNavEnv("box-2m-v0", width=64, height=48)
        obs, _ = env.reset(seed=seed)
        seq = [obs]
        rng = np.random.default_rng(7)
        for _ in range(5):
            seq.append(env.step(rng.uniform(-1, 1, 2).astype(np.float32))[0])
        spec = env.scenario
        env.close()
        return seq, spec

    a, spec_a = run(3)
    b, spec_b = run(3)
    c, spec_c = run(4)
    for oa, ob in zip(a, b, strict=True):
        for k in oa:
            assert np.array_equal(oa[k], ob[k]), k
    assert spec_a == spec_b
    assert spec_c.obstacles[0].pose != spec_a.obstacles[0].pose  # another sampled variant
    assert not np.array_equal(a[0]["left"], c[0]["left"])


def test_truth_observation_and_render():
    env = StereoNavEnv("box-2m-v0", width=64, height=48, truth=True, render_mode="rgb_array",
                       randomize=False)
    obs, _ = env.reset(seed=0)
    assert obs["depth"].dtype == np.float32 and obs["depth"].shape == (48, 64)
    assert (obs["depth"] >= 0).all() and np.isfinite(obs["depth"]).all()
    centre = obs["depth"][24, 32]
    assert centre == pytest.approx(2.0, abs=0.05)  # the box's front face, 2 m ahead
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert env.task.truth_map.occupied.any()
    assert (img == (255, 150, 0)).all(axis=2).any()  # the robot is drawn
    env.close()


def test_discrete_wrapper():
    env = DiscreteActions(StereoNavEnv(scenario()))
    assert env.action_space == gym.spaces.Discrete(6)
    np.testing.assert_allclose(env.action(1), [1.0, 0.0])
    env.reset(seed=0)
    for _ in range(10):
        env.step(1)
    assert env.unwrapped.pose[0] > 0.3
    env.close()
    with pytest.raises(ValueError):
        DiscreteActions(StereoNavEnv(scenario()), actions=[(2.0, 0.0)])


def test_reward_terms_and_config_errors():
    cfg = RewardConfig(progress=2.0, time=-0.5, collision=-3.0, goal=1.0)
    terms = reward_terms(cfg, distance_before=2.0, distance_after=1.5, dt=0.2, collided=True,
                         reached=False)
    assert terms == {"reward_progress": 1.0, "reward_time": -0.1, "reward_collision": -3.0,
                     "reward_goal": 0.0}
    with pytest.raises(ConfigError, match=r"reward\.time"):
        scenario(reward={"time": 0.5})
    with pytest.raises(ConfigError, match="goal"):
        StereoNavEnv(parse_config(ScenarioSpec, SMALL))
