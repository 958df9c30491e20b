"""Closed-loop episodes and their scores.

:func:`run_episode` drives one episode of :class:`sim.envs.env.StereoNavEnv` with an agent
(``"stereo"``, ``"oracle"`` or any object with ``act(observation) -> action``) and returns an
:class:`EpisodeResult` whose ``metrics`` are a flat ``dict[str, float]`` (NaN where a value is
undefined, e.g. the time to goal of a failed episode):

- outcome: ``success``, ``collision``, ``left_world``, ``timeout`` (1.0 or 0.0), of collisions
  ``collision_static`` (a wall or a static obstacle) and ``collision_moving`` (a moving one),
  ``steps``,
  ``sim_time_s``, ``time_to_goal_s``, ``distance_to_goal_m`` (at the end), ``reward_total``;
- path: ``path_length_m`` (driven), ``optimal_length_m`` (A* on the true map inflated by the
  robot's radius, smoothed), ``spl`` (success weighted by path length), ``min_clearance_m``
  (robot disc to the nearest static obstacle), ``min_clearance_moving_m`` (to the nearest moving
  one; only in scenarios that have them), ``replans``;
- latency: ``latency_<stage>_ms`` and ``latency_<stage>_p95_ms`` for render, physics, rectify,
  match, reproject, occupancy, plan, follow, and ``latency_total_ms`` (sum of the means);
- perception (agents that see): per frame ``epe_px``, ``bad2_pct``, ``density_pct`` of the
  disparity, ``depth_absrel_<near>_<far>m`` by true distance, and ``occ_iou``,
  ``occ_precision``, ``occ_recall`` of the agent's map against the true map within the left
  camera's field of view (visible cells only, 1-cell match tolerance), aggregated as
  ``<name>_mean/_min/_max``; ``occ_precision_final`` and ``occ_recall_final`` average the last
  second before the episode ended;
- ``perception_failure``: 1.0 when a failed stereo episode's final map was poor (recall or
  precision below :data:`PERCEPTION_FAILURE_BELOW`): the failure is the perception's, not the
  planner's. :attr:`EpisodeResult.diagnosis` says so in words.

Disparity and depth are scored only when the agent believes the true calibration (otherwise its
rectified frame is not the truth's); the occupancy scores are in the world frame and always apply.
"""

from __future__ import annotations

import math
import os
import time
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from planning.grid import OccupancyMap
from planning.stack import StackStep
from sim.envs.env import Collision, StereoNavEnv
from sim.episodes.agents import make_agent
from sim.episodes.metrics import (
    aggregate_frames,
    fov_mask,
    occupancy_scores,
    optimal_path_length,
    path_length,
    spl,
    summarize_latency,
)
from sim.scenario.schema import ScenarioSpec
from stereo.atomic import StagedOutput
from stereo.frame import FrameTruth
from stereo.matcher_config import MatcherConfig
from stereo.metrics import by_distance, depth_metrics, disparity_metrics
from stereo.stereo_calibration import StereoCalibration

#: Depth-error bins, m (edges), for the per-frame AbsRel.
DEPTH_BINS = (0.3, 1.0, 2.0, 4.5)
#: A failed stereo episode whose final occupancy recall or precision in view is below this is
#: a perception failure.
PERCEPTION_FAILURE_BELOW = 0.5
#: Seconds before the end over which the ``*_final`` occupancy scores are averaged.
FINAL_WINDOW_S = 1.0
#: Latency stages reported, in loop order.
LATENCY_STAGES = ("render", "physics", "rectify", "match", "reproject", "occupancy", "plan",
                  "follow")


@dataclass(frozen=True)
class EpisodeResult:
    """One episode.

    scenario: the scenario's name; agent: the agent's name; seed: the episode's seed;
    termination: "goal", "collision", "left_world", "time_limit" or "max_steps";
    collision: the first contact (what, where, when) or None; driven_xy: (N, 2) robot
    positions, m, one per step from the start; frames: per-frame perception metrics;
    metrics: the flat scores (see the module docstring); diagnosis: why a failed episode
    failed, in words ("" on success).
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
    """Where episodes are written: a Rerun ``.rrd`` (``record``) and/or an MP4 (``video``).

    Several episodes share one recording: each logs under ``seed_<seed>/`` when
    ``episodes > 1``. Use as a context manager; nothing is left behind on an error.
    """

    def __init__(self, *, record: str | os.PathLike[str] | None = None,
                 video: str | os.PathLike[str] | None = None, fps: float = 10.0,
                 episodes: int = 1) -> None:
        from sim.episodes.recording import EpisodeRecorder
        from sim.episodes.video import VideoWriter

        self.recorder = (EpisodeRecorder(record, recording_id=f"stereonav-{Path(record).name}")
                         if record is not None else None)
        self.video = VideoWriter(video, fps) if video is not None else None
        self.episodes = episodes
        self._prefix = ""
        self._video_size: tuple[int, int] | None = None

    def begin(self, env: StereoNavEnv, seed: int, max_disparity: float) -> None:
        self._prefix = f"seed_{seed}/" if self.episodes > 1 else ""
        if self.recorder is not None:
            task = env.task
            self.recorder.log_setup(truth_map=task.truth_map, goal_xy=task.goal_xy,
                                    robot_radius=task.robot_radius,
                                    max_disparity=max_disparity, prefix=self._prefix)

    def step(self, env: StereoNavEnv, trace: StackStep | None,
             scalars: dict[str, float]) -> None:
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
                driven_xy=np.asarray(env.driven), scalars=scalars, prefix=self._prefix)
        if self.video is not None:
            import cv2

            env.set_overlay(planned_xy=planned, estimate=estimate)
            top = env.render()
            left = env.frame.left
            scale = top.shape[0] / left.shape[0]
            cam = cv2.resize(left, (round(left.shape[1] * scale), top.shape[0]),
                             interpolation=cv2.INTER_AREA)
            picture = np.hstack([top, cam])
            if self._video_size is None:
                self._video_size = (picture.shape[1], picture.shape[0])
            elif (picture.shape[1], picture.shape[0]) != self._video_size:
                picture = cv2.resize(picture, self._video_size, interpolation=cv2.INTER_AREA)
            self.video.write(picture)

    def close(self) -> None:
        if self.recorder is not None:
            self.recorder.close()
        if self.video is not None:
            self.video.close()

    def abort(self) -> None:
        if self.recorder is not None:
            self.recorder.abort()
        if self.video is not None:
            self.video.abort()



def run_episode(scenario: str | os.PathLike[str] | ScenarioSpec, agent: Any = "stereo", *,
                seed: int | None = None, max_steps: int | None = None,
                randomize: bool = True,
                calibration: StereoCalibration | str | os.PathLike[str] | None = None,
                matcher: MatcherConfig | None = None, width: int | None = None,
                height: int | None = None, record: str | os.PathLike[str] | None = None,
                recording: EpisodeRecording | None = None) -> EpisodeResult:
    """Run one episode and score it.

    scenario: registry id, scenario file or :class:`ScenarioSpec`. agent: ``"stereo"``,
    ``"oracle"``, or an object with ``act(observation) -> action`` (its ``reset()`` is called
    first when it has one; a :class:`planning.stack.StackStep` in its ``trace`` attribute is
    scored).
    seed: the episode's seed (default: the scenario's). max_steps: stop after that many steps
    (termination "max_steps"). randomize: sample the scenario's variants from the seed (False:
    the file as written). calibration, matcher: the stereo agent's (see
    :class:`sim.episodes.agents.StereoAgent`). width, height: image size (default the scenario's).
    record: write a Rerun recording of this episode there; recording: or log into an open
    :class:`EpisodeRecording` (several episodes, video).
    """
    env = StereoNavEnv(scenario, truth=True, render_mode="rgb_array", width=width,
                       height=height, randomize=randomize)
    own = EpisodeRecording(record=record) if record is not None and recording is None else None
    try:
        return _run(env, agent, seed, max_steps, calibration, matcher, own or recording)
    except BaseException:
        if own is not None:
            own.abort()
        raise
    finally:
        if own is not None:
            own.close()
        env.close()


def _run(env: StereoNavEnv, agent: Any, seed: int | None, max_steps: int | None,
         calibration, matcher, recording: EpisodeRecording | None) -> EpisodeResult:
    seed = env.base_scenario.seed if seed is None else int(seed)
    obs, info = env.reset(seed=seed)
    task = env.task
    if isinstance(agent, str):
        agent = make_agent(agent, task, calibration=calibration, matcher=matcher)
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
    reward_total = 0.0
    termination = "time_limit"
    trace: StackStep | None = None
    limit = max_steps if max_steps is not None else math.inf
    steps = 0
    while True:
        for stage in ("render", "physics"):
            latency[stage].append(env.timings[stage])
        t0 = time.perf_counter()
        action = agent.act(obs)
        act_time = time.perf_counter() - t0
        trace = getattr(agent, "trace", None)
        scalars: dict[str, float] = {}
        if isinstance(trace, StackStep):
            for stage, seconds in trace.timings.items():
                latency[stage].append(seconds)
            if trace.stereo is not None:
                scalars = frame_metrics(trace, env.frame.truth, task.truth_map,
                                        score_stereo=score_stereo, depth_range=depth_range,
                                        heights=heights)
                frames.append(scalars)
                frame_times.append(env.sim_time)
        else:
            trace = None
            latency["act"].append(act_time)
        if recording is not None:
            recording.step(env, trace, {**scalars, "distance_to_goal_m": info["distance_to_goal"],
                                        "clearance_m": info["clearance"]})
        obs, reward, terminated, truncated, info = env.step(action)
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
    return _result(env, name, seed, termination, info, reward_total, steps, latency, frames,
                   frame_times, trace)


def _result(env: StereoNavEnv, name: str, seed: int, termination: str, info: dict,
            reward_total: float, steps: int, latency: dict[str, list[float]],
            frames: list[dict[str, float]], frame_times: list[float],
            trace: StackStep | None) -> EpisodeResult:
    task = env.task
    driven = np.asarray(env.driven)
    success = termination == "goal"
    optimal = optimal_path_length(task.truth_map.occupied, task.truth_map.grid, driven[0],
                                  task.goal_xy, task.robot_radius)
    driven_length = path_length(driven)
    nan = float("nan")
    metrics: dict[str, float] = {
        "success": float(success),
        "collision": float(termination == "collision"),
        "collision_static": float(env.collision is not None and not env.collision.moving),
        "collision_moving": float(env.collision is not None and env.collision.moving),
        "left_world": float(termination == "left_world"),
        "timeout": float(termination in ("time_limit", "max_steps")),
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
    }
    if env.rig.scene.moving:
        metrics["min_clearance_moving_m"] = float(info["min_clearance_moving"])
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
    diagnosis, perception = _diagnose(name, termination, env.collision, metrics, bool(frames))
    metrics["perception_failure"] = float(perception)
    return EpisodeResult(
        scenario=task.scenario.name, agent=name, seed=seed, termination=termination,
        collision=env.collision, driven_xy=driven, frames=tuple(frames), metrics=metrics,
        diagnosis=diagnosis)


def _diagnose(agent: str, termination: str, collision: Collision | None,
              metrics: dict[str, float], perceives: bool) -> tuple[str, bool]:
    """(why the episode failed, in words; whether perception is to blame)."""
    if termination == "goal":
        return "", False
    if termination == "max_steps":
        return "stopped at the step limit before reaching the goal (not scored as a failure "\
               "of perception or planning)", False
    what = {"collision": f"collided with {collision.what}" if collision else "collided",
            "left_world": "left the world", "time_limit": "ran out of time"}[termination]
    if not perceives:
        return f"{agent} {what} on the true map: a planning or control failure", False
    recall = metrics.get("occ_recall_final", math.nan)
    precision = metrics.get("occ_precision_final", math.nan)
    bad = [f"{label} {value:.2f}" for label, value in (("recall", recall),
                                                       ("precision", precision))
           if math.isfinite(value) and value < PERCEPTION_FAILURE_BELOW]
    scores = f"occupancy recall {recall:.2f}, precision {precision:.2f} in view"
    if bad:
        missed = ("obstacles in view were missing from its map" if any(
            b.startswith("recall") for b in bad) else "its map held obstacles that are not there")
        return (f"perception failure: the stereo agent {what}; {missed} ({scores} over the last "
                f"{FINAL_WINDOW_S:g} s)"), True
    return (f"the stereo agent {what} although its map was good ({scores}): a planning or "
            f"control failure"), False

