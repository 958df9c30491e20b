"""sim.world.lens: geometry against OpenCV's camera model, truth consistency, photometry and
determinism."""

import cv2
import numpy as np
import pytest

from sim.scenario.schema import LensConfig
from sim.world.lens import LensModel, misalignment_matrix
from stereo.config import parse_config
from stereo.errors import ConfigError, ImageSizeError
from stereo.rectify import Rectifier

SIZE = (320, 240)
K = np.array([[260.0, 0.0, 159.5], [0.0, 260.0, 119.5], [0.0, 0.0, 1.0]])
B = 0.06
DISTORTED = {
    "left": {"k1": -0.15, "k2": 0.04, "p1": 6e-4, "p2": -4e-4, "k3": -0.003,
             "principal_offset_px": [2.5, -1.5]},
    "right": {"k1": -0.12, "k2": 0.03, "p1": -3e-4, "p2": 5e-4,
              "principal_offset_px": [-1.0, 2.0]},
    "misalignment_rad": [0.006, -0.004, 0.003],
}


def lens(**axes) -> LensConfig:
    return parse_config(LensConfig, axes, "test")


@pytest.fixture(scope="module")
def distorted() -> LensModel:
    return LensModel.build(lens(**DISTORTED), K, B, SIZE)


def points_cam(n: np.ndarray | None = None, d: float | None = None) -> np.ndarray:
    """(N, 3) left-camera points spread over the whole field of view, 1.5–3 m away, or on the
    plane n·X = d when d is given."""
    u, v = np.meshgrid(np.linspace(8, SIZE[0] - 9, 6), np.linspace(8, SIZE[1] - 9, 5))
    rays = np.column_stack([(np.stack([u.ravel(), v.ravel()], -1) - K[:2, 2]) / K[0, 0],
                            np.ones(u.size)])
    z = np.linspace(1.5, 3.0, u.size) if d is None else d / (rays @ n)
    return rays * z[:, None]


def blobs(model: LensModel, pts_render: np.ndarray, sigma: float = 1.2) -> np.ndarray:
    """Ideal (h, w, 3) uint8 render: Gaussian blobs at the given render pixel positions."""
    w, h = model.render_size
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    img = np.zeros((h, w))
    for pu, pv in pts_render:
        img += np.exp(-((u - pu) ** 2 + (v - pv) ** 2) / (2 * sigma**2))
    return np.repeat(np.clip(20 + 220 * img, 0, 255).astype(np.uint8)[..., None], 3, axis=2)


def centroids(img: np.ndarray, guesses: np.ndarray, r: int = 4) -> np.ndarray:
    """Intensity-weighted centroids of blobs near each guess (u, v)."""
    g = img[..., 0].astype(float) - 20
    out = []
    for gu, gv in np.rint(guesses).astype(int):
        win = np.clip(g[gv - r:gv + r + 1, gu - r:gu + r + 1], 0, None)
        vv, uu = np.mgrid[gv - r:gv + r + 1, gu - r:gu + r + 1]
        out.append([(win * uu).sum() / win.sum(), (win * vv).sum() / win.sum()])
    return np.array(out)


def render_px(model: LensModel, pts: np.ndarray) -> np.ndarray:
    p = pts @ model.render_K.T
    return p[:, :2] / p[:, 2:]


def test_all_axes_off_is_bit_exact_identity():
    model = LensModel.build(LensConfig(), K, B, SIZE)
    assert model.render_size == SIZE and np.array_equal(model.render_K, K)
    rng = np.random.default_rng(0)
    left = rng.integers(0, 256, (SIZE[1], SIZE[0], 3), dtype=np.uint8)
    right = rng.integers(0, 256, (SIZE[1], SIZE[0], 3), dtype=np.uint8)
    out_l, out_r = model.apply(left, right, np.random.default_rng(1))
    assert np.array_equal(out_l, left) and np.array_equal(out_r, right)
    depth = rng.uniform(0.5, 5.0, (SIZE[1], SIZE[0])).astype(np.float32)
    depth[0, 0] = np.inf
    d, disp = model.truth(depth)
    assert np.array_equal(d[1:], depth[1:]) and np.isnan(d[0, 0]) and np.isnan(disp[0, 0])
    # the disparity of each pixel's 3-D point, projected into a right camera B to the right
    u, v = np.meshgrid(np.arange(SIZE[0], dtype=float), np.arange(1, SIZE[1], dtype=float))
    points = np.stack([u, v, np.ones_like(u)], -1) @ np.linalg.inv(K).T * depth[1:, :, None]
    right = (points - [B, 0.0, 0.0]) @ K.T
    np.testing.assert_allclose(disp[1:], u - right[..., 0] / right[..., 2], rtol=1e-6)
    c = model.calibration
    assert np.array_equal(c.R1, np.eye(3)) and np.array_equal(c.P1[:, :3], K)
    assert c.T[0] == pytest.approx(-B)


def test_true_rig_matches_configured_axes(distorted):
    c = distorted.calibration
    A = misalignment_matrix(*DISTORTED["misalignment_rad"])
    np.testing.assert_allclose(c.R, A.T)
    np.testing.assert_allclose(A.T @ A, np.eye(3), atol=1e-15)
    assert c.baseline == pytest.approx(B)
    assert c.K1[0, 2] == pytest.approx(K[0, 2] + 2.5) and c.K2[1, 2] == pytest.approx(K[1, 2] + 2)
    np.testing.assert_allclose(c.D1, [-0.15, 0.04, 6e-4, -4e-4, -0.003])
    assert not np.allclose(c.R1, np.eye(3))


def test_projected_points_land_where_opencv_projects_them(distorted):
    pts = points_cam()
    c = distorted.calibration
    ideal_l = blobs(distorted, render_px(distorted, pts))
    ideal_r = blobs(distorted, render_px(distorted, pts - [B, 0, 0]))
    left, right = distorted.apply(ideal_l, ideal_r, np.random.default_rng(0))
    assert left.shape == right.shape == (SIZE[1], SIZE[0], 3)
    exp_l = cv2.projectPoints(pts, np.zeros(3), np.zeros(3), c.K1, c.D1)[0].reshape(-1, 2)
    exp_r = cv2.projectPoints(pts, cv2.Rodrigues(c.R)[0], c.T, c.K2, c.D2)[0].reshape(-1, 2)
    assert np.abs(centroids(left, exp_l) - exp_l).max() < 0.08
    assert np.abs(centroids(right, exp_r) - exp_r).max() < 0.08


def test_undistorting_with_opencv_restores_the_ideal_image(distorted):
    w, h = distorted.render_size
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    smooth = (128 + 90 * np.sin(u / 9.0) * np.cos(v / 11.0)).astype(np.uint8)
    ideal = np.repeat(smooth[..., None], 3, axis=2)
    left, _ = distorted.apply(ideal, ideal, np.random.default_rng(0))
    c = distorted.calibration
    maps = cv2.initUndistortRectifyMap(c.K1, c.D1, None, distorted.render_K, (w, h), cv2.CV_32FC1)
    back = cv2.remap(left.astype(np.float32), *maps, cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_CONSTANT, borderValue=(-1, -1, -1))
    seen = (back[..., 0] >= 0) & (cv2.erode(np.uint8(back[..., 0] >= 0), np.ones((5, 5))) > 0)
    assert seen.mean() > 0.7  # most of the render is seen by the real camera
    err = np.abs(back[..., 0] - smooth)[seen]
    assert err.mean() < 0.6 and err.max() < 3.0  # two bilinear resamplings + 8-bit rounding
    # ...and at known points (blob centres) the undistorted position is the ideal one
    pts = points_cam()
    ideal_pts = render_px(distorted, pts)
    left, _ = distorted.apply(blobs(distorted, ideal_pts), ideal, np.random.default_rng(0))
    back = cv2.remap(left, *maps, cv2.INTER_LINEAR)
    assert np.abs(centroids(back, ideal_pts) - ideal_pts).max() < 0.1


def test_render_margin_keeps_every_sample_inside_the_render(distorted):
    w, h = distorted.render_size
    assert w > SIZE[0] and h > SIZE[1]
    assert distorted.render_K[0, 2] - K[0, 2] == (w - SIZE[0]) / 2
    ideal = np.full((h, w, 3), 100, np.uint8)
    ideal[0, :] = ideal[-1, :] = ideal[:, 0] = ideal[:, -1] = 255
    left, right = distorted.apply(ideal, ideal, np.random.default_rng(0))
    assert left.max() == 100 and right.max() == 100


def test_apply_rejects_renders_of_the_wrong_size(distorted):
    img = np.zeros((SIZE[1], SIZE[0], 3), np.uint8)
    with pytest.raises(ImageSizeError, match="render_size"):
        distorted.apply(img, img, np.random.default_rng(0))


def plane_depth(model: LensModel, n: np.ndarray, d: float) -> np.ndarray:
    """z-depth in the ideal left render of the plane n·X = d (left camera frame)."""
    w, h = model.render_size
    u, v = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    rays = np.stack([(u - model.render_K[0, 2]) / model.render_K[0, 0],
                     (v - model.render_K[1, 2]) / model.render_K[1, 1], np.ones_like(u)], -1)
    return (d / (rays @ n)).astype(np.float32)


def test_truth_depth_on_a_tilted_plane_is_exact_in_the_rectified_frame(distorted):
    n = np.array([0.3, -0.2, 1.0])
    n /= np.linalg.norm(n)
    depth, disparity = distorted.truth(plane_depth(distorted, n, 2.0))
    c = distorted.calibration
    u, v = np.meshgrid(np.arange(SIZE[0], dtype=float), np.arange(SIZE[1], dtype=float))
    rays_rect = np.stack([(u - c.P1[0, 2]) / c.P1[0, 0], (v - c.P1[1, 2]) / c.P1[1, 1],
                          np.ones_like(u)], -1)
    n_rect = c.R1 @ n  # the plane in the rectified frame: n_rect·X_rect = d
    z_rect = 2.0 / (rays_rect @ n_rect)
    assert np.isfinite(depth).all()
    np.testing.assert_allclose(depth, z_rect, rtol=2e-6)
    # the rectified right camera sits the rig's configured baseline B to the right (not the
    # calibration's own T): each point's disparity is f·B/z there
    np.testing.assert_allclose(disparity, c.P1[0, 0] * B / z_rect, rtol=2e-6)
    # the 3-D point's z in the (unrotated) left camera differs: the truth must not ignore R1
    z_left = ((rays_rect * z_rect[..., None]) @ c.R1)[..., 2]
    assert np.abs(z_left - z_rect).max() > 5e-4


def test_truth_is_pixel_aligned_with_the_rectified_left_image(distorted):
    """Blobs on a tilted plane, through the lens and stereo.rectify: each left blob sits where
    the rectifying projection puts its 3-D point, its right twin on the same row, and their
    measured disparity is the truth disparity at that pixel."""
    n = np.array([-0.2, 0.1, 1.0])
    n /= np.linalg.norm(n)
    pts = points_cam(n, 2.0)
    c = distorted.calibration
    ideal_l = blobs(distorted, render_px(distorted, pts))
    ideal_r = blobs(distorted, render_px(distorted, pts - [B, 0, 0]))
    left, right = distorted.apply(ideal_l, ideal_r, np.random.default_rng(0))
    rect_l, rect_r = Rectifier(c).rectify(left, right)
    _, disparity = distorted.truth(plane_depth(distorted, n, 2.0))
    exp_l = (pts @ c.R1.T) @ c.P1[:, :3].T
    exp_l = exp_l[:, :2] / exp_l[:, 2:]
    exp_r = ((pts @ c.R.T + c.T) @ c.R2.T) @ c.P2[:, :3].T
    exp_r = exp_r[:, :2] / exp_r[:, 2:]
    inside = lambda p: ((p > 6) & (p < np.array(SIZE) - 7)).all(axis=1)  # noqa: E731
    exp_l = exp_l[inside(exp_l) & inside(exp_r)]
    assert len(exp_l) >= 15
    found_l = centroids(rect_l, exp_l)
    assert np.abs(found_l - exp_l).max() < 0.15
    truth_d = cv2.remap(disparity, *exp_l.astype(np.float32).T[:, None], cv2.INTER_LINEAR)[0]
    found_r = centroids(rect_r, exp_l - np.column_stack([truth_d, np.zeros_like(truth_d)]))
    np.testing.assert_allclose(found_r[:, 1], found_l[:, 1], atol=0.15)  # same row
    np.testing.assert_allclose(found_l[:, 0] - found_r[:, 0], truth_d, atol=0.15)


def test_truth_handles_holes_and_depth_edges():
    model = LensModel.build(lens(misalignment_rad=[0.0, 0.0, 0.01]), K, B, SIZE)
    w, h = model.render_size
    z = np.full((h, w), 4.0, np.float32)
    z[:, : w // 2] = 1.0  # a depth edge
    z[:10] = np.nan  # sky
    depth, disparity = model.truth(z)
    finite = depth[np.isfinite(depth)]
    # no interpolated depths floating between the two surfaces
    assert np.all(np.isclose(finite, 1.0, rtol=1e-3) | np.isclose(finite, 4.0, rtol=1e-3))
    assert np.isnan(depth[0]).all() and np.isnan(disparity[0]).all()
    assert np.isfinite(depth[SIZE[1] // 2]).all()


def gray(value: int, size=SIZE) -> np.ndarray:
    return np.full((size[1], size[0], 3), value, np.uint8)


def test_noise_statistics_follow_shot_and_read_noise():
    cfg = lens(left={"exposure": 0.8, "gain": 1.5}, right={"gain": 1.0},
               noise={"read_sigma_dn": 2.0, "electrons_at_white": 1000.0})
    model = LensModel.build(cfg, K, B, SIZE)
    left, right = model.apply(gray(100), gray(100), np.random.default_rng(3))
    for img, exposure, gain in ((left, 0.8, 1.5), (right, 1.0, 1.0)):
        x = img.astype(float)
        s = 100 * exposure
        assert x.mean() == pytest.approx(s * gain, abs=0.1)
        var = gain**2 * s * 255 / 1000 + 2.0**2 + 1 / 12  # shot + read + quantisation
        assert x.var() == pytest.approx(var, rel=0.03)
    # shot noise grows with the signal; noise is independent between cameras
    dark, _ = model.apply(gray(20), gray(20), np.random.default_rng(3))
    assert dark.astype(float).var() < left.astype(float).var() / 3
    corr = np.corrcoef(left.astype(float).ravel(), right.astype(float).ravel())[0, 1]
    assert abs(corr) < 0.01


def test_exposure_and_gain_differences_without_noise_are_exact_scalings():
    model = LensModel.build(lens(right={"exposure": 1.25, "gain": 0.8}, left={"gain": 2.0}),
                            K, B, SIZE)
    left, right = model.apply(gray(60), gray(60), np.random.default_rng(0))
    assert (left == 120).all() and (right == 60).all()
    saturated, _ = model.apply(gray(200), gray(200), np.random.default_rng(0))
    assert (saturated == 255).all()


def textured(seed=0, size=SIZE) -> np.ndarray:
    """Grey random texture with 4-px blobs, (h, w, 3) uint8."""
    rng = np.random.default_rng(seed)
    small = rng.integers(0, 256, (size[1] // 4, size[0] // 4), dtype=np.uint8)
    grey = cv2.resize(small, size, interpolation=cv2.INTER_CUBIC)
    return np.repeat(grey[..., None], 3, axis=2)


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    return float(10 * np.log10(255**2 / np.mean((a.astype(float) - b.astype(float)) ** 2)))


def test_jpeg_quality_reduces_psnr():
    img = textured()
    values = []
    for q in (95, 70, 30, 10):
        out, _ = LensModel.build(lens(jpeg_quality=q), K, B, SIZE).apply(
            img, img, np.random.default_rng(0))
        values.append(psnr(out, img))
    assert values == sorted(values, reverse=True)
    assert values[0] > 42 and values[-1] < values[0] - 12


def test_blur_lowers_detail_but_moves_nothing():
    model = LensModel.build(lens(left={"blur_sigma_px": 1.5}), K, B, SIZE)
    img = textured()
    left, right = model.apply(img, img, np.random.default_rng(0))
    assert np.array_equal(right, img)
    lap = lambda a: cv2.Laplacian(a[..., 0].astype(float), cv2.CV_64F).var()  # noqa: E731
    assert lap(left) < lap(img) / 2
    pts = np.array([[80.0, 60.0], [200.5, 150.25]])
    out, _ = model.apply(blobs(model, pts), img, np.random.default_rng(0))
    assert np.abs(centroids(out, pts, r=6) - pts).max() < 0.05


def test_same_seed_bit_identical_different_seed_differs():
    cfg = lens(**DISTORTED, noise={"read_sigma_dn": 1.5, "electrons_at_white": 3000.0},
               jpeg_quality=80)
    a = LensModel.build(cfg, K, B, SIZE)
    b = LensModel.build(cfg, K, B, SIZE)
    w, h = a.render_size
    img = textured(1, (w, h))
    out1 = a.apply(img, img, np.random.default_rng(7))
    out2 = b.apply(img, img, np.random.default_rng(7))
    out3 = a.apply(img, img, np.random.default_rng(8))
    assert all(np.array_equal(x, y) for x, y in zip(out1, out2, strict=True))
    assert not np.array_equal(out1[0], out3[0])
    assert not np.array_equal(out1[0], out1[1])  # left and right draw different noise


def test_config_rejects_typos_and_out_of_range_values():
    with pytest.raises(ConfigError, match=r"left\.k4: unknown field"):
        lens(left={"k4": 0.1})
    with pytest.raises(ConfigError, match="jpeg_quality"):
        lens(jpeg_quality=0)
    with pytest.raises(ConfigError, match=r"noise\.electrons_at_white"):
        lens(noise={"electrons_at_white": -5})
    assert not LensConfig().geometric and lens(right={"k2": 0.01}).geometric
    assert lens(capture_skew_s=0.02).capture_skew_s == 0.02
