"""The stereo matcher's parameters (:class:`MatcherConfig`), apart from the matchers themselves.

Importing this module loads pydantic only (no OpenCV), so scenario and suite schemas can name
a matcher configuration without loading the matching code. The backends and SGBM modes are
declared here once; :mod:`stereo.matching` implements exactly these.
"""

from __future__ import annotations

import re
from typing import Annotated, Literal

import pydantic
from pydantic import AfterValidator, field_validator

from stereo.config import Config
from stereo.errors import ImageSizeError

#: The matcher backends (see :mod:`stereo.matching`), declared here only.
BACKENDS = ("sgbm", "sgbm+wls", "bm")
#: A plug-in matcher's backend: ``package.module:ClassName`` (:mod:`stereo.plugins`).
PLUGIN_PATH = re.compile(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*:[A-Za-z_]\w*")


def _backend(value: str) -> str:
    if value in BACKENDS or PLUGIN_PATH.fullmatch(value):
        return value
    raise ValueError(f"expected one of {', '.join(BACKENDS)} or a plug-in matcher "
                     f"package.module:ClassName, got {value!r}")


#: A built-in backend's name or a plug-in's ``package.module:ClassName``.
Backend = Annotated[str, AfterValidator(_backend)]
#: The backends built on semi-global matching (``mode``, ``p1``, ``p2`` apply to them).
SGBM_BACKENDS = tuple(b for b in BACKENDS if b != "bm")
#: OpenCV's SGBM modes by name.
SGBM_MODES = ("sgbm", "hh", "hh4", "3way")

#: Side of the square window of :func:`stereo.matching.refine_subpixel`, px: with the matcher's
#: 5 px blocks the step doubled the share of floor pixels off by more than 0.5 px (noise on
#: faint texture).
REFINE_WINDOW = 9

DEFAULT_Z_RANGE = (0.3, 4.5)
"""Default depth range kept in point clouds, m: the range the DE-CV report's AGV worked in
(here, apart from :mod:`stereo.geometry`, so that settings models can name it without OpenCV)."""


class MatcherConfig(Config):
    """Parameters of a stereo matcher (YAML: ``load_config(MatcherConfig, "stereo.yaml")``).

    ``backend``: one of :data:`BACKENDS`, or ``package.module:ClassName``, a user's matcher
    (:mod:`stereo.plugins`; the other fields are handed to it, to use or ignore).

    Disparities and block sizes are in pixels. ``p1``/``p2`` default to the values of OpenCV's
    stereo_match sample, ``8·cn·block_size²`` and ``32·cn·block_size²`` with ``cn`` the number of
    channels matched (1 unless ``match_color``). The WLS fields and the right matcher only apply
    to ``sgbm+wls``; ``mode`` only to the SGBM backends.

    - ``speckle_range``: px (OpenCV scales it by 16 itself); ``disp12_max_diff`` ≤ 0 disables
      the matcher's internal left-right check.
    - ``match_color``: SGBM compares the three colour channels instead of grey (slower).
    - ``use_right_matcher``: WLS confidence from a left-right check against a right-view
      matcher; ``right_downscale: 2`` runs that matcher at half resolution.
    - ``confidence``: return the WLS confidence map (needs ``use_right_matcher``).
    - ``min_texture``: grey levels per px; a pixel whose block (``block_size`` squared, left
      image) has a mean absolute horizontal intensity gradient below this is invalid: there is
      nothing to match, and semi-global smoothing would fill it with whatever disparity its
      neighbours suggest (a textureless panel seen as far away). 0 keeps every pixel. Like
      StereoBM's texture threshold, for every backend.
    - ``min_texture_per_noise``: the threshold adapts to the image's noise: a block also needs
      more texture than this multiple of the left view's noise standard deviation, estimated
      on every pair (:func:`stereo.matching.noise_sigma`, Immerkaer's method), so the same
      setting serves a bright frame and a dim, amplified one whose black regions (the unlit
      space above the walls) hold nothing but clipped sensor noise: their "texture", 0.3 grey
      levels/px where the noise reads 3.5, is above ``min_texture`` and SGBM matched it at
      random disparities, many of them near (points in front of the robot). 0 disables it.
      Pure unclipped noise has a texture of 0.56 times its sigma, the noisy floor of the
      low-light scene 0.5-0.8 times: a ratio that rejects noise everywhere would reject that
      floor too.
    - ``noisy_sigma``: grey levels; a pair whose left view's noise (as above) is larger is
      matched with larger blocks (``noisy_block_size``; P1 and P2 follow it) and refined over
      a larger window (``noisy_refine_window``, :func:`stereo.matching.refine_subpixel`): a
      noisy frame's disparities are averaged over more pixels, at the cost of detail at depth
      edges. None (the default) never switches. Only the built-in backends' left-view matcher
      changes (the WLS backend's right-view matcher keeps ``block_size``; a plug-in gets the
      fields, to use or ignore). :meth:`noisy_config` is the configuration a noisy pair is
      matched with.
    - ``refine_window``: side of the sub-pixel step's square window, px (odd).
    - ``refine_subpixel``: replace the matcher's own sub-pixel step (a parabola through the
      costs at d-1, d, d+1: pixel-locked, about ±0.25 px on a fronto-parallel plane) by one
      symmetric Gauss-Newton step on the two images (:func:`stereo.matching.refine_subpixel`),
      for every backend. False keeps OpenCV's values (for comparison).
    - ``fill_left_band``: match the left band too (the columns left of :attr:`max_disparity`
      where OpenCV has no candidates): both views are padded on the left by that many black
      columns, so a pixel at column u gets every disparity up to u, where its match can still
      be in the right image (:meth:`stereo.matching.Matcher.compute`). False leaves the band
      invalid, as OpenCV does.
    """

    backend: Backend = "sgbm+wls"
    min_disparity: int = 0
    num_disparities: int = 128
    block_size: int = 5
    p1: int | None = pydantic.Field(default=None, gt=0)
    p2: int | None = pydantic.Field(default=None, gt=0)
    disp12_max_diff: int = 1
    pre_filter_cap: int = pydantic.Field(default=63, ge=1, le=63)
    uniqueness_ratio: int = pydantic.Field(default=10, ge=0, le=100)
    speckle_window_size: int = pydantic.Field(default=100, ge=0)
    speckle_range: int = pydantic.Field(default=2, ge=0)
    mode: Literal[SGBM_MODES] = "3way"
    match_color: bool = False
    wls_lambda: float = pydantic.Field(default=8000.0, gt=0)
    wls_sigma: float = pydantic.Field(default=1.5, gt=0)
    use_right_matcher: bool = True
    right_downscale: Literal[1, 2] = 1
    confidence: bool = True
    min_texture: float = pydantic.Field(default=0.0, ge=0)
    min_texture_per_noise: float = pydantic.Field(default=0.0, ge=0)
    noisy_sigma: float | None = pydantic.Field(default=None, gt=0)
    noisy_block_size: int = 9
    noisy_refine_window: int = 41
    refine_window: int = REFINE_WINDOW
    refine_subpixel: bool = True
    fill_left_band: bool = True

    @field_validator("num_disparities")
    @classmethod
    def _multiple_of_16(cls, v: int) -> int:
        if v <= 0 or v % 16:
            raise ValueError("must be a positive multiple of 16")
        return v

    @field_validator("noisy_block_size", "noisy_refine_window", "refine_window")
    @classmethod
    def _odd(cls, v: int) -> int:
        if v < 1 or v % 2 == 0:
            raise ValueError("must be an odd number >= 1")
        return v

    @field_validator("block_size")
    @classmethod
    def _odd_block(cls, v: int, info: pydantic.ValidationInfo) -> int:
        if v < 1 or v % 2 == 0:
            raise ValueError("must be an odd number >= 1")
        if info.data.get("backend") == "bm" and not 5 <= v <= 255:
            raise ValueError("must be between 5 and 255 for the bm backend")
        return v

    @field_validator("p2")
    @classmethod
    def _p2_above_p1(cls, v: int | None, info: pydantic.ValidationInfo) -> int | None:
        bs, p1 = info.data.get("block_size"), info.data.get("p1")
        if v is not None and bs is not None and v <= (p1 if p1 is not None else 8 * bs * bs):
            raise ValueError("must be greater than p1")
        return v

    @field_validator("match_color")
    @classmethod
    def _bm_is_grey(cls, v: bool, info: pydantic.ValidationInfo) -> bool:
        if v and info.data.get("backend") == "bm":
            raise ValueError("the bm backend matches grey images only")
        return v

    @field_validator("confidence")
    @classmethod
    def _confidence_needs_right(cls, v: bool, info: pydantic.ValidationInfo) -> bool:
        if v and info.data.get("backend") == "sgbm+wls" and not info.data.get("use_right_matcher"):
            raise ValueError("the confidence map needs use_right_matcher: true")
        return v

    def noisy_config(self) -> MatcherConfig | None:
        """The configuration a pair noisier than ``noisy_sigma`` is matched with (its block size
        and refine window), or None when ``noisy_sigma`` is None."""
        if self.noisy_sigma is None:
            return None
        return MatcherConfig.model_validate({
            **self.model_dump(), "block_size": self.noisy_block_size,
            "refine_window": self.noisy_refine_window, "noisy_sigma": None})

    def matchable_columns(self, width: int) -> int:
        """Columns of a rectified left image ``width`` px wide where the whole range can be
        searched: the block (``block_size`` wide) fits in both images at every disparity from
        ``min_disparity`` to :attr:`max_disparity`. The left band ``block_size // 2 +
        max_disparity`` px wide (and, for a negative ``min_disparity``, a right band of
        ``block_size // 2 - min_disparity`` px) has no complete candidates. 0 or less: nothing
        can be matched."""
        first, stop = self.matchable_range(width)
        return stop - first

    def matchable_range(self, width: int) -> tuple[int, int]:
        """(first, stop): the columns ``first <= u < stop`` of :meth:`matchable_columns`."""
        half = self.block_size // 2
        return half + max(self.max_disparity, 0), width - half + min(self.min_disparity, 0)

    def _downscaled_right_view(self) -> MatcherConfig | None:
        """The right-view matcher's range at 1/``right_downscale`` resolution, if there is one:
        half the disparities, rounded up to a multiple of 16."""
        if not (self.backend == "sgbm+wls" and self.use_right_matcher
                and self.right_downscale > 1):
            return None
        s = self.right_downscale
        return self.model_copy(update={
            "min_disparity": self.min_disparity // s,
            "num_disparities": -(-self.num_disparities // (16 * s)) * 16, "right_downscale": 1})

    def min_image_size(self) -> tuple[int, int]:
        """The smallest (width, height) px this range can be matched in: one matchable column
        (:meth:`matchable_columns`) and one more row than ``block_size``; with ``right_downscale``
        the right-view matcher needs the same at its resolution."""
        half = self.block_size // 2
        w = 2 * half + max(self.max_disparity, 0) - min(self.min_disparity, 0) + 1
        h = self.block_size + 1
        small = self._downscaled_right_view()
        if small is not None:
            s = self.right_downscale
            w_small, h_small = small.min_image_size()
            w, h = max(w, (w_small - 1) * s + 1), max(h, (h_small - 1) * s + 1)
        noisy = self.noisy_config()
        if noisy is not None:
            w_noisy, h_noisy = noisy.min_image_size()
            w, h = max(w, w_noisy), max(h, h_noisy)
        return w, h

    def check_image_size(self, width: int, height: int) -> None:
        """Raise :class:`~stereo.errors.ImageSizeError` when this range cannot be matched in
        ``width`` x ``height`` px images (:meth:`min_image_size`): no column where every
        disparity has its block inside both images, or no more rows than ``block_size``.

        OpenCV does not check this itself: SGBM asks for a negative allocation ("Failed to
        allocate 18446744073709... bytes") or aborts the process, and BM returns an image
        without one valid pixel.
        """
        need_w, need_h = self.min_image_size()
        size = f"a {width}x{height} px image"
        if width < need_w:
            small = self._downscaled_right_view()
            why = ""
            if small is not None and self.matchable_columns(need_w - 1) >= 1:
                why = (f"; with right_downscale: {self.right_downscale} the right-view matcher "
                       f"searches {small.num_disparities} disparities at "
                       f"1/{self.right_downscale} of the width")
            raise ImageSizeError(
                f"num_disparities {self.num_disparities} + min_disparity {self.min_disparity} "
                f"with block_size {self.block_size} leaves no column to match in {size} "
                f"(needs a width of at least {need_w} px{why}): lower num_disparities or use "
                "larger images")
        if height < need_h:
            raise ImageSizeError(f"block_size {self.block_size} does not fit in {size} (needs a "
                                 f"height of at least {need_h} px)")

    @property
    def max_disparity(self) -> int:
        """Largest disparity searched, px."""
        return self.min_disparity + self.num_disparities - 1

    @property
    def channels(self) -> int:
        """Number of image channels the matcher compares."""
        return 3 if self.match_color else 1

    @property
    def resolved_p1(self) -> int:
        """P1 as used: given, or 8·cn·block_size²."""
        return self.p1 if self.p1 is not None else 8 * self.channels * self.block_size**2

    @property
    def resolved_p2(self) -> int:
        """P2 as used: given, or 32·cn·block_size² (kept above P1)."""
        if self.p2 is not None:
            return self.p2
        return max(32 * self.channels * self.block_size**2, self.resolved_p1 + 1)
