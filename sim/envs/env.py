"""The closed loop as a Gymnasium environment: ``stereonav/StereoNav-v0``.

::

    import gymnasium, sim.envs.env
    env = gymnasium.make("stereonav/StereoNav-v0", scenario="box-2m-v0", truth=True)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Each step applies an action for the scenario's ``episode.control_dt`` of simulated time (MuJoCo
physics, the AGV's wheels driven by its controller, :mod:`sim.world.agv`), then renders the
stereo pair.

Observation (``Dict``): ``left``, ``right`` (H, W, 3) uint8 RGB as the cameras deliver them
(lens model applied, not rectified); ``pose`` (x, y, yaw) float32 in m, rad (world frame REP-103,
yaw in [-π, π]); ``goal`` (x, y) float32 m; ``wheel_ticks`` (left, right) int64, the wheel
encoders' cumulative counts since reset (:mod:`sim.world.encoders`, under the error model of
the scenario's ``agent.pose.wheels``, seeded by the episode's seed). With ``truth=True`` also
``depth`` (H, W) float32 m (z-depth of the rectified left camera) and ``disparity`` (H, W)
float32 px, both 0 where there is no surface (a Box cannot hold NaN).

Action (``Box``, float32): (v, ω) as fractions of the AGV's limits in [-1, 1]² (the default,
``actions="normalized"``: v = a₀·max_v, ω = a₁·max_omega), or in SI units within the limits
(``actions="si"``: m/s, rad/s). :func:`velocity_action` converts (v, ω) to an action.

Reward: :mod:`sim.envs.reward` (terms configurable under the scenario's ``reward:``; ``info``
carries
each term). Termination: the robot's origin within ``episode.goal_tolerance`` of the goal
(success), or a MuJoCo contact between an AGV geom and a wall or obstacle geom (collision), or
the robot leaving the world; ``info["collision_moving"]`` tells a moving obstacle from a static
one. Truncation: ``episode.time_limit`` s of simulated time.

Seeding: ``reset(seed=s)`` builds the episode's world from ``s``: a scenario with ``variants``
is sampled with :func:`sim.scenario.loading.sample_variant` (obstacles, lighting...; unless the
env is
made with ``randomize=False``), one without gets ``seed = s`` (textures and sensor noise); the
same seed gives the same episode bit for bit.
``reset()`` without a seed draws the next episode's seed from the env's generator; the very
first reset without a seed uses the scenario's own ``seed``.

``render_mode="rgb_array"``: a top-down picture (:mod:`sim.envs.overhead`) of the true map (and
the moving obstacles where they are), the robot,
its driven path, the goal and — when an agent sets them with :meth:`StereoNavEnv.set_overlay` —
its planned path and estimated map.

Moving obstacles (scenario obstacles with a ``path``, :class:`sim.scenario.schema.ObstaclePath`):
``info["obstacle_poses"]`` holds each one's true pose (x, y, yaw) at every step (the MuJoCo
body's, :meth:`sim.world.rig.SimStereoRig.obstacle_poses`), ``info["clearance_moving"]`` the
robot disc's distance to the nearest of them (``min_clearance_moving`` over the episode; +inf
without any). They are not on the true map (``task.truth_map``: walls and static obstacles).

The scenario and episode facts an agent needs (goal, limits, camera mount, true calibration,
true map) are in :attr:`StereoNavEnv.task` after reset.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass
from typing import Any, ClassVar, Literal

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from planning.drive import DriveLimits
from planning.grid import OccupancyMap
from sim.envs.overhead import draw_overhead
from sim.envs.reward import reward_terms
from sim.scenario.footprints import (
    footprint_clearance,
    footprints,
    rasterize,
    robot_footprints,
    robot_radius,
)
from sim.scenario.loading import load_scenario, sample_variant
from sim.scenario.schema import RewardConfig, ScenarioSpec
from sim.world.encoders import SimEncoders
from sim.world.mj import load_mujoco
from stereo.errors import ConfigError
from stereo.frame import StereoFrame
from stereo.stereo_calibration import StereoCalibration

#: Resolution of the ground-truth map the env scores and draws with, m.
MAP_RESOLUTION = 0.05
#: How far (m) beyond the walls' outer faces the robot may go before the episode ends.
WORLD_MARGIN = 0.5


def velocity_action(v: float, omega: float, action_space: spaces.Box,
                    limits: DriveLimits) -> np.ndarray:
    """The action (in ``action_space``'s units) that commands (v, ω) in m/s, rad/s, clipped."""
    si = np.array([v, omega], np.float64)
    scale = np.array([limits.max_v, limits.max_omega])
    action = si if np.allclose(action_space.high, scale) else si / scale
    return np.clip(action, action_space.low, action_space.high).astype(action_space.dtype)


@dataclass(frozen=True)
class Task:
    """What an agent may know about an episode before it starts.

    scenario: the episode's concrete scenario (variant sampled, seed set). goal_xy: (2,) m;
    goal_tolerance: m; limits: the drive's limits; control_dt: s per step; robot_radius: m
    (:func:`robot_radius`); calibration: the rig's true calibration (the cameras sit at
    ``scenario.agv.camera``, :class:`planning.mount.CameraMount`); truth_map: the true
    obstacle map (cells any part of a wall or obstacle covers); action_space: the env's, for
    :func:`velocity_action`.
    """

    scenario: ScenarioSpec
    goal_xy: np.ndarray
    goal_tolerance: float
    limits: DriveLimits
    control_dt: float
    robot_radius: float
    calibration: StereoCalibration
    truth_map: OccupancyMap
    action_space: spaces.Box


@dataclass(frozen=True)
class Collision:
    """The first contact between the AGV and the world. what: name of the wall or obstacle geom
    (``geom<id>`` when unnamed); where: (x, y) of the contact point, m; t: simulated time, s;
    moving: the obstacle was a moving one (a scripted mocap body), not a wall or a static
    obstacle."""

    what: str
    where: tuple[float, float]
    t: float
    moving: bool = False


class StereoNavEnv(gym.Env):
    """A scenario's world as a Gymnasium environment (see the module docstring).

    scenario: a registry id, a path to a scenario file, or a :class:`ScenarioSpec`.
    render_mode: None or ``"rgb_array"``. truth: add ``depth`` and ``disparity`` to observations.
    width, height: image size (default: the scenario's ``rig.resolution``; the field of view is
    kept). actions: ``"normalized"`` or ``"si"`` (see the module docstring). randomize: sample
    the scenario's ``variants`` at every reset (False: the file as written, seeded).
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario: str | os.PathLike[str] | ScenarioSpec, *,
                 render_mode: str | None = None, truth: bool = False,
                 width: int | None = None, height: int | None = None,
                 actions: Literal["normalized", "si"] = "normalized",
                 randomize: bool = True) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if actions not in ("normalized", "si"):
            raise ValueError(f"actions must be 'normalized' or 'si', got {actions!r}")
        spec = scenario if isinstance(scenario, ScenarioSpec) else load_scenario(scenario)
        if spec.goal is None:
            raise ConfigError(f"scenario {spec.name or '<unnamed>'}: goal: an episode needs a "
                              f"goal (x, y)")
        self.base_scenario = spec
        self.randomize = bool(randomize)
        self.render_mode = render_mode
        self.with_truth = bool(truth)
        w, h = int(width or spec.rig.resolution[0]), int(height or spec.rig.resolution[1])
        self.image_size = (w, h)
        self.limits = spec.agv.limits
        self.reward_config: RewardConfig = spec.reward
        ep = spec.episode
        self.control_dt = ep.control_dt
        self.metadata = {**self.metadata, "render_fps": 1.0 / ep.control_dt}

        x0, x1, y0, y1 = spec.world.bounds
        pad = (spec.walls.thickness if spec.walls.enabled else 0.0) + WORLD_MARGIN
        self._world_box = (x0 - pad, x1 + pad, y0 - pad, y1 + pad)
        lo_xy = np.array([x0 - pad, y0 - pad], np.float32)
        hi_xy = np.array([x1 + pad, y1 + pad], np.float32)
        obs = {
            "left": spaces.Box(0, 255, (h, w, 3), np.uint8),
            "right": spaces.Box(0, 255, (h, w, 3), np.uint8),
            "pose": spaces.Box(np.append(lo_xy, -np.pi).astype(np.float32),
                               np.append(hi_xy, np.pi).astype(np.float32), dtype=np.float32),
            "goal": spaces.Box(lo_xy, hi_xy, dtype=np.float32),
            "wheel_ticks": spaces.Box(-2**62, 2**62, (2,), np.int64),
        }
        if self.with_truth:
            focal = spec.rig.camera_matrix(w, h)[0, 0]
            obs["depth"] = spaces.Box(0.0, spec.rig.far, (h, w), np.float32)
            obs["disparity"] = spaces.Box(0.0, float(focal * spec.rig.baseline / spec.rig.near)
                                          * 2.0, (h, w), np.float32)
        self.observation_space = spaces.Dict(obs)
        if actions == "normalized":
            self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)
        else:
            hi = np.array([self.limits.max_v, self.limits.max_omega], np.float32)
            self.action_space = spaces.Box(-hi, hi, dtype=np.float32)
        self._action_scale = np.array([self.limits.max_v, self.limits.max_omega]) / \
            self.action_space.high.astype(np.float64)

        self._rig = None
        self._rig_spec: ScenarioSpec | None = None
        self._map_cache: dict[str, Any] = {}
        self.scenario: ScenarioSpec | None = None
        self.task: Task | None = None
        self.frame: StereoFrame | None = None
        self.collision: Collision | None = None
        self.timings: dict[str, float] = {}
        self.driven: list[np.ndarray] = []
        self._overlay: dict[str, Any] = {}
        self._encoders: SimEncoders | None = None
        self._steps = 0
        self._path_length = 0.0
        self._min_clearance = math.inf
        self._min_clearance_moving = math.inf

    # ------------------------------------------------------------------ episode world
    def _episode_spec(self, seed: int) -> ScenarioSpec:
        base = self.base_scenario
        if base.variants and self.randomize:
            return sample_variant(base, seed)
        return base.model_copy(update={"seed": int(seed)})

    def _build(self, spec: ScenarioSpec) -> None:
        from sim.world.rig import SimStereoRig

        if self._rig is not None and self._rig_spec == spec:
            return
        self.close()
        self._rig = SimStereoRig(spec, truth=self.with_truth, width=self.image_size[0],
                                 height=self.image_size[1])
        self._rig_spec = spec
        model = self._rig.model
        self._is_obstacle = np.zeros(model.ngeom, bool)
        self._is_obstacle[list(self._rig.scene.obstacle_geoms)] = True
        self._is_moving = np.zeros(model.ngeom, bool)
        self._is_moving[[m.geom for m in self._rig.scene.moving]] = True
        self._is_obstacle |= self._is_moving
        self._is_agv = np.zeros(model.ngeom, bool)
        self._is_agv[list(self._rig.scene.agv_geoms)] = True
        truth_map = self._truth_map(spec)
        self._static_footprints = footprints(spec)
        ep = spec.episode
        self.task = Task(
            scenario=spec, goal_xy=np.array([spec.goal.x, spec.goal.y]),
            goal_tolerance=ep.goal_tolerance, limits=self.limits, control_dt=ep.control_dt,
            robot_radius=robot_radius(spec.agv),
            calibration=self._rig.calibration, truth_map=truth_map,
            action_space=self.action_space)

    def _truth_map(self, spec: ScenarioSpec) -> OccupancyMap:
        from sim.world.truth_map import truth_occupancy

        key = spec.model_dump_json(include={"world", "walls", "obstacles", "agv"})
        if self._map_cache.get("key") != key:
            occupied, grid = truth_occupancy(spec, MAP_RESOLUTION)
            self._map_cache = {"key": key, "map": OccupancyMap(
                grid, occupied, np.zeros(grid.shape, bool))}
        return self._map_cache["map"]

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode (``options`` is accepted and unused)."""
        if seed is None and self._np_random is None:
            seed = self.base_scenario.seed
        super().reset(seed=seed)
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(2**31))
        spec = self._episode_spec(episode_seed)
        t0 = time.perf_counter()
        self._build(spec)
        self._rig.reset()
        self._encoders = SimEncoders(self._rig.agv, spec.agent.pose.wheels, episode_seed)
        self.scenario = spec
        self.collision = None
        self._overlay = {}
        self._steps = 0
        self._path_length = 0.0
        pose = self._rig.agv.pose
        self.driven = [pose[:2].copy()]
        self._min_clearance = self._clearance(pose)
        self._min_clearance_moving = self._clearance_moving(pose)
        self._distance = self._goal_distance(pose)
        t1 = time.perf_counter()
        self.frame = self._rig.read()
        self.timings = {"physics": t1 - t0, "render": time.perf_counter() - t1}
        return self._observation(), self._info(pose, terms=None, reached=False)

    def step(self, action):
        if self._rig is None:
            raise RuntimeError("call reset() before step()")
        rig = self._rig
        a = np.clip(np.asarray(action, np.float64).reshape(2), self.action_space.low,
                    self.action_space.high)
        v, omega = a * self._action_scale
        t0 = time.perf_counter()
        rig.agv.command(float(v), float(omega))
        for _ in range(max(1, round(self.control_dt / rig.timestep))):
            rig.step(rig.timestep)
            if self.collision is None and rig.data.ncon:
                self.collision = self._contact()
            if self.collision is not None:
                break
        pose = rig.agv.pose
        self._encoders.update()
        t1 = time.perf_counter()
        self.frame = rig.read()
        self.timings = {"physics": t1 - t0, "render": time.perf_counter() - t1}

        self._steps += 1
        self._path_length += float(np.hypot(*(pose[:2] - self.driven[-1])))
        self.driven.append(pose[:2].copy())
        self._min_clearance = min(self._min_clearance, self._clearance(pose))
        self._min_clearance_moving = min(self._min_clearance_moving,
                                         self._clearance_moving(pose))
        distance = self._goal_distance(pose)
        collided = self.collision is not None
        reached = not collided and distance <= self.task.goal_tolerance
        x, y = pose[:2]
        x0, x1, y0, y1 = self._world_box
        left_world = not (x0 <= x <= x1 and y0 <= y <= y1)
        terms = reward_terms(self.reward_config, distance_before=self._distance,
                             distance_after=distance, dt=self.control_dt, collided=collided,
                             reached=reached)
        self._distance = distance
        terminated = bool(collided or reached or left_world)
        truncated = bool(not terminated and rig.time >= self.task.scenario.episode.time_limit
                         - 1e-9)
        info = self._info(pose, terms=terms, reached=reached)
        info["left_world"] = bool(left_world)
        return self._observation(), float(sum(terms.values())), terminated, truncated, info

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self.task is None:
            return None
        truth = self.task.truth_map
        if self._rig.scene.moving:  # the moving obstacles where they are now, as obstacles
            moving = rasterize(footprints(self.task.scenario, t=self._rig.time, static=False),
                               truth.grid)
            truth = OccupancyMap(truth.grid, truth.occupied | moving, truth.unknown)
        return draw_overhead(
            truth, pose=self._rig.agv.pose, robot_radius=self.task.robot_radius,
            goal_xy=self.task.goal_xy, goal_tolerance=self.task.goal_tolerance,
            driven_xy=np.asarray(self.driven), planned_xy=self._overlay.get("planned_xy"),
            estimate=self._overlay.get("estimate"))

    def close(self) -> None:
        if self._rig is not None:
            self._rig.close()
            self._rig = None
            self._rig_spec = None

    # ------------------------------------------------------------------ helpers
    def set_overlay(self, *, planned_xy: np.ndarray | None = None,
                    estimate: OccupancyMap | None = None) -> None:
        """What :meth:`render` draws besides the truth: an agent's planned path ((N, 2) m) and
        its estimated map (on any grid; drawn when it matches the true map's grid)."""
        if estimate is not None and estimate.grid != self.task.truth_map.grid:
            estimate = None
        self._overlay = {"planned_xy": planned_xy, "estimate": estimate}

    @property
    def rig(self):
        """The episode's :class:`sim.world.rig.SimStereoRig` (MuJoCo model and data, the AGV)."""
        return self._rig

    @property
    def pose(self) -> np.ndarray:
        """(3,) float64 true robot pose (x, y, yaw), m and rad."""
        return self._rig.agv.pose

    @property
    def sim_time(self) -> float:
        """Simulated seconds since reset."""
        return self._rig.time

    @property
    def steps(self) -> int:
        """Steps since reset."""
        return self._steps

    def _goal_distance(self, pose: np.ndarray) -> float:
        return float(np.hypot(*(pose[:2] - self.task.goal_xy)))

    def _clearance(self, pose: np.ndarray) -> float:
        """The gap between the robot's chassis and wheels and the nearest wall or static
        obstacle now, m (0: touching)."""
        return footprint_clearance(robot_footprints(self.task.scenario.agv, pose),
                                   self._static_footprints)

    def _clearance_moving(self, pose: np.ndarray) -> float:
        """The same gap to the nearest moving obstacle now, m (+inf: none)."""
        spec = self.task.scenario
        return footprint_clearance(robot_footprints(spec.agv, pose),
                                   footprints(spec, t=self._rig.time, static=False))

    def _contact(self) -> Collision | None:
        """The first AGV-to-world contact of the current physics state, or None."""
        data = self._rig.data
        n = data.ncon
        geoms = np.asarray(data.contact.geom[:n], np.int64).reshape(n, 2)
        dist = np.asarray(data.contact.dist[:n])
        g1, g2 = geoms[:, 0], geoms[:, 1]
        hit = ((self._is_agv[g1] & self._is_obstacle[g2]) | (self._is_agv[g2] &
                                                             self._is_obstacle[g1])) & (dist <= 0)
        if not hit.any():
            return None
        i = int(np.flatnonzero(hit)[0])
        other = int(g2[i] if self._is_obstacle[g2[i]] else g1[i])
        mj = load_mujoco()
        name = mj.mj_id2name(self._rig.model, mj.mjtObj.mjOBJ_GEOM, other) or f"geom{other}"
        x, y = (float(v) for v in data.contact.pos[i][:2])
        return Collision(what=name, where=(x, y), t=float(data.time),
                         moving=bool(self._is_moving[other]))

    def _observation(self) -> dict[str, np.ndarray]:
        f = self.frame
        pose = self._rig.agv.pose
        yaw = math.atan2(math.sin(pose[2]), math.cos(pose[2]))
        obs = {
            "left": f.left.copy(),
            "right": f.right.copy(),
            "pose": np.array([pose[0], pose[1], yaw], np.float32),
            "goal": self.task.goal_xy.astype(np.float32),
            "wheel_ticks": self._encoders.ticks,
        }
        if self.with_truth:
            obs["depth"] = np.nan_to_num(f.truth.depth, nan=0.0, posinf=0.0).astype(np.float32)
            obs["disparity"] = np.nan_to_num(f.truth.disparity, nan=0.0,
                                             posinf=0.0).astype(np.float32)
        return obs

    def _info(self, pose: np.ndarray, *, terms: dict[str, float] | None,
              reached: bool) -> dict[str, Any]:
        c = self.collision
        terms = terms or dict.fromkeys(("reward_progress", "reward_time", "reward_collision",
                                        "reward_goal"), 0.0)
        return {
            "sim_time": float(self._rig.time),
            "step": self._steps,
            "distance_to_goal": self._distance,
            "path_length": self._path_length,
            "clearance": self._clearance(pose),
            "min_clearance": self._min_clearance,
            "success": bool(reached),
            "collided": c is not None,
            "collision_with": c.what if c is not None else "",
            "collision_xy": c.where if c is not None else (),
            "collision_moving": c is not None and c.moving,
            "clearance_moving": self._clearance_moving(pose),
            "min_clearance_moving": self._min_clearance_moving,
            "obstacle_poses": self._rig.obstacle_poses(),
            "left_world": False,
            **terms,
        }
