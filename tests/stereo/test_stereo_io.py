"""Files: PLY read back with plyfile, PFM and KITTI PNG round trips, images, error messages."""

import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from plyfile import PlyData

from stereo.errors import InputFileError
from stereo.geometry import PointCloud
from stereo.io import (
    colorize_disparity,
    read_disparity,
    read_image,
    read_kitti_disparity,
    read_pfm,
    read_png_metadata,
    write_disparity,
    write_image,
    write_kitti_disparity,
    write_pfm,
    write_ply,
)


def _cloud(n: int, seed: int = 0) -> PointCloud:
    rng = np.random.default_rng(seed)
    return PointCloud(points=rng.normal(0, 2, (n, 3)).astype(np.float32),
                      colors=rng.integers(0, 256, (n, 3), dtype=np.uint8),
                      pixels=rng.integers(0, 100, (n, 2)).astype(np.int32))


@pytest.mark.parametrize("binary", [True, False])
def test_ply_reads_back_with_plyfile(tmp_path, binary):
    cloud = _cloud(257)
    path = tmp_path / "cloud.ply"
    write_ply(path, cloud, binary=binary, calibration_source="rig/calib.yaml",
              comments=["scene: two\nlines"])
    ply = PlyData.read(str(path))
    assert ply.text is not binary
    v = ply["vertex"]
    xyz = np.column_stack([v["x"], v["y"], v["z"]])
    rgb = np.column_stack([v["red"], v["green"], v["blue"]])
    np.testing.assert_array_equal(xyz, cloud.points)  # %.9g round-trips float32 exactly
    np.testing.assert_array_equal(rgb, cloud.colors)
    assert v["x"].dtype == np.float32 and v["red"].dtype == np.uint8
    assert "units: metres" in ply.comments
    assert "calibration: rig/calib.yaml" in ply.comments
    assert "scene: two lines" in ply.comments
    assert any(c.startswith("frame: OpenCV camera frame of the rectified left") for c in
               ply.comments)


def test_empty_ply_is_valid(tmp_path):
    write_ply(tmp_path / "e.ply", _cloud(0))
    assert PlyData.read(str(tmp_path / "e.ply"))["vertex"].count == 0


finite_or_nan = st.one_of(st.floats(-1e6, 1e6, width=32), st.just(float("nan")))


@given(hnp.arrays(np.float32, st.tuples(st.integers(1, 9), st.integers(1, 9)),
                  elements=finite_or_nan),
       st.booleans())
def test_pfm_round_trip(tmp_path_factory, data, colour):
    if colour:
        data = np.dstack([data, data * 2, -data])
    path = tmp_path_factory.mktemp("pfm") / "d.pfm"
    write_pfm(path, data)
    back = read_pfm(path)
    assert back.dtype == np.float32 and back.shape == data.shape
    np.testing.assert_array_equal(back, data)  # NaN compares equal here


def test_pfm_is_middlebury_layout(tmp_path):
    # Rows bottom to top, little-endian (negative scale), invalid as +inf; cv2 reads it too.
    d = np.array([[1, 2, np.nan], [4, 5, 6]], np.float32)
    write_pfm(tmp_path / "d.pfm", d)
    raw = (tmp_path / "d.pfm").read_bytes()
    assert raw.startswith(b"Pf\n3 2\n-1.0\n")
    body = np.frombuffer(raw[len(b"Pf\n3 2\n-1.0\n"):], "<f4").reshape(2, 3)
    np.testing.assert_array_equal(body, [[4, 5, 6], [1, 2, np.inf]])
    via_opencv = cv2.imread(str(tmp_path / "d.pfm"), cv2.IMREAD_UNCHANGED)
    np.testing.assert_array_equal(via_opencv, [[1, 2, np.inf], [4, 5, 6]])


def test_big_endian_pfm_reads(tmp_path):
    d = np.arange(6, dtype=np.float32).reshape(2, 3)
    (tmp_path / "b.pfm").write_bytes(b"Pf\n3 2\n1.0\n" + d[::-1].astype(">f4").tobytes())
    np.testing.assert_array_equal(read_pfm(tmp_path / "b.pfm"), d)


@given(hnp.arrays(np.float64, st.tuples(st.integers(1, 8), st.integers(1, 8)),
                  elements=st.one_of(st.floats(0, 255.99), st.just(float("nan")))))
def test_kitti_png_round_trip(tmp_path_factory, d):
    path = tmp_path_factory.mktemp("kitti") / "d.png"
    write_kitti_disparity(path, d, {"units": "px", "calibration": "c.yaml"})
    back = read_kitti_disparity(path)
    assert back.dtype == np.float32
    np.testing.assert_array_equal(np.isnan(back), np.isnan(d))
    ok = ~np.isnan(d)
    assert np.all(np.abs(back[ok] - d[ok]) <= np.maximum(1 / 512, np.where(d[ok] < 1 / 512,
                                                                          1 / 256, 0)) + 1e-6)
    assert read_png_metadata(path) == {"units": "px", "calibration": "c.yaml"}
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)  # what KITTI's devkit reads
    assert raw.dtype == np.uint16 and (raw[~ok] == 0).all()


def test_kitti_rejects_unrepresentable_values(tmp_path):
    with pytest.raises(ValueError, match=r"\[0, 255.998\]"):
        write_kitti_disparity(tmp_path / "d.png", np.array([[300.0]]))
    assert not (tmp_path / "d.png").exists()


def test_disparity_by_extension(tmp_path):
    d = np.array([[1.5, np.nan]], np.float32)
    for name in ("a.pfm", "a.png"):
        write_disparity(tmp_path / name, d)
        np.testing.assert_array_equal(read_disparity(tmp_path / name), d)
    with pytest.raises(InputFileError, match=r"a.tif: disparity files are .pfm"):
        write_disparity(tmp_path / "a.tif", d)
    with pytest.raises(InputFileError, match=r"a.exr: disparity files are .pfm"):
        read_disparity(tmp_path / "a.exr")


def test_images_are_rgb_and_writes_are_atomic(tmp_path):
    rgb = np.zeros((4, 5, 3), np.uint8)
    rgb[..., 0] = 200  # red
    write_image(tmp_path / "i.png", rgb)
    assert cv2.imread(str(tmp_path / "i.png"))[0, 0].tolist() == [0, 0, 200]  # BGR on disk
    np.testing.assert_array_equal(read_image(tmp_path / "i.png"), rgb)
    cv2.imwrite(str(tmp_path / "g.png"), np.full((3, 3), 7, np.uint8))
    assert read_image(tmp_path / "g.png").shape == (3, 3, 3)
    with pytest.raises(InputFileError, match=r"i.xyz: cannot write an image with extension"):
        write_image(tmp_path / "i.xyz", rgb)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g.png", "i.png"]


def test_read_errors_name_the_file(tmp_path):
    with pytest.raises(InputFileError, match=r"nope.png: file not found"):
        read_image(tmp_path / "nope.png")
    (tmp_path / "junk.png").write_bytes(b"not an image")
    with pytest.raises(InputFileError, match=r"junk.png: not an image file"):
        read_image(tmp_path / "junk.png")
    with pytest.raises(InputFileError, match=r"junk.png: not a 16-bit single-channel PNG"):
        read_kitti_disparity(tmp_path / "junk.png")
    with pytest.raises(InputFileError, match=r"junk.png: not a PNG file"):
        read_png_metadata(tmp_path / "junk.png")
    with pytest.raises(InputFileError, match=r"junk.png: not a PFM file"):
        read_pfm(tmp_path / "junk.png")
    (tmp_path / "short.pfm").write_bytes(b"Pf\n4 4\n-1.0\n" + b"\0" * 8)
    with pytest.raises(InputFileError, match=r"short.pfm: truncated PFM"):
        read_pfm(tmp_path / "short.pfm")
    with pytest.raises(InputFileError, match="cannot read"):
        read_image(tmp_path)


def _jpeg(size=(160, 120)) -> bytes:
    rng = np.random.default_rng(0)
    img = cv2.GaussianBlur(rng.integers(0, 256, (size[1], size[0], 3), dtype=np.uint8), (5, 5), 2)
    return cv2.imencode(".jpg", img)[1].tobytes()


@pytest.mark.parametrize(("damage", "message"), [
    (lambda d: d[:len(d) // 2] + b"\xff" * 50 + d[len(d) // 2 + 50:],
     r"bad.jpg: corrupt or truncated JPEG \(Corrupt JPEG data: premature end of data segment\)"),
    (lambda d: d[:-300], r"bad.jpg: not an image file OpenCV can decode"),  # cut short
])
def test_a_damaged_jpeg_is_an_error_and_libjpeg_says_nothing(tmp_path, capfd, damage, message):
    # libjpeg would decode the first with grey blocks and print "Corrupt JPEG data" to stderr
    path = tmp_path / "bad.jpg"
    path.write_bytes(damage(_jpeg()))
    with pytest.raises(InputFileError, match=message):
        read_image(path)
    from stereo.calibration_images import read_gray

    with pytest.raises(InputFileError, match=message):
        read_gray(path)
    assert capfd.readouterr().err == ""


def test_harmless_jpeg_warnings_and_other_output_pass(tmp_path, capfd):
    data = _jpeg()
    path = tmp_path / "junk.jpg"  # libjpeg: "2 extraneous bytes before marker 0xdb", no loss
    i = data.index(b"\xff\xdb")
    path.write_bytes(data[:i] + b"\x00\x00" + data[i:])
    assert read_image(path).shape == (120, 160, 3)
    assert capfd.readouterr().err == ""
    from stereo.io import _decoder_messages

    with _decoder_messages() as lines:  # what is not a decoder's goes on to stderr
        import os

        os.write(2, b"another thread's line\n")
    assert lines == [] and capfd.readouterr().err == "another thread's line\n"


def test_colorized_disparity_marks_invalid_black():
    d = np.array([[np.nan, 0.0, 32.0, 64.0]], np.float32)
    rgb = colorize_disparity(d, 64)
    assert rgb.shape == (1, 4, 3) and rgb.dtype == np.uint8
    assert (rgb[0, 0] == 0).all() and not (rgb[0, 1:] == 0).all(axis=1).any()
    assert not np.array_equal(rgb[0, 2], rgb[0, 3])
