"""The generated MuJoCo scene: every registered scenario, the calibration target, the truth map,
the textures."""

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.grid import GridSpec
from planning.transforms import invert, pose_matrix
from sim.scenario.loading import list_scenarios, load_scenario, sample_variant
from sim.scenario.schema import ScenarioSpec, TextureSpec
from sim.world.meshes import box_mesh, cylinder_mesh
from sim.world.mj import load_mujoco
from sim.world.rig import SimStereoRig
from sim.world.scene import calib_target_points, camera_intrinsics
from sim.world.textures import _brick_index, make_texture
from sim.world.truth_map import truth_occupancy
from stereo.chessboard import board_image
from stereo.config import parse_config


@pytest.mark.parametrize("scenario_id", [e.id for e in list_scenarios()])
def test_every_registered_scenario_loads_compiles_steps_and_renders(scenario_id):
    spec = sample_variant(load_scenario(scenario_id), 1)
    with SimStereoRig(spec, width=96, height=72) as rig:
        rig.agv.command(0.2, 0.3)
        rig.step(0.3)
        frame = rig.read()
        assert rig.agv.velocity[0] > 0.05  # it drives
        assert frame.left.shape == (72, 96, 3) and frame.left.dtype == np.uint8
        assert np.isfinite(frame.truth.depth).mean() > 0.3
        assert np.nanmin(frame.truth.depth) > spec.rig.near
    if spec.calibration_session is not None:  # the board waits under the floor, unseen
        board = rig.model.body("calib_target").id
        assert rig.data.xpos[board][2] < 0


def _bracket_ok(lo: float, hi: float, first: int, last: int) -> bool:
    """Pixels whose centres lie in [lo, hi] are first..last (unless an edge is within 0.02 px
    of a pixel centre, where rasterisation may go either way)."""
    near = lambda t: abs(t - round(t)) < 0.02  # noqa: E731
    return ((first == np.ceil(lo) or near(lo)) and (last == np.floor(hi) or near(hi)))


def test_camera_intrinsics_match_opencv_projection():
    """The front faces of cubes at known points cover exactly the pixels K projects them onto,
    also with an off-centre principal point (MuJoCo's principal offset has the opposite sign of
    OpenCV's cx, cy), at a size other than the rig's resolution."""
    mj = load_mujoco()
    cubes = [(0.0, 0.0, 0.2), (0.5, 0.6, 0.45), (0.3, -0.7, 0.0), (1.0, 0.9, 0.7)]
    spec = parse_config(ScenarioSpec, {
        "walls": {"enabled": False}, "floor": {"texture": {"kind": "textureless"}},
        "rig": {"focal": 400.0, "principal": [150.0, 130.0], "resolution": [320, 240]},
        "obstacles": [{"type": "box", "pose": {"x": 2.0 + dx, "y": dy}, "z": z,
                       "size": [0.1, 0.1, 0.1]} for dx, dy, z in cubes]})
    with SimStereoRig(spec, width=400, height=300) as rig:
        depth = rig.read().truth.depth
        T = rig.T_world_cam()
        K = rig.scene.K
    np.testing.assert_allclose(K, [[500, 0, 187.625], [0, 500, 162.625], [0, 0, 1]])
    for ob in spec.obstacles:
        x_face = ob.pose.x - 0.05
        corners = np.array([[x_face, ob.pose.y + sy * 0.05, ob.z + 0.05 + sz * 0.05, 1.0]
                            for sy in (-1, 1) for sz in (-1, 1)])
        p = (np.linalg.inv(T) @ corners.T)[:3]
        uv = (K @ p)[:2] / p[2]
        ys, xs = np.nonzero(np.abs(depth - p[2, 0]) < 1e-4)  # the cube's front face only
        assert len(xs) > 100
        assert _bracket_ok(uv[0].min(), uv[0].max(), xs.min(), xs.max()), (uv, xs.min(), xs.max())
        assert _bracket_ok(uv[1].min(), uv[1].max(), ys.min(), ys.max()), (uv, ys.min(), ys.max())
    focal, principal = camera_intrinsics(K, (400, 300))
    model = rig.scene.model
    np.testing.assert_allclose(model.cam_intrinsic[rig.scene.cam_left] / 1e-5,
                               [*focal, *principal], rtol=1e-6)
    assert mj.mj_name2id(model, mj.mjtObj.mjOBJ_CAMERA, "cam_right") == rig.scene.cam_right


def test_the_left_camera_sits_at_the_mount_and_the_right_one_a_baseline_to_its_right():
    mount = {"x": 0.1, "y": 0.05, "height": 0.4, "pitch": 0.3}
    spec = parse_config(ScenarioSpec, {
        "agv": {"camera": mount}, "rig": {"baseline": 0.08, "resolution": [64, 48]},
        "start": {"x": 0.5, "y": -0.2, "yaw": 0.7}})
    with SimStereoRig(spec) as rig:  # poses only: nothing is rendered
        T_world_left = pose_matrix(rig.agv.pose) @ spec.agv.camera.T_robot_cam()
        np.testing.assert_allclose(rig.T_world_cam(), T_world_left, atol=1e-12)
        T_world_right = rig.T_world_cam(rig.scene.cam_right)
    np.testing.assert_allclose(T_world_right[:3, :3], T_world_left[:3, :3], atol=1e-12)
    right_in_left = invert(T_world_left) @ T_world_right[:, 3]
    np.testing.assert_allclose(right_in_left, [0.08, 0.0, 0.0, 1.0], atol=1e-12)  # OpenCV +x


def test_calibration_target_corners_are_where_calib_target_points_says():
    mj = load_mujoco()
    spec = parse_config(ScenarioSpec, {"calibration_session": {
        "board_cols": 9, "board_rows": 6, "square": 0.03, "border_squares": 1.0}})
    with SimStereoRig(spec) as rig:
        target = rig.scene.calib_target
        assert (target.cols, target.rows, target.square) == (9, 6, 0.03)
        pts_board = calib_target_points(target)
        assert pts_board.shape == (target.cols * target.rows, 3)
        for rotvec, tolerance in (((0.0, 0.0, 0.0), 0.07), ((0.3, -0.25, 0.1), 0.25)):
            # The board 0.7 m in front of the left camera, printed side facing it.
            R_cam_board = cv2.Rodrigues(np.array(rotvec))[0] @ np.diag([1.0, -1, -1])
            T_cam_board = np.eye(4)
            T_cam_board[:3, :3], T_cam_board[:3, 3] = R_cam_board, (0.03, -0.02, 0.7)
            T_world_board = rig.T_world_cam() @ T_cam_board
            quat = np.zeros(4)
            mj.mju_mat2Quat(quat, T_world_board[:3, :3].ravel())
            rig.data.mocap_pos[rig.scene.calib_mocap] = T_world_board[:3, 3]
            rig.data.mocap_quat[rig.scene.calib_mocap] = quat
            rig.forward()
            frame = rig.read()
            pts_cam = pts_board @ R_cam_board.T + T_cam_board[:3, 3]
            expected = (pts_cam @ rig.calibration.K1.T)[:, :2] / pts_cam[:, 2:]
            grey = cv2.cvtColor(frame.left, cv2.COLOR_RGB2GRAY)
            found, corners = cv2.findChessboardCornersSB(grey, (target.cols, target.rows),
                                                         flags=cv2.CALIB_CB_ACCURACY)
            assert found
            corners = corners.reshape(-1, 2)
            if np.linalg.norm(corners[0] - expected[0]) > np.linalg.norm(corners[-1] - expected[0]):
                corners = corners[::-1]  # the detector may start from the opposite corner
            err = corners - expected
            # Face-on the detector is exact; tilted, its blur bias reaches 0.2 px at far corners.
            assert np.abs(err).max() < tolerance and np.abs(err.mean(axis=0)).max() < 0.04


def test_board_image_has_its_corners_on_texel_edges():
    img = board_image((4, 3), 10, border_squares=1.0)
    assert img.shape == (40 + 20, 50 + 20)
    assert img[0, 0] == 255 and img[10, 10] == 0 and img[10, 20] == 255  # border, black, white
    assert img[29, 29] == img[30, 30] == 0 and img[29, 30] == img[30, 29] == 255  # corner (1, 1)


def test_textures_are_seeded_tile_seamlessly_and_textureless_is_flat():
    rng = lambda: np.random.default_rng(5)  # noqa: E731
    for kind in ("noise", "bricks", "checker"):
        tex = TextureSpec(kind=kind, scale=0.05, contrast=0.8)
        a = make_texture(tex, (0.5, 0.4, 0.3), 128, rng())
        assert np.array_equal(a, make_texture(tex, (0.5, 0.4, 0.3), 128, rng()))
        assert not np.array_equal(a, make_texture(tex, (0.5, 0.4, 0.3), 128,
                                                  np.random.default_rng(6)))
        grey = a.astype(float).mean(axis=2)
        for g in (grey, grey.T):  # horizontal and vertical repeats
            inner = np.abs(np.diff(g, axis=1)).mean(axis=0)
            seam = np.abs(g[:, 0] - g[:, -1]).mean()  # the wrap-around neighbours
            assert seam <= inner.max() + 1, kind  # no worse than an edge inside the pattern
            if kind == "noise":
                assert seam < 2.5 * inner.mean() + 1
        assert grey.std() > 10, kind
    assert make_texture(TextureSpec(kind="textureless"), (0.5, 0.5, 0.5), 64, rng()) is None


@settings(deadline=None, max_examples=40)
@given(st.integers(1, 12), st.integers(1, 9), st.integers(1, 40), st.integers(0, 2**31 - 1))
def test_each_texel_finds_its_brick_as_a_comparison_with_every_brick_end_would(rows, cols, width,
                                                                               seed):
    rng = np.random.default_rng(seed)
    ends = np.sort(rng.uniform(0.0, width, (rows, cols)), axis=1)
    row = np.repeat(np.sort(rng.integers(0, rows, rows * 3))[:, None], width, axis=1)  # bands
    u = rng.uniform(0.0, width, row.shape)
    u[::4] = ends[row[::4, 0], 0][:, None]  # texels exactly on a brick end count it reached
    assert np.array_equal(_brick_index(u, row, ends), (u[..., None] >= ends[row]).sum(axis=-1))


def test_meshes_are_closed_and_outward():
    for verts, tex, faces in (box_mesh((0.2, 0.3, 0.4), 1.0), cylinder_mesh(0.3, 0.5, 1.0)):
        assert len(tex) == len(verts)
        a, b, c = (verts[faces[:, k]] for k in range(3))
        normals = np.cross(b - a, c - a)
        centroids = (a + b + c) / 3
        assert (np.einsum("ij,ij->i", normals, centroids) > 0).all()  # outward
        volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6
        expected = 0.4 * 0.6 * 0.8 if len(verts) == 24 else np.pi * 0.09 * 1.0
        assert volume == pytest.approx(expected, rel=1e-3)


def test_truth_map_of_an_axis_aligned_box_and_the_walls():
    spec = parse_config(ScenarioSpec, {
        "world": {"bounds": [-1.0, 3.0, -1.0, 1.0]}, "walls": {"thickness": 0.1},
        "obstacles": [{"type": "box", "pose": {"x": 2.0, "y": 0.5}, "size": [0.4, 0.6, 0.5]},
                      {"type": "box", "pose": {"x": 0.0, "y": 0.0}, "z": 0.5,
                       "size": [0.4, 0.4, 0.1]}]})  # above the robot: not an obstacle
    occ, grid = truth_occupancy(spec, 0.1)
    assert grid.origin == (-1.1, -1.1) and grid.shape == (22, 42)
    interior = occ[1:-1, 1:-1]
    assert occ[0].all() and occ[-1].all() and occ[:, 0].all() and occ[:, -1].all()
    rows, cols = np.nonzero(interior)
    # x 1.8..2.2 -> cols 29..32, y 0.2..0.8 -> rows 13..18 (edges touching cells do not count)
    assert (cols + 1).min() == 29 and (cols + 1).max() == 32
    assert (rows + 1).min() == 13 and (rows + 1).max() == 18 and interior.sum() == 24


def _inside(px, py, x, y, yaw, lx, ly, r, grow):
    """Sample points inside the box or the cylinder of the test, grown by ``grow`` m."""
    c, s = np.cos(yaw), np.sin(yaw)
    u = (px - x) * c + (py - y) * s
    v = -(px - x) * s + (py - y) * c
    box = (np.abs(u) <= lx / 2 + grow) & (np.abs(v) <= ly / 2 + grow)
    return box | (np.hypot(px + x, py + y) <= r + grow)


@settings(max_examples=30)
@given(x=st.floats(-1, 1), y=st.floats(-1, 1), yaw=st.floats(-3.2, 3.2),
       lx=st.floats(0.05, 1.0), ly=st.floats(0.05, 1.0), r=st.floats(0.05, 0.6))
def test_truth_map_cells_are_exactly_those_the_footprint_overlaps(x, y, yaw, lx, ly, r):
    """Against dense sampling (20 x 20 points per cell, edges included): a cell holding a point
    of the footprint shrunk by 1 mm is occupied; an occupied cell holds a point of the footprint
    grown by the sampling pitch."""
    spec = parse_config(ScenarioSpec, {"walls": {"enabled": False}, "obstacles": [
        {"type": "box", "pose": {"x": x, "y": y, "yaw": yaw}, "size": [lx, ly, 0.3]},
        {"type": "cylinder", "pose": {"x": -x, "y": -y}, "radius": r, "height": 0.3}]})
    n, k, res = 40, 20, 0.1
    grid = GridSpec(res, (-2.0, -2.0), (n, n))
    occ, _ = truth_occupancy(spec, grid)
    offsets = np.linspace(0.0, res, k)
    axis = (-2.0 + np.arange(n)[:, None] * res + offsets[None, :]).reshape(-1)
    PX, PY = np.meshgrid(axis, axis)

    def cells(grow):
        inside = _inside(PX, PY, x, y, yaw, lx, ly, r, grow)
        return inside.reshape(n, k, n, k).any(axis=(1, 3))

    assert (occ >= cells(-1e-3)).all()
    assert (occ <= cells(res / (k - 1) + 1e-3)).all()
    assert occ.any()
