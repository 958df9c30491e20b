"""The world a job runs in: its scenario variant, the rig error it sweeps, and the calibration the
stack believes.

- Variant 0 is the scenario file as written (with the job's seed); variant k >= 1 is
  :func:`sim.scenario.schema.sample_variant` with a seed derived from (job seed, k).
- A sweep realises one rig error in the simulated world while the stack keeps the calibration of
  the rig *without* it (what a user who never re-calibrated would run):

  ============== ======================================== ===================================
  axis           the world                                the stack's calibration
  ============== ======================================== ===================================
  baseline_error unchanged                                true, with T scaled by (1 + value)
  camera_yaw     right camera yawed by +value rad         nominal (without the added yaw)
  principal_point right principal point moved +value px  nominal
                 along x
  capture_skew   right image taken value s after the left true (skew is not a calibration
                                                          error; it matters while moving)
  calibration_   unchanged                                recovered from the scenario's
  views                                                   session with value board poses
  ============== ======================================== ===================================

When the stack's rectification differs from the true one, :func:`truth_in` re-expresses the
true depth in the stack's rectified left frame (both share the left camera's centre), so
metrics always compare the same scene points.
"""

from __future__ import annotations

import cv2
import numpy as np

from sim.harness.suite import Job
from sim.scenario.loading import load_scenario, sample_variant
from sim.scenario.schema import SESSION, CalibSessionConfig, ScenarioSpec
from stereo.stereo_calibration import StereoCalibration


def variant_seed(seed: int, variant: int) -> int:
    """The seed variant ``variant`` of a job with ``seed`` is sampled with."""
    return int(np.random.SeedSequence([seed, variant]).generate_state(1)[0])


def nominal_scenario(job: Job) -> ScenarioSpec:
    """The job's scenario variant with its seed, before any swept error."""
    spec = load_scenario(job.scenario)
    if job.variant > 0:
        return sample_variant(spec, variant_seed(job.seed, job.variant))
    return spec.model_copy(update={"seed": int(job.seed)})


def _with_lens(spec: ScenarioSpec, **lens_update) -> ScenarioSpec:
    return spec.model_copy(update={"lens": spec.lens.model_copy(update=lens_update)})


def job_scenario(job: Job) -> ScenarioSpec:
    """The scenario the world is built from: the nominal one with the swept error realised."""
    spec = nominal_scenario(job)
    if job.sweep is None:
        return spec
    axis, value = job.sweep
    lens = spec.lens
    if axis == "camera_yaw":
        yaw, pitch, roll = lens.misalignment_rad
        return _with_lens(spec, misalignment_rad=(yaw + value, pitch, roll))
    if axis == "principal_point":
        dx, dy = lens.right.principal_offset_px
        right = lens.right.model_copy(update={"principal_offset_px": (dx + value, dy)})
        return _with_lens(spec, right=right)
    if axis == "capture_skew":
        return _with_lens(spec, capture_skew_s=lens.capture_skew_s + value)
    if axis == "calibration_views":
        return calibrated_first(spec, views=round(value))
    return spec  # baseline_error: the world is unchanged


def calibrated_first(spec: ScenarioSpec, session: CalibSessionConfig | None = None,
                     views: int | None = None) -> ScenarioSpec:
    """``spec`` whose stereo agent calibrates, then drives (``agent.calibration: session``):
    with ``session`` (default: the scenario's, else the default session), ``views`` poses."""
    session = session or spec.calibration_session or CalibSessionConfig()
    if views is not None:
        session = session.model_copy(update={"views": views})
    agent = spec.agent.model_copy(update={"calibration": SESSION})
    return spec.model_copy(update={"calibration_session": session, "agent": agent})


def stack_calibration(job: Job, truth: StereoCalibration, K_ideal: np.ndarray
                      ) -> StereoCalibration:
    """The calibration the stack runs with in ``job`` (the truth outside sweeps).

    truth: the true calibration of the built rig; K_ideal: its ideal (3, 3) camera matrix.
    """
    if job.sweep is None:
        return truth
    axis, value = job.sweep
    if axis == "baseline_error":
        return StereoCalibration.from_rig(truth.image_size, truth.K1, truth.D1, truth.K2,
                                          truth.D2, truth.R, truth.T * (1.0 + value))
    if axis in ("camera_yaw", "principal_point"):
        from sim.world.lens import LensModel

        nominal = nominal_scenario(job)
        return LensModel.build(nominal.lens, K_ideal, nominal.rig.baseline,
                               truth.image_size).calibration
    return truth


def truth_in(depth: np.ndarray, truth: StereoCalibration, calib: StereoCalibration
             ) -> tuple[np.ndarray, np.ndarray]:
    """True depth and disparity in the rectified left frame of ``calib``.

    depth: (H, W) float32 m, z-depth in the rectified left frame of ``truth`` (NaN = none).
    Returns (depth, disparity), (H, W) float32: z in ``calib``'s rectified left frame, and the
    disparity a rig with ``calib``'s rectified focal length and the TRUE baseline would see
    there (f·B/Z). With identical rectifications this is ``depth`` itself.
    """
    f, baseline = float(calib.P1[0, 0]), float(truth.rectified_baseline)
    if np.array_equal(truth.R1, calib.R1) and np.array_equal(truth.P1, calib.P1):
        z = np.asarray(depth, np.float32)
    else:
        w, h = calib.image_size
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        pix = np.stack([u, v, np.ones_like(u)], -1)
        # a pixel of calib's rectified image -> ray in the left camera -> truth's rectified frame
        ray_left = pix @ np.linalg.inv(calib.P1[:, :3]).T @ calib.R1
        ray_true = ray_left @ truth.R1.T
        proj = ray_true @ truth.P1[:, :3].T
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = (proj[..., :2] / proj[..., 2:3]).astype(np.float32)
        z_true = cv2.remap(np.asarray(depth, np.float32), uv[..., 0], uv[..., 1],
                           cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT,
                           borderValue=float("nan"))
        # the scene point on that ray, its z in calib's rectified frame
        with np.errstate(divide="ignore", invalid="ignore"):
            point_true = ray_true * (z_true / ray_true[..., 2])[..., None]
            z = (point_true @ truth.R1 @ calib.R1.T)[..., 2].astype(np.float32)
    with np.errstate(divide="ignore", invalid="ignore"):
        disparity = np.where(z > 0, np.float32(f * baseline) / z, np.nan).astype(np.float32)
    return z, disparity


def T_world_stack_cam(T_world_cam_true: np.ndarray, truth: StereoCalibration,
                      calib: StereoCalibration) -> np.ndarray:
    """(4, 4) pose in the world of ``calib``'s rectified left camera frame, from the pose of
    ``truth``'s (``FrameTruth.T_world_cam``): the same centre, rotated by R1_true·R1_calibᵀ."""
    T = np.array(T_world_cam_true, np.float64)
    T[:3, :3] = T[:3, :3] @ truth.R1 @ calib.R1.T
    return T
