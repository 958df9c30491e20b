"""Executors: run jobs and yield their results as they complete.

Both run :func:`sim.harness.checks.run_job` on each job, one CPU per job with the same thread
settings (:data:`WORKER_ENV`), so the metrics are identical whichever executor ran them:

- :class:`LocalExecutor` (default): a process pool on this machine (``spawn`` start method, so
  MuJoCo's OpenGL context and OpenCV's thread pool never cross a fork).
- :class:`RayExecutor`: Ray tasks on an existing cluster (``address``) or on a local one it starts;
  ``ray`` is imported only here.

Both first check, in this process, that the packages the jobs import (:data:`JOB_PACKAGES`) are
installed: a missing one raises ``ModuleNotFoundError`` here (``stereonav run`` then names the
extra to install) instead of failing every job in its worker.

A job that raises is a failed result (``run_job`` catches it); one that runs past its time limit
plus :data:`HARD_GRACE_S` — stuck in native code, where the worker's own alarm cannot fire — is
killed and reported as timed out; a worker that dies fails the job it ran (when several ran, each
is retried alone to find which). Closing an executor (or leaving its ``with`` block, also on
Ctrl-C or SIGTERM) stops every worker it started: SIGTERM first, on which a running job unwinds
(its temporary folders removed) and its worker exits, then SIGKILL after :data:`STOP_GRACE_S`
for one stuck in native code. A local worker that gets SIGINT, SIGTERM or SIGHUP itself (sent
to the whole process group) does the same, without a traceback.
"""

from __future__ import annotations

import importlib.util
import logging
import multiprocessing
import os
import signal
import time
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from sim.harness.checks import CheckResult, failed, run_job
from sim.harness.suite import Job
from stereo.atomic import Interrupted

logger = logging.getLogger(__name__)

#: Environment of every worker: one thread per job (the pool provides the parallelism), so
#: results never depend on a machine's core count or on the executor.
WORKER_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
    "OPENCV_FOR_THREADS_NUM": "1",
}
#: Extra time beyond a job's own limit before its worker is killed, s.
HARD_GRACE_S = 15.0
#: Time a stopped worker gets to unwind its job (temporary folders...) before it is killed, s.
STOP_GRACE_S = 2.0
#: Packages the checks import in the workers (the ``[sim]`` extra); matplotlib too when a job
#: draws figures for a report.
JOB_PACKAGES = ("mujoco", "gymnasium", "ompl")


def require_job_packages(jobs: Sequence[Job]) -> None:
    """Raise ModuleNotFoundError (its ``name`` set) for the first package the jobs need that
    is not installed; nothing is imported."""
    names = JOB_PACKAGES + (("matplotlib",) if any(j.figures for j in jobs) else ())
    for name in names:
        if importlib.util.find_spec(name) is None:
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)


def _render_env() -> dict[str, str]:
    env = {"MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}
    env.update({k: os.environ[k] for k in env if k in os.environ})
    return env


def _longest_first(jobs: Sequence[Job]) -> deque[tuple[int, Job]]:
    """(index, job) pairs, the jobs expected to take longest first (ties: suite order)."""
    return deque(sorted(enumerate(jobs), key=lambda ij: -ij[1].cost))


_busy = False      # in a worker: a job is running
_stopping = False  # in a worker: a signal arrived; the ones after it must not cut the unwinding


def _on_worker_signal(signum: int, frame: object) -> None:
    """SIGINT, SIGTERM, SIGHUP in a worker (from the executor stopping it, or sent to the whole
    process group, often both): a running job unwinds first (its temporary folders go), an idle
    worker just exits; either way without a traceback."""
    global _stopping
    if _stopping:
        return
    _stopping = True
    if _busy:
        raise Interrupted(signum)
    os._exit(128 + signum)


def _init_worker(env: dict[str, str]) -> None:
    os.environ.update(env)
    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, _on_worker_signal)


def _run_in_worker(task: Callable[[Job], CheckResult], job: Job) -> CheckResult:
    global _busy
    _busy = True
    try:
        return task(job)
    except Interrupted as exc:  # unwound: now leave
        os._exit(128 + exc.signum)
    finally:
        _busy = False


def _killed(job: Job, started: float, now: float) -> CheckResult:
    return failed(job, f"timeout: killed after {now - started:.0f} s (limit {job.timeout_s:g} s;"
                  " stuck in native code)", elapsed=now - started)


class LocalExecutor:
    """A pool of ``workers`` processes on this machine.

    grace_s: time beyond a job's limit before its worker is killed. task: the picklable function
    run per job (:func:`run_job`; tests substitute misbehaving ones).
    """

    name = "local"

    def __init__(self, workers: int = 2, *, grace_s: float = HARD_GRACE_S,
                 task: Callable[[Job], CheckResult] = run_job):
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers = workers
        self.grace_s = grace_s
        self.task = task
        self._pool: ProcessPoolExecutor | None = None

    def _new_pool(self) -> ProcessPoolExecutor:
        self._kill_pool()
        self._pool = ProcessPoolExecutor(
            self.workers, mp_context=multiprocessing.get_context("spawn"),
            initializer=_init_worker, initargs=({**WORKER_ENV, **_render_env()},))
        return self._pool

    def _kill_pool(self) -> None:
        pool, self._pool = self._pool, None
        if pool is None:
            return
        processes = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for p in processes:  # SIGTERM first: a running job cleans up after itself
            if p.is_alive():
                p.terminate()
        deadline = time.monotonic() + STOP_GRACE_S
        for p in processes:
            p.join(timeout=max(0.0, deadline - time.monotonic()))
        for p in processes:  # stuck in native code
            if p.is_alive():
                p.kill()
        for p in processes:
            p.join(timeout=5)

    def run(self, jobs: Sequence[Job]) -> Iterator[tuple[int, CheckResult]]:
        """Yield ``(index into jobs, result)`` in completion order (longest jobs started
        first)."""
        require_job_packages(jobs)
        pending = _longest_first(jobs)
        running: dict[Future, tuple[int, Job, float]] = {}
        solo: set[int] = set()  # jobs running when a worker died: retried one at a time
        pool = self._new_pool()
        try:
            while pending or running:
                while pending and len(running) < self.workers:
                    if pending[0][0] in solo and running:
                        break
                    idx, job = pending.popleft()
                    running[pool.submit(_run_in_worker, self.task, job)] = (
                        idx, job, time.monotonic())
                    if idx in solo:
                        break
                next_deadline = min(t + j.timeout_s + self.grace_s for _, j, t in running.values())
                done, _ = wait(running, timeout=max(0.0, next_deadline - time.monotonic()),
                               return_when=FIRST_COMPLETED)
                broken = []
                for fut in done:
                    idx, job, t = running.pop(fut)
                    try:
                        yield idx, fut.result()
                    except BrokenProcessPool:
                        broken.append((idx, job, t))
                now = time.monotonic()
                overdue = [(f, v) for f, v in running.items()
                           if now - v[2] > v[1].timeout_s + self.grace_s]
                if not broken and not overdue:
                    continue
                for f, (idx, job, t) in overdue:
                    del running[f]
                    yield idx, _killed(job, t, now)
                # A restart stops the jobs running beside too. When a worker died, a job that
                # ran alone is the culprit; of several, each is retried alone.
                stopped = [running.pop(f) for f in list(running)]
                suspects = broken + stopped if broken else []
                if len(suspects) == 1:
                    idx, job, t = suspects[0]
                    yield idx, failed(job, "worker process died (crash or out of memory)",
                                      elapsed=now - t)
                    stopped = []
                elif suspects:
                    solo.update(idx for idx, _, _ in suspects)
                    stopped = suspects
                pending.extendleft((idx, job) for idx, job, _ in reversed(stopped))
                pool = self._new_pool()
        finally:
            self._kill_pool()

    def close(self) -> None:
        self._kill_pool()

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class RayExecutor:
    """Ray tasks of one CPU each on the cluster at ``address`` (``"auto"``, ``"ray://host:port"``,
    ...), or on a local cluster of ``num_cpus`` started here when ``address`` is None."""

    name = "ray"

    def __init__(self, address: str | None = None, num_cpus: int = 2, *,
                 grace_s: float = HARD_GRACE_S):
        import ray

        self._ray = ray
        self.grace_s = grace_s
        self._started = False
        env = {**WORKER_ENV, **_render_env()}
        if not ray.is_initialized():
            common = {"log_to_driver": False, "logging_level": logging.WARNING,
                      "configure_logging": False}
            if address:
                # An existing cluster: its workers get the environment through the job.
                ray.init(address=address, runtime_env={"env_vars": env}, **common)
            else:
                # A cluster started here inherits this process's environment: cheaper than a
                # runtime_env (about 3 s less before the first task runs).
                saved = {k: os.environ.get(k) for k in env}
                os.environ.update(env)
                try:
                    ray.init(num_cpus=num_cpus, include_dashboard=False, **common)
                finally:
                    for k, v in saved.items():
                        if v is None:
                            os.environ.pop(k, None)
                        else:
                            os.environ[k] = v
            self._started = True
        self._task = ray.remote(num_cpus=1, max_retries=0)(run_job)

    @property
    def slots(self) -> int:
        return max(1, int(self._ray.cluster_resources().get("CPU", 1)))

    def run(self, jobs: Sequence[Job]) -> Iterator[tuple[int, CheckResult]]:
        """Yield ``(index into jobs, result)`` in completion order; at most one task per CPU is
        in flight, so a task's time limit counts from when it really starts."""
        require_job_packages(jobs)
        ray = self._ray
        pending = _longest_first(jobs)
        running: dict[object, tuple[int, Job, float]] = {}
        slots = self.slots
        try:
            while pending or running:
                while pending and len(running) < slots:
                    idx, job = pending.popleft()
                    running[self._task.remote(job)] = (idx, job, time.monotonic())
                next_deadline = min(t + j.timeout_s + self.grace_s for _, j, t in running.values())
                done, _ = ray.wait(list(running), num_returns=1,
                                   timeout=max(0.0, next_deadline - time.monotonic()))
                for ref in done:
                    idx, job, t = running.pop(ref)
                    try:
                        yield idx, ray.get(ref)
                    except ray.exceptions.RayError as exc:
                        yield idx, failed(job, f"ray task failed: {type(exc).__name__}: "
                                          f"{str(exc).splitlines()[0]}",
                                          elapsed=time.monotonic() - t)
                now = time.monotonic()
                for ref, (idx, job, t) in list(running.items()):
                    if now - t > job.timeout_s + self.grace_s:
                        ray.cancel(ref, force=True)
                        del running[ref]
                        yield idx, _killed(job, t, now)
        finally:
            for ref in running:
                ray.cancel(ref, force=True)

    def close(self) -> None:
        if self._started:
            self._ray.shutdown()
            self._started = False

    def __enter__(self) -> RayExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def make_executor(kind: str, *, jobs: int = 2, address: str | None = None
                  ) -> LocalExecutor | RayExecutor:
    """``"local"`` (``jobs`` processes) or ``"ray"`` (cluster at ``address``, else a local one
    with ``jobs`` CPUs)."""
    if kind == "local":
        return LocalExecutor(jobs)
    if kind == "ray":
        return RayExecutor(address, num_cpus=jobs)
    raise ValueError(f"unknown executor {kind!r} (local or ray)")
