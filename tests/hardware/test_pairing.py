"""Two-Pi pairing: jitter, dropped frames and unrelated clocks; the paired folder replays."""

import json
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from hardware.fakes import textured_image
from hardware.mjpeg import MjpegSplitter
from hardware.pairing import (
    Recording,
    load_recording,
    match_times,
    pair_recordings,
    write_paired,
)
from hardware.recording import IndexEntry
from hardware.replay import FolderSource
from stereo.errors import InputFileError


def recording(times, start_t, fps, name="cam"):
    entries = tuple(IndexEntry(i, f"{i:06d}.jpg", float(t)) for i, t in enumerate(times))
    return Recording(folder=Path(name), entries=entries, start_t=start_t, fps=fps)


@st.composite
def two_pi_session(draw):
    """True frame k is exposed at press + d0 + k/fps on the left, + phase on the right."""
    n = draw(st.integers(1, 40))
    fps = draw(st.floats(10, 60))
    period = 1 / fps
    keep_l = np.array(draw(st.lists(st.booleans(), min_size=n, max_size=n)))
    keep_r = np.array(draw(st.lists(st.booleans(), min_size=n, max_size=n)))
    phase = draw(st.floats(-0.25, 0.25)) * period
    clock_l, clock_r = draw(st.floats(0, 1e5)), draw(st.floats(0, 1e5))  # unrelated clocks
    seed = draw(st.integers(0, 2**16))
    rng = np.random.default_rng(seed)
    d0 = rng.uniform(0, period)
    k = np.arange(n)
    t_l = clock_l + d0 + k * period + rng.uniform(-0.05, 0.05, n) * period
    t_r = clock_r + d0 + phase + k * period + rng.uniform(-0.05, 0.05, n) * period
    return fps, keep_l, keep_r, t_l, t_r, clock_l, clock_r


@given(two_pi_session())
def test_pairing_with_jitter_and_drops_matches_exactly_the_true_pairs(session):
    fps, keep_l, keep_r, t_l, t_r, clock_l, clock_r = session
    left = recording(t_l[keep_l], clock_l, fps)
    right = recording(t_r[keep_r], clock_r, fps)
    result = pair_recordings(left, right, tolerance_s=0.4 / fps)
    frame_l, frame_r = np.flatnonzero(keep_l), np.flatnonzero(keep_r)  # true frame numbers
    got = [(frame_l[a.seq], frame_r[b.seq]) for a, b in result.pairs]
    both = np.flatnonzero(keep_l & keep_r)
    assert got == [(k, k) for k in both]
    assert [frame_l[e.seq] for e in result.unmatched_left] == list(np.flatnonzero(keep_l & ~keep_r))
    assert [frame_r[e.seq] for e in result.unmatched_right] == list(
        np.flatnonzero(keep_r & ~keep_l))
    assert np.all(np.abs(result.skews) <= 0.4 / fps)
    assert result.aligned_on == "start"


@given(st.lists(st.floats(0, 100), max_size=30), st.lists(st.floats(0, 100), max_size=30),
       st.floats(0.01, 5))
def test_match_times_gives_mutual_nearest_neighbours_within_tolerance(a, b, tol):
    a, b = np.sort(np.array(a)), np.sort(np.array(b))
    il, ir = match_times(a, b, tol)
    assert len(set(il.tolist())) == len(il) and len(set(ir.tolist())) == len(ir)
    assert np.all(np.diff(il) > 0) and np.all(np.diff(ir) > 0)
    for i, j in zip(il, ir, strict=True):
        d = abs(a[i] - b[j])
        assert d <= tol
        assert d <= np.abs(b - a[i]).min() and d <= np.abs(a - b[j]).min()


def test_without_start_times_the_first_frames_align():
    t = np.arange(10) / 30
    result = pair_recordings(recording(1000 + t, None, 30), recording(5 + t + 0.002, None, 30))
    assert len(result.pairs) == 10 and result.aligned_on == "first frame"
    assert result.offset_s == pytest.approx(1000 - 5.002)


def _record(folder, times, start_t, fps, seed):
    split = MjpegSplitter(folder, fps=fps, meta={"start_t": start_t})
    for i, t in enumerate(times):
        split.write(cv2.imencode(".jpg", textured_image((48, 32), seed=seed + i))[1].tobytes(),
                    t=t)
    split.close()


def test_paired_recording_is_written_and_replays_with_times_on_one_clock(tmp_path):
    fps, period = 20.0, 0.05
    k = np.arange(12)
    t_l = 500.0 + 0.01 + k * period
    t_r = 80.0 + 0.013 + k * period
    drop_r, drop_l = {3, 7}, {9}
    _record(tmp_path / "L", [t for i, t in zip(k, t_l, strict=True) if i not in drop_l], 500.0,
            fps, 0)
    _record(tmp_path / "R", [t for i, t in zip(k, t_r, strict=True) if i not in drop_r], 80.0,
            fps, 100)
    left, right = load_recording(tmp_path / "L"), load_recording(tmp_path / "R")
    result = pair_recordings(left, right)
    assert result.tolerance_s == pytest.approx(0.5 / fps)
    assert len(result.pairs) == 12 - 3
    # left frames 3 and 7 lost their partners; right frame 9 is the right Pi's 8th file
    assert [e.file for e in result.unmatched_left] == ["000003.jpg", "000007.jpg"]
    assert [e.file for e in result.unmatched_right] == ["000007.jpg"]
    out = write_paired(result, left, right, tmp_path / "P")
    summary = json.loads((out / "pairing.json").read_text())
    assert summary["pairs"] == 9 and summary["unmatched_right"] == ["000007.jpg"]
    assert summary["skew_mean_s"] == pytest.approx(0.003, abs=1e-6)
    with FolderSource(out) as src:
        frames = list(src)
    assert len(frames) == 9
    assert all(f.skew == pytest.approx(0.003, abs=1e-6) for f in frames)
    assert frames[0].t_left == pytest.approx(t_l[0])  # on the left Pi's clock
    assert (out / "left" / "000000.jpg").read_bytes() == (tmp_path / "L" / "000000.jpg"
                                                          ).read_bytes()
    with pytest.raises(InputFileError, match="already holds a recording"):
        write_paired(result, left, right, out)


def test_a_folder_that_is_not_a_recording_is_named(tmp_path):
    with pytest.raises(InputFileError, match="recording folder not found"):
        load_recording(tmp_path / "nope")
    with pytest.raises(InputFileError, match=r"no index.jsonl"):
        load_recording(tmp_path)
    (tmp_path / "index.jsonl").write_text('{"seq": 0, "file": "a.jpg", "t": 1.0}\n{"seq": 1, "fi')
    assert len(load_recording(tmp_path).entries) == 1  # a torn last line is skipped
    (tmp_path / "index.jsonl").write_text('garbage\n{"seq": 0, "file": "a.jpg", "t": 1.0}\n')
    with pytest.raises(InputFileError, match=r"index.jsonl:1: not a JSON object"):
        load_recording(tmp_path)
