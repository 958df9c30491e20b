"""Floor boundaries: obstacles where the seen floor ends below a region with no depth, against
exact ray-cast depth images (planning.testing.render_points) with the textureless faces' pixels
blanked."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.floor_boundary import floor_boundary_points
from planning.grid import GridSpec
from planning.occupancy import LogOddsMap
from planning.settings import OccupancyConfig
from planning.testing import footprint, pinhole, render_points
from planning.transforms import camera_mount, transform_points

SIZE = (320, 240)
K = pinhole(*SIZE, np.deg2rad(70))
CONFIG = OccupancyConfig(floor_boundary_height=0.15)
FAR_WALL = [5.0, 5.2, -4.0, 4.0, 0.0, 2.0]  # textured: it has depth


def panel(x, y, half_width=0.4, height=0.8):
    return [x, x + 0.05, y - half_width, y + half_width, 0.0, height]


def cloud(T_world_cam, boxes, blank=()):
    """(H·W, 3) camera-frame points of the first surface along each pixel, NaN where it lies
    inside one of the ``blank`` boxes (a textureless face) or where nothing is seen."""
    pts = render_points(K, SIZE, T_world_cam, np.array(boxes))
    world = transform_points(T_world_cam, pts)
    for b in blank:
        inside = np.all((world >= np.array(b[0::2]) - 1e-6) & (world <= np.array(b[1::2]) + 1e-6),
                        axis=1)
        pts[inside] = np.nan
    return pts


def depth_image(T_world_cam, boxes, blank=()):
    """(H, W) z-depth of :func:`cloud`."""
    return cloud(T_world_cam, boxes, blank)[:, 2].reshape(SIZE[1], SIZE[0])


def feet_in_view(T_world_cam, face):
    """Columns whose lowest pixel on ``face`` lies at its foot (within 5 cm of the floor): those
    where the floor is seen up to the face (beside a pitched camera's slanted silhouette edges,
    the floor is seen past the face's side)."""
    world = transform_points(T_world_cam, cloud(T_world_cam, [face, FAR_WALL]))
    world = world.reshape(SIZE[1], SIZE[0], 3)
    on = np.all((world >= np.array(face[0::2]) - 1e-6) & (world <= np.array(face[1::2]) + 1e-6),
                axis=2)
    lowest = SIZE[1] - 1 - np.argmax(on[::-1], axis=0)
    return int((on.any(axis=0) & (world[lowest, np.arange(SIZE[0]), 2] < 0.05)).sum())


def boundary_world(T, depth, config=CONFIG):
    return transform_points(T, floor_boundary_points(depth, K, T, (0.0, 0.0, 0.0), config))


@settings(max_examples=25, deadline=None)
@given(distance=st.floats(0.8, 3.5), offset=st.floats(-0.3, 0.3), pitch=st.floats(0.0, 0.3),
       height=st.floats(0.2, 0.35))
def test_a_textureless_panel_is_found_where_it_stands_on_the_floor(distance, offset, pitch,
                                                                  height):
    T = camera_mount(height, pitch)
    face = panel(distance, offset)
    depth = depth_image(T, [face, FAR_WALL], blank=[face])
    pts = boundary_world(T, depth)
    # one point per column that sees the panel's foot, each within half a row of floor of the
    # face (a row spans about d²/(f·h) there) and in the map's obstacle band
    assert len(pts) >= 0.9 * feet_in_view(T, face) > 0
    # (the first columns past a slanted silhouette edge see the floor a little beyond the
    # foot: within another row and a cell)
    row = distance ** 2 / (K[1, 1] * height)
    off = np.abs(pts[:, 0] - distance) - row / 2
    side = np.abs(pts[:, 1] - offset) - 0.4
    assert np.all(off <= row / 2 + 0.05) and np.mean(off <= 0.01) >= 0.9
    assert np.all(side <= 0.05) and np.mean(side <= 0.01) >= 0.9
    assert np.all((pts[:, 2] > CONFIG.floor_height) & (pts[:, 2] < CONFIG.robot_height))


def test_no_boundary_where_depth_is_everywhere_or_the_floor_shows_again_beyond_a_blank_patch():
    T = camera_mount(0.3, 0.1)
    textured = panel(1.5, 0.0)
    assert len(boundary_world(T, depth_image(T, [textured, FAR_WALL]))) == 0
    # a plain patch of floor 1.5-2.5 m ahead, the floor seen again behind it
    patch = [1.5, 2.5, -3.0, 3.0, -0.01, 0.01]
    low = OccupancyConfig(floor_boundary_height=0.02)  # so that the patch spans enough rows
    depth = depth_image(T, [FAR_WALL], blank=[patch])
    assert np.isnan(depth).any()
    assert len(boundary_world(T, depth, low)) == 0
    # the same patch ending at a blank face: a boundary
    face = panel(2.5, 0.0, half_width=3.0)
    assert len(boundary_world(T, depth_image(T, [face, FAR_WALL], blank=[patch, face]), low))


def test_a_blank_run_shorter_than_a_face_of_floor_boundary_height_is_not_one():
    T = camera_mount(0.3, 0.1)
    face = panel(1.5, 0.0)
    strip = panel(1.5, 0.0, height=0.05)  # its foot plain: a blank strip of ~8 rows at 1.5 m
    depth = depth_image(T, [face, FAR_WALL], blank=[strip])
    assert len(boundary_world(T, depth)) == 0
    assert len(boundary_world(T, depth, OccupancyConfig(floor_boundary_height=0.02)))
    assert len(boundary_world(T, depth, OccupancyConfig())) == 0  # 0: off


def test_the_map_holds_a_textureless_panel_only_with_its_floor_boundary():
    grid = GridSpec(0.05, (-0.5, -2.0), (80, 80))
    T = camera_mount(0.3, 0.1)
    face = panel(1.501, 0.001)
    points = cloud(T, [face, FAR_WALL], blank=[face])
    depth = points[:, 2].reshape(SIZE[1], SIZE[0])
    truth = footprint(grid, np.array([face]))
    with_depth, without = LogOddsMap(grid, CONFIG), LogOddsMap(grid, CONFIG)
    with_depth.update(points, T, depth=depth, K=K)
    without.update(points, T)
    assert not (without.occupied & truth).any()
    assert (with_depth.occupied & truth).sum() >= 0.9 * truth.sum()
    grown = np.zeros_like(truth)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            grown |= np.roll(truth, (dr, dc), axis=(0, 1))
    assert not (with_depth.occupied & ~grown).any()  # nothing more than a cell off the face
    with pytest.raises(ValueError, match="camera matrix"):
        with_depth.update(points, T, depth=depth)


def test_a_blank_occlusion_strip_beside_a_nearer_surface_is_no_boundary():
    """Left of a near box the left camera sees floor the right one cannot (blank after a
    left-right check): with the map's f·B that strip is recognised; without, it reads as a face.
    The occlusion is found by plain projection into a second, ray-cast right view."""
    baseline = 0.06
    T = camera_mount(0.3, 0.1)
    box = [0.6, 1.0, -0.6, -0.05, 0.0, 1.5]  # textured: it has depth
    pts = cloud(T, [box, FAR_WALL])
    T_right = T @ np.block([[np.eye(3), np.array([[baseline], [0.0], [0.0]])],
                            [np.zeros((1, 3)), np.ones((1, 1))]])
    right = depth_image(T_right, [box, FAR_WALL])
    with np.errstate(invalid="ignore"):
        u_r = np.round(K[0, 0] * (pts[:, 0] - baseline) / pts[:, 2] + K[0, 2])
    v = np.repeat(np.arange(SIZE[1]), SIZE[0])
    inside = np.isfinite(u_r) & (u_r >= 0) & (u_r < SIZE[0])
    seen_right = np.full(len(pts), np.nan)
    seen_right[inside] = right[v[inside], u_r[inside].astype(int)]
    occluded = inside & (seen_right < pts[:, 2] - 0.05)
    assert occluded.sum() > 100
    pts[occluded] = np.nan
    depth = pts[:, 2].reshape(SIZE[1], SIZE[0])
    stereo = OccupancyConfig(floor_boundary_height=0.15, focal_baseline=K[0, 0] * baseline)
    # every face has depth: any boundary is the strip's floor end, beside the box
    assert len(boundary_world(T, depth, CONFIG)) > 0
    assert len(boundary_world(T, depth, stereo)) == 0
