"""The models of suite files (``scenarios/suites/*.yaml``): pydantic only, no behaviour.

A suite names scenarios (registry ids such as ``box-1m-v0`` or paths to scenario files), the
seeds and randomised variants to run each with, and the checks to run on each::

    name: smoke
    timeout_s: 240                  # per job
    tolerance: {rel: 0.05, abs: 1.0e-6}
    tolerances: {epe_px: {abs: 0.05}}   # per-metric overrides (name or fnmatch pattern)
    checks:                         # default checks of every scenario entry
      - {kind: stereo, frames: 2, backend: sgbm+wls}
    scenarios:
      - scenario: box-1m-v0
        seeds: [0]
        n_variants: 1               # variant 0 is the file as written, 1..n are sampled
      - scenario: calib-session-v0
        checks: [{kind: calibration}]
    sweep:                          # optional: one rig error swept over values
      axis: baseline_error
      values: [0.0, 0.02, 0.05]
      scenarios: [{scenario: box-2m-v0}]
      checks: [{kind: stereo, frames: 1}]

The check kinds are declared once, by the ``kind`` of the models in :data:`CheckModel`
(:data:`CHECK_KINDS` is derived from them; :mod:`sim.harness.checks` runs each kind), the matcher
backends once in :mod:`stereo.matcher_config`, the sweep axes once in :data:`SWEEP_AXES`.
Finding and loading suites and expanding them into jobs: :mod:`sim.harness.suite`.
"""

from __future__ import annotations

from fnmatch import fnmatchcase
from typing import Annotated, Literal, get_args

from pydantic import Field, field_validator, model_validator

from stereo.config import Config
from stereo.matcher_config import Backend


class _CheckBase(Config):
    name: str | None = Field(None, description="name in results (default: the kind)")
    timeout_s: float | None = Field(None, gt=0, description="overrides the suite's timeout")

    @property
    def label(self) -> str:
        return self.name or self.kind  # type: ignore[attr-defined]


class StereoCheck(_CheckBase):
    """Stereo accuracy on rendered frames against the true disparity and depth.

    It measures the matcher the scenario's robot runs (``agent.matcher``) unless the check
    says otherwise, explicitly: ``matcher`` a YAML path (relative to the suite: the whole
    :class:`stereo.matcher_config.MatcherConfig`) or inline fields laid over the scenario's,
    and ``backend`` (e.g. ``sgbm+wls``) over either.
    """

    kind: Literal["stereo"]
    frames: int = Field(2, ge=1)
    backend: Backend | None = None
    matcher: str | dict | None = Field(
        None, description="MatcherConfig: a YAML path (relative to the suite) or inline fields "
        "over the scenario's agent.matcher")
    range_bins: list[float] = Field([0.3, 1.0, 2.0, 3.0, 4.5], min_length=2,
                                    description="edges of the depth bins, m")
    drive: tuple[float, float] = Field((0.0, 0.0),
                                       description="(v m/s, omega rad/s) between frames")
    occupancy_resolution: float = Field(0.05, ge=0.01, le=1.0,
                                        description="m per cell of the scored map")


class CalibrationCheck(_CheckBase):
    """A rendered calibration session, calibrated and compared with the true rig."""

    kind: Literal["calibration"]
    views: int | None = Field(None, ge=5, description="override the scenario's number of views")


class PlanningCheck(_CheckBase):
    """A* on the true (inflated) map, cross-checked against OMPL's planners."""

    kind: Literal["planning"]
    resolution: float = Field(0.05, ge=0.01, le=1.0, description="m per cell of the true map")
    iterations: int = Field(2000, ge=1, description="per OMPL planner (seeded by the job's "
                            "seed: the result repeats exactly, unlike a time budget)")
    # planning.ompl_check.REPRODUCIBLE: the planners that can stop after a number of iterations
    planners: list[Literal["RRTstar", "BITstar"]] | None = Field(
        None, description="OMPL planners (default: both; PRM* is time-bound, never reproducible)")


#: The agents an episode check (and ``stereonav episode``) can drive with.
AGENTS = ("stereo", "oracle")


class EpisodeCheck(_CheckBase):
    """Closed-loop episodes with a given agent, run with the scenario's ``agent:`` settings
    (as ``stereonav episode`` runs them). ``matcher``, ``navigator``, ``follower``: explicit
    overrides, each None (the scenario's section), a YAML file of the whole section (relative
    to the suite) or inline fields laid over the scenario's section. ``calibrate_with``: a
    scenario (registry id or file) whose ``calibration_session:`` the stereo agent is calibrated
    with on this scenario's rig before it drives (``agent.calibration: session``)."""

    kind: Literal["episode"]
    agent: Literal[AGENTS] = "stereo"
    episodes: int = Field(1, ge=1)
    max_steps: int | None = Field(None, ge=1, description="cap on steps per episode")
    matcher: str | dict | None = Field(
        None, description="the stereo agent's MatcherConfig (None: the scenario's)")
    navigator: str | dict | None = Field(
        None, description="planning.settings.NavigatorConfig (None: the scenario's)")
    follower: str | dict | None = Field(
        None, description="planning.follow.FollowerConfig (None: the scenario's)")
    calibrate_with: str | None = Field(
        None, description="scenario whose calibration session calibrates the rig first")


#: Any check model; a check's ``kind`` picks its model in a suite file.
CheckModel = StereoCheck | CalibrationCheck | PlanningCheck | EpisodeCheck
CheckSpec = Annotated[CheckModel, Field(discriminator="kind")]
#: The check kinds, in the order of :data:`CheckModel`.
CHECK_KINDS: tuple[str, ...] = tuple(get_args(m.model_fields["kind"].annotation)[0]
                                     for m in get_args(CheckModel))


class SuiteScenario(Config):
    """One entry of a suite's ``scenarios`` (or its sweep's)."""

    scenario: str = Field(description="registry id or path to a scenario file")
    seeds: list[int] | None = Field(None, min_length=1,
                                    description="default: the scenario file's own seed")
    n_variants: int = Field(0, ge=0, description="sampled variants beyond the file as written")
    checks: list[CheckSpec] | None = Field(None, description="default: the suite's checks")


class Tolerance(Config):
    """A regression is a change for the worse by more than ``abs + rel·|baseline|``."""

    rel: float = Field(0.05, ge=0)
    abs: float = Field(1e-6, ge=0)


#: The rig errors a sweep can vary -> the unit of their values.
SWEEP_AXES = {"baseline_error": "relative", "camera_yaw": "rad", "principal_point": "px",
              "capture_skew": "s", "calibration_views": "views"}


class SweepSpec(Config):
    """One rig error swept over values; units: baseline_error relative (0.01 = 1 %),
    camera_yaw rad, principal_point px, capture_skew s (:data:`SWEEP_AXES`); or
    calibration_views: the stack calibrates from the scenario's session (its own or the
    default) with that many board poses, then drives (``agent.calibration: session``)."""

    axis: Literal[tuple(SWEEP_AXES)]
    values: list[float] = Field(min_length=1)
    scenarios: list[SuiteScenario] = Field(min_length=1)
    checks: list[CheckSpec] | None = None


class SuiteSpec(Config):
    name: str
    description: str = ""
    timeout_s: float = Field(600.0, gt=0, description="per job, s")
    tolerance: Tolerance = Tolerance()
    tolerances: dict[str, Tolerance] = Field(
        default_factory=dict, description="per metric name or fnmatch pattern")
    checks: list[CheckSpec] = Field(default_factory=list)
    scenarios: list[SuiteScenario] = Field(default_factory=list)
    sweep: SweepSpec | None = None
    thresholds: str | None = Field(
        None, description="the suite's derived thresholds (ThresholdsSpec), a path relative "
                          "to the suite file")

    @field_validator("name")
    @classmethod
    def _plain_name(cls, v: str) -> str:
        if not v or any(c in v for c in "/\\ "):
            raise ValueError("a suite name is a plain word (no slashes or spaces)")
        return v

    def entries(self) -> list[tuple[SuiteScenario, list, bool]]:
        """(entry, its checks, in the sweep?) for every scenario entry, defaults applied."""
        out = [(e, e.checks if e.checks is not None else self.checks, False)
               for e in self.scenarios]
        if self.sweep is not None:
            default = self.sweep.checks if self.sweep.checks is not None else self.checks
            out += [(e, e.checks if e.checks is not None else default, True)
                    for e in self.sweep.scenarios]
        return out

    @model_validator(mode="after")
    def _every_entry_has_checks(self) -> SuiteSpec:
        if not self.scenarios and self.sweep is None:
            raise ValueError("a suite needs scenarios or a sweep")
        for e, checks, _ in self.entries():
            if not checks:
                raise ValueError(f"scenario {e.scenario!r} has no checks (and the suite none)")
            labels = [c.label for c in checks]
            if len(set(labels)) != len(labels):
                raise ValueError(f"scenario {e.scenario!r}: two checks share a name; "
                                 "give them distinct 'name' fields")
        return self

    def tolerance_for(self, metric: str) -> Tolerance:
        """The tolerance of a metric: an exact entry, else the first matching pattern, else the
        suite's default."""
        if metric in self.tolerances:
            return self.tolerances[metric]
        for pattern, tol in self.tolerances.items():
            if fnmatchcase(metric, pattern):
                return tol
        return self.tolerance


class DerivedBound(Config):
    """One metric of one job in a thresholds file: the bound (``max`` for a metric where lower
    is better, ``min`` where higher is) and the spread over seeds it was derived from."""

    max: float | None = None
    min: float | None = None
    mean: float
    std: float = Field(ge=0, description="sample standard deviation over the seeds")
    worst: float = Field(description="the worst value over the seeds")
    n: int = Field(ge=1, description="seeds measured")

    @model_validator(mode="after")
    def _one_bound(self) -> DerivedBound:
        if (self.max is None) == (self.min is None):
            raise ValueError("give exactly one of max and min")
        return self


class ThresholdsSpec(Config):
    """A suite's thresholds file (``scenarios/thresholds/<suite>.yaml``), written by
    ``stereonav run SUITE --seeds N --derive-thresholds``: per job (its key without the seed,
    ``box-1m-v0/v0/stereo``) and metric, a bound at the mean plus ``k`` standard deviations over
    ``seeds`` seeds (each job's own seed s and the following ones, s .. s + seeds - 1) in the
    worse direction (rates: the worst value seen)."""

    format: Literal[1] = 1
    suite: str
    k: float = Field(gt=0)
    seeds: int = Field(ge=2)
    jobs: dict[str, dict[str, DerivedBound]] = Field(default_factory=dict)
