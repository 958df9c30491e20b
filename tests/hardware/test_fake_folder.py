"""Fake cameras fed by a folder (``--fake-from``): what they serve, when, and what they refuse.

The folders are made here (no simulator): frame k of a stream is a flat grey of level
``LEVEL * (k + 1)``, so which frame a camera showed can be read back even from a JPEG.
"""

import json

import numpy as np
import pytest

from hardware.camera_config import LiveConfig
from hardware.fakes import chessboard_image
from hardware.live import live_grid
from hardware.recording import read_index
from hardware.replay import FolderSource, PoseLog
from stereo.console import main
from stereo.frame import StereoFrame
from stereo.io import read_image, write_image

SIZE = (96, 72)
FPS = 20
LEVEL = 12
CAMERA = {"size": list(SIZE), "fps": FPS, "shutter_us": 5000, "settle_frames": 2}


def grey(level: int, size=SIZE) -> np.ndarray:
    return np.full((size[1], size[0], 3), level, np.uint8)


def stream_folder(root, frames: int, *, skew_s: float = 0.0, size=SIZE):
    for k in range(frames):
        for side in ("left", "right"):
            write_image(root / side / f"{k:06d}.png", grey(LEVEL * (k + 1), size))
    (root / "poses.jsonl").write_text("".join(
        json.dumps({"index": k, "t_left": k / FPS, "t_right": k / FPS + skew_s,
                    "x": 0.1 * k, "y": 0.0, "yaw": 0.0}) + "\n" for k in range(frames)))
    return root


def shown(path) -> int:
    """The frame a recorded image shows (from its grey level)."""
    return round(float(read_image(path).mean()) / LEVEL) - 1


def test_calib_serves_one_view_per_press_in_order(tmp_path, config, capsys):
    session = tmp_path / "session"
    views = [np.roll(chessboard_image(SIZE, (5, 4)), 3 * i, axis=1) for i in range(3)]
    for i, view in enumerate(views):
        write_image(session / "left" / f"{i:03d}.png", view)
        write_image(session / "right" / f"{i:03d}.png", np.roll(view, -2, axis=1))
    out = tmp_path / "calib"
    assert main(["pi", "calib", "--fake-from", str(session), "--config", config,
                 "--out", str(out)]) == 0  # --count: every view of the folder
    assert "3 views saved" in capsys.readouterr().out
    for i, view in enumerate(views):
        assert np.array_equal(read_image(out / "left" / f"{i:04d}.png"), view)
        assert np.array_equal(read_image(out / "right" / f"{i:04d}.png"),
                              np.roll(view, -2, axis=1))


def test_stream_replays_the_world_in_time_on_both_cameras(tmp_path, config, capsys):
    world = stream_folder(tmp_path / "world", 12, skew_s=0.004)
    out = tmp_path / "rec"
    assert main(["pi", "stream", "--fake-from", str(world), "--config", config,
                 "--out", str(out)]) == 0  # --seconds: the folder's length
    assert main(["pi", "pair", str(out / "left"), str(out / "right"), "--out",
                 str(tmp_path / "paired")]) == 0
    capsys.readouterr()
    paired = tmp_path / "paired"
    source = FolderSource(paired, fps=FPS)
    seen = []
    for frame_pair in source.pairs:
        left, right = shown(frame_pair.left), shown(frame_pair.right)
        assert left == right  # one world: both cameras show the same frame at one time
        seen.append(left)
    # the world starts with the recording, in order, at the frame rate (a frame exposed just
    # before the start shows frame 0; a loaded machine may drop frames, never reorder them)
    assert seen[0] == 0 and seen == sorted(seen) and len(seen) >= 8
    meta = json.loads((paired / "pairing.json").read_text())
    assert meta["skew_mean_s"] == pytest.approx(0.004, abs=1e-3)  # the folder's skew
    index = read_index(out / "left")
    t = np.array([e.t for e in index]) - meta["start_t"]
    for entry, t_rel in zip(index, t, strict=True):  # the frame shown is the one of its time
        assert shown(out / "left" / entry.file) == max(int(np.floor(t_rel * FPS + 1e-6)), 0)
    assert (out / "left" / index[0].file).read_bytes()[:2] == b"\xff\xd8"  # JPEG


def test_live_poses_come_from_the_file_by_time(tmp_path):
    world = stream_folder(tmp_path / "world", 5)
    poses = PoseLog(world / "poses.jsonl", start_t=100.0)
    frame = StereoFrame(grey(0), grey(0), 100.0 + 2.5 / FPS, 100.0 + 2.5 / FPS, index=7)
    assert poses.pose(frame).tolist() == [0.2, 0.0, 0.0]  # the latest at or before
    before = StereoFrame(grey(0), grey(0), 99.0, 99.0, index=0)
    assert poses.pose(before).tolist() == [0.0, 0.0, 0.0]
    lazy = PoseLog(world / "poses.jsonl")  # no start: the first frame's time is 0
    assert lazy.pose(StereoFrame(grey(0), grey(0), 5.0, 5.0)).tolist() == [0.0, 0.0, 0.0]
    assert lazy.pose(StereoFrame(grey(0), grey(0), 5.0 + 4 / FPS, 5.0)).tolist() == [
        pytest.approx(0.4), 0.0, 0.0]


def test_live_map_bounds_give_the_map_in_the_poses_frame():
    cfg = LiveConfig(map_bounds=(-1.0, 3.0, -1.5, 1.5), map_resolution=0.05)
    grid = live_grid(cfg)
    assert grid.extent == pytest.approx((-1.0, 3.0, -1.5, 1.5))
    assert grid.shape == (60, 80)
    with pytest.raises(ValueError, match="min < max"):
        LiveConfig(map_bounds=(1.0, 0.0, -1.0, 1.0))


def _only_left(root):
    write_image(root / "left" / "000.png", grey(10))
    return root


def _mismatched(root):
    stream_folder(root, 3)
    (root / "right" / "000002.png").unlink()
    return root


def _small(root):
    return stream_folder(root, 2, size=(48, 36))


@pytest.mark.parametrize(("make", "args", "message"), [
    (lambda root: root / "nowhere", ["pi", "calib"], "nowhere: fake camera folder not found"),
    (_only_left, ["pi", "calib"], "no right/ folder: --fake-from expects left/ and right/"),
    (_mismatched, ["pi", "stream"],
     "3 left and 2 right images, 1 without a partner of the same name (000002.png first)"),
    (lambda root: stream_folder(root, 2), ["pi", "calib", "--count", "5"],
     "2 frame pairs, fewer than --count asks for (5)"),
    (lambda root: stream_folder(root, 2), ["pi", "stream", "--seconds", "1"],
     "2 frame pairs, fewer than --seconds 1 at 20 fps asks for (20)"),
    (_small, ["pi", "stream"], "frames are 48x36 px but left.size of"),
])
def test_bad_folders_are_one_line_errors_naming_the_folder(tmp_path, config, capsys, make,
                                                          args, message):
    folder = make(tmp_path / "sim")
    out = tmp_path / "out"
    assert main([*args, "--fake-from", str(folder), "--config", config, "--out",
                 str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(tmp_path / "sim") in err and message in err, err
    assert not out.exists()
