"""Matchers that plug in: ``backend: package.module:ClassName`` in a :class:`MatcherConfig`.

A plug-in matcher is any class that follows this protocol (:class:`MatcherPlugin`)::

    class MyMatcher:
        def __init__(self, config: MatcherConfig) -> None: ...
        def compute(self, left: np.ndarray, right: np.ndarray):
            return disparity                  # or (disparity, confidence)

- ``left``, ``right``: a rectified pair, (H, W, 3) uint8 RGB, the same size.
- ``disparity``: (H, W) float32 px of the left image, NaN = invalid (any float array of that
  shape is taken as float32).
- ``confidence`` (optional): (H, W) float in [0, 1], or None.

The class is built once per matcher with the whole configuration (``num_disparities``,
``min_disparity``, ``block_size`` and the rest are there to be used or ignored). Its output is
treated as the built-ins' is: values outside ``[min_disparity, max_disparity]`` become NaN,
``min_texture`` and ``min_texture_per_noise`` apply, ``refine_subpixel`` does not (the
plug-in's own values are kept). So a plug-in is scored, tuned, recorded and benchmarked
wherever a configuration names a backend:
``stereonav disparity --backend mypkg.matchers:MyMatcher``, a suite's stereo check, ``tune``.

A path that does not import, names no class, or a class whose instances do not follow the
protocol raises :class:`~stereo.errors.ConfigError` naming the path.
"""

from __future__ import annotations

import importlib
import time
from typing import Protocol, runtime_checkable

import numpy as np

from stereo.errors import ConfigError
from stereo.matcher_config import BACKENDS, MatcherConfig
from stereo.matching import DisparityResult, Matcher, _in_range, invalidate_textureless


@runtime_checkable
class MatcherPlugin(Protocol):
    """What ``backend: package.module:ClassName`` names (see the module docstring)."""

    def __init__(self, config: MatcherConfig) -> None: ...

    def compute(self, left: np.ndarray, right: np.ndarray
                ) -> np.ndarray | tuple[np.ndarray, np.ndarray | None]: ...


def load_plugin(path: str) -> type:
    """The class that ``package.module:ClassName`` names; ConfigError naming ``path`` when it
    does not import or is not a class with a ``compute`` method."""
    module_name, _, class_name = path.partition(":")
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # a plug-in's own import error is the user's, whatever it is
        raise ConfigError(f"backend {path}: cannot import {module_name} "
                          f"({type(exc).__name__}: {exc})") from None
    cls = getattr(module, class_name, None)
    if not isinstance(cls, type):
        raise ConfigError(f"backend {path}: {module_name} has no class {class_name}")
    if not callable(getattr(cls, "compute", None)):
        raise ConfigError(f"backend {path}: {class_name} has no compute(left, right) method "
                          "(see stereo.plugins for the protocol)")
    return cls


class PluginMatcher:
    """A plug-in matcher behind the built-in :class:`~stereo.matching.Matcher`'s interface:
    ``config`` and ``compute(left_rect, right_rect) -> DisparityResult``."""

    def __init__(self, config: MatcherConfig) -> None:
        self.config = config
        self.path = config.backend
        try:
            self._plugin = load_plugin(self.path)(config)
        except ConfigError:
            raise
        except Exception as exc:
            raise ConfigError(f"backend {self.path}: building the matcher failed "
                              f"({type(exc).__name__}: {exc})") from None

    def compute(self, left_rect: np.ndarray, right_rect: np.ndarray) -> DisparityResult:
        """Match a rectified pair ((H, W, 3) uint8 RGB) with the plug-in; its output checked
        against the protocol (ConfigError naming the plug-in otherwise)."""
        cfg = self.config
        h, w = left_rect.shape[:2]
        t0 = time.perf_counter()
        out = self._plugin.compute(left_rect, right_rect)
        t1 = time.perf_counter()
        disparity, confidence = out if isinstance(out, tuple) and len(out) == 2 else (out, None)
        disparity = self._checked("disparity", disparity, (h, w))
        confidence = None if confidence is None else self._checked("confidence", confidence,
                                                                   (h, w))
        disparity = _in_range(disparity, cfg)
        invalidate_textureless(disparity, left_rect, cfg)
        return DisparityResult(disparity=disparity, confidence=confidence,
                               timings={"plugin": t1 - t0, "check": time.perf_counter() - t1})

    def _checked(self, what: str, value: object, shape: tuple[int, int]) -> np.ndarray:
        if not (isinstance(value, np.ndarray) and value.shape == shape
                and np.issubdtype(value.dtype, np.floating)):
            got = (f"{value.dtype} array of shape {value.shape}" if isinstance(value, np.ndarray)
                   else type(value).__name__)
            raise ConfigError(f"backend {self.path}: compute returned {got} as {what}, expected "
                              f"a float array of shape {shape} (see stereo.plugins)")
        return np.array(value, dtype=np.float32)


def create_matcher(config: MatcherConfig | None = None) -> Matcher | PluginMatcher:
    """The matcher a configuration names: a built-in :class:`~stereo.matching.Matcher` or a
    plug-in (:class:`PluginMatcher`)."""
    config = config if config is not None else MatcherConfig()
    return Matcher(config) if config.backend in BACKENDS else PluginMatcher(config)
