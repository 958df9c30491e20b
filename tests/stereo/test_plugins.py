"""Plug-in matchers (``backend: package.module:ClassName``): built, scored and refused like the
built-ins (tests/plugin_matchers.py holds the small matchers plugged in)."""

import numpy as np
import pytest

from stereo.config import parse_config
from stereo.console import main
from stereo.errors import ConfigError
from stereo.io import read_disparity, write_image
from stereo.matcher_config import MatcherConfig
from stereo.metrics import disparity_metrics
from stereo.pipeline import StereoPipeline
from stereo.plugins import PluginMatcher, create_matcher
from stereo.testing import slanted_plane_pair

SAD = "plugin_matchers:SadMatcher"


@pytest.fixture(scope="module")
def pair():
    return slanted_plane_pair((200, 120), d0=10, du=0.0, dv=0.0, focal=400, baseline=0.1)


def test_plugin_matches_through_the_pipeline_within_its_range(pair):
    cfg = MatcherConfig(backend=SAD, num_disparities=32, min_disparity=0, block_size=7)
    matcher = create_matcher(cfg)
    assert isinstance(matcher, PluginMatcher)
    out = StereoPipeline(pair.calibration, cfg, rectified=True).process(pair.left, pair.right)
    seen = np.zeros(pair.disparity.shape, bool)
    seen[:, 16:] = True  # the plane is at 10 px exactly: the left 10 columns have no match
    m = disparity_metrics(out.disparity, pair.disparity, mask=seen)
    assert m.bad_0_5 < 1 and m.density == 100, m
    assert "match.plugin" in out.timings and out.confidence is not None
    assert out.depth[60, 100] == pytest.approx(400 * 0.1 / 10, rel=1e-3)
    # float64 is taken as float32; the range is the configuration's, as for the built-ins
    ten = cfg.model_copy(update={"backend": "plugin_matchers:TenPixels"})
    d = create_matcher(ten).compute(pair.left, pair.right).disparity
    assert d.dtype == np.float32 and np.all(d == 10)
    d = create_matcher(ten.model_copy(update={"min_disparity": 11})).compute(pair.left,
                                                                              pair.right)
    assert np.isnan(d.disparity).all() and d.confidence is None


def test_disparity_cli_with_a_plugin_backend(pair, tmp_path, capsys):
    write_image(tmp_path / "l.png", pair.left)
    write_image(tmp_path / "r.png", pair.right)
    code = main(["disparity", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "--rectified",
                 "--backend", SAD, "--num-disparities", "32", "--block-size", "7", "--out",
                 str(tmp_path / "d.pfm")])
    out = capsys.readouterr().out
    assert code == 0 and f"{SAD}: " in out and "match.plugin" in out
    d = read_disparity(tmp_path / "d.pfm")
    assert np.nanmedian(d) == 10


@pytest.mark.parametrize(("backend", "message"), [
    ("no_such_package.matchers:M", "backend no_such_package.matchers:M: cannot import "
                                   "no_such_package.matchers (ModuleNotFoundError"),
    ("plugin_matchers:Missing", "backend plugin_matchers:Missing: plugin_matchers has no class "
                                "Missing"),
    ("plugin_matchers:NoCompute", "NoCompute has no compute(left, right) method"),
    ("plugin_matchers:FailsToBuild", "building the matcher failed (FileNotFoundError: "
                                     "weights.pt)"),
    ("plugin_matchers:WrongShape", "compute returned float32 array of shape (3, 3) as "
                                   "disparity, expected a float array of shape (120, 200)"),
])
def test_bad_plugins_are_config_errors_naming_them(pair, backend, message):
    with pytest.raises(ConfigError) as exc:
        create_matcher(MatcherConfig(backend=backend)).compute(pair.left, pair.right)
    assert message in str(exc.value)


def test_backend_that_is_neither_a_name_nor_a_path():
    with pytest.raises(ConfigError, match=r"x.yaml: backend: .*expected one of sgbm, sgbm\+wls, "
                                          r"bm or a plug-in matcher package.module:ClassName, "
                                          r"got 'sgbm2'"):
        parse_config(MatcherConfig, {"backend": "sgbm2"}, "x.yaml")
