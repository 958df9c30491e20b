"""``stereonav pi``: the commands end to end on the fake camera and mock pins."""

import json
import re

import pytest

from hardware.recording import read_index
from stereo.console import main

CAMERA = {"size": [96, 72], "fps": 60, "shutter_us": 5000, "settle_frames": 2}


def test_stream_then_pair(tmp_path, config, capsys):
    out = tmp_path / "rec"
    assert main(["pi", "stream", "--fake", "--config", config, "--out", str(out),
                 "--seconds", "0.4"]) == 0
    text = capsys.readouterr().out
    assert re.search(r"camera +frames +seconds +fps +dropped +corrupt", text)
    assert f"stereonav pi pair {out}/left {out}/right" in text
    n_left = len(read_index(out / "left"))
    assert n_left >= 12
    assert main(["pi", "pair", str(out / "left"), str(out / "right"), "--out",
                 str(tmp_path / "paired")]) == 0
    text = capsys.readouterr().out
    assert "aligned on the start times" in text
    summary = json.loads((tmp_path / "paired" / "pairing.json").read_text())
    pairs, n_right = summary["pairs"], len(read_index(out / "right"))
    # timing on a loaded machine may drop frames: the books must balance whatever happened
    assert pairs + len(summary["unmatched_left"]) == n_left
    assert pairs + len(summary["unmatched_right"]) == n_right
    assert pairs >= n_left // 2 and summary["skew_max_abs_s"] <= summary["tolerance_s"]
    assert len(list((tmp_path / "paired" / "left").glob("*.jpg"))) == pairs


def test_stream_on_one_pi_of_two_waits_for_the_button(tmp_path, config, capsys):
    out = tmp_path / "rec"
    assert main(["pi", "stream", "--fake", "--config", config, "--role", "right",
                 "--wait-button", "--out", str(out)]) == 0  # the fake button presses twice
    text = capsys.readouterr().out
    assert "waiting for the button on GPIO2" in text
    assert sorted(p.name for p in out.iterdir()) == ["right"]
    meta = json.loads((out / "right" / "stream.json").read_text())
    first_t = read_index(out / "right")[0].t
    # the start is the press: no frame recorded was exposed long before it (the upper bound
    # only says "before the next press": it is the machine's latency in starting the encoder)
    assert -2 / 60 <= first_t - meta["start_t"] < 0.3


def test_calib_saves_numbered_pairs_with_feedback_and_continues_numbering(tmp_path, config,
                                                                          capsys):
    out = tmp_path / "calib"
    args = ["pi", "calib", "--fake", "--config", config, "--out", str(out), "--count", "2"]
    assert main(args) == 0
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "for each view of the 5x4 (inner corners) chessboard" in text
    assert "0003  left: board found, right: board found  -> ok" in text
    assert re.search(r"stereo cameras: \d+ pairs, skew mean \+0.00 ms", text)
    assert f"stereonav calibrate {out} --pattern 5x4" in text
    for side in ("left", "right"):
        assert sorted(p.name for p in (out / side).iterdir()) == [
            "0000.png", "0001.png", "0002.png", "0003.png"]


@pytest.mark.parametrize(("args", "message"), [
    (["pi", "stream", "--out", "x", "--config", "missing.yaml"], "missing.yaml: file not found"),
    (["pi", "stream", "--out", "x"], "picamera2 is not available"),
    (["pi", "pair", "nope", "nope2", "--out", "x"], "nope: recording folder not found"),
])
def test_user_errors_print_one_line_and_exit_2(tmp_path, monkeypatch, capsys, args, message):
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def test_role_override_is_validated(tmp_path, capsys):
    cfg = tmp_path / "pi.yaml"
    cfg.write_text("right: {camera: 0}\nrole: left\n")
    assert main(["pi", "calib", "--config", str(cfg), "--role", "stereo", "--out", "x"]) == 2
    assert "with --role stereo: <root>: Value error, left.camera and right.camera are both 0" \
        in capsys.readouterr().err
