"""The wheel ships the scenarios, suites, baselines and the example Pi config, and an installed
stereonav finds them from any working directory (writing its outputs there, never into
site-packages).

The wheel is built from a copy of the source, installed without dependencies into a fresh venv
that sees this environment's site-packages through a ``.pth`` line — a plain path, so this
environment's editable install of stereonav (a ``.pth`` of its own there) is not loaded and
cannot shadow the wheel.
"""

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("stereo", "planning", "sim", "hardware", "scenarios")
DATA = ("scenarios/*.yaml", "scenarios/suites/*.yaml", "scenarios/baselines/*.json",
        "scenarios/thresholds/*.yaml",
        "hardware/example-pi.yaml")


def _run(cmd, cwd, **kw):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.setdefault("MUJOCO_GL", "egl")
    return subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=240, **kw)


def _files(folder: Path) -> set[Path]:
    return {p.relative_to(folder) for p in folder.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts}


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(the fresh venv's bin folder, its site-packages, the wheel's file names)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    for package in PACKAGES:
        shutil.copytree(ROOT / package, src / package,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    proc = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                 "--quiet", "-w", tmp / "dist", src], tmp)
    assert proc.returncode == 0, proc.stderr
    (wheel,) = (tmp / "dist").glob("stereonav-*.whl")
    venv = tmp / "venv"
    proc = _run([sys.executable, "-m", "venv", "--without-pip", venv], tmp)
    assert proc.returncode == 0, proc.stderr
    python = venv / "bin" / "python"
    proc = _run([sys.executable, "-m", "pip", "--python", python, "install", "--quiet",
                 "--no-deps", "--no-index", wheel], tmp)
    assert proc.returncode == 0, proc.stderr
    site = Path(_run([python, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                     tmp).stdout.strip())
    (site / "stereonav-test-deps.pth").write_text(sysconfig.get_path("purelib") + "\n")
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
    return venv / "bin", site, names


@pytest.mark.slow
def test_wheel_contains_the_package_data(installed):
    _, _, names = installed
    expected = {p.relative_to(ROOT).as_posix() for pattern in DATA for p in ROOT.glob(pattern)}
    assert len(expected) > 10 and "scenarios/baselines/smoke.json" in expected
    assert expected <= names, sorted(expected - names)
    assert not any(n.startswith(("tests/", "build/")) for n in names)


@pytest.mark.slow
def test_installed_stereonav_runs_from_any_folder(installed, tmp_path):
    from sim.scenario.loading import list_scenarios

    bin_dir, site, _ = installed
    proc = _run([bin_dir / "python", "-c", "import sim, scenarios, stereo; "
                 "print(sim.__file__); print(scenarios.DIR); print(stereo.__file__)"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    for line in proc.stdout.splitlines():  # the wheel's files, not the source tree's
        assert Path(line).is_relative_to(site), proc.stdout

    proc = _run([bin_dir / "stereonav", "scenarios"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    ids = [e.id for e in list_scenarios()]
    assert ids and all(i in proc.stdout for i in ids), proc.stdout

    before = _files(site)
    proc = _run([bin_dir / "stereonav", "run", "smoke", "--max-frames", "1"], tmp_path)
    # A trimmed run may regress against the full run's baseline (exit 1); every job must run.
    assert proc.returncode in (0, 1), proc.stderr
    assert "no baseline at" not in proc.stdout  # scenarios/baselines/smoke.json was found
    results = json.loads((tmp_path / "out" / "runs" / "smoke" / "results.json").read_text())
    assert results["complete"] and results["jobs_done"] == results["jobs_total"] > 0
    assert [r["key"] for r in results["results"] if r["error"]] == []
    assert Path(results["suite_file"]).is_relative_to(site)
    assert _files(site) == before  # outputs went to the working folder only
