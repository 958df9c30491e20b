"""The simulated differential-drive AGV: (v, ω) commands -> wheel speeds -> motion by physics.

Wheel model (built by :mod:`sim.world.scene`): a chassis box on a free joint, two wheels of
radius r on
hinge joints (axis +y, ``wheel_base`` b apart) that touch the floor at one point in their
mid-plane (a sphere collision geom: an ideal thin wheel; the drawn cylinder does not collide)
with friction ``agv.friction``, and a frictionless ball caster that only carries load. Nothing
moves the robot but the wheels' contact forces, so slip, inertia and collisions are physical;
the contact's softness makes the effective rolling radius ~0.5 % smaller than r.

Controller model, applied before every physics step (:meth:`SimAgv.apply`):

1. The command (v, ω) is clipped to the drive limits (``max_v``, ``max_omega``).
2. A set-point follows it with a trapezoidal profile: |dv/dt| <= ``max_accel``,
   |dω/dt| <= ``max_alpha``.
3. Inverse kinematics: wheel angular velocities ``w_left = (v - ω b/2) / r``,
   ``w_right = (v + ω b/2) / r`` (rad/s, positive = rolling forward).
4. Each wheel's motor is a MuJoCo velocity servo: torque ``kv (w_set - w)`` with
   ``kv = motor_gain`` (N·m·s/rad), saturated at ``±motor_torque`` (N·m), driving the wheel plus
   the gearmotor's reflected rotor inertia ``motor_armature`` (kg·m²; it also keeps the servo's
   time constant, armature / kv = 3 ms, near the 4 ms physics step, so integration is stable).

Poses are reported in the world frame (REP-103): (x, y, yaw) of the robot frame, whose origin is
on the floor below the wheel axle's midpoint.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from planning.drive import DriveLimits
from sim.scenario.schema import Pose2D

if TYPE_CHECKING:
    import mujoco

    from sim.world.scene import Scene


def quat_yaw(q: np.ndarray) -> float:
    """Yaw (rad, about z) of a (w, x, y, z) quaternion."""
    w, x, y, z = (float(v) for v in q)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def _approach(current: float, target: float, step: float) -> float:
    return current + min(max(target - current, -step), step)


class SimAgv:
    """The AGV of a compiled scene; implements :class:`planning.drive.Drive`.

    scene: the compiled scenario; data: its MjData (shared with the rig).
    """

    def __init__(self, scene: Scene, data: mujoco.MjData) -> None:
        self.scene = scene
        self.data = data
        agv = scene.spec.agv
        self.limits: DriveLimits = agv.limits
        self.wheel_radius = agv.wheel_radius
        self.wheel_base = agv.wheel_base
        self._target = (0.0, 0.0)
        self._setpoint = (0.0, 0.0)

    # --- Drive protocol
    def command(self, v: float, omega: float) -> None:
        """Command forward speed v (m/s) and yaw rate omega (rad/s), clipped to the limits."""
        lim = self.limits
        self._target = (float(np.clip(v, -lim.max_v, lim.max_v)),
                        float(np.clip(omega, -lim.max_omega, lim.max_omega)))

    def stop(self) -> None:
        """Stop now: command and set-point zero, bypassing the acceleration limits."""
        self._target = self._setpoint = (0.0, 0.0)
        self._write_ctrl()

    # --- simulation
    @property
    def commanded(self) -> tuple[float, float]:
        """The (v, ω) command being followed."""
        return self._target

    @property
    def setpoint(self) -> tuple[float, float]:
        """The acceleration-limited (v, ω) the wheels are servoed to now."""
        return self._setpoint

    @setpoint.setter
    def setpoint(self, value: tuple[float, float]) -> None:
        self._setpoint = (float(value[0]), float(value[1]))
        self._write_ctrl()

    def apply(self, dt: float) -> None:
        """Advance the set-point by ``dt`` s and write the wheel speed targets to ``data.ctrl``."""
        lim = self.limits
        v = _approach(self._setpoint[0], self._target[0], lim.max_accel * dt)
        w = _approach(self._setpoint[1], self._target[1], lim.max_alpha * dt)
        self._setpoint = (v, w)
        self._write_ctrl()

    def wheel_targets(self, v: float, omega: float) -> tuple[float, float]:
        """(left, right) wheel angular velocities (rad/s) for (v, ω)."""
        half = omega * self.wheel_base / 2
        return (v - half) / self.wheel_radius, (v + half) / self.wheel_radius

    def _write_ctrl(self) -> None:
        left, right = self.wheel_targets(*self._setpoint)
        a_left, a_right = self.scene.wheel_actuators
        self.data.ctrl[a_left] = left
        self.data.ctrl[a_right] = right

    def reset(self, pose: Pose2D | None = None) -> None:
        """Place the robot at ``pose`` (default: the scenario's start), at rest, wheels stopped.

        Call ``mujoco.mj_forward`` afterwards (the rig's ``reset`` does).
        """
        pose = pose or self.scene.spec.start
        q = self.scene.free_qpos
        self.data.qpos[q:q + 3] = (pose.x, pose.y, 0.0)
        self.data.qpos[q + 3:q + 7] = (math.cos(pose.yaw / 2), 0.0, 0.0, math.sin(pose.yaw / 2))
        self.data.qvel[:] = 0.0
        self.stop()

    @property
    def pose(self) -> np.ndarray:
        """(3,) float64 (x, y, yaw) of the robot in the world frame, m and rad."""
        q = self.scene.free_qpos
        qpos = self.data.qpos
        return np.array([qpos[q], qpos[q + 1], quat_yaw(qpos[q + 3:q + 7])])

    @property
    def wheel_angles(self) -> np.ndarray:
        """(2,) float64 (left, right) wheel hinge angles, rad (positive = rolling forward; 0 at
        the rig's reset)."""
        return self.data.qpos[list(self.scene.wheel_qpos)].astype(np.float64)

    @property
    def T_world_robot(self) -> np.ndarray:
        """(4, 4) float64 pose of the robot frame (3-D, incl. any pitch/roll) in the world."""
        b = self.scene.agv_body
        T = np.eye(4)
        T[:3, :3] = self.data.xmat[b].reshape(3, 3)
        T[:3, 3] = self.data.xpos[b]
        return T

    @property
    def velocity(self) -> tuple[float, float]:
        """Measured (v, ω): forward speed along the robot's heading (m/s), yaw rate (rad/s)."""
        d = self.scene.free_qvel
        yaw = self.pose[2]
        v_world = self.data.qvel[d:d + 3]
        v = v_world[0] * math.cos(yaw) + v_world[1] * math.sin(yaw)
        # Free-joint angular velocity is in the body frame; its z is the yaw rate when level.
        return float(v), float(self.data.qvel[d + 5])
