"""Rerun recordings, checked with the ``rerun`` CLI that ships with rerun-sdk."""

import numpy as np
import pytest
from rerun_cli import rerun_cli, rows_per_entity

from planning.grid import GridSpec, OccupancyMap
from sim.episodes.recording import EpisodeRecorder, colorize, grid_values
from stereo.frame import FrameTruth, StereoFrame
from stereo.stereo_calibration import StereoCalibration


def small_world():
    w, h = 64, 48
    K = np.array([[50.0, 0, 32], [0, 50.0, 24], [0, 0, 1]])
    calib = StereoCalibration.from_rig((w, h), K, np.zeros(5), K, np.zeros(5), np.eye(3),
                                       np.array([-0.06, 0.0, 0.0]))
    grid = GridSpec(0.1, (0.0, -1.0), (20, 30))
    occ = np.zeros(grid.shape, bool)
    occ[8:12, 20:22] = True
    truth_map = OccupancyMap(grid, occ, np.zeros_like(occ))
    rng = np.random.default_rng(0)
    depth = np.full((h, w), 2.0, np.float32)
    depth[:5] = np.nan
    truth = FrameTruth(depth=depth, disparity=(50.0 * 0.06 / depth).astype(np.float32),
                       pose=np.zeros(3), T_world_cam=np.eye(4), calibration=calib)
    frame = StereoFrame(rng.integers(0, 255, (h, w, 3), np.uint8),
                        rng.integers(0, 255, (h, w, 3), np.uint8), 0.0, 0.0, truth=truth)
    return calib, truth_map, frame


def test_recording_holds_every_stream(tmp_path):
    calib, truth_map, frame = small_world()
    est_map = OccupancyMap(truth_map.grid, truth_map.occupied, ~truth_map.occupied)
    path = tmp_path / "ep.rrd"
    steps = 4
    with EpisodeRecorder(path, recording_id="test") as rec:
        rec.log_setup(truth_map=truth_map, goal_xy=np.array([2.5, 0.0]), robot_radius=0.15)
        for i in range(steps):
            pose = np.array([0.1 * i, 0.0, 0.0])
            rec.log_step(i, 0.1 * i, pose=pose, frame=frame, K=calib.P1[:, :3],
                         T_world_cam=np.eye(4), disparity=frame.truth.disparity,
                         depth=frame.truth.depth, points_world=np.ones((10, 3)),
                         colors=np.zeros((10, 3), np.uint8), occupancy=est_map,
                         planned_xy=np.array([[0, 0], [1, 0], [2.5, 0]]),
                         driven_xy=np.array([[0, 0], [0.1 * i + 0.01, 0]]),
                         scalars={"epe_px": 0.5 + i, "occ_recall": float("nan")})
    assert path.exists() and not list(tmp_path.glob(".*.tmp"))
    rerun_cli("rrd", "verify", str(path))  # exits non-zero on a file it cannot interpret
    rows = rows_per_entity(path)
    for entity in ("/images/left", "/images/right", "/images/disparity/estimate",
                   "/images/disparity/truth", "/images/depth/estimate", "/images/depth/truth",
                   "/world/points", "/world/robot", "/world/camera", "/world/map/estimate",
                   "/world/path/planned", "/world/path/driven", "/metrics/epe_px"):
        assert rows.get(entity) == steps, (entity, rows)
    assert rows["/world/map/truth"] == 1 and rows["/world/goal"] == 1
    assert "/metrics/occ_recall" not in rows  # NaN is not logged as a value
    stats = rerun_cli("rrd", "stats", str(path))
    assert "num_entity_paths" in stats


def test_aborted_recording_leaves_nothing(tmp_path):
    path = tmp_path / "ep.rrd"
    with pytest.raises(RuntimeError), EpisodeRecorder(path) as rec:
        rec.log_step(0, 0.0, pose=np.zeros(3), scalars={"x": 1.0})
        raise RuntimeError("episode failed")
    assert list(tmp_path.iterdir()) == []


def test_map_values_and_colour_map():
    grid = GridSpec(0.1, (0.0, 0.0), (2, 2))
    occ = OccupancyMap(grid, np.array([[True, False], [False, False]]),
                       np.array([[True, True], [False, False]]))
    assert grid_values(occ).tolist() == [[100, 255], [0, 0]]
    rgb = colorize(np.array([[np.nan, 0.0, 64.0, 200.0]]), 128.0)
    assert rgb.shape == (1, 4, 3) and rgb.dtype == np.uint8
    assert rgb[0, 0].tolist() == [0, 0, 0]
    assert rgb[0, 3].tolist() == colorize(np.array([[128.0]]), 128.0)[0, 0].tolist()
