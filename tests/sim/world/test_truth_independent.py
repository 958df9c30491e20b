"""The rig's truth against independent code (sim.world.truth_check: MuJoCo ray casts, a plain
pinhole projection of the boxes' corners), and proof that the comparison catches a broken truth:
a principal point shifted in the renderer, a wrong focal length in the true calibration."""

import numpy as np
import pytest

import sim.world.lens as lens_module
import sim.world.scene as scene_module
from sim.scenario.schema import ScenarioSpec
from sim.world.rig import SimStereoRig
from sim.world.truth_check import check_frame
from stereo.config import parse_config

BOXES = [{"type": "box", "pose": {"x": 1.4, "y": 0.25, "yaw": 0.5}, "size": [0.4, 0.5, 0.6]},
         {"type": "box", "pose": {"x": 2.6, "y": -0.5, "yaw": -0.3}, "size": [0.6, 0.4, 0.8]}]
LENS = {"left": {"k1": -0.12, "k2": 0.05, "p1": 0.001, "principal_offset_px": [3.0, -2.0]},
        "right": {"k1": -0.1, "k2": 0.04, "principal_offset_px": [-2.0, 4.0]},
        "misalignment_rad": [0.004, -0.003, 0.002]}

#: Healthy truth is this close to the independent recomputation (measured: depth 2e-6 m, both
#: projections 1e-9 px on the ideal rig); a broken truth is far outside.
DEPTH_M, DISPARITY_PX, CALIBRATION_PX = 1e-4, 1e-3, 1e-3


def spec(**fields) -> ScenarioSpec:
    return parse_config(ScenarioSpec, {"walls": {"enabled": False}, "obstacles": BOXES,
                                       "agv": {"camera": {"pitch": 0.1}},
                                       "start": {"x": 0.0, "y": 0.0, "yaw": 0.05}, **fields},
                        "test")


def errors(scenario: ScenarioSpec):
    with SimStereoRig(scenario, width=320, height=240) as rig:
        e = check_frame(rig, rig.read(), samples=600)
    assert len(e.depth_m) > 300 and len(e.calibration_px) >= 16  # floor and both boxes seen
    return e


def test_ideal_rig_truth_matches_ray_casts_and_the_pinhole_projection():
    e = errors(spec())
    assert np.quantile(e.depth_m, 0.99) < DEPTH_M and e.depth_m.max() < 1e-2  # edge pixels
    assert np.quantile(e.disparity_px, 0.99) < DISPARITY_PX
    assert e.calibration_px.max() < CALIBRATION_PX


def test_lens_rig_truth_matches_ray_casts_and_the_configured_cameras():
    e = errors(spec(lens=LENS))
    assert np.quantile(e.depth_m, 0.95) < 2e-3  # resampled from the render: 2x2-block edges
    assert np.median(e.depth_m) < DEPTH_M
    assert e.calibration_px.max() < CALIBRATION_PX


def test_a_principal_point_shifted_in_the_renderer_is_caught(monkeypatch):
    real = scene_module.camera_intrinsics

    def shifted(K, size):
        focal, principal = real(K, size)
        return focal, [principal[0], principal[1] + 1.5]

    monkeypatch.setattr(scene_module, "camera_intrinsics", shifted)
    e = errors(spec())
    assert np.quantile(e.depth_m, 0.99) > 10 * DEPTH_M  # the floor's depth runs along v


@pytest.mark.parametrize("lens", [None, LENS], ids=["ideal", "lens"])
def test_a_wrong_focal_in_the_true_calibration_is_caught(monkeypatch, lens):
    real = lens_module.StereoCalibration.from_rig

    def wrong_focal(size, K1, D1, K2, D2, R, T):
        K1, K2 = K1.copy(), K2.copy()
        K1[0, 0] *= 1.01
        K2[0, 0] *= 1.01
        return real(size, K1, D1, K2, D2, R, T)

    monkeypatch.setattr(lens_module.StereoCalibration, "from_rig", staticmethod(wrong_focal))
    e = errors(spec() if lens is None else spec(lens=lens))
    assert e.calibration_px.max() > 0.5
    if lens is None:
        assert np.quantile(e.disparity_px, 0.9) > 10 * DISPARITY_PX
