"""Off-screen rendering of a MuJoCo camera: RGB and metric z-depth from ONE render pass.

``mujoco.Renderer`` renders twice for colour and depth; here one ``mjr_render`` fills both
buffers and one ``mjr_readPixels`` reads them. One :class:`OffscreenRenderer` (one OpenGL
context) serves every camera of a given image size. The OpenGL context is created on first use,
so constructing scenes and stepping physics never needs OpenGL; a missing backend raises
:class:`~stereo.errors.RenderError` naming ``MUJOCO_GL`` and the library.

Depth: MuJoCo renders with a reversed floating-point z-buffer (``mjDEPTH_ZEROFAR``: 0 = far);
:meth:`OffscreenRenderer.render` linearises it to the distance along the camera's optical
axis (z-depth, not range along the ray), in m, float32, NaN where nothing was drawn.

Processes: a renderer belongs to the process that created its context. One inherited through
``fork`` never touches its parent's context (orphaned: kept, never freed) and renders through a
fresh one of its own, made on first use (:mod:`sim.world.gl`; a RenderError names the start
method where the backend cannot do that).
"""

from __future__ import annotations

import atexit
import os
import weakref
from typing import TYPE_CHECKING

import numpy as np

from sim.world import gl
from sim.world.mj import load_mujoco, render_error
from stereo.atomic import signals_deferred
from stereo.errors import RenderError

if TYPE_CHECKING:
    import mujoco


class OffscreenRenderer:
    """Renders ``width`` x ``height`` images of any camera of ``model``.

    The model's off-screen buffer (``visual.global.offwidth/offheight``) must be at least that
    large (:func:`sim.world.scene.build_scene` sets it to the camera size).
    """

    def __init__(self, model: mujoco.MjModel, width: int, height: int) -> None:
        self._gl = None
        self._con = None
        self._pid = 0
        self._closed = False
        mj = load_mujoco()
        self._mj = mj
        self.model = model
        self.width, self.height = int(width), int(height)
        buf = model.vis.global_
        if self.width > buf.offwidth or self.height > buf.offheight:
            raise ValueError(f"render size {self.width}x{self.height} exceeds the model's "
                             f"off-screen buffer {buf.offwidth}x{buf.offheight}")
        self._open()
        self._scene = mj.MjvScene(model, maxgeom=max(1000, 2 * model.ngeom))
        self._option = mj.MjvOption()
        self._camera = mj.MjvCamera()
        self._camera.type = mj.mjtCamera.mjCAMERA_FIXED
        self._rect = mj.MjrRect(0, 0, self.width, self.height)
        extent = float(model.stat.extent)
        self.near = float(np.float32(model.vis.map.znear * extent))
        self.far = float(np.float32(model.vis.map.zfar * extent))

    def _open(self) -> None:
        """Create this process's OpenGL context and MuJoCo's GPU-side resources."""
        mj = self._mj
        pid = os.getpid()
        try:
            # A SIGTERM inside the GL stack's ctypes calls would surface as their ArgumentError
            # (a "no backend" RenderError): it waits until the context exists, then unwinds.
            with signals_deferred():
                self._gl = gl.new_context(self.width, self.height)
                self._gl.make_current()
                self._con = mj.MjrContext(self.model, mj.mjtFontScale.mjFONTSCALE_100.value)
        except RenderError:
            _free(self._gl, self._con, pid)
            self._gl = self._con = None
            raise
        except Exception as exc:  # the GL stack raises ImportError, RuntimeError, EGL errors...
            _free(self._gl, self._con, pid)
            self._gl = self._con = None
            raise render_error(exc) from None
        self._pid = pid
        # Frees the context when the renderer is collected, or at exit before any EGL display
        # is terminated (mujoco.egl's exit hook, sim.world.gl's): atexit runs hooks
        # last-registered first, and ours is registered again after every new context.
        self._finalizer = weakref.finalize(self, _free, self._gl, self._con, pid)
        self._finalizer.atexit = False
        _LIVE.add(self)
        _register_exit_hook()
        mj.mjr_setBuffer(mj.mjtFramebuffer.mjFB_OFFSCREEN.value, self._con)
        self._con.readDepthMap = mj.mjtDepthMap.mjDEPTH_ZEROFAR

    def render(self, data: mujoco.MjData, camera: int,
               depth: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
        """Render camera id ``camera`` as it is in ``data``.

        Returns rgb: (H, W, 3) uint8, and (when ``depth``) depth: (H, W) float32, m, z-depth
        along the camera's optical axis, NaN where no surface. Fresh arrays every call.
        """
        if self._closed:
            raise RuntimeError("render called after close")
        if self._pid != os.getpid():  # inherited through fork: a context of this process's own
            self._finalizer()  # orphans the parent's (see _free)
            self._gl = self._con = None
        if self._con is None:
            self._open()
        mj = self._mj
        rgb = np.empty((self.height, self.width, 3), np.uint8)
        raw = np.empty((self.height, self.width), np.float32) if depth else None
        # as in _open: a SIGTERM inside the GL stack's ctypes calls would surface as their
        # ArgumentError; it waits until the frame is read, then unwinds
        with signals_deferred():
            self._gl.make_current()
            self._camera.fixedcamid = int(camera)
            mj.mjv_updateScene(self.model, data, self._option, None, self._camera,
                               mj.mjtCatBit.mjCAT_ALL.value, self._scene)
            mj.mjr_render(self._rect, self._scene, self._con)
            mj.mjr_readPixels(rgb, raw, self._rect, self._con)
        rgb = np.flipud(rgb).copy()
        if raw is None:
            return rgb, None
        return rgb, self._linear_depth(np.flipud(raw))

    def _linear_depth(self, raw: np.ndarray) -> np.ndarray:
        """Reversed-z buffer values in [0, 1] -> z-depth in m (float32, NaN where 0 = far)."""
        n, f = np.float32(self.near), np.float32(self.far)
        # The perspective matrix's terms in float32 as glFrustum builds them, then reversed z.
        c = np.float32(-0.5) * (-(f + n) / (f - n)) - np.float32(0.5)
        d = np.float32(-0.5) * (-(np.float32(2) * f * n) / (f - n))
        z = float(d) / (raw.astype(np.float64) + float(c))
        z[raw <= 0.0] = np.nan
        return z.astype(np.float32)

    def close(self) -> None:
        """Free the OpenGL resources; safe to call twice."""
        if self._con is not None:
            self._finalizer()
        self._gl = self._con = None
        self._closed = True


_LIVE: weakref.WeakSet[OffscreenRenderer] = weakref.WeakSet()


def _register_exit_hook() -> None:
    """(Re-)register the exit hook as the latest one: it then runs before the exit hooks of
    the EGL displays opened so far."""
    atexit.unregister(_close_live_renderers)
    atexit.register(_close_live_renderers)


def _close_live_renderers() -> None:
    for renderer in list(_LIVE):
        renderer.close()


def _free(context, con, pid: int) -> None:
    """Free a renderer's context; in another process than ``pid`` (a fork), orphan it."""
    if os.getpid() != pid:
        gl.orphan(context, con)
        return
    if con is not None and context is not None:
        context.make_current()
        con.free()
    if context is not None:
        context.free()
