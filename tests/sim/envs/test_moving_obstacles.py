"""Moving obstacles: their true poses follow the script and are the MuJoCo bodies' poses, a
collision with one is reported as moving (and scored apart from static ones), a path that leaves
the room is refused, and the oracle knows where they will be (deterministically)."""

import math

import numpy as np
import pytest

from sim.envs.env import StereoNavEnv
from sim.episodes.runner import run_episode
from sim.scenario.footprints import obstacle_xy
from sim.scenario.schema import ScenarioSpec
from stereo.config import parse_config
from stereo.errors import ConfigError

SMALL = {"rig": {"resolution": [64, 48]}}
PERSON = {"type": "cylinder", "name": "person", "radius": 0.25, "height": 1.7}


def scenario(obstacles, **fields) -> ScenarioSpec:
    data = {"world": {"bounds": [-1.0, 6.0, -3.0, 3.0]}, "goal": {"x": 5.0, "y": 0.0},
            "obstacles": obstacles, **SMALL, **fields}
    return parse_config(ScenarioSpec, data, "test scenario")


class Still:
    """An agent that stands still."""

    name = "still"

    def act(self, observation):
        return np.zeros(2, np.float32)


def test_true_poses_follow_the_script_and_are_the_bodies_poses():
    crossing = {**PERSON, "pose": {"x": 2.0, "y": -2.0},
                "path": {"waypoints": [[2.0, 2.0], [3.5, 2.0]], "speed": 0.5, "mode": "loop"}}
    cart = {"type": "box", "name": "cart", "pose": {"x": 4.0, "y": 1.0, "yaw": 0.3},
            "size": [0.4, 0.4, 0.8], "path": {"waypoints": [[4.0, -1.0]], "speed": 0.3}}
    spec = scenario([crossing, cart])
    env = StereoNavEnv(spec, width=64, height=48, render_mode="rgb_array")
    _, info = env.reset(seed=0)
    seen = [info["obstacle_poses"]]
    before = env.render()
    for _ in range(30):
        _, _, terminated, _, info = env.step(np.zeros(2, np.float32))
        assert not terminated
        seen.append(info["obstacle_poses"])
        data = env.rig.data
        for i, ob in enumerate(spec.obstacles):
            pose = info["obstacle_poses"][ob.name]
            np.testing.assert_allclose(pose[:2], obstacle_xy(ob, env.sim_time), atol=1e-9)
            assert pose[2] == pytest.approx(ob.pose.yaw, abs=1e-9)
            body = env.rig.scene.moving[i].geom
            np.testing.assert_allclose(data.geom_xpos[body][:2], pose[:2], atol=1e-9)
    # 3 s at 0.5 m/s: 1.5 m up the crossing; 0.9 m down for the cart
    assert seen[-1]["person"][:2] == pytest.approx((2.0, -0.5), abs=1e-6)
    assert seen[-1]["cart"][:2] == pytest.approx((4.0, 0.1), abs=1e-6)
    # the clearance to them: from the nearer one's (the person's) surface to the AGV's chassis
    # and wheels (boxes about the axle; plain geometry, the outline is sampled every 5 mm)
    agv, (x, y, yaw) = spec.agv, env.pose
    person = np.asarray(seen[-1]["person"][:2]) - (x, y)
    u, v = person @ np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    boxes = [(agv.chassis_x, 0.0, agv.footprint[0] / 2, agv.footprint[1] / 2)] + [
        (0.0, s * agv.wheel_base / 2, agv.wheel_radius, agv.wheel_width / 2) for s in (1, -1)]
    d = min(math.hypot(max(abs(u - cx) - a, 0.0), max(abs(v - cy) - b, 0.0))
            for cx, cy, a, b in boxes) - 0.25
    assert info["clearance_moving"] == pytest.approx(d, abs=3e-3)
    # the top-down picture draws them where they are now (the robot stood still)
    moved = np.any(env.render() != before, axis=2)
    assert moved.any()
    # not on the true map
    assert not env.task.truth_map.occupied[tuple(env.task.truth_map.grid.world_to_cell(
        np.array([2.0, -2.0])))]
    env.close()


def test_a_person_walking_into_the_robot_is_a_moving_collision():
    walker = {**PERSON, "pose": {"x": 2.0, "y": 0.0},
              "path": {"waypoints": [[-0.6, 0.0]], "speed": 0.5}}
    result = run_episode(scenario([walker]), Still(), seed=0, max_steps=60, width=64, height=48)
    assert result.termination == "collision"
    assert result.collision.what == "person" and result.collision.moving
    assert result.metrics["collision_moving"] == 1.0 and result.metrics["collision_static"] == 0.0
    # the robot disc met the person after (2 - 0.25 - front of the chassis) / 0.5 s
    assert result.collision.t == pytest.approx((2.0 - 0.25 - 0.10) / 0.5, abs=0.15)
    assert result.metrics["min_clearance_moving_m"] == pytest.approx(0.0, abs=0.01)  # touching


def test_driving_into_a_static_box_is_a_static_collision():
    box = {"type": "box", "name": "crate", "pose": {"x": 1.0, "y": 0.0}, "size": [0.3, 1.0, 0.5]}
    result = run_episode(scenario([box]), "oracle", seed=0, max_steps=1, width=64, height=48)
    assert result.metrics["collision_static"] == 0.0 and "min_clearance_moving_m" not in \
        result.metrics
    env = StereoNavEnv(scenario([box], goal={"x": 4.0, "y": 0.0}), width=64, height=48)
    env.reset(seed=0)
    for _ in range(60):
        _, _, terminated, _, info = env.step(np.array([1.0, 0.0], np.float32))
        if terminated:
            break
    assert info["collided"] and not info["collision_moving"] and not env.collision.moving
    env.close()


def test_the_oracle_lets_a_person_cross_its_route():
    """A person walks across the straight route; the oracle, which knows the script, reaches the
    goal without touching it."""
    walker = {**PERSON, "pose": {"x": 2.0, "y": -2.5},
              "path": {"waypoints": [[2.0, 2.5]], "speed": 0.4}}
    result = run_episode(scenario([walker]), "oracle", seed=0, width=64, height=48)
    assert result.success and result.metrics["collision"] == 0.0
    assert result.metrics["min_clearance_moving_m"] > 0.0
    # the same scenario and seed: the same episode, bit for bit
    again = run_episode(scenario([walker]), "oracle", seed=0, width=64, height=48)
    np.testing.assert_array_equal(again.driven_xy, result.driven_xy)


@pytest.mark.parametrize(("path", "where"), [
    ({"waypoints": [[9.0, 0.0]]}, r"obstacles.0.path.waypoints.0: the moving obstacle at \(9, 0\)"),
    ({"waypoints": [[2.0, 0.0], [2.0, 2.9]]}, r"obstacles.0.path.waypoints.1: .* leaves the room"),
])
def test_a_path_that_leaves_the_room_is_refused(path, where):
    with pytest.raises(ConfigError, match=where):
        scenario([{**PERSON, "pose": {"x": 2.0, "y": 0.0}, "path": path}])
