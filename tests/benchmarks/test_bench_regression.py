"""The regression harness: the smoke suite's wall time on the local pool and on Ray.

Targets (issue: regression harness): smoke under 5 minutes with ``--jobs 2``; Ray on a local
cluster of 2 CPUs within 1.3x of the local executor on the same suite, and the same metrics
from both. The 1.3x compares running the jobs (pool or cluster up, workers started cold in both);
starting a Ray cluster (about 6 s here; none with ``--address`` of a running one) is reported
beside it.
"""

from __future__ import annotations

import time

from sim.harness.regression import run_regression
from sim.harness.summary import timing_rows

SMOKE_BUDGET_S = 300.0
RANDOM = ("ompl_best_length_m",)


def _run(executor: str, tmp_path, max_frames=None):
    t0 = time.perf_counter()
    outcome = run_regression("smoke", executor=executor, jobs=2, max_frames=max_frames,
                             results_path=tmp_path / f"{executor}.json")
    return outcome, time.perf_counter() - t0


def _metrics(outcome):
    return {job.key: {k: v for k, v in r.metrics.items() if k not in RANDOM}
            for job, r in outcome.run.pairs()}


def test_smoke_suite_local_and_ray(report, tmp_path):
    _run("local", tmp_path, max_frames=1)  # warm-up: compiled-kernel caches, file cache
    local, t_local = _run("local", tmp_path)
    ray, t_ray = _run("ray", tmp_path)
    assert local.run.complete and ray.run.complete
    assert _metrics(local) == _metrics(ray)
    report("smoke suite, local pool --jobs 2 (wall)", t_local, "s", SMOKE_BUDGET_S, target=1.0)
    report("smoke suite jobs, Ray local cluster 2 CPUs vs local pool", ray.run.wall_s, "s",
           local.run.wall_s, target=1.3)
    report("smoke suite, Ray local cluster 2 CPUs (wall, cluster start included)", t_ray, "s",
           t_local)
    headers, rows = timing_rows(local.run.pairs())
    for row in rows:
        label, jobs, mean_s = row[0], row[1], row[2]
        stages = ", ".join(f"{h[:-2]} {v:.2f}" for h, v in zip(headers[4:], row[4:], strict=True)
                           if v != "")
        report(f"smoke time per check: {label} ({jobs} jobs; mean s per stage: {stages})",
               mean_s, "s", t_local)
