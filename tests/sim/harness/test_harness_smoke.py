"""The main job end to end: `stereonav run smoke` (trimmed to one frame per job), twice."""

import json
import xml.etree.ElementTree as ET

import pytest
import yaml
from headless_chromium import find_chromium, open_page

from sim.harness.suite import SUITES_DIR
from stereo.console import main


def _metrics(path):
    return {r["key"]: r["metrics"] for r in json.loads(path.read_text())["results"]}


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("smoke")
    code = main(["run", "smoke", "--jobs", "2", "--max-frames", "1", "--report", str(d / "r1"),
                 "--baseline", str(d / "baseline.json"), "--update-baseline",
                 "--store", str(d / "store.sqlite")])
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
    key = next(k for k in base["metrics"] if k.startswith("corridor-gap-v2") and "planning" in k)
    truth = base["metrics"][key]["astar_length_m"]
    base["metrics"][key]["astar_length_m"] = truth * 0.9  # pretend it used to be shorter
    base_path.write_text(json.dumps(base))
    capsys.readouterr()
    code = main(["run", str(d / "smoke.yaml"), "--jobs", "2", "--max-frames", "1",
                 "--baseline", str(base_path), "--results", str(d / "r2.json"),
                 "--store", str(d / "store.sqlite"), "--junit", str(d / "r2.xml")])
    out = capsys.readouterr().out
    assert code == 1
    problems = [line.strip() for line in out.split("FAIL:", 1)[1].splitlines()[1:]
                if line.strip()]
    assert problems == [f"{key}: astar_length_m regressed: baseline {truth * 0.9:.6g}, "
                        f"now {truth:.6g}"]
    first, second = _metrics(d / "r1" / "results.json"), _metrics(d / "r2.json")
    first = {k: v for k, v in first.items() if "calibration" not in k}
    assert set(first) == set(second)
    assert first == second  # bit-identical run to run, OMPL's planners included (seeded)


@pytest.mark.skipif(find_chromium() is None, reason="chromium is not installed")
def test_the_smoke_report_renders(first_run, tmp_path):
    d, _ = first_run
    seen = open_page(d / "r1" / "index.html", tmp_path / "profile")
    assert seen.errors == [] and seen.broken == [] and seen.external == []
    assert seen.images >= 20 and seen.tables >= 8  # aggregate, 6 scenarios, timings


def test_history_shows_both_runs_and_junit_names_the_regression(first_run, capsys):
    """After the two runs above: both are in the store, and the second's JUnit file fails the
    one regressed job with its problem line."""
    d, _ = first_run
    if not (d / "r2.json").exists():
        pytest.skip("needs the second run (test_a_second_run_is_identical...)")
    capsys.readouterr()
    assert main(["history", "smoke", "--store", str(d / "store.sqlite"),
                 "--metric", "astar_length_m"]) == 0
    out = capsys.readouterr().out
    assert "suite smoke: 2 run(s)" in out
    runs = [line.split() for line in out.splitlines() if line.startswith("#")]
    assert [(r[0], r[-1]) for r in runs] == [("#1", "PASS"), ("#2", "FAIL")]
    first, second = _metrics(d / "r1" / "results.json"), _metrics(d / "r2.json")
    rows = {line.split()[0]: line.split()[2:] for line in out.splitlines()
            if "astar_length_m" in line}
    assert set(rows) == {k for k, m in first.items() if "astar_length_m" in m}
    for key, (v1, v2, change) in rows.items():
        assert float(v1) == pytest.approx(first[key]["astar_length_m"], rel=1e-3)
        assert float(v2) == pytest.approx(second[key]["astar_length_m"], rel=1e-3)
        assert float(change) == 0  # bit-identical runs
    cases = ET.parse(d / "r2.xml").getroot().find("testsuite").findall("testcase")
    assert len(cases) == len(second)
    failures = [c.find("failure") for c in cases if c.find("failure") is not None]
    assert len(failures) == 1 and "astar_length_m regressed" in failures[0].text
