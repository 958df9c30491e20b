"""Regression runs: a suite's jobs on an executor, judged against thresholds and a baseline.

The harness itself lives in :mod:`sim.harness` (suite files, checks, executors, baselines,
reports); this module composes it into the one call the CLI (``stereonav run``) and tests make::

    outcome = run_regression("smoke", jobs=2, report_dir="out/smoke")
    if not outcome.ok:
        print("\\n".join(outcome.evaluation.problems()))
"""

from __future__ import annotations

import contextlib
import functools
import os
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

from sim.harness import checks
from sim.harness import store as results_store
from sim.harness.baseline import Baseline, default_baseline_path, load_baseline, write_baseline
from sim.harness.executors import make_executor, require_job_packages
from sim.harness.junit import write_junit
from sim.harness.report import write_report
from sim.harness.runner import SuiteRun, run_suite_jobs
from sim.harness.suite import Job, SuiteSpec, expand_jobs, load_suite
from sim.harness.thresholds import K, derive, load_thresholds, thresholds_path, write_thresholds
from sim.harness.verdicts import Bound, Evaluation, bound_from, evaluate, tighter
from sim.scenario.suite_schema import ThresholdsSpec, Tolerance
from stereo.atomic import OutputSet
from stereo.errors import ConfigError, InputFileError, OutputError
from stereo.outputs import check_outputs, file_output, folder_output

T = TypeVar("T")
Progress = Callable[[Iterable[T], int, str], Iterator[T]]


@dataclass(frozen=True)
class RegressionOutcome:
    suite: SuiteSpec
    suite_path: Path
    run: SuiteRun
    evaluation: Evaluation
    baseline: Baseline | None
    baseline_path: Path
    baseline_written: bool
    baseline_kept: list[str]   # job keys whose old baseline entries were kept (job failed)
    report_path: Path | None
    results_path: Path
    #: The report, baseline, JUnit file or results store could not be written after the run
    #: (a full disk...): none of them was; the caller shows the run, then raises it.
    write_error: OutputError | None = None
    #: ``update_baseline`` without ``force`` on a run with failed jobs or missed thresholds:
    #: the baseline was not written (the evaluation's problems say why).
    baseline_refused: bool = False
    #: ``derive_thresholds``: what was derived (None when a job failed: nothing is written)
    #: and where it was written.
    derived: ThresholdsSpec | None = None
    derived_path: Path | None = None

    @property
    def ok(self) -> bool:
        """Complete, no failed job, every threshold met, nothing regressed."""
        return self.run.complete and self.evaluation.ok


@functools.lru_cache(maxsize=256)
def _thresholds(scenario: str) -> dict[str, float]:
    from sim.scenario.loading import load_scenario

    return dict(load_scenario(scenario).thresholds)


def thresholds_for(job: Job, derived: ThresholdsSpec | None = None) -> dict[str, Bound]:
    """The bounds a job is held to, metric -> :class:`Bound`.

    Outside sweeps: its check kind's ``THRESHOLDS`` (:func:`sim.harness.checks
    .default_thresholds`), replaced metric by metric by its scenario's ``thresholds:``; sweep
    jobs inject errors on purpose and get neither. Then the suite's derived thresholds
    (``derived``, the job's entry by :attr:`Job.seedless_key`), the stricter bound winning.
    A trimmed job (``max_frames``) gets only its scenario's, and an episode cut short none.
    """
    kind = job.check.kind
    if job.sweep is not None:
        specs = {}
    elif job.max_frames is not None:
        specs = {} if kind == "episode" else _thresholds(job.scenario)
    else:
        specs = {**checks.default_thresholds(kind), **_thresholds(job.scenario)}
    bounds = {m: b for m, spec in specs.items()
              if (b := bound_from(spec, checks.direction_of(kind, m))) is not None}
    if derived is not None and job.max_frames is None:
        for metric, d in derived.jobs.get(job.seedless_key, {}).items():
            bound = Bound("<=", d.max) if d.max is not None else Bound(">=", d.min)
            bounds[metric] = tighter(bounds.get(metric), bound)
    return bounds


def tolerance_for(suite: SuiteSpec, job: Job, metric: str,
                  derived: ThresholdsSpec | None = None) -> Tolerance:
    """The suite's tolerance of a metric, its ``abs`` widened to the metric's spread over seeds
    (its ``std`` in the derived thresholds) where that is larger."""
    tol = suite.tolerance_for(metric)
    entry = (derived.jobs.get(job.seedless_key, {}).get(metric)
             if derived is not None and job.max_frames is None else None)
    return tol if entry is None or entry.std <= tol.abs else Tolerance(rel=tol.rel, abs=entry.std)


def check_threshold_names(jobs: list[Job]) -> None:
    """A threshold must name a metric some check of its scenario produces (typos are errors)."""
    for scenario in dict.fromkeys(job.scenario for job in jobs):
        unknown = [m for m in _thresholds(scenario)
                   if not any(checks.direction_of(k, m) for k in checks.CHECKS)]
        if unknown:
            raise ConfigError(f"{scenario}: thresholds: no check produces "
                              f"{', '.join(sorted(unknown))}")


def run_regression(suite_ref: str | os.PathLike[str], *, executor: str = "local", jobs: int = 2,
                   address: str | None = None, report_dir: str | os.PathLike[str] | None = None,
                   results_path: str | os.PathLike[str] | None = None,
                   baseline_path: str | os.PathLike[str] | None = None,
                   update_baseline: bool = False, force: bool = False,
                   max_frames: int | None = None,
                   store: results_store.StoreLocation | None = None,
                   junit_path: str | os.PathLike[str] | None = None,
                   seeds: int | None = None, derive_thresholds: bool = False,
                   thresholds_out: str | os.PathLike[str] | None = None, k: float = K,
                   progress: Progress | None = None) -> RegressionOutcome:
    """Run a suite (name or path) and judge it.

    results_path: where results.json is kept current (default: ``<report_dir>/results.json``,
        else ``out/runs/<suite>/results.json``).
    baseline_path: default ``scenarios/baselines/<suite>.json``; ``update_baseline`` rewrites it
        with this run's metrics (after the run, together with the report: both or neither; a
        failure to write them is the outcome's ``write_error``), unless a job failed or a
        threshold was missed (``baseline_refused``) and not ``force``. A ``baseline_path`` given
        without ``update_baseline`` must exist (InputFileError before any job starts).
    Every output location is checked before any job starts (an OutputError naming the option).
    max_frames: cap on frames/steps per job (trimmed runs; not for baselines of full runs).
    store: the results store the complete run is appended to (None: none), in one
        transaction committed together with the report, baseline and ``junit_path`` (JUnit
        XML); a damaged store or one of a newer schema is an InputFileError before any job.
    seeds: run every job with ``seeds`` seeds from its own (:func:`expand_jobs`); the jobs of
        other seeds have no baseline entries (``update_baseline`` writes those of the suite's
        own seeds), the suite's thresholds file holds them all.
    derive_thresholds: propose the suite's thresholds from this run's spread over ``seeds``
        (>= 2) seeds, ``k`` standard deviations beyond the mean (:mod:`sim.harness.thresholds`),
        and write them to ``thresholds_out`` (default: the file the suite's ``thresholds:``
        names), atomically, unless a job failed; the run is then judged against the scenarios'
        thresholds only (no baseline, not the file it replaces).
    progress: wraps the stream of results, e.g. ``stereo.cli.common.progress``.
    On Ctrl-C the results so far are kept (results.json, and the report when asked for), then
    KeyboardInterrupt propagates.
    """
    suite, suite_path = load_suite(suite_ref)
    job_list = expand_jobs(suite, suite_path, max_frames=max_frames,
                           figures=report_dir is not None, seeds=seeds)
    check_threshold_names(job_list)
    require_job_packages(job_list)  # before any file is written or worker started
    # a baseline records the jobs of the suite's own seeds, whatever else ran
    own_keys = ({j.key for j in expand_jobs(suite, suite_path, max_frames=max_frames)}
                if seeds is not None and update_baseline else None)
    named = thresholds_path(suite, suite_path)
    derived_path = None
    if derive_thresholds:
        if max_frames is not None:
            raise ConfigError("--derive-thresholds: not with --max-frames (a trimmed run's jobs "
                              "are not the suite's)")
        if (seeds or 1) < 2:
            raise ConfigError("--derive-thresholds needs --seeds N with N >= 2 (a spread over "
                              "seeds)")
        derived_path = Path(thresholds_out) if thresholds_out is not None else named
        if derived_path is None:
            raise ConfigError(f"--derive-thresholds: {suite_path} names no thresholds: file "
                              "(give one: --derive-thresholds FILE)")
        held = None
    else:
        held = load_thresholds(named, job_list) if named is not None else None
    base_path = Path(baseline_path) if baseline_path else default_baseline_path(suite.name)
    if baseline_path is not None and not update_baseline and not base_path.is_file():
        raise InputFileError(f"--baseline {base_path}: file not found (a run compares with an "
                             f"existing baseline; --update-baseline writes one)")
    baseline = load_baseline(base_path)
    if results_path is None:
        results_path = (Path(report_dir) if report_dir else Path("out/runs") / suite.name
                        ) / "results.json"
    results_path = Path(results_path)
    report = Path(report_dir) if report_dir is not None else None
    check_outputs([
        folder_output("--report", report, reuse=True),
        file_output("--results", results_path, (".json",)),
        *(file_output("--report", report / name)
          for name in ("index.html", "results.json", "trends.html")
          if report is not None and report / name != results_path),
        file_output("--baseline", base_path if update_baseline else None, (".json",)),
        file_output("--junit", junit_path, (".xml",)),
        file_output("--derive-thresholds", derived_path, (".yaml", ".yml")),
        file_output(store.option if store else "--store", store.path if store else None,
                    results_store.SUFFIXES)])
    if store is not None:
        results_store.check_store(store)
    run = SuiteRun(suite.name, job_list, executor,
                   meta={"suite_file": str(suite_path), "workers": jobs,
                         "max_frames": max_frames, "seeds": seeds})

    def judge() -> Evaluation:
        return evaluate(suite, run.pairs(), lambda job: thresholds_for(job, held),
                        checks.direction_of,
                        None if update_baseline or derive_thresholds else baseline,
                        lambda job, metric: tolerance_for(suite, job, metric, held))

    with make_executor(executor, jobs=jobs, address=address) as ex:
        results = run_suite_jobs(run, ex, results_path=results_path)
        stream = progress(results, len(job_list), f"suite {suite.name}") if progress else results
        try:
            for _ in stream:
                pass
        except KeyboardInterrupt:
            results.close()
            if report_dir is not None:
                with contextlib.suppress(OutputError):  # the interruption is what to report
                    write_report(report_dir, suite, run, judge())
            raise
        finally:
            results.close()
    evaluation = judge()
    refused = update_baseline and not force and bool(evaluation.problems())
    derived = (derive(suite.name, run.pairs(), seeds, k,
                      exclude={v.key for v in evaluation.verdicts if v.status == "fail"})
               if derive_thresholds and run.complete and not evaluation.failed_jobs else None)
    kept: list[str] = []
    report_path = None
    try:
        # the store commits first: a failure there discards the staged files too
        with OutputSet(), (results_store.appending(store, run, evaluation)
                           if store is not None and run.complete
                           else contextlib.nullcontext(None)) as stored:
            if update_baseline and not refused:
                kept = write_baseline(run, base_path, previous=baseline, only=own_keys)
            if derived is not None:
                write_thresholds(derived, derived_path)
            if report_dir:
                report_path = write_report(report_dir, suite, run, evaluation, stored)
            if junit_path is not None:
                write_junit(junit_path, run, evaluation)
        error = None
    except OutputError as exc:
        kept, report_path, error, derived = [], None, exc, None
    return RegressionOutcome(suite, suite_path, run, evaluation, baseline, base_path,
                             update_baseline and not refused and error is None, kept,
                             report_path, results_path, error, refused, derived, derived_path)
