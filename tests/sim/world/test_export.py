"""``stereonav render --export``: the simulator's frames in the public benchmarks' layouts,
read back by stereo.datasets and scored by ``stereonav eval`` (no download anywhere)."""

import json

import numpy as np
import pytest

from sim.scenario.loading import load_scenario
from sim.world.rig import SimStereoRig
from stereo.console import main
from stereo.datasets import find_benchmark, read_pair

SIZE = (160, 120)


@pytest.fixture(scope="module")
def truth():
    """The rig's own first frame, rendered independently of the export."""
    with SimStereoRig(load_scenario("box-1m-v0"), width=SIZE[0], height=SIZE[1]) as rig:
        return rig.read().truth


@pytest.mark.parametrize("layout", ["middlebury", "kitti", "eth3d"])
def test_export_round_trips_and_evaluates(tmp_path, capsys, truth, layout):
    out = tmp_path / "export"
    assert main(["render", "box-1m-v0", "--frames", "2", "--size", f"{SIZE[0]}x{SIZE[1]}",
                 "--export", layout, "--out", str(out)]) == 0
    pairs = find_benchmark(out)
    assert [p.layout for p in pairs] == [layout] * 2
    assert [p.name for p in pairs] == (["000000_10", "000001_10"] if layout == "kitti"
                                       else ["000000", "000001"])
    data = read_pair(pairs[0])
    known = np.isfinite(truth.disparity)
    np.testing.assert_array_equal(np.isfinite(data.truth), known)
    np.testing.assert_allclose(data.truth[known], truth.disparity[known],
                               atol=1 / 512 if layout == "kitti" else 0)
    # the occlusion mask keeps most of a box scene and drops the unseen left border
    assert 0.6 < data.nonocc[known].mean() < 1 and not data.nonocc[:, 0].any()
    calib = pairs[0].calib
    assert calib["f"] == pytest.approx(truth.calibration.focal, rel=1e-6)
    assert calib["baseline"] == pytest.approx(1000 * truth.calibration.rectified_baseline,
                                              rel=1e-5)
    capsys.readouterr()
    assert main(["eval", str(out), "--out", str(tmp_path / "eval"), "--num-disparities",
                 "32"]) == 0
    results = json.loads((tmp_path / "eval" / "results.json").read_text())
    all_ = results["pairs"][0]["scores"]["all"]
    assert 50 < all_["density"] <= 100
    assert all_["D1" if layout == "kitti" else "bad-2"] < 40
