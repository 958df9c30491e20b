"""``episode --mcap`` and ``render --mcap``: ROS 2 messages read back with the mcap reader,
every topic's message count and one message's fields checked."""

from collections import Counter

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from sim.episodes.mcap_log import TOPICS
from stereo.console import main


def _read(path):
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        messages = [(channel.topic, schema.name, decoded)
                    for schema, channel, _, decoded in reader.iter_decoded_messages()]
    return messages, Counter(topic for topic, _, _ in messages)


def test_render_mcap_holds_frames_truth_map_and_poses(tmp_path, capsys):
    path = tmp_path / "r.mcap"
    assert main(["render", "box-1m-v0", "--frames", "3", "--size", "160x120", "--drive",
                 "0.2,0", "--out", str(tmp_path / "frames"), "--mcap", str(path)]) == 0
    messages, counts = _read(path)
    per_frame = set(TOPICS) - {"/map", "/path/planned"}
    assert counts == {**dict.fromkeys(per_frame, 3), "/map": 1}
    for topic, schema, _ in messages:
        assert schema == TOPICS[topic].replace("/", "/msg/")
    last = {topic: m for topic, _, m in messages}
    image = last["/stereo/left/image_raw"]
    assert (image.width, image.height, image.encoding, image.step) == (160, 120, "rgb8", 480)
    disparity = np.frombuffer(bytes(last["/stereo/disparity"].data), "<f4").reshape(120, 160)
    truth = np.fromfile(tmp_path / "frames" / "disparity" / "000002.pfm", "<f4",
                        offset=len(b"Pf\n160 120\n-1.0\n")).reshape(120, 160)[::-1]
    known = np.isfinite(truth)
    np.testing.assert_array_equal(disparity[known], truth[known])
    info = last["/stereo/right/camera_info"]
    assert info.p[3] < 0 and len(info.k) == 9 and info.distortion_model == "plumb_bob"
    tf = last["/tf"].transforms
    assert [(t.header.frame_id, t.child_frame_id) for t in tf] == [
        ("world", "base_link"), ("base_link", "camera_left")]
    assert tf[0].transform.translation.x > 0.02  # it drove forward
    assert len(last["/path/driven"].poses) == 3
    grid = last["/map"]
    assert set(np.unique(grid.data)) <= {0, 100} and len(grid.data) == grid.info.width * \
        grid.info.height
    cloud = last["/stereo/points"]
    assert [f.name for f in cloud.fields] == ["x", "y", "z", "rgb"] and cloud.width > 1000


def test_episode_mcap_has_the_stack_outputs_per_frame(tmp_path, capsys):
    path = tmp_path / "e.mcap"
    assert main(["episode", "box-1m-v0", "--max-steps", "4", "--mcap", str(path)]) == 0
    messages, counts = _read(path)
    steps = counts["/tf"]
    assert steps >= 2 and counts == {**dict.fromkeys(TOPICS, steps)} | {
        "/path/planned": counts["/path/planned"]}
    assert 1 <= counts["/path/planned"] <= steps
    grid = next(m for topic, _, m in messages if topic == "/map")
    assert -1 in set(grid.data)  # the stack's own map: unknown cells are -1
    depth = next(m for topic, _, m in messages if topic == "/stereo/depth")
    assert depth.encoding == "32FC1"


def test_mcap_output_is_checked_first(tmp_path, capsys):
    assert main(["episode", "box-1m-v0", "--max-steps", "2", "--mcap",
                 str(tmp_path / "e.bag")]) == 2
    assert "--mcap" in capsys.readouterr().err and list(tmp_path.iterdir()) == []


@pytest.fixture(autouse=True)
def _quiet(capsys):
    yield
    capsys.readouterr()
