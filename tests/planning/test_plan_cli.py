"""``stereonav plan`` on saved maps: results, picture, OMPL table and every bad input."""

import numpy as np
import pytest

from planning.grid import GridSpec, OccupancyMap
from planning.map_io import save_map
from stereo.console import main


@pytest.fixture
def map_yaml(tmp_path):
    occ = np.zeros((20, 30), bool)  # 1.0 m x 1.5 m at 5 cm, origin (-0.5, 0.0)
    occ[5:15, 12] = True  # a wall segment
    occ[:, 25] = True  # a full wall: x >= 0.75 m is unreachable
    unknown = np.zeros_like(occ)
    unknown[0:3, 0:3] = True
    path = tmp_path / "map.yaml"
    save_map(path, OccupancyMap(GridSpec(0.05, (-0.5, 0.0), occ.shape), occ, unknown))
    return path


def run(capsys, *argv):
    code = main(["plan", *map(str, argv)])
    out, err = capsys.readouterr()
    return code, out, err


def test_plans_prints_and_draws(map_yaml, tmp_path, capsys):
    png = tmp_path / "out" / "paths.png"
    code, out, err = run(capsys, map_yaml, "--start=-0.375,0.175", "--goal", "0.525,0.175",
                         "--png", png)
    assert code == 0 and err == ""
    assert "A*: 0.900 m, smoothed 0.900 m (2 waypoints)" in out  # along row 3, below the wall
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_detour_lengths_and_unknown_cells(map_yaml, capsys):
    code, out, _ = run(capsys, map_yaml, "--start=-0.375,0.475", "--goal", "0.525,0.475")
    assert code == 0
    a_star = float(out.split("A*: ")[1].split(" m")[0])
    assert a_star > 0.9 + 0.2  # round the wall segment
    code, _, err = run(capsys, map_yaml, "--start=-0.475,0.025", "--goal", "0.525,0.475",
                       "--no-unknown")
    assert code == 2 and "--start -0.475,0.025 is in an unknown cell" in err


def test_ompl_cross_check_table(map_yaml, capsys):
    code, out, _ = run(capsys, map_yaml, "--start=-0.375,0.475", "--goal", "0.525,0.475",
                       "--ompl", "--time-budget", "0.2")
    assert code == 0
    for name in ("A* smoothed", "RRTstar", "PRMstar", "BITstar", "cross-check: agree"):
        assert name in out


@pytest.mark.parametrize(("argv", "message"), [
    (["--goal", "0.125,0.525"], "--goal 0.125,0.525 is in an obstacle (cell row 10, col 12"),
    (["--goal", "3,0.5"], "--goal 3,0.5 is outside the map"),
    (["--goal", "0.025,0.475", "--radius", "0.1"], "within --radius 0.1 m of an obstacle"),
])
def test_bad_endpoints_one_line_exit_2(map_yaml, capsys, argv, message):
    code, out, err = run(capsys, map_yaml, "--start=-0.375,0.475", *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and message in err


def test_a_negative_radius_is_a_one_line_usage_error(map_yaml, capsys):
    with pytest.raises(SystemExit) as exc:
        run(capsys, map_yaml, "--start=-0.375,0.475", "--goal", "0.5,0.5", "--radius=-1")
    err = capsys.readouterr().err
    assert exc.value.code == 2 and err.count("\n") == 1
    assert "argument --radius: expected a number >= 0, got '-1'" in err


def test_missing_or_broken_map(tmp_path, capsys):
    code, _, err = run(capsys, tmp_path / "none.yaml", "--start", "0,0", "--goal", "1,1")
    assert code == 2 and "none.yaml: file not found" in err and err.count("\n") == 1
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: x.png\nresolution: 0.05\norigin: [0, 0]\nnegate: 3\n")
    code, _, err = run(capsys, bad, "--start", "0,0", "--goal", "1,1")
    assert code == 2 and "bad.yaml" in err and "negate" in err and err.count("\n") == 1


def test_unreachable_goal_exits_1(map_yaml, capsys):
    code, out, _ = run(capsys, map_yaml, "--start=-0.375,0.475", "--goal", "0.875,0.475")
    assert code == 1 and "no path" in out


def test_snap_moves_a_blocked_goal(map_yaml, capsys):
    code, out, _ = run(capsys, map_yaml, "--start=-0.375,0.475", "--goal", "0.125,0.525",
                       "--snap")
    assert code == 0 and "goal snapped to the nearest free cell" in out
