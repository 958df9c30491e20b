"""The drive seam: anything that takes (v, ω) commands for a differential-drive robot.

The simulated AGV and the gpiozero motors implement it.
"""

from __future__ import annotations

from typing import Annotated, Protocol, runtime_checkable

from pydantic import Field

from stereo.config import Config

PositiveFloat = Annotated[float, Field(gt=0)]


class DriveLimits(Config):
    """Velocity and acceleration limits of a differential drive (m/s, rad/s, m/s², rad/s²):
    the scenario's ``agv.limits`` and the Pi's ``motors.limits``."""

    max_v: PositiveFloat = 0.5
    max_omega: PositiveFloat = 1.5
    max_accel: PositiveFloat = 1.0
    max_alpha: PositiveFloat = 3.0


@runtime_checkable
class Drive(Protocol):
    def command(self, v: float, omega: float) -> None:
        """Command forward speed v (m/s, robot x) and yaw rate omega (rad/s, about z up)."""
        ...

    def stop(self) -> None:
        """Stop the wheels now."""
        ...
