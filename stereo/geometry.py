"""Stereo geometry: depth ↔ disparity, point clouds through Q, the depth-error model, distances.

All 3-D quantities are in metres in the OpenCV camera frame of the *rectified left* camera
(x right, y down, z forward). Disparity is float32 px with NaN = invalid; depth is z-depth (along
the optical axis), NaN where unknown.

Depth error model: a disparity error Δd (px) gives a depth error ΔZ = Z²·Δd / (f·B), so the
error grows with the square of the distance; :func:`depth_error` evaluates it and
:func:`measure_distance` propagates it to the distance between two points.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import cv2
import numpy as np

from stereo.errors import StereonavError
from stereo.matcher_config import DEFAULT_Z_RANGE

DEFAULT_DISPARITY_ERROR = 0.25
"""Default disparity uncertainty (1 σ) for the depth-error model, px: SGBM's typical sub-pixel
accuracy on textured surfaces."""


def depth_from_disparity(disparity: np.ndarray, focal: float, baseline: float) -> np.ndarray:
    """Z = f·B/d.

    disparity: any shape, px, NaN = invalid; focal: px; baseline: m.
    Returns float32 depth in m, NaN where the disparity is invalid or not positive.
    """
    d = np.asarray(disparity, dtype=np.float32)
    with np.errstate(divide="ignore", invalid="ignore"):
        depth = np.float32(focal * baseline) / d
    depth[~(d > 0)] = np.nan
    return depth


def disparity_from_depth(depth: np.ndarray, focal: float, baseline: float) -> np.ndarray:
    """d = f·B/Z, the inverse of :func:`depth_from_disparity` (NaN where Z is not positive)."""
    return depth_from_disparity(depth, focal, baseline)


def depth_error(depth, focal: float, baseline: float,
                disparity_error: float = DEFAULT_DISPARITY_ERROR):
    """Depth uncertainty ΔZ = Z²·Δd/(f·B), m, for depth Z (m, scalar or array) and a disparity
    error Δd (px)."""
    z = np.asarray(depth, dtype=np.float64)
    err = z * z * disparity_error / (focal * baseline)
    return float(err) if err.ndim == 0 else err


def reproject(disparity: np.ndarray, Q: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Every pixel's 3-D point through Q (``cv2.reprojectImageTo3D``).

    disparity: (H, W) float32 px, NaN = invalid; Q: (4, 4) from the rectification.
    Returns (H, W, 3) float32, m, rectified left camera frame; NaN where the disparity is NaN,
    ±inf where it is 0. ``out`` is an optional (H, W, 3) float32 buffer to write into.
    """
    return cv2.reprojectImageTo3D(disparity, Q, out)


@dataclass(frozen=True)
class PointCloud:
    """A coloured point cloud from one disparity map.

    points: (N, 3) float32, m, OpenCV camera frame of the rectified left camera.
    colors: (N, 3) uint8 RGB (grey replicated when no colour image was given).
    pixels: (N, 2) int32 (u, v), the rectified left-image pixel each point came from.
    """

    points: np.ndarray
    colors: np.ndarray
    pixels: np.ndarray

    def __len__(self) -> int:
        return int(self.points.shape[0])


@functools.lru_cache(maxsize=8)
def _pixel_grid(height: int, width: int) -> np.ndarray:
    """(H, W, 2) int32 (u, v) of every pixel, read-only, built once per size."""
    v, u = np.mgrid[0:height, 0:width].astype(np.int32)
    grid = np.stack((u, v), axis=-1)
    grid.flags.writeable = False
    return grid


def _select(values: np.ndarray, mask: np.ndarray, channels: int) -> np.ndarray:
    """values[mask] for an (H, W, C) array, as (N, C): rows gathered as single items (fast)."""
    flat = np.ascontiguousarray(values).reshape(-1)
    rows = flat.view(np.dtype((np.void, values.itemsize * channels)))[mask.reshape(-1)]
    return rows.view(values.dtype).reshape(-1, channels)


def cloud_from_points(points_cam: np.ndarray, colors: np.ndarray | None = None, *,
                      z_range: tuple[float, float] = DEFAULT_Z_RANGE,
                      mask: np.ndarray | None = None) -> PointCloud:
    """Select the valid points of a reprojected image.

    points_cam: (H, W, 3) float32, m (from :func:`reproject`).
    colors: (H, W, 3) uint8 RGB or (H, W) uint8 grey, pixel-aligned; None gives white.
    z_range: (near, far) in m; points with z outside it (or not finite) are dropped.
    mask: optional (H, W) bool of pixels to consider.
    """
    h, w = points_cam.shape[:2]
    z = points_cam[..., 2]
    keep = (z >= z_range[0]) & (z <= z_range[1])
    if mask is not None:
        keep &= mask
    if colors is None:
        colors = np.full((h, w, 3), 255, np.uint8)
    elif colors.ndim == 2:
        colors = cv2.cvtColor(colors, cv2.COLOR_GRAY2RGB)
    if colors.shape[:2] != (h, w):
        raise ValueError(f"colors are {colors.shape[:2]} but points are {(h, w)}")
    return PointCloud(
        points=_select(points_cam.astype(np.float32, copy=False), keep, 3),
        colors=_select(colors, keep, 3),
        pixels=_select(_pixel_grid(h, w), keep, 2),
    )


def point_cloud(disparity: np.ndarray, Q: np.ndarray, colors: np.ndarray | None = None, *,
                z_range: tuple[float, float] = DEFAULT_Z_RANGE,
                mask: np.ndarray | None = None) -> PointCloud:
    """Point cloud of a disparity map through Q, limited to ``z_range`` (m).

    disparity: (H, W) float32 px, NaN = invalid; Q: (4, 4); colors/mask as in
    :func:`cloud_from_points`.
    """
    return cloud_from_points(reproject(disparity, Q), colors, z_range=z_range, mask=mask)


def depth_from_points(points_cam: np.ndarray) -> np.ndarray:
    """(H, W) float32 z-depth, m, of a reprojected image; NaN where not finite and positive."""
    depth = np.array(points_cam[..., 2], dtype=np.float32)
    depth[~((depth > 0) & np.isfinite(depth))] = np.nan
    return depth


@dataclass(frozen=True)
class Distance:
    """The distance between the 3-D points of two left-image pixels.

    pixel_a, pixel_b: (u, v) px in the rectified left image.
    disparity_a, disparity_b: px, the disparities used.
    point_a, point_b: (3,) float64, m, rectified left camera frame.
    distance: m. sigma: m, 1 σ from the depth-error model for ``disparity_error`` px.
    """

    pixel_a: tuple[int, int]
    pixel_b: tuple[int, int]
    disparity_a: float
    disparity_b: float
    point_a: np.ndarray
    point_b: np.ndarray
    distance: float
    sigma: float
    disparity_error: float


def _pixel(pixel: tuple[float, float]) -> tuple[int, int]:
    """(u, v) rounded to the nearest pixel; a NaN or infinite coordinate is a StereonavError."""
    u, v = (float(c) for c in pixel)
    if not (math.isfinite(u) and math.isfinite(v)):
        raise StereonavError(f"pixel ({u:g}, {v:g}) is not a finite position")
    return round(u), round(v)


def disparity_at(disparity: np.ndarray, pixel: tuple[float, float], radius: int = 2) -> float:
    """Median of the valid disparities in the (2·radius+1)² window around ``pixel`` (u, v), px.

    Raises :class:`StereonavError` naming the pixel when it is outside the image or no valid
    disparity lies around it.
    """
    h, w = disparity.shape
    u, v = _pixel(pixel)
    if not (0 <= u < w and 0 <= v < h):
        raise StereonavError(f"pixel ({u}, {v}) is outside the {w}x{h} px image")
    window = disparity[max(0, v - radius):v + radius + 1, max(0, u - radius):u + radius + 1]
    valid = window[np.isfinite(window)]
    if valid.size == 0:
        raise StereonavError(
            f"pixel ({u}, {v}) has no valid disparity within {radius} px "
            "(untextured, occluded or out of range): pick another point"
        )
    return float(np.median(valid))


def measure_distance(disparity: np.ndarray, Q: np.ndarray, pixel_a: tuple[float, float],
                     pixel_b: tuple[float, float], *,
                     disparity_error: float = DEFAULT_DISPARITY_ERROR,
                     radius: int = 2) -> Distance:
    """3-D distance between two pixels of the rectified left image, with its uncertainty.

    Each pixel's disparity is the median in a small window (:func:`disparity_at`). Each point
    P = Q·(u, v, d, 1) moves along its viewing ray when d changes, dP/dd = −P·Q₃₂/(Q₃₂·d + Q₃₃)
    (for Z that is the depth-error model ΔZ = Z²·Δd/(f·B)); the two disparity errors, independent
    with σ = ``disparity_error`` px, are propagated to the distance to first order.
    """
    Q = np.asarray(Q, np.float64)
    pa, pb = _pixel(pixel_a), _pixel(pixel_b)
    da, db = disparity_at(disparity, pa, radius), disparity_at(disparity, pb, radius)
    uvd = np.array([[pa[0], pa[1], da, 1.0], [pb[0], pb[1], db, 1.0]])
    hom = uvd @ Q.T
    points = hom[:, :3] / hom[:, 3:]
    if not (points[:, 2] > 0).all():
        raise StereonavError("a measured point lies behind the camera: check the calibration "
                             "(left and right swapped?)")
    dpoint = -points * (Q[3, 2] / hom[:, 3])[:, None]  # dP/dd of each point
    diff = points[0] - points[1]
    dist = float(np.linalg.norm(diff))
    if dist > 0:
        grad = np.array([diff @ dpoint[0], -(diff @ dpoint[1])]) / dist
    else:
        grad = np.linalg.norm(dpoint, axis=1)
    sigma = float(np.linalg.norm(grad) * disparity_error)
    return Distance(pixel_a=pa, pixel_b=pb, disparity_a=da, disparity_b=db,
                    point_a=points[0], point_b=points[1], distance=dist, sigma=sigma,
                    disparity_error=float(disparity_error))
