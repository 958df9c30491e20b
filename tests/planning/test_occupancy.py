"""Occupancy from exact synthetic point clouds of known boxes (planning.testing)."""

import numpy as np
import pytest

from planning.grid import GridSpec
from planning.occupancy import LogOddsMap
from planning.settings import OccupancyConfig
from planning.testing import footprint, pinhole, render_points
from planning.transforms import camera_mount, pose_matrix
from stereo.config import parse_config
from stereo.errors import ConfigError

K = pinhole(640, 480, np.deg2rad(70))
SIZE = (640, 480)
MOUNT = camera_mount(0.5, 0.35, (0.1, 0.0))
GRID = GridSpec(0.05, (-1.0, -3.0), (120, 120))
# edges just inside cell boundaries so that the footprint raster is unambiguous
BOXES = np.array([[1.501, 1.899, -0.299, 0.099, 0.0, 0.25],
                  [2.501, 2.749, 0.601, 1.199, 0.0, 0.30]])


def observe(m, pose, boxes):
    T = pose_matrix(np.asarray(pose, float)) @ MOUNT
    return m.update(render_points(K, SIZE, T, boxes), T)


def iou(a, b):
    return (a & b).sum() / (a | b).sum()


def test_boxes_seen_from_three_sides_match_their_footprint():
    m = LogOddsMap(GRID)
    fp = footprint(GRID, BOXES)
    for pose in ((0.0, 0.0, 0.0), (4.2, 0.4, np.pi), (2.1, -2.2, np.pi / 2)):
        observe(m, pose, BOXES)
        assert not (m.occupied & ~fp).any()  # never an obstacle where there is none
    assert iou(m.occupied, fp) >= 0.9
    occ = m.occupancy()
    # floor between the robot and the first box was seen free; behind the robot is unknown
    assert occ.free[GRID.world_to_cell(np.array([1.0, -0.1]))[0],
                    GRID.world_to_cell(np.array([1.0, -0.1]))[1]]
    r, c = GRID.world_to_cell(np.array([-0.8, 2.5]))
    assert occ.unknown[r, c] and m.log_odds[r, c] == 0.0


def test_free_space_clearing_removes_an_obstacle_that_moved():
    m = LogOddsMap(GRID)
    box = BOXES[:1]
    for _ in range(3):
        observe(m, (0.0, 0.0, 0.0), box)
    old = footprint(GRID, box)
    assert iou(m.occupied, old) > 0.5
    moved = box + np.array([0, 0, 1.0, 1.0, 0, 0])  # 1 m to the left
    for _ in range(4):  # from the clamp (2.0) to below the free threshold (-0.5)
        observe(m, (0.0, 0.0, 0.0), moved)
    # front and top of the old place are seen free now
    assert not (m.occupied & old).any()
    assert (m.free & old).sum() >= 0.8 * old.sum()
    assert (m.occupied & footprint(GRID, moved)).sum() > 0


def test_points_outside_the_height_and_depth_bands_are_not_obstacles():
    cfg = OccupancyConfig(robot_height=0.4, max_depth=2.0)
    high = np.array([[1.2, 1.6, -0.2, 0.2, 0.45, 0.8]])   # the robot passes under it
    far = np.array([[2.6, 3.0, -0.2, 0.2, 0.0, 0.3]])     # beyond max_depth
    m = LogOddsMap(GRID, cfg)
    stats = observe(m, (0.0, 0.0, 0.0), np.concatenate([high, far]))
    assert not m.occupied.any()
    assert stats.hit_cells == 0 and stats.kept < stats.points


def test_fitted_floor_absorbs_a_pitch_error():
    """The camera is pitched 3 degrees more than the mounting says: far floor looks raised."""
    true_mount = camera_mount(0.5, 0.35 + np.deg2rad(3), (0.1, 0.0))
    pts = render_points(K, SIZE, true_mount, BOXES[:1])
    plain = LogOddsMap(GRID)
    plain.update(pts, MOUNT)
    fitted = LogOddsMap(GRID, OccupancyConfig(fit_floor=True))
    stats = fitted.update(pts, MOUNT)
    # the tilt also shifts the box's own points a little: allow 2 cells around it
    near_box = footprint(GRID, BOXES[:1] + np.array([-0.1, 0.1, -0.1, 0.1, 0, 0]))
    assert (plain.occupied & ~near_box).sum() > 1000  # phantom obstacles on the far floor
    assert not (fitted.occupied & ~near_box).any()
    assert (fitted.occupied & footprint(GRID, BOXES[:1])).sum() > 0
    assert stats.floor_plane[0] > 0.02  # floor rises along +x in the believed frame


def test_clear_disc_frees_the_cells_under_the_robot():
    m = LogOddsMap(GRID)
    m.log_odds[:] = 2.0
    m.clear_disc(np.array([0.0, 0.0]), 0.2)
    centres = GRID.cell_to_world(np.stack(np.indices(GRID.shape), axis=-1))
    within = np.hypot(centres[..., 0], centres[..., 1]) <= 0.2
    np.testing.assert_array_equal(m.free, within)


def test_config_errors_name_the_field():
    with pytest.raises(ConfigError, match=r"occ\.yaml.*min_depth"):
        parse_config(OccupancyConfig, {"min_depth": 5.0}, "occ.yaml")
    with pytest.raises(ConfigError, match="floor_heigth"):
        parse_config(OccupancyConfig, {"floor_heigth": 0.1}, "occ.yaml")
