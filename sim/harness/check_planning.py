"""Planning on the true map: A* against OMPL's planners from the scenario's start to its goal.

The scenario's true obstacle map (:func:`sim.world.truth_map.truth_occupancy`, from the geoms) is
inflated by the robot's radius and handed to :func:`planning.ompl_check.cross_check`, OMPL seeded
by the job's seed and each planner stopped after ``iterations`` iterations, so that every metric
repeats exactly run to run. A*'s lengths are held to the baseline; OMPL's (``ompl_*``) are
reported but never compared (another OMPL version samples differently); ``agrees`` (1 or 0) says
whether the smoothed A* path is collision-free and no longer than the best OMPL path plus the
discretisation tolerance.
"""

from __future__ import annotations

import math
import time

from sim.harness.checks import HIGHER, LOWER, CheckResult
from sim.harness.suite import Job
from sim.scenario.suite_schema import PlanningCheck
from stereo.errors import ConfigError

DIRECTIONS = {
    "astar_length_m": LOWER, "smoothed_length_m": LOWER, "agrees": HIGHER,
    "collision_free": HIGHER,
}


def run(job: Job) -> CheckResult:
    from planning.costmap import inflate
    from planning.ompl_check import REPRODUCIBLE, cross_check
    from sim.envs.env import robot_radius
    from sim.harness.world import job_scenario
    from sim.world.truth_map import truth_occupancy

    check: PlanningCheck = job.check  # type: ignore[assignment]
    spec = job_scenario(job)
    if spec.goal is None:
        raise ConfigError(f"{job.scenario}: the planning check needs a goal: in the scenario")
    t0 = time.perf_counter()
    occupied, grid = truth_occupancy(spec, check.resolution)
    blocked = inflate(occupied, grid, robot_radius(spec.agv))
    t1 = time.perf_counter()
    start, goal = (spec.start.x, spec.start.y), (spec.goal.x, spec.goal.y)
    result = cross_check(blocked, grid, start, goal, iterations=check.iterations, seed=job.seed,
                         planners=tuple(check.planners or REPRODUCIBLE))
    solved = [p for p in result.planners if p.exact]
    metrics = {
        "astar_length_m": result.astar_length, "smoothed_length_m": result.smoothed_length,
        "astar_expanded": float(result.astar_expanded), "agrees": float(result.agrees),
        "collision_free": float(result.astar_collision_free
                                and all(p.collision_free for p in result.planners if p.solved)),
        "ompl_best_length_m": result.best_ompl_length if solved else math.nan,
        "ompl_solved_pct": 100.0 * len(solved) / max(1, len(result.planners)),
        "tolerance_m": result.tolerance,
    }
    timings = {"map": t1 - t0, "astar": result.astar_time,
               **{f"ompl.{p.name}": p.time for p in result.planners}}
    paths = {"A*": result.astar_path_xy, "A* smoothed": result.smoothed_xy,
             **{p.name: p.path_xy for p in result.planners if p.solved}}
    return CheckResult(job.key, metrics=metrics, timings=timings,
                       artifacts={"paths": {"occupied": blocked, "extent": grid.extent,
                                            "paths": paths, "start": start, "goal": goal}})
