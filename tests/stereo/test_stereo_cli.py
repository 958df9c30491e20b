"""``stereonav disparity`` and ``stereonav measure``: outputs, and every bad input (one line,
exit 2, nothing written)."""

import numpy as np
import pytest
from plyfile import PlyData

from stereo.console import main
from stereo.io import read_disparity, read_png_metadata, write_image
from stereo.stereo_calibration import save_calibration
from stereo.testing import slanted_plane_pair

F, B = 400.0, 0.1


@pytest.fixture(scope="module")
def pair_dir(tmp_path_factory):
    """Rectified synthetic pair (ideal rig, so raw == rectified) and its calibration."""
    d = tmp_path_factory.mktemp("pair")
    pair = slanted_plane_pair((256, 160), d0=16, du=0.05, dv=0.02, focal=F, baseline=B)
    write_image(d / "left.png", pair.left)
    write_image(d / "right.png", pair.right)
    write_image(d / "small.png", pair.left[:100])
    save_calibration(pair.calibration, d / "calib.yaml")
    (d / "stereo.yaml").write_text("num_disparities: 48\nbackend: sgbm\n")
    (d / "bad.yaml").write_text("num_disparities: 40\n")
    (d / "junk.png").write_bytes(b"junk")
    return d, pair


def _run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_disparity_writes_every_output(pair_dir, tmp_path, capsys):
    d, pair = pair_dir
    code, out, err = _run(capsys, "disparity", d / "left.png", d / "right.png", "--calib",
                          d / "calib.yaml", "--config", d / "stereo.yaml", "--backend",
                          "sgbm+wls", "--out", tmp_path / "d.pfm", "--png", tmp_path / "v.png",
                          "--depth", tmp_path / "z.pfm", "--ply", tmp_path / "c.ply")
    assert code == 0, err
    for stage in ("rectify", "match", "match.left", "match.right", "match.wls", "reproject",
                  "total"):
        assert any(line.split()[:1] == [stage] for line in out.splitlines()), stage
    disparity = read_disparity(tmp_path / "d.pfm")
    ok = np.isfinite(disparity)
    ok[:, :60] = False
    assert np.abs(disparity[ok] - pair.disparity[ok]).mean() < 0.5
    depth = read_disparity(tmp_path / "z.pfm")
    np.testing.assert_allclose(depth[ok], F * B / disparity[ok], rtol=1e-4)
    ply = PlyData.read(str(tmp_path / "c.ply"))
    assert ply["vertex"].count > 1000 and f"calibration: {d / 'calib.yaml'}" in ply.comments
    assert (tmp_path / "v.png").stat().st_size > 0


def test_rectified_pair_with_focal_and_baseline(pair_dir, tmp_path, capsys):
    d, _ = pair_dir
    code, out, err = _run(capsys, "disparity", d / "left.png", d / "right.png", "--rectified",
                          "--focal", F, "--baseline", B, "--backend", "bm", "--out",
                          tmp_path / "d.png", "--depth", tmp_path / "z.png", "--ply",
                          tmp_path / "c.ply", "--ascii")
    assert code == 0, err
    assert "rectify" in out and "bm:" in out
    meta = read_png_metadata(tmp_path / "d.png")
    assert meta["backend"] == "bm" and meta["units"] == "px"
    assert read_png_metadata(tmp_path / "z.png")["units"] == "m"
    assert PlyData.read(str(tmp_path / "c.ply")).text


def test_rectified_pair_without_geometry_gives_disparity_only(pair_dir, tmp_path, capsys):
    d, _ = pair_dir
    code, out, _ = _run(capsys, "disparity", d / "left.png", d / "right.png", "--rectified",
                        "--out", tmp_path / "d.pfm")
    assert code == 0 and "match.left" in out and "points" not in out
    assert read_disparity(tmp_path / "d.pfm").shape == (160, 256)


def test_range_and_block_options_override_the_configuration(pair_dir, tmp_path, capsys):
    """stereo.yaml says 48 disparities from 0: --min-disparity 20 --num-disparities 16 keeps
    every value in [20, 35] px and the plane right inside it; --block-size changes the result
    (bad values are refused in tests/test_bad_input_values.py)."""
    d, pair = pair_dir
    results = []
    for block in ("7", "5"):
        code, _, err = _run(capsys, "disparity", d / "left.png", d / "right.png", "--rectified",
                            "--config", d / "stereo.yaml", "--min-disparity", "20",
                            "--num-disparities", "16", "--block-size", block, "--out",
                            tmp_path / f"d{block}.pfm")
        assert code == 0, err
        results.append(read_disparity(tmp_path / f"d{block}.pfm"))
    disparity = results[0]
    have = np.isfinite(disparity)
    assert disparity[have].min() >= 20 and disparity[have].max() <= 35
    inside = (pair.disparity > 21) & (pair.disparity < 34)
    assert np.mean(np.abs(disparity - pair.disparity)[inside] < 1) > 0.9
    assert not np.array_equal(results[0], results[1], equal_nan=True)


def test_measure_prints_distance_with_uncertainty(pair_dir, capsys):
    d, pair = pair_dir
    code, out, err = _run(capsys, "measure", d / "left.png", d / "right.png", "--calib",
                          d / "calib.yaml", "--points", "150,40", "235,130")
    assert code == 0, err
    cx, cy = pair.calibration.P1[0, 2], pair.calibration.P1[1, 2]

    def point(u, v):
        z = F * B / pair.disparity[v, u]
        return np.array([(u - cx) * z / F, (v - cy) * z / F, z])

    true = np.linalg.norm(point(150, 40) - point(235, 130))
    line = next(x for x in out.splitlines() if x.startswith("distance:"))
    value, sigma = float(line.split()[1]), float(line.split()[4])
    assert abs(value - true) < 3 * sigma + 1e-3 and 0 < sigma < 0.05


BAD = [
    (["disparity", "{d}/left.png", "{d}/right.png", "--out", "{o}/d.pfm"],
     "give --calib YAML (raw pair) or --rectified"),
    (["disparity", "{d}/nope.png", "{d}/right.png", "--rectified", "--out", "{o}/d.pfm"],
     "nope.png: file not found"),
    (["disparity", "{d}/junk.png", "{d}/right.png", "--rectified", "--out", "{o}/d.pfm"],
     "junk.png: not an image file"),
    (["disparity", "{d}/small.png", "{d}/right.png", "--rectified", "--out", "{o}/d.pfm"],
     "small.png is 256x100 px but {d}/right.png is 256x160 px"),
    (["disparity", "{d}/small.png", "{d}/small.png", "--calib", "{d}/calib.yaml", "--out",
      "{o}/d.pfm"], "left image is 256x100 px but the calibration is for 256x160 px"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--calib", "{d}/none.yaml", "--out",
      "{o}/d.pfm"], "none.yaml: calibration file not found"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--calib", "{d}/stereo.yaml", "--out",
      "{o}/d.pfm"], "stereo.yaml"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--rectified", "--config", "{d}/bad.yaml",
      "--out", "{o}/d.pfm"], "bad.yaml: num_disparities: Value error, must be a positive "
                             "multiple of 16 (got 40)"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--rectified", "--config", "{d}/gone.yaml",
      "--out", "{o}/d.pfm"], "gone.yaml: file not found"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--rectified", "--out", "{o}/d.tif"],
     "--out {o}/d.tif: expected a file ending in .pfm or .png"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--rectified", "--out", "{o}/d.pfm",
      "--png", "{o}/v.pfm"], "--png {o}/v.pfm: expected a file ending in .png or .jpg"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--calib", "{d}/calib.yaml", "--out",
      "{o}/d.pfm", "--ply", "{o}/c.obj"], "--ply {o}/c.obj: expected a file ending in .ply"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--rectified", "--out", "{o}/d.pfm",
      "--ply", "{o}/c.ply"], "--depth and --ply with --rectified need --calib, or --focal"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--rectified", "--focal", "400", "--out",
      "{o}/d.pfm"], "--focal and --baseline must both be given and positive"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--calib", "{d}/calib.yaml", "--focal",
      "400", "--baseline", "0.1", "--out", "{o}/d.pfm"], "use them with --rectified and "
                                                         "without --calib"),
    (["disparity", "{d}/left.png", "{d}/right.png", "--rectified", "--out", "{o}/d.pfm",
      "--z-range", "4,1"], "--z-range: expected 0 <= NEAR < FAR (m), got 4,1"),
    (["measure", "{d}/left.png", "{d}/right.png", "--calib", "{d}/calib.yaml", "--points",
      "2,40", "220,120"], "pixel (2, 40) has no valid disparity"),
    (["measure", "{d}/left.png", "{d}/right.png", "--calib", "{d}/calib.yaml", "--points",
      "900,40", "220,120"], "pixel (900, 40) is outside the 256x160 px image"),
    (["measure", "{d}/left.png", "{d}/right.png", "--calib", "{d}/calib.yaml", "--points",
      "100,40", "220,120", "--backend", "bm", "--config", "{d}/bm3.yaml"],
     "bm3.yaml: file not found"),
]


@pytest.mark.parametrize(("argv", "message"), BAD, ids=[m[:40] for _, m in BAD])
def test_bad_input_is_one_line_exit_2_and_writes_nothing(pair_dir, tmp_path, capsys, argv,
                                                         message):
    d, _ = pair_dir
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    code, _, err = _run(capsys, *[a.format(d=d, o=out_dir) for a in argv])
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"stereonav {argv[0]}: error: ")
    assert message.format(d=d, o=out_dir) in lines[0]
    assert list(out_dir.iterdir()) == []


@pytest.mark.parametrize(("option", "value", "message"), [
    ("--disparity-error", "0", "argument --disparity-error: expected a number > 0, got '0'"),
    ("--radius", "-1", "argument --radius: expected a whole number >= 0, got '-1'"),
])
def test_out_of_range_numbers_are_one_line_usage_errors(pair_dir, capsys, option, value,
                                                        message):
    d, _ = pair_dir
    with pytest.raises(SystemExit) as exc:
        main(["measure", str(d / "left.png"), str(d / "right.png"), "--calib",
              str(d / "calib.yaml"), "--points", "100,40", "220,120", option, value])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "(see stereonav measure --help)" in err


@pytest.mark.parametrize("points", [["1;2", "3,4"], ["1,2"]])
def test_bad_points_are_usage_errors(pair_dir, capsys, points):
    d, _ = pair_dir
    with pytest.raises(SystemExit) as exc:
        main(["measure", str(d / "left.png"), str(d / "right.png"), "--calib",
              str(d / "calib.yaml"), "--points", *points])
    assert exc.value.code == 2
    assert "--points" in capsys.readouterr().err
