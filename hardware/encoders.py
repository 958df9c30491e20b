"""The wheels' quadrature encoders through gpiozero ``RotaryEncoder`` (imported when used), for
``live.pose: {source: wheel_odometry}`` (:class:`planning.odometry.WheelOdometry`).

gpiozero counts one step per full quadrature cycle of pins A and B; ``live.pose.wheels
.ticks_per_rev`` is those steps per wheel revolution. ``invert`` a wheel whose count falls when
it rolls forward (the right one, mirrored, usually) by swapping its pins.
"""

from __future__ import annotations

from typing import Any

from planning.settings import WheelOdometryConfig
from stereo.errors import HardwareError


class GpioEncoders:
    """Both wheels' encoders; calling the object returns their (left, right) counts.

    config: ``live.pose.wheels`` (its ``left_pins``, ``right_pins``: (A, B) BCM pins);
    pin_factory: a gpiozero pin factory (``MockFactory`` in tests), None for the default.
    Use as a context manager (the pins are released on exit).
    """

    def __init__(self, config: WheelOdometryConfig, pin_factory: Any = None) -> None:
        if config.left_pins is None or config.right_pins is None:
            raise HardwareError("wheel encoders need live.pose.wheels.left_pins and right_pins")
        try:
            from gpiozero import RotaryEncoder
        except ImportError as exc:  # pragma: no cover - gpiozero ships with Raspberry Pi OS
            raise HardwareError(f"wheel encoders need gpiozero ({exc})") from None
        self._encoders = [RotaryEncoder(a, b, max_steps=0, pin_factory=pin_factory)
                          for a, b in (config.left_pins, config.right_pins)]

    def __call__(self) -> tuple[int, int]:
        left, right = self._encoders
        return int(left.steps), int(right.steps)

    def close(self) -> None:
        for encoder in self._encoders:
            encoder.close()

    def __enter__(self) -> GpioEncoders:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
