"""Occupancy from exact synthetic point clouds of known boxes (planning.testing)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planning.drive import DriveLimits
from planning.grid import GridSpec
from planning.mount import CameraMount
from planning.occupancy import LogOddsMap
from planning.settings import NavigatorConfig, OccupancyConfig
from planning.stack import build_stack
from planning.testing import footprint, pinhole, render_points
from planning.transforms import camera_mount, pose_matrix, transform_points
from stereo.config import parse_config
from stereo.errors import ConfigError
from stereo.testing import example_rig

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


# Depth-error model: a camera at a cell centre looking along +x, a column of points in one
# cell straight ahead (OpenCV camera axes: z = world x, x = -world y, y = -world z).
R_ALONG_X = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
CAM = np.array([0.025, 0.025, 0.35])  # a cell centre of GRID, 0.35 m up


def _column_ahead(m: LogOddsMap, depth: float) -> None:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R_ALONG_X, CAM
    heights = np.linspace(0.1, 0.3, 8)
    m.update(np.column_stack([np.zeros(8), CAM[2] - heights, np.full(8, depth)]), T)


@given(cells=st.integers(10, 87), error_px=st.floats(0.0, 1.0),
       focal_baseline=st.floats(10.0, 80.0))
def test_hit_evidence_is_shared_over_the_depth_error(cells, error_px, focal_baseline):
    depth = cells * GRID.resolution  # the hit cell's centre, ``cells`` cells ahead
    cfg = OccupancyConfig(disparity_error_px=error_px, focal_baseline=focal_baseline)
    m = LogOddsMap(GRID, cfg)
    _column_ahead(m, depth)
    row, col = GRID.world_to_cell(CAM[:2])
    ray = m.log_odds[row, col:col + cells + 1]  # the camera's cell .. the hit cell
    spread = depth ** 2 * error_px / focal_baseline / GRID.resolution  # ΔZ in cells
    # l_hit shared over the cells ±ΔZ spans: in full while that is one cell or less
    assert ray[-1] == pytest.approx(cfg.log_odds_hit / max(1.0, 2.0 * spread))
    assert 0 < ray[-1] <= cfg.log_odds_hit
    assert (ray[:-1] == cfg.log_odds_miss).all()  # the ray up to the hit is seen free
    assert not (m.log_odds[:, col + cells + 1:] != 0).any()  # nothing behind the hit


def test_without_the_rig_every_point_is_exact():
    m = LogOddsMap(GRID, OccupancyConfig(disparity_error_px=1.0))  # no focal_baseline
    _column_ahead(m, 4.0)
    row, col = GRID.world_to_cell(CAM[:2])
    ray = m.log_odds[row, col:col + 81]
    assert ray[-1] == m.config.log_odds_hit and (ray[:-1] == m.config.log_odds_miss).all()


def test_a_far_noisy_hit_needs_more_frames_than_a_near_one():
    # f·B of a 640 px, 60° camera pair 6 cm apart; Δd 0.1 px: ΔZ = 3 mm at 1 m (0.06 cells:
    # l_hit 0.9 in full), 5.8 cm at 4.4 m (±1.16 cells: 0.39 a frame, occupied, > 0.5, after 2)
    cfg = OccupancyConfig(focal_baseline=554.256 * 0.06)
    frames = {}
    for depth in (1.0, 4.4):
        m = LogOddsMap(GRID, cfg)
        row, col = GRID.world_to_cell(CAM[:2] + np.array([depth, 0.0]))
        frames[depth] = next(k for k in range(1, 20)
                             if (_column_ahead(m, depth), m.occupied[row, col])[1])
    assert frames[1.0] == 1 and frames[4.4] == 2


def test_the_stack_gives_its_map_the_rig_f_times_b():
    calib = example_rig((320, 240))
    stack = build_stack(GRID, (1.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                        navigator=NavigatorConfig(), calibration=calib, mount=CameraMount())
    occ = stack.navigator.map.config
    assert occ.focal_baseline == pytest.approx(calib.focal * calib.rectified_baseline)
    assert occ.depth_error_per_m == pytest.approx(0.1 / occ.focal_baseline)


def test_a_hit_cell_keeps_where_its_surface_lies_not_its_centre():
    """A wall face 4 mm inside a 5 cm cell: the cell's centre is 2.1 cm off the face; the map
    keeps the face's position, and the clearance measured to it is the true one."""
    from planning.costmap import obstacle_distance
    face = 2.004  # the cell [2.00, 2.05) in x
    wall = np.array([[face, face + 0.3, -1.0, 1.0, 0.0, 0.5]])
    m = LogOddsMap(GRID, OccupancyConfig())
    for _ in range(3):
        observe(m, (0.0, 0.0, 0.0), wall)
    rows = np.arange(*GRID.world_to_cell(np.array([[2.02, -0.3], [2.02, 0.3]]))[:, 0])
    col = GRID.world_to_cell(np.array([2.02, 0.0]))[1]
    assert m.occupied[rows, col].all()
    np.testing.assert_allclose(m.surface_xy[rows, col, 0], face, atol=0.004)
    robot = GRID.world_to_cell(np.array([1.81, 0.0]))  # its cell's centre: x = 1.825
    d = obstacle_distance(m.occupied, GRID, surface_xy=m.surface_xy, max_distance=0.5)
    assert d[robot[0], robot[1]] == pytest.approx(face - 1.825, abs=0.005)
    assert obstacle_distance(m.occupied, GRID)[robot[0], robot[1]] == pytest.approx(0.2)


def test_near_memory_keeps_an_obstacle_too_near_to_measure_that_rays_pass():
    """A pillar mapped from afar, then beside the camera (nearer than min_depth: no points of
    its own) while the rays to what lies beyond cross its cells: near_memory keeps it."""
    pillar = np.array([[0.301, 0.399, -0.049, 0.049, 0.0, 0.5]])  # 0.3 m ahead of the origin
    cells = footprint(GRID, pillar)
    for near in (0.0, 0.5):
        m = LogOddsMap(GRID, OccupancyConfig(near_memory=near))
        m.log_odds[cells] = 2.0  # seen from afar
        pose = (0.0, 0.0, 0.0)
        for _ in range(3):  # the floor and the box beyond, as a mismatch would put them
            observe(m, pose, BOXES)
        kept = m.occupied[cells].all()
        assert kept == (near > 0)
    far = footprint(GRID, np.array([[0.95, 1.05, -0.15, -0.05, 0.0, 0.5]]))  # 1 m ahead
    m = LogOddsMap(GRID, OccupancyConfig(near_memory=0.5))
    m.log_odds[far] = 2.0
    for _ in range(3):
        observe(m, (0.0, 0.0, 0.0), BOXES)
    assert far.any() and not m.occupied[far].any()  # beyond near_memory: seen free


def test_opaque_points_keep_a_cell_with_too_few_points_to_hit_from_being_seen_through():
    """A box's corner seen at a grazing angle: fewer obstacle points in its cell than a hit
    needs, while the rays to the floor beyond (cast to cell centres) cross it. By default the
    rays clear it; with opaque_points it stays as mapped, and is still not hit."""
    T = pose_matrix(np.zeros(3)) @ MOUNT
    rc = tuple(GRID.world_to_cell(np.array([1.025, 0.025])))
    floor = np.column_stack([np.arange(1.2, 2.0, 0.05), np.full(16, 0.025), np.zeros(16)])
    few = np.array([[1.02, 0.02, 0.2], [1.03, 0.03, 0.2], [1.03, 0.02, 0.3]])
    cloud = transform_points(np.linalg.inv(T), np.vstack([floor, few]))
    for opaque, kept in ((None, False), (3, True)):
        m = LogOddsMap(GRID, OccupancyConfig(min_points=8, opaque_points=opaque))
        m.log_odds[rc] = 2.0  # mapped from a better angle
        for _ in range(5):
            m.update(cloud, T)
            assert not m.hits[rc]
        assert m.occupied[rc] == kept
    with pytest.raises(ValueError, match="opaque_points 9 must not exceed min_points 8"):
        OccupancyConfig(min_points=8, opaque_points=9)
