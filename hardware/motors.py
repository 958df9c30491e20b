"""The AGV's two motors through gpiozero, behind the :class:`planning.drive.Drive` interface.

(v, ω) is limited exactly as for the simulated AGV (:class:`planning.drive.DriveLimits`: speeds
clamped, then changes limited by the accelerations), turned into wheel ground speeds
``v ∓ ω·b/2`` (b: wheel base), and scaled by the wheels' speed at full duty into motor values in
[-1, 1]; when one wheel would exceed full duty both are scaled down together, so the robot keeps
its curvature and only slows. The motors stop on ``stop()``, on leaving the ``with`` block
(also on an error), at interpreter exit, and when no command arrives within
``command_timeout_s``.
"""

from __future__ import annotations

import atexit
import logging
import threading
import time
import weakref
from collections.abc import Callable
from typing import Any

from hardware.camera_config import MotorConfig
from planning.drive import DriveLimits
from stereo.errors import HardwareError

logger = logging.getLogger(__name__)


def limit_command(v: float, omega: float, prev: tuple[float, float], dt: float,
                  limits: DriveLimits) -> tuple[float, float]:
    """Clamp (v, ω) to the limits and move from ``prev`` by at most accel·dt (m/s, rad/s)."""
    v = min(max(v, -limits.max_v), limits.max_v)
    omega = min(max(omega, -limits.max_omega), limits.max_omega)
    dv, dw = limits.max_accel * dt, limits.max_alpha * dt
    return (min(max(v, prev[0] - dv), prev[0] + dv),
            min(max(omega, prev[1] - dw), prev[1] + dw))


def motor_values(v: float, omega: float, wheel_base: float, max_wheel_speed: float,
                 ) -> tuple[float, float]:
    """(left, right) motor values in [-1, 1] for forward speed v (m/s) and yaw rate ω (rad/s)."""
    left = (v - omega * wheel_base / 2) / max_wheel_speed
    right = (v + omega * wheel_base / 2) / max_wheel_speed
    peak = max(abs(left), abs(right), 1.0)
    return left / peak, right / peak


class GpioDrive:
    """Two DC motors on an H-bridge (gpiozero ``Robot`` of two ``Motor``) as a Drive.

    cfg: pins, wheel geometry, limits. pin_factory: gpiozero pin factory (None: the default;
    tests pass ``MockFactory(pin_class=MockPWMPin)``). clock: monotonic seconds, for the
    acceleration limits.
    """

    def __init__(self, cfg: MotorConfig, *, pin_factory: Any = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        try:
            from gpiozero import Motor, Robot
            from gpiozero.exc import GPIOZeroError
        except ImportError as exc:
            if isinstance(exc, ModuleNotFoundError) and exc.name == "gpiozero":
                raise  # not installed: stereonav names the [pi] extra
            raise HardwareError(f"gpiozero is not available ({exc}): `pip install gpiozero` "
                                "(on Raspberry Pi OS: `sudo apt install python3-gpiozero`)"
                                ) from None
        self.cfg = cfg
        self.limits = cfg.limits
        self._clock = clock
        self._lock = threading.Lock()
        self._state = (0.0, 0.0)
        self._last_t: float | None = None
        self._timer: threading.Timer | None = None
        try:
            motors = [Motor(p.forward, p.backward, enable=p.enable, pwm=cfg.pwm,
                            pin_factory=pin_factory) for p in (cfg.left, cfg.right)]
            self.robot = Robot(*motors, pin_factory=pin_factory)
        except GPIOZeroError as exc:
            raise HardwareError(f"motors: cannot open GPIO pins {cfg.left} / {cfg.right}: {exc}"
                                ) from None
        self._atexit = _stop_at_exit(weakref.ref(self))
        atexit.register(self._atexit)

    @property
    def value(self) -> tuple[float, float]:
        """The (left, right) motor values now applied, in [-1, 1]."""
        left, right = self.robot.value
        return float(left), float(right)

    @property
    def state(self) -> tuple[float, float]:
        """The (v, ω) now commanded after limiting, m/s and rad/s."""
        return self._state

    def command(self, v: float, omega: float) -> None:
        """Drive at forward speed v (m/s) and yaw rate ω (rad/s, positive = left turn)."""
        with self._lock:
            now = self._clock()
            dt = 0.0 if self._last_t is None else max(0.0, now - self._last_t)
            self._last_t = now
            v, omega = limit_command(float(v), float(omega), self._state, dt, self.limits)
            left, right = motor_values(v, omega, self.cfg.wheel_base, self.cfg.max_wheel_speed)
            try:
                self.robot.value = (-left if self.cfg.left.invert else left,
                                    -right if self.cfg.right.invert else right)
            except BaseException:
                self.robot.stop()
                self._state = (0.0, 0.0)
                raise
            self._state = (v, omega)
            self._arm_watchdog()

    def _arm_watchdog(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
        self._timer = threading.Timer(self.cfg.command_timeout_s, self._timeout)
        self._timer.daemon = True
        self._timer.start()

    def _timeout(self) -> None:
        logger.warning("motors: no command for %.2f s, stopping", self.cfg.command_timeout_s)
        self.stop()

    def stop(self) -> None:
        """Stop both motors now (the acceleration limits do not apply to stopping)."""
        with self._lock:
            if self._timer is not None:
                self._timer.cancel()
                self._timer = None
            self.robot.stop()
            self._state = (0.0, 0.0)
            self._last_t = None

    def close(self) -> None:
        """Stop and release the pins; safe to call twice."""
        if getattr(self, "robot", None) is None or self.robot.closed:
            return
        try:
            self.stop()
        finally:
            self.robot.close()
            atexit.unregister(self._atexit)

    def __enter__(self) -> GpioDrive:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _stop_at_exit(ref: weakref.ref[GpioDrive]) -> Callable[[], None]:
    def stop() -> None:
        drive = ref()
        if drive is not None:
            drive.close()
    return stop
