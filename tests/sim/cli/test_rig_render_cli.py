"""``stereonav render`` and ``stereonav scenarios``: files that round-trip to the rig's truth."""

import json

import numpy as np

from planning.map_io import load_map
from sim.scenario.loading import load_scenario, sample_variant
from sim.world.rig import SimStereoRig
from sim.world.truth_map import truth_occupancy
from stereo.console import main
from stereo.io import read_image, read_pfm
from stereo.stereo_calibration import load_calibration


def test_render_writes_images_truth_calibration_map_and_poses(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["render", "box-1m-v0", "--frames", "3", "--out", str(out), "--seed", "4",
                 "--size", "160x120", "--drive", "0.3,0.2", "--dt", "0.2",
                 "--map-resolution", "0.1"]) == 0
    assert "rendered 3 frame(s)" in capsys.readouterr().out
    spec = sample_variant(load_scenario("box-1m-v0"), 4)
    with SimStereoRig(spec, width=160, height=120) as rig:
        rig.agv.command(0.3, 0.2)
        frames = [rig.read()]
        for _ in range(2):
            rig.step(0.2)
            frames.append(rig.read())
    for i, frame in enumerate(frames):
        name = f"{i:06d}"
        assert np.array_equal(read_image(out / "left" / f"{name}.png"), frame.left)
        assert np.array_equal(read_image(out / "right" / f"{name}.png"), frame.right)
        np.testing.assert_array_equal(read_pfm(out / "depth" / f"{name}.pfm"), frame.truth.depth)
        np.testing.assert_array_equal(read_pfm(out / "disparity" / f"{name}.pfm"),
                                      frame.truth.disparity)
    poses = [json.loads(line) for line in (out / "poses.jsonl").read_text().splitlines()]
    assert [p["index"] for p in poses] == [0, 1, 2]
    np.testing.assert_allclose([[p["x"], p["y"], p["yaw"]] for p in poses],
                               [f.truth.pose for f in frames])
    assert poses[2]["t_left"] == frames[2].t_left and poses[2]["x"] > 0.05  # it drove
    calib = load_calibration(out / "calibration.yaml")
    np.testing.assert_allclose(calib.K1, frames[0].truth.calibration.K1)
    assert calib.baseline == frames[0].truth.calibration.baseline
    occupancy = load_map(out / "map.yaml")
    expected, grid = truth_occupancy(spec, 0.1)
    assert occupancy.grid.resolution == grid.resolution and occupancy.grid.shape == grid.shape
    np.testing.assert_allclose(occupancy.grid.origin, grid.origin)
    np.testing.assert_array_equal(occupancy.occupied, expected)
    assert load_scenario(out / "scenario.yaml") == spec


def test_render_refuses_a_non_empty_folder_and_bad_options(tmp_path, capsys):
    (tmp_path / "keep.txt").write_text("mine")
    assert main(["render", "empty-room-v0", "--out", str(tmp_path)]) == 2
    assert "not an empty folder" in capsys.readouterr().err
    assert (tmp_path / "keep.txt").read_text() == "mine"
    assert main(["render", "empty-room-v0", "--out", str(tmp_path / "x"), "--size", "big"]) == 2
    assert "--size" in capsys.readouterr().err
    assert main(["render", "no-such-v0", "--out", str(tmp_path / "y")]) == 2
    assert "registered scenario id" in capsys.readouterr().err


def test_scenarios_lists_ids_and_filters_by_tag(capsys):
    assert main(["scenarios", "--tag", "smoke"]) == 0
    text = capsys.readouterr().out
    assert "box-2m-v0" in text and "box-4m-v0" not in text
