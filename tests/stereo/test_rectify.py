"""Rectification against ground truth: a point seen in both raw (distorted) images lands where
the rectified projections P1, P2 put it, on the same row in both rectified images."""

import cv2
import numpy as np
import pytest

from stereo.errors import ImageSizeError
from stereo.rectify import Rectifier
from stereo.stereo_calibration import StereoCalibration

SIZE = (320, 240)


def _rig() -> StereoCalibration:
    K1 = np.array([[300.0, 0, 162], [0, 301, 118], [0, 0, 1]])
    K2 = np.array([[305.0, 0, 158], [0, 304, 123], [0, 0, 1]])
    D1 = np.array([-0.20, 0.05, 0.001, -0.001, 0.0])
    D2 = np.array([-0.15, 0.03, -0.001, 0.001, 0.0])
    R = cv2.Rodrigues(np.array([0.01, -0.02, 0.005]))[0]
    return StereoCalibration.from_rig(SIZE, K1, D1, K2, D2, R, np.array([-0.1, 0.002, 0.001]))


def _blob_image(uv: np.ndarray, sigma: float = 1.5) -> np.ndarray:
    """Gaussian dots at sub-pixel positions uv (N, 2): (H, W) float32 image."""
    ys, xs = np.mgrid[0 : SIZE[1], 0 : SIZE[0]].astype(np.float32)
    d2 = (xs[None] - uv[:, 0, None, None]) ** 2 + (ys[None] - uv[:, 1, None, None]) ** 2
    return np.exp(-d2 / (2 * sigma**2)).sum(axis=0).astype(np.float32)


def _centroid(img: np.ndarray, near: np.ndarray, r: int = 5) -> np.ndarray:
    x0, y0 = np.round(near).astype(int)
    patch = img[y0 - r : y0 + r + 1, x0 - r : x0 + r + 1].astype(np.float64)
    ys, xs = np.mgrid[y0 - r : y0 + r + 1, x0 - r : x0 + r + 1]
    return np.array([(xs * patch).sum(), (ys * patch).sum()]) / patch.sum()


def test_points_land_on_their_rectified_projections_on_equal_rows():
    calib = _rig()
    X_left = np.array([[0.2, 0.1, 1.5], [-0.3, -0.15, 2.0], [0.0, 0.0, 1.0], [0.35, -0.2, 2.5]])
    X_right = X_left @ calib.R.T + calib.T
    uv_l = cv2.projectPoints(X_left, np.zeros(3), np.zeros(3), calib.K1, calib.D1)[0][:, 0]
    uv_r = cv2.projectPoints(X_right, np.zeros(3), np.zeros(3), calib.K2, calib.D2)[0][:, 0]
    left, right = Rectifier(calib).rectify(_blob_image(uv_l), _blob_image(uv_r))
    h = np.c_[X_left @ calib.R1.T, np.ones(len(X_left))]
    exp_l, exp_r = (h @ P.T for P in (calib.P1, calib.P2))
    exp_l, exp_r = exp_l[:, :2] / exp_l[:, 2:], exp_r[:, :2] / exp_r[:, 2:]
    got_l = np.array([_centroid(left, p) for p in exp_l])
    got_r = np.array([_centroid(right, p) for p in exp_r])
    assert np.abs(got_l - exp_l).max() < 0.1
    assert np.abs(got_r - exp_r).max() < 0.1
    assert np.abs(got_l[:, 1] - got_r[:, 1]).max() < 0.1
    # disparity is positive for points in front of a proper rig
    assert (got_l[:, 0] - got_r[:, 0] > 0).all()


def test_single_sides_match_the_pair_and_keep_shape_and_dtype():
    calib = _rig()
    rng = np.random.default_rng(0)
    img = rng.integers(0, 256, (SIZE[1], SIZE[0], 3), dtype=np.uint8)
    rect = Rectifier(calib)
    left, right = rect.rectify(img, img)
    assert left.shape == img.shape and left.dtype == np.uint8
    np.testing.assert_array_equal(left, rect.rectify_left(img))
    np.testing.assert_array_equal(right, rect.rectify_right(img))


def test_wrong_size_is_an_error_naming_both_sizes():
    rect = Rectifier(_rig())
    good = np.zeros((SIZE[1], SIZE[0]), np.uint8)
    bad = np.zeros((480, 640), np.uint8)
    with pytest.raises(ImageSizeError, match=r"right image is 640x480 px .* 320x240 px"):
        rect.rectify(good, bad)
    with pytest.raises(ImageSizeError, match=r"left image is 640x480"):
        rect.rectify_left(bad)
