"""Closed-loop episodes: an agent drives the job's scenario to its goal
(:mod:`sim.episodes.runner`).

``episodes`` episodes run with seeds ``job.seed, job.seed + 1, ...`` on the job's scenario
variant (already sampled: the episode does not re-randomise it). In a sweep the stereo agent
believes the stack's calibration (:func:`sim.harness.world.stack_calibration`), so a rig error
it was not told about becomes driving failures. Metrics are means over the episodes of
:func:`sim.episodes.runner.run_episode`'s scores, outcomes as rates (``success_rate``,
``collision_rate``, ...); its per-step latencies become this check's timings per stage
(seconds over all episodes), since wall-clock figures are never compared.

The agents run with the scenario's ``agent:`` settings, as ``stereonav episode`` runs them; the
check's ``matcher``, ``navigator`` and ``follower`` are explicit overrides
(:func:`sim.harness.suite.agent_overrides`). A failed episode is classified against the oracle's
rerun (:mod:`sim.episodes.diagnosis`): ``failure_perception_rate``, ``failure_planning_rate``
(planning or control) and ``failure_calibration_rate``, the diagnoses in words in the
``diagnoses`` artifact (the report lists them), the oracle's reruns drawn beside the driven paths.
The stereo agent's episodes are all rerun with the oracle, for ``spl_vs_oracle`` (its SPL over
the oracle's on the same seed).

:data:`THRESHOLDS` are what every episode outside a sweep must achieve (the scenario's own
``thresholds:`` replace them metric by metric; a trimmed run, ``--max-frames``, is held to none:
a capped episode cannot reach its goal).
"""

from __future__ import annotations

import math

import numpy as np

from sim.episodes.diagnosis import FAILURE_METRICS
from sim.harness.checks import HIGHER, LOWER, CheckResult
from sim.harness.suite import Job
from sim.scenario.suite_schema import EpisodeCheck
from stereo.errors import ConfigError

_RATES = {"success": "success_rate", "collision": "collision_rate",
          "collision_static": "collision_static_rate",
          "collision_moving": "collision_moving_rate",
          "left_world": "left_world_rate", "timeout": "timeout_rate",
          "stopped": "stopped_rate", **{key: f"{key}_rate" for key in FAILURE_METRICS.values()}}

DIRECTIONS = {
    "success_rate": HIGHER, "collision_rate": LOWER, "left_world_rate": LOWER,
    "collision_static_rate": LOWER, "collision_moving_rate": LOWER,
    "min_clearance_moving_m": HIGHER,
    "timeout_rate": LOWER, "stopped_rate": LOWER,
    **{f"{key}_rate": LOWER for key in FAILURE_METRICS.values()},
    "spl": HIGHER, "safety_stops": LOWER, "evasions": LOWER, "provisional_steps": LOWER,
    "recoveries": LOWER,
    "time_to_goal_s": LOWER, "distance_to_goal_m": LOWER, "min_clearance_m": HIGHER,
    "path_length_m": LOWER, "reward_total": HIGHER,
    "epe_px_mean": LOWER, "bad2_pct_mean": LOWER, "density_pct_mean": HIGHER,
    "occ_iou_mean": HIGHER, "occ_precision_mean": HIGHER, "occ_recall_mean": HIGHER,
    "occ_precision_final": HIGHER, "occ_recall_final": HIGHER, "spl_vs_oracle": HIGHER,
    "calib_*": LOWER,
}

#: Every agent reaches the goal without touching anything; the stereo agent's SPL is at least
#: SPL_VS_ORACLE of the oracle's on the same seed: mean - 3 std (0.728) of the 14 episodes it
#: completed on full's box-1m, box-2m, cluttered-room and textureless-wall (seeds 0-2, box-1m
#: 0-4; per scene 0.98, 1.00, 0.84, 0.89), a floor for any scene; the suites' derived
#: thresholds hold each job to its own spread.
SPL_VS_ORACLE = 0.72
THRESHOLDS = {"success_rate": 1.0, "collision_rate": 0.0, "spl_vs_oracle": SPL_VS_ORACLE}


def _believed_calibration(job: Job, spec):
    """The calibration the stereo agent runs with: None (its default: the scenario's) outside
    sweeps, else the stack's calibration of the swept rig."""
    if job.sweep is None:
        return None
    from sim.harness.world import stack_calibration
    from sim.world.lens import LensModel

    K = spec.rig.camera_matrix()
    truth = LensModel.build(spec.lens, K, spec.rig.baseline, spec.rig.resolution).calibration
    return stack_calibration(job, truth, K)


def run(job: Job) -> CheckResult:
    from sim.episodes.runner import run_episode
    from sim.harness.suite import agent_overrides
    from sim.harness.world import job_scenario

    check: EpisodeCheck = job.check  # type: ignore[assignment]
    spec = job_scenario(job)
    if check.calibrate_with is not None:
        from pathlib import Path

        from sim.harness.world import calibrated_first
        from sim.scenario.loading import load_scenario

        name = Path(job.base_dir) / check.calibrate_with  # a file beside the suite, else an id
        session = load_scenario(name if name.is_file() else check.calibrate_with
                                ).calibration_session
        if session is None:
            raise ConfigError(f"calibrate_with: {check.calibrate_with} has no "
                              "calibration_session: block")
        spec = calibrated_first(spec, session)
    calibration = _believed_calibration(job, spec) if check.agent == "stereo" else None
    max_steps = check.max_steps
    if job.max_frames is not None:
        max_steps = min(max_steps or job.max_frames, job.max_frames)
    overrides = agent_overrides(check, spec.agent, job.base_dir)
    results = [run_episode(spec, check.agent, seed=job.seed + i, max_steps=max_steps,
                           randomize=False, calibration=calibration,
                           compare_oracle=check.agent == "stereo", **overrides)
               for i in range(check.episodes)]
    names = sorted({k for r in results for k in r.metrics})
    metrics, timings = {}, {}
    for name in names:
        values = np.array([r.metrics.get(name, math.nan) for r in results], np.float64)
        if name.startswith("latency_"):
            stage = name[len("latency_"):-len("_ms")]
            if not name.endswith("_p95_ms") and stage != "total":
                steps = np.array([r.metrics["steps"] for r in results])
                timings[stage] = float(np.nansum(values * steps) / 1000.0)
            continue
        finite = values[np.isfinite(values)]
        metrics[_RATES.get(name, name)] = float(finite.mean()) if finite.size else math.nan
    artifacts = {"paths": _paths(spec, results)}
    if results[0].calibration:  # calibrated first: recovered against true, beside the drive
        from sim.harness.check_calibration import calibration_table

        artifacts["calibration"] = calibration_table(results[0].calibration)
    diagnoses = [f"seed {r.seed}: {r.diagnosis}" for r in results if r.failure]
    if diagnoses:
        artifacts["diagnoses"] = diagnoses
    return CheckResult(job.key, metrics=metrics, timings=timings, artifacts=artifacts)


def _paths(spec, results) -> dict:
    """The driven paths over the true map inflated by the robot's radius."""
    from planning.costmap import inflate
    from sim.envs.env import robot_radius
    from sim.world.truth_map import truth_occupancy

    occupied, grid = truth_occupancy(spec, 0.05)
    goal = (spec.goal.x, spec.goal.y) if spec.goal is not None else (math.nan, math.nan)
    return {"occupied": inflate(occupied, grid, robot_radius(spec.agv)), "extent": grid.extent,
            "paths": {**{f"driven, seed {r.seed} ({r.termination})": r.driven_xy
                         for r in results},
                      **{f"oracle rerun, seed {r.seed} ({r.oracle.termination})":
                         r.oracle.driven_xy for r in results if r.oracle is not None}},
            "start": (spec.start.x, spec.start.y), "goal": goal}
