"""The HTML report: self-contained, every picture renders, no console errors (headless Chromium)."""

import json
import re

import numpy as np
import pytest
from headless_chromium import find_chromium, open_page

from sim.harness.checks import LOWER, CheckResult
from sim.harness.report import write_report
from sim.harness.runner import SuiteRun
from sim.harness.suite import expand_jobs, load_suite
from sim.harness.verdicts import evaluate

SUITE = """
name: rep
checks: [{kind: stereo, frames: 1}]
scenarios: [{scenario: room.yaml, seeds: [1, 2]}]
sweep: {axis: baseline_error, values: [0.0, 0.05], scenarios: [{scenario: room.yaml}]}
"""


def _artifacts(rng):
    truth = rng.uniform(5, 40, (24, 32)).astype(np.float32)
    est = truth + rng.normal(0, 0.5, truth.shape).astype(np.float32)
    est[:, :4] = np.nan
    occ = np.zeros((20, 30), bool)
    occ[8:12, 10:14] = True
    grid = -np.ones((20, 30), np.int8)
    grid[5:15, 5:25] = 0
    grid[8:12, 11:15] = 1
    z = rng.uniform(0.3, 4.5, 300)
    return {
        "disparity_maps": {"left": rng.integers(0, 255, (24, 32, 3), dtype=np.uint8),
                           "truth": truth, "estimate": est},
        "depth_vs_distance": {"z": z, "abs_err": z**2 * 0.25 / (500 * 0.06),
                              "edges": [0.3, 1, 2, 3, 4.5], "focal_px": 500.0,
                              "baseline_m": 0.06, "delta_d_px": 0.25},
        "calibration": {"names": ["fx", "cx", "baseline"], "true": [500.0, 320.0, 0.06],
                        "recovered": [501.0, 319.0, 0.0601], "error": [0.002, 1.0, 0.0017],
                        "tolerance": [0.005, 2.0, 0.01], "units": ["relative", "px", "m"]},
        "occupancy": {"truth": occ, "estimate": grid, "extent": (0, 3, -1, 1)},
        "paths": {"occupied": occ, "extent": (0, 3, -1, 1), "start": (0.2, 0), "goal": (2.8, 0),
                  "paths": {"A*": np.array([[0.2, 0], [1.5, 0.5], [2.8, 0]]),
                            "RRT*": np.array([[0.2, 0], [1.5, -0.5], [2.8, 0]])}},
    }


@pytest.fixture
def report(tmp_path):
    (tmp_path / "room.yaml").write_text("thresholds: {epe_px: 1.0}\n")
    (tmp_path / "rep.yaml").write_text(SUITE)
    suite, path = load_suite(tmp_path / "rep.yaml")
    jobs = expand_jobs(suite, path)
    rng = np.random.default_rng(0)
    run = SuiteRun(suite.name, jobs, "local", complete=True, wall_s=3.0)
    for i, job in enumerate(jobs):
        run.results[i] = CheckResult(job.key, metrics={"epe_px": 0.5 + i, "density": 0.9},
                                     artifacts=_artifacts(rng) if i == 0 else {},
                                     timings={"total": 1.0 + i, "render": 0.4, "match": 0.3})
    run.results[1] = CheckResult(jobs[1].key, error="RuntimeError: <boom> & co",
                                 traceback="Traceback ...\nRuntimeError: <boom>")
    ev = evaluate(suite, run.pairs(), lambda job: {"epe_px": 1.0},
                  lambda kind, m: LOWER if m == "epe_px" else None, None)
    page = write_report(tmp_path / "out", suite, run, ev)
    return page, jobs


def test_report_is_self_contained_and_lists_every_job(report):
    page, jobs = report
    text = page.read_text()
    assert not re.search(r"(src|href)=\"(?!data:)", text)
    assert "&lt;boom&gt; &amp; co" in text  # escaped, not markup
    assert "FAIL" in text  # a job failed and thresholds were missed
    results = json.loads((page.parent / "results.json").read_text())
    assert [r["key"] for r in results["results"]] == [j.key for j in jobs]
    assert results["results"][1]["status"] == "failed"
    # the 2nd sweep job's epe 3.5 misses the 1.0 threshold: coloured as failing
    assert re.search(r'<tr class="fail"><td class="l">stereo@baseline_error=0.05</td>'
                     r'<td class="l">epe_px</td><td>3.5</td>', text)


@pytest.mark.skipif(find_chromium() is None, reason="chromium is not installed")
def test_report_renders_in_chromium_without_errors(report, tmp_path):
    page, _ = report
    seen = open_page(page, tmp_path / "profile")
    # 5 job figures + latency + the sweep's plot
    assert seen.images == 7
    assert seen.broken == [] and seen.external == [] and seen.errors == []
    assert seen.tables >= 4 and seen.rows > 10


@pytest.mark.skipif(find_chromium() is None, reason="chromium is not installed")
def test_page_check_detects_broken_images_and_console_errors(tmp_path):
    bad = tmp_path / "bad.html"
    bad.write_text('<html><body><table><tr><td>1</td></tr></table>'
                   '<img alt="b" src="data:image/png;base64,AAAA">'
                   '<script>console.error("oops")</script></body></html>')
    seen = open_page(bad, tmp_path / "profile")
    assert seen.broken == ["b"] and seen.errors == ["console: oops"]
