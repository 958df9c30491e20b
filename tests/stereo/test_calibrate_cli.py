"""``stereonav calibrate``: outputs on success; one line, exit 2 and no output on bad input."""

import shutil

import cv2
import numpy as np
import pytest
from synthetic_chessboard import board_poses, default_rig, write_session

from stereo.console import main
from stereo.stereo_calibration import check_calibration, load_calibration

PATTERN, SQUARE = (9, 6), 0.04
RIG = default_rig()


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli_session")
    rng = np.random.default_rng(11)
    write_session(folder, RIG, PATTERN, SQUARE, board_poses(RIG, PATTERN, SQUARE, 7, rng), rng)
    return folder


@pytest.fixture(scope="module")
def one_pair(session, tmp_path_factory):
    """Enough for errors found before calibrating (a failed detection costs ~0.5 s an image)."""
    folder = tmp_path_factory.mktemp("one_pair")
    for side in ("left", "right"):
        (folder / side).mkdir()
        for name in ("view_00.png",):
            shutil.copy(session / side / name, folder / side)
    return folder


def run(capsys, *argv):
    status = main(["calibrate", *map(str, argv)])
    out, err = capsys.readouterr()
    return status, out, err


def test_calibrate_writes_calibration_preview_and_ros_files(session, tmp_path, capsys):
    out_yaml, preview, ros = tmp_path / "calib.yaml", tmp_path / "rect.png", tmp_path / "ros"
    status, out, err = run(capsys, session, "--pattern", "9x6", "--square", SQUARE, "--out",
                           out_yaml, "--preview", preview, "--ros-dir", ros)
    assert status == 0, err
    for part in ("view_06.png", "left px", "stereo variant", "(chosen)", "Rectified epipolar",
                 "Baseline: 0.12", "Coverage", "left  X    [", f"wrote {out_yaml}"):
        assert part in out
    calib = load_calibration(out_yaml)
    check_calibration(calib)
    assert calib.baseline == pytest.approx(0.12, rel=0.01)
    img = cv2.imread(str(preview))
    assert img.shape == (480, 1280, 3)
    assert (img[16, :, 1] == 255).all() and (img[16, :, 0] == 0).all()  # a horizontal line
    assert sorted(p.name for p in ros.iterdir()) == ["left.yaml", "right.yaml"]


def _copy(session, folder):
    shutil.copytree(session, folder)
    return folder


def _bad_image(folder):
    (folder / "left" / "view_02.png").write_bytes(b"not a png")
    return "left/view_02.png: not an image file OpenCV can decode"


def _other_size(folder):
    img = cv2.imread(str(folder / "right" / "view_04.png"))
    cv2.imwrite(str(folder / "right" / "view_04.png"), cv2.resize(img, (320, 240)))
    return "right/view_04.png: image is 320x240 px but"


def _few_boards(folder):
    for i in (1, 3, 5):
        (folder / "right" / f"view_{i:02d}.png").unlink()
    return "only 4 usable chessboard pairs (at least 5 needed"


@pytest.mark.parametrize("damage", [_bad_image, _other_size, _few_boards])
def test_bad_folders_fail_in_one_line_without_output(session, tmp_path, capsys, damage):
    folder = _copy(session, tmp_path / "s")
    expected = damage(folder)
    out_yaml = tmp_path / "calib.yaml"
    out_yaml.write_text("previous")
    status, _, err = run(capsys, folder, "--pattern", "9x6", "--square", "0.04", "--out", out_yaml,
                         "--preview", tmp_path / "p.png", "--ros-dir", tmp_path / "ros")
    assert status == 2
    assert len(err.strip().splitlines()) == 1 and err.startswith("stereonav calibrate: error: ")
    assert expected in err
    assert out_yaml.read_text() == "previous"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["calib.yaml", "s"]


@pytest.mark.parametrize(("args", "expected"), [
    (["--pattern", "9by6", "--square", "0.04"], "--pattern: expected COLSxROWS inner corners"),
    (["--pattern", "7x7", "--square", "0.04"], "pattern 7x7: a square pattern of inner corners"),
    (["--pattern", "9x6", "--square", "abc"], "--square: expected the side of a square in metres"),
    (["--pattern", "9x6", "--square", "-0.02"], "--square: expected"),
    (["--pattern", "10x7", "--square", "0.04"],
     "10x7 inner corners found in none of the 1 pair (the pattern counts INNER"),
    (["--pattern", "9x6", "--square", "0.04", "--preview", "x.gif"],
     "--preview x.gif: expected a file ending in"),
])
def test_bad_options_fail_in_one_line_without_output(one_pair, tmp_path, capsys, args, expected):
    out_yaml = tmp_path / "calib.yaml"
    status, _, err = run(capsys, one_pair, *args, "--out", out_yaml)
    assert status == 2
    assert len(err.strip().splitlines()) == 1 and expected in err
    assert not out_yaml.exists()


def test_missing_folder(tmp_path, capsys):
    status, _, err = run(capsys, tmp_path / "nope", "--pattern", "9x6", "--square", "0.04",
                         "--out", tmp_path / "c.yaml")
    assert status == 2 and "nope: calibration folder not found" in err
    assert list(tmp_path.iterdir()) == []


def test_swapped_cameras_fail_the_checks_unless_forced(session, tmp_path, capsys):
    folder = tmp_path / "swapped"
    folder.mkdir()
    shutil.copytree(session / "left", folder / "right")
    shutil.copytree(session / "right", folder / "left")
    out_yaml = tmp_path / "calib.yaml"
    status, out, err = run(capsys, folder, "--pattern", "9x6", "--square", "0.04", "--out",
                           out_yaml)
    assert status == 2 and not out_yaml.exists()
    assert "FAILED sanity checks" in out
    assert len(err.strip().splitlines()) == 1 and "right-on-plus-x" in err and "swapped" in err
    assert "rerun with --swap" in err
    status, _, _ = run(capsys, folder, "--pattern", "9x6", "--square", "0.04", "--out", out_yaml,
                       "--force")
    assert status == 0 and load_calibration(out_yaml).T[0] > 0
    out_yaml.unlink()
    status, out, _ = run(capsys, folder, "--pattern", "9x6", "--square", "0.04", "--out",
                         out_yaml, "--swap")
    assert status == 0, out
    assert "left right/view_00.png with right left/view_00.png (--swap" in out
    swapped_back = load_calibration(out_yaml)
    check_calibration(swapped_back)
    assert swapped_back.T[0] < 0 and abs(swapped_back.baseline - RIG.baseline) < 0.01 * RIG.baseline


def test_opencv_sample_naming_is_paired_and_said(session, tmp_path, capsys):
    """left/left01.png with right/right01.png (OpenCV's sample data), said in the output."""
    folder = tmp_path / "opencv"
    for side in ("left", "right"):
        (folder / side).mkdir(parents=True)
        for i, src in enumerate(sorted((session / side).iterdir())):
            shutil.copy(src, folder / side / f"{side}{i + 1:02d}.png")
    status, out, err = run(capsys, folder, "--pattern", "9x6", "--square", "0.04", "--out",
                           tmp_path / "calib.yaml")
    assert status == 0, err
    assert out.splitlines()[0] == ("paired 7 views by names that differ only by the side word: "
                                   "left left/left01.png with right right/right01.png")
    check_calibration(load_calibration(tmp_path / "calib.yaml"))
