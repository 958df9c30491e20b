"""What a baseline may record: --update-baseline refuses a run with missed thresholds or failed
jobs unless --force, and an explicit --baseline that does not exist is an error, not a PASS."""

import json
import shutil

import pytest

import scenarios
from stereo.console import main

#: box-1m-v0 at 160x120 (the 128 disparities fit), held to an EPE no matcher reaches.
SCENARIO = """\
extends: box_1m.yaml
rig: {resolution: [160, 120]}
thresholds: {epe_px: {max: 0.0001}}
"""
SUITE = """\
name: strict
timeout_s: 120
scenarios:
  - scenario: strict.yaml
    checks: [{kind: stereo, frames: 1}]
"""


@pytest.fixture
def suite(tmp_path, monkeypatch):
    for name in ("base.yaml", "box_1m.yaml"):
        shutil.copy(scenarios.DIR / name, tmp_path / name)
    (tmp_path / "strict.yaml").write_text(SCENARIO)
    (tmp_path / "suite.yaml").write_text(SUITE)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_update_baseline_refuses_a_run_that_misses_a_threshold_unless_forced(suite, capsys):
    code = main(["run", "suite.yaml", "--jobs", "1", "--update-baseline", "--baseline", "b.json"])
    out = capsys.readouterr().out
    assert code == 1
    assert "baseline not written: b.json" in out and "--force" in out
    assert "epe_px" in out.split("FAIL:", 1)[1]  # the problem is named
    assert not (suite / "b.json").exists()

    code = main(["run", "suite.yaml", "--jobs", "1", "--update-baseline", "--baseline", "b.json",
                 "--force"])
    out = capsys.readouterr().out
    assert code == 1  # the run still fails its threshold; the baseline is written as asked
    assert "baseline written: b.json" in out
    assert any("stereo" in key for key in json.loads((suite / "b.json").read_text())["metrics"])


def test_an_explicit_baseline_that_does_not_exist_is_an_error_before_any_job(suite, capsys):
    code = main(["run", "suite.yaml", "--jobs", "1", "--baseline", "missing.json"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert err == ["stereonav run: error: --baseline missing.json: file not found (a run "
                   "compares with an existing baseline; --update-baseline writes one)"]
    assert not (suite / "out").exists()  # nothing ran, no results.json
