"""Suite files (``scenarios/suites/*.yaml``): finding and loading them, and their expansion into
jobs. The file format and its models: :mod:`sim.scenario.suite_schema`.

A :class:`Job` is one (scenario, variant, seed, check[, sweep value]); its :attr:`Job.key` names
it in results, baselines and reports.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from planning.settings import AgentConfig
from scenarios import DIR as SCENARIOS_DIR
from sim.scenario.suite_schema import (
    CheckModel,
    EpisodeCheck,
    StereoCheck,
    SuiteScenario,
    SuiteSpec,
)
from stereo.config import load_config
from stereo.errors import InputFileError, StereonavError

#: Where suite files and baselines live (in the package data).
SUITES_DIR = SCENARIOS_DIR / "suites"
BASELINES_DIR = SCENARIOS_DIR / "baselines"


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
    check: CheckModel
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
    def seedless_key(self) -> str:
        """The key without its seed, ``scenario/v<variant>/<check>[@axis=value]``: what the
        runs of a job over several seeds share (a thresholds file's job names)."""
        scen, variant, _, rest = self.key.split("/", 3)
        return f"{scen}/{variant}/{rest}"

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
    try:
        return _resolve_suite_path(ref, p)
    except OSError as exc:  # a name too long
        raise InputFileError(f"{p}: not a usable suite file name ({exc.strerror or exc})"
                             ) from None


def _resolve_suite_path(ref: str | os.PathLike[str], p: Path) -> Path:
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


def _override(value: str | dict, current, base_dir: str, source: str):
    """A check's override of one settings section: a YAML file of the whole section (relative
    to the suite), or inline fields laid over ``current`` (the scenario's section, a model)."""
    from sim.scenario.loading import deep_merge
    from stereo.config import parse_config

    model = type(current)
    if isinstance(value, str):
        path = Path(value)
        return load_config(model, path if path.is_absolute() else Path(base_dir) / path)
    return parse_config(model, deep_merge(current.model_dump(), value), source=source)


def matcher_config(check: StereoCheck, base_dir: str, agent_matcher):
    """The MatcherConfig of a stereo check: the scenario's ``agent_matcher`` unless the check's
    ``matcher`` overrides it (:func:`_override`, as an episode check's do:
    :func:`agent_overrides`); then the check's ``backend``, if set."""
    cfg = (agent_matcher if not check.matcher else
           _override(check.matcher, agent_matcher, base_dir,
                     f"suite: check {check.label}: matcher"))
    return cfg if check.backend is None else cfg.model_copy(update={"backend": check.backend})


def agent_overrides(check: EpisodeCheck, agent: AgentConfig, base_dir: str) -> dict:
    """The explicit overrides of an episode check, as keyword arguments of
    :meth:`planning.settings.AgentConfig.resolve` (and of :func:`sim.episodes.runner
    .run_episode`): for each of the check's ``matcher``, ``navigator`` and ``follower`` that is
    set, :func:`_override` of the scenario's section. Unset sections are left out: the
    scenario's apply."""
    return {name: _override(getattr(check, name), getattr(agent, name), base_dir,
                            f"suite: check {check.label}: {name}")
            for name in ("matcher", "navigator", "follower")  # the scenario's agent.pose applies
            if getattr(check, name) is not None}


def _check_matchers(spec, checks: list, base: Path) -> None:
    """Every check that runs the stereo matcher (stereo checks, stereo-agent episodes) has a
    matcher configuration whose range fits the scenario's ``rig.resolution``: refused before
    any job starts rather than failing in every job. (A matcher file that does not load is
    left to its jobs, which report it as their error.)"""
    from stereo.errors import ImageSizeError

    w, h = spec.rig.resolution
    for check in checks:
        if check.kind == "stereo" or (check.kind == "episode" and check.agent == "stereo"):
            try:
                cfg = (matcher_config(check, str(base), spec.agent.matcher)
                       if check.kind == "stereo" else
                       spec.agent.resolve(**agent_overrides(check, spec.agent, str(base))).matcher)
            except StereonavError:
                continue
            try:
                cfg.check_image_size(w, h)
            except ImageSizeError as exc:
                raise ImageSizeError(f"check {check.label} at rig.resolution {w}x{h}: "
                                     f"{exc}") from None


def expand_jobs(suite: SuiteSpec, suite_path: Path, *, max_frames: int | None = None,
                figures: bool = False, seeds: int | None = None) -> list[Job]:
    """Every job of a suite in a fixed order (entries, seeds, variants, checks, sweep values).

    seeds: run every entry's seeds ``s, s + 1, ..., s + seeds - 1`` instead of its seeds ``s``
    (a measurement of the spread over seeds).

    Loads each scenario once: a missing or invalid one, or a check whose matcher range does not
    fit the scenario's images, is an error naming the suite file before anything runs.
    """
    from sim.scenario.loading import load_scenario

    base = suite_path.resolve().parent
    jobs: list[Job] = []

    def add(entry: SuiteScenario, checks: list, sweep: tuple[str, float] | None) -> None:
        ref = _resolve_scenario_ref(entry.scenario, base)
        try:
            spec = load_scenario(ref)
            _check_matchers(spec, checks, base)
        except StereonavError as exc:  # name the suite too: the scenario may be anyone's
            raise type(exc)(f"{suite_path}: scenario {entry.scenario}: {exc}") from None
        own = entry.seeds if entry.seeds is not None else [spec.seed]
        for seed in own if seeds is None else sorted({s + i for s in own for i in range(seeds)}):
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
