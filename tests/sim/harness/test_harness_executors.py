"""Executors: local pool and Ray give the same results; failures and hangs stay contained."""

import json
import os
import time

import harness_tasks
import pytest

from sim.harness.executors import LocalExecutor, RayExecutor
from sim.harness.runner import SuiteRun, run_suite_jobs
from sim.harness.suite import expand_jobs, load_suite

BOX = """
obstacles: [{type: box, pose: {x: 1.5, y: 0.0}, size: [0.4, 0.6, 0.5]}]
rig: {resolution: [320, 240]}
"""
SUITE = """
name: ex
checks: [{kind: stereo, frames: 1, matcher: {num_disparities: 64}}]
scenarios:
  - {scenario: box.yaml, seeds: [0, 2]}
  - {scenario: box.yaml, seeds: [3], checks: [{kind: stereo, matcher: missing.yaml}]}
  - {scenario: box.yaml, seeds: [4], checks: [{kind: stereo, timeout_s: 0.001}]}
"""


@pytest.fixture(scope="module")
def jobs(tmp_path_factory):
    d = tmp_path_factory.mktemp("ex")
    (d / "box.yaml").write_text(BOX)
    (d / "ex.yaml").write_text(SUITE)
    suite, path = load_suite(d / "ex.yaml")
    return expand_jobs(suite, path)


def _run(executor, jobs, path=None):
    run = SuiteRun("ex", jobs, executor.name)
    for _ in run_suite_jobs(run, executor, results_path=path):
        pass
    return run


def _check_outcome(run):
    results = [r for _, r in run.pairs()]
    assert run.complete and len(results) == 4
    assert results[0].ok and results[1].ok and results[0].metrics != results[1].metrics
    assert "InputFileError" in results[2].error
    assert results[3].error.startswith("timeout")


@pytest.fixture(scope="module")
def local_run(jobs, tmp_path_factory):
    path = tmp_path_factory.mktemp("res") / "results.json"
    with LocalExecutor(2) as ex:
        run = _run(ex, jobs, path)
    return run, path


def test_local_pool_contains_failures_and_keeps_results_current(local_run):
    run, path = local_run
    _check_outcome(run)
    saved = json.loads(path.read_text())
    assert saved["complete"] and [r["status"] for r in saved["results"]] == [
        "ok", "ok", "failed", "failed"]


def test_ray_gives_the_same_metrics_as_the_local_pool(local_run, jobs):
    import ray

    before = os.environ.get("OMP_NUM_THREADS")

    def worker_threads():
        return os.environ.get("OMP_NUM_THREADS"), os.environ.get("MUJOCO_GL")

    with RayExecutor(num_cpus=2) as ex:
        run = _run(ex, jobs)
        assert ray.get(ray.remote(num_cpus=1)(worker_threads).remote()) == ("1", "egl")
    assert os.environ.get("OMP_NUM_THREADS") == before  # this process's environment is restored
    _check_outcome(run)
    assert [r.metrics for _, r in run.pairs()] == [r.metrics for _, r in local_run[0].pairs()]


def test_a_job_stuck_in_native_code_is_killed_and_the_rest_finish(jobs):
    picked = [jobs[0].__class__(**{**jobs[0].__dict__, "seed": s, "timeout_s": 3.0})
              for s in (1, 5, 6)]
    t0 = time.monotonic()
    with LocalExecutor(2, grace_s=0.5, task=harness_tasks.stuck_or_run) as ex:
        run = _run(ex, picked)
    results = [r for _, r in run.pairs()]
    assert "killed" in results[0].error
    assert results[1].ok and results[2].ok
    assert time.monotonic() - t0 < 60


def test_a_crashing_worker_fails_only_its_job(jobs):
    picked = [jobs[0].__class__(**{**jobs[0].__dict__, "seed": s}) for s in (1, 5, 6, 7)]
    with LocalExecutor(2, task=harness_tasks.crash_or_run) as ex:
        results = [r for _, r in _run(ex, picked).pairs()]
    assert "worker process died" in results[0].error
    assert all(r.ok for r in results[1:]), [r.error for r in results[1:]]


def test_an_interrupted_run_keeps_what_it_has(jobs, tmp_path):
    path = tmp_path / "results.json"
    run = SuiteRun("ex", jobs[:2], "local")
    with LocalExecutor(1, task=harness_tasks.echo) as ex:
        stream = run_suite_jobs(run, ex, results_path=path)
        next(stream)
        stream.close()  # what Ctrl-C does to the loop
    saved = json.loads(path.read_text())
    assert not saved["complete"] and saved["jobs_done"] == 1
    assert [r["status"] for r in saved["results"]] == ["ok", "pending"]


@pytest.mark.parametrize("kind", ["local", "ray"])
def test_a_missing_job_package_is_raised_here_before_any_job_starts(jobs, monkeypatch, kind):
    """Not a failed job per worker: the ModuleNotFoundError stereonav turns into its one-line
    message naming the extra."""
    from sim.harness import executors

    monkeypatch.setattr(executors, "JOB_PACKAGES", ("stereonav_no_such_package",))
    ran = []
    monkeypatch.setattr(executors, "_longest_first", lambda js: ran.append(js))
    ex = LocalExecutor(1, task=harness_tasks.echo) if kind == "local" else object.__new__(
        RayExecutor)  # run() checks before it uses the cluster: none is started
    with pytest.raises(ModuleNotFoundError) as info:
        next(ex.run(jobs))
    assert info.value.name == "stereonav_no_such_package" and ran == []
