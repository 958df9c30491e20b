"""Suite files (``scenarios/suites/*.yaml``) and their expansion into jobs.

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

A :class:`Job` is one (scenario, variant, seed, check[, sweep value]); its :attr:`Job.key` names
it in results, baselines and reports.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from stereo.config import Config, load_config
from stereo.errors import InputFileError

#: Where suite files and baselines live, relative to the repository root.
SCENARIOS_DIR = Path(__file__).resolve().parents[2] / "scenarios"
SUITES_DIR = SCENARIOS_DIR / "suites"
BASELINES_DIR = SCENARIOS_DIR / "baselines"


class _CheckBase(Config):
    name: str | None = Field(None, description="name in results (default: the kind)")
    timeout_s: float | None = Field(None, gt=0, description="overrides the suite's timeout")

    @property
    def label(self) -> str:
        return self.name or self.kind  # type: ignore[attr-defined]


class StereoCheck(_CheckBase):
    """Stereo accuracy on rendered frames against the true disparity and depth."""

    kind: Literal["stereo"]
    frames: int = Field(2, ge=1)
    backend: Literal["sgbm", "sgbm+wls", "bm"] = "sgbm+wls"
    matcher: str | dict | None = Field(
        None, description="MatcherConfig: a YAML path (relative to the suite) or inline fields")
    range_bins: list[float] = Field([0.3, 1.0, 2.0, 3.0, 4.5], min_length=2,
                                    description="edges of the depth bins, m")
    drive: tuple[float, float] = Field((0.0, 0.0),
                                       description="(v m/s, omega rad/s) between frames")
    occupancy_resolution: float = Field(0.05, gt=0, description="m per cell of the scored map")


class CalibrationCheck(_CheckBase):
    """A rendered calibration session, calibrated and compared with the true rig."""

    kind: Literal["calibration"]
    views: int | None = Field(None, ge=5, description="override the scenario's number of views")


class PlanningCheck(_CheckBase):
    """A* on the true (inflated) map, cross-checked against OMPL's planners."""

    kind: Literal["planning"]
    resolution: float = Field(0.05, gt=0, description="m per cell of the true map")
    time_budget_s: float = Field(1.0, gt=0, description="per OMPL planner")
    planners: list[str] | None = Field(None, description="OMPL planners (default: all three)")


class EpisodeCheck(_CheckBase):
    """Closed-loop episodes with a given agent."""

    kind: Literal["episode"]
    agent: Literal["stereo", "oracle"] = "stereo"
    episodes: int = Field(1, ge=1)
    max_steps: int | None = Field(None, ge=1, description="cap on steps per episode")
    backend: Literal["sgbm", "sgbm+wls", "bm"] = "sgbm+wls"
    matcher: str | dict | None = Field(
        None, description="the stereo agent's MatcherConfig: YAML path or inline fields")


CheckSpec = Annotated[StereoCheck | CalibrationCheck | PlanningCheck | EpisodeCheck,
                      Field(discriminator="kind")]
CHECK_KINDS = ("stereo", "calibration", "planning", "episode")


class ScenarioEntry(Config):
    scenario: str = Field(description="registry id or path to a scenario file")
    seeds: list[int] | None = Field(None, min_length=1,
                                    description="default: the scenario file's own seed")
    n_variants: int = Field(0, ge=0, description="sampled variants beyond the file as written")
    checks: list[CheckSpec] | None = Field(None, description="default: the suite's checks")


class Tolerance(Config):
    """A regression is a change for the worse by more than ``abs + rel·|baseline|``."""

    rel: float = Field(0.05, ge=0)
    abs: float = Field(1e-6, ge=0)


SWEEP_AXES = ("baseline_error", "camera_yaw", "principal_point", "capture_skew")


class SweepSpec(Config):
    """One rig error swept over values; units: baseline_error relative (0.01 = 1 %),
    camera_yaw rad, principal_point px, capture_skew s."""

    axis: Literal["baseline_error", "camera_yaw", "principal_point", "capture_skew"]
    values: list[float] = Field(min_length=1)
    scenarios: list[ScenarioEntry] = Field(min_length=1)
    checks: list[CheckSpec] | None = None


class SuiteSpec(Config):
    name: str
    description: str = ""
    timeout_s: float = Field(600.0, gt=0, description="per job, s")
    tolerance: Tolerance = Tolerance()
    tolerances: dict[str, Tolerance] = Field(
        default_factory=dict, description="per metric name or fnmatch pattern")
    checks: list[CheckSpec] = Field(default_factory=list)
    scenarios: list[ScenarioEntry] = Field(default_factory=list)
    sweep: SweepSpec | None = None

    @field_validator("name")
    @classmethod
    def _plain_name(cls, v: str) -> str:
        if not v or any(c in v for c in "/\\ "):
            raise ValueError("a suite name is a plain word (no slashes or spaces)")
        return v

    def entries(self) -> list[tuple[ScenarioEntry, list, bool]]:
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
        from fnmatch import fnmatchcase

        if metric in self.tolerances:
            return self.tolerances[metric]
        for pattern, tol in self.tolerances.items():
            if fnmatchcase(metric, pattern):
                return tol
        return self.tolerance


@dataclass(frozen=True)
class Job:
    """One unit of work: a check on one scenario variant with one seed.

    scenario: registry id or absolute path; variant: 0 = as written, 1.. = sampled;
    sweep: (axis, value) when the job belongs to a sensitivity sweep; timeout_s: per job.
    max_frames: a cap on frames / steps (trimmed runs), None = as the check says.
    figures: draw the report's pictures in the worker (artifacts become PNG bytes).
    """

    suite: str
    scenario: str
    variant: int
    seed: int
    check: StereoCheck | CalibrationCheck | PlanningCheck | EpisodeCheck
    timeout_s: float
    sweep: tuple[str, float] | None = None
    max_frames: int | None = None
    figures: bool = False
    base_dir: str = field(default=".", compare=False)

    @property
    def cost(self) -> float:
        """A rough relative run time, so executors can start the longest jobs first."""
        c = self.check
        n = self.max_frames
        if c.kind == "episode":
            return (40.0 if c.agent == "stereo" else 10.0) * c.episodes * (0.1 if n else 1.0)
        if c.kind == "calibration":
            return 15.0
        if c.kind == "stereo":
            return 2.0 * min(c.frames, n or c.frames)
        return 2.0

    @property
    def key(self) -> str:
        """Stable name: ``scenario/v<variant>/s<seed>/<check>[@axis=value]``."""
        scen = Path(self.scenario).stem if self.scenario.endswith((".yaml", ".yml")) \
            else self.scenario
        key = f"{scen}/v{self.variant}/s{self.seed}/{self.check.label}"
        if self.sweep is not None:
            key += f"@{self.sweep[0]}={self.sweep[1]:g}"
        return key


def resolve_suite_path(ref: str | os.PathLike[str]) -> Path:
    """A suite name (``smoke``) or a path to a suite file."""
    p = Path(ref)
    if p.suffix in (".yaml", ".yml") or p.exists() or os.sep in str(ref):
        if not p.is_file():
            raise InputFileError(f"{p}: suite file not found")
        return p
    candidate = SUITES_DIR / f"{ref}.yaml"
    if not candidate.is_file():
        known = sorted(f.stem for f in SUITES_DIR.glob("*.yaml"))
        raise InputFileError(f"suite {str(ref)!r} not found in {SUITES_DIR} "
                             f"(known: {', '.join(known) or 'none'})")
    return candidate


def load_suite(ref: str | os.PathLike[str]) -> tuple[SuiteSpec, Path]:
    """Load and validate a suite by name or path; returns the spec and its file."""
    path = resolve_suite_path(ref)
    return load_config(SuiteSpec, path), path


def _resolve_scenario_ref(ref: str, base: Path) -> str:
    """Paths are made absolute relative to the suite file; registry ids stay as they are."""
    if ref.endswith((".yaml", ".yml")):
        p = Path(ref)
        return str(p if p.is_absolute() else (base / p).resolve())
    return ref


def expand_jobs(suite: SuiteSpec, suite_path: Path, *, max_frames: int | None = None,
                figures: bool = False) -> list[Job]:
    """Every job of a suite in a fixed order (entries, seeds, variants, checks, sweep values).

    Loads each scenario once (a missing or invalid one is an error before anything runs).
    """
    from sim.scenario.loading import load_scenario

    base = suite_path.resolve().parent
    jobs: list[Job] = []

    def add(entry: ScenarioEntry, checks: list, sweep: tuple[str, float] | None) -> None:
        ref = _resolve_scenario_ref(entry.scenario, base)
        spec = load_scenario(ref)
        seeds = entry.seeds if entry.seeds is not None else [spec.seed]
        for seed in seeds:
            for variant in range(entry.n_variants + 1):
                for check in checks:
                    jobs.append(Job(
                        suite=suite.name,
                        scenario=ref,
                        variant=variant, seed=seed, check=check,
                        timeout_s=check.timeout_s or suite.timeout_s,
                        sweep=sweep, max_frames=max_frames, figures=figures,
                        base_dir=str(base)))

    for entry, checks, in_sweep in suite.entries():
        if not in_sweep:
            add(entry, checks, None)
        else:
            for value in suite.sweep.values:
                add(entry, checks, (suite.sweep.axis, float(value)))
    keys = [j.key for j in jobs]
    dupes = sorted({k for k in keys if keys.count(k) > 1})
    if dupes:
        from stereo.errors import ConfigError

        raise ConfigError(f"{suite_path}: jobs with the same name: {', '.join(dupes)} "
                          "(a scenario listed twice with the same seed?)")
    return jobs
