"""Two independent pieces of one frame's work on two cores.

Most of a step's single-threaded stages are numpy and OpenCV calls that release the GIL, so
two of them that share no state run side by side in two threads: :func:`both` runs one in a
short-lived thread while the caller runs the other. Each gets the same inputs and computes
the same values as when run one after the other (only the wall-clock time changes). A fresh
thread per call (about 0.1 ms) keeps this safe across ``fork``, where a pool's idle workers
would not survive into the child.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import TypeVar

A = TypeVar("A")
B = TypeVar("B")


def both(first: Callable[[], A], second: Callable[[], B]) -> tuple[A, B]:
    """(first(), second()), ``first`` run in a new thread while this one runs ``second``.
    An exception of either is raised here (``second``'s when both raise) once both ended."""
    out: dict[str, object] = {}

    def run() -> None:
        try:
            out["value"] = first()
        except BaseException as exc:  # re-raised in the caller's thread
            out["error"] = exc

    thread = threading.Thread(target=run, name="stereonav-both", daemon=True)
    thread.start()
    try:
        b = second()
    finally:
        thread.join()
    if "error" in out:
        raise out["error"]
    return out["value"], b
