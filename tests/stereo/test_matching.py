"""Stereo matching against exact ground truth (synthetic slanted planes) and its configuration."""

import numpy as np
import pydantic
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stereo.config import load_config
from stereo.errors import ConfigError, ImageSizeError
from stereo.matcher_config import MatcherConfig
from stereo.matching import Matcher, noise_sigma, texture_threshold
from stereo.metrics import disparity_metrics
from stereo.testing import slanted_plane_pair

SIZE = (320, 240)


@pytest.fixture(scope="module")
def plane():
    return slanted_plane_pair(SIZE, d0=12.0, du=0.06, dv=0.02, seed=1)


def _visible(pair, num_disparities: int) -> np.ndarray:
    """Pixels a matcher can see: their match lies inside the right image (the left band of
    ``num_disparities`` columns included: the matcher pads it)."""
    u = np.arange(pair.disparity.shape[1])[None, :]
    return (u >= 4) & (u - pair.disparity >= 4)


def _unmatchable(pair) -> np.ndarray:
    """Pixels whose match would lie left of the right image: no correspondence exists."""
    return np.arange(pair.disparity.shape[1])[None, :] - pair.disparity < -1


@pytest.mark.parametrize("backend", ["sgbm", "sgbm+wls"])
def test_sgbm_backends_recover_the_plane(plane, backend):
    cfg = MatcherConfig(backend=backend, num_disparities=48)
    result = Matcher(cfg).compute(plane.left, plane.right)
    assert result.disparity.dtype == np.float32 and result.disparity.shape == (240, 320)
    m = disparity_metrics(result.disparity, plane.disparity, mask=_visible(plane, 48))
    assert m.epe < 0.5
    assert m.density > 95.0 and m.bad_2 < 2.0
    assert {"prepare", "left", "convert"} <= result.timings.keys()
    assert all(t >= 0 for t in result.timings.values())


def test_wls_with_right_matcher_returns_confidence(plane):
    result = Matcher(MatcherConfig(num_disparities=48)).compute(plane.left, plane.right)
    conf = result.confidence
    assert conf is not None and conf.dtype == np.float32 and conf.shape == (240, 320)
    assert conf.min() >= 0.0 and conf.max() <= 1.0
    visible = _visible(plane, 48)
    assert conf[visible].mean() > 0.8  # a textured plane is left-right consistent
    band = visible & (np.arange(320)[None, :] < 48)
    assert conf[band].mean() > 0.8  # the band is matched too, where its match is in view
    assert np.isnan(result.disparity[_unmatchable(plane)]).mean() > 0.9
    assert {"right", "wls"} <= result.timings.keys()


def test_half_resolution_right_matcher_keeps_accuracy(plane):
    full = Matcher(MatcherConfig(num_disparities=48)).compute(plane.left, plane.right)
    half = Matcher(MatcherConfig(num_disparities=48, right_downscale=2)).compute(plane.left,
                                                                                plane.right)
    visible = _visible(plane, 48)
    m = disparity_metrics(half.disparity, plane.disparity, mask=visible)
    assert m.epe < 0.5 and m.density > 95.0
    assert half.confidence[visible].mean() > 0.85  # full resolution: about 0.99
    assert full.confidence[visible].mean() > 0.95


def test_wls_without_right_matcher_fills_from_valid_pixels(plane):
    cfg = MatcherConfig(num_disparities=48, use_right_matcher=False, confidence=False)
    result = Matcher(cfg).compute(plane.left, plane.right)
    assert result.confidence is None
    m = disparity_metrics(result.disparity, plane.disparity, mask=_visible(plane, 48))
    assert m.epe < 0.5 and m.density > 99.0
    # it fills holes from valid neighbours, a few pixels whose match is out of view included
    assert np.isnan(result.disparity[_unmatchable(plane)]).mean() > 0.8


@pytest.mark.parametrize("backend", ["sgbm", "sgbm+wls", "bm"])
def test_the_left_band_is_matched_where_a_correspondence_exists(plane, backend):
    cfg = MatcherConfig(backend=backend, num_disparities=48, block_size=7)
    band = np.zeros(plane.disparity.shape, bool)
    band[:, :48] = True
    filled = Matcher(cfg).compute(plane.left, plane.right).disparity
    m = disparity_metrics(filled, plane.disparity, mask=band & _visible(plane, 48))
    assert m.density > 80.0 and m.epe < 0.5
    assert np.isnan(filled[_unmatchable(plane)]).mean() > 0.9
    opencv = Matcher(cfg.model_copy(update={"fill_left_band": False})).compute(
        plane.left, plane.right).disparity
    assert np.isnan(opencv[:, :40]).all()  # OpenCV alone has no candidates there


def test_bm_is_the_sad_matcher_of_the_report(plane):
    cfg = MatcherConfig(backend="bm", num_disparities=48, block_size=11)
    result = Matcher(cfg).compute(plane.left, plane.right)
    m = disparity_metrics(result.disparity, plane.disparity, mask=_visible(plane, 48))
    assert m.epe < 0.5 and m.density > 80.0
    assert result.confidence is None


def test_grey_and_colour_inputs_and_colour_matching(plane):
    grey = Matcher(MatcherConfig(backend="sgbm", num_disparities=48))
    a = grey.compute(plane.left, plane.right).disparity
    b = grey.compute(plane.left[..., 1], plane.right[..., 1]).disparity
    assert np.isfinite(b).mean() > 0.5 and np.isfinite(a).mean() > 0.5
    colour = MatcherConfig(backend="sgbm", num_disparities=48, match_color=True)
    assert (colour.resolved_p1, colour.resolved_p2) == (8 * 3 * 25, 32 * 3 * 25)
    c = Matcher(colour).compute(plane.left, plane.right).disparity
    m = disparity_metrics(c, plane.disparity, mask=_visible(plane, 48))
    assert m.epe < 0.5


@settings(max_examples=8)
@given(min_disparity=st.integers(-8, 24), blocks=st.integers(1, 2),
       backend=st.sampled_from(["sgbm", "sgbm+wls", "bm"]), seed=st.integers(0, 3))
def test_disparity_outside_the_searched_range_is_nan(min_disparity, blocks, backend, seed):
    # The plane spans 2..34 px, wider than every searched range, and each range meets it right of
    # the band without candidates: whatever the backend (WLS extrapolates at borders), every
    # finite value must lie in the searched range.
    pair = slanted_plane_pair((256, 96), d0=2.0, du=0.12, dv=0.02, seed=seed)
    cfg = MatcherConfig(backend=backend, min_disparity=min_disparity,
                        num_disparities=16 * blocks, block_size=7)
    d = Matcher(cfg).compute(pair.left, pair.right).disparity
    finite = d[np.isfinite(d)]
    assert finite.size > 0
    assert finite.min() >= cfg.min_disparity and finite.max() <= cfg.max_disparity


def test_size_mismatch_is_an_error(plane):
    with pytest.raises(ImageSizeError, match=r"320x240 px but right image is 300x240"):
        Matcher(MatcherConfig(backend="sgbm")).compute(plane.left, plane.right[:, :300])


@pytest.mark.parametrize(("fields", "message"), [
    ({"num_disparities": 100}, "num_disparities: Value error, must be a positive multiple of 16"),
    ({"num_disparities": 0}, "num_disparities: Value error, must be a positive multiple of 16"),
    ({"block_size": 4}, "block_size: Value error, must be an odd number"),
    ({"backend": "bm", "block_size": 3}, "block_size: Value error, must be between 5 and 255"),
    ({"p1": 100, "p2": 50}, "p2: Value error, must be greater than p1"),
    ({"mode": "fast"}, "mode: Input should be 'sgbm', 'hh', 'hh4' or '3way'"),
    ({"backend": "sad"}, "backend: Value error, expected one of sgbm, sgbm+wls, bm or a plug-in"),
    ({"uniqueness_ratio": 101}, "uniqueness_ratio: Input should be less than or equal to 100"),
    ({"use_right_matcher": False}, "confidence: Value error, the confidence map needs"),
    ({"backend": "bm", "match_color": True}, "match_color: Value error, the bm backend"),
    ({"blocksize": 5}, "blocksize: unknown field"),
])
def test_config_errors_name_file_and_field(tmp_path, fields, message):
    import yaml

    path = tmp_path / "stereo.yaml"
    path.write_text(yaml.safe_dump(fields))
    with pytest.raises(ConfigError) as err:
        load_config(MatcherConfig, path)
    assert str(err.value).startswith(f"{path}: ")
    assert message in str(err.value)


def test_config_loads_from_yaml_with_derived_penalties(tmp_path):
    path = tmp_path / "stereo.yaml"
    path.write_text("backend: sgbm\nnum_disparities: 64\nblock_size: 7\nmode: hh4\n")
    cfg = load_config(MatcherConfig, path)
    assert (cfg.backend, cfg.num_disparities, cfg.mode, cfg.max_disparity) == ("sgbm", 64, "hh4",
                                                                              63)
    assert (cfg.resolved_p1, cfg.resolved_p2) == (8 * 49, 32 * 49)
    assert MatcherConfig(p1=10, p2=20).resolved_p2 == 20


def test_min_texture_invalidates_blocks_with_nothing_to_match(plane):
    left, right = plane.left.copy(), plane.right.copy()
    flat = (slice(80, 160), slice(150, 250))  # the same flat patch in both views
    left[flat] = right[flat] = 128
    inside = np.zeros(plane.disparity.shape, bool)
    inside[90:150, 160:240] = True  # a block away from the patch's textured border
    base = MatcherConfig(backend="sgbm", num_disparities=48)
    # SGBM itself fills it from its surroundings (near 0 px here, which the sub-pixel step
    # pushes below the range for some pixels: OpenCV's own output is the claim)
    filled = Matcher(base.model_copy(update={"refine_subpixel": False})).compute(left, right)
    assert np.isfinite(filled.disparity[inside]).mean() > 0.5
    kept = Matcher(base.model_copy(update={"min_texture": 0.1})).compute(left, right)
    assert np.isnan(kept.disparity[inside]).all()
    textured = _visible(plane, 48) & ~np.pad(np.ones((80, 100), bool), ((80, 80), (150, 70)))
    m = disparity_metrics(kept.disparity, plane.disparity, mask=textured)
    assert m.density > 95.0 and m.epe < 0.5  # textured blocks are all kept
    assert "texture" in kept.timings


# -- the range must fit the image (checked before OpenCV: it would allocate 2^64 bytes) --------
@pytest.mark.parametrize(("fields", "size", "message"), [
    ({}, (1, 1), r"num_disparities 128 \+ min_disparity 0 with block_size 5 leaves no column "
                 r"to match in a 1x1 px image \(needs a width of at least 132 px\)"),
    ({}, (96, 72), r"in a 96x72 px image \(needs a width of at least 132 px\)"),
    ({"num_disparities": 1024}, (640, 480), r"num_disparities 1024 .* at least 1028 px"),
    ({"backend": "bm"}, (96, 72), r"num_disparities 128 .* 96x72 px"),
    ({"backend": "sgbm", "min_disparity": 40, "num_disparities": 16, "block_size": 7},
     (60, 40), r"min_disparity 40 .* at least 62 px"),
    ({"backend": "sgbm", "min_disparity": -30, "num_disparities": 16}, (30, 40),
     r"at least 35 px"),
    ({"num_disparities": 32, "right_downscale": 2}, (38, 40),
     r"at least 39 px; with right_downscale: 2 the right-view matcher searches 16 "),
    ({"num_disparities": 16, "block_size": 9}, (64, 9), r"block_size 9 does not fit in a 64x9 "
                                                        r"px image \(needs a height of at least "
                                                        r"10 px\)"),
])
def test_a_range_wider_than_the_image_is_an_image_size_error(fields, size, message):
    cfg = MatcherConfig(**fields)
    w, h = size
    img = np.zeros((h, w, 3), np.uint8)
    with pytest.raises(ImageSizeError, match=message):
        Matcher(cfg).compute(img, img)
    with pytest.raises(ImageSizeError, match=message):
        cfg.check_image_size(w, h)


@pytest.mark.parametrize("fields", [
    {"backend": "sgbm", "mode": "3way"}, {"backend": "sgbm", "mode": "sgbm"},
    {"backend": "sgbm", "mode": "hh", "min_disparity": -8}, {"backend": "sgbm+wls"},
    {"backend": "sgbm+wls", "right_downscale": 2, "min_disparity": 5},
    {"backend": "sgbm+wls", "use_right_matcher": False, "confidence": False},
    {"backend": "bm", "block_size": 11, "min_disparity": -21},
])
def test_the_smallest_accepted_size_matches(fields):
    # The rule is exact where it matters: one pixel narrower is refused, the narrowest and
    # shortest accepted pair runs through OpenCV (which fails, or aborts, below it).
    cfg = MatcherConfig(num_disparities=16, **fields)
    need_w, need_h = cfg.min_image_size()
    rng = np.random.default_rng(0)
    left = rng.integers(0, 256, (need_h, need_w, 3), dtype=np.uint8)
    result = Matcher(cfg).compute(left, np.roll(left, -3, axis=1))
    assert result.disparity.shape == (need_h, need_w)
    for w, h in ((need_w - 1, need_h), (need_w, need_h - 1)):
        with pytest.raises(ImageSizeError):
            cfg.check_image_size(w, h)
    if cfg.right_downscale == 1:
        assert cfg.matchable_columns(need_w) == 1


def test_the_pipeline_checks_the_range_against_the_calibration():
    from stereo.pipeline import StereoPipeline
    from stereo.testing import example_rig

    with pytest.raises(ImageSizeError, match=r"leaves no column to match in a 96x72 px image"):
        StereoPipeline(example_rig((96, 72)), MatcherConfig(backend="sgbm"))


def test_an_almost_empty_result_logs_one_warning(plane, caplog):
    # bm runs on a pair the range fits but finds nothing: the result is returned, with a warning
    cfg = MatcherConfig(backend="bm", num_disparities=16, fill_left_band=False)
    rng = np.random.default_rng(0)
    left = rng.integers(0, 256, (24, 24, 3), dtype=np.uint8)
    matcher = Matcher(cfg)
    with caplog.at_level("WARNING", logger="stereo.matching"):
        for _ in range(2):
            d = matcher.compute(left, np.roll(left, -3, axis=1)).disparity
    assert np.isnan(d).all()
    warnings = [r for r in caplog.records if r.name == "stereo.matching"]
    assert len(warnings) == 1
    assert "bm matched only 0.00 % of the pixels of a 24x24 px pair" in warnings[0].getMessage()
    caplog.clear()
    with caplog.at_level("WARNING", logger="stereo.matching"):
        Matcher(MatcherConfig(num_disparities=48)).compute(plane.left, plane.right)
    assert not caplog.records


# -- the texture threshold follows the image's noise (a dim frame, amplified) --------------------
@pytest.mark.parametrize("sigma", [2.0, 4.0, 8.0])
def test_noise_sigma_recovers_the_noise_of_a_smooth_image(sigma):
    v, u = np.mgrid[0:240, 0:320].astype(np.float32)
    smooth = 60.0 + 0.3 * u + 0.2 * v + 20.0 * np.sin(u / 40.0) * np.cos(v / 30.0)
    assert noise_sigma(np.rint(smooth).astype(np.uint8)) < 0.35  # rounding only (0.29)
    noisy = smooth + sigma * np.random.default_rng(int(sigma)).standard_normal(smooth.shape)
    assert noise_sigma(np.clip(np.rint(noisy), 0, 255).astype(np.uint8)) == pytest.approx(
        sigma, rel=0.1)


def _dim(img: np.ndarray, dark: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """``img`` exposed at 1/4 (``dark`` unlit: 0), with shot noise, brought up by gain 4, read
    noise 1.5 grey levels, clipped to uint8: sim.world.lens's model of the low-light scene."""
    x = img.astype(np.float32) * 0.25
    x[dark] = 0.0
    x += np.sqrt(x * 0.13) * rng.standard_normal(x.shape)
    x = 4.0 * x + 1.5 * rng.standard_normal(x.shape)
    return np.clip(np.rint(x), 0, 255).astype(np.uint8)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_min_texture_per_noise_drops_matches_of_clipped_noise_only(plane, seed):
    dark = np.zeros(plane.disparity.shape, bool)
    dark[:70] = True  # an unlit band across both views: nothing in it but clipped noise
    rng = np.random.default_rng(seed)
    left, right = _dim(plane.left, dark, rng), _dim(plane.right, dark, rng)
    base = MatcherConfig(backend="sgbm", num_disparities=48, confidence=False, min_texture=0.1)
    fixed = Matcher(base).compute(left, right).disparity
    adaptive = Matcher(base.model_copy(update={"min_texture_per_noise": 0.2})).compute(
        left, right).disparity
    inside, lit = np.zeros_like(dark), ~dark
    inside[:60], lit[:80] = True, False  # away from the band's edge (its blocks span it)
    # measured over seeds 0-4: 24-48 % of the unlit band matched at a fixed threshold, none
    # with the noise-adaptive one; the lit plane's pixels unchanged, bit for bit
    assert np.isfinite(fixed[inside]).mean() > 0.15
    assert not np.isfinite(adaptive[inside]).any()
    np.testing.assert_array_equal(adaptive[lit], fixed[lit])


def test_min_texture_per_noise_keeps_a_clean_frame(plane):
    base = MatcherConfig(backend="sgbm", num_disparities=48, confidence=False, min_texture=0.1)
    assert texture_threshold(plane.left, base.model_copy(update={"min_texture_per_noise": 0.2})
                             ) == pytest.approx(0.2 * noise_sigma(plane.left))
    fixed = Matcher(base).compute(plane.left, plane.right).disparity
    adaptive = Matcher(base.model_copy(update={"min_texture_per_noise": 0.2})).compute(
        plane.left, plane.right).disparity
    np.testing.assert_array_equal(adaptive, fixed)


def _robust_sd(error: np.ndarray) -> float:
    e = error[np.isfinite(error)]
    return float(1.4826 * np.median(np.abs(e - np.median(e))))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_noisy_pair_is_matched_with_larger_blocks_and_window(plane, seed):
    rng = np.random.default_rng(seed)
    unlit = np.zeros(plane.disparity.shape, bool)
    left, right = _dim(plane.left, unlit, rng), _dim(plane.right, unlit, rng)
    assert noise_sigma(left) > 4.0  # 4.5-4.6 measured
    base = MatcherConfig(backend="sgbm", num_disparities=48, confidence=False, min_texture=0.1)
    visible = _visible(plane, 48)
    fixed = Matcher(base).compute(left, right).disparity
    noisy = Matcher(base.model_copy(update={"noisy_sigma": 2.0})).compute(left, right).disparity
    # measured over seeds 0-5: robust sd of the error 0.13-0.14 px with 5 px blocks and a 9 px
    # window, 0.040-0.051 px with 9 px blocks and a 41 px window
    assert _robust_sd((fixed - plane.disparity)[visible]) > 0.11
    assert _robust_sd((noisy - plane.disparity)[visible]) < 0.07
    assert np.isfinite(noisy[visible]).mean() > 0.99


def test_a_clean_pair_keeps_the_normal_blocks(plane):
    assert noise_sigma(plane.left) < 1.0
    base = MatcherConfig(backend="sgbm", num_disparities=48, confidence=False, min_texture=0.1)
    fixed = Matcher(base).compute(plane.left, plane.right)
    adaptive = Matcher(base.model_copy(update={"noisy_sigma": 2.0})).compute(
        plane.left, plane.right)
    np.testing.assert_array_equal(adaptive.disparity, fixed.disparity)
    assert "noise" in adaptive.timings and "noise" not in fixed.timings


def test_noisy_config_and_the_image_size_it_needs():
    cfg = MatcherConfig(noisy_sigma=2.0, noisy_block_size=11, noisy_refine_window=21)
    noisy = cfg.noisy_config()
    assert (noisy.block_size, noisy.refine_window, noisy.noisy_sigma) == (11, 21, None)
    assert noisy.resolved_p1 == 8 * 11**2  # P1, P2 follow the block
    assert MatcherConfig().noisy_config() is None
    assert cfg.min_image_size() == (11 // 2 * 2 + 128, 12)
    with pytest.raises(ImageSizeError):
        cfg.check_image_size(134, 240)
    MatcherConfig().check_image_size(134, 240)
    with pytest.raises(pydantic.ValidationError, match="odd"):
        MatcherConfig(noisy_block_size=8)
