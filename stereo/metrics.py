"""Accuracy of disparity and depth maps against ground truth.

Every figure is computed over the pixels where the ground truth is valid (finite, and positive for
depth), intersected with an optional mask. A pixel without an estimate (NaN) counts as an error in
the rate figures (bad-x, D1, δ<1.25) unless ``missing_as_error=False``, in which case the rates are
over the estimated pixels only. Mean errors (EPE, AbsRel, RMSE) are always averaged over the
estimated pixels; read them with ``density``, the percentage of valid-truth pixels that have an
estimate. Rates and density are percentages. Empty selections give NaN.

Depth errors grow with Z², so report them by distance (:func:`by_distance`), never only as one mean.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from itertools import pairwise

import numpy as np


@dataclass(frozen=True)
class DisparityMetrics:
    """epe: mean |d̂ − d|, px. bad_0_5 … bad_3: % with error > 0.5/1/2/3 px (Middlebury).
    d1: % with error > 3 px and > 5 % of d (KITTI). density: % with an estimate.
    count: valid-truth pixels evaluated."""

    epe: float
    bad_0_5: float
    bad_1: float
    bad_2: float
    bad_3: float
    d1: float
    density: float
    count: int

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(frozen=True)
class DepthMetrics:
    """abs_rel: mean |Ẑ − Z|/Z. rmse: √mean (Ẑ − Z)², m. delta_1_25: % with max(Ẑ/Z, Z/Ẑ) < 1.25.
    density: % with an estimate. count: valid-truth pixels evaluated."""

    abs_rel: float
    rmse: float
    delta_1_25: float
    density: float
    count: int

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


def _selection(estimate: np.ndarray, truth: np.ndarray, mask: np.ndarray | None,
               positive: bool) -> tuple[np.ndarray, np.ndarray, int]:
    """(estimates, truths) of the pixels that have both, and the number of valid-truth pixels."""
    est = np.asarray(estimate, np.float64)
    gt = np.asarray(truth, np.float64)
    if est.shape != gt.shape:
        raise ValueError(f"estimate {est.shape} and truth {gt.shape} differ in shape")
    valid = gt > 0 if positive else np.isfinite(gt)
    if mask is not None:
        valid &= mask
    have = valid & (est > 0 if positive else np.isfinite(est))
    return est[have], gt[have], int(np.count_nonzero(valid))


def _rate(hits: int, estimated: int, count: int, missing_as_error: bool,
          missing_fail: bool = True) -> float:
    """Percentage of ``hits`` among the evaluated pixels. With ``missing_as_error`` the pixels
    without an estimate are evaluated too: as hits when the rate counts failures
    (``missing_fail``), as non-hits when it counts successes."""
    total = count if missing_as_error else estimated
    if total == 0:
        return float("nan")
    missing = count - estimated if missing_as_error and missing_fail else 0
    return 100.0 * (hits + missing) / total


def _mean(values: np.ndarray) -> float:
    return float(values.mean()) if values.size else float("nan")


def disparity_metrics(estimate: np.ndarray, truth: np.ndarray, *,
                      mask: np.ndarray | None = None,
                      missing_as_error: bool = True) -> DisparityMetrics:
    """Disparity errors. estimate, truth: (H, W) px, NaN = invalid; mask: (H, W) bool."""
    est, gt, count = _selection(estimate, truth, mask, positive=False)
    err = np.abs(est - gt)
    n = err.size

    def rate(fail: np.ndarray) -> float:
        return _rate(int(np.count_nonzero(fail)), n, count, missing_as_error)

    return DisparityMetrics(
        epe=_mean(err), bad_0_5=rate(err > 0.5), bad_1=rate(err > 1.0), bad_2=rate(err > 2.0),
        bad_3=rate(err > 3.0), d1=rate((err > 3.0) & (err > 0.05 * np.abs(gt))),
        density=100.0 * n / count if count else float("nan"), count=count,
    )


def bad_pixels(estimate: np.ndarray, truth: np.ndarray, thresholds: Sequence[float], *,
               mask: np.ndarray | None = None, missing_as_error: bool = True) -> list[float]:
    """% of the valid-truth pixels (in ``mask``) whose error exceeds each threshold (px): the
    bad-x rates of :func:`disparity_metrics` at any thresholds (Middlebury's bad-4...)."""
    est, gt, count = _selection(estimate, truth, mask, positive=False)
    err = np.abs(est - gt)
    return [_rate(int(np.count_nonzero(err > t)), err.size, count, missing_as_error)
            for t in thresholds]


def depth_metrics(estimate: np.ndarray, truth: np.ndarray, *,
                  mask: np.ndarray | None = None,
                  missing_as_error: bool = True) -> DepthMetrics:
    """Depth errors. estimate, truth: (H, W) m, NaN (or ≤ 0) = invalid; mask: (H, W) bool."""
    est, gt, count = _selection(estimate, truth, mask, positive=True)
    n = est.size
    ratio = np.maximum(est / gt, gt / est)
    return DepthMetrics(
        abs_rel=_mean(np.abs(est - gt) / gt),
        rmse=float(np.sqrt(np.mean((est - gt) ** 2))) if n else float("nan"),
        delta_1_25=_rate(int(np.count_nonzero(ratio < 1.25)), n, count, missing_as_error,
                         missing_fail=False),
        density=100.0 * n / count if count else float("nan"), count=count,
    )


@dataclass(frozen=True)
class DistanceBin:
    """Metrics of the pixels whose true distance lies in [near, far), m."""

    near: float
    far: float
    metrics: DisparityMetrics | DepthMetrics

    def as_dict(self) -> dict[str, float]:
        return {"near": self.near, "far": self.far, **self.metrics.as_dict()}


def by_distance(metric: Callable[..., DisparityMetrics | DepthMetrics], estimate: np.ndarray,
                truth: np.ndarray, distance: np.ndarray, edges: Sequence[float], *,
                mask: np.ndarray | None = None,
                missing_as_error: bool = True) -> tuple[DistanceBin, ...]:
    """``metric`` (:func:`disparity_metrics` or :func:`depth_metrics`) per distance bin.

    distance: (H, W) true distance (z-depth), m, NaN where unknown; edges: increasing bin edges
    in m, e.g. ``(0.3, 1, 2, 4.5)`` gives three bins [0.3, 1), [1, 2), [2, 4.5).
    """
    edges = [float(e) for e in edges]
    if len(edges) < 2 or any(b <= a for a, b in pairwise(edges)):
        raise ValueError(f"bin edges must be at least two increasing values, got {edges}")
    dist = np.asarray(distance, np.float64)
    bins = []
    for near, far in pairwise(edges):
        inside = (dist >= near) & (dist < far)
        if mask is not None:
            inside &= mask
        bins.append(DistanceBin(near, far, metric(estimate, truth, mask=inside,
                                                  missing_as_error=missing_as_error)))
    return tuple(bins)
