"""Where each metric stands: against its scenario's threshold and against the baseline.

A threshold is a bound on a metric whose better direction the check declares (``DIRECTIONS``):
``epe_px: 1.0`` means "at most 1 px" for a lower-is-better metric and ``success: 1.0`` "at least
1" for a higher-is-better one; ``{max: ...}`` / ``{min: ...}`` state the bound explicitly. A
regression is a change for the worse beyond the suite's tolerance (``abs + rel·|baseline|``); a NaN
where the baseline had a number is a regression too. Metrics without a direction are shown but
neither bounded nor compared.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from sim.harness.baseline import Baseline
from sim.harness.checks import HIGHER, LOWER, CheckResult
from sim.harness.suite import Job
from sim.scenario.suite_schema import SuiteSpec, Tolerance


@dataclass(frozen=True)
class Bound:
    """``value <= limit`` (op "<=") or ``value >= limit`` (op ">=")."""

    op: str
    limit: float

    def holds(self, value: float) -> bool:
        if math.isnan(value):
            return False
        return value <= self.limit if self.op == "<=" else value >= self.limit

    def __str__(self) -> str:
        return f"{self.op} {self.limit:g}"


def bound_from(spec: float | Mapping[str, float] | Bound, direction: str | None
               ) -> Bound | None:
    """A scenario's threshold entry as a bound (None when it cannot apply)."""
    if isinstance(spec, Bound):
        return spec
    if isinstance(spec, Mapping):
        if "max" in spec:
            return Bound("<=", float(spec["max"]))
        if "min" in spec:
            return Bound(">=", float(spec["min"]))
        return None
    if direction == LOWER:
        return Bound("<=", float(spec))
    if direction == HIGHER:
        return Bound(">=", float(spec))
    return None


def tighter(a: Bound | None, b: Bound | None) -> Bound | None:
    """The stricter of two bounds on one metric; ``a`` when they bound opposite sides."""
    if a is None or b is None or a.op != b.op:
        return a or b
    return min(a, b, key=lambda x: x.limit) if a.op == "<=" else max(a, b, key=lambda x: x.limit)


@dataclass(frozen=True)
class Verdict:
    """One metric of one job."""

    key: str
    metric: str
    value: float
    direction: str | None
    bound: Bound | None
    baseline: float | None
    regressed: bool

    @property
    def threshold_ok(self) -> bool | None:
        return None if self.bound is None else self.bound.holds(self.value)

    @property
    def status(self) -> str:
        """"fail" (threshold), "regress" (vs baseline), "pass" or "info"."""
        if self.threshold_ok is False:
            return "fail"
        if self.regressed:
            return "regress"
        if self.bound is not None or (self.baseline is not None and self.direction):
            return "pass"
        return "info"


def is_regression(value: float, reference: float, direction: str | None, rel: float,
                  abs_: float) -> bool:
    """Worse than ``reference`` by more than ``abs_ + rel·|reference|``."""
    if direction is None or math.isnan(reference):
        return False
    if math.isnan(value):
        return True
    worse = value - reference if direction == LOWER else reference - value
    return worse > abs_ + rel * abs(reference)


@dataclass(frozen=True)
class Evaluation:
    verdicts: list[Verdict]
    failed_jobs: list[tuple[str, str]]      # (job key, error)
    missing: list[tuple[str, str, float]]   # in the baseline, not measured: (key, metric, value)

    @property
    def ok(self) -> bool:
        return not self.problems()

    def problems(self) -> list[str]:
        """One line per job the run fails on, naming every reason (``; ``-separated)."""
        out = [f"{key}: job failed: {err}" for key, err in self.failed_jobs]
        reasons: dict[str, list[str]] = {}
        for v in self.verdicts:
            if v.status == "fail":
                reasons.setdefault(v.key, []).append(
                    f"{v.metric} = {v.value:.6g} misses its threshold {v.bound}")
            elif v.status == "regress":
                reasons.setdefault(v.key, []).append(
                    f"{v.metric} regressed: baseline {v.baseline:.6g}, now {v.value:.6g}")
        for key, metric, value in self.missing:
            reasons.setdefault(key, []).append(f"{metric} missing (baseline {value:.6g})")
        return out + [f"{key}: {'; '.join(items)}" for key, items in reasons.items()]


def evaluate(suite: SuiteSpec, pairs: Sequence[tuple[Job, CheckResult]],
             thresholds: Callable[[Job], Mapping[str, float | Mapping[str, float]]],
             direction_of: Callable[[str, str], str | None],
             baseline: Baseline | None,
             tolerance: Callable[[Job, str], Tolerance] | None = None) -> Evaluation:
    """Judge every metric of every finished job.

    thresholds(job): the job's threshold entries (metric -> bound spec or :class:`Bound`);
    entries naming metrics of other checks are ignored here.
    direction_of(kind, metric): which way is better.
    tolerance(job, metric): how far it may move for the worse against the baseline (default:
    the suite's ``tolerance_for``).
    """
    verdicts, failed_jobs, missing = [], [], []
    for job, result in pairs:
        if not result.ok:
            failed_jobs.append((job.key, result.error or "failed"))
            continue
        bounds = thresholds(job)
        ref = baseline.metrics.get(job.key, {}) if baseline is not None else {}
        for metric, value in sorted(result.metrics.items()):
            direction = direction_of(job.check.kind, metric)
            tol = tolerance(job, metric) if tolerance else suite.tolerance_for(metric)
            base = ref.get(metric)
            spec = bounds.get(metric)
            verdicts.append(Verdict(
                key=job.key, metric=metric, value=float(value), direction=direction,
                bound=None if spec is None else bound_from(spec, direction),
                baseline=base,
                regressed=base is not None and is_regression(float(value), base, direction,
                                                             tol.rel, tol.abs)))
        missing += [(job.key, m, v) for m, v in sorted(ref.items())
                    if m not in result.metrics and direction_of(job.check.kind, m)]
    return Evaluation(verdicts, failed_jobs, missing)

