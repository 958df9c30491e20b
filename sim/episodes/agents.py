"""Agents that drive :class:`sim.envs.env.StereoNavEnv`: plain objects with ``act(observation) ->
action`` and ``reset()``.

- :class:`StereoAgent` is the real stack, one step per frame: rectify → disparity → point cloud
  (:class:`stereo.pipeline.StereoPipeline`) → log-odds occupancy fusion → A* with replanning
  (:class:`planning.navigator.Navigator`) → pure pursuit (:class:`planning.follow.PurePursuit`)
  → (v, ω). It believes the calibration the scenario's ``agent.calibration`` names (or the one
  passed in, or else the rig's true one), so calibration error propagates into driving, and it
  knows the robot's pose (``observation["pose"]``, ideal odometry).
- :class:`OracleAgent` runs the same navigator and follower on the true obstacle map: the upper
  bound that tells perception errors from planning errors.

Both are built from the episode's :class:`sim.envs.env.Task` (``env.unwrapped.task`` after
``reset``). After each ``act``, :attr:`trace` holds what the step computed (map, plan, command,
stereo output, per-stage seconds) for metrics, recordings and videos. Any object with
``act(observation) -> action`` (an RL policy, say) can drive the env instead.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np

from planning.follow import Command, FollowerConfig, PurePursuit
from planning.grid import OccupancyMap
from planning.navigator import Navigator, Plan
from planning.settings import InflationConfig, NavigatorConfig
from planning.transforms import homogeneous, pose_matrix
from sim.envs.env import Task, velocity_action
from sim.scenario.registry import SCENARIOS_DIR
from stereo.errors import InputFileError
from stereo.matcher_config import MatcherConfig
from stereo.pipeline import StereoOutput, StereoPipeline
from stereo.stereo_calibration import StereoCalibration, load_calibration

#: Stages whose seconds an agent's trace reports, in pipeline order.
STAGES = ("rectify", "match", "reproject", "occupancy", "plan", "follow")


@runtime_checkable
class Agent(Protocol):
    def act(self, observation: dict[str, np.ndarray]) -> np.ndarray: ...

    def reset(self) -> None: ...


@dataclass(frozen=True)
class AgentTrace:
    """What one ``act`` computed.

    timings: seconds per stage (:data:`STAGES`, those the agent ran). plan: the navigator's
    answer; command: the follower's (v, ω). occupancy: the agent's map after this step (the
    true map for the oracle). stereo: the stereo stack's output (StereoAgent only).
    T_world_cam: (4, 4) the pose the agent believes its rectified left camera has (StereoAgent
    only). replans: searches so far this episode.
    """

    timings: dict[str, float]
    plan: Plan
    command: Command
    occupancy: OccupancyMap
    stereo: StereoOutput | None
    T_world_cam: np.ndarray | None
    replans: int


def navigator_config(task: Task, base: NavigatorConfig | None = None) -> NavigatorConfig:
    """The navigator settings for the task's robot: obstacles inflated by its radius (cost
    decaying over a further 0.3 m)."""
    base = base or NavigatorConfig()
    r = task.robot_radius
    inflation = InflationConfig.model_validate({
        **base.inflation.model_dump(), "inscribed_radius": r,
        "inflation_radius": max(base.inflation.inflation_radius, r + 0.3)})
    return base.model_copy(update={"inflation": inflation})


def resolve_calibration(calibration: StereoCalibration | str | os.PathLike[str] | None,
                        task: Task) -> StereoCalibration:
    """The calibration the stereo stack believes: given, else the scenario's
    ``agent.calibration`` file (relative paths: from the working directory, then from
    ``scenarios/``), else the rig's true one."""
    if isinstance(calibration, StereoCalibration):
        return calibration
    name = calibration if calibration is not None else task.scenario.agent.calibration
    if name is None:
        return task.calibration
    path = Path(name)
    if not path.is_file() and not path.is_absolute() and (SCENARIOS_DIR / path).is_file():
        path = SCENARIOS_DIR / path
    if not path.is_file():
        raise InputFileError(f"{name}: calibration file not found (scenario "
                             f"{task.scenario.name or '<unnamed>'}, agent.calibration)")
    return load_calibration(path)


class _NavigatingAgent:
    """The navigator + follower loop both agents share."""

    name = "agent"

    def __init__(self, task: Task, navigator: NavigatorConfig | None = None,
                 follower: FollowerConfig | None = None) -> None:
        self.task = task
        self._nav_config = navigator_config(task, navigator)
        self._follower_config = follower
        self.trace: AgentTrace | None = None
        self.reset()

    def reset(self) -> None:
        """Forget the map, the path and the follower's state."""
        self.navigator = Navigator(self.task.truth_map.grid, self._nav_config)
        self.follower = PurePursuit(self.task.limits, self._follower_config)
        self.trace = None

    def _drive(self, pose: np.ndarray, timings: dict[str, float]) -> tuple[Plan, Command]:
        t0 = time.perf_counter()
        plan = self.navigator.plan(pose, self.task.goal_xy)
        t1 = time.perf_counter()
        command = self.follower.command(pose, plan.path_xy, self.task.control_dt)
        timings["plan"] = t1 - t0
        timings["follow"] = time.perf_counter() - t1
        return plan, command

    def _action(self, command: Command) -> np.ndarray:
        return velocity_action(command.v, command.omega, self.task.action_space,
                               self.task.limits)


class OracleAgent(_NavigatingAgent):
    """The navigator and follower on the true obstacle map (no perception)."""

    name = "oracle"

    def reset(self) -> None:
        super().reset()
        cfg = self._nav_config.occupancy
        self.navigator.map.log_odds[:] = np.where(self.task.truth_map.occupied,
                                                  cfg.log_odds_max, cfg.log_odds_min)
        self._map = self.navigator.occupancy()

    def act(self, observation: dict[str, Any]) -> np.ndarray:
        pose = np.asarray(observation["pose"], np.float64)
        timings: dict[str, float] = {}
        plan, command = self._drive(pose, timings)
        self.trace = AgentTrace(timings, plan, command, self._map, None, None,
                                self.navigator.replans)
        return self._action(command)


class StereoAgent(_NavigatingAgent):
    """The stereo stack, mapping, replanning and following, one step per frame.

    task: the episode (``env.unwrapped.task``). calibration: what the stack believes (see
    :func:`resolve_calibration`). matcher: the matcher's parameters (default: the scenario's
    ``agent.matcher``). navigator, follower: planning settings (defaults: the robot's radius,
    :class:`planning.follow.FollowerConfig`).
    """

    name = "stereo"

    def __init__(self, task: Task, *,
                 calibration: StereoCalibration | str | os.PathLike[str] | None = None,
                 matcher: MatcherConfig | None = None, navigator: NavigatorConfig | None = None,
                 follower: FollowerConfig | None = None) -> None:
        self.calibration = resolve_calibration(calibration, task)
        self.matcher_config = matcher or task.scenario.agent.matcher
        cfg = navigator_config(task, navigator).occupancy
        self.pipeline = StereoPipeline(self.calibration, self.matcher_config,
                                       z_range=(cfg.min_depth, cfg.max_depth))
        # The rectified left camera the stack believes in: the mounting of the raw left camera,
        # turned by the believed calibration's rectifying rotation R1.
        self.T_robot_cam = task.T_robot_cam @ homogeneous(self.calibration.R1.T, np.zeros(3))
        super().__init__(task, navigator, follower)

    def act(self, observation: dict[str, Any]) -> np.ndarray:
        pose = np.asarray(observation["pose"], np.float64)
        out = self.pipeline.process(observation["left"], observation["right"])
        timings = {k: out.timings[k] for k in ("rectify", "match", "reproject")}
        t0 = time.perf_counter()
        T_world_cam = pose_matrix(pose) @ self.T_robot_cam
        self.navigator.update(out.cloud.points, T_world_cam=T_world_cam, pose=pose)
        occupancy = self.navigator.occupancy()
        timings["occupancy"] = time.perf_counter() - t0
        plan, command = self._drive(pose, timings)
        self.trace = AgentTrace(timings, plan, command, occupancy, out, T_world_cam,
                                self.navigator.replans)
        return self._action(command)


def make_agent(kind: str, task: Task, *,
               calibration: StereoCalibration | str | os.PathLike[str] | None = None,
               matcher: MatcherConfig | None = None) -> StereoAgent | OracleAgent:
    """``"stereo"`` or ``"oracle"`` for the task."""
    if kind == "stereo":
        return StereoAgent(task, calibration=calibration, matcher=matcher)
    if kind == "oracle":
        return OracleAgent(task)
    raise ValueError(f"agent must be 'stereo' or 'oracle', got {kind!r}")
