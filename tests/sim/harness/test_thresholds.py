"""Thresholds from the measured spread over seeds (sim.harness.thresholds) and the bounds every
job is held to (sim.harness.regression.thresholds_for): derived, default and the scenario's."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from sim.harness.checks import HIGHER, LOWER, CheckResult
from sim.harness.regression import thresholds_for, tolerance_for
from sim.harness.runner import SuiteRun
from sim.harness.suite import expand_jobs, load_suite
from sim.harness.thresholds import derive, derive_bound, load_thresholds, write_thresholds
from sim.harness.verdicts import Bound, evaluate
from stereo.errors import ConfigError

SUITE = """
name: t
thresholds: t_thresholds.yaml
checks: [{kind: stereo, frames: 1}]
scenarios:
  - {scenario: room.yaml, n_variants: 1}
  - scenario: room.yaml
    checks: [{kind: episode, agent: stereo, name: episode-stereo}]
sweep: {axis: camera_yaw, values: [0.01], scenarios: [{scenario: room.yaml}],
        checks: [{kind: episode, agent: stereo, name: episode-stereo}]}
"""


@pytest.fixture
def suite_file(tmp_path):
    (tmp_path / "room.yaml").write_text("goal: {x: 2.0, y: 0.0}\n"
                                        "thresholds: {epe_px: 1.0, collision_rate: 0.5}\n")
    p = tmp_path / "t.yaml"
    p.write_text(SUITE)
    return p


finite = st.floats(-1e6, 1e6, allow_nan=False)


@given(st.lists(finite, min_size=1, max_size=12), st.sampled_from([LOWER, HIGHER]),
       st.floats(0.0, 5.0))
def test_every_seed_a_bound_was_derived_from_meets_it(values, direction, k):
    b = derive_bound(values, direction, "epe_px", k)
    bound = Bound("<=", b.max) if direction == LOWER else Bound(">=", b.min)
    assert all(bound.holds(v) for v in values)
    assert b.n == len(values) and b.worst == (max(values) if direction == LOWER else min(values))


def test_a_bound_is_k_std_beyond_the_mean_in_the_worse_direction():
    v = [0.30, 0.32, 0.34, 0.36, 0.38]
    mean, std = np.mean(v), np.std(v, ddof=1)
    lower = derive_bound(v, LOWER, "epe_px", 3.0)
    assert lower.max == pytest.approx(mean + 3 * std) and lower.min is None
    assert (lower.mean, lower.std) == pytest.approx((mean, std))
    higher = derive_bound(v, HIGHER, "occ_iou", 2.0)
    assert higher.min == pytest.approx(mean - 2 * std) and higher.max is None
    # a rate: the worst value seen, not mean - k std (which would allow less than any seed)
    assert derive_bound([1.0, 1.0, 0.0], HIGHER, "success_rate").min == 0.0
    assert derive_bound([1.0, 1.0, 1.0], HIGHER, "success_rate").min == 1.0
    assert derive_bound([0.3, math.nan], LOWER, "epe_px") is None  # not measurable everywhere


def _results(suite_file, per_seed):
    """A run of the suite over len(per_seed) seeds: job -> metrics from per_seed[i](job)."""
    suite, path = load_suite(suite_file)
    jobs = expand_jobs(suite, path, seeds=len(per_seed))
    run = SuiteRun(suite.name, jobs, "local")
    for i, job in enumerate(jobs):
        run.results[i] = CheckResult(job.key, metrics=per_seed[job.seed](job))
    return suite, jobs, run


def _metrics(epe, success):
    def of(job):
        if job.check.kind == "stereo":
            return {"epe_px": epe, "informational": 1.0}
        return {"success_rate": success, "spl_vs_oracle": 0.95, "collision_rate": 0.0}
    return of


def test_derived_file_round_trips_and_holds_each_job(suite_file, tmp_path):
    suite, jobs, run = _results(
        suite_file, [_metrics(0.3, 1.0), _metrics(0.4, 1.0), _metrics(0.35, 0.0)])
    assert sorted({j.seed for j in jobs}) == [0, 1, 2]
    spec = derive(suite.name, run.pairs(), 3, k=3.0)
    assert spec.seeds == 3
    assert set(spec.jobs) == {"room/v0/stereo", "room/v1/stereo", "room/v0/episode-stereo",
                              "room/v0/episode-stereo@camera_yaw=0.01"}
    assert "informational" not in spec.jobs["room/v0/stereo"]  # no direction: no bound
    out = tmp_path / "t_thresholds.yaml"
    write_thresholds(spec, out)
    loaded = load_thresholds(out, jobs)
    assert loaded.jobs["room/v0/stereo"]["epe_px"].max == spec.jobs["room/v0/stereo"]["epe_px"].max
    epe = spec.jobs["room/v0/stereo"]["epe_px"]
    assert epe.max == pytest.approx(0.35 + 3 * 0.05) and epe.n == 3

    stereo = next(j for j in jobs if j.key == "room/v0/s0/stereo")
    # the scenario's epe_px <= 1.0 and the derived 0.5: the stricter holds
    assert thresholds_for(stereo, loaded)["epe_px"] == Bound("<=", epe.max)
    assert thresholds_for(stereo)["epe_px"] == Bound("<=", 1.0)
    # a change within the seed-to-seed spread is no regression: abs widened to the std
    assert tolerance_for(suite, stereo, "epe_px", loaded).abs == pytest.approx(0.05)
    assert tolerance_for(suite, stereo, "epe_px").abs == suite.tolerance.abs

    episode = next(j for j in jobs if j.key == "room/v0/s0/episode-stereo")
    bounds = thresholds_for(episode, loaded)
    # the derived success_rate >= 0 (a seed failed) never loosens the default >= 1
    assert bounds["success_rate"] == Bound(">=", 1.0)
    assert bounds["collision_rate"] == Bound("<=", 0.0)  # derived 0.0 beats the scenario's 0.5
    assert bounds["spl_vs_oracle"].limit == pytest.approx(0.95)  # the seeds' own value, std 0
    sweep = next(j for j in jobs if j.sweep is not None and j.seed == 0)
    assert "success_rate" not in thresholds_for(sweep)  # sweeps inject errors on purpose
    assert thresholds_for(sweep, loaded)["success_rate"] == Bound(">=", 0.0)  # but the spread
    trimmed = dataclasses.replace(episode, max_frames=5)
    assert thresholds_for(trimmed, loaded) == {}  # a capped episode cannot reach its goal


def test_default_episode_thresholds_and_the_scenarios_own(suite_file):
    suite, path = load_suite(suite_file)
    episode = next(j for j in expand_jobs(suite, path) if j.check.kind == "episode"
                   and j.sweep is None)
    bounds = thresholds_for(episode)
    from sim.harness.check_episode import SPL_VS_ORACLE

    assert bounds == {"success_rate": Bound(">=", 1.0), "spl_vs_oracle": Bound(">=", SPL_VS_ORACLE),
                      "collision_rate": Bound("<=", 0.5)}  # the scenario's replaces the default


def test_a_failed_episode_is_named_in_one_line(suite_file):
    suite, path = load_suite(suite_file)
    jobs = expand_jobs(suite, path)
    episode = next(j for j in jobs if j.check.kind == "episode" and j.sweep is None)
    pairs = [(episode, CheckResult(episode.key, metrics={
        "success_rate": 0.0, "collision_rate": 1.0, "spl_vs_oracle": 0.0}))]
    ev = evaluate(suite, pairs, thresholds_for, lambda k, m: {
        "success_rate": HIGHER, "collision_rate": LOWER, "spl_vs_oracle": HIGHER}[m], None)
    assert ev.problems() == [
        f"{episode.key}: collision_rate = 1 misses its threshold <= 0.5; spl_vs_oracle = 0 "
        f"misses its threshold >= {thresholds_for(episode)['spl_vs_oracle'].limit:g}; "
        "success_rate = 0 misses its threshold >= 1"]


def test_thresholds_file_for_other_jobs_is_refused(suite_file, tmp_path):
    suite, jobs, run = _results(suite_file, [_metrics(0.3, 1.0), _metrics(0.4, 1.0)])
    out = tmp_path / "t_thresholds.yaml"
    write_thresholds(derive(suite.name, run.pairs(), 2), out)
    with pytest.raises(ConfigError, match=r"t_thresholds.yaml: jobs: room/v1/stereo: no job"):
        load_thresholds(out, [j for j in jobs if j.variant == 0])


def test_derive_then_run_is_held_to_the_file(tmp_path, capsys):
    """End to end: `run --seeds 2 --derive-thresholds` writes the file the suite names, a run at
    the suite's own seed meets it, and one metric's bound moved below its value fails the run,
    naming the job."""
    import yaml

    from scenarios import DIR as SCENARIOS
    from stereo.console import main

    # box-1m's bounds are for 640x480: this thumbnail gets its own, loose ones
    (tmp_path / "small.yaml").write_text(f"extends: {SCENARIOS / 'box_1m.yaml'}\n"
                                         "rig: {resolution: [96, 72]}\n"
                                         "thresholds: {epe_px: 2.0, bad2_pct: 50.0}\n")
    (tmp_path / "s.yaml").write_text(
        "name: s\nthresholds: s_thresholds.yaml\nscenarios: [{scenario: small.yaml}]\n"
        "checks: [{kind: stereo, frames: 1, matcher: {num_disparities: 16, block_size: 5}}]\n")
    suite, out = str(tmp_path / "s.yaml"), tmp_path / "s_thresholds.yaml"
    run = ["run", suite, "--jobs", "1", "--results", str(tmp_path / "r.json")]
    assert main([*run, "--seeds", "2", "--derive-thresholds"]) == 0
    assert f"thresholds written: {out}" in capsys.readouterr().out
    doc = yaml.safe_load(out.read_text())
    assert doc["seeds"] == 2 and set(doc["jobs"]) == {"small/v0/stereo"}
    epe = doc["jobs"]["small/v0/stereo"]["epe_px"]
    assert epe["n"] == 2 and epe["max"] >= epe["worst"] >= epe["mean"]
    assert main(run) == 0
    assert "\nPASS" in capsys.readouterr().out
    epe["max"] = epe["mean"] / 2  # tighter than both seeds
    out.write_text(yaml.safe_dump(doc))
    assert main(run) == 1
    problems = capsys.readouterr().out.split("FAIL:", 1)[1].splitlines()[1:]
    assert [p.strip().split(":")[0] for p in problems if p.strip()] == ["small/v0/s0/stereo"]
    assert "epe_px" in problems[0] and f"misses its threshold <= {epe['max']:g}" in problems[0]


def test_a_job_that_misses_its_own_thresholds_gets_no_derived_entry(suite_file):
    """A stereo episode that fails on one seed (success 0 < the default 1) is held to the
    defaults alone: bounds from a failing job's spread would hold a working one back."""
    suite, _, run = _results(suite_file, [_metrics(0.3, 1.0), _metrics(0.4, 0.0)])
    ev = evaluate(suite, run.pairs(), thresholds_for,
                  lambda k, m: {"success_rate": HIGHER, "epe_px": LOWER}.get(m), None)
    failing = {v.key for v in ev.verdicts if v.status == "fail"}
    assert failing == {"room/v0/s1/episode-stereo"}
    spec = derive(suite.name, run.pairs(), 2, exclude=failing)
    assert "room/v0/episode-stereo" not in spec.jobs  # neither seed's values
    assert "room/v0/episode-stereo@camera_yaw=0.01" in spec.jobs  # sweeps have no defaults
    assert "room/v0/stereo" in spec.jobs
