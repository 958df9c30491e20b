"""Agents that drive :class:`sim.envs.env.StereoNavEnv`: plain objects with ``act(observation) ->
action`` and ``reset()``.

Both are thin shells over :class:`planning.stack.NavigationStack`, the loop the Pi runs too
(:mod:`hardware.live`), built by the same :func:`planning.stack.build_stack` on the true map's
grid (world frame). The stereo agent's pose comes from the scenario's ``agent.pose``
(:class:`planning.settings.PoseConfig`): the env's true pose (``observation["pose"]``, ideal
odometry; the default), dead reckoning from its own commands, wheel odometry on the env's
encoder ticks (``observation["wheel_ticks"]``) or visual odometry on its stereo stack's
output (:mod:`planning.odometry`), each starting at the scenario's start pose. The oracle
always knows the true pose. Step k of an episode is the frame taken at k·``control_dt`` s (the
env advances that much per step), so the stack's frame interval is the control period.

- :class:`StereoAgent` is the real stack: rectify → disparity → point cloud → log-odds
  occupancy fusion → A* with replanning → pure pursuit → (v, ω). It believes the calibration
  the scenario's ``agent.calibration`` names (or the one passed in, or else the rig's true
  one), so calibration error propagates into driving, and the mount the scenario declares
  (``agv.camera``: where the simulator puts the left camera).
- :class:`OracleAgent` runs the same navigator and follower on the true obstacle map: the upper
  bound that tells perception errors from planning errors. In a scenario with moving obstacles
  it also knows their scripts: at every step the ground each moving obstacle covers over the
  next ``navigator.movers.horizon`` seconds is an obstacle to its planner, where the stereo
  stack puts the ground its tracked movers will cover (``Navigator.predicted``: not a mapped
  obstacle, so the map's sweep check does not freeze it in a mover's way).

Both are built from the episode's :class:`sim.envs.env.Task` (``env.unwrapped.task`` after
``reset``). After each ``act``, :attr:`trace` holds what the step computed (a
:class:`planning.stack.StackStep`: map, plan, command, stereo output, per-stage seconds) for
metrics, recordings and videos. Any object with ``act(observation) -> action`` (an RL policy,
say) can drive the env instead.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np

from planning.follow import FollowerConfig
from planning.navigator import Navigator
from planning.odometry import make_pose_source
from planning.settings import AgentConfig, NavigatorConfig
from planning.stack import DeadReckoning, NavigationStack, PoseSource, StackStep, build_stack
from sim.envs.env import Task, velocity_action
from sim.scenario.footprints import footprints, rasterize, robot_half_width
from sim.scenario.registry import SCENARIOS_DIR
from sim.scenario.schema import SESSION
from sim.scenario.suite_schema import AGENTS
from sim.world.calib_session import CalibCheckResult, calibrate_session
from stereo.errors import InputFileError
from stereo.frame import StereoFrame
from stereo.matcher_config import MatcherConfig
from stereo.stereo_calibration import StereoCalibration, load_calibration


@runtime_checkable
class Agent(Protocol):
    def act(self, observation: dict[str, np.ndarray]) -> np.ndarray: ...

    def reset(self) -> None: ...


def agent_config(task: Task, *, matcher: MatcherConfig | None = None,
                 navigator: NavigatorConfig | None = None,
                 follower: FollowerConfig | None = None) -> AgentConfig:
    """The settings an agent runs the task with: the scenario's ``agent:`` section, each given
    section an explicit override, obstacles inflated by the task's robot radius and the AGV's
    half width (:meth:`planning.settings.AgentConfig.resolve`). ``stereonav episode``, a suite's
    episode check and :func:`make_agent` all come through here."""
    return task.scenario.agent.resolve(matcher=matcher, navigator=navigator, follower=follower,
                                       robot_radius=task.robot_radius,
                                       robot_half_width=robot_half_width(task.scenario.agv))


def resolve_calibration(calibration: StereoCalibration | str | os.PathLike[str] | None,
                        task: Task) -> StereoCalibration:
    """The calibration the stereo stack believes: given, else the scenario's
    ``agent.calibration`` — a file (relative paths: from the working directory, then from
    ``scenarios/``), or ``session``: the one recovered from the scenario's calibration session
    (:func:`sim.world.calib_session.calibrate_session`) — else the rig's true one."""
    if isinstance(calibration, StereoCalibration):
        return calibration
    name = calibration if calibration is not None else task.scenario.agent.calibration
    if name is None:
        return task.calibration
    if name == SESSION:
        return calibrate_session(task.scenario).result.calibration
    path = Path(name)
    if not path.is_file() and not path.is_absolute() and (SCENARIOS_DIR / path).is_file():
        path = SCENARIOS_DIR / path
    if not path.is_file():
        raise InputFileError(f"{name}: calibration file not found (scenario "
                             f"{task.scenario.name or '<unnamed>'}, agent.calibration)")
    return load_calibration(path)


class _StackAgent:
    """What both agents share: the stack for the task, rebuilt on reset, one step per act."""

    name = "agent"
    #: ``act`` takes the frame's time (an episode with ``timing:`` skips frames).
    accepts_time = True

    def __init__(self, task: Task, config: AgentConfig) -> None:
        self.task = task
        self.config = config
        self.trace: StackStep | None = None
        self.reset()

    def _perception(self) -> dict[str, Any]:
        """:func:`planning.stack.build_stack`'s arguments that say what the agent sees."""
        raise NotImplementedError

    def _pose_source(self) -> PoseSource | None:
        """Where the stack's pose comes from; None: the truth (``observation["pose"]``)."""
        return None

    def reset(self) -> None:
        """Forget the map, the path, the follower's state and the pose estimate."""
        task = self.task
        self.stack: NavigationStack = build_stack(
            task.truth_map.grid, task.goal_xy, limits=task.limits, frame_period=task.control_dt,
            navigator=self.config.navigator, follower=self.config.follower,
            **self._perception())
        start = task.scenario.start
        self.commands = DeadReckoning(start=(start.x, start.y, start.yaw), limits=task.limits)
        self._ticks = np.zeros(2, np.int64)
        self.pose_source = self._pose_source()
        self.trace = None
        self._steps = 0

    @property
    def navigator(self) -> Navigator:
        """The stack's navigator (its map, blocked cells and replans)."""
        return self.stack.navigator

    def act(self, observation: dict[str, Any], t: float | None = None) -> np.ndarray:
        """The command for this observation; t: its time, s (default: one control period
        after the previous one)."""
        t = self._steps * self.task.control_dt if t is None else float(t)
        frame = None
        if self.stack.pipeline is not None:
            frame = StereoFrame(observation["left"], observation["right"], t, t,
                                index=self._steps)
        self._ticks = observation["wheel_ticks"]
        pose = observation["pose"] if self.pose_source is None else self.pose_source
        self.trace = self.stack.step(frame, pose, t=t)
        self._steps += 1
        command = self.trace.command
        self.commands.command(command.v, command.omega)
        return velocity_action(command.v, command.omega, self.task.action_space,
                               self.task.limits)


class OracleAgent(_StackAgent):
    """The navigator and follower on the true obstacle map (no perception).

    task: the episode; navigator, follower: explicit overrides of the scenario's ``agent:``
    sections (see :func:`agent_config`)."""

    name = "oracle"

    def __init__(self, task: Task, *, navigator: NavigatorConfig | None = None,
                 follower: FollowerConfig | None = None) -> None:
        super().__init__(task, agent_config(task, navigator=navigator, follower=follower))

    def _perception(self) -> dict[str, Any]:
        return {"known_occupied": self.task.truth_map.occupied}

    def act(self, observation: dict[str, Any], t: float | None = None) -> np.ndarray:
        task = self.task
        t = self._steps * task.control_dt if t is None else float(t)
        if any(ob.path is not None for ob in task.scenario.obstacles):
            horizon = self.navigator.config.movers.horizon
            ahead = t + np.arange(0.0, horizon + 1e-9, task.control_dt)
            swept = [fp for ti in ahead
                     for fp in footprints(task.scenario, t=float(ti), static=False)]
            # where the stereo stack's tracker puts the ground its movers will cover: an
            # obstacle to the planner, not a mapped one
            nav = self.navigator
            nav.predicted = rasterize(swept, task.truth_map.grid)
            nav.invalidate()
        return super().act(observation, t)


class StereoAgent(_StackAgent):
    """The stereo stack, mapping, replanning and following, one step per frame.

    task: the episode (``env.unwrapped.task``). calibration: what the stack believes (see
    :func:`resolve_calibration`). matcher, navigator, follower: explicit overrides of the
    scenario's ``agent:`` sections (None: the scenario's; see :func:`agent_config`).
    """

    name = "stereo"

    def __init__(self, task: Task, *,
                 calibration: StereoCalibration | str | os.PathLike[str] | None = None,
                 matcher: MatcherConfig | None = None, navigator: NavigatorConfig | None = None,
                 follower: FollowerConfig | None = None) -> None:
        self.calibration = resolve_calibration(calibration, task)
        #: Recovered against true, when the agent calibrated from the scenario's session.
        self.session_check: CalibCheckResult | None = (
            calibrate_session(task.scenario) if calibration is None
            and task.scenario.agent.calibration == SESSION else None)
        super().__init__(task, agent_config(task, matcher=matcher, navigator=navigator,
                                            follower=follower))

    @property
    def matcher_config(self) -> MatcherConfig:
        """The matcher the stack runs (``config.matcher``)."""
        return self.config.matcher

    def _perception(self) -> dict[str, Any]:
        return {"calibration": self.calibration, "matcher": self.config.matcher,
                "mount": self.task.scenario.agv.camera}

    def _pose_source(self) -> PoseSource | None:
        pose = self.config.pose
        if pose.source == "truth":
            return None
        agv, start = self.task.scenario.agv, self.task.scenario.start
        return make_pose_source(
            pose, commands=self.commands, read_ticks=lambda: self._ticks,
            wheel_radius=agv.wheel_radius, wheel_base=agv.wheel_base,
            calibration_P1=self.calibration.P1, T_robot_rect=self.stack.T_robot_rect,
            start=(start.x, start.y, start.yaw))


def make_agent(kind: str, task: Task, *,
               calibration: StereoCalibration | str | os.PathLike[str] | None = None,
               matcher: MatcherConfig | None = None, navigator: NavigatorConfig | None = None,
               follower: FollowerConfig | None = None) -> StereoAgent | OracleAgent:
    """The agent of one of :data:`sim.scenario.suite_schema.AGENTS` for the task; matcher,
    navigator, follower: explicit overrides of the scenario's ``agent:`` section (the oracle has
    no matcher and ignores it)."""
    if kind == StereoAgent.name:
        return StereoAgent(task, calibration=calibration, matcher=matcher, navigator=navigator,
                           follower=follower)
    if kind == OracleAgent.name:
        return OracleAgent(task, navigator=navigator, follower=follower)
    raise ValueError(f"agent must be one of {', '.join(AGENTS)}, got {kind!r}")
