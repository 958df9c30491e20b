"""Pure episode and perception metrics against hand-computed values."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planning.grid import GridSpec
from sim.episodes.metrics import (
    aggregate_frames,
    fov_mask,
    occupancy_scores,
    path_length,
    spl,
    summarize_latency,
)
from sim.scenario.footprints import footprint_clearance, robot_footprints, robot_radius
from sim.scenario.schema import AgvSpec

# REP-103 world (x fwd, y left, z up) -> OpenCV camera (x right, y down, z fwd).
R_WORLD_CAM = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


def camera_pose(x=0.0, y=0.0, z=0.2, yaw=0.0):
    c, s = math.cos(yaw), math.sin(yaw)
    Rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    T = np.eye(4)
    T[:3, :3] = Rz @ R_WORLD_CAM
    T[:3, 3] = (x, y, z)
    return T


K = np.array([[160.0, 0, 160], [0, 160.0, 120], [0, 0, 1]])  # 90° horizontal FoV at 320 px


def test_path_length_and_spl():
    assert path_length(np.array([[0, 0], [3, 0], [3, 4]])) == pytest.approx(7.0)
    assert path_length(np.zeros((1, 2))) == 0.0
    assert spl(True, 5.0, 10.0) == pytest.approx(0.5)
    assert spl(True, 5.0, 4.0) == 1.0  # shorter than the optimum (goal tolerance): capped
    assert spl(False, 5.0, 5.0) == 0.0
    assert spl(True, 0.0, 0.0) == 1.0


@given(st.lists(st.tuples(st.floats(-10, 10), st.floats(-10, 10)), min_size=2, max_size=20))
def test_path_length_at_least_the_chord(points):
    xy = np.asarray(points)
    chord = float(np.hypot(*(xy[-1] - xy[0])))
    assert path_length(xy) >= chord - 1e-9


def test_clearance_is_the_gap_between_the_robots_boxes_and_the_obstacle():
    agv = AgvSpec()  # chassis 0.30 x 0.22 m centred 5 cm behind the axle; wheels 0.26 m apart
    front = agv.chassis_x + agv.footprint[0] / 2
    wall = ("box", 1.0 + 0.05, 0.0, 0.0, 0.05, 1.0)  # its face at x = 1.0
    at = np.array([0.5, 0.0, 0.0])
    gap = footprint_clearance(robot_footprints(agv, at), [wall])
    assert gap == pytest.approx(1.0 - 0.5 - front, abs=1e-9)
    side = agv.wheel_base / 2 + agv.wheel_width / 2  # the wheels stick out past the chassis
    turned = footprint_clearance(robot_footprints(agv, np.array([0.5, 0.0, np.pi / 2])), [wall])
    assert turned == pytest.approx(1.0 - 0.5 - side, abs=1e-9)
    post = ("cylinder", 0.5 + front + 0.1, 0.0, 0.02)  # a thin leg 8 cm ahead
    assert footprint_clearance(robot_footprints(agv, at), [post]) == pytest.approx(0.08, abs=3e-3)
    assert footprint_clearance(robot_footprints(agv, np.array([1.2, 0.0, 0.0])), [wall]) == 0.0
    assert footprint_clearance(robot_footprints(agv, at), []) == np.inf
    # in a 0.5 m door the robot's disc (0.228 m) has 2.2 cm each side, its boxes 10.75 cm
    jambs = [("box", 3.0, 0.525, 0.0, 0.05, 0.275), ("box", 3.0, -0.525, 0.0, 0.05, 0.275)]
    door = footprint_clearance(robot_footprints(agv, np.array([3.0, 0.0, 0.0])), jambs)
    assert door == pytest.approx(0.25 - side, abs=1e-9)
    assert door > 4 * (0.25 - robot_radius(agv))


def test_fov_mask_is_the_view_wedge():
    grid = GridSpec.covering((-3.0, 3.0), (-3.0, 3.0), 0.1)
    mask = fov_mask(grid, K, (320, 240), camera_pose(), min_range=0.3, max_range=2.5,
                    heights=(0.2,))
    xy = grid.cell_to_world(np.indices(grid.shape).transpose(1, 2, 0))
    x, y = xy[..., 0], xy[..., 1]
    inside = (x >= 0.3) & (x <= 2.5) & (np.abs(y) < x * 0.999)
    outside = (x < 0.3) | (x > 2.5) | (np.abs(y) > x * 1.001)
    assert mask[inside].all()
    assert not mask[outside].any()
    # Turning the camera to face +y turns the wedge with it.
    turned = fov_mask(grid, K, (320, 240), camera_pose(yaw=math.pi / 2), min_range=0.3,
                      max_range=2.5, heights=(0.2,))
    on_edge = np.isclose(np.abs(x), np.abs(y))  # exactly on the image border: either way
    assert np.array_equal(turned[~on_edge], mask.T[~on_edge])


def test_fov_mask_hides_cells_behind_a_surface():
    grid = GridSpec.covering((-3.0, 3.0), (-3.0, 3.0), 0.1)
    depth = np.full((240, 320), 1.5, np.float32)  # a wall 1.5 m ahead fills the view
    mask = fov_mask(grid, K, (320, 240), camera_pose(), heights=(0.2,), depth=depth)
    x = grid.cell_to_world(np.indices(grid.shape).transpose(1, 2, 0))[..., 0]
    assert mask[(x > 0.35) & (x < 1.4)].any()
    assert not mask[x > 1.5 + 0.15].any()
    no_surface = np.full((240, 320), np.nan, np.float32)
    assert np.array_equal(
        fov_mask(grid, K, (320, 240), camera_pose(), heights=(0.2,), depth=no_surface),
        fov_mask(grid, K, (320, 240), camera_pose(), heights=(0.2,)))


def test_occupancy_scores_with_tolerance():
    truth = np.zeros((20, 20), bool)
    truth[10, 5:15] = True
    mask = np.ones_like(truth)
    exact = occupancy_scores(truth, truth, mask)
    assert exact == {"occ_iou": 1.0, "occ_precision": 1.0, "occ_recall": 1.0}
    shifted = np.roll(truth, 1, axis=0)  # the wall seen one cell too near
    s = occupancy_scores(shifted, truth, mask, tolerance_cells=1)
    assert s["occ_iou"] == 0.0 and s["occ_precision"] == 1.0 and s["occ_recall"] == 1.0
    strict = occupancy_scores(shifted, truth, mask, tolerance_cells=0)
    assert strict["occ_precision"] == 0.0 and strict["occ_recall"] == 0.0
    half = np.zeros_like(truth)
    half[10, 5:10] = True
    assert occupancy_scores(half, truth, mask, tolerance_cells=0)["occ_recall"] == 0.5
    assert occupancy_scores(half, truth, mask, tolerance_cells=1)["occ_recall"] == 0.6
    nothing = occupancy_scores(np.zeros_like(truth), truth, np.zeros_like(truth))
    assert all(math.isnan(v) for v in nothing.values())


def test_latency_and_frame_aggregation():
    lat = summarize_latency({"match": [0.010, 0.020, 0.030], "plan": [0.001], "none": []})
    assert lat["latency_match_ms"] == pytest.approx(20.0)
    assert lat["latency_match_p95_ms"] == pytest.approx(29.0)
    assert lat["latency_total_ms"] == pytest.approx(21.0)
    assert "latency_none_ms" not in lat
    agg = aggregate_frames([{"epe": 1.0, "occ_recall": float("nan")}, {"epe": 3.0}])
    assert agg["epe_mean"] == 2.0 and agg["epe_max"] == 3.0 and agg["epe_min"] == 1.0
    assert math.isnan(agg["occ_recall_mean"])


