"""The calibration of a stereo rig: intrinsics, extrinsics and rectification.

Conventions (OpenCV's): ``R``, ``T`` map points from the left camera frame to the right one,
``X_right = R @ X_left + T``; with the right camera on the +x side of the left one, ``T[0] < 0``.
Rectification uses ``CALIB_ZERO_DISPARITY`` so both rectified cameras share the principal point,
and ``Q`` maps (u, v, d, 1) in the rectified left image to homogeneous 3-D points in the
rectified left camera frame (metres).

Files: :func:`save_calibration` / :func:`load_calibration` use OpenCV FileStorage YAML (readable
by plain ``cv2.FileStorage``); :func:`export_ros_camera_info` writes the two ROS ``camera_info``
YAML files; :func:`check_calibration` runs the sanity checks no calibration tool gives.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from stereo.atomic import write_text_atomic
from stereo.config import read_text
from stereo.errors import CalibrationError, InputFileError


@dataclass(frozen=True, eq=False)
class StereoCalibration:
    """A calibrated stereo rig. Matrices are float64 numpy arrays; lengths in metres.

    image_size: (width, height) in px of the raw (and rectified) images.
    K1, K2: (3, 3) camera matrices; D1, D2: (5,) distortion (k1, k2, p1, p2, k3).
    R: (3, 3), T: (3,) left → right; E, F: (3, 3) essential and fundamental matrices.
    R1, R2: (3, 3) rectifying rotations; P1, P2: (3, 4) rectified projections; Q: (4, 4).
    rms_*: reprojection RMS in px of the calibration that produced it (NaN for ground truth).
    """

    image_size: tuple[int, int]
    K1: np.ndarray
    D1: np.ndarray
    K2: np.ndarray
    D2: np.ndarray
    R: np.ndarray
    T: np.ndarray
    E: np.ndarray
    F: np.ndarray
    R1: np.ndarray
    R2: np.ndarray
    P1: np.ndarray
    P2: np.ndarray
    Q: np.ndarray
    rms_left: float = float("nan")
    rms_right: float = float("nan")
    rms_stereo: float = float("nan")

    @property
    def baseline(self) -> float:
        """Distance between the two camera centres, m."""
        return float(np.linalg.norm(self.T))

    @property
    def focal(self) -> float:
        """Focal length of the rectified cameras, px (the f of Z = f·B/d)."""
        return float(self.P1[0, 0])

    @property
    def rectified_baseline(self) -> float:
        """The B of Z = f·B/d as the rectified projections encode it, m (> 0 for a proper rig)."""
        return float(-self.P2[0, 3] / self.P2[0, 0])

    @classmethod
    def from_rig(
        cls,
        image_size: tuple[int, int],
        K1: np.ndarray,
        D1: np.ndarray,
        K2: np.ndarray,
        D2: np.ndarray,
        R: np.ndarray,
        T: np.ndarray,
        *,
        alpha: float = 0.0,
        rms: tuple[float, float, float] = (float("nan"),) * 3,
    ) -> StereoCalibration:
        """Complete a rig description (intrinsics, R, T) with E, F and rectification."""
        K1, K2, R = (np.asarray(a, np.float64).reshape(3, 3) for a in (K1, K2, R))
        D1, D2 = (np.asarray(d, np.float64).reshape(-1)[:5] for d in (D1, D2))
        T = np.asarray(T, np.float64).reshape(3)
        tx = np.array([[0.0, -T[2], T[1]], [T[2], 0.0, -T[0]], [-T[1], T[0], 0.0]])
        E = tx @ R
        F = np.linalg.inv(K2).T @ E @ np.linalg.inv(K1)
        F = F / F[2, 2] if abs(F[2, 2]) > 1e-12 else F
        size = (int(image_size[0]), int(image_size[1]))
        R1, R2, P1, P2, Q, _, _ = cv2.stereoRectify(
            K1, D1, K2, D2, size, R, T.reshape(3, 1), flags=cv2.CALIB_ZERO_DISPARITY, alpha=alpha
        )
        return cls(
            image_size=size, K1=K1, D1=D1, K2=K2, D2=D2, R=R, T=T, E=E, F=F,
            R1=R1, R2=R2, P1=P1, P2=P2, Q=Q,
            rms_left=float(rms[0]), rms_right=float(rms[1]), rms_stereo=float(rms[2]),
        )


# --- FileStorage YAML -------------------------------------------------------------------------

_MATRIX_SHAPES = {
    "K1": (3, 3), "D1": (1, 5), "K2": (3, 3), "D2": (1, 5), "R": (3, 3), "T": (3, 1),
    "E": (3, 3), "F": (3, 3), "R1": (3, 3), "R2": (3, 3), "P1": (3, 4), "P2": (3, 4),
    "Q": (4, 4),
}
_RMS_FIELDS = ("rms_left", "rms_right", "rms_stereo")


def calibration_to_yaml(calib: StereoCalibration) -> str:
    """The calibration as OpenCV FileStorage YAML text (what :func:`save_calibration` writes)."""
    fs = cv2.FileStorage(".yaml", cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_MEMORY
                         | cv2.FILE_STORAGE_FORMAT_YAML)
    fs.writeComment("stereonav stereo calibration. Lengths in metres, image quantities in px.")
    fs.writeComment("X_right = R X_left + T; D = (k1, k2, p1, p2, k3); Q maps (u, v, d, 1) of")
    fs.writeComment("the rectified left image to the rectified left camera frame.")
    fs.write("image_width", int(calib.image_size[0]))
    fs.write("image_height", int(calib.image_size[1]))
    for name, shape in _MATRIX_SHAPES.items():
        fs.write(name, np.asarray(getattr(calib, name), np.float64).reshape(shape))
    for name in _RMS_FIELDS:
        fs.write(name, float(getattr(calib, name)))
    return fs.releaseAndGetString()


def save_calibration(calib: StereoCalibration, path: str | os.PathLike[str]) -> None:
    """Write ``calib`` to ``path`` as FileStorage YAML, atomically (never half-written)."""
    write_text_atomic(path, calibration_to_yaml(calib))


def _open_storage(text: str, source: str) -> cv2.FileStorage:
    try:
        fs = cv2.FileStorage(text, cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY)
    except (cv2.error, SystemError) as exc:
        # OpenCV names the "file" by its content in memory mode: keep only line and problem.
        detail = str(exc.__cause__ or exc).strip().splitlines()[-1]
        m = re.search(r"\((\d+)\): (.*?)'?$", detail)
        where, problem = (f":{m.group(1)}", m.group(2)) if m else ("", detail)
        raise InputFileError(
            f"{source}{where}: not an OpenCV FileStorage calibration file: {problem}") from None
    if not fs.root().isMap():  # a top-level list: OpenCV would assert on every field lookup
        fs.release()
        raise InputFileError(f"{source}: not an OpenCV FileStorage calibration file: the top "
                             "level is not a mapping of fields")
    return fs


def _is_rotation(M: np.ndarray) -> bool:
    return bool(np.abs(M @ M.T - np.eye(3)).max() < 1e-6 and np.linalg.det(M) > 0)


def _check_matrix(name: str, M: np.ndarray) -> str | None:
    """The problem with one matrix field, or None (M already has the expected shape)."""
    if not np.isfinite(M).all():
        return f"{name}: contains non-finite values"
    if name in ("K1", "K2"):
        if M[0, 0] <= 0 or M[1, 1] <= 0:
            return f"{name}: focal lengths must be > 0 (got fx={M[0, 0]:g}, fy={M[1, 1]:g})"
        if np.abs(M[2] - (0, 0, 1)).max() > 1e-9 or M[1, 0] != 0 or M[2, 0] != 0:
            return f"{name}: not a camera matrix (expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]])"
    if name in ("R", "R1", "R2") and not _is_rotation(M):
        return f"{name}: not a rotation matrix (R R^T != I or det <= 0)"
    if name == "T" and np.linalg.norm(M) == 0:
        return "T: zero translation between the cameras"
    return None


#: The element types of an opencv-matrix (one channel) that a calibration may use.
_MATRIX_DTYPES = ("d", "f", "i", "u", "c", "w", "s")


def _is_number(node: cv2.FileNode) -> bool:
    return node.isReal() or node.isInt()


def _read_matrix(node: cv2.FileNode) -> np.ndarray | None:
    """``node`` as an opencv-matrix, or None when it is not a well-formed one.

    Its fields are checked before OpenCV reads it: OpenCV 5 corrupts its heap and aborts the
    process on a matrix with ``rows`` but no ``cols`` (and raises on other defects)."""
    if not node.isMap():
        return None
    rows, cols, dt, data = (node.getNode(k) for k in ("rows", "cols", "dt", "data"))
    if not (rows.isInt() and cols.isInt() and dt.isString()):
        return None
    r, c = rows.real(), cols.real()
    if not (1 <= r <= 16 and 1 <= c <= 16) or dt.string() not in _MATRIX_DTYPES:
        return None
    n = int(r) * int(c)
    if data.isSeq():
        if data.size() != n or not all(_is_number(data.at(i)) for i in range(n)):
            return None
    elif not (n == 1 and _is_number(data)):
        return None
    try:
        return node.mat()
    except cv2.error:
        return None


def parse_calibration(text: str, source: str = "<string>") -> StereoCalibration:
    """Parse FileStorage YAML text; every problem is reported at once, naming ``source``.

    Raises :class:`InputFileError` when the text is not FileStorage at all, and
    :class:`CalibrationError` listing each missing field, wrong shape or bad value.
    """
    fs = _open_storage(text, source)
    try:
        problems: list[str] = []
        size: list[int] = []
        for name in ("image_width", "image_height"):
            node = fs.getNode(name)
            value = node.real() if node.isReal() or node.isInt() else None
            if node.empty():
                problems.append(f"{name}: missing")
            elif value is None or not 0 < value < 2**31 or value != int(value):
                problems.append(f"{name}: expected a positive integer (got {_node_text(node)})")
            else:
                size.append(int(value))
        values: dict[str, object] = {}
        for name, shape in _MATRIX_SHAPES.items():
            node = fs.getNode(name)
            if node.empty():
                problems.append(f"{name}: missing")
                continue
            M = _read_matrix(node)
            if M is None:
                problems.append(f"{name}: expected an opencv-matrix with rows, cols, dt and "
                                f"data (got {_node_text(node)})")
                continue
            M = np.asarray(M, np.float64)
            if M.size != math.prod(shape) or (M.ndim == 2 and 1 not in shape
                                              and M.shape != shape):
                problems.append(f"{name}: expected shape {shape[0]}x{shape[1]}, got "
                                + "x".join(str(n) for n in M.shape))
                continue
            M = M.reshape(shape)
            problem = _check_matrix(name, M)
            if problem:
                problems.append(problem)
            values[name] = M
        for name in _RMS_FIELDS:
            node = fs.getNode(name)
            if node.empty():
                values[name] = float("nan")
            elif node.isReal() or node.isInt():
                values[name] = float(node.real())
            else:
                problems.append(f"{name}: expected a number (got {_node_text(node)})")
    finally:
        fs.release()
    if problems:
        raise CalibrationError(f"{source}: invalid calibration: " + "; ".join(problems))
    for name in ("D1", "D2", "T"):
        values[name] = values[name].reshape(-1)  # type: ignore[union-attr]
    return StereoCalibration(image_size=(size[0], size[1]), **values)  # type: ignore[arg-type]


def _node_text(node: cv2.FileNode) -> str:
    if node.isString():
        try:
            text = node.string()
        except UnicodeDecodeError:  # OpenCV hands back bytes that are not UTF-8
            return "a string that is not UTF-8"
        return repr(text) if len(text) <= 40 else repr(text[:37]) + "..."
    if node.isSeq():
        return f"a sequence of {node.size()}"
    if node.isMap():
        return "a mapping"
    return repr(node.real())


def load_calibration(path: str | os.PathLike[str]) -> StereoCalibration:
    """Read a calibration written by :func:`save_calibration` (or any FileStorage YAML/JSON with
    the same fields), validating every field; errors name the file and the field."""
    p = Path(path)
    text = read_text(p, "calibration file")
    if not text.strip():
        raise InputFileError(f"{p}: calibration file is empty")
    return parse_calibration(text, str(p))


# --- ROS camera_info ----------------------------------------------------------------------------

def ros_camera_info(calib: StereoCalibration, side: str, name: str) -> dict:
    """The ROS ``camera_info`` YAML content of one camera (``side`` is "left" or "right").

    Follows camera_calibration_parsers: plumb_bob distortion, the rectifying rotation, and the
    rectified projection whose P[0, 3] = -fx·B for the right camera (B in metres).
    """
    if side not in ("left", "right"):
        raise ValueError(f"side must be 'left' or 'right', not {side!r}")
    K, D, R, P = ((calib.K1, calib.D1, calib.R1, calib.P1) if side == "left"
                  else (calib.K2, calib.D2, calib.R2, calib.P2))

    def matrix(M: np.ndarray) -> dict:
        M = np.atleast_2d(np.asarray(M, np.float64))
        return {"rows": M.shape[0], "cols": M.shape[1], "data": [float(v) for v in M.ravel()]}

    return {
        "image_width": int(calib.image_size[0]),
        "image_height": int(calib.image_size[1]),
        "camera_name": name,
        "camera_matrix": matrix(K),
        "distortion_model": "plumb_bob",
        "distortion_coefficients": matrix(D.reshape(1, -1)),
        "rectification_matrix": matrix(R),
        "projection_matrix": matrix(P),
    }


def export_ros_camera_info(
    calib: StereoCalibration, out_dir: str | os.PathLike[str],
    names: tuple[str, str] = ("left", "right"),
) -> tuple[Path, Path]:
    """Write ``out_dir/<name>.yaml`` for both cameras (atomically); returns the two paths."""
    import yaml

    out = Path(out_dir)
    texts = [yaml.safe_dump(ros_camera_info(calib, side, name), sort_keys=False,
                            default_flow_style=None)
             for side, name in zip(("left", "right"), names, strict=True)]
    paths = (out / f"{names[0]}.yaml", out / f"{names[1]}.yaml")
    for path, text in zip(paths, texts, strict=True):
        write_text_atomic(path, text)
    return paths


# --- sanity checks ------------------------------------------------------------------------------

#: Plausible ranges: the baseline of a stereo rig (m) and its horizontal field of view (deg).
BASELINE_RANGE_M = (0.005, 5.0)
FOV_RANGE_DEG = (3.0, 160.0)


#: The checks of :func:`calibration_problems` that a left/right swap fails.
SWAP_CHECKS = ("q-sign", "right-on-plus-x")


def calibration_problems(calib: StereoCalibration) -> list[str]:
    """Every failed sanity check as ``"<check>: <what is wrong>"`` (empty when all pass).

    q-sign: a positive test disparity at the rectified principal point reprojects (through Q) in
    front of the camera. right-on-plus-x: the right camera centre lies on the +x side of the left
    one. baseline: within :data:`BASELINE_RANGE_M` (a square size in mm gives 1000x too much).
    focal: fx and fy of both cameras and the rectified focal give a horizontal field of view in
    :data:`FOV_RANGE_DEG`. principal-point: inside the image.
    """
    w, h = calib.image_size
    problems = []
    u, v = -calib.Q[0, 3], -calib.Q[1, 3]
    d = 10.0
    X = calib.Q @ np.array([u, v, d, 1.0])
    z = X[2] / X[3] if X[3] != 0 else float("nan")
    if not z > 0:
        problems.append(f"q-sign: a disparity of {d:g} px reprojects through Q to Z = {z:.4g} m "
                        "(behind the camera): Q's baseline term has the wrong sign, left and "
                        "right are probably swapped")
    c_right = -calib.R.T @ calib.T
    if not c_right[0] > 0:
        problems.append(f"right-on-plus-x: the right camera is at x = {c_right[0]:.4g} m of the "
                        "left one (expected > 0): left and right images are probably swapped")
    lo, hi = BASELINE_RANGE_M
    if not lo <= calib.baseline <= hi:
        problems.append(f"baseline: {calib.baseline:.4g} m is outside the plausible {lo:g}-{hi:g} "
                        "m (is the square size in metres?)")
    f_lo, f_hi = ((w / 2) / math.tan(math.radians(fov / 2)) for fov in FOV_RANGE_DEG[::-1])
    for name, f in (("K1 fx", calib.K1[0, 0]), ("K1 fy", calib.K1[1, 1]),
                    ("K2 fx", calib.K2[0, 0]), ("K2 fy", calib.K2[1, 1]),
                    ("rectified f", calib.focal)):
        if not f_lo <= f <= f_hi:
            problems.append(f"focal: {name} = {f:.5g} px is outside {f_lo:.4g}-{f_hi:.4g} px, "
                            f"the {FOV_RANGE_DEG[0]:g}-{FOV_RANGE_DEG[1]:g} deg field of view "
                            f"range for {w} px wide images")
    for name, K in (("K1", calib.K1), ("K2", calib.K2)):
        if not (0 <= K[0, 2] <= w and 0 <= K[1, 2] <= h):
            problems.append(f"principal-point: {name} (cx, cy) = ({K[0, 2]:.5g}, {K[1, 2]:.5g}) "
                            f"px is outside the {w}x{h} image")
    return problems


def check_calibration(calib: StereoCalibration) -> None:
    """Raise :class:`CalibrationError` naming every failed check of :func:`calibration_problems`."""
    problems = calibration_problems(calib)
    if problems:
        raise CalibrationError("calibration fails sanity checks: " + "; ".join(problems))
