"""A core install (no extras) runs the core commands; the others name the extra to install.

``stereonav`` runs in a subprocess whose imports of the extras' packages fail: a
``sitecustomize.py`` on PYTHONPATH puts a finder first on ``sys.meta_path`` that raises
ModuleNotFoundError for them, as in an install without ``[sim]``, ``[pi]`` and ``[ray]``
(``STEREONAV_TEST_BLOCK`` picks the packages: default all of them).
"""

import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from synthetic_chessboard import board_poses, default_rig, write_session

from planning.grid import GridSpec, OccupancyMap
from planning.map_io import save_map
from stereo.io import write_image
from stereo.stereo_calibration import save_calibration
from stereo.testing import slanted_plane_pair

ROOT = Path(__file__).resolve().parents[1]
SIM = ("mujoco", "gymnasium", "ompl", "rerun", "matplotlib", "mcap", "mcap_ros2")
EXTRAS = (*SIM, "gpiozero", "ray")

SITECUSTOMIZE = textwrap.dedent("""\
    import os
    import sys

    BLOCKED = set(filter(None, os.environ.get("STEREONAV_TEST_BLOCK", "").split(",")))


    class _NotInstalled:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in BLOCKED:
                raise ModuleNotFoundError(f"No module named {name!r}", name=name)
            return None


    sys.meta_path.insert(0, _NotInstalled())
""")


@pytest.fixture(scope="module")
def shim(tmp_path_factory):
    d = tmp_path_factory.mktemp("shim")
    (d / "sitecustomize.py").write_text(SITECUSTOMIZE)
    return d


@pytest.fixture
def stereonav(shim, tmp_path):
    """Run ``python -m stereo.console ARGS`` in tmp_path with ``blocked`` not importable."""

    def run(*args, blocked=EXTRAS, module=("-m", "stereo.console")):
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        env.update(PYTHONPATH=str(shim), STEREONAV_TEST_BLOCK=",".join(blocked),
                   MUJOCO_GL=env.get("MUJOCO_GL", "egl"))
        return subprocess.run([sys.executable, *module, *map(str, args)], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=120)

    return run


def _one_line(proc, command: str, package: str, extra: str) -> None:
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.splitlines() == [
        f"stereonav {command} needs {package}: pip install 'stereonav[{extra}]'"], proc.stderr


def test_the_shim_hides_every_extra(stereonav):
    code = textwrap.dedent(f"""\
        import importlib
        for name in {EXTRAS!r}:
            try:
                importlib.import_module(name)
            except ModuleNotFoundError as exc:
                assert exc.name == name
            else:
                raise SystemExit(name + " imported")
        import cv2, numpy, scipy, numba, pydantic, yaml, plyfile, tqdm
        print("ok")
    """)
    proc = stereonav(module=("-c", code))
    assert proc.returncode == 0 and proc.stdout == "ok\n", proc.stderr
    proc = stereonav(module=("-c", "import mujoco"))
    assert proc.returncode == 1 and "No module named 'mujoco'" in proc.stderr
    assert stereonav(module=("-c", "import mujoco"), blocked=()).returncode == 0  # the control


@pytest.mark.parametrize("args", [
    ["--help"], ["calibrate", "--help"], ["disparity", "--help"], ["measure", "--help"],
    ["plan", "--help"], ["pi", "--help"], ["pi", "calib", "--help"], ["pi", "stream", "--help"],
    ["pi", "live", "--help"], ["pi", "pair", "--help"],
], ids=" ".join)
def test_core_commands_help(stereonav, args):
    proc = stereonav(*args)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("usage: stereonav") and proc.stderr == ""


def test_core_commands_run(stereonav, tmp_path):
    """calibrate, disparity, measure, plan and pi live --replay do their work; plan --png and
    --ompl stop before planning, pi live --motors before the first frame, with the one-line
    message."""
    rig = default_rig((320, 240))
    rng = np.random.default_rng(11)
    write_session(tmp_path / "views", rig, (9, 6), 0.04, board_poses(rig, (9, 6), 0.04, 6, rng),
                  rng)
    proc = stereonav("calibrate", "views", "--pattern", "9x6", "--square", "0.04",
                     "--out", "rig.yaml")
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "rig.yaml").is_file()
    pair = slanted_plane_pair((256, 160), d0=16, du=0.05, dv=0.02, focal=400.0, baseline=0.1)
    for side, image in (("left", pair.left), ("right", pair.right)):
        write_image(tmp_path / f"{side}.png", image)
        for k in range(2):
            write_image(tmp_path / "rec" / side / f"{k:06d}.png", image)
    save_calibration(pair.calibration, tmp_path / "calib.yaml")
    occ = np.zeros((20, 30), bool)
    occ[5:15, 12] = True
    save_map(tmp_path / "map.yaml",
             OccupancyMap(GridSpec(0.05, (-0.5, 0.0), occ.shape), occ, np.zeros_like(occ)))

    proc = stereonav("disparity", "left.png", "right.png", "--calib", "calib.yaml",
                     "--out", "d.pfm", "--ply", "c.ply")
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "d.pfm").is_file() and (tmp_path / "c.ply").is_file()
    proc = stereonav("measure", "left.png", "right.png", "--calib", "calib.yaml",
                     "--points", "200,80", "220,100")
    assert proc.returncode == 0 and "distance:" in proc.stdout, proc.stderr
    plan = ("plan", "map.yaml", "--start=-0.375,0.475", "--goal", "0.525,0.475")
    proc = stereonav(*plan)
    assert proc.returncode == 0 and proc.stdout.startswith("A*: "), proc.stderr
    for option, package in ((("--png", "p.png"), "matplotlib"), (("--ompl",), "ompl")):
        proc = stereonav(*plan, *option)
        _one_line(proc, "plan", package, "sim")
        assert proc.stdout == ""
    live = ("pi", "live", "--replay", "rec", "--calib", "calib.yaml", "--frames", "2")
    proc = stereonav(*live)
    assert proc.returncode == 0, proc.stderr
    assert "frame     1  nearest obstacle" in proc.stdout
    proc = stereonav(*live, "--motors", "--config", ROOT / "hardware" / "example-pi.yaml")
    _one_line(proc, "pi", "gpiozero", "pi")
    assert proc.stdout == ""


def test_pi_fake_needs_gpiozero(stereonav, tmp_path):
    proc = stereonav("pi", "calib", "--fake", "--out", "views", "--count", "1")
    _one_line(proc, "pi", "gpiozero", "pi")
    assert not (tmp_path / "views").exists()


@pytest.mark.parametrize("args", [
    ["render", "box-1m-v0", "--out", "frames"],
    ["episode", "box-1m-v0", "--max-steps", "1"],
    ["calib-session", "calib-session-v0", "--out", "session"],
    ["run", "smoke", "--max-frames", "1"],
    ["tune", "--out", "best.yaml", "--trials", "1", "--max-frames", "1"],
], ids=" ".join)
def test_simulator_commands_name_the_sim_extra(stereonav, tmp_path, args):
    proc = stereonav(*args)
    assert proc.returncode == 2, proc.stderr
    assert re.fullmatch(rf"stereonav {args[0]} needs ({'|'.join(SIM)}): "
                        r"pip install 'stereonav\[sim\]'\n", proc.stderr), proc.stderr
    assert list(tmp_path.iterdir()) == []  # nothing written (no out/, no partial results)


def test_ray_executor_names_the_ray_extra(stereonav, tmp_path):
    """With the simulator installed but not Ray: the executor imports ray in this process."""
    proc = stereonav("run", "smoke", "--max-frames", "1", "--executor", "ray", blocked=["ray"])
    _one_line(proc, "run", "ray", "ray")
    assert list(tmp_path.iterdir()) == []
