"""OpenGL contexts that survive ``fork``: every process renders through a display of its own.

A GL driver keeps per-display state with worker threads (Mesa's llvmpipe rasterises in them). A
process forked after its parent initialised a display inherits that state but none of the
threads, and its first render waits for them forever: ``gymnasium.make_vec(...,
vectorization_mode="async")`` (start method ``fork``, Linux's default before Python 3.14) hung
in ``reset`` when the parent had rendered first. So, with fork hooks registered on import:

- before a fork, the forking thread releases its current EGL context, and gets it back after
  (the parent is unchanged; the child inherits no current context);
- in the child, the inherited display is dropped without being touched (terminating it would
  join threads that do not exist there, and ``mujoco.egl``'s exit hook then skips it), and
  renderers inherited from the parent orphan their contexts (:func:`orphan`: kept, never freed);
- the child's first :func:`new_context` opens a display of its own, on Mesa's surfaceless
  platform (the parent's was mujoco's device display), and terminates it at exit.

When no fresh display can be had (a fork of a fork that both rendered; the surfaceless
platform missing) or with another backend (osmesa, glx, glfw: one driver state per process),
:func:`new_context` raises :class:`~stereo.errors.RenderError` naming the start method and how
to use ``spawn`` or ``forkserver`` instead. Processes started with ``spawn`` or ``forkserver``
(the harness's pool: :mod:`sim.harness.executors`) never inherit GL state.

Known limit: Mesa's own C exit handler joins the threads of every shader-cache queue it ever
made, inherited ones included. Forked workers that end with ``os._exit`` (multiprocessing's,
concurrent.futures') never run it; a bare ``os.fork`` child that returns through ``sys.exit``
runs it harmlessly one fork deep, but two forks deep (both ancestors rendered) it can crash.
"""

from __future__ import annotations

import atexit
import logging
import os
import sys
from typing import Any

from sim.world.mj import backend, load_mujoco
from stereo.errors import RenderError

logger = logging.getLogger(__name__)

#: ``EGL_MESA_platform_surfaceless``: a display that needs neither a window system nor a device.
EGL_PLATFORM_SURFACELESS_MESA = 0x31DD

#: GL state an ancestor process initialised and this one inherited through fork, unusable here:
#: "device" (mujoco's EGL display), "surfaceless" (one opened by :func:`new_context` after a
#: fork), or another backend's name once it made a context.
_inherited: set[str] = set()
#: What ``mujoco.egl.EGL_DISPLAY`` is in this process: "device" (mujoco's) or "surfaceless".
_display_kind = "device"
#: The surfaceless display this process opened, and the process that opened it.
_own_display: Any = None
_own_pid = 0
#: Whether this process made a context with a backend other than EGL.
_made_other = False
#: (pid, display, draw, read, context) released before a fork, made current again after it
#: (eglMakeCurrent's arguments).
_released: tuple | None = None
#: Contexts of a parent process: kept alive and never freed here (freeing calls into the
#: parent's driver state, and MjrContext's destructor would delete this process's own GL
#: objects of the same ids).
_orphans: list[Any] = []


def _egl() -> Any:
    """``mujoco.egl`` when it is loaded (MUJOCO_GL=egl), else None; never imports it."""
    return sys.modules.get("mujoco.egl")


def _before_fork() -> None:
    global _released
    megl = _egl()
    if megl is None or megl.EGL_DISPLAY is None:
        return
    EGL = megl.EGL
    try:
        ctx = EGL.eglGetCurrentContext()
        if ctx:
            _released = (os.getpid(), EGL.eglGetCurrentDisplay(),
                         EGL.eglGetCurrentSurface(EGL.EGL_DRAW),
                         EGL.eglGetCurrentSurface(EGL.EGL_READ), ctx)
            EGL.eglMakeCurrent(megl.EGL_DISPLAY, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                               EGL.EGL_NO_CONTEXT)
    except Exception:  # a fork must never fail here; the child checks anyway
        logger.debug("could not release the EGL context before fork", exc_info=True)


def _after_fork_in_parent() -> None:
    global _released
    released, _released = _released, None
    megl = _egl()
    if released is None or megl is None or released[0] != os.getpid():
        return
    try:
        megl.EGL.eglMakeCurrent(*released[1:])
    except Exception:  # renderers make their context current before every render
        logger.debug("could not restore the EGL context after fork", exc_info=True)


def _after_fork_in_child() -> None:
    global _display_kind, _own_display, _made_other, _released
    _released = None
    megl = _egl()
    if megl is not None and megl.EGL_DISPLAY is not None:
        _inherited.add(_display_kind)
        megl.EGL_DISPLAY = None  # dropped, not terminated (see the module's docstring)
    if _made_other:
        _inherited.add(backend())
    _display_kind, _own_display, _made_other = "device", None, False


os.register_at_fork(before=_before_fork, after_in_parent=_after_fork_in_parent,
                    after_in_child=_after_fork_in_child)


def fork_error(reason: str) -> RenderError:
    """The RenderError of a process that cannot render because of the GL state it inherited."""
    return RenderError(
        f"cannot render in process {os.getpid()}: it was forked (multiprocessing start method "
        f"'fork') from a process that had already rendered, and {reason}; start the processes "
        f"that render with 'spawn' or 'forkserver' instead, e.g. gymnasium.make_vec(..., "
        f"vectorization_mode='async', vector_kwargs={{'context': 'spawn'}}) or "
        f"multiprocessing.get_context('spawn')")


def _open_own_display(megl: Any) -> None:
    """After a fork from a process that had rendered: a surfaceless EGL display of this
    process's own, as ``mujoco.egl.EGL_DISPLAY`` (mujoco's GLContext uses it)."""
    global _display_kind, _own_display, _own_pid
    if "surfaceless" in _inherited:
        raise fork_error("its parent had itself been forked after rendering (no fresh EGL "
                         "display is left to open)")
    EGL = megl.EGL
    display = EGL.EGL_NO_DISPLAY
    try:
        display = EGL.eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA,
                                               EGL.EGL_DEFAULT_DISPLAY, None)
        ok = display != EGL.EGL_NO_DISPLAY and EGL.eglInitialize(display, None, None)
    except Exception as exc:  # PyOpenGL raises GLError, ctypes errors...
        raise fork_error(f"no fresh EGL display could be opened ({type(exc).__name__}: {exc})"
                         ) from None
    if not ok:
        raise fork_error("no fresh EGL display could be opened (the EGL driver has no "
                         "EGL_MESA_platform_surfaceless)")
    megl.EGL_DISPLAY = display
    _display_kind, _own_display, _own_pid = "surfaceless", display, os.getpid()
    atexit.register(_terminate_own_display)
    logger.debug("forked after the parent rendered: rendering on a surfaceless EGL display")


def _terminate_own_display() -> None:
    megl = _egl()
    if megl is None or _own_display is None or _own_pid != os.getpid():
        return
    if megl.EGL_DISPLAY is _own_display:
        megl.EGL.eglTerminate(_own_display)
        megl.EGL_DISPLAY = None


def new_context(width: int, height: int) -> Any:
    """A ``mujoco.GLContext`` usable in this process (not yet current). After a fork from a
    process that had rendered, EGL first gets a display of this process's own; where that is
    impossible, RenderError (:func:`fork_error`). Other failures propagate as the GL stack
    raises them (the caller turns them into RenderError)."""
    global _made_other
    mj = load_mujoco()
    gl = backend()
    if gl == "egl":
        megl = _egl()
        if _inherited and megl is not None and megl.EGL_DISPLAY is None:
            _open_own_display(megl)
    elif _inherited:
        raise fork_error(f"the {gl!r} backend's state (MUJOCO_GL) cannot be shared with a "
                         f"forked process")
    context = mj.GLContext(width, height)
    if gl != "egl":
        _made_other = True
    return context


def orphan(*objects: Any) -> None:
    """Keep a parent process's GL objects (GLContext, MjrContext) alive, never freed or used."""
    for obj in objects:
        if obj is None:
            continue
        if hasattr(obj, "_context"):  # mujoco.egl.GLContext: its free() becomes a no-op
            obj._context = None
        _orphans.append(obj)
