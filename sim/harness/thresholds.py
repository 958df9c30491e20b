"""A suite's thresholds from the measured spread over seeds (``scenarios/thresholds/*.yaml``).

``stereonav run SUITE --seeds N --derive-thresholds`` runs every job with the seeds
``s .. s + N - 1`` and proposes, per job (:attr:`~sim.harness.suite.Job.seedless_key`) and metric
with a direction (:func:`sim.harness.checks.direction_of`), a bound in the worse direction:

- ``mean + K·std`` (``std`` the sample standard deviation over the seeds; ``K`` = :data:`K`
  unless ``--k`` says otherwise), never tighter than the worst value seen, so every seed the
  bound was derived from meets it;
- rates (``*_rate``, fractions of episodes such as ``success_rate``): the worst value seen;
- a metric that was NaN (not measurable) for some seed gets no bound;
- a job that missed a threshold of its scenario or check (:func:`sim.harness.regression
  .thresholds_for` without the file) for some seed gets no entry: it is held to those alone
  until it meets them and is derived again.

The file (:class:`~sim.scenario.suite_schema.ThresholdsSpec`) keeps the mean, std, worst and
number of seeds beside each bound. A run holds each job to its entry as well as to its
scenario's ``thresholds:`` (the stricter of two bounds on one metric wins), and a metric's
baseline tolerance is widened to its ``std`` where the suite's tolerance is smaller: a change
within the seed-to-seed spread is not a regression. Trimmed runs (``--max-frames``) are held to
none of it (their jobs are not the jobs it was derived from).
"""

from __future__ import annotations

import os
from collections import defaultdict
from collections.abc import Collection, Sequence
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import yaml

from sim.harness import checks
from sim.harness.checks import LOWER, CheckResult
from sim.harness.suite import Job
from sim.scenario.suite_schema import DerivedBound, SuiteSpec, ThresholdsSpec
from stereo.atomic import write_text_atomic
from stereo.config import load_config
from stereo.errors import ConfigError, InputFileError

#: Standard deviations between the mean and a derived bound, unless told otherwise.
K = 3.0


def thresholds_path(suite: SuiteSpec, suite_path: Path) -> Path | None:
    """The file the suite's ``thresholds:`` names, relative to the suite file (the shipped
    suites name ``../thresholds/<suite>.yaml``, ``scenarios/thresholds/``). None: it names none."""
    if suite.thresholds is None:
        return None
    return (suite_path.resolve().parent / suite.thresholds).resolve()


def load_thresholds(path: Path, jobs: Sequence[Job]) -> ThresholdsSpec:
    """Load and check a thresholds file against the suite's jobs: every entry names a job of the
    suite (its key without the seed) and a metric that job's check produces, bounded in the
    metric's worse direction. Problems raise InputFileError / ConfigError naming the file."""
    if not path.is_file():
        raise InputFileError(f"{path}: thresholds file not found (the suite's thresholds:; "
                             "--derive-thresholds writes it)")
    spec = load_config(ThresholdsSpec, path)
    kinds = {job.seedless_key: job.check.kind for job in jobs}
    for key, metrics in spec.jobs.items():
        if key not in kinds:
            raise ConfigError(f"{path}: jobs: {key}: no job of the suite has this name "
                              "(derive the file again)")
        for metric, bound in metrics.items():
            direction = checks.direction_of(kinds[key], metric)
            if direction is None:
                raise ConfigError(f"{path}: jobs: {key}: {metric}: no {kinds[key]} check "
                                  "produces this metric")
            wanted = "max" if direction == LOWER else "min"
            if getattr(bound, wanted) is None:
                raise ConfigError(f"{path}: jobs: {key}: {metric}: lower is "
                                  f"{'better' if direction == LOWER else 'worse'}: give "
                                  f"{wanted}, not {'min' if wanted == 'max' else 'max'}")
    return spec


def derive_bound(values: Sequence[float], direction: str, metric: str, k: float = K
                 ) -> DerivedBound | None:
    """The bound of one metric of one job over its seeds (see the module docstring); None when
    some value is NaN or infinite."""
    v = np.asarray(values, np.float64)
    if v.size == 0 or not np.isfinite(v).all():
        return None
    mean = float(v.mean())
    std = float(v.std(ddof=1)) if v.size > 1 else 0.0
    lower = direction == LOWER
    worst = float(v.max() if lower else v.min())
    if metric.endswith("_rate"):
        limit = worst
    else:
        limit = max(mean + k * std, worst) if lower else min(mean - k * std, worst)
    return DerivedBound(**{"max" if lower else "min": limit}, mean=mean, std=std, worst=worst,
                        n=int(v.size))


def derive(suite: str, pairs: Sequence[tuple[Job, CheckResult]], seeds: int, k: float = K,
           exclude: Collection[str] = ()) -> ThresholdsSpec:
    """A thresholds file from the results of a run over ``seeds`` seeds (failed jobs left out:
    the caller refuses to derive from a run that has any). exclude: job keys (with their seed)
    that missed a threshold of their scenario or check: their job gets no entry, for no seed
    (the spread of a job that does not work is no reference: a stereo episode that stops at a
    door would bound the path length of one that drives through it)."""
    values: dict[tuple[str, str], list[float]] = defaultdict(list)
    kinds = {}
    failing = {job.seedless_key for job, _ in pairs if job.key in exclude}
    for job, result in pairs:
        if not result.ok or job.seedless_key in failing:
            continue
        kinds[job.seedless_key] = job.check.kind
        for metric, value in result.metrics.items():
            values[job.seedless_key, metric].append(float(value))
    jobs: dict[str, dict[str, DerivedBound]] = defaultdict(dict)
    for (key, metric), vs in sorted(values.items()):
        direction = checks.direction_of(kinds[key], metric)
        bound = None if direction is None else derive_bound(vs, direction, metric, k)
        if bound is not None:
            jobs[key][metric] = bound
    return ThresholdsSpec(suite=suite, k=k, seeds=seeds, jobs=dict(jobs))


def write_thresholds(spec: ThresholdsSpec, path: str | os.PathLike[str]) -> None:
    """Write the file atomically, with a header saying how it was made."""
    header = (f"# Derived by `stereonav run {spec.suite} --seeds {spec.seeds} "
              f"--derive-thresholds` on {datetime.now(UTC).date()}: per job (its key without "
              f"the seed)\n# and metric, a bound {spec.k:g} std beyond the mean over the seeds "
              "in the worse direction (rates: the worst seen).\n"
              "# See sim/harness/thresholds.py.\n")
    doc = spec.model_dump(mode="json", exclude_none=True)
    for metrics in doc["jobs"].values():  # the bound exact, its provenance readable
        for entry in metrics.values():
            entry.update({k: float(f"{entry[k]:.4g}") for k in ("mean", "std", "worst")})
    write_text_atomic(Path(path), header + yaml.safe_dump(doc, sort_keys=False, width=100,
                                                          default_flow_style=None))
