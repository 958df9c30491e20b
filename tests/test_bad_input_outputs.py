"""Output locations on the command line: checked before any work, published all or nothing,
and SIGTERM handled as Ctrl-C.

Every row of :data:`CASES` is a bad output location of one command — a folder where a file
goes, a parent that is a file, a wrong ending, a non-empty folder that must be new, an output
that is also an input, a disk that fills up half-way (RLIMIT_FSIZE: a write past it fails with
EFBIG) — and must end with exit status 2, one stderr line naming the option or path, no
traceback and nothing created or changed (:func:`tests.cli_contract.check_bad_input`). A row
whose failure comes after an earlier output was written (``--preview`` after the calibration,
``--ply`` after the disparity) proves that the earlier one is not left behind either.

The signal tests start ``episode --record --video``, ``render`` and ``run``, wait until they
are working (their staged temporaries exist), send SIGTERM and expect, within seconds, status
143 (128 + SIGTERM, what a shell reports for a process SIGTERM killed; Ctrl-C gives 130, SIGHUP
129), one line on stderr and no temporary or partial output left.

Read-only folders are not in the table: the tests run as root here, and root ignores
permissions; the parent-is-a-file and full-disk rows exercise the same paths.
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np
import pytest

from tests.cli_contract import ENV, Case, check_bad_input, run_stereonav, tree

# -- inputs (tiny) -------------------------------------------------------------------------------
PATTERN, SQUARE = (9, 6), 0.04
TINY_SUITE = """\
name: tiny
timeout_s: 120
checks:
  - {kind: stereo, frames: 1}
scenarios:
  - scenario: box-1m-v0
    checks:
      - {kind: stereo, frames: 1}
      - {kind: episode, agent: oracle, name: episode-oracle}
"""


def small_scenario(folder: Path) -> None:
    """small.yaml: box-1m-v0 at 64x48 px (its bases copied beside it)."""
    import scenarios

    for name in ("base.yaml", "box_1m.yaml"):
        shutil.copy(scenarios.DIR / name, folder / name)
    (folder / "small.yaml").write_text("extends: box_1m.yaml\nrig: {resolution: [64, 48]}\n")


@functools.cache
def _chessboard_session() -> Path:
    """Six synthetic chessboard pairs of a 320x240 rig (calibrates in about a second)."""
    from tests.synthetic_chessboard import board_poses, default_rig, write_session

    folder = Path(tempfile.mkdtemp(prefix="stereonav-outputs-session-"))
    rig = default_rig((320, 240))
    rng = np.random.default_rng(11)
    write_session(folder, rig, PATTERN, SQUARE, board_poses(rig, PATTERN, SQUARE, 6, rng), rng)
    return folder


@pytest.fixture(scope="module", autouse=True)
def _drop_session():
    yield
    if _chessboard_session.cache_info().currsize:
        shutil.rmtree(_chessboard_session(), ignore_errors=True)


def views(folder: Path) -> None:
    shutil.copytree(_chessboard_session(), folder / "views")


def pair(folder: Path, size: tuple[int, int] = (32, 24)) -> None:
    """left.png/right.png: a rectified pair of blocky noise, 8 px apart, and m.yaml (a matcher
    that fits the small image)."""
    w, h = size
    rng = np.random.default_rng(0)
    tex = (rng.random((h // 2, (w + 16) // 2)) * 255).astype(np.uint8)
    tex = cv2.resize(tex, (w + 16, h), interpolation=cv2.INTER_NEAREST)
    cv2.imwrite(str(folder / "left.png"), np.dstack([tex[:, 8:8 + w]] * 3))
    cv2.imwrite(str(folder / "right.png"), np.dstack([tex[:, :w]] * 3))
    (folder / "m.yaml").write_text("num_disparities: 16\nblock_size: 5\n")


def map_yaml(folder: Path) -> None:
    from planning.grid import GridSpec, OccupancyMap
    from planning.map_io import save_map

    occ = np.zeros((20, 30), bool)
    save_map(folder / "map.yaml", OccupancyMap(GridSpec(0.05, (0.0, 0.0), occ.shape), occ,
                                               np.zeros_like(occ)))


def suite(folder: Path) -> None:
    (folder / "tiny.yaml").write_text(TINY_SUITE)


def old_session(folder: Path) -> None:
    """An earlier calib-session with 8 pairs (000-007)."""
    for side in ("left", "right"):
        (folder / "session" / side).mkdir(parents=True)
        for i in range(8):
            (folder / "session" / side / f"{i:03d}.png").write_bytes(b"old")
    (folder / "session" / "true_calibration.yaml").write_text("old")


def recordings(folder: Path) -> None:
    """Two one-frame recordings a/ and b/ of `stereonav pi stream`."""
    for side in ("a", "b"):
        (folder / side).mkdir()
        (folder / side / "000000.jpg").write_bytes(cv2.imencode(".jpg", np.zeros((24, 32, 3),
                                                                                 np.uint8))[1])
        (folder / side / "index.jsonl").write_text('{"seq": 0, "file": "000000.jpg", "t": 1.0}\n')


def files(*names: str):
    def setup(folder: Path) -> None:
        for name in names:
            (folder / name).parent.mkdir(parents=True, exist_ok=True)
            (folder / name).write_text("mine")
    return setup


def folders(*names: str):
    def setup(folder: Path) -> None:
        for name in names:
            (folder / name).mkdir(parents=True)
    return setup


def given(*setups):
    def setup(folder: Path) -> None:
        for s in setups:
            s(folder)
    return setup


CALIBRATE = ("calibrate", "views", "--pattern", "9x6", "--square", str(SQUARE))
DISPARITY = ("disparity", "left.png", "right.png", "--rectified", "--config", "m.yaml")
EPISODE = ("episode", "box-1m-v0", "--agent", "oracle", "--max-steps", "1")
RUN = ("run", "tiny.yaml", "--max-frames", "1", "--jobs", "1")
TUNE = ("tune", "tiny.yaml", "--trials", "1", "--max-frames", "1", "--jobs", "1")
IS_FOLDER, PARENT_IS_FILE, NOT_EMPTY = ": is a folder", " is a file, not a folder", "not an empty"
FULL = "cannot write: File too large"

CASES = [
    # calibrate: --out, --preview, --ros-dir
    Case("calibrate-out-is-folder", (*CALIBRATE, "--out", "calib.yaml"),
         "--out calib.yaml" + IS_FOLDER, given(views, folders("calib.yaml"))),
    Case("calibrate-out-parent-is-file", (*CALIBRATE, "--out", "x/calib.yaml"),
         "--out x/calib.yaml: x" + PARENT_IS_FILE, given(views, files("x"))),
    Case("calibrate-out-wrong-ending", (*CALIBRATE, "--out", "calib.txt"),
         r"--out calib.txt: expected a file ending in \.yaml or \.yml", views),
    Case("calibrate-preview-is-folder",
         (*CALIBRATE, "--out", "calib.yaml", "--preview", "rect.png"),
         "--preview rect.png" + IS_FOLDER, given(views, folders("rect.png"))),
    Case("calibrate-ros-dir-is-file", (*CALIBRATE, "--out", "c.yaml", "--ros-dir", "ros"),
         "--ros-dir ros: exists and is a file", given(views, files("ros"))),
    Case("calibrate-ros-file-is-folder", (*CALIBRATE, "--out", "c.yaml", "--ros-dir", "ros"),
         "--ros-dir ros/left.yaml" + IS_FOLDER, given(views, folders("ros/left.yaml"))),
    Case("calibrate-preview-disk-full-after-calibration",
         (*CALIBRATE, "--out", "calib.yaml", "--preview", "rect.png", "--ros-dir", "ros"),
         "rect.png: " + FULL, views, fsize=20_000),
    # disparity: --out, --png, --depth, --ply
    Case("disparity-out-is-folder", (*DISPARITY, "--out", "d.pfm"), "--out d.pfm" + IS_FOLDER,
         given(pair, folders("d.pfm"))),
    Case("disparity-png-parent-is-file", (*DISPARITY, "--out", "d.pfm", "--png", "v/d.png"),
         "--png v/d.png: v" + PARENT_IS_FILE, given(pair, files("v"))),
    Case("disparity-ply-is-folder",
         (*DISPARITY, "--focal", "100", "--baseline", "0.1", "--out", "d.pfm", "--ply", "c.ply"),
         "--ply c.ply" + IS_FOLDER, given(pair, folders("c.ply"))),
    Case("disparity-out-replaces-an-input", (*DISPARITY, "--out", "left.png"),
         "--out left.png: is one of the inputs", pair),
    Case("disparity-two-options-one-file",
         (*DISPARITY, "--focal", "100", "--baseline", "0.1", "--out", "d.pfm", "--depth",
          "d.pfm"), "--depth d.pfm: --out writes there too", pair),
    Case("disparity-ply-disk-full-after-disparity",
         ("disparity", "left.png", "right.png", "--rectified", "--config", "m.yaml", "--focal",
          "100", "--baseline", "0.1", "--out", "d.pfm", "--ply", "c.ply", "--ascii"),
         "c.ply: " + FULL, lambda f: pair(f, (96, 72)), fsize=40_000),
    # plan --png
    Case("plan-png-is-folder", ("plan", "map.yaml", "--start", "0.2,0.2", "--goal", "1,0.8",
                                "--png", "p.png"), "--png p.png" + IS_FOLDER,
         given(map_yaml, folders("p.png"))),
    Case("plan-png-parent-is-file", ("plan", "map.yaml", "--start", "0.2,0.2", "--goal",
                                     "1,0.8", "--png", "x/p.png"), "--png x/p.png: x" +
         PARENT_IS_FILE, given(map_yaml, files("x"))),
    Case("plan-png-wrong-ending", ("plan", "map.yaml", "--start", "0.2,0.2", "--goal", "1,0.8",
                                   "--png", "p.jpg"), r"--png p.jpg: expected a file ending in "
                                                      r"\.png", map_yaml),
    # render --out
    Case("render-out-is-file", ("render", "box-1m-v0", "--size", "32x24", "--out", "frames"),
         "--out frames: exists and is a file", files("frames")),
    Case("render-disk-full-half-way", ("render", "box-1m-v0", "--size", "32x24", "--out",
                                       "frames"), "frames/scenario.yaml: " + FULL, fsize=2500),
    Case("render-out-parent-is-file", ("render", "box-1m-v0", "--size", "32x24", "--out",
                                       "x/frames"), "--out x/frames: x" + PARENT_IS_FILE,
         files("x")),
    # calib-session --out
    Case("calib-session-onto-an-older-session",
         ("calib-session", "calib-session-v0", "--views", "5", "--out", "session"),
         "--out session: exists and is " + NOT_EMPTY, old_session),
    Case("calib-session-out-parent-is-file",
         ("calib-session", "calib-session-v0", "--views", "5", "--out", "x/session"),
         "--out x/session: x" + PARENT_IS_FILE, files("x")),
    # episode --json, --video, --record
    Case("episode-json-is-folder", (*EPISODE, "--json", "e.json"), "--json e.json" + IS_FOLDER,
         folders("e.json")),
    Case("episode-video-parent-is-file", (*EPISODE, "--video", "x/e.mp4"),
         "--video x/e.mp4: x" + PARENT_IS_FILE, files("x")),
    Case("episode-record-wrong-ending", (*EPISODE, "--record", "e.mp4"),
         r"--record e.mp4: expected a file ending in \.rrd"),
    Case("episode-json-wrong-ending", (*EPISODE, "--json", "e.yaml"),
         r"--json e.yaml: expected a file ending in \.json"),
    # run --results, --report, --update-baseline
    Case("run-results-is-folder", (*RUN, "--results", "r.json"), "--results r.json" + IS_FOLDER,
         given(suite, folders("r.json"))),
    Case("run-report-is-file", (*RUN, "--report", "rep"), "--report rep: exists and is a file",
         given(suite, files("rep"))),
    Case("run-update-baseline-parent-is-file",
         (*RUN, "--update-baseline", "--baseline", "b/tiny.json"),
         "--baseline b/tiny.json: b" + PARENT_IS_FILE, given(suite, files("b"))),
    Case("run-results-wrong-ending", (*RUN, "--results", "r.txt"),
         r"--results r.txt: expected a file ending in \.json", suite),
    Case("run-junit-wrong-ending", (*RUN, "--junit", "j.json"),
         r"--junit j.json: expected a file ending in \.xml", suite),
    Case("run-store-is-folder", (*RUN, "--store", "s.sqlite"), "--store s.sqlite" + IS_FOLDER,
         given(suite, folders("s.sqlite"))),
    Case("run-store-wrong-ending", (*RUN, "--store", "s.json"),
         r"--store s.json: expected a file ending in \.sqlite or \.sqlite3 or \.db", suite),
    # tune --out, --trials-csv
    Case("tune-out-wrong-ending", (*TUNE, "--out", "best.txt"),
         r"--out best.txt: expected a file ending in \.yaml", suite),
    Case("tune-trials-csv-is-folder", (*TUNE, "--out", "best.yaml", "--trials-csv", "t.csv"),
         "--trials-csv t.csv" + IS_FOLDER, given(suite, folders("t.csv"))),
    # pi calib/stream/pair --out
    Case("pi-calib-out-is-file", ("pi", "calib", "--fake", "--out", "stills", "--count", "1"),
         "--out stills: exists and is a file", files("stills")),
    Case("pi-stream-out-parent-is-file", ("pi", "stream", "--fake", "--out", "x/rec",
                                          "--seconds", "1"), "--out x/rec: x" + PARENT_IS_FILE,
         files("x")),
    Case("pi-pair-out-not-empty", ("pi", "pair", "a", "b", "--tolerance", "0.01", "--out",
                                   "paired"),
         "--out paired: exists and is " + NOT_EMPTY, given(recordings, files("paired/mine.txt"))),
]


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_output_is_one_line_exit_2_and_nothing_written(case, tmp_path):
    check_bad_input(case, tmp_path)


def test_update_baseline_on_a_full_disk_prints_the_run_then_fails_and_writes_neither(
        tmp_path, tmp_path_factory):
    """The report (277 kB) does not fit after the run: the run's summary is printed, then one
    line names the file; the baseline and the results store, written with the report, are
    not written either."""
    suite(tmp_path)
    store = tmp_path_factory.mktemp("store") / "s.sqlite"
    proc = run_stereonav([*RUN, "--report", "rep", "--update-baseline", "--baseline", "b.json",
                          "--store", str(store)], tmp_path, fsize=50_000)
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert "Traceback" not in proc.stderr and proc.returncode == 2, proc.stderr
    assert len(lines) == 1 and lines[0].endswith("rep/index.html: " + FULL), lines
    assert "2/2 jobs in" in proc.stdout and "baseline written" not in proc.stdout
    # results.json is kept current while running (documented); no report, no baseline
    assert sorted(tree(tmp_path)) == ["rep", "rep/results.json", "tiny.yaml"]
    assert not store.exists()


# -- signals -------------------------------------------------------------------------------------
def _default_signals() -> None:
    """In the child: SIGINT, SIGTERM and SIGHUP at their defaults, as a shell starts commands
    (a test run under nohup ignores SIGHUP, and a command rightly keeps an ignored signal
    ignored)."""
    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, signal.SIG_DFL)


def _start(argv: list[str], cwd: Path, env: dict[str, str] = ENV,
           start_new_session: bool = False) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "stereo.console", *argv], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=start_new_session, preexec_fn=_default_signals)


def _when(predicate, proc: subprocess.Popen, timeout: float = 60.0) -> None:
    t0 = time.monotonic()
    while not predicate():
        if proc.poll() is not None:
            pytest.fail(f"ended before it was interrupted: {proc.returncode} "
                        f"{proc.communicate()}")
        if time.monotonic() - t0 > timeout:
            proc.kill()
            pytest.fail("never started working")
        time.sleep(0.05)


def _terminate(proc: subprocess.Popen, within: float = 20.0, send: bool = True) -> str:
    """SIGTERM (unless sent already), then the stderr of a process that exited quickly with
    143. Waiting for the end of its output also waits for any worker that kept its pipes."""
    t0 = time.monotonic()
    if send:
        proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=within)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail(f"still running {within:g} s after SIGTERM")
    assert "Traceback" not in err, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert proc.returncode == 128 + signal.SIGTERM, (proc.returncode, err)
    assert len(lines) == 1 and lines[0].endswith("interrupted (SIGTERM)"), err
    print(f"exited {time.monotonic() - t0:.1f} s after SIGTERM")
    return lines[0]


def _staged(folder: Path) -> list[str]:
    """Staged temporaries (``.NAME.XXXX.tmp`` files and folders, ``.NAME.XXXX.mp4``) below."""
    return [str(p.relative_to(folder)) for p in folder.rglob(".*")
            if p.name.endswith((".tmp", ".mp4"))]


def test_sigterm_during_episode_leaves_no_recording_video_or_json(tmp_path):
    small_scenario(tmp_path)
    proc = _start(["episode", "small.yaml", "--agent", "oracle", "--episodes", "20", "--record",
                   "ep.rrd", "--video", "ep.mp4", "--json", "ep.json"], tmp_path)
    _when(lambda: len(_staged(tmp_path)) == 2, proc)  # the .rrd and the .mp4 are staged
    time.sleep(1.0)  # and being written
    _terminate(proc)
    assert sorted(tree(tmp_path)) == ["base.yaml", "box_1m.yaml", "small.yaml"]


def test_sigterm_during_render_leaves_no_partial_folder(tmp_path):
    proc = _start(["render", "box-1m-v0", "--size", "32x24", "--frames", "10000", "--out",
                   "frames"], tmp_path)
    _when(lambda: any(tmp_path.rglob("left/*.png")), proc)
    _terminate(proc)
    assert tree(tmp_path) == {}


CALIBRATION_SUITE = """\
name: calib
timeout_s: 300
scenarios:
  - scenario: calib-session-v0
    checks: [{kind: calibration}]
"""


@pytest.mark.parametrize("to", ["main", "group"])
def test_sigterm_during_run_keeps_only_the_documented_results(tmp_path, to):
    """SIGTERM to stereonav alone (kill PID) or to its process group (a CI runner, systemd):
    the workers' jobs unwind too (the calibration check's temporary folder goes)."""
    (tmp_path / "calib.yaml").write_text(CALIBRATION_SUITE)
    scratch = tmp_path / "scratch"  # the workers' TMPDIR
    scratch.mkdir()
    proc = _start(["run", "calib.yaml", "--jobs", "1", "--report", "rep"], tmp_path,
                  env={**ENV, "TMPDIR": str(scratch)}, start_new_session=True)
    results = tmp_path / "rep" / "results.json"
    _when(lambda: results.exists() and any(scratch.glob("stereonav-calib-*/left/*.png")), proc)
    if to == "group":
        os.killpg(proc.pid, signal.SIGTERM)
    _terminate(proc, send=to == "main")
    assert _staged(tmp_path) == []
    assert list(scratch.iterdir()) == []
    # results.json is kept current while running and the report of an interrupted run is
    # written (both documented); nothing else appears.
    assert set(tree(tmp_path)) == {"calib.yaml", "scratch", "rep", "rep/results.json",
                                   "rep/index.html"}
    assert json.loads(results.read_text())["complete"] is False


@pytest.mark.skipif(not hasattr(signal, "SIGHUP"), reason="no SIGHUP")
def test_sighup_is_handled_as_ctrl_c(tmp_path):
    proc = _start(["render", "box-1m-v0", "--size", "32x24", "--frames", "10000", "--out",
                   "frames"], tmp_path)
    _when(lambda: any(tmp_path.rglob("left/*.png")), proc)
    proc.send_signal(signal.SIGHUP)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGHUP, err
    assert err.strip().endswith("interrupted (SIGHUP)") and len(err.strip().splitlines()) == 1
    assert tree(tmp_path) == {}


def test_outputs_of_a_successful_run_are_all_published(tmp_path):
    """The other side of all-or-nothing: the staged set lands complete, nothing staged stays."""
    pair(tmp_path, (96, 72))
    proc = subprocess.run(
        [sys.executable, "-m", "stereo.console", "disparity", "left.png", "right.png",
         "--rectified", "--config", "m.yaml", "--focal", "100", "--baseline", "0.1", "--out",
         "out/d.pfm", "--png", "out/d.png", "--depth", "out/z.pfm", "--ply", "out/c.ply"],
        cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert sorted(os.listdir(tmp_path / "out")) == ["c.ply", "d.pfm", "d.png", "z.pfm"]
    assert _staged(tmp_path) == []
