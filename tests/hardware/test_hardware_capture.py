"""Capture tools on the fake camera and gpiozero's MockFactory: streams and calibration stills."""

import threading
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
from gpiozero.pins.mock import MockFactory
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hardware import capture
from hardware.camera_config import CameraConfig
from hardware.capture import (
    ButtonPresses,
    StillsWriter,
    board_visible,
    camera_grabber,
    capture_stills,
    next_free_number,
    open_button,
    record_stream,
    stereo_grabber,
    write_new_file,
)
from hardware.fakes import FakeBackend, chessboard_image, textured_image
from hardware.picamera import PiCameraSource, PiStereoSource
from hardware.recording import read_index, read_meta
from stereo.errors import InputFileError

SMALL = {"size": (96, 72), "fps": 50.0, "shutter_us": 5000, "settle_frames": 2}


def chessboard(size=(320, 240)):
    return chessboard_image(size, (9, 6))


# -- chessboard feedback ------------------------------------------------------------------------
def test_board_visible_finds_the_inner_corner_pattern_only():
    img = chessboard()
    assert board_visible(img, (9, 6))
    assert not board_visible(img, (8, 6))  # a wrong pattern is not "visible"
    assert not board_visible(textured_image((320, 240)), (9, 6))
    big = cv2.resize(img, (1280, 960), interpolation=cv2.INTER_NEAREST)
    assert board_visible(big, (9, 6))  # checked on a downscaled copy


# -- numbering never overwrites -----------------------------------------------------------------
def test_next_free_number_follows_the_highest_existing_still(tmp_path):
    (tmp_path / "left").mkdir()
    (tmp_path / "right").mkdir()
    for name in ("left/0000.png", "left/0003.png", "right/0007.jpg", "right/notes.txt",
                 "left/12a.png"):
        (tmp_path / name).write_bytes(b"x")
    assert next_free_number([tmp_path / "left", tmp_path / "right"]) == 8
    assert next_free_number([tmp_path / "missing"]) == 0


def test_write_new_file_never_replaces_an_existing_file(tmp_path):
    p = tmp_path / "0001.png"
    assert write_new_file(p, b"first")
    assert not write_new_file(p, b"second")
    assert p.read_bytes() == b"first"
    assert sorted(x.name for x in tmp_path.iterdir()) == ["0001.png"]  # no temporary left


@settings(max_examples=25, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(existing=st.dictionaries(st.sampled_from(["left", "right"]),
                                st.sets(st.integers(0, 30), max_size=6), max_size=2),
       views=st.integers(1, 4))
def test_stills_numbering_never_overwrites(tmp_path_factory, existing, views):
    out = tmp_path_factory.mktemp("stills")
    before = {}
    for side, numbers in existing.items():
        (out / side).mkdir()
        for n in numbers:
            path = out / side / f"{n:04d}.png"
            path.write_bytes(f"old {side} {n}".encode())
            before[path] = path.read_bytes()
    writer = StillsWriter(out, ["left", "right"], (9, 6))
    img = textured_image((32, 24))
    results = [writer.save({"left": img, "right": img}) for _ in range(views)]
    highest = max((n for ns in existing.values() for n in ns), default=-1)
    assert [r.number for r in results] == list(range(highest + 1, highest + 1 + views))
    assert all(p.read_bytes() == data for p, data in before.items())
    for r in results:
        assert r.paths["left"].name == r.paths["right"].name
        np.testing.assert_array_equal(cv2.imread(str(r.paths["left"]))[..., ::-1], img)


def test_a_file_appearing_meanwhile_moves_the_view_to_the_next_number(tmp_path, monkeypatch):
    writer = StillsWriter(tmp_path, ["left", "right"], (9, 6))
    real = capture.next_free_number

    def stale(folders):  # another process took number 0 on the right after we looked
        n = real(folders)
        (tmp_path / "right").mkdir(exist_ok=True)
        (tmp_path / "right" / "0000.png").write_bytes(b"theirs")
        return n

    monkeypatch.setattr(capture, "next_free_number", stale)
    img = textured_image((32, 24))
    result = writer.save({"left": img, "right": img})
    assert result.number == 1
    assert (tmp_path / "right" / "0000.png").read_bytes() == b"theirs"
    assert not (tmp_path / "left" / "0000.png").exists()


# -- button-driven stills -----------------------------------------------------------------------
def board_left_only(camera, k, size):
    return chessboard(size) if camera == 0 else textured_image(size, seed=camera)


def test_one_pair_per_button_press_with_board_feedback(tmp_path):
    pins = MockFactory()
    button = open_button(5, None, pin_factory=pins)
    presses = ButtonPresses(button, limit=3)
    for _ in range(3):  # presses queue up while the capture is busy
        button.pin.drive_low()
        button.pin.drive_high()
    backend = FakeBackend(cameras=2, scene=board_left_only)
    cfg = {**SMALL, "size": (320, 240)}
    with PiStereoSource.open(CameraConfig(camera=0, **cfg), CameraConfig(camera=1, **cfg),
                             0.01, backend=backend) as src:
        writer = StillsWriter(tmp_path, ["left", "right"], (9, 6))
        results = list(capture_stills(stereo_grabber(src), writer,
                                      presses))
    assert [r.number for r in results] == [0, 1, 2]
    assert all(r.board == {"left": True, "right": False} for r in results)
    assert "left: board found, right: NO BOARD  -> retake" in str(results[0])
    assert sorted(p.name for p in (tmp_path / "right").iterdir()) == [
        "0000.png", "0001.png", "0002.png"]
    assert button.when_pressed is None  # handler removed afterwards


def test_grabbed_view_is_exposed_after_the_press(tmp_path):
    backend = FakeBackend(cameras=1)
    with PiCameraSource(CameraConfig(**SMALL), backend=backend) as cam:
        stale = cam.read()
        press = time.monotonic_ns()
        view = camera_grabber("left", cam)(press)
        fresh = cam.read()
    assert set(view) == {"left"}
    assert stale.t * 1e9 < press <= (fresh.t - 1 / 50) * 1e9 + 1e6


def test_button_presses_end_on_stop():
    pins = MockFactory()
    button = open_button(6, None, pin_factory=pins)
    stop = threading.Event()
    stop.set()
    assert list(ButtonPresses(button, stop=stop, poll_s=0.01)) == []


# -- streams -------------------------------------------------------------------------------------
def test_stream_records_decodable_frames_with_index_and_start_time(tmp_path):
    backend = FakeBackend(cameras=2, drop_every=5)
    cams = {side: PiCameraSource(CameraConfig(camera=i, **SMALL), backend=backend, name=side)
            for i, side in enumerate(("left", "right"))}
    seen = []
    try:
        stats = record_stream(cams, tmp_path, seconds=0.4, start_ns=123_000_000_000,
                              on_frame=lambda side, seq, path, t: seen.append((side, seq)))
    finally:
        for c in cams.values():
            c.close()
    for side in ("left", "right"):
        s = stats[side]
        entries = read_index(tmp_path / side)
        assert len(entries) == s.frames >= 5
        assert [e.seq for e in entries] == list(range(s.frames))
        times = np.array([e.t for e in entries])
        assert np.all(np.diff(times) > 0)
        # every 5th sensor frame is dropped: the gaps show it and the count says it
        assert s.dropped == int(np.sum(np.round(np.diff(times) * 50) - 1)) >= 1
        assert s.fps == pytest.approx((s.frames - 1) / (times[-1] - times[0]))
        img = cv2.imread(str(tmp_path / side / entries[-1].file))
        assert img.shape == (72, 96, 3)
        meta = read_meta(tmp_path / side)
        assert meta["start_t"] == 123.0 and meta["frames"] == s.frames
        assert meta["nominal_fps"] == 50.0 and meta["side"] == side
        assert sum(1 for x in seen if x[0] == side) == s.frames
    assert not list(Path(tmp_path).rglob("*.tmp"))


def test_stream_refuses_a_folder_that_holds_a_recording(tmp_path):
    (tmp_path / "left").mkdir()
    (tmp_path / "left" / "000000.jpg").write_bytes(b"x")
    cam = PiCameraSource(CameraConfig(**SMALL), backend=FakeBackend(cameras=1), name="left")
    with cam, pytest.raises(InputFileError, match="already holds a recording"):
        record_stream({"left": cam}, tmp_path, seconds=0.1)
    assert (tmp_path / "left" / "000000.jpg").read_bytes() == b"x"


def test_an_error_in_the_encoder_thread_stops_the_stream_and_is_raised(tmp_path, monkeypatch):
    def full(path, data):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("hardware.mjpeg.write_bytes_atomic", full)
    cam = PiCameraSource(CameraConfig(**SMALL), backend=FakeBackend(cameras=1), name="left")
    with cam, pytest.raises(InputFileError, match="No space left on device"):
        record_stream({"left": cam}, tmp_path, seconds=5.0)
    assert read_meta(tmp_path / "left")["frames"] == 0
