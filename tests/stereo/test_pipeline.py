"""The composed stack on raw images of a distorted, misaligned rig with exact rectified truth."""

import numpy as np
import pytest

from stereo.errors import ImageSizeError
from stereo.matcher_config import MatcherConfig
from stereo.metrics import depth_metrics, disparity_metrics
from stereo.pipeline import StereoPipeline
from stereo.testing import example_rig, raw_pair, slanted_plane_pair

SIZE = (320, 240)


@pytest.fixture(scope="module")
def scene():
    calib = example_rig(SIZE)
    truth = slanted_plane_pair(SIZE, d0=14.0, du=0.04, dv=0.015, focal=calib.focal,
                               baseline=calib.rectified_baseline, seed=2)
    left, right = raw_pair(truth, calib)
    return calib, truth, left, right


def test_pipeline_recovers_disparity_depth_and_cloud_from_raw_images(scene):
    calib, truth, left, right = scene
    out = StereoPipeline(calib, MatcherConfig(num_disparities=48)).process(left, right)
    assert out.left_rect.shape == (240, 320, 3) and out.disparity.dtype == np.float32
    u = np.arange(320)[None, :]
    interior = np.zeros((240, 320), bool)
    interior[20:-20, 60:-20] = True
    interior &= u - truth.disparity >= 20
    d = disparity_metrics(out.disparity, truth.disparity, mask=interior)
    assert d.epe < 0.5 and d.density > 95.0
    z = depth_metrics(out.depth, truth.depth, mask=interior)
    assert z.abs_rel < 0.02 and z.delta_1_25 > 95.0
    # the cloud is the depth map within the range, coloured from the rectified left image
    cu, cv = out.cloud.pixels[:, 0], out.cloud.pixels[:, 1]
    np.testing.assert_allclose(out.cloud.points[:, 2], out.depth[cv, cu], rtol=1e-6)
    np.testing.assert_array_equal(out.cloud.colors, out.left_rect[cv, cu])
    inside = (out.depth >= 0.3) & (out.depth <= 4.5)
    assert len(out.cloud) == int(inside.sum())
    assert out.confidence is not None
    assert list(out.timings)[:3] == ["rectify", "match", "reproject"]
    assert {"match.left", "match.right", "match.wls"} <= out.timings.keys()


def test_rectified_input_skips_rectification(scene):
    _, truth, _, _ = scene
    pipe = StereoPipeline(truth.calibration, MatcherConfig(backend="sgbm", num_disparities=48),
                          rectified=True, z_range=(0.5, 2.0))
    out = pipe.process(truth.left, truth.right)
    assert out.left_rect is truth.left
    assert out.confidence is None
    assert ((out.cloud.points[:, 2] >= 0.5) & (out.cloud.points[:, 2] <= 2.0)).all()
    with pytest.raises(ImageSizeError, match=r"left image is 300x240 px but the calibration is "
                                             r"for 320x240 px"):
        pipe.process(truth.left[:, :300], truth.right[:, :300])


def test_raw_size_must_match_the_calibration(scene):
    calib, _, left, right = scene
    with pytest.raises(ImageSizeError, match="320x240"):
        StereoPipeline(calib).process(left[:200], right[:200])
