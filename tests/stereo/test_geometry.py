"""Depth, point clouds through Q, the depth-error model and distances, against closed forms."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from stereo.errors import StereonavError
from stereo.geometry import (
    cloud_from_points,
    depth_error,
    depth_from_disparity,
    depth_from_points,
    disparity_at,
    disparity_from_depth,
    measure_distance,
    point_cloud,
    reproject,
)
from stereo.stereo_calibration import StereoCalibration
from stereo.testing import slanted_plane_pair

F, B = 520.0, 0.12


def _rig(size=(64, 48), cx=30.0, cy=25.0) -> StereoCalibration:
    K = np.array([[F, 0, cx], [0, F, cy], [0, 0, 1.0]])
    return StereoCalibration.from_rig(size, K, np.zeros(5), K, np.zeros(5), np.eye(3),
                                      [-B, 0, 0])


@given(hnp.arrays(np.float32, (5, 7), elements=st.floats(0.0625, 400, width=32)),
       st.floats(50, 3000), st.floats(0.01, 1.0))
def test_depth_and_disparity_round_trip(d, focal, baseline):
    z = depth_from_disparity(d, focal, baseline)
    assert z.dtype == np.float32
    np.testing.assert_allclose(z, focal * baseline / d.astype(np.float64), rtol=1e-6)
    np.testing.assert_allclose(disparity_from_depth(z, focal, baseline), d, rtol=2e-6)


def test_invalid_disparity_gives_nan_depth():
    z = depth_from_disparity(np.array([np.nan, 0.0, -2.0, 4.0], np.float32), 100.0, 0.1)
    assert np.isnan(z[:3]).all() and z[3] == pytest.approx(2.5)


def test_q_reprojection_matches_z_equals_f_b_over_d():
    calib = _rig()
    rng = np.random.default_rng(3)
    d = rng.uniform(5, 60, (48, 64)).astype(np.float32)
    d[::7, ::5] = np.nan
    pts = reproject(d, calib.Q)
    z = F * B / d
    v, u = np.mgrid[0:48, 0:64]
    ok = np.isfinite(d)
    np.testing.assert_allclose(pts[..., 2][ok], z[ok], rtol=1e-5)
    np.testing.assert_allclose(pts[..., 0][ok], ((u - 30.0) * z / F)[ok], rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(pts[..., 1][ok], ((v - 25.0) * z / F)[ok], rtol=1e-4, atol=1e-6)
    assert np.isnan(pts[~ok]).all()
    depth = depth_from_points(pts)
    assert np.isnan(depth[~ok]).all()
    np.testing.assert_allclose(depth[ok], z[ok], rtol=1e-5)


def test_point_cloud_keeps_the_range_with_colours_and_pixels():
    calib = _rig()
    rng = np.random.default_rng(4)
    d = rng.uniform(5, 300, (48, 64)).astype(np.float32)  # Z from 0.21 m to 12.5 m
    d[0, 0] = np.nan
    colors = rng.integers(0, 256, (48, 64, 3), dtype=np.uint8)
    cloud = point_cloud(d, calib.Q, colors)
    z = F * B / d
    expected = (z >= 0.3) & (z <= 4.5)
    assert len(cloud) == expected.sum() > 0
    u, v = cloud.pixels[:, 0], cloud.pixels[:, 1]
    assert expected[v, u].all()
    np.testing.assert_array_equal(cloud.colors, colors[v, u])
    np.testing.assert_allclose(cloud.points[:, 2], z[v, u], rtol=1e-5)
    assert cloud.points.dtype == np.float32 and cloud.colors.dtype == np.uint8
    narrow = point_cloud(d, calib.Q, colors[..., 0], z_range=(1.0, 2.0))
    assert ((narrow.points[:, 2] >= 1.0) & (narrow.points[:, 2] <= 2.0)).all()
    assert (narrow.colors == narrow.colors[:, :1]).all()  # grey replicated
    masked = cloud_from_points(reproject(d, calib.Q), None, mask=np.zeros((48, 64), bool))
    assert len(masked) == 0 and masked.points.shape == (0, 3)


@given(st.floats(0.1, 20), st.floats(0.01, 2))
def test_depth_error_is_the_derivative_of_z(z, dd):
    # ΔZ = Z²·Δd/(f·B) is |dZ/dd|·Δd for Z = f·B/d.
    d = F * B / z
    numeric = (F * B / (d - 1e-4) - F * B / (d + 1e-4)) / 2e-4 * dd
    assert depth_error(z, F, B, dd) == pytest.approx(numeric, rel=1e-4)
    np.testing.assert_allclose(depth_error(np.array([z, 2 * z]), F, B, dd),
                               [depth_error(z, F, B, dd), 4 * depth_error(z, F, B, dd)])


def test_measure_distance_on_a_known_plane():
    pair = slanted_plane_pair((160, 120), d0=20, du=0.05, dv=0.02, focal=F, baseline=B)
    Q = pair.calibration.Q
    a, b = (30, 20), (140, 100)
    m = measure_distance(pair.disparity, Q, a, b, disparity_error=0.25)
    cx, cy = pair.calibration.P1[0, 2], pair.calibration.P1[1, 2]

    def truth(p):
        z = F * B / pair.disparity[p[1], p[0]]
        return np.array([(p[0] - cx) * z / F, (p[1] - cy) * z / F, z])

    assert m.distance == pytest.approx(np.linalg.norm(truth(a) - truth(b)), rel=1e-3)
    np.testing.assert_allclose(m.point_a, truth(a), rtol=1e-3)
    # sigma from the analytic Jacobian equals a finite-difference propagation
    def dist(da, db):
        d = pair.disparity.copy()
        d[a[1] - 2:a[1] + 3, a[0] - 2:a[0] + 3] += da
        d[b[1] - 2:b[1] + 3, b[0] - 2:b[0] + 3] += db
        return measure_distance(d, Q, a, b).distance

    h = 1e-3
    ga = (dist(h, 0) - dist(-h, 0)) / (2 * h)
    gb = (dist(0, h) - dist(0, -h)) / (2 * h)
    assert m.sigma == pytest.approx(0.25 * np.hypot(ga, gb), rel=1e-2)
    assert m.sigma > 0


def test_measuring_where_there_is_no_disparity_names_the_pixel():
    d = np.full((20, 30), np.nan, np.float32)
    d[:, 20:] = 10.0
    assert disparity_at(d, (21, 5)) == 10.0
    with pytest.raises(StereonavError, match=r"pixel \(5, 5\) has no valid disparity"):
        disparity_at(d, (5, 5))
    with pytest.raises(StereonavError, match=r"pixel \(40, 5\) is outside the 30x20 px image"):
        disparity_at(d, (40, 5))
    for bad in ((float("nan"), 5.0), (5.0, float("inf"))):
        with pytest.raises(StereonavError, match=r"is not a finite position"):
            disparity_at(d, bad)
        with pytest.raises(StereonavError, match=r"is not a finite position"):
            measure_distance(d, np.eye(4), bad, (21, 5))
