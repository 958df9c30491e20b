"""Suite files, job expansion, thresholds, tolerances and baseline files of the harness."""

import json
import math

import pytest

from sim.harness.baseline import load_baseline, write_baseline
from sim.harness.checks import HIGHER, LOWER, CheckResult
from sim.harness.runner import SuiteRun
from sim.harness.suite import expand_jobs, load_suite
from sim.harness.verdicts import Bound, bound_from, evaluate, is_regression
from stereo.errors import ConfigError, InputFileError, StereonavError

SUITE = """
name: t
tolerance: {rel: 0.1, abs: 0.0}
tolerances: {"epe*": {rel: 0.0, abs: 0.5}}
checks: [{kind: stereo, frames: 1}]
scenarios:
  - scenario: room.yaml
    seeds: [3, 4]
    n_variants: 1
  - scenario: room.yaml
    seeds: [9]
    checks: [{kind: planning}, {kind: stereo, name: stereo-bm, backend: bm}]
sweep:
  axis: camera_yaw
  values: [0.0, 0.01]
  scenarios: [{scenario: room.yaml}]
"""


@pytest.fixture
def suite_file(tmp_path):
    (tmp_path / "room.yaml").write_text("seed: 7\nthresholds: {epe_px: 1.0}\n")
    p = tmp_path / "t.yaml"
    p.write_text(SUITE)
    return p


def test_jobs_expand_in_a_fixed_order_with_stable_keys(suite_file):
    suite, path = load_suite(suite_file)
    keys = [j.key for j in expand_jobs(suite, path)]
    assert keys == [
        "room/v0/s3/stereo", "room/v1/s3/stereo", "room/v0/s4/stereo", "room/v1/s4/stereo",
        "room/v0/s9/planning", "room/v0/s9/stereo-bm",
        # the sweep: the file's own seed (7), the suite's default checks
        "room/v0/s7/stereo@camera_yaw=0", "room/v0/s7/stereo@camera_yaw=0.01",
    ]
    jobs = expand_jobs(suite, path, max_frames=1)
    assert all(j.max_frames == 1 for j in jobs)
    assert jobs[0].scenario == str(suite_file.parent / "room.yaml")


def test_tolerance_by_exact_name_pattern_or_default(suite_file):
    suite, _ = load_suite(suite_file)
    assert suite.tolerance_for("epe_px").abs == 0.5
    assert suite.tolerance_for("bad2_pct").rel == 0.1


@pytest.mark.parametrize("text, needle", [
    ("name: t\nscenarios: [{scenario: a.yaml}]\n", "has no checks"),
    ("name: t\nchecks: [{kind: stereo}, {kind: stereo}]\nscenarios: [{scenario: a.yaml}]\n",
     "share a name"),
    ("name: t\nchecks: [{kind: stereo, frams: 2}]\nscenarios: [{scenario: a.yaml}]\n",
     "checks.0.stereo.frams: unknown field"),
    ("name: t\nchecks: [{kind: teleport}]\nscenarios: [{scenario: a.yaml}]\n", "kind"),
    ("name: t\nchecks: [{kind: stereo}]\n", "needs scenarios or a sweep"),
    ("name: a b\nchecks: [{kind: stereo}]\nscenarios: [{scenario: a.yaml}]\n", "plain word"),
])
def test_bad_suites_name_file_and_field(tmp_path, text, needle):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_suite(p)
    assert str(p) in str(err.value) and needle in str(err.value)


def test_unknown_suite_name_lists_the_known_ones():
    with pytest.raises(InputFileError, match="not found"):
        load_suite("no-such-suite")


def test_missing_scenario_is_an_error_before_anything_runs(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text("name: s\nchecks: [{kind: stereo}]\nscenarios: [{scenario: gone.yaml}]\n")
    suite, path = load_suite(p)
    with pytest.raises(StereonavError, match=r"gone\.yaml"):
        expand_jobs(suite, path)


def test_bounds_follow_the_metric_direction():
    assert bound_from(1.0, LOWER) == Bound("<=", 1.0)
    assert bound_from(0.9, HIGHER) == Bound(">=", 0.9)
    assert bound_from({"min": 2.0}, LOWER) == Bound(">=", 2.0)
    assert bound_from(1.0, None) is None
    assert not Bound("<=", 1.0).holds(math.nan)


@pytest.mark.parametrize("value, ref, direction, expected", [
    (1.2, 1.0, LOWER, True), (1.05, 1.0, LOWER, False), (0.5, 1.0, LOWER, False),
    (0.8, 1.0, HIGHER, True), (1.5, 1.0, HIGHER, False),
    (math.nan, 1.0, LOWER, True), (1.0, math.nan, LOWER, False), (9.0, 1.0, None, False),
])
def test_regression_is_a_change_for_the_worse_beyond_tolerance(value, ref, direction, expected):
    assert is_regression(value, ref, direction, rel=0.1, abs_=0.0) is expected


def _run(suite_file, results):
    suite, path = load_suite(suite_file)
    jobs = expand_jobs(suite, path)[:3]
    run = SuiteRun("t", jobs, "local")
    run.results.update({i: CheckResult(jobs[i].key, **r) for i, r in enumerate(results)})
    return suite, run


def test_baseline_round_trip_keeps_nan_and_failed_jobs_old_entries(suite_file, tmp_path):
    _, run = _run(suite_file, [{"metrics": {"epe_px": 0.5, "density": math.nan}},
                                   {"metrics": {"epe_px": 0.7}}, {"error": "boom"}])
    p = tmp_path / "base.json"
    assert write_baseline(run, p) == []
    json.loads(p.read_text())  # valid JSON (NaN written as a string)
    base = load_baseline(p)
    assert base.metrics["room/v0/s3/stereo"]["epe_px"] == 0.5
    assert math.isnan(base.metrics["room/v0/s3/stereo"]["density"])
    base.metrics[run.jobs[2].key] = {"epe_px": 0.1}
    assert write_baseline(run, p, previous=base) == [run.jobs[2].key]
    assert load_baseline(p).metrics[run.jobs[2].key] == {"epe_px": 0.1}


def test_bad_baseline_file_is_named(tmp_path):
    p = tmp_path / "b.json"
    p.write_text("[1, 2]")
    with pytest.raises(InputFileError, match=r"b\.json"):
        load_baseline(p)
    assert load_baseline(tmp_path / "none.json") is None


def test_evaluation_names_failed_jobs_missed_thresholds_regressions_and_missing(suite_file,
                                                                                tmp_path):
    suite, run = _run(suite_file, [{"metrics": {"epe_px": 0.5}}, {"metrics": {"epe_px": 0.7}},
                                   {"metrics": {}}])
    p = tmp_path / "base.json"
    write_baseline(run, p)
    base = load_baseline(p)
    run.results[0] = CheckResult(run.jobs[0].key, metrics={"epe_px": 1.5})  # > 1.0 and > 0.5+0.5
    run.results[1] = CheckResult(run.jobs[1].key, metrics={"bad2_pct": 3.0})  # epe_px missing
    run.results[2] = CheckResult(run.jobs[2].key, error="RuntimeError: boom")

    def directions(kind, metric):
        return {"epe_px": LOWER, "bad2_pct": LOWER}.get(metric)

    ev = evaluate(suite, run.pairs(), lambda job: {"epe_px": 1.0}, directions, base)
    problems = ev.problems()
    assert not ev.ok
    assert "room/v1/s3/stereo: epe_px missing (baseline 0.7)" in problems
    assert "room/v0/s4/stereo: job failed: RuntimeError: boom" in problems
    assert "room/v0/s3/stereo: epe_px = 1.5 misses its threshold <= 1" in problems
    statuses = {(v.key, v.metric): v.status for v in ev.verdicts}
    assert statuses[("room/v0/s3/stereo", "epe_px")] == "fail"
    assert statuses[("room/v1/s3/stereo", "bad2_pct")] == "info"
    # within threshold but regressed beyond the tolerance: 0.9 vs 0.3 (abs tolerance 0.5)
    base.metrics[run.jobs[0].key]["epe_px"] = 0.3
    run.results[0] = CheckResult(run.jobs[0].key, metrics={"epe_px": 0.9})
    ev = evaluate(suite, run.pairs()[:1], lambda job: {"epe_px": 1.0}, directions, base)
    assert ev.problems() == ["room/v0/s3/stereo: epe_px regressed: baseline 0.3, now 0.9"]


def test_a_threshold_no_check_produces_is_an_error(tmp_path):
    from sim.harness.regression import check_threshold_names

    (tmp_path / "room.yaml").write_text("thresholds: {epe_pxx: 1.0}\n")
    p = tmp_path / "s.yaml"
    p.write_text("name: s\nchecks: [{kind: stereo}]\nscenarios: [{scenario: room.yaml}]\n")
    suite, path = load_suite(p)
    with pytest.raises(ConfigError, match="no check produces epe_pxx"):
        check_threshold_names(expand_jobs(suite, path))


def test_run_command_reports_user_errors_in_one_line(capsys):
    from stereo.console import main

    assert main(["run", "no-such-suite"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "suite 'no-such-suite' not found" in err[0] and "smoke" in err[0]


def test_aggregate_is_mean_and_worst_outside_the_sweep(suite_file):
    from sim.harness.summary import aggregate

    suite, run = _run(suite_file, [{"metrics": {"epe_px": 0.5, "n": 1.0}},
                                   {"metrics": {"epe_px": 0.9, "n": 2.0}},
                                   {"metrics": {"epe_px": 0.1}}])
    sweep_job = expand_jobs(*load_suite(suite_file))[-1]
    pairs = [*run.pairs(), (sweep_job, CheckResult(sweep_job.key, metrics={"epe_px": 99.0}))]
    ev = evaluate(suite, pairs, lambda job: {"epe_px": 0.8},
                  lambda kind, m: LOWER if m == "epe_px" else None, None)
    rows = {a.metric: a for a in aggregate(ev)}
    epe = rows["epe_px"]
    assert (epe.n, epe.worst, epe.worst_key) == (3, 0.9, "room/v1/s3/stereo")
    assert epe.mean == pytest.approx(0.5) and (epe.passed, epe.bounded) == (2, 3)
    assert rows["n"].worst_key == "" and math.isnan(rows["n"].worst)
