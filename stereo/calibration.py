"""Stereo calibration from chessboard views.

Steps: detect the board in every pair (:mod:`stereo.chessboard`), calibrate each camera alone,
then ``stereoCalibrate`` twice — intrinsics fixed, and intrinsics refined in the stereo step —
and keep the variant with the lower rectified epipolar error (|y_left - y_right| of matched
corners after rectification; fixing intrinsics can leave a large vertical residual). Views whose
reprojection error is far above the others are dropped and everything is calibrated again.

Entry points: :func:`calibrate_stereo_folder` (a folder of image pairs) and
:func:`calibrate_stereo` (corners already detected).
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from stereo.calibration_images import ImagePair, find_pairs, read_gray
from stereo.calibration_report import (
    CalibrationReport,
    StereoVariant,
    ViewError,
    coverage,
    coverage_warnings,
    format_report,
    view_parameters,
)
from stereo.chessboard import board_points, check_pattern, find_corners, match_orientation
from stereo.errors import CalibrationError, ConfigError, ImageSizeError
from stereo.stereo_calibration import StereoCalibration, calibration_problems

logger = logging.getLogger(__name__)

#: Fewest usable pairs a calibration accepts.
MIN_PAIRS = 5
#: A view is an outlier when one of its errors exceeds this multiple of the median of all views
#: (and :data:`OUTLIER_FLOOR_PX`): motion blur, a moved board, a wrong detection.
OUTLIER_FACTOR = 3.0
OUTLIER_FLOOR_PX = 0.5
#: At most this many rounds of rejection and re-calibration.
MAX_REJECTION_ROUNDS = 3
#: Sanity check: rectified rows of matched corners must agree within this on average, px.
EPIPOLAR_LIMIT_PX = 0.5
#: Fewer pairs than this calibrate, with a warning that more would be steadier.
RECOMMENDED_PAIRS = 10

_STEREO_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-9)
_UNDISTORT_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-12)
VARIANTS = (("fixed intrinsics", cv2.CALIB_FIX_INTRINSIC),
            ("refined intrinsics", cv2.CALIB_USE_INTRINSIC_GUESS))


@dataclass(frozen=True)
class CalibrationResult:
    """A calibration and the report that says how far to trust it."""

    calibration: StereoCalibration
    report: CalibrationReport

    def format(self) -> str:
        """The quality report as text (per-view table, rejections, coverage bars, warnings)."""
        return format_report(self.report)

    def check(self) -> None:
        """Raise :class:`CalibrationError` naming every failed sanity check (report.problems)."""
        if self.report.problems:
            raise CalibrationError("calibration fails sanity checks: "
                                   + "; ".join(self.report.problems))


def rectified_row_errors(calib: StereoCalibration, corners_left: Sequence[np.ndarray],
                         corners_right: Sequence[np.ndarray]) -> np.ndarray:
    """|y_left - y_right| of matched corners after rectification: (total corners,) px."""
    pts = [np.concatenate(c).reshape(-1, 1, 2).astype(np.float64)
           for c in (corners_left, corners_right)]
    y = [cv2.undistortPoints(p, K, D, R=R, P=P, criteria=_UNDISTORT_CRITERIA)[:, 0, 1]
         for p, K, D, R, P in ((pts[0], calib.K1, calib.D1, calib.R1, calib.P1),
                               (pts[1], calib.K2, calib.D2, calib.R2, calib.P2))]
    return np.abs(y[0] - y[1])


@dataclass(frozen=True)
class _Round:
    """One calibration of a set of views: both stereo variants, per-view errors (n, 3)."""

    calibration: StereoCalibration
    variants: tuple[StereoVariant, ...]
    rms: tuple[float, float, float]
    errors: np.ndarray
    epipolar: np.ndarray


def _calibrate_once(obj: list[np.ndarray], left: list[np.ndarray], right: list[np.ndarray],
                    image_size: tuple[int, int]) -> _Round:
    try:
        return _calibrate_views(obj, left, right, image_size)
    except cv2.error as exc:
        detail = str(exc).strip().splitlines()[-1].split(" error: ")[-1]
        raise CalibrationError(
            f"OpenCV could not calibrate these {len(obj)} views ({detail}): they may be too "
            "alike; add views with the board at other positions, distances and tilts") from None


def _calibrate_views(obj: list[np.ndarray], left: list[np.ndarray], right: list[np.ndarray],
                     image_size: tuple[int, int]) -> _Round:
    mono = [cv2.calibrateCameraExtended(obj, pts, image_size, None, None)
            for pts in (left, right)]
    (rms_l, K1, D1, *_, err_l), (rms_r, K2, D2, *_, err_r) = mono
    candidates = []
    for name, flags in VARIANTS:
        rms, k1, d1, k2, d2, R, T, *_, per_view = cv2.stereoCalibrateExtended(
            obj, left, right, K1.copy(), D1.copy(), K2.copy(), D2.copy(), image_size,
            np.eye(3), np.zeros((3, 1)), flags=flags, criteria=_STEREO_CRITERIA)
        calib = StereoCalibration.from_rig(image_size, k1, d1, k2, d2, R, T,
                                           rms=(rms_l, rms_r, rms))
        epi = rectified_row_errors(calib, left, right)
        candidates.append((name, rms, calib, epi, per_view))
    best = min(range(len(candidates)), key=lambda i: candidates[i][3].mean())
    variants = tuple(StereoVariant(name, float(rms), float(epi.mean()),
                                   float(np.percentile(epi, 95)), calib.baseline, i == best)
                     for i, (name, rms, calib, epi, _) in enumerate(candidates))
    _, rms, calib, epi, per_view = candidates[best]
    stereo = np.sqrt((np.asarray(per_view).reshape(-1, 2) ** 2).mean(axis=1))
    errors = np.c_[np.ravel(err_l), np.ravel(err_r), stereo]
    return _Round(calib, variants, (float(rms_l), float(rms_r), float(rms)), errors, epi)


def _outliers(errors: np.ndarray) -> dict[int, str]:
    """Views whose error exceeds OUTLIER_FACTOR x the median of its column: index -> reason."""
    median = np.median(errors, axis=0)
    limit = np.maximum(OUTLIER_FACTOR * median, OUTLIER_FLOOR_PX)
    ratio = errors / limit
    reasons = {}
    for i in np.flatnonzero((ratio > 1).any(axis=1)):
        c = int(np.argmax(ratio[i]))
        what = ("left", "right", "stereo")[c]
        reasons[int(i)] = (f"{what} reprojection error {errors[i, c]:.3f} px > {limit[c]:.3f} px "
                           f"({OUTLIER_FACTOR:g} x the median {median[c]:.3f} px, at least "
                           f"{OUTLIER_FLOOR_PX:g} px)")
    return reasons


def calibrate_stereo(
    names: Sequence[str], corners_left: Sequence[np.ndarray], corners_right: Sequence[np.ndarray],
    image_size: tuple[int, int], pattern: tuple[int, int], square: float, *,
    unusable: Sequence[tuple[str, str]] = (),
) -> CalibrationResult:
    """Calibrate a rig from detected corners of the same board in each pair.

    names: one per pair, for the report. corners_*: (cols*rows, 2) px per pair, numbered as
    :func:`stereo.chessboard.board_points` (the right numbering is matched to the left one).
    image_size: (w, h) px. pattern: inner corners (cols, rows). square: side of a square, m.
    unusable: (file, reason) of images that gave no pair, for the report and the error below.

    Raises :class:`CalibrationError` with fewer than :data:`MIN_PAIRS` pairs, listing ``unusable``.
    """
    pattern = check_pattern(pattern)
    if not square > 0:
        raise ConfigError(f"square size must be > 0 m, got {square!r}")
    n_corners = pattern[0] * pattern[1]
    if not len(names) == len(corners_left) == len(corners_right):
        raise ValueError("names, corners_left and corners_right must have the same length")
    for name, cl, cr in zip(names, corners_left, corners_right, strict=True):
        if np.shape(cl) != (n_corners, 2) or np.shape(cr) != (n_corners, 2):
            raise ValueError(f"{name}: expected ({n_corners}, 2) corners per image, got "
                             f"{np.shape(cl)} and {np.shape(cr)}")
    if len(names) < MIN_PAIRS:
        listing = "; ".join(f"{path}: {why}" for path, why in unusable) or "no unusable files"
        raise CalibrationError(f"only {len(names)} usable chessboard pairs (at least {MIN_PAIRS} "
                               f"needed, {pattern[0]}x{pattern[1]} inner corners). Unusable: "
                               f"{listing}")
    left = [np.asarray(c, np.float32).reshape(-1, 1, 2) for c in corners_left]
    right = [match_orientation(np.asarray(cl, np.float32).reshape(-1, 2),
                               np.asarray(cr, np.float32).reshape(-1, 2)).reshape(-1, 1, 2)
             for cl, cr in zip(corners_left, corners_right, strict=True)]
    obj = board_points(pattern, square).reshape(-1, 1, 3)

    active = list(range(len(names)))
    rejected: dict[int, tuple[str, np.ndarray]] = {}
    warnings: list[str] = []
    for round_no in range(MAX_REJECTION_ROUNDS + 1):
        result = _calibrate_once([obj] * len(active), [left[i] for i in active],
                                 [right[i] for i in active], image_size)
        outliers = _outliers(result.errors)
        if not outliers:
            break
        too_few = len(active) - len(outliers) < MIN_PAIRS
        if too_few or round_no == MAX_REJECTION_ROUNDS:
            why = (f"dropping them would leave fewer than {MIN_PAIRS} pairs" if too_few
                   else f"after {MAX_REJECTION_ROUNDS} rounds of rejection")
            kept = ", ".join(names[active[i]] for i in sorted(outliers))
            warnings.append(f"views with large errors kept ({why}): {kept}")
            break
        for i, why in outliers.items():
            rejected[active[i]] = (why, result.errors[i])
            logger.info("rejecting %s: %s", names[active[i]], why)
        active = [a for i, a in enumerate(active) if i not in outliers]

    errors = {a: result.errors[i] for i, a in enumerate(active)}
    views = tuple(ViewError(names[j], *(float(e) for e in (errors[j] if j in errors
                                                           else rejected[j][1])),
                            rejected=rejected[j][0] if j in rejected else "")
                  for j in range(len(names)))
    calib = result.calibration
    cov = [coverage(np.array([view_parameters(c[i].reshape(-1, 2), pattern, image_size)
                              for i in active])) for c in (left, right)]
    problems = calibration_problems(calib)
    if not result.epipolar.mean() <= EPIPOLAR_LIMIT_PX:
        problems.append(f"rectified-rows: matched corners differ by {result.epipolar.mean():.3f}"
                        f" px on average (> {EPIPOLAR_LIMIT_PX:g} px) after rectification")
    if len(active) < RECOMMENDED_PAIRS:
        warnings.append(f"only {len(active)} pairs used: {RECOMMENDED_PAIRS} to 30 well spread "
                        "views give a steadier calibration")
    warnings += coverage_warnings({"left": cov[0], "right": cov[1]})
    report = CalibrationReport(
        image_size=(int(image_size[0]), int(image_size[1])), pattern=pattern,
        square_m=float(square), rms_left_px=result.rms[0], rms_right_px=result.rms[1],
        rms_stereo_px=result.rms[2], views=views, unusable=tuple(unusable),
        variants=result.variants, epipolar_mean_px=float(result.epipolar.mean()),
        epipolar_p95_px=float(np.percentile(result.epipolar, 95)), baseline_m=calib.baseline,
        coverage_left=cov[0], coverage_right=cov[1], problems=tuple(problems),
        warnings=tuple(warnings))
    return CalibrationResult(calib, report)


def _detect_pair(pair: ImagePair, pattern: tuple[int, int]):
    """((w, h) left, (w, h) right, corners left or None, corners right or None)."""
    gray = [read_gray(pair.left), read_gray(pair.right)]
    return (*((g.shape[1], g.shape[0]) for g in gray), *(find_corners(g, pattern) for g in gray))


def calibrate_stereo_folder(
    folder: str | os.PathLike[str], pattern: tuple[int, int], square: float, *,
    progress: Callable[[Iterable, int], Iterable] | None = None, swap: bool = False,
) -> CalibrationResult:
    """Calibrate a rig from the chessboard pairs of ``folder`` (layouts: stereo.calibration_images).

    pattern: INNER corners (cols, rows), e.g. (9, 6) for a board of 10 x 7 squares.
    square: side of one square, m. progress: wraps the iterable of detections with its length,
    e.g. ``functools.partial(stereo.cli.common.progress, desc="chessboards")``. swap: the
    images labelled right are the left camera's (:func:`~stereo.calibration_images.find_pairs`).
    Raises InputFileError (missing folder, unreadable image), ImageSizeError (sizes differ) and
    CalibrationError (board found in no pair, or in fewer than MIN_PAIRS, listing every file).
    """
    pattern = check_pattern(pattern)
    found = find_pairs(folder, swap=swap)
    unusable = [(str(p), why) for p, why in found.unmatched]
    names, corners_left, corners_right = [], [], []
    first: tuple[Path, tuple[int, int]] | None = None
    any_board = False
    pool = ThreadPoolExecutor(max_workers=os.cpu_count() or 1)
    try:
        detections: Iterable = pool.map(lambda p: _detect_pair(p, pattern), found.pairs)
        if progress is not None:
            detections = progress(detections, len(found.pairs))
        for pair, (size_l, size_r, cl, cr) in zip(found.pairs, detections, strict=True):
            for path, size, c in ((pair.left, size_l, cl), (pair.right, size_r, cr)):
                first = first or (path, size)
                if size != first[1]:
                    raise ImageSizeError(
                        f"{path}: image is {size[0]}x{size[1]} px but {first[0]} is "
                        f"{first[1][0]}x{first[1][1]} px (all calibration images must have "
                        "the same size)")
                any_board = any_board or c is not None
                if c is None:
                    unusable.append((str(path), f"chessboard ({pattern[0]}x{pattern[1]} inner "
                                                "corners) not found"))
            if cl is not None and cr is not None:
                names.append(pair.name)
                corners_left.append(cl)
                corners_right.append(cr)
    finally:
        pool.shutdown(cancel_futures=True)
    if not any_board:
        raise CalibrationError(
            f"{folder}: chessboard with {pattern[0]}x{pattern[1]} inner corners found in none of "
            f"the {len(found.pairs)} pair{'s' * (len(found.pairs) != 1)} (the pattern counts "
            "INNER corners, cols x rows: a board of 10 x 7 squares is 9x6)")
    return calibrate_stereo(names, corners_left, corners_right, first[1], pattern, square,
                            unusable=unusable)
