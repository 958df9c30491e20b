"""Finding and reading the image pairs of a calibration session.

Two layouts are accepted (the first wins when both exist):

- ``DIR/left/NAME`` and ``DIR/right/NAME``: pairs are the file names present in both folders,
  or names that differ only by the side word (``left/left01.jpg`` with ``right/right01.jpg``,
  the naming of OpenCV's sample data);
- files in ``DIR`` whose names carry the side word (``left_01.png`` / ``right_01.png``,
  ``img_L_3.png`` / ``img_R_3.png``; any case), named without it (``01.png``, ``img_3.png``).

The side word is ``left`` or ``right`` anywhere in the name, or ``L`` / ``R`` standing alone
between non-letters (``img_L_3``, ``L01``). A name found on one side only is not an error by
itself: it is reported as unusable. :attr:`PairDiscovery.how` says how the files were paired;
``swap=True`` takes the left images from the right side and the other way round (a set whose
cameras were labelled the wrong way round).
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
    """The pairs of a folder, in natural name order, files that have no partner, and how the
    files were paired (``"left/left01.jpg with right/right01.jpg (names that differ only by
    the side word)"``)."""

    pairs: tuple[ImagePair, ...]
    unmatched: tuple[tuple[Path, str], ...]  # (file, why it cannot be used)
    how: str = ""


#: The side word of a file name: ``left``/``right`` anywhere, or ``L``/``R`` between non-letters.
SIDE_WORD = re.compile(r"(?P<word>left|right)|(?<![a-z])(?P<letter>[lr])(?![a-z])",
                       re.IGNORECASE)


def natural_key(name: str) -> list:
    """Sort key of file names in natural order (frame2 before frame10)."""
    return [int(t) if t.isdigit() else t.lower() for t in re.split(r"(\d+)", name)]


def _images(folder: Path) -> list[Path]:
    return [p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES]


def side_of(name: str) -> tuple[str, str] | None:
    """(side, name without the side word) of a file name carrying one (:data:`SIDE_WORD`;
    ``left`` and ``right`` before a lone letter), else None: ``img_L_3.png`` → ``("left",
    "img_3.png")``, ``left01.jpg`` → ``("left", "01.jpg")``, ``left.png`` → ``("left",
    "view.png")``."""
    stem, suffix = os.path.splitext(name)
    found = list(SIDE_WORD.finditer(stem))
    m = next((f for f in found if f.group("word")), found[0] if found else None)
    if m is None:
        return None
    side = "left" if m.group(0)[0].lower() == "l" else "right"
    before, after = stem[:m.start()].rstrip("_-. "), stem[m.end():].lstrip("_-. ")
    joint = stem[len(before):m.start()] or stem[m.end():len(stem) - len(after)]
    rest = before + (joint if before and after else "") + after
    return side, (rest or "view") + suffix


def _match(left: dict[str, Path], right: dict[str, Path]) -> tuple[list[ImagePair], list]:
    names = sorted(left.keys() & right.keys(), key=natural_key)
    unmatched = [(p, "no right image of the same name") for k, p in left.items() if k not in right]
    unmatched += [(p, "no left image of the same name") for k, p in right.items() if k not in left]
    return [ImagePair(n, left[n], right[n]) for n in names], unmatched


def _by_side_word(files: list[Path], only: str | None = None) -> dict[str, dict[str, Path]]:
    """{side: {name without the side word: file}} of the files whose name carries one (of side
    ``only`` when given: the others keep their whole name, under that side)."""
    sides: dict[str, dict[str, Path]] = {"left": {}, "right": {}}
    for p in files:
        found = side_of(p.name)
        if only is not None:
            sides[only][found[1] if found and found[0] == only else p.name] = p
        elif found:
            sides[found[0]][found[1]] = p
    return sides


def find_pairs(folder: str | os.PathLike[str], *, swap: bool = False) -> PairDiscovery:
    """The stereo pairs of a calibration folder (see the module docstring for the layouts);
    ``swap``: left images from the right side and right images from the left.

    Raises :class:`InputFileError` when the folder is missing or holds no pair at all.
    """
    root = Path(folder)
    if not root.is_dir():
        raise InputFileError(f"{root}: calibration folder not found"
                             if not root.exists() else f"{root}: not a folder")
    order = ("right", "left") if swap else ("left", "right")  # (side taken as left, as right)
    if (root / "left").is_dir() and (root / "right").is_dir():
        files = [_images(root / side) for side in order]
        pairs, unmatched = _match(*({p.name: p for p in f} for f in files))
        rule = "equal names"
        if not pairs:
            pairs, unmatched = _match(*(_by_side_word(f, side)[side]
                                        for f, side in zip(files, order, strict=True)))
            rule = "names that differ only by the side word"
        where = [f"{side}/" for side in order]
    else:
        sides = _by_side_word(_images(root))
        pairs, unmatched = _match(*(sides[side] for side in order))
        rule, where = "the side word in the names", ["", ""]
    if not pairs:
        raise InputFileError(
            f"{root}: no stereo pairs found (expected left/ and right/ folders with images of "
            "the same names or of names that differ only by the side word, or image files "
            f"named with left/right or L/R; {len(unmatched)} unpaired)")
    first = pairs[0]
    how = (f"paired {len(pairs)} view{'s' * (len(pairs) != 1)} by {rule}: left "
           f"{where[0]}{first.left.name} with right {where[1]}{first.right.name}"
           + (" (--swap: the left camera's images are the ones labelled right)" if swap else ""))
    return PairDiscovery(tuple(pairs), tuple(sorted(unmatched, key=lambda u: natural_key(
        u[0].name))), how)


def read_gray(path: Path) -> np.ndarray:
    """A grayscale uint8 image; unreadable, undecodable or damaged files (a truncated JPEG:
    :func:`stereo.io.decode_image`) raise :class:`InputFileError` naming them."""
    return read_gray_image(path)
