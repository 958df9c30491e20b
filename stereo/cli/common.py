"""Small helpers shared by the command modules: tables, progress bars, parsing of pairs."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterable, Iterator, Sequence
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


def float_pair(text: str) -> tuple[float, float]:
    """argparse type for 'X,Y'."""
    try:
        x, y = (float(p) for p in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y (two numbers), got {text!r}") from None
    return x, y
