"""A fake picamera2 for tests and for trying the Pi tools without a Pi.

:class:`FakeBackend` has the attributes of :class:`hardware.picamera.Picamera2Backend`;
:class:`FakePicamera2` implements the subset of ``picamera2.Picamera2`` the adapters use
(video configuration, controls, start/stop, ``capture_request``, ``start_encoder`` with an
MJPEG encoder whose output receives JPEG bytes from ``cv2.imencode``). Like a sensor, it
exposes frame k at ``t0 + k / fps`` on the real monotonic clock (t0 on the period's grid) and
skips frames a slow reader missed, so timestamps, pacing and drops behave as on the rig.
Controls behave as libcamera's: exposure and gain are only fixed with ``AeEnable: False``,
colour gains only with ``AwbEnable: False``; ``clamp`` emulates a sensor that cannot reach a
requested value.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

import cv2
import numpy as np

from stereo.chessboard import board_image

# What the fake's auto algorithms settle on when exposure / white balance are left automatic.
AUTO_METADATA = {"ExposureTime": 12_345, "AnalogueGain": 3.3, "ColourGains": (1.31, 2.07)}

Scene = Callable[[int, int, tuple[int, int]], np.ndarray]


def textured_image(size: tuple[int, int], seed: int = 0) -> np.ndarray:
    """A random, blurred colour texture that stereo matchers lock onto: (H, W, 3) uint8 RGB."""
    w, h = size
    rng = np.random.default_rng(seed)
    noise = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
    return cv2.GaussianBlur(noise, (0, 0), 1.2)


def chessboard_image(size: tuple[int, int], pattern: tuple[int, int]) -> np.ndarray:
    """A flat chessboard of ``pattern`` INNER corners centred in a white image, (H, W, 3) RGB."""
    w, h = size
    square = max(4, int(0.8 * min(w / (pattern[0] + 1), h / (pattern[1] + 1))))
    board = board_image(pattern, square, border_squares=0.0)
    img = np.full((h, w), 255, np.uint8)
    y0, x0 = (h - board.shape[0]) // 2, (w - board.shape[1]) // 2
    img[y0:y0 + board.shape[0], x0:x0 + board.shape[1]] = board
    return np.repeat(img[..., None], 3, axis=2)


def moving_texture_scene(camera: int, index: int, size: tuple[int, int]) -> np.ndarray:
    """The default scene: a texture per camera that scrolls one pixel per frame."""
    return np.roll(textured_image(size, seed=camera), index, axis=1)


class FakeTransform:
    def __init__(self, hflip: int = 0, vflip: int = 0) -> None:
        self.hflip, self.vflip = int(hflip), int(vflip)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, FakeTransform) and (self.hflip, self.vflip) == (
            other.hflip, other.vflip)

    def __repr__(self) -> str:
        return f"<Transform hflip={self.hflip} vflip={self.vflip}>"


class FakeOutput:
    """picamera2.outputs.Output: the base every encoder output must derive from."""

    def __init__(self, pts: Any = None) -> None:
        self.recording = False

    def start(self) -> None:
        self.recording = True

    def stop(self) -> None:
        self.recording = False

    def outputframe(self, frame, keyframe=True, timestamp=None, packet=None, audio=False):
        pass


class FakeMJPEGEncoder:
    """picamera2.encoders.MJPEGEncoder: JPEG per frame, timestamps in µs since the first."""

    def __init__(self, quality: int = 90) -> None:
        self.quality = quality
        self.output: FakeOutput | None = None
        self.firsttimestamp: int | None = None

    def encode(self, image_rgb: np.ndarray, sensor_ns: int) -> None:
        ok, buf = cv2.imencode(".jpg", cv2.cvtColor(image_rgb, cv2.COLOR_RGB2BGR),
                               [cv2.IMWRITE_JPEG_QUALITY, self.quality])
        assert ok
        ts_us = sensor_ns // 1000
        if self.firsttimestamp is None:
            self.firsttimestamp = ts_us
        assert self.output is not None
        self.output.outputframe(buf.tobytes(), True, ts_us - self.firsttimestamp)


class FakeRequest:
    def __init__(self, array: np.ndarray, metadata: dict[str, Any]) -> None:
        self._array, self._metadata, self.released = array, metadata, False

    def make_array(self, name: str) -> np.ndarray:
        assert name == "main", name
        return self._array.copy()

    def get_metadata(self) -> dict[str, Any]:
        return dict(self._metadata)

    def release(self) -> None:
        self.released = True


class FakePicamera2:
    """The subset of ``picamera2.Picamera2`` used by :mod:`hardware.picamera`."""

    def __init__(self, backend: FakeBackend, camera_num: int) -> None:
        self.backend = backend
        self.camera_num = camera_num
        self.config: dict[str, Any] | None = None
        self.controls: dict[str, Any] = {}
        self.started = False
        self.closed = False
        self._t0_ns = 0
        self._next = 0
        self._lock = threading.Lock()
        self._encoder: FakeMJPEGEncoder | None = None
        self._enc_thread: threading.Thread | None = None
        self._enc_stop = threading.Event()

    # -- configuration ------------------------------------------------------------------------
    def create_video_configuration(self, main=None, transform=None, controls=None,
                                   buffer_count=6, **_: Any) -> dict[str, Any]:
        main = {"size": (640, 480), "format": "XBGR8888", **(main or {})}
        return {"main": main, "transform": transform or FakeTransform(),
                "controls": dict(controls or {}), "buffer_count": buffer_count}

    def configure(self, config: dict[str, Any]) -> None:
        if self.started:
            raise RuntimeError("Camera must be stopped before configuring")
        config = {**config, "main": dict(config["main"])}
        size = tuple(config["main"]["size"])
        config["main"]["size"] = self.backend.size_override.get(self.camera_num, size)
        self.config = config
        self.controls = dict(config["controls"])

    def camera_configuration(self) -> dict[str, Any]:
        assert self.config is not None
        return self.config

    def set_controls(self, controls: dict[str, Any]) -> None:
        self.controls.update(controls)

    # -- running ------------------------------------------------------------------------------
    @property
    def period_ns(self) -> int:
        lo, _ = self.controls.get("FrameDurationLimits", (33_333, 33_333))
        return int(lo) * 1000

    def start(self) -> None:
        if self.config is None:
            raise RuntimeError("Camera has not been configured")
        if not self.started:
            self.started = True
            # Frames on a grid of the period: cameras at one rate are in phase (as if their
            # sensors were synchronised) unless start_offset_s shifts one of them.
            period = self.period_ns
            self._t0_ns = (-(-time.monotonic_ns() // period) * period
                           + self.backend.start_delay_ns(self.camera_num))
            self._next = 0
        if self._encoder is not None and self._enc_thread is None:
            self._enc_stop.clear()
            self._enc_thread = threading.Thread(target=self._encode_loop, daemon=True)
            self._enc_thread.start()

    def stop(self) -> None:
        self._stop_encoder_thread()
        self.started = False

    def close(self) -> None:
        self.stop()
        self.closed = True
        self.backend.closed.append(self.camera_num)

    def _next_frame(self) -> tuple[np.ndarray, dict[str, Any]]:
        """Block until the next frame is exposed; frames a slow reader missed are skipped."""
        if not self.started:
            raise RuntimeError("Camera is not running")
        with self._lock:
            period = self.period_ns
            completed = (time.monotonic_ns() - self._t0_ns) // period - 1  # latest read out
            k = max(self._next, int(completed))
            while self.backend.drops(self.camera_num, k):
                k += 1
            self._next = k + 1
        exposed_ns = self._t0_ns + k * period
        t_ns = exposed_ns + self.backend.jitter_ns(self.camera_num, k)
        time.sleep(max(0.0, (t_ns + period - time.monotonic_ns()) * 1e-9))  # read-out done
        cfg = self.camera_configuration()
        w, h = cfg["main"]["size"]
        image = self.backend.scene(self.camera_num,
                                   self.backend.frame_of(self.camera_num, k, exposed_ns, period),
                                   (w, h))
        tf = cfg["transform"]
        if tf.hflip:
            image = image[:, ::-1]
        if tf.vflip:
            image = image[::-1]
        return np.ascontiguousarray(image), self._metadata(t_ns)

    def _metadata(self, t_ns: int) -> dict[str, Any]:
        c = self.controls
        md: dict[str, Any] = {"SensorTimestamp": t_ns, "FrameDuration": self.period_ns // 1000}
        if c.get("AeEnable", True) is False:
            md["ExposureTime"] = int(c.get("ExposureTime", AUTO_METADATA["ExposureTime"]))
            md["AnalogueGain"] = float(c.get("AnalogueGain", AUTO_METADATA["AnalogueGain"]))
        else:
            md["ExposureTime"] = AUTO_METADATA["ExposureTime"]
            md["AnalogueGain"] = AUTO_METADATA["AnalogueGain"]
        if c.get("AwbEnable", True) is False and "ColourGains" in c:
            md["ColourGains"] = tuple(float(g) for g in c["ColourGains"])
        else:
            md["ColourGains"] = AUTO_METADATA["ColourGains"]
        for name, limit in self.backend.clamp.items():
            if np.ndim(md[name]) == 0:
                md[name] = type(md[name])(min(md[name], limit))
        return md

    def capture_request(self) -> FakeRequest:
        image, md = self._next_frame()
        return FakeRequest(image, md)

    # -- encoding -----------------------------------------------------------------------------
    def start_encoder(self, encoder: FakeMJPEGEncoder, output: FakeOutput, **_: Any) -> None:
        if not isinstance(output, self.backend.Output):
            raise RuntimeError("Must pass Output")
        encoder.output = output
        output.start()
        self._encoder = encoder
        if self.started:
            self.start()

    def stop_encoder(self, encoders: Any = None) -> None:
        self._stop_encoder_thread()
        if self._encoder is not None and self._encoder.output is not None:
            self._encoder.output.stop()
        self._encoder = None

    def _encode_loop(self) -> None:
        encoder = self._encoder
        while not self._enc_stop.is_set() and encoder is not None:
            image, md = self._next_frame()
            if self._enc_stop.is_set():
                return
            encoder.encode(image, md["SensorTimestamp"])

    def _stop_encoder_thread(self) -> None:
        if self._enc_thread is not None:
            self._enc_stop.set()
            self._enc_thread.join()
            self._enc_thread = None


class FakeBackend:
    """Fake cameras behind the :class:`hardware.picamera.Picamera2Backend` interface.

    cameras: how many cameras are "attached" (0 reproduces a Pi with none).
    scene: ``scene(camera, frame, (w, h)) -> (h, w, 3) uint8 RGB`` (default: a scrolling texture).
    clamp: metadata limits the sensor cannot exceed, e.g. ``{"ExposureTime": 5000}``.
    size_override: {camera: (w, h)} the ISP "adjusts" a requested size to.
    drop_every: the sensor skips every n-th frame (0 = never), to exercise drop detection.
    jitter_s: uniform timestamp jitter in ±jitter_s, seeded by ``seed``.
    start_offset_s: {camera: phase} of its frames, s: frames are exposed on a grid of the frame
        period of the monotonic clock, shifted by this (0: cameras at one rate are in phase).
    """

    def __init__(self, cameras: int = 2, scene: Scene | None = None, *,
                 clamp: dict[str, float] | None = None,
                 size_override: dict[int, tuple[int, int]] | None = None,
                 drop_every: int = 0, jitter_s: float = 0.0,
                 start_offset_s: dict[int, float] | None = None, seed: int = 0) -> None:
        self.cameras = cameras
        self.scene = scene or moving_texture_scene
        self.clamp = dict(clamp or {})
        self.size_override = dict(size_override or {})
        self.drop_every = drop_every
        self.jitter_s = jitter_s
        self.start_offset_s = dict(start_offset_s or {})
        self.seed = seed
        self.Output = FakeOutput
        self.opened: list[FakePicamera2] = []
        self.closed: list[int] = []

    def camera_info(self) -> list[dict[str, Any]]:
        return [{"Model": "imx219", "Num": i, "Location": 2, "Id": f"/fake/imx219@{i}"}
                for i in range(self.cameras)]

    def open(self, camera_num: int) -> FakePicamera2:
        if camera_num >= self.cameras:
            raise IndexError("Camera index out of range")
        cam = FakePicamera2(self, camera_num)
        self.opened.append(cam)
        return cam

    def transform(self, hflip: bool, vflip: bool) -> FakeTransform:
        return FakeTransform(hflip=int(hflip), vflip=int(vflip))

    def mjpeg_encoder(self) -> FakeMJPEGEncoder:
        return FakeMJPEGEncoder()

    # -- sensor behaviour ---------------------------------------------------------------------
    def frame_of(self, camera: int, k: int, exposed_ns: int, period_ns: int) -> int:
        """The scene's frame number for the camera's k-th frame (exposed at ``exposed_ns``):
        here k itself; a subclass can put both cameras on one world clock."""
        return k

    def drops(self, camera: int, k: int) -> bool:
        return self.drop_every > 0 and k > 0 and k % self.drop_every == 0

    def jitter_ns(self, camera: int, k: int) -> int:
        if self.jitter_s <= 0:
            return 0
        rng = np.random.default_rng((self.seed, camera, k))
        return int(rng.uniform(-self.jitter_s, self.jitter_s) * 1e9)

    def start_delay_ns(self, camera: int) -> int:
        return int(self.start_offset_s.get(camera, 0.0) * 1e9)


def press_repeatedly(button: Any, interval_s: float, stop: threading.Event, *,
                     before: Callable[[], object] | None = None) -> threading.Thread:
    """Press a gpiozero Button on a mock pin every ``interval_s`` until ``stop`` is set;
    ``before()`` is called just before each press (the scene changes, then the button goes)."""
    def run() -> None:
        while not stop.wait(interval_s):
            if before is not None:
                before()
            button.pin.drive_low()
            button.pin.drive_high()

    thread = threading.Thread(target=run, daemon=True, name="fake-button")
    thread.start()
    return thread
