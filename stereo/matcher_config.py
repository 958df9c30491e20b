"""The stereo matcher's parameters (:class:`MatcherConfig`), apart from the matchers themselves.

Importing this module loads pydantic only (no OpenCV), so scenario and suite schemas can name
a matcher configuration without loading the matching code. The backends and SGBM modes are
declared here once; :mod:`stereo.matching` implements exactly these.
"""

from __future__ import annotations

from typing import Literal

import pydantic
from pydantic import field_validator

from stereo.config import Config

#: The matcher backends (see :mod:`stereo.matching`), declared here only.
BACKENDS = ("sgbm", "sgbm+wls", "bm")
Backend = Literal[BACKENDS]
#: The backends built on semi-global matching (``mode``, ``p1``, ``p2`` apply to them).
SGBM_BACKENDS = tuple(b for b in BACKENDS if b != "bm")
#: OpenCV's SGBM modes by name.
SGBM_MODES = ("sgbm", "hh", "hh4", "3way")


class MatcherConfig(Config):
    """Parameters of a stereo matcher (YAML: ``load_config(MatcherConfig, "stereo.yaml")``).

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

    @field_validator("num_disparities")
    @classmethod
    def _multiple_of_16(cls, v: int) -> int:
        if v <= 0 or v % 16:
            raise ValueError("must be a positive multiple of 16")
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
