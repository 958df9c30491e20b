"""The check registry and the one function every executor runs: :func:`run_job`.

A check kind (:data:`~sim.scenario.suite_schema.CHECK_KINDS`) is run by ``run`` of
``sim.harness.check_<kind>`` (:data:`CHECKS`): it takes a :class:`~sim.harness.suite.Job` and
returns a :class:`CheckResult`. Modules are imported only when a job of their kind runs, so a
worker loads only what its job needs. Each check module also declares ``DIRECTIONS``: metric
name (or fnmatch pattern) -> ``"lower"`` / ``"higher"`` (which way is better), used for thresholds
and baselines; a per-range-bin metric ``name[lo-hi m]`` goes the way ``name`` goes. A module may
declare ``THRESHOLDS`` too: metric -> bound every job of its kind outside a sweep is held to
unless the scenario's ``thresholds:`` set that metric.
"""

from __future__ import annotations

import contextlib
import importlib
import signal
import threading
import time
import traceback
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field, replace
from fnmatch import fnmatchcase
from typing import Any

from sim.harness.suite import Job
from sim.scenario.suite_schema import CHECK_KINDS

#: check kind -> ``"module:function"`` running it: ``run`` of ``sim.harness.check_<kind>``.
CHECKS: dict[str, str] = {kind: f"sim.harness.check_{kind}:run" for kind in CHECK_KINDS}

LOWER, HIGHER = "lower", "higher"


@dataclass(frozen=True)
class CheckResult:
    """What one job produced.

    metrics: name -> value; deterministic (same job, same versions -> same values), compared
        with thresholds and the baseline. NaN means "not measurable" (e.g. no valid pixels).
    artifacts: plot data for the report (small numpy arrays, lists, numbers), by figure kind;
        PNG bytes instead once drawn (``Job.figures``).
    timings: stage -> s (wall clock; never compared), ``total`` always present.
    error: ``"<ExceptionType>: <message>"`` when the job failed (metrics then may be partial).
    """

    key: str
    metrics: dict[str, float] = field(default_factory=dict)
    artifacts: dict[str, Any] = field(default_factory=dict)
    timings: dict[str, float] = field(default_factory=dict)
    error: str | None = None
    traceback: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


class JobTimeout(Exception):
    """A job ran past its time limit."""


def _target(kind: str) -> Callable[[Job], CheckResult]:
    try:
        module, func = CHECKS[kind].split(":")
    except KeyError:
        raise KeyError(f"unknown check kind {kind!r} (known: {', '.join(CHECKS)})") from None
    return getattr(importlib.import_module(module), func)


def directions(kind: str) -> Mapping[str, str]:
    """The ``DIRECTIONS`` table of a check kind's module."""
    module = CHECKS[kind].split(":")[0]
    return importlib.import_module(module).DIRECTIONS


def default_thresholds(kind: str) -> Mapping[str, float]:
    """The ``THRESHOLDS`` table of a check kind's module (empty when it declares none)."""
    module = CHECKS[kind].split(":")[0]
    return getattr(importlib.import_module(module), "THRESHOLDS", {})


def direction_of(kind: str, metric: str) -> str | None:
    """``"lower"``, ``"higher"`` or None (informational) for one metric of a check kind."""
    table = directions(kind)
    for name in (metric, metric.split("[", 1)[0]):
        if name in table:
            return table[name]
    return next((d for pat, d in table.items() if fnmatchcase(metric, pat)), None)


@contextlib.contextmanager
def _time_limit(seconds: float) -> Iterator[None]:
    """Raise JobTimeout in this thread after ``seconds`` (main thread only; else no limit —
    the executor's hard limit still applies)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def expire(signum, frame):
        raise JobTimeout(f"ran past its time limit of {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    outer, _ = signal.setitimer(signal.ITIMER_REAL, seconds)  # someone else's alarm (pytest)
    t0 = time.monotonic()
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if outer > 0:  # put the outer alarm back with what is left of it
            signal.setitimer(signal.ITIMER_REAL, max(outer - (time.monotonic() - t0), 1e-3))


def failed(job: Job, error: str, tb: str | None = None, elapsed: float = float("nan")
           ) -> CheckResult:
    """The result of a job that did not complete."""
    return CheckResult(key=job.key, timings={"total": elapsed}, error=error, traceback=tb)


def run_job(job: Job) -> CheckResult:
    """Run one job in this process; never raises (a failure is a result with ``error`` set)."""
    t0 = time.perf_counter()
    try:
        with _time_limit(job.timeout_s):
            result = _target(job.check.kind)(job)
    except JobTimeout as exc:
        return failed(job, f"timeout: {exc}", None, time.perf_counter() - t0)
    except Exception as exc:
        return failed(job, f"{type(exc).__name__}: {exc}", traceback.format_exc(),
                      time.perf_counter() - t0)
    timings = dict(result.timings)
    if job.figures:
        from sim.harness.figures import FIGURES, draw_artifacts

        t1 = time.perf_counter()
        kept = {k: v for k, v in result.artifacts.items() if k not in FIGURES}  # words
        result = replace(result, artifacts={**kept, **draw_artifacts(result.artifacts, job.key)})
        timings["figures"] = time.perf_counter() - t1
    return replace(result, timings={**timings, "total": time.perf_counter() - t0})
