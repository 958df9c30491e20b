"""The wheel encoders through gpiozero on mock pins."""

from __future__ import annotations

from gpiozero.pins.mock import MockFactory

from hardware.encoders import GpioEncoders
from planning.settings import WheelOdometryConfig


def test_gpio_encoders_count_quadrature_cycles_on_mock_pins():
    pins = MockFactory()
    config = WheelOdometryConfig(left_pins=(5, 6), right_pins=(19, 26))
    with GpioEncoders(config, pin_factory=pins) as encoders:
        a, b = pins.pin(19), pins.pin(26)
        for _ in range(3):  # idle high (pulled up); A leads B: forward
            a.drive_low(), b.drive_low(), a.drive_high(), b.drive_high()
        assert encoders() == (0, 3)
        for _ in range(2):  # B leads A: backward
            b.drive_low(), a.drive_low(), b.drive_high(), a.drive_high()
        assert encoders() == (0, 1)
