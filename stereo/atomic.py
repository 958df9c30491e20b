"""Atomic file writes: a temporary file in the destination folder, then ``os.replace``.

A crash, a full disk or an exception never leaves a half-written file under the final name,
and an existing file is only replaced once the new content is complete. Temporary files get the
permissions a newly created file would (``0o666`` less the umask), not ``mkstemp``'s ``0o600``;
the umask is read without changing it (``/proc/self/status``; elsewhere it is read once, at
import, under a lock), so threads writing at once never see a wrong one.

For writers that own their file (Rerun, FFmpeg), :func:`staged_path` hands out the temporary
path, :func:`publish` renames it onto the destination and :func:`discard` drops it.

A command's *set* of outputs is all or nothing: inside ``with OutputSet() as outputs:`` every
write above (and every :class:`StagedOutput` writer) stages its file beside its target, and
:meth:`OutputSet.folder` a whole folder as a temporary sibling; all are published together when
the block ends without an error, and all are discarded on an error, Ctrl-C, or the SIGTERM and
SIGHUP that :func:`interrupt_on_signals` turns into :class:`Interrupted`. An OSError while
writing becomes :class:`stereo.errors.OutputError` naming the final path and the OS's reason.
"""

from __future__ import annotations

import contextlib
import contextvars
import errno
import os
import shutil
import signal
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import IO

from stereo.errors import OutputError
from stereo.outputs import cannot_write

# -- the umask, read without changing it ---------------------------------------------------------
_UMASK_LOCK = threading.Lock()
_UMASK_FALLBACK: int | None = None


def _proc_umask() -> int | None:
    try:
        with open("/proc/self/status", encoding="ascii", errors="replace") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    return None


def _umask() -> int:
    """The process's umask. Linux says it in /proc/self/status; elsewhere it is read once (by
    setting and restoring it, which is why that happens at import, under a lock)."""
    global _UMASK_FALLBACK
    mask = _proc_umask()
    if mask is not None:
        return mask
    with _UMASK_LOCK:
        if _UMASK_FALLBACK is None:
            _UMASK_FALLBACK = os.umask(0o022)
            os.umask(_UMASK_FALLBACK)
        return _UMASK_FALLBACK


if _proc_umask() is None:  # pragma: no cover - every Linux since 4.7 has it
    _umask()


# -- signals: SIGTERM and SIGHUP as Ctrl-C, never in the middle of a publish or discard ---------
class Interrupted(KeyboardInterrupt):
    """SIGINT, SIGTERM or SIGHUP, raised by the handlers of :func:`interrupt_on_signals` (a
    KeyboardInterrupt, so everything that cleans up after Ctrl-C cleans up after them too)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)


_critical = 0                 # depth of signals_deferred blocks (main thread)
_pending: int | None = None   # a signal that arrived inside one
_terminating = False          # SIGTERM or SIGHUP already raised: the process is unwinding
_owner_pid: int | None = None  # the process that installed the handlers


def _on_signal(signum: int, frame: object) -> None:
    global _pending
    if os.getpid() != _owner_pid:  # a forked child (a pool's worker): what it would do anyway
        if signum == signal.SIGINT:
            signal.default_int_handler(signum, frame)
        signal.signal(signum, signal.SIG_DFL)
        os.kill(os.getpid(), signum)
        return
    if signum != signal.SIGINT and _terminating:
        return  # a second SIGTERM must not interrupt the clean-up of the first
    if _critical:
        _pending = _pending or signum
        return
    _raise_interrupted(signum)


def _raise_interrupted(signum: int) -> None:
    global _pending, _terminating
    _pending = None
    _terminating = _terminating or signum != signal.SIGINT
    raise Interrupted(signum)


@contextlib.contextmanager
def signals_deferred() -> Iterator[None]:
    """Signals handled by :func:`interrupt_on_signals` wait until the block ends (they are
    only ever raised in the main thread)."""
    global _critical
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _critical += 1
    try:
        yield
    finally:
        _critical -= 1
        if not _critical and _pending is not None:
            _raise_interrupted(_pending)


@contextlib.contextmanager
def interrupt_on_signals(signums: tuple[int, ...] = (
        signal.SIGINT, signal.SIGTERM, signal.SIGHUP)) -> Iterator[None]:
    """Within the block, these signals raise :class:`Interrupted` in the main thread (deferred
    while a staged file is created, published or discarded), so the unwinding that Ctrl-C
    gets — staged outputs discarded, workers stopped — happens for SIGTERM and SIGHUP too.
    A signal that is ignored (``nohup``) or has another handler is left alone; the previous
    handlers are restored at the end. Does nothing outside the main thread."""
    global _pending, _terminating, _owner_pid
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _owner_pid = os.getpid()
    previous = {}
    for s in signums:
        if signal.getsignal(s) in (signal.SIG_DFL, signal.default_int_handler):
            previous[s] = signal.signal(s, _on_signal)
    _pending, _terminating = None, False
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


# -- staging and publishing one file -------------------------------------------------------------
def _mkdirs(folder: Path) -> list[Path]:
    """Create ``folder`` and its missing parents; returns those created, outermost first."""
    missing = []
    p = folder
    while not p.exists() and p != p.parent:
        missing.append(p)
        p = p.parent
    if not p.is_dir():  # mkdir would say "File exists"
        raise NotADirectoryError(errno.ENOTDIR, os.strerror(errno.ENOTDIR), str(p))
    folder.mkdir(parents=True, exist_ok=True)
    return missing[::-1]


def _new_temp_file(target: Path, suffix: str) -> tuple[Path, list[Path]]:
    created = _mkdirs(target.parent)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=suffix, dir=target.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())
    return Path(tmp), created


def staged_path(path: str | os.PathLike[str], suffix: str = ".tmp") -> Path:
    """Create an empty temporary file beside ``path`` (parents created) and return its path.

    The suffix matters to writers that choose a format by extension (FFmpeg). Inside an
    :class:`OutputSet` the file joins the set.
    """
    target = Path(path)
    outputs = _CURRENT.get()
    with signals_deferred():
        try:
            if outputs is not None and not outputs.holds(target):
                return outputs._stage_file(target, suffix)
            return _new_temp_file(target, suffix)[0]
        except OSError as exc:
            raise cannot_write(_final(target), exc) from exc


def _final(path: str | os.PathLike[str]) -> Path:
    """Where ``path`` will be once the open OutputSet is published (errors name that)."""
    outputs = _CURRENT.get()
    return Path(path) if outputs is None else outputs.final_path(path)


def publish(tmp: str | os.PathLike[str], path: str | os.PathLike[str]) -> None:
    """Move the finished temporary file onto ``path`` (atomic on one file system); inside an
    :class:`OutputSet` that staged it, when the set is published."""
    outputs = _CURRENT.get()
    if outputs is not None and outputs._defers(Path(tmp), Path(path)):
        return
    with signals_deferred():
        try:
            os.replace(tmp, path)
        except OSError as exc:
            raise cannot_write(_final(path), exc) from exc


def discard(tmp: str | os.PathLike[str]) -> None:
    """Remove the temporary file if it is still there (and from an open :class:`OutputSet`)."""
    outputs = _CURRENT.get()
    with signals_deferred():
        if outputs is not None:
            outputs._forget(Path(tmp))
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike[str], mode: str = "wb") -> Iterator[IO]:
    """Open a temporary file beside ``path``; on success fsync it and rename it onto ``path``.

    ``mode`` is ``"wb"`` or ``"w"`` (text, UTF-8). Parent folders are created. An OSError
    while writing is an :class:`stereo.errors.OutputError` naming ``path``.
    """
    if mode not in ("wb", "w"):
        raise ValueError(f"atomic_write mode must be 'wb' or 'w', not {mode!r}")
    tmp = staged_path(path)
    try:
        with open(tmp, mode, **({} if "b" in mode else {"encoding": "utf-8"})) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        publish(tmp, path)
    except OSError as exc:
        discard(tmp)
        if isinstance(exc, OutputError) or exc.filename not in (None, str(tmp)):
            raise  # not this file's write: someone else's error, raised in the block
        raise cannot_write(_final(path), exc) from exc
    except BaseException:
        discard(tmp)
        raise


def write_bytes_atomic(path: str | os.PathLike[str], data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_write(path, "wb") as f:
        f.write(data)


def write_text_atomic(path: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    with atomic_write(path, "w") as f:
        f.write(text)


class StagedOutput:
    """Context-manager behaviour of a writer that publishes on success and discards on error.

    Subclasses implement ``close()`` (finish and publish) and ``abort()`` (drop everything).
    Writers that stage through :func:`staged_path` and :func:`publish` join an open
    :class:`OutputSet`.
    """

    def close(self) -> None:
        raise NotImplementedError

    def abort(self) -> None:
        raise NotImplementedError

    def __enter__(self):
        return self

    def __exit__(self, exc_type, *exc: object) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()


# -- a command's set of outputs ------------------------------------------------------------------
_CURRENT: contextvars.ContextVar[OutputSet | None] = contextvars.ContextVar(
    "stereonav_output_set", default=None)


@contextlib.contextmanager
def unstaged() -> Iterator[None]:
    """Writes inside are immediate even within an open :class:`OutputSet`: for scratch files
    a command reads back at once (a temporary folder it removes itself)."""
    token = _CURRENT.set(None)
    try:
        yield
    finally:
        _CURRENT.reset(token)


class OutputSet:
    """A command's outputs, published together when the block ends without an error, all
    discarded otherwise (an exception, Ctrl-C, SIGTERM/SIGHUP under
    :func:`interrupt_on_signals`)::

        with OutputSet() as outputs:
            frames = outputs.folder(args.out)   # write into frames/; renamed onto args.out
            write_text_atomic(args.json, text)  # staged beside args.json, renamed at the end

    While the set is open (in this thread or context), every :func:`atomic_write`,
    :func:`write_bytes_atomic`, :func:`write_text_atomic` and :func:`staged_path` /
    :func:`publish` pair joins it, so writers deep in the libraries need not know about it;
    writes into a staged folder go straight there. Folders created to hold staged files are
    removed again on discard. A set opened inside another joins the outer one. Publishing is
    a rename per output, in the order they were staged; if one fails (the target folder
    became non-empty meanwhile...) the rest are discarded and an OutputError names it.
    """

    def __init__(self) -> None:
        self._staged: dict[Path, tuple[Path, bool]] = {}  # target -> (temporary, is a folder)
        self._created: list[Path] = []                   # folders made for staging
        self._token: contextvars.Token | None = None
        self._outer: OutputSet | None = None

    # -- staging
    def folder(self, path: str | os.PathLike[str]) -> Path:
        """A new, empty temporary folder beside ``path`` to fill; it is renamed onto ``path``
        (which must then be missing or an empty folder) when the set is published."""
        target = Path(path)
        with signals_deferred():
            try:
                self._created += _mkdirs(target.parent)
                tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".tmp",
                                            dir=target.parent))
                os.chmod(tmp, 0o777 & ~_umask())
            except OSError as exc:
                raise cannot_write(target, exc) from exc
            self._replace(target, (tmp, True))
        return tmp

    def holds(self, path: Path) -> bool:
        """Whether ``path`` lies inside one of this set's staged folders."""
        p = Path(os.path.abspath(path))
        return any(is_dir and p.is_relative_to(os.path.abspath(tmp))
                   for tmp, is_dir in self._staged.values())

    def final_path(self, path: str | os.PathLike[str]) -> Path:
        """``path``, or where it will be once published if it lies in a staged folder."""
        p = Path(os.path.abspath(path))
        for target, (tmp, is_dir) in self._staged.items():
            if is_dir and p.is_relative_to(os.path.abspath(tmp)):
                final = target / p.relative_to(os.path.abspath(tmp))
                return final.relative_to(Path.cwd()) if final.is_relative_to(Path.cwd()) else final
        return Path(path)

    def _stage_file(self, target: Path, suffix: str) -> Path:
        tmp, created = _new_temp_file(target, suffix)
        self._created += created
        self._replace(target, (tmp, False))
        return tmp

    def _replace(self, target: Path, entry: tuple[Path, bool]) -> None:
        key = Path(os.path.abspath(target))
        old = self._staged.pop(key, None)
        self._staged[key] = entry
        if old is not None:
            self._remove(*old)

    def _forget(self, tmp: Path) -> None:
        for target, (staged, _) in list(self._staged.items()):
            if staged == tmp:
                del self._staged[target]

    def _defers(self, tmp: Path, target: Path) -> bool:
        entry = self._staged.get(Path(os.path.abspath(target)))
        return entry is not None and entry[0] == tmp

    # -- the end
    def publish(self) -> None:
        """Rename every staged output onto its target (or hand them to the outer set)."""
        if self._outer is not None:
            for target, entry in self._staged.items():
                self._outer._replace(target, entry)
            self._outer._created += self._created
            self._staged, self._created = {}, []
            return
        with signals_deferred():
            while self._staged:
                target, (tmp, _) = next(iter(self._staged.items()))
                try:
                    os.replace(tmp, target)
                except OSError as exc:
                    self.discard()
                    raise cannot_write(target, exc) from exc
                del self._staged[target]
            self._created = []

    def discard(self) -> None:
        """Remove every staged output and the folders made for them."""
        with signals_deferred():
            for tmp, is_dir in self._staged.values():
                self._remove(tmp, is_dir)
            self._staged = {}
            for folder in reversed(self._created):
                with contextlib.suppress(OSError):
                    folder.rmdir()
            self._created = []

    @staticmethod
    def _remove(tmp: Path, is_dir: bool) -> None:
        if is_dir:
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)

    def __enter__(self) -> OutputSet:
        if self._token is not None:
            raise RuntimeError("an OutputSet is entered once")
        self._outer = _CURRENT.get()
        self._token = _CURRENT.set(self)
        return self

    def __exit__(self, exc_type, *exc: object) -> None:
        _CURRENT.reset(self._token)
        if exc_type is None:
            self.publish()
        else:
            self.discard()
