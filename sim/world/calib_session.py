"""Calibration sessions: a chessboard moved through seeded poses in front of the simulated rig.

A scenario with a ``calibration_session:`` block (:class:`CalibSessionConfig`) gets a mocap
body ``calib_target`` carrying an exact chessboard (:mod:`sim.world.scene`). :func:`board_poses`
draws ``views`` poses of the board in the left camera's frame that cover the view of both
cameras the way ROS ``camera_calibration`` measures it — board centre over X and Y, size and
skew — as a Latin hypercube over those four axes: each axis is split into ``views`` strata and
every stratum is used once. Size maps to distance (near = large), skew to how far the board is
tilted; X and Y aim the board's centre at a point up to EDGE_PUSH half-images from the centre,
and the board is pushed towards it, along x and then along y, as far as it stays inside both
images (with ``margin_px``) under the *true*, distorted calibration and clear of the floor and
walls, so the views reach the image edges and corners where distortion is largest. The side of
the board towards its aim is tilted away from the camera (give or take 45°): far parts have
less disparity, so the board stays in view of the other camera closer to the edge.
:func:`render_session` renders those views through the rig and its lens model and writes::

    DIR/left/NNN.png, DIR/right/NNN.png   the distorted pairs (the layout `calibrate` reads)
    DIR/true_calibration.yaml             the calibration the images were made with

:func:`run_calibration_check` calibrates the folder with :func:`stereo.calibration.
calibrate_stereo_folder` and compares recovered with true (:data:`TOLERANCES`): focal lengths,
principal points, the effect of distortion over a grid across the image (every raw pixel the
rectified view shows, :func:`used_pixels`; projective differences removed, see
:func:`distortion_difference`), the baseline, and the rectified epipolar error of exact
correspondences.
"""

from __future__ import annotations

import functools
import logging
import os
import tempfile
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from sim.scenario.schema import CalibSessionConfig, ScenarioSpec
from sim.world.mj import load_mujoco
from sim.world.rig import SimStereoRig
from stereo.atomic import unstaged, write_bytes_atomic
from stereo.calibration import CalibrationResult, calibrate_stereo_folder
from stereo.errors import ConfigError
from stereo.stereo_calibration import StereoCalibration, load_calibration, save_calibration

logger = logging.getLogger(__name__)

#: The true calibration's file name in a session folder.
TRUE_CALIBRATION = "true_calibration.yaml"
#: Where ``--check`` writes the recovered calibration.
RECOVERED_CALIBRATION = "recovered_calibration.yaml"
_UNDISTORT_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-14)


# ------------------------------------------------------------------------------------ poses

#: R_cam_board of an upright board facing the camera: board x = image x, board y = image up,
#: the printed side (+z) towards the camera.
_UPRIGHT = np.diag([1.0, -1.0, -1.0])
#: White margin around the squares that must stay in view for the detector, in squares.
VISIBLE_BORDER_SQUARES = 1.0
#: Aims reach this multiple of the half image size: 8 in 9 views meet an edge, 4 in 9 a corner.
EDGE_PUSH = 3.0
#: Smallest side of a square in the image (at the board's centre), px.
MIN_SQUARE_PX = 7.0
#: Smallest height of the board above the floor and distance from the room's walls, m.
CLEARANCE_M = 0.02


@dataclass(frozen=True, eq=False)
class Stage:
    """Where the board can go: the pose of the left camera (OpenCV axes) in the world and the
    room's ``world.bounds`` (x_min, x_max, y_min, y_max), m; the floor is z = 0."""

    T_world_cam: np.ndarray
    bounds: tuple[float, float, float, float]

    def contains(self, points_cam: np.ndarray) -> bool:
        p = points_cam @ self.T_world_cam[:3, :3].T + self.T_world_cam[:3, 3]
        x0, x1, y0, y1 = self.bounds
        c = CLEARANCE_M
        return bool(((p[:, 2] >= c) & (p[:, 0] >= x0 + c) & (p[:, 0] <= x1 - c)
                     & (p[:, 1] >= y0 + c) & (p[:, 1] <= y1 - c)).all())


def _outline(session: CalibSessionConfig, per_side: int = 9) -> np.ndarray:
    """(4 * per_side, 3) points around the squares plus the visible border, board frame, m."""
    border = min(session.border_squares, VISIBLE_BORDER_SQUARES)
    w = (session.board_cols + 1 + 2 * border) * session.square
    h = (session.board_rows + 1 + 2 * border) * session.square
    t = np.linspace(-0.5, 0.5, per_side, endpoint=False)
    edges = [np.c_[t * w, np.full_like(t, h / 2)], np.c_[np.full_like(t, w / 2), -t * h],
             np.c_[-t * w, np.full_like(t, -h / 2)], np.c_[np.full_like(t, -w / 2), t * h]]
    xy = np.concatenate(edges)
    return np.c_[xy, np.zeros(len(xy))]


def _in_view(points_cam: np.ndarray, calib: StereoCalibration, margin: float) -> bool:
    """Whether left-camera points are in front of both cameras and inside both images."""
    w, h = calib.image_size
    for R, T, K, D in ((np.eye(3), np.zeros(3), calib.K1, calib.D1),
                       (calib.R, calib.T, calib.K2, calib.D2)):
        p = points_cam @ R.T + T
        if (p[:, 2] <= 0.05).any():
            return False
        # Beyond the image's field of view, a distortion polynomial can fold points back in:
        # require the undistorted direction inside the corners' too.
        xy = p[:, :2] / p[:, 2:]
        corners = np.array([[0, 0], [w - 1, 0], [0, h - 1], [w - 1, h - 1]], np.float64)
        limit = np.abs(cv2.undistortPoints(corners.reshape(-1, 1, 2), K, D).reshape(-1, 2))
        if (np.abs(xy) > limit.max(axis=0)).any():
            return False
        uv = cv2.projectPoints(p, np.zeros(3), np.zeros(3), K, D)[0].reshape(-1, 2)
        if ((uv < margin) | (uv > np.array([w - 1, h - 1]) - margin)).any():
            return False
    return True


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    return cv2.Rodrigues(np.asarray(axis, np.float64) * angle)[0]


def _place(session: CalibSessionConfig, calib: StereoCalibration, stage: Stage | None,
           R: np.ndarray, aim: np.ndarray, z: float) -> np.ndarray | None:
    """T_cam_board (4, 4) of a board with orientation R at depth z (further if it must be), its
    centre moved from the principal point by up to ``aim`` (px) — first along x, then along y,
    each as far as the board fits (so aims beyond the edge put it into an image corner); None
    if it fits nowhere."""
    outline = _outline(session)
    K_inv = np.linalg.inv(calib.K1)

    def centre(offset: np.ndarray, z: float) -> np.ndarray:
        return K_inv @ np.array([*(calib.K1[:2, 2] + offset), 1.0]) * z

    def fits(offset: np.ndarray, z: float) -> bool:
        pts = outline @ R.T + centre(offset, z)
        return _in_view(pts, calib, session.margin_px) and (stage is None or stage.contains(pts))

    def push(offset: np.ndarray, step: np.ndarray, z: float) -> np.ndarray:
        """offset + a·step with the largest a in [0, 1] that fits (bisection)."""
        if fits(offset + step, z):
            return offset + step
        lo, hi = 0.0, 1.0
        for _ in range(16):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if fits(offset + mid * step, z) else (lo, mid)
        return offset + lo * step

    # Start from the first fitting offset towards the aim, going further away if none fits.
    z_max = session.distance_m[1] * 2
    while z <= z_max:
        offset = next((a * aim for a in np.linspace(0.0, 1.0, 9) if fits(a * aim, z)), None)
        if offset is not None:
            break
        z *= 1.1
    else:
        return None
    offset = push(offset, np.array([aim[0] - offset[0], 0.0]), z)
    offset = push(offset, np.array([0.0, aim[1] - offset[1]]), z)
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = centre(offset, z)
    return T


def board_poses(session: CalibSessionConfig, calib: StereoCalibration,
                rng: np.random.Generator, stage: Stage | None = None) -> list[np.ndarray]:
    """``session.views`` board poses ``T_cam_board`` (4, 4) float64 in the left camera frame
    (OpenCV axes, m), each with the chessboard (and up to one square of its white border)
    inside both images of ``calib`` with ``margin_px`` to spare, squares no smaller than
    MIN_SQUARE_PX and, with a ``stage``, the whole board above the floor and inside the room.

    Aims are drawn as a Latin hypercube over ROS's (X, Y, size, skew); X and Y aim up to
    EDGE_PUSH half-images from the centre, so many views meet the edges and corners of the
    image, where distortion is strongest and least constrained.
    Raises :class:`ConfigError` when the board fits nowhere up to twice ``distance_m``'s far end.
    """
    n = session.views
    strata = np.stack([(rng.permutation(n) + rng.uniform(size=n)) / n for _ in range(4)], axis=1)
    w, h = calib.image_size
    near, far = session.distance_m
    poses = []
    for x_u, y_u, size_u, skew_u in strata:
        aim = (2 * np.array([x_u, y_u]) - 1) * (np.array([w, h]) - 1) * EDGE_PUSH / 2
        # Tilt the side of the board towards the aim away from the camera (give or take 45°):
        # far parts have little disparity, so the board reaches closer to the edges in both
        # images; rotating about d × z turns direction d (in the image plane) towards +z.
        phi = np.arctan2(aim[1], aim[0]) + rng.uniform(-np.pi / 4, np.pi / 4)
        d = np.array([np.cos(phi), np.sin(phi), 0.0])
        tilt = _axis_angle(np.cross(d, [0.0, 0.0, 1.0]), skew_u * session.tilt_rad)
        roll = _axis_angle([0.0, 0.0, 1.0], rng.uniform(-session.roll_rad, session.roll_rad))
        R = tilt @ _UPRIGHT @ roll
        # Squares foreshortened below MIN_SQUARE_PX are missed by the detectors: come nearer.
        z_sharp = (calib.K1[0, 0] * session.square * np.cos(skew_u * session.tilt_rad)
                   / MIN_SQUARE_PX)
        T = _place(session, calib, stage, R, aim, min(far - size_u * (far - near), z_sharp))
        if T is None:
            bw, bh = session.board_size
            raise ConfigError(
                f"calibration_session: a {bw:.3f} x {bh:.3f} m board fits in neither view (or "
                f"not above the floor) at distances up to {2 * far} m: lower square or change "
                "distance_m")
        poses.append(T)
    return poses


# ------------------------------------------------------------------------------------ render


def _session_of(rig: SimStereoRig) -> CalibSessionConfig:
    session = rig.spec.calibration_session
    if session is None or rig.scene.calib_mocap is None:
        raise ConfigError(f"scenario {rig.spec.name or '<unnamed>'!r} has no "
                          "calibration_session: block (see scenarios/calib_session.yaml)")
    return session


def render_session(
    rig: SimStereoRig, out_dir: str | os.PathLike[str], *,
    progress: Callable[[Iterable, int], Iterable] | None = None,
) -> list[str]:
    """Render the session of ``rig``'s scenario into ``out_dir``; returns the pair names.

    rig: a :class:`sim.world.rig.SimStereoRig` of a scenario with ``calibration_session`` (its
        truth is not needed: build it with ``truth=False``). The robot stays at its start pose;
        the board moves through :func:`board_poses` (seeded by the session's seed, else the
        scenario's) relative to the left camera.
    progress: wraps the iterable of poses with its length (as for calibrate_stereo_folder).
    Writes ``left/NNN.png``, ``right/NNN.png`` and ``true_calibration.yaml``, each atomically.
    """
    mj = load_mujoco()
    session = _session_of(rig)
    seed = rig.spec.seed if session.seed is None else session.seed
    T_world_cam = rig.T_world_cam()
    stage = Stage(T_world_cam, rig.spec.world.bounds)
    poses = board_poses(session, rig.calibration, np.random.default_rng([seed, 0xCA1B]), stage)
    root = Path(out_dir)
    mocap = rig.scene.calib_mocap
    quat = np.empty(4)
    names = []
    items: Iterable = enumerate(poses)
    if progress is not None:
        items = progress(items, len(poses))
    for i, T_cam_board in items:
        T_world_board = T_world_cam @ T_cam_board
        rig.data.mocap_pos[mocap] = T_world_board[:3, 3]
        mj.mju_mat2Quat(quat, np.ascontiguousarray(T_world_board[:3, :3]).ravel())
        rig.data.mocap_quat[mocap] = quat
        rig.forward()
        frame = rig.read()
        name = f"{i:03d}.png"
        for side, img in (("left", frame.left), ("right", frame.right)):
            ok, png = cv2.imencode(".png", cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
            if not ok:  # pragma: no cover - encoding a uint8 image does not fail
                raise RuntimeError("cv2.imencode failed to encode a PNG")
            write_bytes_atomic(root / side / name, png.tobytes())
        names.append(name)
    save_calibration(rig.calibration, root / TRUE_CALIBRATION)
    logger.info("calibration session: %d pairs written to %s", len(names), root)
    return names


# ------------------------------------------------------------------------------------ check

#: Largest acceptable differences, recovered vs true (the issue's targets; distortion from the
#: spread over 20 seeds, where 0.3 px failed one: tests/benchmarks/test_bench_calibration.py).
TOLERANCES = {
    "focal": 0.005,  # relative, each of fx, fy
    "principal_point": 2.0,  # px
    "distortion": 0.5,  # px, largest non-projective difference over the rectified view
    "baseline": 0.01,  # relative
    "epipolar": 0.25,  # px, mean |y_left - y_right| of exact correspondences, rectified
}


@dataclass(frozen=True)
class CheckRow:
    """One compared quantity: ``error`` (in ``unit``) passes when <= ``tolerance``."""

    quantity: str
    true: float
    recovered: float
    error: float
    tolerance: float
    unit: str

    @property
    def ok(self) -> bool:
        return bool(self.error <= self.tolerance)


@dataclass(frozen=True)
class CalibCheckResult:
    """Recovered vs true calibration of a session; ``result`` is the calibration's own output."""

    rows: tuple[CheckRow, ...]
    result: CalibrationResult
    truth: StereoCalibration

    @property
    def passed(self) -> bool:
        return all(r.ok for r in self.rows)

    @property
    def failures(self) -> tuple[CheckRow, ...]:
        return tuple(r for r in self.rows if not r.ok)


def used_pixels(calib: StereoCalibration, n: tuple[int, int] = (33, 25)) -> tuple[np.ndarray, ...]:
    """Raw pixels that rectification with ``calib`` uses, per camera: (N, 1, 2) float64 each.

    A grid spanning the whole rectified image (edges included) is mapped back into each raw
    image (rectified ray, rotated by R1/R2 back into the camera, distorted and projected with
    K, D). This is "the image" as far as the stereo stack is concerned: with barrel distortion
    and ``alpha = 0`` it stops short of the raw image's extreme corners (by about 20 px at
    640x480 with k1 = -0.18), which no rectified pixel shows and no stereo view of a board can
    constrain well.
    """
    w, h = calib.image_size
    u, v = np.meshgrid(np.linspace(0, w - 1, n[0]), np.linspace(0, h - 1, n[1]))
    rect = np.stack([u.ravel(), v.ravel(), np.ones(u.size)], -1)
    out = []
    for K, D, R, P in ((calib.K1, calib.D1, calib.R1, calib.P1),
                       (calib.K2, calib.D2, calib.R2, calib.P2)):
        rays = rect @ np.linalg.inv(P[:, :3]).T @ R
        out.append(cv2.projectPoints(rays, np.zeros(3), np.zeros(3), K, D)[0])
    return tuple(out)


def distortion_extent(K: np.ndarray, D: np.ndarray, pixels: np.ndarray) -> float:
    """Largest displacement, px, that the lens model (K, D) undoes at raw ``pixels`` (N, 1, 2)."""
    undistorted = cv2.undistortPoints(pixels, K, D, P=K, criteria=_UNDISTORT_CRITERIA)
    return float(np.linalg.norm((undistorted - pixels).reshape(-1, 2), axis=1).max())


def distortion_difference(K_true: np.ndarray, D_true: np.ndarray, K: np.ndarray, D: np.ndarray,
                          pixels: np.ndarray) -> float:
    """Largest difference, px, between the effects of two lens models at raw ``pixels``
    (N, 1, 2).

    Each pixel is undistorted with each model and expressed in the true camera's pixels
    (``P = K_true``). Differences of K (focal length, principal point) and a small rotation of
    the camera are projective — a homography between the two undistorted point sets — and are
    checked in their own rows or absorbed by the extrinsics, so the best-fitting homography is
    removed first; what remains is the distortion's effect, the non-projective part.
    """
    true = cv2.undistortPoints(pixels, K_true, D_true, P=K_true, criteria=_UNDISTORT_CRITERIA)
    recovered = cv2.undistortPoints(pixels, K, D, P=K_true, criteria=_UNDISTORT_CRITERIA)
    H, _ = cv2.findHomography(recovered, true, 0)
    aligned = cv2.perspectiveTransform(recovered, H)
    return float(np.linalg.norm((aligned - true).reshape(-1, 2), axis=1).max())


def epipolar_errors(truth: StereoCalibration, calib: StereoCalibration,
                    rng: np.random.Generator, n: int = 4000,
                    depth_m: tuple[float, float] = (0.4, 8.0)) -> np.ndarray:
    """|y_left - y_right|, px, after rectification with ``calib`` of exact correspondences:
    random pixels of the true left image at depths log-uniform in ``depth_m``, projected into
    the true right image (those that land inside it)."""
    w, h = truth.image_size
    px = rng.uniform([0, 0], [w - 1, h - 1], size=(n, 2)).reshape(-1, 1, 2)
    rays = cv2.undistortPoints(px, truth.K1, truth.D1, criteria=_UNDISTORT_CRITERIA)
    z = np.exp(rng.uniform(*np.log(depth_m), size=n))
    pts = np.c_[rays.reshape(-1, 2), np.ones(n)] * z[:, None]
    right = cv2.projectPoints(pts, cv2.Rodrigues(truth.R)[0], truth.T, truth.K2,
                              truth.D2)[0].reshape(-1, 2)
    keep = ((right >= 0) & (right <= [w - 1, h - 1])).all(axis=1)
    y = [cv2.undistortPoints(p[keep].reshape(-1, 1, 2), K, D, R=R, P=P,
                             criteria=_UNDISTORT_CRITERIA)[:, 0, 1]
         for p, K, D, R, P in ((px.reshape(-1, 2), calib.K1, calib.D1, calib.R1, calib.P1),
                               (right, calib.K2, calib.D2, calib.R2, calib.P2))]
    return np.abs(y[0] - y[1])


def compare_calibrations(truth: StereoCalibration, calib: StereoCalibration,
                         seed: int = 0) -> tuple[CheckRow, ...]:
    """Recovered ``calib`` against ``truth``, one row per quantity and camera (see TOLERANCES).

    Distortion rows show, as true and recovered, the largest displacement each lens model
    undoes over the rectified view (:func:`used_pixels`), and as error their difference
    (:func:`distortion_difference`); ``seed`` draws the correspondences of the epipolar row.
    """
    rows = []
    used = used_pixels(truth)
    for side, (Kt, Dt, K, D), px in zip(("left", "right"),
                                        ((truth.K1, truth.D1, calib.K1, calib.D1),
                                         (truth.K2, truth.D2, calib.K2, calib.D2)), used,
                                        strict=True):
        for axis, i in (("fx", 0), ("fy", 1)):
            rows.append(CheckRow(f"{side} {axis}", Kt[i, i], K[i, i],
                                 abs(K[i, i] / Kt[i, i] - 1), TOLERANCES["focal"], "relative"))
        for axis, i in (("cx", 0), ("cy", 1)):
            rows.append(CheckRow(f"{side} {axis}", Kt[i, 2], K[i, 2], abs(K[i, 2] - Kt[i, 2]),
                                 TOLERANCES["principal_point"], "px"))
        rows.append(CheckRow(f"{side} distortion", distortion_extent(Kt, Dt, px),
                             distortion_extent(K, D, px), distortion_difference(Kt, Dt, K, D, px),
                             TOLERANCES["distortion"], "px (max)"))
    rows.append(CheckRow("baseline", truth.baseline, calib.baseline,
                         abs(calib.baseline / truth.baseline - 1), TOLERANCES["baseline"],
                         "relative"))
    epi = epipolar_errors(truth, calib, np.random.default_rng(seed))
    rows.append(CheckRow("epipolar error", 0.0, float(epi.mean()), float(epi.mean()),
                         TOLERANCES["epipolar"], "px (mean)"))
    return tuple(rows)


def run_calibration_check(
    out_dir: str | os.PathLike[str], session: CalibSessionConfig, *,
    progress: Callable[[Iterable, int], Iterable] | None = None,
) -> CalibCheckResult:
    """Calibrate the session in ``out_dir`` and compare with its ``true_calibration.yaml``.

    Writes the recovered calibration to ``out_dir/recovered_calibration.yaml``.
    """
    root = Path(out_dir)
    truth = load_calibration(root / TRUE_CALIBRATION)
    result = calibrate_stereo_folder(root, session.pattern, session.square, progress=progress)
    save_calibration(result.calibration, root / RECOVERED_CALIBRATION)
    return CalibCheckResult(compare_calibrations(truth, result.calibration), result, truth)


#: compare_calibrations row name (without the camera) -> metric name.
_METRICS = {"fx": "focal_err_rel", "fy": "focal_err_rel", "cx": "principal_point_err_px",
            "cy": "principal_point_err_px", "distortion": "distortion_err_px",
            "baseline": "baseline_err_rel", "epipolar error": "epipolar_err_px"}


def worst_errors(rows: Iterable[CheckRow]) -> dict[str, float]:
    """The worst error over both cameras of each compared quantity, by metric name
    (``focal_err_rel``, ``principal_point_err_px``, ``distortion_err_px``, ``baseline_err_rel``,
    ``epipolar_err_px``: the names of :data:`TOLERANCES`)."""
    out: dict[str, float] = {}
    for row in rows:
        quantity = row.quantity.split(" ", 1)[1] if row.quantity.startswith(
            ("left ", "right ")) else row.quantity
        name = _METRICS[quantity]
        out[name] = max(out.get(name, 0.0), float(row.error))
    return out


# ------------------------------------------------------------------------ calibrate, then drive

#: Height of the rig's left camera above the floor during a session in a driving scenario's
#: room, m, at least: table height, so that the board reaches the bottom of the view without
#: touching the floor (as in scenarios/calib_session.yaml; the calibration does not depend on
#: the mount).
SESSION_CAMERA_HEIGHT = 0.8


def session_scenario(spec: ScenarioSpec, session: CalibSessionConfig | None = None,
                     views: int | None = None) -> ScenarioSpec:
    """Where a driving scenario's rig is calibrated: its rig (lens, noise, resolution) in its
    room emptied of obstacles (and of the variants that move them), the camera at table height,
    with ``session`` (default: the
    scenario's ``calibration_session:``, else :class:`CalibSessionConfig`'s defaults) and
    ``views`` board poses if given."""
    session = session or spec.calibration_session or CalibSessionConfig()
    if views is not None:
        session = session.model_copy(update={"views": views})
    height = max(spec.agv.camera.height, SESSION_CAMERA_HEIGHT)
    camera = spec.agv.camera.model_copy(update={"height": height})
    return spec.model_copy(update={"obstacles": [], "variants": {},
                                   "calibration_session": session,
                                   "agv": spec.agv.model_copy(update={"camera": camera})})


def calibrate_session(spec: ScenarioSpec) -> CalibCheckResult:
    """Render the scenario's calibration session where its rig is calibrated
    (:func:`session_scenario`), calibrate it as ``stereonav calibrate`` does and compare with
    the truth: what ``agent.calibration: session`` drives with. The same scenario (its seed
    included) gives the same calibration, computed once per process."""
    return _calibrate_session(session_scenario(spec).model_dump_json())


@functools.lru_cache(maxsize=8)
def _calibrate_session(spec_json: str) -> CalibCheckResult:
    spec = ScenarioSpec.model_validate_json(spec_json)
    with unstaged(), tempfile.TemporaryDirectory(prefix="stereonav-session-") as tmp:
        with SimStereoRig(spec, truth=False) as rig:
            render_session(rig, tmp)
        assert spec.calibration_session is not None
        return run_calibration_check(tmp, spec.calibration_session)
