"""Synthetic rectified stereo pairs with exact disparity, for tests, benchmarks and examples.

:func:`raw_pair` turns a rectified pair into the raw images a real (distorted, misaligned) rig
would capture, so the whole stack, rectification included, can be run against exact truth.

A textured plane seen by an ideal rectified rig has a disparity that is affine in the pixel
coordinates, ``d(u, v) = d0 + du·u + dv·v`` (left view). The left image samples a random texture
at (u, v); the right image samples it at the left-view position that projects to each right pixel,
``u_l = (u_r + d0 + dv·v) / (1 − du)``, so the right view is the left one warped by exactly that
disparity field.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from stereo.stereo_calibration import StereoCalibration


@dataclass(frozen=True)
class SyntheticPair:
    """A rectified pair with its truth.

    left, right: (H, W, 3) uint8 RGB. disparity: (H, W) float32 px, left view (every pixel
    valid; pixels whose match falls left of the right image keep their true value, the matcher
    cannot see them). depth: (H, W) float32 m. calibration: the ideal pinhole rig (no
    distortion, rectified == raw) with the given focal length and baseline.
    """

    left: np.ndarray
    right: np.ndarray
    disparity: np.ndarray
    depth: np.ndarray
    calibration: StereoCalibration


def _texture(rng: np.random.Generator, height: int, width: int) -> np.ndarray:
    """(H, W, 3) float32 multi-scale colour noise in [0, 255], smooth enough to interpolate."""
    tex = np.zeros((height, width, 3), np.float32)
    for sigma, weight in ((1.2, 1.0), (3.0, 0.8), (9.0, 0.6)):
        noise = rng.standard_normal((height, width, 3)).astype(np.float32)
        tex += weight * cv2.GaussianBlur(noise, (0, 0), sigma) * sigma
    tex -= tex.min()
    tex *= 255.0 / tex.max()
    return tex


def slanted_plane_pair(size: tuple[int, int] = (640, 480), *, d0: float = 20.0,
                       du: float = 0.05, dv: float = 0.01, focal: float = 500.0,
                       baseline: float = 0.1, seed: int = 0) -> SyntheticPair:
    """A textured slanted plane with disparity ``d0 + du·u + dv·v`` px.

    size: (width, height) px; focal: px; baseline: m; seed: texture seed. ``du`` must be < 1.
    """
    if not du < 1.0:
        raise ValueError(f"du must be < 1, got {du}")
    w, h = size
    u, v = np.meshgrid(np.arange(w, dtype=np.float32), np.arange(h, dtype=np.float32))
    disparity = (d0 + du * u + dv * v).astype(np.float32)
    u_left_of_right = (u + d0 + dv * v) / (1.0 - du)
    tex_w = int(np.ceil(max(float(u_left_of_right.max()), w))) + 2
    tex = _texture(np.random.default_rng(seed), h, tex_w)
    left = np.rint(tex[:, :w]).astype(np.uint8)
    right = np.rint(cv2.remap(tex, u_left_of_right, v, cv2.INTER_CUBIC)).clip(0, 255)
    right = right.astype(np.uint8)
    K = np.array([[focal, 0.0, (w - 1) / 2], [0.0, focal, (h - 1) / 2], [0.0, 0.0, 1.0]])
    calib = StereoCalibration.from_rig((w, h), K, np.zeros(5), K, np.zeros(5), np.eye(3),
                                       np.array([-baseline, 0.0, 0.0]))
    depth = (focal * baseline / disparity).astype(np.float32)
    return SyntheticPair(left=left, right=right, disparity=disparity, depth=depth,
                         calibration=calib)


def example_rig(size: tuple[int, int] = (640, 480), baseline: float = 0.08) -> StereoCalibration:
    """A plausible imperfect rig: barrel distortion, principal points off centre, focal lengths
    that differ by 1 %, the right camera rotated by about 1.3° and offset 2 mm vertically."""
    w, h = size
    f = 0.94 * w
    K1 = np.array([[f, 0, w / 2 + 2], [0, f * 1.003, h / 2 - 2], [0, 0, 1]])
    K2 = np.array([[f * 1.01, 0, w / 2 - 3], [0, f * 1.007, h / 2 + 3], [0, 0, 1]])
    D1 = np.array([-0.12, 0.03, 0.001, -0.0005, 0.0])
    D2 = np.array([-0.10, 0.02, -0.0008, 0.0004, 0.0])
    R = cv2.Rodrigues(np.array([0.01, -0.02, 0.005]))[0]
    return StereoCalibration.from_rig(size, K1, D1, K2, D2, R, [-baseline, 0.002, 0.001])


def unrectify(rectified: np.ndarray, K: np.ndarray, D: np.ndarray, R: np.ndarray,
              P: np.ndarray) -> np.ndarray:
    """The raw image of one camera whose rectification through (K, D, R, P) is ``rectified``.

    rectified: (H, W[, C]) image; K, D: the camera's intrinsics and distortion; R, P: its
    rectifying rotation and rectified projection (R1, P1 or R2, P2 of a calibration).
    """
    h, w = rectified.shape[:2]
    u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    raw = np.stack([u.ravel(), v.ravel()], axis=1).reshape(-1, 1, 2)
    rect = cv2.undistortPoints(raw, K, D, R=R, P=P).reshape(h, w, 2).astype(np.float32)
    return cv2.remap(rectified, rect[..., 0], rect[..., 1], cv2.INTER_CUBIC)


def raw_pair(pair: SyntheticPair, calib: StereoCalibration) -> tuple[np.ndarray, np.ndarray]:
    """The raw (left, right) images that ``calib``'s rectification maps onto ``pair``.

    ``pair`` must have been made with ``calib.focal`` and ``calib.rectified_baseline`` for its
    truth to hold for ``calib``.
    """
    return (unrectify(pair.left, calib.K1, calib.D1, calib.R1, calib.P1),
            unrectify(pair.right, calib.K2, calib.D2, calib.R2, calib.P2))
