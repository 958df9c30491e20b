"""The main job end to end: `stereonav run smoke` (trimmed to one frame per job), twice."""

import json

import pytest
import yaml
from headless_chromium import find_chromium, open_page

from sim.harness.suite import SUITES_DIR
from stereo.console import main

#: OMPL's planners are time-budgeted and random: their figures are reported, never compared.
RANDOM = ("ompl_best_length_m",)


def _metrics(path):
    return {r["key"]: r["metrics"] for r in json.loads(path.read_text())["results"]}


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("smoke")
    code = main(["run", "smoke", "--jobs", "2", "--max-frames", "1", "--report", str(d / "r1"),
                 "--baseline", str(d / "baseline.json"), "--update-baseline"])
    return d, code


def test_smoke_runs_every_check_kind_and_passes(first_run, capsys):
    d, code = first_run
    assert code == 0
    results = json.loads((d / "r1" / "results.json").read_text())
    assert results["complete"] and all(r["status"] == "ok" for r in results["results"])
    kinds = {r["kind"] for r in results["results"]}
    assert kinds == {"stereo", "calibration", "planning", "episode"}
    assert any(r["sweep"] for r in results["results"])


def test_a_second_run_is_identical_and_a_regression_is_named(first_run, capsys):
    """Everything but the calibration session (the slowest job, deterministic like the rest)
    again, as its own suite against the first run's baseline."""
    d, _ = first_run
    suite = yaml.safe_load((SUITES_DIR / "smoke.yaml").read_text())
    suite["scenarios"] = [e for e in suite["scenarios"] if e["scenario"] != "calib-session-v0"]
    del suite["thresholds"]  # smoke's file names the calibration job this copy leaves out
    (d / "smoke.yaml").write_text(yaml.safe_dump(suite))
    base_path = d / "baseline.json"
    base = json.loads(base_path.read_text())
    key = next(k for k in base["metrics"] if k.startswith("corridor-gap-v0") and "planning" in k)
    truth = base["metrics"][key]["astar_length_m"]
    base["metrics"][key]["astar_length_m"] = truth * 0.9  # pretend it used to be shorter
    base_path.write_text(json.dumps(base))
    capsys.readouterr()
    code = main(["run", str(d / "smoke.yaml"), "--jobs", "2", "--max-frames", "1",
                 "--baseline", str(base_path), "--results", str(d / "r2.json")])
    out = capsys.readouterr().out
    assert code == 1
    problems = [line.strip() for line in out.split("FAIL:", 1)[1].splitlines()[1:]
                if line.strip()]
    assert problems == [f"{key}: astar_length_m regressed: baseline {truth * 0.9:.6g}, "
                        f"now {truth:.6g}"]
    first, second = _metrics(d / "r1" / "results.json"), _metrics(d / "r2.json")
    first = {k: v for k, v in first.items() if "calibration" not in k}
    assert set(first) == set(second)
    for k in first:
        for m in RANDOM:
            first[k].pop(m, None)
            second[k].pop(m, None)
    assert first == second  # bit-identical, run to run


@pytest.mark.skipif(find_chromium() is None, reason="chromium is not installed")
def test_the_smoke_report_renders(first_run, tmp_path):
    d, _ = first_run
    seen = open_page(d / "r1" / "index.html", tmp_path / "profile")
    assert seen.errors == [] and seen.broken == [] and seen.external == []
    assert seen.images >= 20 and seen.tables >= 8  # aggregate, 6 scenarios, timings
