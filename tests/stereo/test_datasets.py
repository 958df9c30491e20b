"""Benchmark layouts (stereo.datasets, stereonav eval) on hand-made small files: found, read,
scored with each benchmark's measures, refused when broken."""

import json

import cv2
import numpy as np
import pytest

from stereo.console import main
from stereo.datasets import (
    find_benchmark,
    occlusion_mask,
    read_calib_txt,
    read_pair,
    score,
    write_pair,
)
from stereo.errors import ConfigError, ImageSizeError, InputFileError
from stereo.io import write_kitti_disparity, write_pfm
from stereo.testing import slanted_plane_pair

#: calib.txt of Middlebury 2014's Adirondack (perfect), as distributed.
ADIRONDACK = """cam0=[4161.221 0 1445.577; 0 4161.221 984.686; 0 0 1]
cam1=[4161.221 0 1654.636; 0 4161.221 984.686; 0 0 1]
doffs=209.059
baseline=176.252
width=2880
height=1988
ndisp=280
isint=0
vmin=33
vmax=218
dyavg=0
dymax=0
"""


@pytest.fixture(scope="module")
def plane():
    return slanted_plane_pair((160, 96), d0=8, du=0.05, dv=0.02, focal=200, baseline=0.1)


def _write(folder, layout, plane, name="000000"):
    write_pair(folder, layout, name, plane.left, plane.right, plane.disparity, 200.0, 0.1,
               (79.5, 79.5, 47.5))


def test_middlebury_calib_txt_as_distributed(tmp_path):
    (tmp_path / "calib.txt").write_text(ADIRONDACK)
    c = read_calib_txt(tmp_path / "calib.txt")
    assert (c["f"], c["cx0"], c["cx1"], c["doffs"], c["ndisp"]) == (4161.221, 1445.577,
                                                                    1654.636, 209.059, 280)
    (tmp_path / "calib.txt").write_text(ADIRONDACK.replace("ndisp=280\n", ""))
    with pytest.raises(ConfigError, match=r"calib.txt: no ndisp \(the scene's disparity range\)"):
        read_calib_txt(tmp_path / "calib.txt")
    (tmp_path / "calib.txt").write_text(ADIRONDACK.replace("ndisp=280", "ndisp=many"))
    with pytest.raises(ConfigError, match=r"calib.txt: ndisp: expected a number"):
        read_calib_txt(tmp_path / "calib.txt")


@pytest.mark.parametrize("layout", ["middlebury", "kitti", "eth3d"])
def test_written_layouts_read_back_and_score_truth_as_perfect(tmp_path, plane, layout):
    _write(tmp_path, layout, plane)
    (pair,) = find_benchmark(tmp_path)
    assert pair.layout == layout
    data = read_pair(pair)
    np.testing.assert_array_equal(data.left, plane.left)
    tol = 1 / 512 if layout == "kitti" else 0
    np.testing.assert_allclose(data.truth, plane.disparity, atol=tol)
    if layout != "kitti":  # ndisp = the largest true disparity + 1, searched in 16s
        assert pair.num_disparities == 16 * -(-int(np.ceil(plane.disparity.max()) + 1) // 16)
    perfect, _ = score(pair, data, data.truth)
    off, _ = score(pair, data, data.truth + 5)
    for region, measures in perfect.items():
        for measure, value in measures.items():
            expected = 100 if measure == "density" else 0
            assert value == pytest.approx(expected, abs=1e-6), (region, measure)
            if measure == "avgerr":
                assert off[region][measure] == pytest.approx(5)
            elif measure != "density":
                assert off[region][measure] == 100, (region, measure)
    half = data.truth.copy()
    half[:, ::2] = np.nan  # missing = bad, density halved
    missing, _ = score(pair, data, half)
    first = next(m for m in ("bad-2", "bad-1", "D1") if m in missing["all"])
    assert missing["all"][first] == pytest.approx(50, abs=1)
    assert missing["all"]["density"] == pytest.approx(50, abs=1)


def test_kitti_foreground_needs_obj_map(tmp_path, plane):
    _write(tmp_path, "kitti", plane)
    (pair,) = find_benchmark(tmp_path / "training")
    est = plane.disparity.copy()
    est[:, 80:] += 10  # wrong on the right half
    _, notes = score(pair, read_pair(pair), est)
    assert notes == ["no obj_map/: D1-bg and D1-fg not computed"]
    objects = np.zeros(plane.disparity.shape, np.uint8)
    objects[:, 80:] = 1
    (tmp_path / "training" / "obj_map").mkdir()
    cv2.imwrite(str(tmp_path / "training" / "obj_map" / "000000_10.png"), objects)
    (pair,) = find_benchmark(tmp_path)
    scores, notes = score(pair, read_pair(pair), est)
    assert notes == [] and scores["fg"]["D1"] == 100 and scores["bg"]["D1"] == 0
    assert scores["all"]["D1"] == pytest.approx(50)


def test_occlusion_mask_of_a_step():
    """A box at 20 px before a wall at 5 px: the right camera does not see the 15 wall pixels
    left of the box, nor the pixels whose match leaves the image."""
    d = np.full((4, 100), 5.0, np.float32)
    d[:, 50:70] = 20.0
    visible = occlusion_mask(d)
    expected = np.ones_like(visible)
    expected[:, 35:50] = False
    expected[:, :5] = False
    np.testing.assert_array_equal(visible, expected)


def test_eval_command_writes_table_json_and_report(tmp_path, plane, capsys):
    for i in range(2):
        _write(tmp_path / "data", "middlebury", plane, f"scene{i}")
    code = main(["eval", str(tmp_path / "data"), "--out", str(tmp_path / "out"), "--backend",
                 "sgbm"])
    out = capsys.readouterr().out
    assert code == 0
    assert "middlebury: 2 pair(s)" in out and "bad-2 all %" in out and "density all %" in out
    results = json.loads((tmp_path / "out" / "results.json").read_text())
    assert [p["name"] for p in results["pairs"]] == ["scene0", "scene1"]
    assert results["pairs"][0]["num_disparities"] == 32 and results["matcher"]["backend"] == "sgbm"
    all_ = results["pairs"][0]["scores"]["all"]
    assert all_["bad-2"] < 25 and all_["density"] > 75  # the 16+ px left band has no match
    assert "<table>" in (tmp_path / "out" / "report.html").read_text()
    assert (tmp_path / "out" / "disparity" / "scene1.pfm").is_file()


def test_broken_datasets_name_the_file(tmp_path, plane):
    with pytest.raises(InputFileError, match=r"no benchmark layout found \(looked for "
                                             r"Middlebury or ETH3D scenes: im0.png, im1.png"):
        find_benchmark(tmp_path)
    _write(tmp_path, "eth3d", plane)
    write_pfm(tmp_path / "000000" / "disp0GT.pfm", np.zeros((10, 12), np.float32))
    (pair,) = find_benchmark(tmp_path)
    with pytest.raises(ImageSizeError, match=r"disp0GT.pfm: 12x10 px but im0.png is 160x96 px"):
        read_pair(pair)
    _write(tmp_path / "k", "kitti", plane)
    write_kitti_disparity(tmp_path / "k" / "training" / "disp_noc_0" / "000000_10.png",
                          np.zeros((96, 150), np.float32))
    (pair,) = find_benchmark(tmp_path / "k")
    with pytest.raises(ImageSizeError, match=r"disp_noc_0/000000_10.png: 150x96 px"):
        read_pair(pair)
