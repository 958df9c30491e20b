"""Small helpers shared by the command modules: tables, progress bars, and the argparse types
that give every numeric argument its range (counts, seeds, finite and positive numbers, pairs)."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import TypeVar

T = TypeVar("T")


def format_table(headers: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    """A plain-text table; floats are shown with 4 significant digits, numbers right-aligned
    and text left-aligned."""

    def cell(v: object) -> str:
        if isinstance(v, float):
            return f"{v:.4g}"
        return str(v)

    rows_list = [list(row) for row in rows]
    body = [[cell(v) for v in row] for row in rows_list]
    widths = [max(len(h), *(len(r[i]) for r in body)) if body else len(h)
              for i, h in enumerate(headers)]
    line = "  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)).rstrip()
    sep = "  ".join("-" * w for w in widths)
    numeric = [[isinstance(v, int | float) for v in row] for row in rows_list]
    out = [line, sep] + ["  ".join(c.rjust(w) if num else c.ljust(w)
                                   for c, w, num in zip(r, widths, nums, strict=True)).rstrip()
                         for r, nums in zip(body, numeric, strict=True)]
    return "\n".join(out)


def progress(items: Iterable[T], total: int | None = None, desc: str = "") -> Iterator[T]:
    """Wrap an iterable with a progress bar on stderr (hidden when stderr is not a terminal)."""
    from tqdm import tqdm

    yield from tqdm(items, total=total, desc=desc, file=sys.stderr, leave=False,
                    disable=not sys.stderr.isatty())


# -- argparse types: every numeric argument has a range --------------------------------------
# A value outside it is argparse's one-line error naming the option:
# ``stereonav episode: error: argument --max-steps: expected a whole number >= 1, got '-5'``.

def _whole(text: str, low: int) -> int:
    try:
        value = int(text)
    except ValueError:
        value = None
    if value is None or value < low:
        raise argparse.ArgumentTypeError(f"expected a whole number >= {low}, got {text!r}")
    return value


def positive_int(text: str) -> int:
    """argparse type: a whole number >= 1 (counts: frames, episodes, steps, jobs)."""
    return _whole(text, 1)


def bounded_int(low: int, high: int) -> Callable[[str], int]:
    """argparse type: a whole number in [low, high] (worker counts)."""

    def parse(text: str) -> int:
        value = _whole(text, low)
        if value > high:
            raise argparse.ArgumentTypeError(
                f"expected a whole number from {low} to {high}, got {text!r}")
        return value

    parse.__name__ = f"whole number in [{low}, {high}]"
    return parse


def nonnegative_int(text: str) -> int:
    """argparse type: a whole number >= 0 (seeds, radii in px)."""
    return _whole(text, 0)


def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def finite_float(text: str) -> float:
    """argparse type: a finite number (no nan, no inf)."""
    return _finite(text)


def positive_float(text: str) -> float:
    """argparse type: a finite number > 0 (times, lengths, focal lengths)."""
    value = _finite(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}")
    return value


def nonnegative_float(text: str) -> float:
    """argparse type: a finite number >= 0."""
    value = _finite(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got {text!r}")
    return value


def bounded_float(low: float, high: float, unit: str = "") -> Callable[[str], float]:
    """argparse type: a finite number in [low, high] (a resolution that keeps maps in memory)."""
    suffix = f" {unit}" if unit else ""

    def parse(text: str) -> float:
        value = _finite(text)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(
                f"expected a number from {low:g} to {high:g}{suffix}, got {text!r}")
        return value

    parse.__name__ = f"number in [{low:g}, {high:g}]"
    return parse


def float_pair(text: str) -> tuple[float, float]:
    """argparse type for 'X,Y': two finite numbers (a negative first one is fine:
    ``--start -1,2``; see :class:`stereo.console.ArgumentParser`)."""
    try:
        x, y = (float(p) for p in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y (two numbers), got {text!r}") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise argparse.ArgumentTypeError(f"expected X,Y (two finite numbers), got {text!r}")
    return x, y
