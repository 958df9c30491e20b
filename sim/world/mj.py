"""Loading MuJoCo without failing at import time, with a clear error when OpenGL is missing.

``import mujoco`` already sets up the OpenGL backend chosen by ``MUJOCO_GL`` and fails (with
RuntimeError, ImportError or AttributeError) when that backend or its library is missing.
Modules of ``sim`` therefore call :func:`load_mujoco` where they need MuJoCo, never at their top
level, and a user sees a :class:`~stereo.errors.RenderError` naming ``MUJOCO_GL`` and the library.
MuJoCo not installed at all stays a ``ModuleNotFoundError`` (``stereonav`` then names the
``[sim]`` extra).
Headless EGL is the default when ``MUJOCO_GL`` is unset.
"""

from __future__ import annotations

import ctypes.util
import os
import sys
from types import ModuleType

from stereo.errors import RenderError

#: The shared library each MUJOCO_GL backend needs.
BACKEND_LIBRARIES = {"egl": "EGL", "osmesa": "OSMesa", "glx": "GL", "glfw": "glfw"}


def _missing_library(backend: str) -> str:
    lib = BACKEND_LIBRARIES.get(backend)
    if lib is None:
        return ""
    if ctypes.util.find_library(lib) is None:
        return f"; lib{lib}.so was not found (install the Mesa/driver package that provides it)"
    return f"; lib{lib}.so is present, so the driver could not create a context"


def backend() -> str:
    """The MUJOCO_GL backend in use (after :func:`load_mujoco`, 'egl' unless the user chose)."""
    return os.environ.get("MUJOCO_GL", "egl").strip().lower()


def render_error(exc: BaseException) -> RenderError:
    """A RenderError for an OpenGL failure, naming MUJOCO_GL and the backend's library."""
    gl = backend()
    return RenderError(
        f"no OpenGL backend could be loaded for headless rendering (MUJOCO_GL={gl!r}: "
        f"{type(exc).__name__}: {exc}{_missing_library(gl)}); set MUJOCO_GL to egl (GPU or "
        f"Mesa llvmpipe) or osmesa"
    )


def load_mujoco() -> ModuleType:
    """The ``mujoco`` module; MUJOCO_GL defaults to 'egl' (headless)."""
    if "mujoco" in sys.modules:
        return sys.modules["mujoco"]
    os.environ.setdefault("MUJOCO_GL", "egl")
    if os.environ["MUJOCO_GL"].strip().lower() == "egl":
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    try:
        import mujoco
    except (ImportError, RuntimeError, AttributeError, OSError) as exc:
        sys.modules.pop("mujoco", None)
        if isinstance(exc, ModuleNotFoundError) and (exc.name or "").split(".")[0] == "mujoco":
            raise  # not installed (the [sim] extra): stereo.console names the extra
        raise render_error(exc) from None
    return mujoco
