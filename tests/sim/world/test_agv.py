"""The AGV: commanded (v, ω) move it through physics as a differential drive should."""

import math

import numpy as np
import pytest

from planning.drive import Drive
from sim.scenario.schema import ScenarioSpec
from sim.world.mj import load_mujoco
from sim.world.scene import build_scene
from stereo.config import parse_config


class World:
    """Physics only (no rendering): the scene, its data and the AGV."""

    def __init__(self, **fields):
        from sim.world.agv import SimAgv

        self.mj = load_mujoco()
        self.scene = build_scene(parse_config(ScenarioSpec, fields, "test"), size=(64, 48))
        self.data = self.mj.MjData(self.scene.model)
        self.agv = SimAgv(self.scene, self.data)
        self.agv.reset()
        self.mj.mj_forward(self.scene.model, self.data)
        self.ts = self.scene.model.opt.timestep

    def run(self, seconds: float, log=None) -> None:
        for _ in range(round(seconds / self.ts)):
            self.agv.apply(self.ts)
            self.mj.mj_step(self.scene.model, self.data)
            if log is not None:
                log.append((self.agv.setpoint, self.agv.pose.copy()))


def unicycle(setpoints, pose0, dt):
    """Integrate the set-points (v, ω) exactly as a unicycle would move (midpoint rule)."""
    x, y, th = pose0
    for v, w in setpoints:
        mid = th + w * dt / 2
        x, y, th = x + v * dt * math.cos(mid), y + v * dt * math.sin(mid), th + w * dt
    return np.array([x, y, th])


def test_agv_implements_the_drive_protocol():
    assert isinstance(World().agv, Drive)


@pytest.mark.parametrize(("v", "omega"), [(0.3, 0.0), (0.25, 0.6), (-0.2, 0.0), (0.0, 1.2),
                                          (0.4, -0.9)])
def test_commanded_motion_matches_the_unicycle_model(v, omega):
    world = World(walls={"enabled": False}, world={"bounds": [-10, 10, -10, 10]},
                  start={"x": 0.5, "y": -0.2, "yaw": 0.4})
    world.agv.command(v, omega)
    log = []
    world.run(3.0, log)
    expected = unicycle([sp for sp, _ in log], (0.5, -0.2, 0.4), world.ts)
    pose = world.agv.pose
    travelled = abs(v) * 3.0
    assert np.hypot(*(pose[:2] - expected[:2])) < 0.01 + 0.01 * travelled
    assert abs(math.remainder(pose[2] - expected[2], 2 * math.pi)) < 0.01 + 0.01 * abs(omega) * 3
    mv, mw = world.agv.velocity
    assert mv == pytest.approx(v, abs=0.01) and mw == pytest.approx(omega, abs=0.02)


def test_acceleration_limits_shape_the_setpoint_and_stop_is_immediate():
    world = World(agv={"limits": {"max_v": 0.5, "max_accel": 1.0, "max_alpha": 2.0}})
    world.agv.command(2.0, 0.0)  # clipped to max_v
    assert world.agv.commanded == (0.5, 0.0)
    world.run(0.2)
    assert world.agv.setpoint[0] == pytest.approx(0.2, abs=world.ts)
    assert world.agv.velocity[0] < 0.21
    world.run(0.6)
    assert world.agv.velocity[0] == pytest.approx(0.5, abs=0.01)
    world.agv.command(0.5, 1.0)
    world.run(0.25)
    assert world.agv.setpoint[1] == pytest.approx(0.5, abs=2 * world.ts)
    world.agv.stop()
    assert world.agv.setpoint == (0.0, 0.0) and world.agv.commanded == (0.0, 0.0)
    world.run(0.3)
    v, w = world.agv.velocity
    assert abs(v) < 0.01 and abs(w) < 0.02


def test_the_robot_rests_level_on_wheels_and_caster():
    world = World()
    world.run(1.0)
    T = world.agv.T_world_robot
    assert abs(T[2, 3]) < 1e-3 and T[2, 2] > math.cos(0.01)  # on the floor, level
    np.testing.assert_allclose(world.agv.pose, [0, 0, 0], atol=1e-4)


def test_a_wall_stops_the_robot():
    world = World(world={"bounds": [-1.0, 1.0, -1.0, 1.0]})
    world.agv.command(0.5, 0.0)
    world.run(4.0)
    chassis_front = world.scene.spec.agv.chassis_x + world.scene.spec.agv.footprint[0] / 2
    assert world.agv.pose[0] + chassis_front == pytest.approx(1.0, abs=0.02)
    agv = set(world.scene.agv_geoms)
    walls = set(world.scene.obstacle_geoms)
    contacts = [tuple(world.data.contact[i].geom) for i in range(world.data.ncon)]
    assert any((a in agv and b in walls) or (b in agv and a in walls) for a, b in contacts)
