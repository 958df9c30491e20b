"""Stereo calibration against a known rig: projected corners, then rendered distorted images."""

import shutil

import cv2
import numpy as np
import pytest
from synthetic_chessboard import board_poses, default_rig, project_views, write_session

from stereo import chessboard
from stereo.calibration import calibrate_stereo, calibrate_stereo_folder
from stereo.calibration_images import find_pairs
from stereo.calibration_report import coverage, view_parameters
from stereo.chessboard import check_pattern, find_corners, match_orientation
from stereo.errors import CalibrationError, ConfigError, InputFileError
from stereo.stereo_calibration import check_calibration

PATTERN, SQUARE = (9, 6), 0.04
RIG = default_rig()


def assert_recovers(calib, rig, epipolar_mean, *, epipolar_limit=0.2, lens_limit=None):
    """The issue's tolerances. With ``lens_limit`` also the lens model as a whole: the rays of a
    pixel grid over the central 80 % of the image (where the boards were) agree within that many
    px of the true focal."""
    for K, K_true in ((calib.K1, rig.K1), (calib.K2, rig.K2)):
        np.testing.assert_allclose(np.diag(K)[:2], np.diag(K_true)[:2], rtol=0.005)
        np.testing.assert_allclose(K[:2, 2], K_true[:2, 2], atol=2.0)
    assert calib.baseline == pytest.approx(np.linalg.norm(rig.T), rel=0.01)
    assert epipolar_mean < epipolar_limit
    if lens_limit is None:
        return
    w, h = rig.image_size
    grid = np.stack(np.meshgrid(np.linspace(0.1, 0.9, 9) * w, np.linspace(0.1, 0.9, 7) * h), -1)
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-12)
    for K, D, K_t, D_t in ((calib.K1, calib.D1, rig.K1, rig.D1),
                           (calib.K2, calib.D2, rig.K2, rig.D2)):
        rays, rays_t = (cv2.undistortPoints(grid.reshape(-1, 1, 2), k, d, criteria=crit)[:, 0]
                        for k, d in ((K, D), (K_t, D_t)))
        assert np.abs(rays - rays_t).max() * K_t[0, 0] < lens_limit


def projected(n=20, noise=0.1, seed=0, rig=RIG):
    rng = np.random.default_rng(seed)
    views = project_views(rig, PATTERN, SQUARE, board_poses(rig, PATTERN, SQUARE, n, rng), noise,
                          rng)
    return [f"v{i:02d}" for i in range(n)], [v[0] for v in views], [v[1] for v in views]


@pytest.mark.parametrize("seed", [0, 1])
def test_recovers_the_rig_from_projected_corners_with_noise(seed):
    names, left, right = projected(seed=seed)
    result = calibrate_stereo(names, left, right, RIG.image_size, PATTERN, SQUARE)
    r = result.report
    assert_recovers(result.calibration, RIG, r.epipolar_mean_px)
    assert [v.name for v in r.variants] == ["fixed intrinsics", "refined intrinsics"]
    chosen = [v for v in r.variants if v.chosen]
    assert len(chosen) == 1
    assert chosen[0].epipolar_mean_px == min(v.epipolar_mean_px for v in r.variants)
    assert chosen[0].epipolar_mean_px == r.epipolar_mean_px
    assert not r.rejected and len(r.used) == 20 and not r.problems
    result.check()
    assert 0.08 < r.rms_left_px < 0.15 and 0.08 < r.rms_stereo_px < 0.15
    check_calibration(result.calibration)
    text = result.format()
    for part in ("v19", "fixed intrinsics", "(chosen)", "Baseline: 0.12", "Coverage", "[#"):
        assert part in text


def test_outlier_views_are_rejected_with_the_reason_and_recalibrated():
    names, left, right = projected(n=16, seed=2)
    rng = np.random.default_rng(5)
    left[3] = left[3] + rng.normal(0, 3.0, left[3].shape).astype(np.float32)  # blurred view
    right[9] = right[10].copy()  # the board moved between the two exposures
    result = calibrate_stereo(names, left, right, RIG.image_size, PATTERN, SQUARE)
    rejected = {v.name: v.rejected for v in result.report.rejected}
    assert set(rejected) == {"v03", "v09"}
    assert rejected["v03"].startswith("left reprojection error")
    assert rejected["v09"].startswith("stereo reprojection error")
    assert "x the median" in rejected["v03"]
    assert_recovers(result.calibration, RIG, result.report.epipolar_mean_px)
    assert "Rejected views" in result.format() and "v09: stereo reprojection" in result.format()


def test_outliers_are_kept_with_a_warning_rather_than_fall_below_five_pairs():
    names, left, right = projected(n=5, seed=4)
    left[2] = left[2] + np.random.default_rng(1).normal(0, 2.0, left[2].shape).astype(np.float32)
    result = calibrate_stereo(names, left, right, RIG.image_size, PATTERN, SQUARE)
    assert not result.report.rejected
    assert ("views with large errors kept (dropping them would leave fewer than 5 pairs): v02"
            in result.report.warnings)


def test_swapped_pair_is_detected():
    names, left, right = projected(n=12, seed=3)
    result = calibrate_stereo(names, right, left, RIG.image_size, PATTERN, SQUARE)
    swapped = [w for w in result.report.problems if "swapped" in w]
    assert any(w.startswith("right-on-plus-x") for w in swapped)
    assert any(w.startswith("q-sign") for w in swapped)
    assert "FAILED sanity checks" in result.format()
    with pytest.raises(CalibrationError, match=r"fails sanity checks: .*swapped"):
        result.check()
    with pytest.raises(CalibrationError, match="swapped"):
        check_calibration(result.calibration)


def test_degenerate_views_are_a_calibration_error():
    same = np.full((PATTERN[0] * PATTERN[1], 2), 100, np.float32)
    with pytest.raises(CalibrationError, match=r"OpenCV could not calibrate these 6 views .*alike"):
        calibrate_stereo([f"v{i}" for i in range(6)], [same] * 6, [same] * 6, RIG.image_size,
                         PATTERN, SQUARE)


def test_too_few_pairs_is_an_error_listing_the_unusable_files():
    names, left, right = projected(n=4, noise=0.0)
    unusable = [("left/a.png", "chessboard (9x6 inner corners) not found"),
                ("right/b.png", "no left image of the same name")]
    with pytest.raises(CalibrationError) as err:
        calibrate_stereo(names, left, right, RIG.image_size, PATTERN, SQUARE, unusable=unusable)
    msg = str(err.value)
    assert "only 4 usable chessboard pairs (at least 5 needed" in msg
    assert "left/a.png: chessboard (9x6 inner corners) not found" in msg
    assert "right/b.png: no left image of the same name" in msg


@pytest.mark.parametrize(("pattern", "match"), [((6, 6), "square pattern"), ((2, 5), "3x3")])
def test_bad_patterns_say_inner_corners(pattern, match):
    with pytest.raises(ConfigError, match=match) as err:
        check_pattern(pattern)
    assert "inner corners" in str(err.value)


def test_right_numbering_is_matched_to_the_left():
    _, left, right = projected(n=1, noise=0.0)
    np.testing.assert_array_equal(match_orientation(left[0], right[0][::-1]), right[0])
    np.testing.assert_array_equal(match_orientation(left[0], right[0]), right[0])


def test_coverage_follows_ros_spans():
    np.testing.assert_allclose(list(coverage(np.array([[0, 0, 0.1, 0], [0.7, 0.7, 0.4, 0.5]]))
                                    .as_dict().values()), [1, 1, 1, 1])
    half = coverage(np.array([[0.2, 0.3, 0.1, 0.05], [0.55, 0.65, 0.2, 0.25]]))
    np.testing.assert_allclose([half.x, half.y, half.size, half.skew], [0.5, 0.5, 0.5, 0.5])
    # a fronto-parallel board in the middle of the image: centred, no skew
    cols, rows = PATTERN
    grid = np.mgrid[0:cols, 0:rows].T.reshape(-1, 2) * 20.0 + (240, 190)
    x, y, size, skew = view_parameters(grid, PATTERN, (640, 480))
    assert x == pytest.approx(0.5, abs=0.01) and y == pytest.approx(0.5, abs=0.01)
    assert skew == pytest.approx(0.0, abs=1e-9)
    assert size == pytest.approx(np.sqrt(160 * 100 / (640 * 480)))


# --- rendered images: detection exercised ------------------------------------------------------

@pytest.fixture(scope="module")
def session(tmp_path_factory):
    folder = tmp_path_factory.mktemp("session")
    rng = np.random.default_rng(7)
    write_session(folder, RIG, PATTERN, SQUARE, board_poses(RIG, PATTERN, SQUARE, 14, rng), rng)
    return folder


def test_recovers_the_rig_from_rendered_distorted_images(session):
    calls = []

    def progress(items, total):
        calls.append(total)
        return items

    result = calibrate_stereo_folder(session, PATTERN, SQUARE, progress=progress)
    assert calls == [14]
    r = result.report
    assert len(r.used) == 14 and not r.unusable
    assert_recovers(result.calibration, RIG, r.epipolar_mean_px, epipolar_limit=0.1,
                    lens_limit=1.0)
    assert r.rms_left_px < 0.1 and r.rms_right_px < 0.1


def test_classic_detector_is_the_fallback(session, monkeypatch):
    gray = cv2.imread(str(session / "left" / "view_00.png"), cv2.IMREAD_GRAYSCALE)
    expected = find_corners(gray, PATTERN)
    monkeypatch.setattr(chessboard.cv2, "findChessboardCornersSB", lambda *a, **k: (False, None))
    fallback = find_corners(gray, PATTERN)
    assert fallback is not None
    if np.abs(fallback - expected).max() > 5:
        fallback = fallback[::-1]
    assert np.abs(fallback - expected).max() < 0.3


def copy_views(session, folder, n):
    for side in ("left", "right"):
        (folder / side).mkdir()
        for i in range(n):
            shutil.copy(session / side / f"view_{i:02d}.png", folder / side)


def test_folder_with_few_boards_lists_every_unusable_file(session, tmp_path):
    copy_views(session, tmp_path, 4)
    blank = np.full((480, 640), 120, np.uint8)
    cv2.imwrite(str(tmp_path / "left" / "view_03.png"), blank)
    cv2.imwrite(str(tmp_path / "left" / "extra.png"), blank)
    with pytest.raises(CalibrationError) as err:
        calibrate_stereo_folder(tmp_path, PATTERN, SQUARE)
    msg = str(err.value)
    assert "only 3 usable chessboard pairs" in msg
    assert "left/view_03.png: chessboard (9x6 inner corners) not found" in msg
    assert "left/extra.png: no right image of the same name" in msg


# --- pair discovery ------------------------------------------------------------------------------

def test_pairs_from_left_right_folders_by_name(tmp_path):
    for side, names in (("left", ["2.png", "10.png", "only_l.png", "notes.txt"]),
                        ("right", ["10.png", "2.png", "only_r.jpg"])):
        (tmp_path / side).mkdir()
        for n in names:
            (tmp_path / side / n).write_bytes(b"")
    found = find_pairs(tmp_path)
    assert [p.name for p in found.pairs] == ["2.png", "10.png"]
    assert found.pairs[1].right == tmp_path / "right" / "10.png"
    assert [(p.name, why) for p, why in found.unmatched] == [
        ("only_l.png", "no right image of the same name"),
        ("only_r.jpg", "no left image of the same name")]


def test_pairs_from_prefixed_names_in_one_folder(tmp_path):
    for n in ["left_01.png", "right_01.png", "Left_02.png", "right_02.png", "left_03.png", "x.png"]:
        (tmp_path / n).write_bytes(b"")
    found = find_pairs(tmp_path)
    assert [(p.name, p.left.name, p.right.name) for p in found.pairs] == [
        ("01.png", "left_01.png", "right_01.png"), ("02.png", "Left_02.png", "right_02.png")]
    assert [p.name for p, _ in found.unmatched] == ["left_03.png"]


@pytest.mark.parametrize(("left", "right", "name"), [
    ("left/left01.jpg", "right/right01.jpg", "01.jpg"),
    ("left/cam_L_7.png", "right/cam_R_7.png", "cam_7.png"),
    ("img_L_3.png", "img_R_3.png", "img_3.png"),
    ("scene-left-2.png", "scene-right-2.png", "scene-2.png"),
    ("L01.png", "R01.png", "01.png"),
])
def test_pairs_whose_names_differ_only_by_the_side_word(tmp_path, left, right, name):
    extra = left.replace(".", "x.")  # a left image with no partner
    for n in (left, right, extra, "notes_L.txt", "other.png"):
        (tmp_path / n).parent.mkdir(exist_ok=True)
        (tmp_path / n).write_bytes(b"")
    found = find_pairs(tmp_path)
    assert [(p.name, p.left, p.right) for p in found.pairs] == [
        (name, tmp_path / left, tmp_path / right)]
    assert [p for p, _ in found.unmatched] == [tmp_path / extra]
    assert found.how.startswith("paired 1 view by ") and left in found.how and right in found.how
    swapped = find_pairs(tmp_path, swap=True)
    assert [(p.left, p.right) for p in swapped.pairs] == [(tmp_path / right, tmp_path / left)]
    assert "--swap" in swapped.how


def test_equal_names_win_over_side_words(tmp_path):
    for side in ("left", "right"):
        (tmp_path / side).mkdir()
        for n in ("left_1.png", "right_1.png"):
            (tmp_path / side / n).write_bytes(b"")
    found = find_pairs(tmp_path)
    assert [p.name for p in found.pairs] == ["left_1.png", "right_1.png"]
    assert "by equal names" in found.how


def test_missing_folder_and_folder_without_pairs(tmp_path):
    with pytest.raises(InputFileError, match=r"nope: calibration folder not found"):
        find_pairs(tmp_path / "nope")
    (tmp_path / "a.png").write_bytes(b"")
    with pytest.raises(InputFileError, match=r"no stereo pairs found .*left/ and right/"):
        find_pairs(tmp_path)
