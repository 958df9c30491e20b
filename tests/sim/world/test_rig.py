"""The simulated rig's images and truth against geometry known exactly."""

import os
import subprocess
import sys

import cv2
import numpy as np
import pytest

from sim.scenario.schema import ScenarioSpec
from sim.world.rig import SimStereoRig
from sim.world.truth_check import check_frame
from stereo.config import parse_config
from stereo.frame import FrameSource

CAM_X = 0.08  # the default camera mount: cameras 8 cm ahead of the robot origin


def scenario(**fields) -> ScenarioSpec:
    return parse_config(ScenarioSpec, fields, "test")


def wall_ahead(distance: float, **fields) -> ScenarioSpec:
    """A tall, wide box whose front face is ``distance`` m ahead of the cameras."""
    return scenario(walls={"enabled": False}, obstacles=[
        {"type": "box", "pose": {"x": CAM_X + distance + 0.1, "y": 0.0},
         "size": [0.2, 30.0, 10.0]}], **fields)


@pytest.mark.parametrize("distance", [1.5, 4.0])
def test_plane_renders_to_z_depth_within_1mm(distance):
    with SimStereoRig(wall_ahead(distance), width=320, height=240) as rig:
        depth = rig.read().truth.depth
    upper = depth[:120]  # rays at or above the horizon all hit the face
    assert np.abs(upper - distance).max() < 1e-3
    # z-depth, not range: the corner pixel's ray is ~37° off axis, its range 25% longer.
    assert abs(depth[0, 0] - distance) < 1e-3


def _box_distance(points, centre, yaw, half):
    c, s = np.cos(yaw), np.sin(yaw)
    local = (points - centre) @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    q = np.abs(local) - half
    outside = np.linalg.norm(np.maximum(q, 0), axis=-1)
    return np.abs(outside + np.minimum(q.max(axis=-1), 0))


def test_truth_depth_reprojects_onto_the_geoms_through_the_true_calibration():
    boxes = [((1.4, 0.2, 0.3), 0.5, (0.2, 0.3, 0.3)), ((2.5, -0.5, 0.4), -0.3, (0.3, 0.2, 0.4))]
    spec = scenario(
        walls={"enabled": False},
        rig={"focal": 500.0, "principal": [300.0, 250.0], "resolution": [640, 480]},
        agv={"camera": {"pitch": 0.15}},
        start={"x": 0.1, "y": -0.05, "yaw": 0.1},
        obstacles=[{"type": "box", "pose": {"x": c[0], "y": c[1], "yaw": yaw},
                    "z": c[2] - h[2], "size": [2 * v for v in h]} for c, yaw, h in boxes])
    with SimStereoRig(spec) as rig:
        frame = rig.read()
        independent = check_frame(rig, frame)
    truth = frame.truth
    calib = truth.calibration
    np.testing.assert_allclose(calib.K1, [[500, 0, 300], [0, 500, 250], [0, 0, 1]])
    np.testing.assert_allclose(calib.P1[:, :3], calib.K1)  # ideal rig: rectified == raw
    h, w = truth.depth.shape
    v, u = np.mgrid[0:h, 0:w]
    valid = np.isfinite(truth.depth)
    assert 0.3 < valid.mean() < 1.0  # some sky beyond the floor's edge is NaN
    z = truth.depth[valid].astype(np.float64)
    pts_cam = np.stack([(u[valid] - calib.K1[0, 2]) / calib.K1[0, 0] * z,
                        (v[valid] - calib.K1[1, 2]) / calib.K1[1, 1] * z, z], axis=1)
    pts_world = pts_cam @ truth.T_world_cam[:3, :3].T + truth.T_world_cam[:3, 3]
    dist = np.abs(pts_world[:, 2])  # the floor
    for centre, yaw, half in boxes:
        dist = np.minimum(dist, _box_distance(pts_world, np.array(centre), yaw, np.array(half)))
    assert np.quantile(dist, 0.999) < 1e-3 and dist.max() < 3e-3
    # Both boxes were seen.
    for centre, yaw, half in boxes:
        assert (_box_distance(pts_world, np.array(centre), yaw, np.array(half)) < 1e-3).sum() > 500
    # Disparity: the ray-cast hit points projected into both MuJoCo cameras (not f·B/Z of the
    # calibration under test).
    assert len(independent.disparity_px) > 200
    assert np.quantile(independent.disparity_px, 0.99) < 1e-3
    assert calib.baseline == pytest.approx(0.06)


def _subpixel_peak(scores: np.ndarray) -> float:
    i = int(np.argmax(scores))
    a, b, c = scores[i - 1], scores[i], scores[i + 1]
    return i + 0.5 * (a - c) / (a - 2 * b + c)


def test_truth_disparity_matches_the_images():
    """Patches of the left image, found in the right one, sit at the truth disparity."""
    spec = wall_ahead(1.2)
    with SimStereoRig(spec) as rig:
        frame = rig.read()
    left, right = (cv2.cvtColor(im, cv2.COLOR_RGB2GRAY).astype(np.float32)
                   for im in (frame.left, frame.right))
    half = 10
    errors = []
    for y in (60, 120, 180):
        for x in (200, 320, 440):
            patch = left[y - half:y + half + 1, x - half:x + half + 1]
            strip = right[y - half:y + half + 1, :]
            scores = cv2.matchTemplate(strip, patch, cv2.TM_CCOEFF_NORMED)[0]
            x_right = _subpixel_peak(scores) + half
            errors.append((x - x_right) - frame.truth.disparity[y, x])
    assert frame.truth.disparity[120, 320] == pytest.approx(554.256 * 0.06 / 1.2, rel=1e-4)
    assert np.abs(errors).max() < 0.1


def test_same_scenario_and_seed_give_identical_frames_other_seeds_differ():
    spec = scenario(obstacles=[{"type": "box", "pose": {"x": 2.0}, "size": [0.4, 0.4, 0.6]}])

    def frames(seed):
        with SimStereoRig(spec, seed=seed, width=160, height=120) as rig:
            rig.agv.command(0.3, 0.4)
            rig.step(0.5)
            return rig.read()

    a, b, c = frames(1), frames(1), frames(2)
    assert np.array_equal(a.left, b.left) and np.array_equal(a.right, b.right)
    assert np.array_equal(a.truth.depth, b.truth.depth, equal_nan=True)
    np.testing.assert_array_equal(a.truth.pose, b.truth.pose)
    assert not np.array_equal(a.left, c.left)  # textures follow the seed


def test_frame_source_protocol_time_and_pose():
    with SimStereoRig(scenario(start={"x": 0.5, "y": 0.2, "yaw": 0.3}),
                      width=64, height=48) as rig:
        assert isinstance(rig, FrameSource)
        first = rig.read()
        np.testing.assert_allclose(first.truth.pose, [0.5, 0.2, 0.3], atol=1e-6)
        # Left camera: 8 cm ahead, 3 cm left of the robot origin, 25 cm up, looking along yaw.
        T = first.truth.T_world_cam
        c, s = np.cos(0.3), np.sin(0.3)
        np.testing.assert_allclose(T[:3, 3], [0.5 + 0.08 * c - 0.03 * s,
                                              0.2 + 0.08 * s + 0.03 * c, 0.25], atol=2e-3)
        np.testing.assert_allclose(T[:3, 2], [c, s, 0.0], atol=1e-3)  # optical axis
        np.testing.assert_allclose(T[:3, 1], [0, 0, -1], atol=1e-3)  # image down = world down
        rig.step(0.1)
        frames = [f for _, f in zip(range(2), rig, strict=False)]
        assert [f.index for f in frames] == [1, 2]
        assert frames[0].t_left == pytest.approx(0.1) == frames[0].t_right


def test_capture_skew_renders_the_right_camera_later_and_restores_the_world():
    spec = scenario(lens={"capture_skew_s": 0.05},
                    obstacles=[{"type": "box", "pose": {"x": 1.5}, "size": [0.4, 0.4, 0.6]}])
    with SimStereoRig(spec, width=160, height=120) as rig:
        rig.agv.command(0.0, 1.5)
        rig.step(1.0)
        pose, t = rig.agv.pose.copy(), rig.time
        frame = rig.read()
        assert frame.skew == pytest.approx(round(0.05 / rig.timestep) * rig.timestep)
        np.testing.assert_array_equal(rig.agv.pose, pose)
        assert rig.time == t
        still = SimStereoRig(spec.model_copy(update={"lens": spec.lens.model_copy(
            update={"capture_skew_s": 0.0})}), width=160, height=120)
        still.agv.command(0.0, 1.5)
        still.step(1.0)
        unskewed = still.read()
        still.close()
        assert np.array_equal(frame.left, unskewed.left)
        assert not np.array_equal(frame.right, unskewed.right)  # the robot turned meanwhile


def test_missing_opengl_backend_is_a_clear_render_error():
    code = ("from sim.world.rig import SimStereoRig\nfrom sim.scenario.schema import ScenarioSpec\n"
            "from stereo.errors import RenderError\n"
            "try:\n    SimStereoRig(ScenarioSpec())\nexcept RenderError as e:\n    print(e)\n")
    env = {**os.environ, "MUJOCO_GL": "osmesa", "PYOPENGL_PLATFORM": "osmesa"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=60)
    assert "MUJOCO_GL='osmesa'" in out.stdout and "OSMesa" in out.stdout, out.stderr


def test_lens_model_truth_stays_exact_in_the_rectified_images():
    """With distortion, principal offsets and a misaligned right camera, the rectified images
    match at the truth disparity and the truth reprojects onto the wall through P1 and
    T_world_cam (which then includes the rectifying rotation)."""
    from stereo.rectify import Rectifier

    lens = {"left": {"k1": -0.12, "k2": 0.05, "p1": 0.001, "principal_offset_px": [3.0, -2.0]},
            "right": {"k1": -0.1, "k2": 0.04, "principal_offset_px": [-2.0, 4.0]},
            "misalignment_rad": [0.004, -0.003, 0.002]}
    with SimStereoRig(wall_ahead(1.2, lens=lens)) as rig:
        frame = rig.read()
    calib, truth = frame.truth.calibration, frame.truth
    assert not np.allclose(calib.R1, np.eye(3))
    rect = Rectifier(calib)
    left, right = (cv2.cvtColor(im, cv2.COLOR_RGB2GRAY).astype(np.float32)
                   for im in rect.rectify(frame.left, frame.right))
    half, errors = 10, []
    for y in (60, 120, 180):
        for x in (200, 320, 440):
            patch = left[y - half:y + half + 1, x - half:x + half + 1]
            scores = cv2.matchTemplate(right[y - half:y + half + 1], patch,
                                       cv2.TM_CCOEFF_NORMED)[0]
            errors.append((x - _subpixel_peak(scores) - half) - truth.disparity[y, x])
    assert np.abs(errors).max() < 0.15
    # Upper half: the wall's face, x = CAM_X + 1.2 in the world.
    v, u = np.mgrid[0:120, 0:640]
    z = truth.depth[:120].astype(np.float64)
    P = calib.P1
    pts = np.stack([(u - P[0, 2]) / P[0, 0] * z, (v - P[1, 2]) / P[1, 1] * z, z], axis=-1)
    world = pts.reshape(-1, 3) @ truth.T_world_cam[:3, :3].T + truth.T_world_cam[:3, 3]
    assert np.abs(world[:, 0] - (CAM_X + 1.2)).max() < 1e-3
