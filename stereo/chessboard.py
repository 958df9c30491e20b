"""Chessboard calibration targets: board geometry and corner detection.

A board is described by its pattern of INNER corners, ``(cols, rows)`` — the points where four
squares meet, so a board of 10 x 7 squares has a 9 x 6 pattern — and the side of one square in
metres. Corners are returned row by row, ``cols`` per row, in the order of :func:`board_points`.
"""

from __future__ import annotations

import cv2
import numpy as np

from stereo.errors import ConfigError

#: Refinement of classic detections (cornerSubPix): iterations and the step that stops them, px.
_SUBPIX_CRITERIA = (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 50, 1e-3)


def check_pattern(pattern: tuple[int, int]) -> tuple[int, int]:
    """Validate an inner-corner pattern ``(cols, rows)``; returns it as ints.

    Both counts must be >= 3, and they must differ: a square pattern has no unique first corner,
    so left and right detections could be numbered in different orders.
    """
    cols, rows = (int(n) for n in pattern)
    if cols < 3 or rows < 3:
        raise ConfigError(f"pattern {cols}x{rows}: need at least 3x3 inner corners "
                          "(count the corners where four squares meet, not the squares)")
    if cols == rows:
        raise ConfigError(f"pattern {cols}x{rows}: a square pattern of inner corners is "
                          "ambiguous; use a board whose inner-corner counts differ (e.g. 9x6)")
    return cols, rows


def board_image(pattern: tuple[int, int], square_px: int, border_squares: float = 1.0
                ) -> np.ndarray:
    """The printed board of ``pattern`` = (cols, rows) INNER corners ((cols+1) x (rows+1)
    squares of ``square_px`` px) with a white border ``border_squares`` squares wide, as (H, W)
    uint8 (0 black, 255 white): the simulator's calibration target texture and the fake
    camera's board.

    The top-left square is black; inner corner (i, j) (column i, row j) is at pixel position
    ``(border + (i + 1) * square_px, border + (j + 1) * square_px)`` (x right, y down, pixel
    edges at integers) with ``border = round(border_squares * square_px)``.
    """
    cols, rows = pattern
    square_texels = int(square_px)
    border = round(border_squares * square_texels)
    w = (cols + 1) * square_texels + 2 * border
    h = (rows + 1) * square_texels + 2 * border
    yy, xx = np.mgrid[0:h, 0:w]
    sq_y = (yy - border) // square_texels
    sq_x = (xx - border) // square_texels
    inside = (sq_x >= 0) & (sq_x <= cols) & (sq_y >= 0) & (sq_y <= rows)
    black = inside & ((sq_x + sq_y) % 2 == 0)
    return np.where(black, 0, 255).astype(np.uint8)


def board_points(pattern: tuple[int, int], square: float) -> np.ndarray:
    """Inner corners in the board frame: (cols*rows, 3) float32, m, z = 0, row by row."""
    cols, rows = pattern
    grid = np.mgrid[0:cols, 0:rows].T.reshape(-1, 2)
    return np.c_[grid * float(square), np.zeros(len(grid))].astype(np.float32)


def find_corners(gray: np.ndarray, pattern: tuple[int, int]) -> np.ndarray | None:
    """Detect the inner corners of a chessboard in a grayscale uint8 image.

    Tries ``findChessboardCornersSB`` first (the more robust detector), then the classic
    ``findChessboardCorners``; either detection is refined with ``cornerSubPix`` in a window of
    about a third of the corner spacing (on rendered boards with known corners this gives 0.05 px
    RMS where SB's own estimate is off by 0.1-0.25 px under perspective).
    Returns (cols*rows, 2) float32 px, or None if the board is not found.
    """
    found, corners = cv2.findChessboardCornersSB(gray, pattern, flags=cv2.CALIB_CB_NORMALIZE_IMAGE)
    if not found:
        found, corners = cv2.findChessboardCorners(
            gray, pattern, flags=cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE)
        if not found:
            return None
    grid = corners.reshape(-1, pattern[0], 2)
    spacing = min(np.linalg.norm(np.diff(grid, axis=1), axis=2).min(),
                  np.linalg.norm(np.diff(grid, axis=0), axis=2).min())
    half = int(np.clip(round(0.3 * spacing), 2, 8))
    corners = cv2.cornerSubPix(gray, corners.reshape(-1, 1, 2).astype(np.float32),
                               (half, half), (-1, -1), _SUBPIX_CRITERIA)
    return corners.reshape(-1, 2)


def match_orientation(corners_left: np.ndarray, corners_right: np.ndarray) -> np.ndarray:
    """The right detection numbered like the left one.

    Detectors may number a board from either end (a 180° turn of the grid). In a stereo pair the
    left-to-right shift of every corner is nearly the same, so the numbering (as given or
    reversed) with the smaller spread of shifts is the consistent one.
    """
    spread = [np.var(c - corners_left, axis=0).sum() for c in (corners_right,
                                                                 corners_right[::-1])]
    return corners_right if spread[0] <= spread[1] else corners_right[::-1].copy()
