"""Stereo matching of rectified pairs: OpenCV StereoSGBM (optionally WLS-filtered) and StereoBM.

The output is always float32 disparity in pixels with NaN where invalid; OpenCV's x16 fixed point
never leaves this module. "Invalid" covers the matcher's own rejections (uniqueness, left-right
check, speckles, blocks with less texture than ``min_texture`` or than ``min_texture_per_noise``
times the image's noise level), any value outside the searched range ``[min_disparity,
min_disparity + num_disparities - 1]``, which the WLS filter produces at borders and
occlusions, and matches that would lie left of the right image (u - d < 0). The
left band of width ``max_disparity`` where OpenCV has no candidates is matched too
(``fill_left_band``, the default): both views are padded on the left with that many black
columns, so a pixel at column u is searched over every disparity up to u (farther its match
would be in the padding, and no correspondence exists); without it the band is invalid.

Images too small for the range are refused before OpenCV sees them
(:meth:`MatcherConfig.check_image_size <stereo.matcher_config.MatcherConfig.check_image_size>`
raises :class:`~stereo.errors.ImageSizeError`): the width must leave at least one column where
every disparity's block lies inside both images (``width >= block_size + min_disparity +
num_disparities - 1`` for ``min_disparity >= 0``) and the height must exceed ``block_size``.
A result with fewer than :data:`ALMOST_EMPTY` (1 %) valid pixels logs a warning, once per
:class:`Matcher`: it is returned, but it is almost certainly not what the caller wanted.

Backends:

- ``sgbm``: semi-global block matching (Hirschmüller), mode SGBM, HH, HH4 or 3WAY.
- ``sgbm+wls``: SGBM followed by the ximgproc weighted-least-squares (fast global smoother)
  filter, guided by the left image (in colour where the input is colour). With
  ``use_right_matcher`` the right-view disparity drives a left-right consistency confidence map
  (returned in [0, 1]); without it, the matcher's own valid pixels are the confidence. With
  ``right_downscale: 2`` the right view is matched at half resolution (a quarter of the pixels,
  half the disparities: about 1/8 of the cost); its disparity only feeds the consistency check.
- ``bm``: block matching with a sum of absolute differences (the SAD matcher of the DE-CV report).

Sub-pixel: OpenCV's matchers interpolate a parabola through the costs at d-1, d, d+1 and
round it with a truncating integer division. Against the simulator's truth on planes this is
biased: pixel locking (the estimate is pulled towards whole pixels, a sawtooth in the true
disparity's fractional part, -0.17 px at .3 and +0.26 px at .55 for SGBM on a fronto-parallel
plane) plus about +1/32 px from the truncation (seen on slanted planes, where the locking averages
out). With ``refine_subpixel`` (the default) :func:`refine_subpixel` replaces that step for every
backend: the signed error on planes 0.5-4 m drops below 0.05 px (README, "Sub-pixel bias").

Noise: with ``min_texture_per_noise`` or ``noisy_sigma`` each pair's noise is estimated on the
left view (:func:`noise_sigma`); the texture threshold follows it, and a pair noisier than
``noisy_sigma`` is matched with larger blocks and refined over a larger window
(:meth:`MatcherConfig.noisy_config <stereo.matcher_config.MatcherConfig.noisy_config>`).

Every OpenCV object is built once per :class:`Matcher`; ``compute`` only runs them.
"""

from __future__ import annotations

import functools
import logging
import time
from dataclasses import dataclass

import cv2
import numpy as np

from stereo.errors import ImageSizeError
from stereo.matcher_config import REFINE_WINDOW, SGBM_BACKENDS, MatcherConfig

_MODES = {
    "sgbm": cv2.STEREO_SGBM_MODE_SGBM,
    "hh": cv2.STEREO_SGBM_MODE_HH,
    "hh4": cv2.STEREO_SGBM_MODE_HH4,
    "3way": cv2.STEREO_SGBM_MODE_SGBM_3WAY,
}
_SCALE = 16  # OpenCV's fixed-point disparity: value = 16 * d
#: Below this fraction of valid pixels a result is "almost empty" and a warning is logged.
ALMOST_EMPTY = 0.01
#: Gaussian pre-smoothing (px) of both views before :func:`refine_subpixel`: it removes the
#: content near Nyquist where linear interpolation shifts phase, and smoothing both views alike
#: does not move the match.
_REFINE_SIGMA = 1.0
#: px: a refined disparity farther than this from the matcher's is not taken (a window across
#: a depth edge, whose mean belongs to neither side). With it, fewer pixels are off by more
#: than 0.5 px than with OpenCV's own step (box-2m-v0 at 640x480: 1.3 % against 3.3 %).
_REFINE_MAX_MOVE = 0.75
#: Derivative along rows, 5 taps (exact to 4th order; central differences underestimate the
#: slope of fine texture, and the Gauss-Newton step then overshoots).
_DERIVATIVE = np.array([[1.0, -8.0, 0.0, 8.0, -1.0]], np.float32) / 12.0
#: Immerkaer's kernel: twice the 3x3 Laplacian with diagonals minus the one without; its
#: response to a planar signal is 0 and to white noise of variance s² has variance 36·s².
_LAPLACIAN_DIFFERENCE = np.array([[1, -2, 1], [-2, 4, -2], [1, -2, 1]], np.float32)
logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class DisparityResult:
    """What a matcher returns for one rectified pair.

    disparity: (H, W) float32, px, NaN = invalid, pixel-aligned with the rectified left image.
    confidence: (H, W) float32 in [0, 1] (the WLS filter's left-right confidence), or None.
    timings: stage name → seconds, in the order the stages ran.
    """

    disparity: np.ndarray
    confidence: np.ndarray | None
    timings: dict[str, float]


def create_sgbm(cfg: MatcherConfig) -> cv2.StereoSGBM:
    """The bare OpenCV SGBM matcher of a configuration (x16 fixed-point output)."""
    return cv2.StereoSGBM.create(
        minDisparity=cfg.min_disparity, numDisparities=cfg.num_disparities,
        blockSize=cfg.block_size, P1=cfg.resolved_p1, P2=cfg.resolved_p2,
        disp12MaxDiff=cfg.disp12_max_diff, preFilterCap=cfg.pre_filter_cap,
        uniquenessRatio=cfg.uniqueness_ratio, speckleWindowSize=cfg.speckle_window_size,
        speckleRange=cfg.speckle_range, mode=_MODES[cfg.mode],
    )


def _bm(cfg: MatcherConfig) -> cv2.StereoBM:
    bm = cv2.StereoBM.create(numDisparities=cfg.num_disparities, blockSize=cfg.block_size)
    bm.setMinDisparity(cfg.min_disparity)
    bm.setDisp12MaxDiff(cfg.disp12_max_diff)
    bm.setPreFilterCap(cfg.pre_filter_cap)
    bm.setUniquenessRatio(cfg.uniqueness_ratio)
    bm.setSpeckleWindowSize(cfg.speckle_window_size)
    bm.setSpeckleRange(cfg.speckle_range)
    return bm


#: The left-view matcher of each backend of :data:`~stereo.matcher_config.BACKENDS` (x16
#: fixed-point output); ``sgbm+wls`` filters it afterwards.
LEFT_MATCHERS = {**dict.fromkeys(SGBM_BACKENDS, create_sgbm), "bm": _bm}


def _to_pixels(fixed: np.ndarray, cfg: MatcherConfig) -> np.ndarray:
    """x16 fixed-point disparity (int16, or float32 from a filter) → (H, W) float32 px with NaN
    wherever the value is invalid or outside ``[min_disparity, max_disparity]``."""
    disparity = fixed.astype(np.float32)
    disparity *= 1.0 / _SCALE
    return _in_range(disparity, cfg)


def _in_range(disparity: np.ndarray, cfg: MatcherConfig) -> np.ndarray:
    """``disparity`` (float32 px) with NaN outside ``[min_disparity, max_disparity]``."""
    disparity[~((disparity >= cfg.min_disparity) & (disparity <= cfg.max_disparity))] = np.nan
    return disparity


def texture(image: np.ndarray, block_size: int) -> np.ndarray:
    """Mean absolute horizontal intensity gradient over each pixel's block, what a matcher
    along rows has to hold on to.

    image: (H, W) uint8 grey, or (H, W, 3) uint8 (its channels averaged). Returns (H, W)
    float32, grey levels per px (central differences), borders replicated.
    """
    img = image.astype(np.float32)
    if img.ndim == 3:
        img = img.mean(axis=2)
    gx = np.abs(cv2.Sobel(img, cv2.CV_32F, 1, 0, ksize=1, scale=0.5,
                          borderType=cv2.BORDER_REPLICATE))
    return cv2.blur(gx, (block_size, block_size), borderType=cv2.BORDER_REPLICATE)


def noise_sigma(image: np.ndarray) -> float:
    """The image's noise standard deviation, grey levels, by Immerkaer's method ("Fast Noise
    Variance Estimation", 1996): the mean absolute response to the 3x3 difference of two
    Laplacians (which cancels any locally planar signal) times sqrt(pi/2)/6.

    image: (H, W) uint8 grey, or (H, W, 3) uint8 (its channels averaged), at least 3x3.
    Texture leaks into the estimate: rendered frames without sensor noise read 0.25-1.0 grey
    levels here, the low-light scene's (analogue gain 4) 3.2-4.5.
    """
    img = image.astype(np.float32)
    if img.ndim == 3:
        img = img.mean(axis=2)
    response = cv2.filter2D(img, cv2.CV_32F, _LAPLACIAN_DIFFERENCE)[1:-1, 1:-1]
    return float(np.sqrt(np.pi / 2.0) / 6.0 * cv2.mean(np.abs(response))[0])


def texture_threshold(image: np.ndarray, cfg: MatcherConfig, sigma: float | None = None
                      ) -> float:
    """The texture (grey levels per px, :func:`texture`) below which a block of ``image`` (the
    left view) is not matched: ``min_texture``, or ``min_texture_per_noise`` times the image's
    :func:`noise_sigma` (``sigma`` where the caller has it) where that is larger. 0: every
    block is kept."""
    if cfg.min_texture_per_noise <= 0:
        return cfg.min_texture
    sigma = noise_sigma(image) if sigma is None else sigma
    return max(cfg.min_texture, cfg.min_texture_per_noise * sigma)


def invalidate_textureless(disparity: np.ndarray, left: np.ndarray, cfg: MatcherConfig,
                           sigma: float | None = None) -> None:
    """Set ``disparity`` (H, W) float32 px to NaN, in place, where the left view's block has less
    :func:`texture` than :func:`texture_threshold`. left: (H, W) or (H, W, 3) uint8; sigma: its
    :func:`noise_sigma`, if known."""
    threshold = texture_threshold(left, cfg, sigma)
    if threshold > 0:
        disparity[texture(left, cfg.block_size) < threshold] = np.nan


def _grey32(image: np.ndarray) -> np.ndarray:
    if image.ndim == 3:
        image = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
    return image.astype(np.float32)


def refine_subpixel(disparity: np.ndarray, left: np.ndarray, right: np.ndarray,
                    window: int = REFINE_WINDOW) -> np.ndarray:
    """One symmetric Gauss-Newton step of the SSD between the two views over a square window
    (``window`` px a side, odd), from a matcher's disparity.

    The step warps by the window's mean disparity ``m = m0 + e`` (``m0`` the nearest whole
    pixel; invalid pixels left out): the left view is sampled at ``x + e/2`` and the right at
    ``x - m0 - e/2``, both views shifted by the same amount in opposite directions so that
    interpolation smooths both alike and biases neither, both after the same Gaussian smoothing.
    The step ``Σ (R - L)·g / Σ g²`` (``g`` the mean of the two rows' slopes) moves ``m`` to
    where the window's samples agree; that is the pixel's new disparity (a second step changed
    the planes' mean errors by less than 0.005 px). Warping by the mean
    (not by each pixel's own value) makes the step measure the window's offset rather than the
    mean of its pixels' pixel-locked errors, which a slanted plane averages to nothing. A new
    value :data:`_REFINE_MAX_MOVE` or more from the old one is not taken (a window across an
    edge or an occlusion; no slope at all): the pixel keeps the matcher's value.

    disparity: (H, W) float32 px, NaN = invalid. left, right: (H, W) or (H, W, 3) uint8
    rectified views. Returns (H, W) float32 px, NaN where ``disparity`` is.
    """
    h, w = disparity.shape
    blur = {"ksize": (0, 0), "sigmaX": _REFINE_SIGMA, "borderType": cv2.BORDER_REPLICATE}
    weight = np.isfinite(disparity).astype(np.float32)
    d = cv2.patchNaNs(disparity.copy(), 0)
    box = {"ksize": (window, window), "normalize": False,
           "borderType": cv2.BORDER_CONSTANT}
    # the window's mean disparity (no valid pixel: 0, never a NaN, which would spread through
    # every running box sum after it)
    mean = cv2.boxFilter(d, -1, **box)
    mean /= np.maximum(cv2.boxFilter(weight, -1, **box), np.float32(1))
    half = mean - np.rint(mean)
    half *= 0.5
    xs, ys = _pixel_grid(h, w)
    map_x = xs + half
    lw = cv2.remap(cv2.GaussianBlur(_grey32(left), **blur), map_x, ys, cv2.INTER_LINEAR,
                   borderMode=cv2.BORDER_REPLICATE)
    map_x -= mean
    rw = cv2.remap(cv2.GaussianBlur(_grey32(right), **blur), map_x, ys, cv2.INTER_LINEAR,
                   borderMode=cv2.BORDER_REPLICATE)
    slope = cv2.filter2D(lw + rw, cv2.CV_32F, _DERIVATIVE * 0.5, borderType=cv2.BORDER_REPLICATE)
    slope *= weight
    rw -= lw
    rw *= slope
    step = cv2.boxFilter(rw, -1, **box)
    with np.errstate(divide="ignore", invalid="ignore"):
        step /= cv2.boxFilter(slope * slope, -1, **box)
    mean += cv2.patchNaNs(step, np.inf)  # NaN: no slope in the window
    # moves of _REFINE_MAX_MOVE or more (and no slope) are not taken; OpenCV's comparisons
    # call a NaN less than anything
    take = cv2.compare(cv2.absdiff(mean, cv2.patchNaNs(disparity.copy(), np.inf)),
                       _REFINE_MAX_MOVE, cv2.CMP_LT)
    return cv2.copyTo(mean, take, disparity.copy())


def _pad_left(image: np.ndarray, columns: int) -> np.ndarray:
    """``image`` with ``columns`` black columns prepended (itself when 0)."""
    if columns == 0:
        return image
    return cv2.copyMakeBorder(image, 0, 0, columns, 0, cv2.BORDER_CONSTANT, value=0)


@functools.lru_cache(maxsize=4)
def _pixel_grid(h: int, w: int) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) float32 column and row indices (read-only, shared)."""
    xs = np.broadcast_to(np.arange(w, dtype=np.float32), (h, w)).copy()
    ys = np.broadcast_to(np.arange(h, dtype=np.float32)[:, None], (h, w)).copy()
    xs.flags.writeable = ys.flags.writeable = False
    return xs, ys


class Matcher:
    """A stereo matcher for rectified pairs, built once from a :class:`MatcherConfig`."""

    def __init__(self, config: MatcherConfig | None = None) -> None:
        self.config = cfg = config if config is not None else MatcherConfig()
        self._warned = False
        self._left = LEFT_MATCHERS[cfg.backend](cfg)
        self._noisy = cfg.noisy_config()  # what a pair noisier than noisy_sigma is matched with
        self._noisy_left = None if self._noisy is None else LEFT_MATCHERS[cfg.backend](self._noisy)
        self._right = None
        self._wls = None
        if cfg.backend == "sgbm+wls" and cfg.use_right_matcher:
            s = cfg.right_downscale
            small = cfg if s == 1 else cfg.model_copy(update={
                "min_disparity": cfg.min_disparity // s,
                "num_disparities": -(-cfg.num_disparities // (16 * s)) * 16})
            self._right = cv2.ximgproc.createRightMatcher(create_sgbm(small))
            self._wls = cv2.ximgproc.createDisparityWLSFilter(self._left)
            self._wls.setLambda(cfg.wls_lambda)
            self._wls.setSigmaColor(cfg.wls_sigma)

    def _prepare(self, img: np.ndarray) -> np.ndarray:
        if img.ndim == 3 and (self.config.backend == "bm" or not self.config.match_color):
            return cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
        if img.ndim == 2 and self.config.match_color:
            return cv2.cvtColor(img, cv2.COLOR_GRAY2RGB)
        return img

    def compute(self, left_rect: np.ndarray, right_rect: np.ndarray) -> DisparityResult:
        """Match a rectified pair.

        left_rect, right_rect: (H, W, 3) uint8 RGB or (H, W) uint8 grey, same size.
        Returns disparity of the left view, (H, W) float32 px, NaN = invalid.
        Raises :class:`ImageSizeError` when the two images differ in size.
        """
        if left_rect.shape[:2] != right_rect.shape[:2]:
            raise ImageSizeError(
                f"left image is {left_rect.shape[1]}x{left_rect.shape[0]} px but right image is "
                f"{right_rect.shape[1]}x{right_rect.shape[0]} px"
            )
        cfg = self.config
        cfg.check_image_size(left_rect.shape[1], left_rect.shape[0])
        timings: dict[str, float] = {}
        t0 = time.perf_counter()
        pad = max(cfg.max_disparity, 0) if cfg.fill_left_band else 0
        left, right = self._prepare(left_rect), self._prepare(right_rect)
        padded = _pad_left(left, pad), _pad_left(right, pad)
        guide = _pad_left(left_rect, pad)
        t1 = time.perf_counter()
        timings["prepare"] = t1 - t0
        matcher, sigma = self._left, None
        if self._noisy_left is not None or cfg.min_texture_per_noise > 0:
            sigma = noise_sigma(left)
            if self._noisy_left is not None and sigma > cfg.noisy_sigma:
                matcher, cfg = self._noisy_left, self._noisy
            t0, t1 = t1, time.perf_counter()
            timings["noise"] = t1 - t0
        fixed = matcher.compute(*padded)
        t0, t1 = t1, time.perf_counter()
        timings["left"] = t1 - t0
        confidence = None
        if cfg.backend == "sgbm+wls":
            if self._wls is not None:
                fixed_right = self._match_right(*padded)
                t0, t1 = t1, time.perf_counter()
                timings["right"] = t1 - t0
                fixed = self._wls.filter(fixed, guide, None, fixed_right)
                if cfg.confidence:
                    confidence = np.ascontiguousarray(self._wls.getConfidenceMap()[:, pad:])
                    confidence *= 1.0 / 255.0
            else:
                fixed = self._filter_by_validity(fixed, guide)
            t0, t1 = t1, time.perf_counter()
            timings["wls"] = t1 - t0
        disparity = _to_pixels(fixed[:, pad:], cfg)
        if pad:  # a match left of the right image's first column is no correspondence
            disparity[disparity > _pixel_grid(*disparity.shape)[0]] = np.nan
        t0, t1 = t1, time.perf_counter()
        timings["convert"] = t1 - t0
        if cfg.refine_subpixel:
            disparity = _in_range(refine_subpixel(disparity, left, right, cfg.refine_window),
                                  cfg)
            t0, t1 = t1, time.perf_counter()
            timings["refine"] = t1 - t0
        if cfg.min_texture > 0 or cfg.min_texture_per_noise > 0:
            invalidate_textureless(disparity, left, cfg, sigma)
            timings["texture"] = time.perf_counter() - t1
        self._warn_if_empty(disparity)
        return DisparityResult(disparity=disparity, confidence=confidence, timings=timings)

    def _warn_if_empty(self, disparity: np.ndarray) -> None:
        """Log a warning (once per matcher) when almost no pixel got a disparity."""
        if self._warned:
            return
        valid = float(np.count_nonzero(~np.isnan(disparity))) / max(disparity.size, 1)
        if valid < ALMOST_EMPTY:
            self._warned = True
            cfg = self.config
            h, w = disparity.shape
            logger.warning(
                "%s matched only %.2f %% of the pixels of a %dx%d px pair (num_disparities %d, "
                "min_disparity %d, block_size %d, %d columns with the whole range): check the "
                "range against the scene, the images' texture and that they are rectified",
                cfg.backend, 100.0 * valid, w, h, cfg.num_disparities, cfg.min_disparity,
                cfg.block_size, cfg.matchable_columns(w))

    def _match_right(self, left: np.ndarray, right: np.ndarray) -> np.ndarray:
        """x16 disparity of the right view at full size (matched at 1/right_downscale)."""
        s = self.config.right_downscale
        if s == 1:
            return self._right.compute(right, left)
        h, w = left.shape[:2]
        small = (-(-w // s), -(-h // s))
        fixed = self._right.compute(cv2.resize(right, small, interpolation=cv2.INTER_AREA),
                                    cv2.resize(left, small, interpolation=cv2.INTER_AREA))
        fixed = cv2.resize(fixed, (w, h), interpolation=cv2.INTER_NEAREST)
        return cv2.multiply(fixed, w / small[0], dtype=cv2.CV_16S)

    def _filter_by_validity(self, fixed: np.ndarray, guide: np.ndarray) -> np.ndarray:
        """WLS without a right view: smooth d·valid and valid with the same guided filter and
        divide, so invalid pixels are filled from valid neighbours instead of leaking in.
        Returns float32 x16 disparity; NaN where no valid pixel supports the result and in the
        left band that has no match candidates."""
        cfg = self.config
        valid = (fixed >= cfg.min_disparity * _SCALE).astype(np.float32)
        smoother = cv2.ximgproc.createFastGlobalSmootherFilter(guide, cfg.wls_lambda,
                                                               cfg.wls_sigma)
        weight = smoother.filter(valid)
        out = smoother.filter(fixed.astype(np.float32) * valid)
        with np.errstate(divide="ignore", invalid="ignore"):
            out /= weight
        out[weight < 1e-3] = np.nan
        out[:, : max(0, cfg.min_disparity + cfg.num_disparities)] = np.nan
        return out
