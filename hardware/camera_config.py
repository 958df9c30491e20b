"""Configuration of the Pi rig: cameras, button, motors (one YAML file: hardware/example-pi.yaml).

Pins are BCM GPIO numbers (``GPIO17``, not header pin 11). Camera numbers are libcamera's indices
(``rpicam-hello --list-cameras``; on a Pi 5 camera 0 is CSI0/CAM0 and camera 1 is CSI1/CAM1).
"""

from __future__ import annotations

import os
from typing import Literal

import pydantic

from planning.drive import DriveLimits
from planning.mount import CameraMount
from planning.settings import AgentConfig, PoseConfig
from stereo.chessboard import check_pattern
from stereo.config import Config, load_config
from stereo.errors import ConfigError

# Defaults of the fixed exposure: indoor light, 30 fps. Set them for your scene: the point of fixing
# them is that every frame (and both cameras) see the same brightness and colours.
DEFAULT_SHUTTER_US = 10_000
DEFAULT_GAIN = 2.0
DEFAULT_COLOUR_GAINS = (1.8, 1.6)
#: The most cells a live map given by ``map_bounds`` may have.
MAX_MAP_CELLS = 25_000_000


class CameraConfig(Config):
    """One camera: what is asked of the sensor, all of it verified after start-up.

    camera: libcamera camera number (0 = CSI0 / CAM0).
    size: (width, height) px of the frames handed to the stack (and of the calibration stills).
    fps: frame rate, Hz (fixed through FrameDurationLimits).
    rotation, hflip, vflip: orientation; rotation 180 is hflip + vflip (the ISP can do no other).
    shutter_us, analogue_gain: fixed exposure time (µs) and analogue gain; both null = auto
        exposure (frames will then differ in brightness).
    colour_gains: fixed white balance (red gain, blue gain); null = auto white balance.
    tolerance: relative difference allowed between what is asked and what the camera reports
        (sensors quantise exposure to whole lines and gains to register steps).
    settle_frames: frames to wait for the controls to take effect before giving up.
    """

    camera: int = pydantic.Field(0, ge=0)
    size: tuple[pydantic.PositiveInt, pydantic.PositiveInt] = (640, 480)
    fps: float = pydantic.Field(30.0, gt=0, le=240)
    rotation: Literal[0, 180] = 0
    hflip: bool = False
    vflip: bool = False
    shutter_us: pydantic.PositiveInt | None = DEFAULT_SHUTTER_US
    analogue_gain: float | None = pydantic.Field(DEFAULT_GAIN, ge=1.0)
    colour_gains: tuple[pydantic.PositiveFloat, pydantic.PositiveFloat] | None = (
        DEFAULT_COLOUR_GAINS
    )
    tolerance: float = pydantic.Field(0.05, gt=0, lt=1)
    settle_frames: int = pydantic.Field(15, ge=1)

    @pydantic.model_validator(mode="after")
    def _exposure_fixed_and_fits(self) -> CameraConfig:
        if (self.shutter_us is None) != (self.analogue_gain is None):
            raise ValueError("shutter_us and analogue_gain are fixed together: give both, or "
                             "set both to null for auto exposure")
        if self.shutter_us is not None and self.shutter_us > self.frame_duration_us:
            raise ValueError(
                f"shutter_us {self.shutter_us} is longer than one frame at fps {self.fps:g} "
                f"({self.frame_duration_us} µs): lower shutter_us or fps"
            )
        return self

    @property
    def frame_duration_us(self) -> int:
        """Duration of one frame, µs."""
        return round(1e6 / self.fps)

    @property
    def flips(self) -> tuple[bool, bool]:
        """(hflip, vflip) after folding in the rotation."""
        rot = self.rotation == 180
        return self.hflip != rot, self.vflip != rot


class MotorPins(Config):
    """One motor on an H-bridge: BCM pins of its two inputs, and of its enable input if any.

    invert: the motor is wired (or mounted) so that "forward" turns it backwards.
    """

    forward: int = pydantic.Field(ge=0, le=27)
    backward: int = pydantic.Field(ge=0, le=27)
    enable: int | None = pydantic.Field(None, ge=0, le=27)
    invert: bool = False


class MotorConfig(Config):
    """Two-wheel differential drive.

    wheel_base: distance between the wheels' contact points, m.
    max_wheel_speed: ground speed of a wheel at full duty (motor value 1.0), m/s; measure it
        (drive straight at value 1 for a known time) — it turns m/s into motor values.
    limits: the same limits as the simulated AGV (planning.drive.DriveLimits).
    command_timeout_s: the motors stop if no command arrives for this long (a hung stack never
        leaves the robot driving).
    """

    left: MotorPins = MotorPins(forward=4, backward=14)
    right: MotorPins = MotorPins(forward=17, backward=18)
    pwm: bool = True
    wheel_base: float = pydantic.Field(0.16, gt=0)
    max_wheel_speed: float = pydantic.Field(0.6, gt=0)
    limits: DriveLimits = DriveLimits()
    command_timeout_s: float = pydantic.Field(0.5, gt=0)

    @pydantic.model_validator(mode="after")
    def _distinct_pins(self) -> MotorConfig:
        pins = [p for m in (self.left, self.right) for p in (m.forward, m.backward, m.enable)
                if p is not None]
        if len(set(pins)) != len(pins):
            raise ValueError(f"motor pins must all differ, got {pins}")
        return self


class LiveConfig(AgentConfig):
    """The robot as the live stack sees it: its agent settings (``matcher``, ``navigator``,
    ``follower``: :class:`planning.settings.AgentConfig`, the model of a scenario's ``agent:``
    section, with the same defaults; ``stereonav pi live --matcher`` overrides the matcher) and:

    camera: where the rig sits, as the simulator's ``agv.camera``
        (:class:`planning.mount.CameraMount`: the LEFT camera's optical centre in the robot
        frame, x forward, y left, origin on the floor below the wheel axle's midpoint; its
        height above the floor and downward pitch).
    map_extent: the map covers x in [-1, map_extent] and y in [-map_extent/2, map_extent/2]
        around the start pose, m (at most 100); map_resolution: m per cell (0.01 to 1).
    map_bounds: instead, the map's rectangle (x_min, x_max, y_min, y_max) in the frame of the
        poses and the goal, m — for poses from outside (``pi live --poses``: motion capture, or
        the simulator's world in a rehearsal); null = ``map_extent`` around the start.
    pose: where the stack's pose comes from (:class:`planning.settings.PoseConfig`; not
        ``truth``, which only the simulator has): ``commands`` (the default: dead reckoning from
        the commands sent), ``wheel_odometry`` (``pose.wheels``: the encoders' ``left_pins``,
        ``right_pins`` and ``wheel_radius``; the wheel base is ``motors.wheel_base``) or
        ``visual_odometry``; ``pi live --poses`` overrides it.
    The navigator's ``inflation.inscribed_radius`` (half the robot's width) and
    ``circumscribed_radius`` (the disc it sweeps turning in place) are the robot's, as written
    (the simulator sets them from the AGV's footprint).
    """

    camera: CameraMount = CameraMount()
    pose: PoseConfig = PoseConfig(source="commands")
    map_extent: float = pydantic.Field(8.0, gt=1, le=100)
    map_resolution: float = pydantic.Field(0.05, ge=0.01, le=1)
    map_bounds: tuple[float, float, float, float] | None = None

    @pydantic.field_validator("pose")
    @classmethod
    def _pose(cls, pose: PoseConfig) -> PoseConfig:
        wheels = pose.wheels
        if pose.source == "truth":
            raise ValueError("source 'truth' is the simulator's; a robot has 'commands', "
                             "'wheel_odometry' or 'visual_odometry'")
        if pose.uses_wheels and (wheels.left_pins is None or wheels.right_pins is None
                            or wheels.wheel_radius is None):
            raise ValueError("wheel odometry on the Pi needs wheels.left_pins, "
                             "wheels.right_pins and wheels.wheel_radius")
        return pose

    @pydantic.model_validator(mode="after")
    def _bounds(self) -> LiveConfig:
        if self.map_bounds is not None:
            x0, x1, y0, y1 = self.map_bounds
            if not (x0 < x1 and y0 < y1):
                raise ValueError(f"map_bounds must be (x_min, x_max, y_min, y_max) with "
                                 f"min < max, got {list(self.map_bounds)}")
            if (x1 - x0) * (y1 - y0) / self.map_resolution ** 2 > MAX_MAP_CELLS:
                raise ValueError(f"map_bounds {list(self.map_bounds)} at map_resolution "
                                 f"{self.map_resolution:g} m would need more than "
                                 f"{MAX_MAP_CELLS:.3g} cells")
        return self


class PiConfig(Config):
    """The whole rig as seen from one Pi.

    role: "stereo" — both cameras on this Pi (Pi 5 / Compute Module, CSI0 and CSI1);
        "left" / "right" — this Pi carries one camera of a two-Pi rig (the seeds' set-up).
    left, right: the two cameras (on a two-Pi rig each Pi uses the entry of its role).
    pair_tolerance_s: largest |t_right - t_left| accepted for a stereo pair, s; null = half a
        frame period (free-running sensors are never further apart than that from some frame).
    button_pin: BCM pin of the push button (to GND; internal pull-up), for calibration stills
        and for starting a stream on both Pis at once.
    button_bounce_s: debounce time of the button, s (null = none).
    chessboard: calibration pattern, INNER corners (columns, rows): a 10x7-square board is 9x6.
    motors: the drive, if the robot has one.
    live: the robot's geometry and planner settings for ``stereonav pi live``.
    """

    role: Literal["stereo", "left", "right"] = "stereo"
    left: CameraConfig = CameraConfig(camera=0)
    right: CameraConfig = CameraConfig(camera=1)
    pair_tolerance_s: float | None = pydantic.Field(None, gt=0)
    button_pin: int = pydantic.Field(2, ge=0, le=27)
    button_bounce_s: float | None = pydantic.Field(0.05, ge=0)
    chessboard: tuple[pydantic.PositiveInt, pydantic.PositiveInt] = (9, 6)
    motors: MotorConfig | None = None
    live: LiveConfig = LiveConfig()

    @pydantic.field_validator("chessboard")
    @classmethod
    def _pattern(cls, v: tuple[int, int]) -> tuple[int, int]:
        try:
            return check_pattern(v)
        except ConfigError as exc:
            raise ValueError(str(exc)) from None

    @pydantic.model_validator(mode="after")
    def _consistent(self) -> PiConfig:
        if self.role == "stereo":
            if self.left.camera == self.right.camera:
                raise ValueError(f"left.camera and right.camera are both {self.left.camera}: "
                                 "a stereo Pi needs two cameras")
            if self.left.size != self.right.size or self.left.fps != self.right.fps:
                raise ValueError("left and right cameras must have the same size and fps")
        if self.motors is not None:
            motor_pins = {self.motors.left.forward, self.motors.left.backward,
                          self.motors.right.forward, self.motors.right.backward,
                          self.motors.left.enable, self.motors.right.enable}
            if self.button_pin in motor_pins:
                raise ValueError(f"button_pin {self.button_pin} is also a motor pin")
        return self

    def cameras(self) -> dict[str, CameraConfig]:
        """The cameras this Pi drives, by side: both for role "stereo", else the role's one."""
        if self.role == "stereo":
            return {"left": self.left, "right": self.right}
        return {self.role: getattr(self, self.role)}

    def tolerance_s(self) -> float:
        """The pairing tolerance, s."""
        return self.pair_tolerance_s or 0.5 / self.left.fps


def load_pi_config(path: str | os.PathLike[str] | None) -> PiConfig:
    """The rig configuration from a YAML file; None gives the defaults."""
    return PiConfig() if path is None else load_config(PiConfig, path)
