"""The calibration session's tolerances over 20 seeds, not one chosen seed (issue 13, item 6).

``calib-session-v0``'s calibration check (render 24 board poses, calibrate, compare with the
true rig) runs with the seeds 3..22 (the file's seed 3 and the 19 after it: board poses,
textures and sensor noise all follow the seed) through the harness (``run_regression`` with
``seeds=20``). Each compared quantity's median, mean + 3 std and worst over the seeds is
reported against the threshold a regression run holds it to (the scenario's ``thresholds:``,
set from these figures; tighter than the targets ``sim.world.calib_session.TOLERANCES``); the
worst seed must meet it (ratio worst / threshold <= 1). About 5 minutes with 2 jobs on 2 cores.
"""

from __future__ import annotations

import statistics

import pytest

from scenarios import DIR as SCENARIOS
from sim.harness.regression import run_regression
from sim.scenario.loading import load_scenario

SEEDS = 20
SUITE = """\
name: calib-seeds
timeout_s: 600
scenarios:
  - scenario: {scenario}
    checks: [{{kind: calibration}}]
"""
UNITS = {"focal_err_rel": "", "principal_point_err_px": "px", "distortion_err_px": "px",
         "baseline_err_rel": "", "epipolar_err_px": "px"}


@pytest.mark.timeout(3600)
def test_calibration_tolerances_hold_over_20_seeds(report, tmp_path):
    suite = tmp_path / "calib-seeds.yaml"
    suite.write_text(SUITE.format(scenario=SCENARIOS / "calib_session.yaml"))
    outcome = run_regression(suite, jobs=2, seeds=SEEDS, results_path=tmp_path / "r.json")
    pairs = outcome.run.pairs()
    assert len(pairs) == SEEDS and all(r.ok for _, r in pairs), outcome.evaluation.problems()
    tolerances = load_scenario("calib-session-v0").thresholds
    for metric, unit in UNITS.items():
        values = [r.metrics[metric] for _, r in pairs]
        worst = max(values)
        worst_seed = next(j.seed for j, r in pairs if r.metrics[metric] == worst)
        print(f"{metric} by seed: " + ", ".join(f"{j.seed}: {r.metrics[metric]:.4g}"
                                                for j, r in pairs))
        report(f"calibration {metric} over {SEEDS} seeds: median "
               f"{statistics.median(values):.4g}, mean + 3 std "
               f"{statistics.mean(values) + 3 * statistics.stdev(values):.4g} {unit}, "
               f"worst (seed {worst_seed})", worst, unit, tolerances[metric], target=1.0)
