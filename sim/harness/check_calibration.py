"""A calibration session: render the chessboard views, calibrate them, compare with the true rig.

:func:`sim.world.calib_session.render_session` writes the session of the job's scenario into a
temporary folder; :func:`sim.world.calib_session.run_calibration_check` calibrates it with the
project's calibration and compares recovered with true. Metrics are the worst case over both
cameras of each compared quantity (the names follow ``sim.world.calib_session.TOLERANCES``), the
calibration's own RMS and corner epipolar error, and the share of views it used. A trimmed run
(``max_frames``) keeps every view: a calibration from fewer is a different calibration.
"""

from __future__ import annotations

import tempfile
import time

from sim.harness.checks import HIGHER, LOWER, CheckResult
from sim.harness.suite import Job
from sim.scenario.suite_schema import CalibrationCheck

DIRECTIONS = {
    "focal_err_rel": LOWER, "principal_point_err_px": LOWER, "distortion_err_px": LOWER,
    "baseline_err_rel": LOWER, "epipolar_err_px": LOWER, "rms_stereo_px": LOWER,
    "corner_epipolar_p95_px": LOWER, "views_used_pct": HIGHER,
}
def run(job: Job) -> CheckResult:
    from sim.harness.world import job_scenario
    from sim.world.calib_session import render_session, run_calibration_check, worst_errors
    from sim.world.rig import SimStereoRig

    check: CalibrationCheck = job.check  # type: ignore[assignment]
    spec = job_scenario(job)
    session = spec.calibration_session
    if session is not None and check.views is not None:
        spec = spec.model_copy(update={"calibration_session": session.model_copy(
            update={"views": check.views})})
    with tempfile.TemporaryDirectory(prefix="stereonav-calib-") as tmp:
        t0 = time.perf_counter()
        with SimStereoRig(spec, truth=False) as rig:
            render_session(rig, tmp)
        t1 = time.perf_counter()
        outcome = run_calibration_check(tmp, spec.calibration_session)
        t2 = time.perf_counter()
    metrics = worst_errors(outcome.rows)
    report = outcome.result.report
    metrics |= {"rms_stereo_px": report.rms_stereo_px,
                "corner_epipolar_p95_px": report.epipolar_p95_px,
                "views_used_pct": 100.0 * len(report.used) / max(1, len(report.views))}
    return CheckResult(
        job.key, metrics={k: float(v) for k, v in metrics.items()},
        timings={"render": t1 - t0, "calibrate": t2 - t1},
        artifacts={"calibration": calibration_table(outcome.rows)})


def calibration_table(rows) -> dict[str, list]:
    """Recovered against true, row by row, as the report's calibration table shows it."""
    return {"names": [r.quantity for r in rows], "true": [r.true for r in rows],
            "recovered": [r.recovered for r in rows], "error": [r.error for r in rows],
            "tolerance": [r.tolerance for r in rows], "units": [r.unit for r in rows]}
