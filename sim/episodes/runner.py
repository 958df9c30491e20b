"""Closed-loop episodes and their scores.

:func:`run_episode` drives one episode of :class:`sim.envs.env.StereoNavEnv` with an agent
(``"stereo"``, ``"oracle"`` or any object with ``act(observation) -> action``) and returns an
:class:`EpisodeResult` whose ``metrics`` are a flat ``dict[str, float]`` (NaN where a value is
undefined, e.g. the time to goal of a failed episode):

- outcome: ``success``, ``collision``, ``left_world``, ``timeout``, ``stopped`` (1.0 or 0.0),
  of collisions ``collision_static`` (a wall or a static obstacle) and ``collision_moving``
  (a moving one), ``steps``, ``sim_time_s``, ``time_to_goal_s``, ``distance_to_goal_m`` (at
  the end), ``reward_total``;
- path: ``path_length_m`` (driven), ``optimal_length_m`` (the shortest path of the robot's
  disc that ends within the goal tolerance, by a visibility graph independent of the planner
  under test: :mod:`sim.scenario.geodesic`), ``spl`` (success weighted by path length),
  ``min_clearance_m``
  (the gap between the AGV's chassis and wheels and the nearest static obstacle),
  ``min_clearance_moving_m`` (to the nearest moving one; only in scenarios that have them),
  ``replans``;
- pose (agents with a stack): the drift of the pose the stack used from the true pose
  (:func:`planning.odometry.trajectory_errors`): ``pose_ate_m`` (absolute trajectory error,
  RMSE), ``pose_rpe_trans_pct`` and ``pose_rpe_rot_deg_per_m`` (relative pose error per metre
  of true path, KITTI-style); ~0 with the ``truth`` source; the recording logs each step's
  ``pose_error_m``;
- safety: ``safety_stops`` (steps the safety layer stopped the robot), ``evasions`` (steps it
  drove out of a tracked mover's way: ``navigator.movers.evade``), ``provisional_steps``
  (steps driven on a provisional plan, to look closer at far obstacles that closed the way:
  ``navigator.look_closer_range``), ``recoveries`` and ``recovery_<behaviour>`` (attempts,
  :mod:`planning.recovery`);
- latency: ``latency_<stage>_ms`` and ``latency_<stage>_p95_ms`` for render, physics, rectify,
  match, reproject, pose (a pose source's own work), occupancy, plan, follow, and
  ``latency_total_ms`` (sum of the means);
- perception (agents that see): per frame ``epe_px``, ``bad2_pct``, ``density_pct`` of the
  disparity, ``depth_absrel_<near>_<far>m`` by true distance, and ``occ_iou``,
  ``occ_precision``, ``occ_recall`` of the agent's map against the true map within the left
  camera's field of view (visible cells only, 1-cell match tolerance), aggregated as
  ``<name>_mean/_min/_max``; ``occ_precision_final`` and ``occ_recall_final`` average the last
  second before the episode ended;
- failure class (:mod:`sim.episodes.diagnosis`): ``failure_perception``, ``failure_planning``
  (planning or control), ``failure_calibration``, 1.0 for the class of a failed episode, else
  0.0 (all 0.0 on success and at the step cap). A failed episode of an agent that sees is
  rerun with the oracle on the same seed (:attr:`EpisodeResult.oracle`) to tell them apart;
  :attr:`EpisodeResult.failure` names the class and :attr:`EpisodeResult.diagnosis` says why
  in words, with the evidence;
- against the oracle (``compare_oracle``: the oracle reruns every episode, not only failed
  ones): ``spl_vs_oracle``, the episode's SPL over the oracle's on the same seed (NaN when the
  oracle did not reach the goal).

Disparity and depth are scored only when the agent believes the true calibration (otherwise its
rectified frame is not the truth's); the occupancy scores are in the world frame and always apply.
"""

from __future__ import annotations

import math
import os
import time
from collections import defaultdict
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from planning.follow import FollowerConfig
from planning.grid import OccupancyMap
from planning.odometry import trajectory_errors
from planning.settings import NavigatorConfig
from planning.stack import StackStep
from sim.envs.env import Collision, StereoNavEnv, velocity_action
from sim.episodes.agents import make_agent
from sim.episodes.diagnosis import FAILURE_METRICS, classify, map_evidence
from sim.episodes.metrics import (
    aggregate_frames,
    fov_mask,
    occupancy_scores,
    path_length,
    spl,
    summarize_latency,
)
from sim.episodes.timing import IMMEDIATE, CameraTiming
from sim.scenario.geodesic import shortest_length
from sim.scenario.schema import ScenarioSpec
from sim.world.calib_session import CheckRow, worst_errors
from sim.world.frame_folder import FrameFolder
from stereo.atomic import StagedOutput
from stereo.frame import FrameTruth
from stereo.matcher_config import MatcherConfig
from stereo.metrics import by_distance, depth_metrics, disparity_metrics
from stereo.stereo_calibration import StereoCalibration

#: Depth-error bins, m (edges), for the per-frame AbsRel.
DEPTH_BINS = (0.3, 1.0, 2.0, 4.5)
#: Image size of the oracle's rerun of a failed episode (it does not look at the images).
ORACLE_RERUN_SIZE = (64, 48)
#: Seconds before the end over which the ``*_final`` occupancy scores are averaged.
FINAL_WINDOW_S = 1.0
#: Latency stages reported, in loop order.
LATENCY_STAGES = ("render", "physics", "rectify", "match", "reproject", "pose", "occupancy",
                  "plan", "follow")


@dataclass(frozen=True)
class EpisodeResult:
    """One episode.

    scenario: the scenario's name; agent: the agent's name; seed: the episode's seed;
    termination: "goal", "collision", "left_world", "time_limit", "max_steps" or "stopped"
    (the agent gave up after its recovery behaviours and stands still);
    collision: the first contact (what, where, when) or None; driven_xy: (N, 2) robot
    positions, m, one per step from the start; frames: per-frame perception metrics;
    metrics: the flat scores (see the module docstring); diagnosis: why a failed episode
    failed, in words ("" on success); failure: its class, "perception", "planning/control" or
    "calibration" ("" on success or at the step cap); oracle: the oracle's rerun of the same
    seed when a failed agent that sees was diagnosed or ``compare_oracle`` asked for it, else
    None; calibration: the recovered calibration against the truth when the agent calibrated
    from the scenario's session first (``agent.calibration: session``; its worst errors are
    also metrics ``calib_*``).
    """

    scenario: str
    agent: str
    seed: int
    termination: str
    collision: Collision | None
    driven_xy: np.ndarray
    frames: tuple[dict[str, float], ...]
    metrics: dict[str, float]
    diagnosis: str
    failure: str = ""
    oracle: EpisodeResult | None = None
    calibration: tuple[CheckRow, ...] = ()

    @property
    def success(self) -> bool:
        return self.termination == "goal"


def frame_metrics(trace: StackStep, truth: FrameTruth, truth_map: OccupancyMap, *,
                  score_stereo: bool, depth_range: tuple[float, float],
                  heights: tuple[float, ...]) -> dict[str, float]:
    """Perception scores of one step's stereo output and map against the frame's truth.

    score_stereo: score disparity and depth (only meaningful when the agent's rectified frame is
    the truth's). depth_range: (near, far) m of the field of view scored; heights: world z (m)
    at which cells are tested for visibility (the obstacle band the map keeps).
    """
    out: dict[str, float] = {}
    stereo = trace.stereo
    if stereo is not None and score_stereo:
        d = disparity_metrics(stereo.disparity, truth.disparity)
        out.update(epe_px=d.epe, bad2_pct=d.bad_2, density_pct=d.density)
        for b in by_distance(depth_metrics, stereo.depth, truth.depth, truth.depth, DEPTH_BINS):
            out[f"depth_absrel_{b.near:g}_{b.far:g}m"] = b.metrics.abs_rel
    cal = truth.calibration
    mask = fov_mask(truth_map.grid, cal.P1[:, :3], cal.image_size, truth.T_world_cam,
                    min_range=depth_range[0], max_range=depth_range[1], heights=heights,
                    depth=truth.depth)
    out.update(occupancy_scores(trace.occupancy.occupied, truth_map.occupied, mask))
    return out


def _same_rectification(a: StereoCalibration, b: StereoCalibration) -> bool:
    return (a.image_size == b.image_size and np.allclose(a.R1, b.R1, atol=1e-9)
            and np.allclose(a.P1, b.P1, atol=1e-9) and np.allclose(a.Q, b.Q, atol=1e-9))


class EpisodeRecording(StagedOutput):
    """Where episodes are written: a Rerun ``.rrd`` (``record``), an MP4 (``video``), ROS 2
    messages in an MCAP file (``mcap``: :mod:`sim.episodes.mcap_log`) and/or
    the frames the agent acted on, in a frame folder (``frames``: a folder the caller staged;
    :mod:`sim.world.frame_folder`, with each frame's command ``v``, ``omega``, ``status``).

    Several episodes share one recording: each logs under ``seed_<seed>/`` when
    ``episodes > 1``. Use as a context manager; nothing is left behind on an error.
    """

    def __init__(self, *, record: str | os.PathLike[str] | None = None,
                 video: str | os.PathLike[str] | None = None,
                 frames: str | os.PathLike[str] | None = None, fps: float = 10.0,
                 episodes: int = 1, mcap: str | os.PathLike[str] | None = None) -> None:
        from sim.episodes.mcap_log import McapLog
        from sim.episodes.recording import EpisodeRecorder
        from sim.episodes.video import VideoWriter

        self.recorder = (EpisodeRecorder(record, recording_id=f"stereonav-{Path(record).name}")
                         if record is not None else None)
        self.video = VideoWriter(video, fps) if video is not None else None
        self.mcap = McapLog(mcap) if mcap is not None else None
        self.frames_root = Path(frames) if frames is not None else None
        self.frames: FrameFolder | None = None
        self.episodes = episodes
        self._prefix = ""
        self._video_size: tuple[int, int] | None = None
        self._last: StackStep | None = None

    def begin(self, env: StereoNavEnv, seed: int, max_disparity: float) -> None:
        self._prefix = f"seed_{seed}/" if self.episodes > 1 else ""
        self._last = None
        if self.frames_root is not None:
            self._close_frames()
            self.frames = FrameFolder(self.frames_root / self._prefix)
        if self.mcap is not None:
            self.mcap.new_episode()
        if self.recorder is not None:
            task = env.task
            self.recorder.log_setup(truth_map=task.truth_map, goal_xy=task.goal_xy,
                                    robot_radius=task.robot_radius,
                                    max_disparity=max_disparity, prefix=self._prefix)

    def step(self, env: StereoNavEnv, trace: StackStep | None,
             scalars: dict[str, float]) -> None:
        event = step_event(trace, self._last)
        if self.frames is not None and trace is not None and trace is not self._last:
            command = trace.command  # the frame the agent acted on (not the last one again)
            self.frames.write(env.frame, v=command.v, omega=command.omega,
                              status=command.status)
        if self.mcap is not None and trace is not None and trace is not self._last:
            self._log_mcap(env.frame, trace)
        self._last = trace
        planned = trace.plan.path_xy if trace is not None and len(trace.plan.path_xy) else None
        estimate = trace.occupancy if trace is not None and trace.stereo is not None else None
        if self.recorder is not None:
            stereo = trace.stereo if trace is not None else None
            truth = env.frame.truth
            points = colors = None
            if stereo is not None and trace.T_world_cam is not None:
                T = trace.T_world_cam
                points = stereo.cloud.points @ T[:3, :3].T + T[:3, 3]
                colors = stereo.cloud.colors
            self.recorder.log_step(
                env.steps, env.sim_time, pose=env.pose, frame=env.frame,
                K=truth.calibration.P1[:, :3], T_world_cam=truth.T_world_cam,
                disparity=None if stereo is None else stereo.disparity,
                depth=None if stereo is None else stereo.depth, points_world=points,
                colors=colors, occupancy=estimate, planned_xy=planned,
                driven_xy=np.asarray(env.driven), scalars=scalars, event=event,
                prefix=self._prefix)
        if self.video is not None:
            import cv2

            env.set_overlay(planned_xy=planned, estimate=estimate)
            top = env.render()
            left = env.frame.left
            scale = top.shape[0] / left.shape[0]
            cam = cv2.resize(left, (round(left.shape[1] * scale), top.shape[0]),
                             interpolation=cv2.INTER_AREA)
            picture = np.hstack([top, cam])
            if trace is not None and trace.command.status not in ("tracking", "turning"):
                cv2.putText(picture, trace.command.status, (8, picture.shape[0] - 10),
                            cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 0), 1, cv2.LINE_AA)
            if self._video_size is None:
                self._video_size = (picture.shape[1], picture.shape[0])
            elif (picture.shape[1], picture.shape[0]) != self._video_size:
                picture = cv2.resize(picture, self._video_size, interpolation=cv2.INTER_AREA)
            self.video.write(picture)

    def _log_mcap(self, frame: Any, trace: StackStep) -> None:
        """The frame the agent acted on, what the stack made of it (disparity, depth, cloud),
        its map and plan."""
        stereo, t = trace.stereo, float(frame.t_left)
        self.mcap.log_frame(frame, disparity=None if stereo is None else stereo.disparity,
                            depth=None if stereo is None else stereo.depth,
                            points_cam=None if stereo is None else stereo.cloud.points,
                            colors=None if stereo is None else stereo.cloud.colors,
                            prefix=self._prefix)
        self.mcap.log_map(t, trace.occupancy, prefix=self._prefix)
        if len(trace.plan.path_xy):
            self.mcap.log_plan(t, trace.plan.path_xy, prefix=self._prefix)

    def _close_frames(self) -> None:
        if self.frames is not None:
            self.frames.close()
            self.frames = None

    def close(self) -> None:
        self._close_frames()
        if self.recorder is not None:
            self.recorder.close()
        if self.video is not None:
            self.video.close()
        if self.mcap is not None:
            self.mcap.close()

    def abort(self) -> None:
        if self.recorder is not None:
            self.recorder.abort()
        if self.video is not None:
            self.video.abort()
        if self.mcap is not None:
            self.mcap.abort()



def step_event(trace: StackStep | None, previous: StackStep | None) -> str:
    """What changed in the stack's behaviour at this step, in words ("" for nothing): a
    recovery behaviour started, a safety stop began, or the robot gave up."""
    if trace is None:
        return ""
    before = previous.recoveries if previous is not None else {}
    started = [k for k, n in trace.recoveries.items() if n > before.get(k, 0)]
    if started:
        return f"recovery {started[0]} started ({trace.plan.status}, {trace.command.status})"
    if trace.safety.stop and (previous is None or not previous.safety.stop):
        return f"safety stop: {trace.safety.reason}"
    if trace.gave_up and (previous is None or not previous.gave_up):
        return f"gave up after the recovery behaviours (trigger: {trace.gave_up})"
    return ""


def run_episode(scenario: str | os.PathLike[str] | ScenarioSpec, agent: Any = "stereo", *,
                seed: int | None = None, max_steps: int | None = None,
                randomize: bool = True,
                calibration: StereoCalibration | str | os.PathLike[str] | None = None,
                matcher: MatcherConfig | None = None, navigator: NavigatorConfig | None = None,
                follower: FollowerConfig | None = None, width: int | None = None,
                height: int | None = None, record: str | os.PathLike[str] | None = None,
                recording: EpisodeRecording | None = None,
                compare_oracle: bool = False) -> EpisodeResult:
    """Run one episode and score it.

    scenario: registry id, scenario file or :class:`ScenarioSpec`. agent: ``"stereo"``,
    ``"oracle"``, or an object with ``act(observation) -> action`` (its ``reset()`` is called
    first when it has one; a :class:`planning.stack.StackStep` in its ``trace`` attribute is
    scored).
    seed: the episode's seed (default: the scenario's). max_steps: stop after that many steps
    (termination "max_steps"). randomize: sample the scenario's variants from the seed (False:
    the file as written). calibration: what the stereo agent believes; matcher, navigator,
    follower: explicit overrides of the scenario's ``agent:`` section (None: the scenario's;
    :func:`sim.episodes.agents.agent_config`). width, height: image size (default the
    scenario's). A failed episode of an agent that sees is rerun with the oracle (same seed,
    navigator and follower, the scenario's full time) to classify the failure
    (:mod:`sim.episodes.diagnosis`).
    record: write a Rerun recording of this episode there; recording: or log into an open
    :class:`EpisodeRecording` (several episodes, video). compare_oracle: rerun the oracle on
    every episode (not only failed ones) and score ``spl_vs_oracle``.
    """
    env = StereoNavEnv(scenario, truth=True, render_mode="rgb_array", width=width,
                       height=height, randomize=randomize)
    own = EpisodeRecording(record=record) if record is not None and recording is None else None
    overrides = {"navigator": navigator, "follower": follower}
    try:
        result, evidence = _run(env, agent, seed, max_steps, calibration,
                                {"matcher": matcher, **overrides}, own or recording)
    except BaseException:
        if own is not None:
            own.abort()
        raise
    finally:
        if own is not None:
            own.close()
        env.close()
    if evidence is None and not compare_oracle:
        return result
    w, h = ORACLE_RERUN_SIZE  # a failed episode ended before its cap did: the oracle has none
    oracle = run_episode(scenario, "oracle", seed=result.seed, randomize=randomize, width=w,
                         height=h, max_steps=max_steps if evidence is None else None,
                         **overrides)
    if compare_oracle:
        ratio = (result.metrics["spl"] / oracle.metrics["spl"] if oracle.metrics["spl"] > 0
                 else float("nan"))
        result = replace(result, metrics={**result.metrics, "spl_vs_oracle": ratio},
                         oracle=oracle)
    return result if evidence is None else _diagnosed(result, oracle, *evidence)


def _run(env: StereoNavEnv, agent: Any, seed: int | None, max_steps: int | None,
         calibration, overrides: dict, recording: EpisodeRecording | None
         ) -> tuple[EpisodeResult, tuple | None]:
    """The episode, and for a failed agent that sees (what :func:`_diagnosed` needs, or None):
    the evidence of its map and whether it believed a calibration other than the rig's."""
    seed = env.base_scenario.seed if seed is None else int(seed)
    obs, info = env.reset(seed=seed)
    task = env.task
    if isinstance(agent, str):
        agent = make_agent(agent, task, calibration=calibration, **overrides)
    elif hasattr(agent, "reset"):
        agent.reset()
    name = getattr(agent, "name", type(agent).__name__)
    believed = getattr(agent, "calibration", None)
    score_stereo = believed is None or _same_rectification(believed, task.calibration)
    nav = getattr(agent, "navigator", None)
    occ_cfg = nav.config.occupancy if nav is not None else None
    depth_range = (occ_cfg.min_depth, occ_cfg.max_depth) if occ_cfg else (0.3, 4.5)
    band = (occ_cfg.floor_height, occ_cfg.robot_height) if occ_cfg else (0.05, 0.5)
    top = min(band[1], task.scenario.agv.camera.height)
    heights = tuple(np.linspace(band[0] + 0.02, top, 3))
    max_disparity = float(getattr(getattr(agent, "matcher_config", None), "max_disparity", 128))
    if recording is not None:
        recording.begin(env, seed, max_disparity)

    latency: dict[str, list[float]] = defaultdict(list)
    frames: list[dict[str, float]] = []
    frame_times: list[float] = []
    poses: list[tuple[np.ndarray, np.ndarray]] = []  # (the stack's, the true) per step
    reward_total = 0.0
    termination = "time_limit"
    trace: StackStep | None = None
    ever_occupied = np.zeros(task.truth_map.grid.shape, bool)
    limit = max_steps if max_steps is not None else math.inf
    # frames as the scenario's camera delivers them (without timing: each at once)
    timed = task.scenario.timing is not None and getattr(agent, "accepts_time", False)
    timing = CameraTiming(task.scenario.timing or IMMEDIATE, task.control_dt, seed,
                          velocity_action(0.0, 0.0, task.action_space, task.limits))
    steps = 0
    while True:
        for stage in ("render", "physics"):
            latency[stage].append(env.timings[stage])
        scalars: dict[str, float] = {}
        if timing.frame_arrives(steps):  # else the last command holds, the trace stays
            t0 = time.perf_counter()
            action = (agent.act(obs, t=steps * task.control_dt) if timed
                      else agent.act(obs))
            act_time = time.perf_counter() - t0
            timing.submit(steps, action, act_time)
            trace = getattr(agent, "trace", None)
            if isinstance(trace, StackStep):
                for stage, seconds in trace.timings.items():
                    latency[stage].append(seconds)
                poses.append((trace.pose, env.pose))
                if trace.stereo is not None:
                    ever_occupied |= trace.occupancy.occupied
                    scalars = frame_metrics(trace, env.frame.truth, task.truth_map,
                                            score_stereo=score_stereo, depth_range=depth_range,
                                            heights=heights)
                    frames.append(scalars)
                    frame_times.append(env.sim_time)
            else:
                trace = None
                latency["act"].append(act_time)
        if recording is not None:
            if trace is not None:
                scalars = {**scalars, "pose_error_m": float(np.hypot(
                    *(trace.pose[:2] - env.pose[:2])))}
            recording.step(env, trace, {**scalars, "distance_to_goal_m": info["distance_to_goal"],
                                        "clearance_m": info["clearance"]})
        if trace is not None and trace.gave_up:
            termination = "stopped"
            break
        obs, reward, terminated, truncated, info = env.step(timing.action(steps))
        reward_total += reward
        steps += 1
        if terminated:
            termination = ("goal" if info["success"] else "collision" if info["collided"]
                           else "left_world")
            break
        if truncated:
            break
        if steps >= limit:
            termination = "max_steps"
            break
    if recording is not None:
        recording.step(env, trace, {"distance_to_goal_m": info["distance_to_goal"],
                                    "clearance_m": info["clearance"]})
    result = _result(env, name, seed, termination, info, reward_total, steps, latency, frames,
                     frame_times, trace, poses)
    if task.scenario.timing is not None:
        result = replace(result, metrics={**result.metrics, **timing.metrics()})
    session = getattr(agent, "session_check", None)
    if session is not None:  # calibrated, then drove: what it recovered, beside how it drove
        result = replace(result, calibration=session.rows, metrics={
            **result.metrics,
            **{f"calib_{k}": v for k, v in worst_errors(session.rows).items()}})
    if not frames or termination in ("goal", "max_steps"):
        return result, None
    evidence = map_evidence(trace.occupancy.occupied, ever_occupied, task.truth_map.occupied,
                            task.truth_map.grid, result.driven_xy, task.goal_xy,
                            task.robot_radius,
                            contact_xy=env.collision.where if env.collision else None)
    return result, (evidence, not score_stereo)


def _result(env: StereoNavEnv, name: str, seed: int, termination: str, info: dict,
            reward_total: float, steps: int, latency: dict[str, list[float]],
            frames: list[dict[str, float]], frame_times: list[float],
            trace: StackStep | None,
            poses: list[tuple[np.ndarray, np.ndarray]]) -> EpisodeResult:
    task = env.task
    driven = np.asarray(env.driven)
    success = termination == "goal"
    optimal = max(shortest_length(task.scenario, driven[0], task.goal_xy, task.robot_radius)
                  - task.goal_tolerance, 0.0)
    driven_length = path_length(driven)
    nan = float("nan")
    metrics: dict[str, float] = {
        "success": float(success),
        "collision": float(termination == "collision"),
        "collision_static": float(env.collision is not None and not env.collision.moving),
        "collision_moving": float(env.collision is not None and env.collision.moving),
        "left_world": float(termination == "left_world"),
        "timeout": float(termination in ("time_limit", "max_steps")),
        "stopped": float(termination == "stopped"),
        "steps": float(steps),
        "sim_time_s": float(env.sim_time),
        "time_to_goal_s": float(env.sim_time) if success else nan,
        "distance_to_goal_m": float(info["distance_to_goal"]),
        "reward_total": float(reward_total),
        "path_length_m": driven_length,
        "optimal_length_m": optimal,
        "spl": spl(success, optimal, driven_length) if math.isfinite(optimal) else 0.0,
        "min_clearance_m": float(info["min_clearance"]),
        "replans": float(trace.replans) if trace is not None else nan,
        "safety_stops": float(trace.safety_stops) if trace is not None else nan,
        "evasions": float(trace.evasions) if trace is not None else nan,
        "provisional_steps": float(trace.provisional_steps) if trace is not None else nan,
    }
    if trace is not None:
        metrics["recoveries"] = float(sum(trace.recoveries.values()))
        metrics.update({f"recovery_{k}": float(v) for k, v in trace.recoveries.items()})
    if env.rig.scene.moving:
        metrics["min_clearance_moving_m"] = float(info["min_clearance_moving"])
    if poses:
        estimated, true = (np.array(p, np.float64) for p in zip(*poses, strict=True))
        metrics.update(trajectory_errors(estimated, true))
    ordered = {s: latency[s] for s in (*LATENCY_STAGES, "act") if latency.get(s)}
    metrics.update(summarize_latency(ordered))
    metrics.update(aggregate_frames(frames))
    if frames:
        end = frame_times[-1]
        last = [f for f, t in zip(frames, frame_times, strict=True)
                if t >= end - FINAL_WINDOW_S + 1e-9]
        for key in ("occ_precision", "occ_recall"):
            v = np.array([f[key] for f in last], np.float64)
            v = v[np.isfinite(v)]
            metrics[f"{key}_final"] = float(v.mean()) if v.size else nan
    failure, diagnosis = _undiagnosed(name, termination, env.collision, bool(frames))
    metrics.update({key: float(cls == failure) for cls, key in FAILURE_METRICS.items()})
    return EpisodeResult(
        scenario=task.scenario.name, agent=name, seed=seed, termination=termination,
        collision=env.collision, driven_xy=driven, frames=tuple(frames), metrics=metrics,
        diagnosis=diagnosis, failure=failure)


def _what(termination: str, collision: Collision | None) -> str:
    return {"collision": f"collided with {collision.what}" if collision else "collided",
            "left_world": "left the world", "time_limit": "ran out of time",
            "stopped": "stopped safely after its recovery behaviours"}[termination]


def _undiagnosed(agent: str, termination: str, collision: Collision | None,
                 perceives: bool) -> tuple[str, str]:
    """(failure class, diagnosis) of an episode before any oracle rerun: final unless a failed
    agent that sees is still to be diagnosed (:func:`_diagnosed`)."""
    if termination == "goal":
        return "", ""
    if termination == "max_steps":
        return "", ("stopped at the step limit before reaching the goal (not scored as a "
                    "failure of perception or planning)")
    if not perceives:
        return ("planning/control", f"{agent} {_what(termination, collision)} on the true map: "
                                    "a planning or control failure")
    return "", ""


def _diagnosed(result: EpisodeResult, oracle: EpisodeResult, evidence,
               calibration_differs: bool) -> EpisodeResult:
    """A failed episode of an agent that sees, classified against the oracle's rerun."""
    failure = classify(oracle_success=oracle.success, calibration_differs=calibration_differs,
                       map_wrong=evidence.wrong)
    oracle_did = ("reached the goal" if oracle.success
                  else f"failed too ({_what(oracle.termination, oracle.collision)})")
    why = {"perception": "its map was wrong where it mattered",
           "calibration": "the stack believes a calibration that differs from the rig's",
           "planning/control": "the same planner fails on the true map" if not oracle.success
           else "its map was right where it mattered"}[failure]
    diagnosis = (f"{failure} failure: the {result.agent} agent "
                 f"{_what(result.termination, result.collision)}; the oracle on the true map "
                 f"(same seed) {oracle_did}; {why}: {evidence.describe()}")
    metrics = {**result.metrics,
               **{key: float(cls == failure) for cls, key in FAILURE_METRICS.items()}}
    return replace(result, metrics=metrics, diagnosis=diagnosis, failure=failure, oracle=oracle)
