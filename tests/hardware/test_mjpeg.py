"""The MJPEG splitter: exact frames however the stream is cut, atomic files, counts and drops."""

import errno
import itertools
import json

import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from hardware import mjpeg
from hardware.mjpeg import MjpegParser, MjpegSplitter, count_dropped
from hardware.recording import read_index
from stereo.atomic import atomic_write
from stereo.errors import InputFileError


def _jpeg(seed: int, size=(24, 16), comment: bytes = b"") -> bytes:
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, (size[1], size[0], 3), dtype=np.uint8)
    ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 80])
    assert ok
    data = buf.tobytes()
    if comment:  # a COM segment right after SOI: its payload may hold FF D8 / FF D9
        data = data[:2] + b"\xff\xfe" + (len(comment) + 2).to_bytes(2, "big") + comment + data[2:]
    return data


# Frames with awkward contents: a comment holding a whole fake JPEG (SOI ... EOI) inside.
FRAMES = [_jpeg(i, comment=b"\xff\xd8\xff\xd9 thumbnail" if i % 3 == 0 else b"")
          for i in range(6)]


def _cut(data: bytes, cuts: list[int]) -> list[bytes]:
    points = sorted({c % (len(data) + 1) for c in cuts})
    edges = [0, *points, len(data)]
    return [data[a:b] for a, b in itertools.pairwise(edges)]


def test_encoded_frames_hold_stuffed_ff_bytes_and_a_fake_soi_in_a_comment():
    # Guards the property test's strength: a naive FF D8 search would split these frames.
    assert all(f.count(b"\xff\xd8") >= 1 for f in FRAMES)
    assert FRAMES[0].count(b"\xff\xd8") == 2
    assert any(b"\xff\x00" in f for f in FRAMES)


@given(
    st.lists(st.integers(0, len(FRAMES) - 1), min_size=0, max_size=8),
    st.lists(st.integers(0, 10**6), max_size=40),
    st.binary(max_size=5).filter(lambda b: b"\xff" not in b),
)
def test_any_cutting_of_the_stream_yields_exactly_the_original_frames(order, cuts, junk):
    frames = [FRAMES[i] for i in order]
    stream = junk + b"".join(frames) + junk
    parser = MjpegParser()
    out = []
    for piece in _cut(stream, cuts):
        out += [f for f, _ in parser.feed(piece)]
    assert out == frames
    assert parser.corrupt == 0
    assert not parser.in_frame


@pytest.mark.parametrize("src", [0, 1])
def test_frame_cut_short_in_its_image_data_is_counted_corrupt_and_the_next_recovered(src):
    f = FRAMES[src]
    sos = f.rfind(b"\xff\xda")
    scan_start = sos + 2 + int.from_bytes(f[sos + 2 : sos + 4], "big")
    for cut in range(scan_start, len(f) - 1, 7):
        parser = MjpegParser()
        out = [fr for fr, _ in parser.feed(FRAMES[2] + f[:cut] + FRAMES[4] + FRAMES[5])]
        assert out == [FRAMES[2], FRAMES[4], FRAMES[5]], cut
        assert parser.corrupt == 1


def test_bytes_that_only_look_like_a_frame_are_not_one():
    parser = MjpegParser()
    assert [f for f, _ in parser.feed(b"\xff\xd8\xff\xd9" + FRAMES[3])] == [FRAMES[3]]
    assert parser.corrupt == 1


def test_frame_time_is_that_of_the_write_holding_its_soi():
    parser = MjpegParser()
    f = FRAMES[1]
    assert parser.feed(f[:10], t=1.0) == []
    done = parser.feed(f[10:] + FRAMES[2][:5], t=2.0) + parser.feed(FRAMES[2][5:], t=3.0)
    assert [(fr, t) for fr, t in done] == [(f, 1.0), (FRAMES[2], 2.0)]


def test_splitter_writes_numbered_files_an_index_and_stats(tmp_path):
    split = MjpegSplitter(tmp_path, fps=10.0, meta={"camera": "left"})
    times = [0.0, 0.1, 0.2, 0.5, 0.6]  # two frames missing between 0.2 and 0.5
    for i, t in enumerate(times):
        split.write(FRAMES[i][:7], t=t)
        split.write(FRAMES[i][7:], t=t)
    split.write(FRAMES[5][:100], t=0.7)  # the stream stops inside a frame
    stats = split.close()
    assert (stats.frames, stats.dropped, stats.truncated, stats.corrupt) == (5, 2, 1, 0)
    assert stats.fps == pytest.approx(4 / 0.6)
    for i in range(5):
        assert (tmp_path / f"{i:06d}.jpg").read_bytes() == FRAMES[i]
    assert not (tmp_path / "000005.jpg").exists()
    assert [(e.seq, e.file, e.t) for e in read_index(tmp_path)] == [
        (i, f"{i:06d}.jpg", t) for i, t in enumerate(times)]
    meta = json.loads((tmp_path / "stream.json").read_text())
    assert meta["camera"] == "left" and meta["frames"] == 5 and meta["dropped"] == 2
    assert cv2.imdecode(np.frombuffer(FRAMES[0], np.uint8), cv2.IMREAD_COLOR) is not None


def test_full_disk_leaves_no_truncated_jpeg_under_a_final_name(tmp_path, monkeypatch):
    split = MjpegSplitter(tmp_path, fps=30.0)
    split.write(FRAMES[1], t=0.0)

    def disk_fills_up(path, data):  # the real atomic writer, with the disk full mid-frame
        with atomic_write(path) as f:
            f.write(data[: len(data) // 2])
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(mjpeg, "write_bytes_atomic", disk_fills_up)
    with pytest.raises(InputFileError, match=r"000001\.jpg: cannot write frame.*No space"):
        split.write(FRAMES[2], t=0.033)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["000000.jpg", "index.jsonl", "stream.json"]
    assert (tmp_path / "000000.jpg").read_bytes() == FRAMES[1]
    assert [e.file for e in read_index(tmp_path)] == ["000000.jpg"]


@given(st.lists(st.booleans(), min_size=2, max_size=60), st.floats(5, 60))
def test_dropped_count_equals_the_frames_removed(keep, fps):
    keep[0] = keep[-1] = True
    rng = np.random.default_rng(len(keep))
    t = (np.arange(len(keep)) + rng.uniform(-0.2, 0.2, len(keep))) / fps
    assert count_dropped(t[np.array(keep)], fps) == keep.count(False)
