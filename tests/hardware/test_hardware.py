"""Pi adapters without a Pi: configuration, the picamera2 adapters on the fake, the motors on
gpiozero's MockFactory."""

import time
from pathlib import Path

import numpy as np
import pytest
from gpiozero.pins.mock import MockFactory, MockPWMPin

from hardware.camera_config import CameraConfig, MotorConfig, MotorPins, PiConfig, load_pi_config
from hardware.fakes import FakeBackend, textured_image
from hardware.motors import GpioDrive, limit_command, motor_values
from hardware.picamera import CameraFrame, PiCameraSource, PiStereoSource
from planning.drive import Drive, DriveLimits
from stereo.config import parse_config
from stereo.errors import ConfigError, HardwareError

EXAMPLE = Path(__file__).resolve().parents[2] / "hardware" / "example-pi.yaml"
SMALL = {"size": (64, 48), "fps": 100.0, "shutter_us": 5000, "settle_frames": 3}


def small(camera=0, **kw) -> CameraConfig:
    return CameraConfig(camera=camera, **{**SMALL, **kw})


# -- configuration ------------------------------------------------------------------------------
def test_example_config_loads_with_motors_and_both_cameras():
    cfg = load_pi_config(EXAMPLE)
    assert cfg.role == "stereo" and set(cfg.cameras()) == {"left", "right"}
    assert cfg.motors is not None and cfg.motors.limits == DriveLimits()
    assert cfg.tolerance_s() == pytest.approx(0.5 / cfg.left.fps)


@pytest.mark.parametrize(("data", "message"), [
    ({"left": {"shutter_us": 40000, "fps": 30}}, r"left: .*shutter_us 40000 is longer than"),
    ({"left": {"shutter_us": None}}, r"shutter_us and analogue_gain are fixed together"),
    ({"right": {"camera": 0}}, r"both 0: a stereo Pi needs two cameras"),
    ({"motors": {"left": {"forward": 2, "backward": 3}}}, r"button_pin 2 is also a motor pin"),
    ({"motors": {"limits": {"max_v": -1}}}, r"motors.limits.max_v: .*greater than 0 \(got -1\)"),
    ({"left": {"rotation": 90}}, r"left.rotation"),
    ({"chessbord": [9, 6]}, r"chessbord: unknown field"),
])
def test_bad_config_names_the_field(data, message):
    with pytest.raises(ConfigError, match=message):
        parse_config(PiConfig, data, "pi.yaml")


def test_rotation_180_is_both_flips():
    assert CameraConfig(rotation=180).flips == (True, True)
    assert CameraConfig(rotation=180, hflip=True).flips == (False, True)


# -- one camera ---------------------------------------------------------------------------------
def test_missing_picamera2_says_how_to_install_it():
    with pytest.raises(HardwareError) as err:
        PiCameraSource(small())
    assert "sudo apt install python3-picamera2" in str(err.value)
    assert "--system-site-packages" in str(err.value)


def test_no_camera_attached_is_a_clear_error():
    with pytest.raises(HardwareError, match=r"no camera number 0 \(cameras found: none\)"):
        PiCameraSource(small(), backend=FakeBackend(cameras=0))


def static_scene(camera, k, size):
    return textured_image(size, seed=camera)


def test_settings_are_applied_and_frames_are_rgb_of_the_asked_size():
    backend = FakeBackend(cameras=1, scene=static_scene)
    with PiCameraSource(small(colour_gains=(1.7, 1.4)), backend=backend) as cam:
        fake = backend.opened[0]
        assert fake.controls["AeEnable"] is False and fake.controls["AwbEnable"] is False
        assert fake.controls["ExposureTime"] == 5000
        assert fake.controls["ColourGains"] == (1.7, 1.4)
        assert fake.controls["FrameDurationLimits"] == (10_000, 10_000)
        assert fake.config["main"]["format"] == "BGR888"  # picamera2's name for [R, G, B]
        frames = [cam.read() for _ in range(3)]
    for f in frames:  # the camera's RGB array, unchanged
        np.testing.assert_array_equal(f.image, textured_image((64, 48), seed=0))
    assert [f.index for f in frames] == [0, 1, 2]
    periods = np.diff([f.t for f in frames]) / 0.01  # whole periods (more if the reader lagged)
    assert np.all(periods >= 1 - 1e-6) and periods == pytest.approx(np.round(periods), abs=1e-4)
    assert backend.closed == [0]


def test_rotation_reaches_the_camera_and_turns_the_image():
    plain, turned = FakeBackend(cameras=1, scene=static_scene), FakeBackend(cameras=1,
                                                                            scene=static_scene)
    with PiCameraSource(small(), backend=plain) as a, \
            PiCameraSource(small(rotation=180), backend=turned) as b:
        fa, fb = a.read(), b.read()
    tf = turned.opened[0].config["transform"]
    assert (tf.hflip, tf.vflip) == (1, 1)
    np.testing.assert_array_equal(fb.image, fa.image[::-1, ::-1])


@pytest.mark.parametrize(("backend", "message"), [
    (FakeBackend(cameras=1, clamp={"ExposureTime": 3000}),
     r"ExposureTime asked 5000, camera reports 3000 \(tolerance 5%\)"),
    (FakeBackend(cameras=1, clamp={"AnalogueGain": 1.5}), r"AnalogueGain asked 2.0"),
    (FakeBackend(cameras=1, size_override={0: (64, 64)}),
     r"size asked 64x48, camera configured 64x64"),
])
def test_a_camera_that_does_not_deliver_what_was_asked_is_refused(backend, message):
    with pytest.raises(HardwareError, match=message):
        PiCameraSource(small(), backend=backend)
    assert backend.closed == [0]  # and released


def test_auto_exposure_is_left_alone_but_still_verified():
    backend = FakeBackend(cameras=1)
    with PiCameraSource(small(shutter_us=None, analogue_gain=None, colour_gains=None),
                        backend=backend):
        assert "AeEnable" not in backend.opened[0].controls
        assert "ColourGains" not in backend.opened[0].controls


def test_fixed_exposure_is_verified_against_metadata_not_trusted():
    class ForgetsAe(FakeBackend):  # an adapter bug or a driver that ignores AeEnable
        def open(self, n):
            cam = super().open(n)
            cam.set_controls = lambda c: None
            original = cam.configure
            cam.configure = lambda cfg: (original(cfg), cam.controls.pop("AeEnable", None))
            return cam

    with pytest.raises(HardwareError, match="ExposureTime asked 5000, camera reports 12345"):
        PiCameraSource(small(), backend=ForgetsAe(cameras=1))


# -- two cameras on one Pi -----------------------------------------------------------------------
def test_stereo_source_pairs_by_timestamp_and_reports_the_skew():
    backend = FakeBackend(cameras=2, start_offset_s={1: 0.002})  # right 2 ms behind
    with PiStereoSource.open(small(0), small(1), tolerance_s=0.003, backend=backend) as src:
        frames = [f for _, f in zip(range(6), src, strict=False)]
        report = src.report()
    assert [f.index for f in frames] == list(range(6))
    assert [f.skew for f in frames] == pytest.approx([0.002] * 6, abs=1e-6)
    assert report.pairs == 6
    assert report.mean_skew_s == pytest.approx(0.002, abs=1e-6)
    assert report.max_abs_skew_s == pytest.approx(0.002, abs=1e-6)
    assert frames[0].left.shape == frames[0].right.shape == (48, 64, 3)


class ScriptedCamera:
    """A camera whose frames have given timestamps (s)."""

    def __init__(self, times):
        self.times = iter(times)
        self.closed = False

    def read(self):
        t = next(self.times)
        return CameraFrame(np.full((2, 2, 3), int(t * 1000) % 256, np.uint8), t, 0, {})

    def close(self):
        self.closed = True


def test_stereo_source_drops_the_older_frame_to_stay_in_step():
    left = ScriptedCamera([0.000, 0.010, 0.020, 0.030, 0.040])
    right = ScriptedCamera([0.012, 0.022, 0.042, 0.052])  # no partner for left 0 and 30 ms
    with PiStereoSource(left, right, tolerance_s=0.003) as src:
        pairs = [(f.t_left, f.t_right) for f in (src.read(), src.read(), src.read())]
        report = src.report()
    assert pairs == [(0.010, 0.012), (0.020, 0.022), (0.040, 0.042)]
    assert (report.dropped_left, report.dropped_right) == (2, 0)
    assert report.mean_skew_s == pytest.approx(0.002)
    assert left.closed and right.closed


def test_stereo_source_refuses_cameras_that_never_line_up():
    backend = FakeBackend(cameras=2, start_offset_s={1: 0.005})  # half a period apart
    with PiStereoSource.open(small(0), small(1), tolerance_s=0.001,
                             backend=backend) as src, \
            pytest.raises(HardwareError, match=r"stay 5.0 ms apart .* same fps"):
        src.read()
    assert sorted(backend.closed) == [0, 1]


def test_stereo_source_closes_the_left_camera_when_the_right_fails():
    backend = FakeBackend(cameras=1)
    with pytest.raises(HardwareError, match="right: no camera number 1"):
        PiStereoSource.open(small(0), small(1), 0.005, backend=backend)
    assert backend.closed == [0]


# -- motors -------------------------------------------------------------------------------------
class Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


@pytest.fixture
def pins():
    return MockFactory(pin_class=MockPWMPin)


MOTORS = MotorConfig(left=MotorPins(forward=4, backward=14), right=MotorPins(forward=17,
                     backward=18), wheel_base=0.2, max_wheel_speed=0.5,
                     limits=DriveLimits(max_v=0.4, max_omega=2.0, max_accel=1.0, max_alpha=4.0),
                     command_timeout_s=60.0)  # the watchdog has its own test


def test_gpio_drive_is_a_drive_and_turns_v_omega_into_wheel_values(pins):
    clock = Clock()
    with GpioDrive(MOTORS, pin_factory=pins, clock=clock) as drive:
        assert isinstance(drive, Drive)
        drive.command(0.0, 0.0)
        clock.t = 1.0
        drive.command(0.2, 1.0)  # wheels at 0.2 -/+ 1.0 * 0.1 m/s
        assert drive.value == pytest.approx((0.2, 0.6))
        assert pins.pin(4).state == pytest.approx(0.2) and pins.pin(14).state == 0
        assert pins.pin(17).state == pytest.approx(0.6)
        clock.t = 2.0
        drive.command(-0.2, 0.0)
        assert pins.pin(14).state == pytest.approx(0.4) and pins.pin(4).state == 0


def test_gpio_drive_applies_the_simulator_limits(pins):
    clock = Clock()
    with GpioDrive(MOTORS, pin_factory=pins, clock=clock) as drive:
        drive.command(5.0, 0.0)
        assert drive.state == (0.0, 0.0)  # from rest, no time has passed: no speed yet
        clock.t = 0.1
        drive.command(5.0, 0.0)
        assert drive.state == pytest.approx((0.1, 0.0))  # max_accel 1 m/s² for 0.1 s
        clock.t = 10.0
        drive.command(5.0, -9.0)
        assert drive.state == pytest.approx((0.4, -2.0))  # clamped to max_v, max_omega
        # 0.4 + 2.0*0.1 = 0.6 m/s > 0.5 at full duty: both wheels scale, curvature is kept
        assert drive.value == pytest.approx((1.0, 0.2 / 0.6))


def test_limit_command_matches_drive_limits_semantics():
    lim = DriveLimits(max_v=0.5, max_omega=1.0, max_accel=2.0, max_alpha=1.0)
    assert limit_command(1.0, -3.0, (0.0, 0.0), 10.0, lim) == (0.5, -1.0)
    assert limit_command(0.5, 1.0, (0.1, 0.0), 0.1, lim) == pytest.approx((0.3, 0.1))
    assert motor_values(0.0, 1.0, 0.2, 0.5) == pytest.approx((-0.2, 0.2))


def test_inverted_motor_turns_the_other_way(pins):
    cfg = MOTORS.model_copy(update={"left": MotorPins(forward=4, backward=14, invert=True)})
    clock = Clock()
    with GpioDrive(cfg, pin_factory=pins, clock=clock) as drive:
        drive.command(0.0, 0.0)
        clock.t = 1.0
        drive.command(0.25, 0.0)
        assert drive.value == pytest.approx((-0.5, 0.5))


def test_motors_stop_when_the_block_ends_by_an_error(pins):
    clock = Clock()
    with pytest.raises(RuntimeError, match="stack failed"), \
            GpioDrive(MOTORS, pin_factory=pins, clock=clock) as drive:
        drive.command(0.0, 0.0)
        clock.t = 1.0
        drive.command(0.3, 0.0)
        assert pins.pin(4).state > 0
        raise RuntimeError("stack failed")
    assert pins.pin(4).state == 0 and pins.pin(17).state == 0
    assert drive.robot.closed


def test_motors_stop_at_exit_and_when_commands_stop_coming(pins):
    clock = Clock()
    cfg = MOTORS.model_copy(update={"command_timeout_s": 0.05})
    drive = GpioDrive(cfg, pin_factory=pins, clock=clock)
    drive.command(0.0, 0.0)
    clock.t = 1.0
    drive.command(0.3, 0.0)
    assert pins.pin(4).state > 0
    deadline = time.monotonic() + 2.0
    while pins.pin(4).state != 0 and time.monotonic() < deadline:  # the watchdog fires
        time.sleep(0.01)
    assert pins.pin(4).state == 0 and drive.state == (0.0, 0.0)
    clock.t = 2.0
    drive.command(0.0, 0.0)
    clock.t = 3.0
    drive.command(0.3, 0.0)
    drive._atexit()  # what atexit runs if the program ends without closing
    assert pins.pin(4).state == 0 and drive.robot.closed
