"""sim.world.calib_session: pose coverage, the comparison's sensitivity, and a full rendered session
recovered by the project's calibration within the issue's tolerances (also through the CLI)."""

import cv2
import numpy as np
import pytest

from sim.scenario.loading import load_scenario
from sim.scenario.schema import CalibSessionConfig
from sim.world import calib_session as cs
from sim.world.calib_session import (
    RECOVERED_CALIBRATION,
    TOLERANCES,
    TRUE_CALIBRATION,
    Stage,
    board_poses,
    compare_calibrations,
)
from sim.world.lens import LensModel
from stereo.calibration_report import coverage, view_parameters
from stereo.config import parse_config
from stereo.console import main
from stereo.errors import ConfigError
from stereo.stereo_calibration import StereoCalibration, load_calibration

SCENARIO = "calib-session-v0"


@pytest.fixture(scope="module")
def spec():
    return load_scenario(SCENARIO)


@pytest.fixture(scope="module")
def truth(spec) -> StereoCalibration:
    K = spec.rig.camera_matrix()
    return LensModel.build(spec.lens, K, spec.rig.baseline, spec.rig.resolution).calibration


def corners_cam(session: CalibSessionConfig, T_cam_board: np.ndarray) -> np.ndarray:
    """Inner corners in the left camera frame, row by row (board y up, as in sim.world.scene)."""
    i, j = np.meshgrid(np.arange(session.board_cols), np.arange(session.board_rows))
    board = np.c_[(i.ravel() - (session.board_cols - 1) / 2) * session.square,
                  -(j.ravel() - (session.board_rows - 1) / 2) * session.square,
                  np.zeros(i.size)]
    return board @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]


def project(calib: StereoCalibration, pts: np.ndarray, side: str) -> np.ndarray:
    if side == "left":
        return cv2.projectPoints(pts, np.zeros(3), np.zeros(3), calib.K1, calib.D1)[0][:, 0]
    return cv2.projectPoints(pts, cv2.Rodrigues(calib.R)[0], calib.T, calib.K2, calib.D2)[0][:, 0]


def test_poses_keep_the_board_in_both_views_and_cover_them(spec, truth):
    session = spec.calibration_session
    T_world_cam = np.eye(4)
    T_world_cam[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]  # looking along +x (REP-103)
    T_world_cam[:3, 3] = (0.0, 0.0, spec.agv.camera.height)
    stage = Stage(T_world_cam, spec.world.bounds)
    poses = board_poses(session, truth, np.random.default_rng(1), stage)
    again = board_poses(session, truth, np.random.default_rng(1), stage)
    assert len(poses) == session.views
    assert all(np.array_equal(a, b) for a, b in zip(poses, again, strict=True))
    w, h = truth.image_size
    params = {"left": [], "right": []}
    for T in poses:
        assert np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3))
        assert T[2, 2] < 0  # printed side (+z) faces the camera
        pts = corners_cam(session, T)
        world = pts @ T_world_cam[:3, :3].T + T_world_cam[:3, 3]
        assert (world[:, 2] > 0).all()  # above the floor
        for side in params:
            uv = project(truth, pts, side)
            assert ((uv > session.margin_px) & (uv < np.array([w, h]) - 1)).all()
            params[side].append(view_parameters(uv, session.pattern, truth.image_size))
    for side, p in params.items():
        cov = coverage(np.array(p))
        assert min(cov.x, cov.y, cov.skew) == 1.0 and cov.size > 0.8, (side, cov)
        uv = np.concatenate([project(truth, corners_cam(session, T), side) for T in poses])
        # corners reach every edge of the image (within 12 % of its size)
        assert (uv.min(axis=0) < 0.12 * np.array([w, h])).all()
        assert (uv.max(axis=0) > 0.88 * np.array([w, h])).all()


def test_a_board_too_large_for_the_view_is_a_config_error(truth):
    session = CalibSessionConfig(square=0.2, distance_m=(0.4, 0.6))
    with pytest.raises(ConfigError, match="fits in neither view"):
        board_poses(session, truth, np.random.default_rng(0))


def test_session_config_is_validated():
    with pytest.raises(ConfigError, match="square pattern"):
        parse_config(CalibSessionConfig, {"board_cols": 7, "board_rows": 7})
    with pytest.raises(ConfigError, match="distance_m"):
        parse_config(CalibSessionConfig, {"distance_m": [1.0, 0.5]})
    with pytest.raises(ConfigError, match="views"):
        parse_config(CalibSessionConfig, {"views": 3})


def perturbed(c: StereoCalibration, **change) -> StereoCalibration:
    parts = {k: np.array(getattr(c, k), copy=True) for k in ("K1", "D1", "K2", "D2", "R", "T")}
    for key, fn in change.items():
        parts[key] = fn(parts[key])
    return StereoCalibration.from_rig(c.image_size, **parts)


PP_SHIFT = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])  # cx + 1 px


def fails(rows) -> set[str]:
    return {r.quantity for r in rows if not r.ok}


def scaled_focal(k: float):
    def fn(K):
        K[0, 0] *= k
        K[1, 1] *= k
        return K
    return fn


def test_comparison_flags_each_kind_of_error_and_only_that(truth):
    rows = compare_calibrations(truth, truth)
    assert all(r.ok for r in rows) and max(r.error for r in rows) < 1e-6
    assert {r.quantity for r in rows} >= {"left fx", "right cy", "left distortion", "baseline",
                                          "epipolar error"}
    dist = {r.quantity: r for r in rows}["left distortion"]
    assert dist.true == dist.recovered > 20  # the scenario's lens moves pixels by > 20 px

    assert fails(compare_calibrations(truth, perturbed(truth, K1=scaled_focal(1.01)))) >= {
        "left fx", "left fy"}
    shifted = perturbed(truth, K2=lambda K: K + PP_SHIFT * 3.0)
    assert "right cx" in fails(compare_calibrations(truth, shifted))
    assert fails(compare_calibrations(truth, perturbed(truth, T=lambda T: T * 1.02))) == {
        "baseline"}
    tilted = perturbed(truth, R=lambda R: cv2.Rodrigues(np.array([2e-3, 0, 0]))[0] @ R)
    assert fails(compare_calibrations(truth, tilted)) == {"epipolar error"}
    # A focal length or principal point within tolerance is not counted again as distortion...
    small = perturbed(truth, K1=lambda K: scaled_focal(1.003)(K) + PP_SHIFT * 1.5)
    assert "left distortion" not in fails(compare_calibrations(truth, small))
    # ...but a wrong radial coefficient is, even a small one.
    assert fails(compare_calibrations(truth, perturbed(
        truth, D1=lambda D: D + np.array([0.004, 0, 0, 0, 0])))) >= {"left distortion"}


@pytest.fixture(scope="module")
def session_dir(tmp_path_factory, spec):
    """calib-session-v0 rendered and checked once through the CLI: (exit status, stdout, dir)."""
    import contextlib
    import io

    out = tmp_path_factory.mktemp("calib") / "session"
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        status = main(["calib-session", SCENARIO, "--out", str(out), "--check"])
    return status, buf.getvalue(), out


def test_cli_session_recovers_the_true_calibration(session_dir, spec, truth):
    status, text, out = session_dir
    session = spec.calibration_session
    names = sorted(p.name for p in (out / "left").iterdir())
    assert names == [f"{i:03d}.png" for i in range(session.views)]
    assert sorted(p.name for p in (out / "right").iterdir()) == names
    saved = load_calibration(out / TRUE_CALIBRATION)
    assert np.allclose(saved.K1, truth.K1) and np.allclose(saved.D2, truth.D2)
    assert np.allclose(saved.R, truth.R) and np.allclose(saved.T, truth.T)
    recovered = load_calibration(out / RECOVERED_CALIBRATION)
    rows = compare_calibrations(truth, recovered)
    by_name = {r.quantity: r for r in rows}
    assert status == 0, text
    assert all(r.ok for r in rows), [r for r in rows if not r.ok]
    # the figures the issue asks for, stated explicitly
    for side in ("left", "right"):
        assert by_name[f"{side} fx"].error <= 0.005 and by_name[f"{side} fy"].error <= 0.005
        assert by_name[f"{side} cx"].error <= 2 and by_name[f"{side} cy"].error <= 2
        assert by_name[f"{side} distortion"].error <= 0.5  # 0.3 fails seed 9 of 3..22
    assert by_name["baseline"].error <= 0.01 and by_name["epipolar error"].error <= 0.25
    assert "all within tolerance" in text and "left distortion" in text


def test_cli_exits_1_when_a_tolerance_is_not_met(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(TOLERANCES, "baseline", 0.0)  # no calibration is exact
    status = main(["calib-session", SCENARIO, "--out", str(tmp_path), "--views", "6", "--check"])
    out = capsys.readouterr().out
    assert status == 1
    assert "baseline" in out.splitlines()[-1] and "FAIL" in out


def test_same_seed_renders_bit_identical_sessions(tmp_path, spec):
    from sim.world.rig import SimStereoRig

    small = spec.model_copy(update={"calibration_session": spec.calibration_session.model_copy(
        update={"views": 5})})
    for name in ("a", "b"):
        with SimStereoRig(small, truth=False) as rig:
            cs.render_session(rig, tmp_path / name)
    for side in ("left", "right"):
        for f in sorted((tmp_path / "a" / side).iterdir()):
            assert f.read_bytes() == (tmp_path / "b" / side / f.name).read_bytes()


def test_cli_rejects_a_scenario_without_a_session(tmp_path, capsys):
    assert main(["calib-session", "box-1m-v0", "--out", str(tmp_path)]) == 2
    assert "calibration_session" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())
