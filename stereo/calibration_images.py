"""Finding and reading the image pairs of a calibration session.

Two layouts are accepted (the first wins when both exist):

- ``DIR/left/NAME`` and ``DIR/right/NAME``: pairs are the file names present in both folders;
- ``DIR/leftKEY`` and ``DIR/rightKEY`` (e.g. ``left_01.png`` / ``right_01.png``; the prefix in
  any case), named ``KEY`` without its leading separator (``01.png``).

A name found on one side only is not an error by itself: it is reported as unusable.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stereo.errors import InputFileError
from stereo.io import read_gray_image

IMAGE_SUFFIXES = frozenset({".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm"})


@dataclass(frozen=True)
class ImagePair:
    """One stereo view: ``name`` identifies it in reports (the shared file name or key)."""

    name: str
    left: Path
    right: Path


@dataclass(frozen=True)
class PairDiscovery:
    """The pairs of a folder, in natural name order, and files that have no partner."""

    pairs: tuple[ImagePair, ...]
    unmatched: tuple[tuple[Path, str], ...]  # (file, why it cannot be used)


def natural_key(name: str) -> list:
    """Sort key of file names in natural order (frame2 before frame10)."""
    return [int(t) if t.isdigit() else t.lower() for t in re.split(r"(\d+)", name)]


def _images(folder: Path) -> list[Path]:
    return [p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES]


def _match(left: dict[str, Path], right: dict[str, Path]) -> PairDiscovery:
    names = sorted(left.keys() & right.keys(), key=natural_key)
    unmatched = [(p, "no right image of the same name") for k, p in left.items() if k not in right]
    unmatched += [(p, "no left image of the same name") for k, p in right.items() if k not in left]
    return PairDiscovery(tuple(ImagePair(n, left[n], right[n]) for n in names),
                         tuple(sorted(unmatched, key=lambda u: natural_key(u[0].name))))


def find_pairs(folder: str | os.PathLike[str]) -> PairDiscovery:
    """The stereo pairs of a calibration folder (see the module docstring for the layouts).

    Raises :class:`InputFileError` when the folder is missing or holds no pair at all.
    """
    root = Path(folder)
    if not root.is_dir():
        raise InputFileError(f"{root}: calibration folder not found"
                             if not root.exists() else f"{root}: not a folder")
    if (root / "left").is_dir() and (root / "right").is_dir():
        found = _match({p.name: p for p in _images(root / "left")},
                       {p.name: p for p in _images(root / "right")})
    else:
        sides: dict[str, dict[str, Path]] = {"left": {}, "right": {}}
        for p in _images(root):
            m = re.match(r"(left|right)(.*)$", p.name, re.IGNORECASE)
            if m:
                sides[m.group(1).lower()][m.group(2).lstrip("_-. ") or p.name] = p
        found = _match(sides["left"], sides["right"])
    if not found.pairs:
        raise InputFileError(
            f"{root}: no stereo pairs found (expected left/ and right/ folders with images of "
            f"the same names, or left*/right* image files; {len(found.unmatched)} unpaired)")
    return found


def read_gray(path: Path) -> np.ndarray:
    """A grayscale uint8 image; unreadable, undecodable or damaged files (a truncated JPEG:
    :func:`stereo.io.decode_image`) raise :class:`InputFileError` naming them."""
    return read_gray_image(path)
