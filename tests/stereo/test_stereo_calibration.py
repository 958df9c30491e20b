"""Calibration files (FileStorage YAML round trip, validation, ROS camera_info), sanity checks."""

import cv2
import numpy as np
import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from stereo.errors import CalibrationError, InputFileError
from stereo.stereo_calibration import (
    StereoCalibration,
    calibration_to_yaml,
    check_calibration,
    export_ros_camera_info,
    load_calibration,
    save_calibration,
)

FIELDS = ("K1", "D1", "K2", "D2", "R", "T", "E", "F", "R1", "R2", "P1", "P2", "Q")


def rig(f=500.0, baseline=0.12, size=(640, 480), T=None, rms=(0.3, 0.31, 0.4),
        rvec=(0.01, -0.02, 0.003)):
    w, h = size
    K1 = np.array([[f, 0, w / 2 + 3], [0, f * 1.001, h / 2 - 2], [0, 0, 1]])
    K2 = np.array([[f * 1.01, 0, w / 2 - 4], [0, f * 1.01, h / 2 + 1], [0, 0, 1]])
    D = np.array([-0.1, 0.02, 0.001, -0.0005, 0.0])
    T = np.array([-baseline, 0.001, 0.002]) if T is None else np.asarray(T, float)
    return StereoCalibration.from_rig(size, K1, D, K2, D * 0.9, cv2.Rodrigues(np.array(rvec))[0],
                                      T, rms=rms)


rms_px = st.floats(0, 1e3)  # an RMS is never negative (-0.0 would not survive the text format)


@given(
    f=st.floats(100, 3000), baseline=st.floats(0.01, 1.0),
    size=st.tuples(st.integers(16, 4000), st.integers(16, 4000)),
    rvec=st.tuples(*[st.floats(-0.2, 0.2)] * 3),
    rms=st.tuples(st.floats(0, 5) | st.just(float("nan")), rms_px, rms_px),
)
def test_yaml_round_trip_is_exact_and_plain_filestorage_reads_it(tmp_path_factory, f, baseline,
                                                                  size, rvec, rms):
    calib = rig(f, baseline, size, rms=rms, rvec=rvec)
    path = tmp_path_factory.mktemp("c") / "calib.yaml"
    save_calibration(calib, path)
    back = load_calibration(path)
    assert back.image_size == calib.image_size
    for name in FIELDS:
        a, b = getattr(calib, name), getattr(back, name)
        assert a.shape == b.shape and b.dtype == np.float64, name
        np.testing.assert_array_equal(a, b, err_msg=name)
    for name in ("rms_left", "rms_right", "rms_stereo"):
        np.testing.assert_equal(getattr(back, name), getattr(calib, name))
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    assert fs.isOpened()
    np.testing.assert_array_equal(fs.getNode("K1").mat(), calib.K1)
    np.testing.assert_array_equal(fs.getNode("Q").mat(), calib.Q)
    assert int(fs.getNode("image_width").real()) == size[0]
    fs.release()


def _write(tmp_path, text):
    p = tmp_path / "calib.yaml"
    p.write_text(text)
    return p


def test_load_reports_missing_and_unreadable_files(tmp_path):
    with pytest.raises(InputFileError, match=r"nope.yaml: calibration file not found"):
        load_calibration(tmp_path / "nope.yaml")
    with pytest.raises(InputFileError, match=r"calib.yaml: calibration file is empty"):
        load_calibration(_write(tmp_path, ""))
    with pytest.raises(InputFileError, match=r"calib.yaml:1: not an OpenCV FileStorage"):
        load_calibration(_write(tmp_path, "just some text"))
    with pytest.raises(InputFileError, match=r"cannot read"):
        load_calibration(tmp_path)


def test_load_names_every_bad_field(tmp_path):
    text = calibration_to_yaml(rig())
    fs = cv2.FileStorage(text, cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY)
    out = cv2.FileStorage(".yaml", cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_MEMORY)
    for name in ("image_height", "D1", "K2", "D2", "T", "E", "F", "R1", "R2", "P1", "P2"):
        node = fs.getNode(name)
        out.write(name, node.real() if name == "image_height" else node.mat())
    out.write("image_width", -3)
    out.write("K1", np.eye(3)[:2])  # wrong shape
    R = np.eye(3)
    R[0, 0] = 2.0
    out.write("R", R)  # not a rotation
    out.write("rms_left", "low")
    # Q missing
    p = _write(tmp_path, out.releaseAndGetString())
    with pytest.raises(CalibrationError) as err:
        load_calibration(p)
    msg = str(err.value)
    assert msg.startswith(f"{p}: invalid calibration")
    for part in ("image_width: expected a positive integer (got -3.0)",
                 "K1: expected shape 3x3, got 2x3", "R: not a rotation matrix", "Q: missing",
                 "rms_left: expected a number (got 'low')"):
        assert part in msg


def test_load_rejects_non_finite_and_non_camera_matrices(tmp_path):
    calib = rig()
    K = calib.K2.copy()
    K[2, 0] = 1.0
    D = calib.D1.copy()
    D[0] = np.nan
    bad = StereoCalibration(**{**vars(calib), "K2": K, "D1": D})
    p = tmp_path / "c.yaml"
    save_calibration(bad, p)
    with pytest.raises(CalibrationError, match=r"D1: contains non-finite values; K2: not a camera"):
        load_calibration(p)


def test_failed_save_leaves_previous_file_untouched(tmp_path):
    p = tmp_path / "calib.yaml"
    save_calibration(rig(), p)
    before = p.read_bytes()
    broken = StereoCalibration(**{**vars(rig()), "Q": np.zeros(3)})  # cannot be reshaped 4x4
    with pytest.raises(ValueError):
        save_calibration(broken, p)
    assert p.read_bytes() == before
    assert sorted(x.name for x in tmp_path.iterdir()) == ["calib.yaml"]


def test_ros_camera_info_files(tmp_path):
    calib = rig()
    left, right = export_ros_camera_info(calib, tmp_path / "ros", names=("cam_l", "cam_r"))
    assert (left.name, right.name) == ("cam_l.yaml", "cam_r.yaml")
    info_l, info_r = (yaml.safe_load(p.read_text()) for p in (left, right))
    assert info_l["camera_name"] == "cam_l" and info_l["distortion_model"] == "plumb_bob"
    assert (info_l["image_width"], info_l["image_height"]) == (640, 480)
    np.testing.assert_array_equal(np.reshape(info_l["camera_matrix"]["data"], (3, 3)), calib.K1)
    np.testing.assert_array_equal(np.reshape(info_r["rectification_matrix"]["data"], (3, 3)),
                                  calib.R2)
    assert info_r["distortion_coefficients"] == {"rows": 1, "cols": 5,
                                                 "data": calib.D2.tolist()}
    P_r = np.reshape(info_r["projection_matrix"]["data"], (3, 4))
    assert P_r[0, 3] == pytest.approx(-P_r[0, 0] * calib.rectified_baseline)
    assert P_r[0, 3] < 0


def test_sanity_checks_pass_for_a_proper_rig():
    check_calibration(rig())


def test_swapped_cameras_fail_q_sign_and_side():
    with pytest.raises(CalibrationError) as err:
        check_calibration(rig(T=[0.12, 0.0, 0.0]))
    msg = str(err.value)
    assert "q-sign:" in msg and "behind the camera" in msg
    assert "right-on-plus-x:" in msg and "swapped" in msg


def test_implausible_baseline_focal_and_principal_point_are_named():
    with pytest.raises(CalibrationError, match=r"baseline: 120 m .*square size in metres"):
        check_calibration(rig(baseline=120.0))
    with pytest.raises(CalibrationError, match=r"focal: K1 fx = 20 px"):
        check_calibration(rig(f=20.0))
    calib = rig()
    K = calib.K1.copy()
    K[0, 2] = 700
    with pytest.raises(CalibrationError, match=r"principal-point: K1 \(cx, cy\) = \(700"):
        check_calibration(StereoCalibration(**{**vars(calib), "K1": K}))
