"""Stereo accuracy on rendered frames: the stack's disparity and depth against exact truth.

The job's rig (:mod:`sim.harness.world`) renders ``frames`` pairs — the robot driving at the
check's ``drive`` (v, ω) between them, one ``episode.control_dt`` apart — and
:class:`stereo.pipeline.StereoPipeline` processes each with the calibration the stack believes
and the matcher its robot runs (the scenario's ``agent.matcher``, unless the check overrides
it: :func:`sim.harness.suite.matcher_config`).
Metrics pool the pixels of every frame (:mod:`stereo.metrics`; missing estimates count as
errors): disparity EPE, bad-x, D1, density; depth AbsRel, RMSE, δ<1.25 and the median relative
depth error (``depth_bias_pct`` signed, informational; ``depth_abs_bias_pct`` its size); most
also per true-depth bin (``name[lo-hi m]``); and, with a confidence map, the AUC of confidence
as a predictor of pixels within 2 px (0.5 = no better than chance). The frames' point clouds,
fused into a log-odds grid (:mod:`planning.occupancy`) at the true camera poses with the
scenario's agent's map settings and the believed rig's depth-error model, as the stack fuses
them, are scored
against the scenario's true obstacle map within the cameras' field of view (IoU, precision,
recall: :func:`sim.episodes.metrics.occupancy_scores`).
"""

from __future__ import annotations

import time

import numpy as np

from sim.harness.checks import HIGHER, LOWER, CheckResult
from sim.harness.suite import Job, matcher_config
from sim.scenario.suite_schema import StereoCheck
from stereo.metrics import by_distance, depth_metrics, disparity_metrics

DIRECTIONS = {
    "epe_px": LOWER, "bad0.5_pct": LOWER, "bad1_pct": LOWER, "bad2_pct": LOWER,
    "bad3_pct": LOWER, "d1_pct": LOWER, "density_pct": HIGHER,
    "depth_absrel": LOWER, "depth_rmse_m": LOWER, "depth_delta1.25_pct": HIGHER,
    "depth_abs_bias_pct": LOWER, "confidence_auc": HIGHER,
    "occ_iou": HIGHER, "occ_precision": HIGHER, "occ_recall": HIGHER,
}
#: Pixels sampled for the depth-vs-distance picture.
_PLOT_SAMPLES = 3000


def render_frames(job: Job, n: int, drive: tuple[float, float]):
    """``n`` frames of the job's rig (truth attached) and (truth calibration, stack
    calibration); the renders' time in s as the third value."""
    from sim.harness.world import job_scenario, stack_calibration
    from sim.world.rig import SimStereoRig

    spec = job_scenario(job)
    frames = []
    t_render = 0.0
    with SimStereoRig(spec, truth=True) as rig:
        calib = stack_calibration(job, rig.calibration, rig.K_ideal)
        rig.agv.command(*drive)
        for i in range(n):
            if i:
                rig.step(spec.episode.control_dt)
            t0 = time.perf_counter()
            frames.append(rig.read())
            t_render += time.perf_counter() - t0
        truth_calib = rig.calibration
    return frames, truth_calib, calib, t_render


def _bias_pct(est: np.ndarray, gt: np.ndarray, sel: np.ndarray) -> float:
    """Median of (Ẑ − Z)/Z over the pixels that have both, % (signed)."""
    have = sel & np.isfinite(est) & (gt > 0)
    if not have.any():
        return float("nan")
    return float(np.median((est[have] - gt[have]) / gt[have]) * 100.0)


def stereo_metrics(disparity: np.ndarray, depth: np.ndarray, confidence: np.ndarray | None,
                   truth_disp: np.ndarray, truth_depth: np.ndarray, edges: list[float]
                   ) -> dict[str, float]:
    """The check's metrics for stacked (N, H, W) estimates and truths (see module docstring)."""
    d = disparity_metrics(disparity, truth_disp)
    z = depth_metrics(depth, truth_depth)
    out = {"epe_px": d.epe, "bad0.5_pct": d.bad_0_5, "bad1_pct": d.bad_1, "bad2_pct": d.bad_2,
           "bad3_pct": d.bad_3, "d1_pct": d.d1, "density_pct": d.density,
           "depth_absrel": z.abs_rel, "depth_rmse_m": z.rmse,
           "depth_delta1.25_pct": z.delta_1_25,
           "depth_bias_pct": _bias_pct(depth, truth_depth, np.ones(depth.shape, bool))}
    out["depth_abs_bias_pct"] = abs(out["depth_bias_pct"])
    for db, zb in zip(by_distance(disparity_metrics, disparity, truth_disp, truth_depth, edges),
                      by_distance(depth_metrics, depth, truth_depth, truth_depth, edges),
                      strict=True):
        tag = f"[{db.near:g}-{db.far:g}m]"
        inside = (truth_depth >= db.near) & (truth_depth < db.far)
        out |= {f"epe_px{tag}": db.metrics.epe, f"bad2_pct{tag}": db.metrics.bad_2,
                f"density_pct{tag}": db.metrics.density,
                f"depth_absrel{tag}": zb.metrics.abs_rel,
                f"depth_abs_bias_pct{tag}": abs(_bias_pct(depth, truth_depth, inside))}
    if confidence is not None:
        from sim.harness.stats import rank_auc

        have = np.isfinite(truth_disp) & np.isfinite(disparity)
        good = np.abs(disparity[have] - truth_disp[have]) <= 2.0
        out["confidence_auc"] = rank_auc(confidence[have], good)
    return {k: float(v) for k, v in out.items()}


class _OccupancyScore:
    """The frames' clouds fused into a map and the cells the cameras saw, against the truth."""

    def __init__(self, spec, resolution: float, calibration):
        from planning.occupancy import LogOddsMap, for_rig
        from sim.world.truth_map import truth_occupancy

        self.truth, grid = truth_occupancy(spec, resolution)
        self.map = LogOddsMap(grid, for_rig(spec.agent.navigator.occupancy, calibration))
        self.seen = np.zeros(grid.shape, bool)

    def add(self, points_cam: np.ndarray, depth: np.ndarray, T_world_cam: np.ndarray,
            K: np.ndarray, image_size: tuple[int, int], truth_depth: np.ndarray) -> None:
        from sim.episodes.metrics import fov_mask

        self.map.update(points_cam, T_world_cam, depth=depth, K=K)
        self.seen |= fov_mask(self.map.grid, K, image_size, T_world_cam, depth=truth_depth)

    def metrics(self) -> dict[str, float]:
        from sim.episodes.metrics import occupancy_scores

        return occupancy_scores(self.map.occupied, self.truth, self.seen)

    def artifact(self) -> dict:
        occ = self.map.occupancy()
        estimate = np.where(occ.occupied, 1, np.where(occ.unknown, -1, 0)).astype(np.int8)
        return {"truth": self.truth, "estimate": estimate, "extent": self.map.grid.extent,
                "fov": self.seen}


def run(job: Job) -> CheckResult:
    from sim.harness.world import T_world_stack_cam, job_scenario, truth_in
    from stereo.pipeline import StereoPipeline

    check: StereoCheck = job.check  # type: ignore[assignment]
    n = min(check.frames, job.max_frames or check.frames)
    frames, truth_calib, calib, t_render = render_frames(job, n, check.drive)
    spec = job_scenario(job)
    pipeline = StereoPipeline(calib, matcher_config(check, job.base_dir, spec.agent.matcher))
    timings = {"render": t_render, "occupancy": 0.0}
    occupancy = _OccupancyScore(spec, check.occupancy_resolution, calib)
    est_d, est_z, conf, gt_d, gt_z = [], [], [], [], []
    first = None
    for frame in frames:
        out = pipeline.process(frame.left, frame.right)
        if first is None:
            first = out
        for stage in ("rectify", "match", "reproject"):
            timings[stage] = timings.get(stage, 0.0) + out.timings[stage]
        z, d = truth_in(frame.truth.depth, truth_calib, calib)
        est_d.append(out.disparity)
        est_z.append(out.depth)
        gt_d.append(d)
        gt_z.append(z)
        if out.confidence is not None:
            conf.append(out.confidence)
        t0 = time.perf_counter()
        occupancy.add(out.cloud.points, out.depth,
                      T_world_stack_cam(frame.truth.T_world_cam, truth_calib, calib),
                      calib.P1[:, :3], calib.image_size, z)
        timings["occupancy"] += time.perf_counter() - t0
    t0 = time.perf_counter()
    stack = [np.stack(a) for a in (est_d, est_z, gt_d, gt_z)]
    metrics = stereo_metrics(stack[0], stack[1], np.stack(conf) if conf else None,
                             stack[2], stack[3], check.range_bins) | occupancy.metrics()
    timings["metrics"] = time.perf_counter() - t0
    artifacts = _artifacts(job, first, est_d[0], gt_d[0], est_z[0], gt_z[0], calib, metrics,
                           check.range_bins)
    artifacts["occupancy"] = occupancy.artifact()
    return CheckResult(job.key, metrics=metrics, timings=timings, artifacts=artifacts)


def _artifacts(job, out, disp, truth_disp, depth, truth_depth, calib, metrics, edges) -> dict:
    rng = np.random.default_rng(job.seed)
    have = np.flatnonzero(np.isfinite(truth_depth) & np.isfinite(depth))
    pick = rng.choice(have, min(_PLOT_SAMPLES, have.size), replace=False) if have.size else have
    step = max(1, disp.shape[1] // 320)
    return {
        "disparity_maps": {"left": out.left_rect[::step, ::step],
                           "truth": truth_disp[::step, ::step],
                           "estimate": disp[::step, ::step]},
        "depth_vs_distance": {"z": truth_depth.ravel()[pick],
                              "abs_err": np.abs(depth.ravel()[pick] - truth_depth.ravel()[pick]),
                              "edges": list(edges), "focal_px": calib.focal,
                              "baseline_m": calib.rectified_baseline,
                              "delta_d_px": metrics["epe_px"]},
    }
