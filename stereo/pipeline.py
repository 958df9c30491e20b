"""The stereo stack composed once: rectify → match → reproject.

Everything that turns a raw stereo pair into disparity, depth and a point cloud (the simulator's
agents, the regression harness, the Pi live command, the CLI) goes through
:class:`StereoPipeline`, so there is one place where the stages are put together.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from stereo.errors import ImageSizeError
from stereo.geometry import (
    DEFAULT_Z_RANGE,
    PointCloud,
    cloud_from_points,
    depth_from_points,
    reproject,
)
from stereo.matcher_config import MatcherConfig
from stereo.plugins import create_matcher
from stereo.rectify import Rectifier
from stereo.stereo_calibration import StereoCalibration


@dataclass(frozen=True)
class StereoOutput:
    """What the stack makes of one stereo pair.

    left_rect, right_rect: (H, W, 3) uint8 RGB, rectified (the inputs when they were rectified).
    disparity: (H, W) float32, px, NaN = invalid, pixel-aligned with ``left_rect``.
    confidence: (H, W) float32 in [0, 1] (sgbm+wls with the right matcher), or None.
    depth: (H, W) float32, m, z-depth in the rectified left camera frame, NaN = unknown
        (not limited to ``z_range``).
    cloud: points within ``z_range``, coloured from ``left_rect``.
    timings: seconds per stage: "rectify", "match", "reproject", and the matcher's sub-stages
        as "match.<stage>".
    """

    left_rect: np.ndarray
    right_rect: np.ndarray
    disparity: np.ndarray
    confidence: np.ndarray | None
    depth: np.ndarray
    cloud: PointCloud
    timings: dict[str, float]


class StereoPipeline:
    """Rectifier → Matcher → reprojection through the calibration's Q.

    calibration: the rig; raw images must have its ``image_size``.
    matcher_config: matcher parameters (defaults: :class:`MatcherConfig`).
    z_range: (near, far), m, the depths kept in the point cloud.
    rectified: the inputs are already rectified (public benchmarks, the simulator's ideal
        rig): rectification is skipped and ``calibration`` only supplies Q.
    Raises :class:`stereo.errors.ImageSizeError` when the matcher's range cannot be searched in
    the calibration's image size (:meth:`MatcherConfig.check_image_size
    <stereo.matcher_config.MatcherConfig.check_image_size>`).
    """

    def __init__(self, calibration: StereoCalibration,
                 matcher_config: MatcherConfig | None = None, *,
                 z_range: tuple[float, float] = DEFAULT_Z_RANGE,
                 rectified: bool = False) -> None:
        self.calibration = calibration
        self.matcher = create_matcher(matcher_config)
        self.matcher.config.check_image_size(*calibration.image_size)
        self.rectifier = None if rectified else Rectifier(calibration)
        self.z_range = (float(z_range[0]), float(z_range[1]))
        self._Q = np.asarray(calibration.Q, np.float64)
        self._points: np.ndarray | None = None  # reprojection buffer, reused between frames

    def process(self, left: np.ndarray, right: np.ndarray) -> StereoOutput:
        """Run the stack on one pair.

        left, right: (H, W, 3) uint8 RGB (raw unless the pipeline was built ``rectified``).
        Raises :class:`stereo.errors.ImageSizeError` when a size differs from the calibration's
        or the two images differ.
        """
        t0 = time.perf_counter()
        if self.rectifier is not None:
            left_rect, right_rect = self.rectifier.rectify(left, right)
        else:
            w, h = self.calibration.image_size
            for name, img in (("left", left), ("right", right)):
                if img.shape[:2] != (h, w):
                    raise ImageSizeError(
                        f"{name} image is {img.shape[1]}x{img.shape[0]} px but the calibration "
                        f"is for {w}x{h} px"
                    )
            left_rect, right_rect = left, right
        t1 = time.perf_counter()
        result = self.matcher.compute(left_rect, right_rect)
        t2 = time.perf_counter()
        h, w = result.disparity.shape
        if self._points is None or self._points.shape[:2] != (h, w):
            self._points = np.empty((h, w, 3), np.float32)
        points = reproject(result.disparity, self._Q, self._points)
        depth = depth_from_points(points)
        cloud = cloud_from_points(points, left_rect, z_range=self.z_range)
        t3 = time.perf_counter()
        timings = {"rectify": t1 - t0, "match": t2 - t1, "reproject": t3 - t2}
        timings.update({f"match.{k}": v for k, v in result.timings.items()})
        return StereoOutput(left_rect=left_rect, right_rect=right_rect,
                            disparity=result.disparity, confidence=result.confidence,
                            depth=depth, cloud=cloud, timings=timings)
