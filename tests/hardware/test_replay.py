"""FolderSource: recorded left/ and right/ folders as a frame source, through the stereo stack."""

import json

import numpy as np
import pytest

from hardware.replay import FolderSource
from stereo.errors import ImageSizeError, InputFileError
from stereo.frame import FrameSource
from stereo.io import write_image
from stereo.matcher_config import MatcherConfig
from stereo.pipeline import StereoPipeline
from stereo.testing import slanted_plane_pair

SIZE = (160, 120)


def write_recording(folder, names, size=SIZE):
    """Pairs of a textured slanted plane (disparity 10 + 0.03 u + 0.02 v px); returns them."""
    pairs = [slanted_plane_pair(size, d0=10.0, du=0.03, dv=0.02, focal=200.0, baseline=0.06,
                                seed=i) for i in range(len(names))]
    for pair, name in zip(pairs, names, strict=True):
        write_image(folder / "left" / name, pair.left)
        write_image(folder / "right" / name, pair.right)
    return pairs


def test_pairs_by_name_in_natural_order_with_nominal_times(tmp_path):
    write_recording(tmp_path, ["frame10.png", "frame2.png", "frame1.png"])
    write_image(tmp_path / "left" / "frame99.png", np.zeros((120, 160, 3), np.uint8))
    src = FolderSource(tmp_path, fps=10.0)
    assert isinstance(src, FrameSource)
    assert len(src) == 3 and [p.name for p, _ in src.unmatched] == ["frame99.png"]
    with src:
        frames = list(src)
    assert [f.index for f in frames] == [1, 2, 10]
    assert [f.t_left for f in frames] == pytest.approx([0.1, 0.2, 1.0])
    assert all(f.skew == 0 and f.truth is None for f in frames)
    with pytest.raises(StopIteration):
        src.read()


def test_images_come_back_rgb(tmp_path):
    red = np.zeros((8, 8, 3), np.uint8)
    red[..., 0] = 255
    write_image(tmp_path / "left" / "0.png", red)
    write_image(tmp_path / "right" / "0.png", red)
    frame = FolderSource(tmp_path).read()
    assert frame.left.dtype == np.uint8 and frame.left.shape == (8, 8, 3)
    assert frame.left[0, 0].tolist() == [255, 0, 0]


def test_times_come_from_the_per_camera_indexes_of_a_one_pi_stream(tmp_path):
    write_recording(tmp_path, ["000000.png", "000001.png"])
    for side, t0 in (("left", 10.0), ("right", 10.004)):
        (tmp_path / side / "index.jsonl").write_text("".join(
            json.dumps({"seq": i, "file": f"{i:06d}.png", "t": t0 + i / 30}) + "\n"
            for i in range(2)))
    frames = list(FolderSource(tmp_path))
    assert [f.t_left for f in frames] == pytest.approx([10.0, 10.0 + 1 / 30])
    assert [f.skew for f in frames] == pytest.approx([0.004, 0.004])


def test_bad_folders_are_named(tmp_path):
    with pytest.raises(InputFileError, match="recording folder not found"):
        FolderSource(tmp_path / "missing")
    (tmp_path / "left").mkdir()
    (tmp_path / "right").mkdir()
    with pytest.raises(InputFileError, match="no stereo pairs found"):
        FolderSource(tmp_path)
    write_image(tmp_path / "left" / "0.png", np.zeros((8, 8, 3), np.uint8))
    write_image(tmp_path / "right" / "0.png", np.zeros((8, 10, 3), np.uint8))
    with pytest.raises(ImageSizeError, match=r"0.png is 8x8 px but .*0.png is 10x8 px"):
        FolderSource(tmp_path).read()


def test_recorded_folder_runs_through_the_stereo_stack_to_the_true_disparity(tmp_path):
    pairs = write_recording(tmp_path, ["000000.png", "000001.png"])
    pipeline = StereoPipeline(pairs[0].calibration,
                              MatcherConfig(backend="sgbm", num_disparities=32, block_size=5))
    with FolderSource(tmp_path) as src:
        outputs = [pipeline.process(f.left, f.right) for f in src]
    assert len(outputs) == 2
    for out, truth in zip(outputs, pairs, strict=True):
        valid = np.isfinite(out.disparity[8:-8, 40:-8])
        err = np.abs(out.disparity - truth.disparity)[8:-8, 40:-8][valid]
        assert valid.mean() > 0.9 and np.mean(err) < 0.5
        rel = np.abs(out.depth - truth.depth)[8:-8, 40:-8][valid] / truth.depth[8:-8, 40:-8][valid]
        assert np.median(rel) < 0.02
