"""Output locations checked before a command does any work.

A command lists where it will write — files with the endings it accepts, folders that must be
new or empty (or that it documents as reusable) — and calls :func:`check_outputs` first::

    check_outputs([file_output("--out", args.out, (".yaml", ".yml")),
                   file_output("--preview", args.preview, (".png", ".jpg", ".jpeg")),
                   folder_output("--ros-dir", args.ros_dir, reuse=True)])

Each problem is an :class:`stereo.errors.OutputError` naming the option and the path: an
existing folder where a file goes (or a file where a folder goes), a parent that is a file, a
folder this user cannot write in, a wrong ending, a non-empty folder that must be new, two
options naming one file, an output that is also one of the inputs. What no check can foresee (a
disk that fills up) fails while writing, again as an ``OutputError`` naming the path and the
OS's reason (:func:`cannot_write`); :class:`stereo.atomic.OutputSet` then leaves nothing behind.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from stereo.errors import OutputError


@dataclass(frozen=True)
class Output:
    """One output of a command. option: how the user named it (``--out``); path: where (None:
    the option was not given, nothing to check); folder: a folder rather than a file;
    suffixes: a file's accepted endings, lower case (empty: any); reuse: a folder that may
    already hold files (the command documents what it adds or replaces there)."""

    option: str
    path: str | os.PathLike[str] | None
    folder: bool = False
    suffixes: tuple[str, ...] = ()
    reuse: bool = False


def file_output(option: str, path: str | os.PathLike[str] | None,
                suffixes: Iterable[str] = ()) -> Output:
    """A file the command writes (replacing an existing file atomically)."""
    return Output(option, path, folder=False, suffixes=tuple(s.lower() for s in suffixes))


def folder_output(option: str, path: str | os.PathLike[str] | None, *,
                  reuse: bool = False) -> Output:
    """A folder the command fills: new or empty unless ``reuse``."""
    return Output(option, path, folder=True, reuse=reuse)


def cannot_write(path: str | os.PathLike[str], exc: OSError) -> OutputError:
    """The error for an OSError met while writing ``path`` (the final name, never a temporary
    one): ``out/calib.yaml: cannot write: No space left on device``."""
    return OutputError(f"{path}: cannot write: {exc.strerror or exc}", exc.errno, exc.strerror)


def _writable(folder: Path) -> bool:
    return os.access(folder, os.W_OK | os.X_OK)


def _problem(out: Output) -> str | None:
    """What is wrong with one output location, or None."""
    path = Path(out.path)
    if not out.folder and out.suffixes and path.suffix.lower() not in out.suffixes:
        return f"expected a file ending in {' or '.join(out.suffixes)}"
    if not str(out.path).strip() or (not out.folder and path.name in ("", ".", "..")):
        return "expected a file name" if not out.folder else "expected a folder name"
    if path.exists():
        if out.folder:
            if not path.is_dir():
                return "exists and is a file, not a folder"
            if not out.reuse and any(path.iterdir()):
                return "exists and is not an empty folder (choose a new one, or empty it)"
            if not _writable(path):
                return "cannot write in this folder (permission denied)"
            return None
        if path.is_dir():
            return "is a folder (give a file name)"
        if not path.is_file():
            return "exists and is not a regular file"
        if not _writable(path.parent if str(path.parent) else Path(".")):
            return f"cannot write in {path.parent} (permission denied)"
        return None
    ancestor = path.parent
    while not ancestor.exists() and ancestor != ancestor.parent:
        ancestor = ancestor.parent
    if ancestor.exists() and not ancestor.is_dir():
        return f"{ancestor} is a file, not a folder"
    if not _writable(ancestor):
        return f"cannot create it in {ancestor} (permission denied)"
    return None


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def check_outputs(outputs: Iterable[Output],
                  inputs: Iterable[str | os.PathLike[str] | None] = ()) -> None:
    """Raise :class:`OutputError` (``--out PATH: what is wrong``) for the first output location
    that cannot be written as asked; ``inputs``: files the command reads, which no output may
    replace. Creates nothing."""
    seen: dict[str, str] = {}
    given = [o for o in outputs if o.path is not None]
    for out in given:
        problem = _problem(out)
        if problem is not None:
            raise OutputError(f"{out.option} {out.path}: {problem}")
        key = os.path.normcase(os.path.abspath(out.path))
        if key in seen:
            raise OutputError(f"{out.option} {out.path}: {seen[key]} writes there too")
        seen[key] = out.option
        for src in inputs:
            if src is not None and not out.folder and _same_file(Path(out.path), Path(src)):
                raise OutputError(f"{out.option} {out.path}: is one of the inputs (choose "
                                  "another file name)")
