"""Pose sources other than the simulator's truth, and how far their poses drift from it.

All are :class:`planning.stack.PoseSource` objects (``pose(frame, stereo) -> (x, y, yaw)``),
the same code in simulation and on the Pi, chosen by :class:`planning.settings.PoseConfig`
through :func:`make_pose_source`:

- ``commands``: :class:`planning.stack.DeadReckoning`, the commanded (v, ω) integrated;
- ``wheel_odometry``: :class:`WheelOdometry`, two wheels' encoder ticks integrated (the
  simulator's encoders, :mod:`sim.world.encoders`; on the Pi ``hardware.encoders``);
- ``visual_odometry``: :class:`VisualOdometry`, stereo visual odometry on the stack's own
  rectified left images and depth (:class:`stereo.pipeline.StereoOutput`): corners tracked
  frame to frame, motion since a keyframe by PnP + RANSAC on the keyframe's depth, the
  fallback source's motion where that fails.

Drift (:func:`trajectory_errors`) is scored with the TUM/KITTI odometry measures: absolute
trajectory error (RMSE of the position error, m; the estimate starts at the true start, so
nothing is aligned) and relative pose error per metre over segments of the true path
(translation %, rotation °/m, as KITTI's devkit averages them).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import cv2
import numpy as np
from scipy.optimize import least_squares

from planning.settings import PoseConfig, VisualOdometryConfig
from planning.stack import DeadReckoning, PoseSource
from planning.transforms import (
    arc_step,
    back_project,
    compose_pose,
    homogeneous,
    invert,
    nearest_arc,
    planar_pose,
    pose_matrix,
    relative_pose,
    transform_points,
)
from stereo.frame import StereoFrame
from stereo.pipeline import StereoOutput

#: Segment lengths (m of true path) over which the relative pose error is averaged: KITTI's
#: are 100-800 m; an indoor episode drives a few metres.
RPE_LENGTHS = (0.5, 1.0, 2.0)
#: Pyramidal Lucas-Kanade: window (px) and pyramid levels.
LK_WINDOW = (21, 21)
LK_LEVELS = 3


class WheelOdometry:
    """Two encoders' ticks integrated into a pose.

    read_ticks: returns the (left, right) tick counts now (cumulative, positive = rolling
    forward); ticks_per_rev: counts per wheel revolution; wheel_radius, wheel_base: m;
    start: (x, y, yaw), m and rad. Per frame, each wheel rolled Δticks · 2πr / ticks_per_rev;
    the robot moves their mean along the arc of their difference / wheel_base.
    """

    def __init__(self, read_ticks: Callable[[], Sequence[int]], *, ticks_per_rev: int,
                 wheel_radius: float, wheel_base: float,
                 start: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
        self.read_ticks = read_ticks
        self.metres_per_tick = 2 * math.pi * wheel_radius / ticks_per_rev
        self.wheel_base = float(wheel_base)
        self._pose = np.array(start, np.float64)
        self._ticks: np.ndarray | None = None

    def pose(self, frame: StereoFrame, stereo: StereoOutput | None = None) -> np.ndarray:
        ticks = np.asarray(self.read_ticks(), np.int64).reshape(2)
        if self._ticks is not None:
            left, right = (ticks - self._ticks) * self.metres_per_tick
            self._pose = arc_step(self._pose, (left + right) / 2, (right - left) / self.wheel_base)
        self._ticks = ticks
        return self._pose.copy()


class VisualOdometry:
    """Stereo visual odometry on the stack's rectified left image and depth
    (:class:`planning.settings.VisualOdometryConfig` says how).

    calibration_P1: (3, 4) the rectified left projection (its K); T_robot_rect: (4, 4) the
    rectified left camera in the robot frame (the stack's); fallback: the pose source whose
    motion stands in where tracking fails (it is asked every frame); start: (x, y, yaw).

    Per frame: the keyframe's corners are tracked from the previous image (Lucas-Kanade,
    starting where the fallback's motion since the last frame puts them, checked by tracking
    back), ``cv2.solvePnPRansac`` finds the camera's motion since the keyframe from their 3-D
    points (the keyframe's depth) and tracked pixels, refined on the inliers (over the robot's
    planar motion, :meth:`_refine_planar`, or ``cv2.solvePnPRefineLM`` over six degrees of
    freedom), and the robot's pose is the keyframe's composed with it, projected onto the floor
    (x, y, yaw); with ``nonholonomic``, the frame's step from the last measured pose is driven
    as the arc nearest it. :attr:`inliers` is the last frame's count, :attr:`fallbacks` the
    frames where the fallback's motion was used.
    """

    def __init__(self, calibration_P1: np.ndarray, T_robot_rect: np.ndarray,
                 config: VisualOdometryConfig, *, fallback: PoseSource,
                 start: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
        self.K = np.asarray(calibration_P1, np.float64)[:, :3]
        self.T_robot_rect = np.asarray(T_robot_rect, np.float64)
        self.T_rect_robot = invert(self.T_robot_rect)
        self.config = config
        self.fallback = fallback
        self._pose = np.array(start, np.float64)
        self._measured = self._pose  # the last frame's pose as PnP measured it
        self._fallback_pose: np.ndarray | None = None
        self._gray: np.ndarray | None = None
        self._points: np.ndarray | None = None  # (N, 3) keyframe camera frame, m
        self._pixels: np.ndarray | None = None  # (N, 2) float32, tracked in the last image
        self._T_world_key: np.ndarray | None = None  # (4, 4) the keyframe's rectified camera
        self._T_cam_key = np.eye(4)  # the last frame's camera in the keyframe's
        self.inliers = 0
        self.fallbacks = 0

    def pose(self, frame: StereoFrame, stereo: StereoOutput | None = None) -> np.ndarray:
        if stereo is None:
            raise ValueError("visual odometry needs the stack's stereo output at every frame")
        fallback = np.asarray(self.fallback.pose(frame, stereo), np.float64)
        before, self._fallback_pose = self._fallback_pose, fallback
        gray = cv2.cvtColor(stereo.left_rect, cv2.COLOR_RGB2GRAY)
        if self._gray is not None:
            cfg = self.config
            expected = relative_pose(before, fallback)
            predicted = compose_pose(self._pose, expected)
            T_key_cam = self._track(gray, predicted)
            measured = (None if T_key_cam is None else
                        planar_pose(self._T_world_key @ T_key_cam @ self.T_rect_robot))
            if measured is not None:
                step = relative_pose(self._measured, measured)
                if abs(step[2] - expected[2]) > (cfg.max_turn_disagreement
                                                 + cfg.turn_disagreement * abs(expected[2])):
                    measured = None  # tracks locked a period off on a repetitive texture
            if measured is None:
                self.fallbacks += 1
                self._pose = predicted
                self._points = None
            else:
                self._pose = (arc_step(self._pose, *nearest_arc(step)) if cfg.nonholonomic
                              else measured)
                self._measured = measured
        if self._points is None or len(self._points) < self.config.keyframe_tracks:
            self._keyframe(gray, stereo.depth)
        self._gray = gray
        return self._pose.copy()

    def _track(self, gray: np.ndarray, predicted: np.ndarray) -> np.ndarray | None:
        """T_key_cam (4, 4): the current camera in the keyframe's, or None when too few
        tracks agree. predicted: (x, y, yaw) the fallback's motion puts the robot at: where the
        keyframe's points should appear is where Lucas-Kanade starts looking, and PnP too
        (a turn in place moves the image 40 px a frame: from the last position, a repetitive
        texture such as brick courses locks the tracks one period off, all alike)."""
        cfg = self.config
        if self._points is None or len(self._points) < cfg.min_inliers:
            return None
        T_guess = invert(invert(self._T_world_key) @ pose_matrix(predicted) @ self.T_robot_rect)
        guess = self._pixels.copy()
        cam = self._points @ T_guess[:3, :3].T + T_guess[:3, 3]
        ahead = cam[:, 2] > 1e-3
        uvw = cam[ahead] @ self.K.T
        guess[ahead] = (uvw[:, :2] / uvw[:, 2:]).astype(np.float32)
        lk = {"winSize": LK_WINDOW, "maxLevel": LK_LEVELS}
        p0 = self._pixels.reshape(-1, 1, 2)
        p1, ok1, _ = cv2.calcOpticalFlowPyrLK(self._gray, gray, p0, guess.reshape(-1, 1, 2),
                                              flags=cv2.OPTFLOW_USE_INITIAL_FLOW, **lk)
        back, ok2, _ = cv2.calcOpticalFlowPyrLK(gray, self._gray, p1, None, **lk)
        h, w = gray.shape
        p1 = p1.reshape(-1, 2)
        keep = ((ok1.ravel() == 1) & (ok2.ravel() == 1)
                & (np.linalg.norm(back.reshape(-1, 2) - self._pixels, axis=1)
                   <= cfg.max_track_error)
                & (p1[:, 0] >= 0) & (p1[:, 0] < w) & (p1[:, 1] >= 0) & (p1[:, 1] < h))
        points, pixels = self._points[keep], p1[keep]
        self.inliers = 0
        if len(points) < cfg.min_inliers:
            return None
        # The guess goes in as (3, 1) columns: given (3,) vectors, OpenCV's binding starts
        # from a copy it may not fill, and the same frame gives a different pose run to run.
        rvec0 = cv2.Rodrigues(np.ascontiguousarray(T_guess[:3, :3]))[0].reshape(3, 1)
        found, rvec, tvec, inliers = cv2.solvePnPRansac(
            points, pixels, self.K, None, rvec0, T_guess[:3, 3].reshape(3, 1).copy(),
            useExtrinsicGuess=True, iterationsCount=100,
            reprojectionError=cfg.reprojection_error, confidence=0.999,
            flags=cv2.SOLVEPNP_ITERATIVE)
        if not found or inliers is None or len(inliers) < cfg.min_inliers:
            return None
        inliers = inliers.ravel()
        points, pixels = points[inliers], pixels[inliers]
        if cfg.planar:
            T_cam_key = self._refine_planar(points, pixels,
                                            homogeneous(cv2.Rodrigues(rvec)[0], tvec.ravel()))
        else:
            rvec, tvec = cv2.solvePnPRefineLM(points, pixels, self.K, None, rvec, tvec)
            T_cam_key = homogeneous(cv2.Rodrigues(rvec)[0], tvec.ravel())
        step = T_cam_key @ invert(self._T_cam_key)
        turn = math.acos(min(1.0, max(-1.0, (np.trace(step[:3, :3]) - 1) / 2)))
        if not (np.isfinite(step).all() and np.linalg.norm(step[:3, 3]) <= cfg.max_step
                and turn <= cfg.max_turn):
            return None
        self._T_cam_key = T_cam_key
        self._points, self._pixels = points, pixels
        self.inliers = len(inliers)
        return invert(T_cam_key)

    def _camera_motion(self, motion: np.ndarray) -> np.ndarray:
        """T_cam_key (4, 4) of the robot's planar motion (x, y, yaw) since the keyframe."""
        return self.T_rect_robot @ invert(pose_matrix(motion)) @ self.T_robot_rect

    def _refine_planar(self, points: np.ndarray, pixels: np.ndarray,
                       T_cam_key: np.ndarray) -> np.ndarray:
        """T_cam_key refined on the inliers over the robot's planar motion alone (x, y, yaw
        on the floor, the camera fixed on it), from PnP's 6-DoF solution: a robot on a floor
        neither rolls, pitches nor rises, and leaving those free lets them soak up the
        depth's noise, which then leaks into the yaw (Levenberg-Marquardt on the RANSAC
        inliers, as ``cv2.solvePnPRefineLM`` does over six)."""
        fx, fy, cx, cy = self.K[0, 0], self.K[1, 1], self.K[0, 2], self.K[1, 2]
        R_cam = self.T_rect_robot[:3, :3]
        # the keyframe's points in the keyframe's robot frame, X; the current robot at motion
        # (x, y, yaw) in it sees them at Y = Rz(yaw)^T (X - (x, y, 0)), its camera at R_cam Y + t
        X = transform_points(self.T_robot_rect, points)

        def robot_points(motion: np.ndarray) -> tuple[np.ndarray, float, float]:
            c, s = math.cos(motion[2]), math.sin(motion[2])
            d = X - np.array([motion[0], motion[1], 0.0])
            return np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1],
                                    d[:, 2]]), c, s

        def residuals(motion: np.ndarray) -> np.ndarray:
            p = robot_points(motion)[0] @ R_cam.T + self.T_rect_robot[:3, 3]
            return np.column_stack([fx * p[:, 0] / p[:, 2] + cx - pixels[:, 0],
                                    fy * p[:, 1] / p[:, 2] + cy - pixels[:, 1]]).ravel()

        def jacobian(motion: np.ndarray) -> np.ndarray:
            Y, c, s = robot_points(motion)
            p = Y @ R_cam.T + self.T_rect_robot[:3, 3]
            # d p / d (x, y, yaw): R_cam times dY = (-c, s, 0), (-s, -c, 0), (Y_y, -Y_x, 0)
            dp = np.stack([np.broadcast_to(R_cam @ [-c, s, 0.0], p.shape),
                           np.broadcast_to(R_cam @ [-s, -c, 0.0], p.shape),
                           np.column_stack([Y[:, 1], -Y[:, 0]]) @ R_cam[:, :2].T], axis=2)
            z = p[:, 2:3]
            du = fx * (dp[:, 0] / z - p[:, 0:1] * dp[:, 2] / z ** 2)
            dv = fy * (dp[:, 1] / z - p[:, 1:2] * dp[:, 2] / z ** 2)
            return np.stack([du, dv], axis=1).reshape(-1, 3)

        start = planar_pose(self.T_robot_rect @ invert(T_cam_key) @ self.T_rect_robot)
        fit = least_squares(residuals, start, jac=jacobian, method="lm",
                            x_scale=[0.01, 0.01, 0.01], xtol=1e-6, ftol=1e-6)
        return self._camera_motion(fit.x)

    def _keyframe(self, gray: np.ndarray, depth: np.ndarray) -> None:
        """Start a keyframe at the current pose: corners with smooth, valid depth."""
        cfg = self.config
        z = np.nan_to_num(depth, nan=0.0, posinf=0.0)
        mask = ((z > 0) & (z <= cfg.max_depth)).astype(np.uint8)
        corners = cv2.goodFeaturesToTrack(gray, cfg.max_features, cfg.quality, cfg.min_distance,
                                          mask=mask, blockSize=7)
        self._T_world_key = pose_matrix(self._pose) @ self.T_robot_rect
        self._measured = self._pose
        self._T_cam_key = np.eye(4)
        if corners is None:
            self._points, self._pixels = np.zeros((0, 3)), np.zeros((0, 2), np.float32)
            return
        uv = corners.reshape(-1, 2)
        h, w = z.shape
        u = np.clip(np.rint(uv[:, 0]).astype(np.int64), 1, w - 2)
        v = np.clip(np.rint(uv[:, 1]).astype(np.int64), 1, h - 2)
        offsets = np.array([-1, 0, 1])
        patch = z[v[:, None, None] + offsets[None, :, None],
                  u[:, None, None] + offsets[None, None, :]]  # (N, 3, 3)
        zc = np.median(patch, axis=(1, 2))
        smooth = (patch.min(axis=(1, 2)) > 0) & (
            patch.max(axis=(1, 2)) - patch.min(axis=(1, 2)) <= cfg.depth_step * zc)
        uv, zc = uv[smooth].astype(np.float32), zc[smooth].astype(np.float64)
        self._points = back_project(uv[:, 0], uv[:, 1], zc, self.K)
        self._pixels = uv


def make_pose_source(config: PoseConfig, *, commands: DeadReckoning,
                     read_ticks: Callable[[], Sequence[int]] | None = None,
                     wheel_radius: float | None = None, wheel_base: float | None = None,
                     calibration_P1: np.ndarray | None = None,
                     T_robot_rect: np.ndarray | None = None,
                     start: Sequence[float] = (0.0, 0.0, 0.0)) -> PoseSource:
    """The pose source ``config.source`` names (not ``truth``: the shell has that itself).

    commands: the dead reckoning the shell sends its commands through (the ``commands``
    source, and visual odometry's fallback by default); read_ticks, wheel_radius (used when
    ``config.wheels.wheel_radius`` is None), wheel_base: the encoders, for wheel odometry (or
    visual odometry falling back on it); calibration_P1, T_robot_rect: the stack's rectified
    camera, for visual odometry. Raises ValueError for ``truth`` or a source whose inputs are
    missing.
    """
    def wheels() -> WheelOdometry:
        radius = config.wheels.wheel_radius or wheel_radius
        if read_ticks is None or radius is None or wheel_base is None:
            raise ValueError("wheel odometry needs encoders, the wheel radius and wheel base")
        return WheelOdometry(read_ticks, ticks_per_rev=config.wheels.ticks_per_rev,
                             wheel_radius=radius, wheel_base=wheel_base, start=start)

    if config.source == "commands":
        return commands
    if config.source == "wheel_odometry":
        return wheels()
    if config.source == "visual_odometry":
        if calibration_P1 is None or T_robot_rect is None:
            raise ValueError("visual odometry needs the stack's camera (perception)")
        fallback = wheels() if config.visual.fallback == "wheel_odometry" else commands
        return VisualOdometry(calibration_P1, T_robot_rect, config.visual, fallback=fallback,
                              start=start)
    raise ValueError(f"no pose source for {config.source!r} here")


def trajectory_errors(estimated: np.ndarray, truth: np.ndarray,
                      lengths: Sequence[float] = RPE_LENGTHS) -> dict[str, float]:
    """Drift of an estimated trajectory from the true one, both (N, 3) (x, y, yaw) per frame,
    m and rad, in the same frame.

    ``pose_ate_m``: RMSE of the position error over the frames (no alignment: both start at
    the true start). ``pose_rpe_trans_pct``, ``pose_rpe_rot_deg_per_m``: for every frame i and
    length L in ``lengths``, the first frame j at least L m of true path later; the error of
    the estimated motion i→j against the true one (KITTI: inv(est_ij)·true_ij), its
    translation in % of L and its rotation in ° per m of L, averaged over all such segments
    (NaN when the path is shorter than the shortest length).
    """
    est, tru = np.asarray(estimated, np.float64), np.asarray(truth, np.float64)
    nan = float("nan")
    if len(tru) == 0:
        return {"pose_ate_m": nan, "pose_rpe_trans_pct": nan, "pose_rpe_rot_deg_per_m": nan}
    ate = float(np.sqrt(np.mean(np.sum((est[:, :2] - tru[:, :2]) ** 2, axis=1))))
    dist = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(tru[:, :2], axis=0).T))])
    t_err, r_err = [], []
    for length in lengths:
        j = np.searchsorted(dist, dist + length - 1e-12)
        i = np.flatnonzero(j < len(tru))
        if not len(i):
            continue
        j = j[i]
        err = relative_pose(relative_pose(est[i], est[j]), relative_pose(tru[i], tru[j]))
        t_err.append(np.hypot(err[:, 0], err[:, 1]) / length)
        r_err.append(np.abs(err[:, 2]) / length)
    if not t_err:
        return {"pose_ate_m": ate, "pose_rpe_trans_pct": nan, "pose_rpe_rot_deg_per_m": nan}
    return {"pose_ate_m": ate,
            "pose_rpe_trans_pct": float(np.mean(np.concatenate(t_err)) * 100),
            "pose_rpe_rot_deg_per_m": float(np.degrees(np.mean(np.concatenate(r_err))))}
