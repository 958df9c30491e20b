"""Bad values on every command: ranges, sizes, numbers that are not numbers, damaged images and
command lines argparse refuses.

Each row runs ``stereonav`` in a fresh folder and asserts the contract of
:mod:`tests.cli_contract`: exit 2, ONE stderr line naming the culprit (no usage block, no
libjpeg or OpenCV chatter), no traceback, nothing created or changed. The rules they hold:

- a matcher range wider than the image (``num_disparities + min_disparity`` and the block
  leave no column to match: :meth:`stereo.matcher_config.MatcherConfig.check_image_size`) is an
  error naming the size and the range, for every caller: disparity, measure, episode (a small
  ``rig.resolution``), pi live, and run/tune (naming the suite) — before any output;
- every numeric argument has a range (``stereo.cli.common``'s argparse types): counts >= 1,
  seeds >= 0, finite numbers (no nan/inf), positive times and lengths, bounded resolutions;
- a scenario's start and goal lie inside ``world.bounds``, and so does a moving obstacle's path;
- a generated family asked for an impossible clutter density says so (``generate.density``),
  and a family member's index is a whole number;
- a corrupt or truncated JPEG is an error naming the file, not "chessboard not found";
- negative pairs are values (``--points -5,10 20,20``, ``--points=-5,10 20,20``);
- output files must have the ending their option writes (plan --png, episode --video/--record);
- a results store (run, history) that is truncated, of a newer schema or another application's
  database is an error naming the file, before any job runs.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from scenarios import DIR as SCENARIOS
from tests.cli_contract import Case, check_bad_input

SMALL = (32, 24)  # px: the 16-disparity matcher below fits (it needs 20 px), the default not


def _pair(folder: Path, size=SMALL, names=("l.png", "r.png")) -> None:
    from stereo.testing import slanted_plane_pair

    p = slanted_plane_pair(size, d0=4.0, du=0.0, dv=0.0, focal=40.0)
    for name, img in zip(names, (p.left, p.right), strict=True):
        cv2.imwrite(str(folder / name), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))


def _calib(folder: Path, size=SMALL, name="calib.yaml") -> None:
    from stereo.stereo_calibration import save_calibration
    from stereo.testing import example_rig

    save_calibration(example_rig(size), folder / name)


def _inputs(folder: Path) -> None:
    """l.png, r.png (32x24), calib.yaml (their rig), m16.yaml (a matcher that fits them)."""
    _pair(folder)
    _calib(folder)
    (folder / "m16.yaml").write_text("backend: sgbm\nnum_disparities: 16\nblock_size: 5\n")


def _plugin(source: str):
    """The inputs and mymatch.py beside them: a plug-in matcher (the command runs in the folder,
    so ``mymatch:NAME`` imports)."""
    def setup(folder: Path) -> None:
        _inputs(folder)
        (folder / "mymatch.py").write_text(source)
    return setup


def _scene(calib: str | None = None, disparity_size=SMALL):
    """ds/s1: a Middlebury scene of the 32x24 pair (calib.txt given, or a valid one; disp0.pfm
    of ``disparity_size``)."""
    def setup(folder: Path) -> None:
        from stereo.io import write_pfm

        scene = folder / "ds" / "s1"
        scene.mkdir(parents=True)
        _pair(scene, names=("im0.png", "im1.png"))
        write_pfm(scene / "disp0.pfm", np.full(disparity_size[::-1], 4.0, np.float32))
        (scene / "calib.txt").write_text(calib if calib is not None else (
            "cam0=[40 0 16; 0 40 12; 0 0 1]\ncam1=[40 0 16; 0 40 12; 0 0 1]\ndoffs=0\n"
            "baseline=100\nwidth=32\nheight=24\nndisp=8\n"))
    return setup


def _sized_pair(size):
    def setup(folder: Path) -> None:
        _pair(folder, size)
        _calib(folder, size)
    return setup


def _corrupt_jpeg(size=(320, 240)) -> bytes:
    """A JPEG libjpeg decodes with 'Corrupt JPEG data: premature end of data segment'."""
    rng = np.random.default_rng(0)
    img = cv2.GaussianBlur(rng.integers(0, 256, (size[1], size[0], 3), dtype=np.uint8), (5, 5), 2)
    data = bytearray(cv2.imencode(".jpg", img)[1].tobytes())
    data[len(data) // 2:len(data) // 2 + 50] = b"\xff" * 50
    return bytes(data)


def _calibration_folder(folder: Path) -> None:
    for side in ("left", "right"):
        (folder / "cal" / side).mkdir(parents=True)
        (folder / "cal" / side / "view_00.jpg").write_bytes(_corrupt_jpeg())


def _corrupt_left(folder: Path) -> None:
    _inputs(folder)
    (folder / "bad.jpg").write_bytes(_corrupt_jpeg())


def _zeros_pair(size, config: str):
    def setup(folder: Path) -> None:
        w, h = size
        for name in ("l.png", "r.png"):
            cv2.imwrite(str(folder / name), np.zeros((h, w, 3), np.uint8))
        (folder / "m.yaml").write_text(config)
    return setup


def _map(folder: Path) -> None:
    from planning.grid import GridSpec, OccupancyMap
    from planning.map_io import save_map

    occ = np.zeros((20, 30), bool)  # x 0..1.5 m, y 0..1 m
    save_map(folder / "map.yaml", OccupancyMap(GridSpec(0.05, (0.0, 0.0), occ.shape), occ,
                                               np.zeros_like(occ)))


def _scenario(text: str, base: str = "box_1m.yaml", name: str = "s.yaml"):
    """A scenario extending a packaged one (by its absolute path) with ``text``."""
    def setup(folder: Path) -> None:
        (folder / name).write_text(f"extends: {SCENARIOS / base}\n{text}")
    return setup


def _suite(scenario_text: str, checks: str = "[{kind: stereo, frames: 1}]"):
    def setup(folder: Path) -> None:
        _scenario(scenario_text)(folder)
        (folder / "suite.yaml").write_text(f"name: t\nchecks: {checks}\n"
                                           "scenarios: [{scenario: s.yaml}]\n")
    return setup


def _thresholds_suite(thresholds: str | None):
    """suite.yaml naming thr.yaml as its thresholds (with ``thresholds`` as its text; None: no
    such file), on s.yaml = box-1m-v0."""
    def setup(folder: Path) -> None:
        _scenario("")(folder)
        (folder / "suite.yaml").write_text("name: t\nthresholds: thr.yaml\n"
                                           "checks: [{kind: stereo, frames: 1}]\n"
                                           "scenarios: [{scenario: s.yaml}]\n")
        if thresholds is not None:
            (folder / "thr.yaml").write_text("suite: t\nk: 3.0\nseeds: 2\n" + thresholds)
    return setup


def _matcher(text: str, name: str = "m.yaml"):
    def setup(folder: Path) -> None:
        (folder / name).write_text(text)
    return setup


def _live(size=(640, 480)):
    def setup(folder: Path) -> None:
        _calib(folder, size)
    return setup


def _store(version: int | None = None, cut: int | None = None, name: str = "s.sqlite"):
    """A results store with one run (a few pages), of schema ``version`` or cut to ``cut``
    bytes."""
    def setup(folder: Path) -> None:
        import sqlite3

        from sim.harness.store import SCHEMA_SQL

        path = folder / name
        with sqlite3.connect(path) as conn:
            for statement in filter(str.strip, SCHEMA_SQL.split(";")):
                conn.execute(statement)
            conn.execute("INSERT INTO runs VALUES (1, 'x', 'smoke', NULL, 't', 't', 1, 'local', "
                         "1, NULL, NULL, NULL, '{}', 'PASS', 0)")
            conn.executemany("INSERT INTO metrics VALUES (1, ?, 'epe_px', 0.5, NULL)",
                             [(f"job{i}",) for i in range(2000)])
            if version is not None:
                conn.execute(f"PRAGMA user_version = {version}")
        conn.close()
        if cut is not None:
            path.write_bytes(path.read_bytes()[:cut])
    return setup


def _both(*setups):
    def setup(folder: Path) -> None:
        for s in setups:
            s(folder)
    return setup


RANGE = r"num_disparities 128 \+ min_disparity 0 with block_size 5 leaves no column to match"
PAIR = ("l.png", "r.png")
MEASURE = ("measure", *PAIR, "--calib", "calib.yaml", "--config", "m16.yaml", "--rectified")
SMALL_RIG = "rig: {resolution: [96, 72]}\n"

CASES = [
    # -- calibrate ------------------------------------------------------------------------------
    Case("calibrate-missing-pattern", ("calibrate", "cal", "--square", "0.025", "--out", "c.yaml"),
         r"^stereonav calibrate: error: the following arguments are required: --pattern "
         r"\(see stereonav calibrate --help\)$"),
    Case("calibrate-corrupt-jpeg",
         ("calibrate", "cal", "--pattern", "9x6", "--square", "0.025", "--out", "c.yaml"),
         r"^stereonav calibrate: error: cal/(left|right)/view_00.jpg: corrupt or truncated JPEG "
         r"\(Corrupt JPEG data", _calibration_folder),
    Case("calibrate-unknown-option",
         ("calibrate", "cal", "--pattern", "9x6", "--square", "0.025", "--out", "c.yaml", "-x"),
         r"^stereonav calibrate: error: unrecognized arguments: -x \(see stereonav calibrate "
         r"--help\)$", _calibration_folder),
    # -- disparity: the matcher's range against the image ----------------------------------------
    Case("disparity-1x1-pair", ("disparity", *PAIR, "--rectified", "--out", "d.pfm"),
         RANGE + r" in a 1x1 px image \(needs a width of at least 132 px\)",
         _zeros_pair((1, 1), "{}\n")),
    Case("disparity-96x72-default-range", ("disparity", *PAIR, "--calib", "calib.yaml",
                                           "--out", "d.pfm"),
         RANGE + r" in a 96x72 px image", _sized_pair((96, 72))),
    Case("disparity-1024-disparities-640x480",
         ("disparity", *PAIR, "--rectified", "--config", "m.yaml", "--out", "d.pfm"),
         r"num_disparities 1024 \+ min_disparity 0 .* 640x480 px image \(needs a width of at "
         r"least 1028 px\)", _zeros_pair((640, 480), "num_disparities: 1024\n")),
    Case("disparity-bm-would-find-nothing",
         ("disparity", *PAIR, "--rectified", "--backend", "bm", "--out", "d.png"),
         RANGE + r" in a 96x72 px image", _sized_pair((96, 72))),
    Case("disparity-focal-inf", ("disparity", *PAIR, "--rectified", "--config", "m16.yaml",
                                 "--focal", "inf", "--baseline", "0.1", "--out", "d.pfm"),
         r"^stereonav disparity: error: argument --focal: expected a finite number, got 'inf' "
         r"\(see stereonav disparity --help\)$", _inputs),
    Case("disparity-baseline-negative", ("disparity", *PAIR, "--rectified", "--config",
                                         "m16.yaml", "--focal", "40", "--baseline", "-0.1",
                                         "--out", "d.pfm"),
         r"argument --baseline: expected a number > 0, got '-0.1'", _inputs),
    Case("disparity-principal-point-nan", ("disparity", *PAIR, "--rectified", "--config",
                                           "m16.yaml", "--focal", "40", "--baseline", "0.1",
                                           "--principal-point", "nan,3", "--out", "d.pfm"),
         r"argument --principal-point: expected X,Y \(two finite numbers\), got 'nan,3'",
         _inputs),
    Case("disparity-z-range-negative", ("disparity", *PAIR, "--calib", "calib.yaml", "--config",
                                        "m16.yaml", "--z-range=-1,4", "--out", "d.pfm"),
         r"--z-range: expected 0 <= NEAR < FAR \(m\), got -1,4", _inputs),
    Case("disparity-corrupt-jpeg", ("disparity", "bad.jpg", "r.png", "--rectified", "--config",
                                    "m16.yaml", "--out", "d.pfm"),
         r"^stereonav disparity: error: bad.jpg: corrupt or truncated JPEG \(Corrupt JPEG data: "
         r"premature end of data segment\)$", _corrupt_left),
    Case("disparity-num-disparities-not-16x", ("disparity", *PAIR, "--rectified",
                                                "--num-disparities", "40", "--out", "d.pfm"),
         r"^stereonav disparity: error: --num-disparities 40: num_disparities: Value error, "
         r"must be a positive multiple of 16 \(got 40\)$", _inputs),
    Case("disparity-block-size-even", ("disparity", *PAIR, "--rectified", "--config", "m16.yaml",
                                       "--block-size", "4", "--out", "d.pfm"),
         r"^stereonav disparity: error: m16.yaml with --block-size 4: block_size: Value error, "
         r"must be an odd number >= 1 \(got 4\)$", _inputs),
    Case("disparity-plugin-does-not-import", ("disparity", *PAIR, "--rectified", "--config",
                                              "m16.yaml", "--backend", "nosuch.matchers:Net",
                                              "--out", "d.pfm"),
         r"^stereonav disparity: error: backend nosuch.matchers:Net: cannot import "
         r"nosuch.matchers \(ModuleNotFoundError: No module named 'nosuch'\)$", _inputs),
    Case("disparity-plugin-not-a-matcher", ("disparity", *PAIR, "--rectified", "--config",
                                            "m16.yaml", "--backend", "mymatch:Net", "--out",
                                            "d.pfm"),
         r"^stereonav disparity: error: backend mymatch:Net: compute returned list as "
         r"disparity, expected a float array of shape \(24, 32\)",
         _plugin("class Net:\n    def __init__(self, config):\n        pass\n\n"
                 "    def compute(self, left, right):\n        return [1, 2]\n")),
    Case("measure-plugin-without-compute", (*MEASURE, "--points", "22,10", "24,12",
                                            "--backend", "mymatch:Net"),
         r"^stereonav measure: error: backend mymatch:Net: Net has no compute\(left, right\) "
         r"method", _plugin("class Net:\n    pass\n")),
    # -- eval -------------------------------------------------------------------------------------
    Case("eval-no-known-layout", ("eval", "ds", "--out", "o"),
         r"^stereonav eval: error: ds: no benchmark layout found \(looked for Middlebury or "
         r"ETH3D scenes: im0.png, im1.png and calib.txt.*KITTI 2015: image_2/ and image_3/",
         lambda folder: (folder / "ds").mkdir()),
    Case("eval-calib-without-ndisp", ("eval", "ds", "--out", "o"),
         r"^stereonav eval: error: ds/s1/calib.txt: no ndisp \(the scene's disparity range\)$",
         _scene("cam0=[40 0 16; 0 40 12; 0 0 1]\ncam1=[40 0 16; 0 40 12; 0 0 1]\ndoffs=0\n"
                "baseline=100\nwidth=32\nheight=24\n")),
    Case("eval-disparity-of-another-size", ("eval", "ds", "--out", "o"),
         r"^stereonav eval: error: ds/s1/disp0.pfm: 30x24 px but im0.png is 32x24 px$",
         _scene(disparity_size=(30, 24))),
    Case("render-export-unknown-layout", ("render", "box-1m-v0", "--out", "o", "--export",
                                          "sintel"),
         r"^stereonav render: error: argument --export: invalid choice: 'sintel'"),
    # -- measure ----------------------------------------------------------------------------------
    Case("measure-default-range", ("measure", *PAIR, "--calib", "calib.yaml", "--points",
                                   "10,10", "20,12"), RANGE + r" in a 32x24 px image", _inputs),
    Case("measure-points-nan", (*MEASURE, "--points", "nan,nan", "20,12"),
         r"argument --points: expected X,Y \(two finite numbers\), got 'nan,nan'", _inputs),
    Case("measure-points-inf", (*MEASURE, "--points", "10,10", "inf,12"),
         r"argument --points: expected X,Y \(two finite numbers\), got 'inf,12'", _inputs),
    Case("measure-negative-point-after-equals", (*MEASURE, "--points=-5,10", "20,12"),
         r"^stereonav measure: error: pixel \(-5, 10\) is outside the 32x24 px image$", _inputs),
    Case("measure-negative-point", (*MEASURE, "--points", "-5,10", "20,12"),
         r"^stereonav measure: error: pixel \(-5, 10\) is outside the 32x24 px image$", _inputs),
    Case("measure-disparity-error-inf", (*MEASURE, "--points", "22,10", "24,12",
                                         "--disparity-error", "inf"),
         r"argument --disparity-error: expected a finite number, got 'inf'", _inputs),
    Case("measure-one-point", (*MEASURE, "--points", "22,10"),
         r"^stereonav measure: error: argument --points: expected 2 arguments \(see stereonav "
         r"measure --help\)$", _inputs),
    # -- plan -------------------------------------------------------------------------------------
    Case("plan-negative-start", ("plan", "map.yaml", "--start", "-1,0.5", "--goal", "1,0.5"),
         r"^stereonav plan: error: --start -1,0.5 is outside the map map.yaml \(x 0..1.5, "
         r"y 0..1 m\)$", _map),
    Case("plan-radius-nan", ("plan", "map.yaml", "--start", "0.2,0.5", "--goal", "1,0.5",
                             "--radius", "nan"),
         r"argument --radius: expected a finite number, got 'nan'", _map),
    Case("plan-time-budget-inf", ("plan", "map.yaml", "--start", "0.2,0.5", "--goal", "1,0.5",
                                  "--time-budget", "inf"),
         r"argument --time-budget: expected a finite number, got 'inf'", _map),
    Case("plan-time-budget-huge", ("plan", "map.yaml", "--start", "0.2,0.5", "--goal", "1,0.5",
                                   "--ompl", "--time-budget", "1e9"),
         r"argument --time-budget: expected a number from 0.001 to 600 s, got '1e9'"),
    Case("plan-goal-nan", ("plan", "map.yaml", "--start", "0.2,0.5", "--goal", "nan,0.5"),
         r"argument --goal: expected X,Y \(two finite numbers\), got 'nan,0.5'", _map),
    Case("plan-png-not-png", ("plan", "map.yaml", "--start", "0.2,0.5", "--goal", "1,0.5",
                              "--png", "paths.jpg"),
         r"--png paths.jpg: expected a file ending in .png", _map),
    # -- render and scenarios ---------------------------------------------------------------------
    Case("render-map-resolution-tiny", ("render", "box-1m-v0", "--out", "o",
                                        "--map-resolution", "0.00001"),
         r"^stereonav render: error: argument --map-resolution: expected a number from 0.001 to "
         r"10 m, got '0.00001' \(see stereonav render --help\)$"),
    Case("render-map-too-many-cells", ("render", "s.yaml", "--out", "o", "--map-resolution",
                                       "0.002"),
         r"--map-resolution 0.002: the map of world.bounds \[-30, 30, -30, 30\] of s.yaml would "
         r"have 9.\d+e\+08 cells", _scenario("world: {bounds: [-30, 30, -30, 30]}\n")),
    Case("render-dt-inf", ("render", "box-1m-v0", "--out", "o", "--dt", "inf"),
         r"argument --dt: expected a finite number, got 'inf'"),
    Case("render-seed-negative", ("render", "box-1m-v0", "--out", "o", "--seed", "-1"),
         r"argument --seed: expected a whole number >= 0, got '-1'"),
    Case("render-drive-nan", ("render", "box-1m-v0", "--out", "o", "--drive", "nan,0"),
         r"argument --drive: expected X,Y \(two finite numbers\), got 'nan,0'"),
    Case("render-start-outside-the-room", ("render", "s.yaml", "--out", "o"),
         r"s.yaml.*: start: Value error, \(7, 0\) is outside world.bounds \[-1, 6, -2.5, 2.5\]",
         _scenario("start: {x: 7.0, y: 0.0}\n")),
    Case("scenarios-tag-without-value", ("scenarios", "--tag"),
         r"^stereonav scenarios: error: argument --tag: expected one argument \(see stereonav "
         r"scenarios --help\)$"),
    Case("render-baseline-inf-in-the-scenario", ("render", "s.yaml", "--out", "o"),
         r"s.yaml.*: rig.baseline: Input should be a finite number \(got inf\)",
         _scenario("rig: {baseline: .inf}\n")),
    # -- calib-session ----------------------------------------------------------------------------
    Case("calib-session-seed-negative", ("calib-session", "calib-session-v0", "--out", "o",
                                         "--seed", "-3"),
         r"argument --seed: expected a whole number >= 0, got '-3'"),
    Case("calib-session-start-outside-the-room", ("calib-session", "s.yaml", "--out", "o"),
         r"start: Value error, \(0, 9\) is outside world.bounds",
         _scenario("start: {x: 0.0, y: 9.0}\n", base="calib_session.yaml")),
    # -- rehearse ---------------------------------------------------------------------------------
    Case("rehearse-scenario-without-a-goal", ("rehearse", "s.yaml", "--out", "o"),
         r"s.yaml.*goal: an episode needs a goal",
         _scenario("", base="calib_session.yaml")),
    Case("rehearse-frames-zero", ("rehearse", "box-1m-v0", "--out", "o", "--frames", "0"),
         r"argument --frames: expected a whole number >= 1, got '0'"),
    # -- episode ----------------------------------------------------------------------------------
    Case("episode-max-steps-negative", ("episode", "box-1m-v0", "--max-steps", "-5"),
         r"^stereonav episode: error: argument --max-steps: expected a whole number >= 1, got "
         r"'-5' \(see stereonav episode --help\)$"),
    Case("episode-seed-negative", ("episode", "box-1m-v0", "--seed", "-2"),
         r"argument --seed: expected a whole number >= 0, got '-2'"),
    Case("episode-small-rig-resolution", ("episode", "s.yaml", "--max-steps", "2"),
         r"^stereonav episode: error: s.yaml: agent.matcher at rig.resolution 96x72: "
         r"num_disparities 128 .* in a 96x72 px image", _scenario(SMALL_RIG)),
    Case("episode-matcher-wider-than-the-rig", ("episode", "box-1m-v0", "--matcher", "m.yaml"),
         r"box-1m-v0: --matcher m.yaml at rig.resolution 640x480: num_disparities 1024",
         _matcher("num_disparities: 1024\n")),
    Case("episode-goal-outside-the-room", ("episode", "s.yaml", "--agent", "oracle"),
         r"s.yaml.*: goal: Value error, \(300, 0\) is outside world.bounds",
         _scenario("goal: {x: 300.0, y: 0.0}\n")),
    Case("episode-unknown-pose-source", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.pose.source: Input should be 'truth', 'commands', 'wheel_odometry' "
         r"or 'visual_odometry'", _scenario("agent: {pose: {source: gps}}\n")),
    Case("episode-negative-wheel-noise", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.pose.wheels.noise_per_m: Input should be greater than or equal to 0",
         _scenario("agent: {pose: {source: wheel_odometry, wheels: {noise_per_m: -0.01}}}\n")),
    Case("episode-unknown-recovery", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.navigator.recovery.behaviours.1: Input should be 'spin', 'back_up', "
         r"'clear' or 'wait'",
         _scenario("agent: {navigator: {recovery: {behaviours: [spin, dance]}}}\n")),
    Case("episode-movers-speed-band-empty", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.navigator.movers: Value error, min_speed 2.5 must be below "
         r"max_speed 2",
         _scenario("agent: {navigator: {movers: {enabled: true, min_speed: 2.5}}}\n")),
    Case("episode-negative-sweep-horizon", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.navigator.sweep_horizon: Input should be greater than or equal to 0",
         _scenario("agent: {navigator: {sweep_horizon: -0.5}}\n")),
    Case("episode-negative-evade", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.navigator.movers.evade: Input should be greater than or equal to 0",
         _scenario("agent: {navigator: {movers: {enabled: true, evade: -1}}}\n")),
    Case("episode-safety-depth-beyond-the-maps", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.navigator: Value error, safety.min_depth 0.5 must be below "
         r"occupancy.min_depth 0.3",
         _scenario("agent: {navigator: {safety: {min_depth: 0.5}}}\n")),
    Case("episode-opaque-points-beyond-a-hit", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.navigator.occupancy: Value error, opaque_points 3 must not exceed "
         r"min_points 2",
         _scenario("agent: {navigator: {occupancy: {opaque_points: 3}}}\n")),
    Case("episode-negative-floor-boundary", ("episode", "s.yaml", "--max-steps", "2"),
         r"s.yaml.*: agent.navigator.occupancy.floor_boundary_height: Input should be greater "
         r"than or equal to 0",
         _scenario("agent: {navigator: {occupancy: {floor_boundary_height: -0.1}}}\n")),
    Case("episode-moving-obstacle-leaves-the-room", ("episode", "s.yaml", "--agent", "oracle"),
         r"^stereonav episode: error: .*s.yaml.*: obstacles: Value error, obstacles.0.path."
         r"waypoints.0: the moving obstacle at \(9, 0\) leaves the room",
         _scenario("obstacles: [{type: cylinder, pose: {x: 1.0, y: 0.0}, radius: 0.25, "
                   "height: 1.7, path: {waypoints: [[9.0, 0.0]]}}]\n")),
    Case("episode-generator-impossible-density", ("episode", "s.yaml", "--agent", "oracle"),
         r"^stereonav episode: error: .*s.yaml.*: generate.density: cannot place \d+ obstacles "
         r"\(30 per m²\)", _scenario("generate: {density: [30, 30]}\n")),
    Case("episode-generator-density-not-a-range", ("episode", "s.yaml", "--agent", "oracle"),
         r"^stereonav episode: error: .*s.yaml.*: generate: Value error, density: low 0.3 "
         r"exceeds high 0.1", _scenario("generate: {density: [0.3, 0.1]}\n")),
    Case("episode-family-index-not-a-number", ("episode", "gen-room-v0:x", "--agent", "oracle"),
         r"^stereonav episode: error: 'gen-room-v0:x': the member index after gen-room-v0: must "
         r"be a whole number >= 0, got 'x'$"),
    Case("episode-video-not-mp4", ("episode", "box-1m-v0", "--video", "run.avi"),
         r"--video run.avi: expected a file ending in .mp4"),
    Case("episode-record-not-rrd", ("episode", "box-1m-v0", "--record", "run.txt"),
         r"--record run.txt: expected a file ending in .rrd"),
    # -- run and tune -----------------------------------------------------------------------------
    Case("run-small-rig-resolution", ("run", "suite.yaml"),
         r"^stereonav run: error: suite.yaml: scenario s.yaml: check stereo at rig.resolution "
         r"96x72: num_disparities 128", _suite(SMALL_RIG)),
    Case("run-bad-scenario-names-the-suite", ("run", "suite.yaml"),
         r"^stereonav run: error: suite.yaml: scenario s.yaml: .*s.yaml.*: rig.baselin: unknown "
         r"field", _suite("rig: {baselin: 0.06}\n")),
    Case("run-start-outside-the-room-names-the-suite", ("run", "suite.yaml"),
         r"suite.yaml: scenario s.yaml: .*start: Value error, \(-3, 0\) is outside",
         _suite("start: {x: -3.0, y: 0.0}\n", checks="[{kind: planning}]")),
    Case("run-impossible-density-names-the-suite", ("run", "suite.yaml"),
         r"^stereonav run: error: suite.yaml: scenario s.yaml: .*s.yaml.*: generate.density: "
         r"cannot place", _suite("generate: {density: [30, 30]}\n",
                                 checks="[{kind: episode, agent: oracle}]")),
    Case("run-max-frames-zero", ("run", "smoke", "--max-frames", "0"),
         r"^stereonav run: error: argument --max-frames: expected a whole number >= 1, got '0' "
         r"\(see stereonav run --help\)$"),
    Case("run-seeds-zero", ("run", "smoke", "--seeds", "0"),
         r"^stereonav run: error: argument --seeds: expected a whole number >= 1, got '0' "
         r"\(see stereonav run --help\)$"),
    Case("run-thresholds-unknown-metric", ("run", "suite.yaml"),
         r"^stereonav run: error: .*thr.yaml: jobs: s/v0/stereo: epe_pxx: no stereo check "
         r"produces this metric$",
         _thresholds_suite("jobs: {s/v0/stereo: {epe_pxx: {max: 1, mean: 1, std: 0, worst: 1, "
                           "n: 2}}}\n")),
    Case("run-thresholds-unknown-job", ("run", "suite.yaml"),
         r"thr.yaml: jobs: s/v1/stereo: no job of the suite has this name",
         _thresholds_suite("jobs: {s/v1/stereo: {epe_px: {max: 1, mean: 1, std: 0, worst: 1, "
                           "n: 2}}}\n")),
    Case("run-thresholds-wrong-side", ("run", "suite.yaml"),
         r"thr.yaml: jobs: s/v0/stereo: epe_px: lower is better: give max, not min",
         _thresholds_suite("jobs: {s/v0/stereo: {epe_px: {min: 1, mean: 1, std: 0, worst: 1, "
                           "n: 2}}}\n")),
    Case("run-thresholds-not-a-thresholds-file", ("run", "suite.yaml"),
         r"thr.yaml: .*k: Input should be greater than 0", _thresholds_suite("k: 0\n")),
    Case("run-thresholds-file-missing", ("run", "suite.yaml"),
         r"thr.yaml: thresholds file not found", _thresholds_suite(None)),
    Case("run-derive-one-seed", ("run", "suite.yaml", "--derive-thresholds"),
         r"^stereonav run: error: --derive-thresholds needs --seeds N with N >= 2",
         _thresholds_suite(None)),
    Case("run-derive-thresholds-wrong-ending",
         ("run", "smoke", "--seeds", "2", "--derive-thresholds", "t.json"),
         r"--derive-thresholds t.json: .*\.yaml"),
    Case("run-derive-without-a-thresholds-file",
         ("run", "suite.yaml", "--seeds", "2", "--derive-thresholds"),
         r"--derive-thresholds: .*suite.yaml names no thresholds: file \(give one: "
         r"--derive-thresholds FILE\)$", _suite("")),
    Case("tune-small-rig-resolution", ("tune", "suite.yaml", "--out", "t.yaml"),
         r"suite.yaml: scenario s.yaml: check stereo at rig.resolution 96x72", _suite(SMALL_RIG)),
    Case("tune-seed-negative", ("tune", "smoke", "--out", "t.yaml", "--seed", "-1"),
         r"argument --seed: expected a whole number >= 0, got '-1'"),
    Case("tune-trials-zero", ("tune", "smoke", "--out", "t.yaml", "--trials", "0"),
         r"^stereonav tune: error: argument --trials: expected a whole number >= 1, got '0'"),
    Case("run-jobs-too-many", ("run", "smoke", "--jobs", "10000"),
         r"argument --jobs: expected a whole number from 1 to 256, got '10000'"),
    Case("tune-jobs-too-many", ("tune", "smoke", "--out", "t.yaml", "--jobs", "10000"),
         r"argument --jobs: expected a whole number from 1 to 256, got '10000'"),
    # -- the results store (run, history) ---------------------------------------------------------
    Case("run-store-truncated", ("run", "smoke", "--store", "s.sqlite"),
         r"^stereonav run: error: s.sqlite: not a readable stereonav results store \(",
         _store(cut=5000)),
    Case("run-store-newer-schema", ("run", "smoke", "--store", "s.sqlite"),
         r"^stereonav run: error: s.sqlite: results store of schema version 99, newer than "
         r"this stereonav's 1", _store(version=99)),
    Case("history-store-truncated", ("history", "smoke", "--store", "s.sqlite"),
         r"^stereonav history: error: s.sqlite: not a readable stereonav results store \(",
         _store(cut=50)),
    Case("history-store-newer-schema", ("history", "smoke", "--store", "s.sqlite"),
         r"^stereonav history: error: s.sqlite: results store of schema version 2, newer",
         _store(version=2)),
    Case("history-no-runs-of-the-suite", ("history", "full", "--store", "s.sqlite"),
         r"^stereonav history: error: s.sqlite: no runs of suite full \(stereonav run full "
         r"appends one\)$", _store()),
    Case("history-nothing-matches", ("history", "smoke", "--store", "s.sqlite", "--metric", "x"),
         r"^stereonav history: error: s.sqlite: no metric of suite smoke matches --job \* "
         r"--metric x$", _store()),
    Case("history-last-zero", ("history", "smoke", "--last", "0"),
         r"^stereonav history: error: argument --last: expected a whole number >= 1, "
         r"got '0'"),
    # -- pi ---------------------------------------------------------------------------------------
    Case("pi-without-subcommand", ("pi",),
         r"^stereonav pi: error: the following arguments are required: PI_COMMAND \(see "
         r"stereonav pi --help\)$"),
    Case("pi-stream-seconds-inf", ("pi", "stream", "--fake", "--out", "rec", "--seconds", "inf"),
         r"^stereonav pi stream: error: argument --seconds: expected a finite number, got 'inf' "
         r"\(see stereonav pi stream --help\)$"),
    Case("pi-calib-count-zero", ("pi", "calib", "--fake", "--out", "stills", "--count", "0"),
         r"^stereonav pi calib: error: argument --count: expected a whole number >= 1, got '0'"),
    Case("pi-pair-tolerance-negative", ("pi", "pair", "a", "b", "--out", "p", "--tolerance",
                                        "-0.01"),
         r"^stereonav pi pair: error: argument --tolerance: expected a number > 0, got '-0.01'"),
    Case("pi-live-matcher-wider-than-the-calibration",
         ("pi", "live", "--fake", "--calib", "calib.yaml", "--frames", "1"),
         r"^stereonav pi: error: live.matcher of the default config on the images of --calib "
         r"calib.yaml: "
         r"num_disparities 128 .* in a 96x72 px image", _live((96, 72))),
    Case("pi-live-goal-outside-the-map", ("pi", "live", "--fake", "--calib", "calib.yaml",
                                          "--goal", "300,0", "--frames", "1"),
         r"^stereonav pi: error: --goal 300,0 is outside the live map \(x -1.025..8.025, y "
         r"-4.025..4.025 m", _live()),
    Case("pi-live-negative-goal", ("pi", "live", "--fake", "--calib", "calib.yaml", "--goal",
                                   "-2,0", "--frames", "1"),
         r"--goal -2,0 is outside the live map", _live()),
    Case("pi-live-config-inf", ("pi", "live", "--fake", "--calib", "calib.yaml", "--config",
                                "pi.yaml", "--frames", "1"),
         r"pi.yaml: .*live.map_extent: Input should be a finite number",
         _both(_live(), _matcher("live: {map_extent: .inf}\n", name="pi.yaml"))),
    Case("pi-live-pose-truth", ("pi", "live", "--fake", "--calib", "calib.yaml", "--config",
                                "pi.yaml", "--frames", "1"),
         r"pi.yaml: .*live.pose: Value error, source 'truth' is the simulator's",
         _both(_live(), _matcher("live: {pose: {source: truth}}\n", name="pi.yaml"))),
    Case("pi-live-wheel-odometry-without-motors", ("pi", "live", "--fake", "--calib",
                                                   "calib.yaml", "--config", "pi.yaml",
                                                   "--frames", "1"),
         r"pi.yaml: live.pose: wheel odometry needs a 'motors' section",
         _both(_live(), _matcher("live: {pose: {source: wheel_odometry, wheels: {left_pins: "
                                 "[5, 6], right_pins: [19, 26], wheel_radius: 0.03}}}\n",
                                 name="pi.yaml"))),
    Case("pi-live-frames-zero", ("pi", "live", "--fake", "--calib", "calib.yaml", "--frames",
                                 "0"),
         r"^stereonav pi live: error: argument --frames: expected a whole number >= 1, got '0'",
         _live()),
    Case("pi-live-matcher-in-config-too-wide", ("pi", "live", "--fake", "--calib", "calib.yaml",
                                                "--matcher", "m.yaml", "--frames", "1"),
         r"--matcher m.yaml on the images of --calib calib.yaml: num_disparities 1024",
         _both(_live(), _matcher("num_disparities: 1024\n"))),
    # -- the dispatcher ---------------------------------------------------------------------------
    Case("unknown-command", ("frobnicate",),
         r"^stereonav: error: argument COMMAND: invalid choice: 'frobnicate' .*\(see stereonav "
         r"--help\)$"),
]


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_bad_value_is_one_line_exit_2_and_writes_nothing(case: Case, tmp_path: Path) -> None:
    check_bad_input(case, tmp_path)


def test_the_table_covers_every_command() -> None:
    from stereo.console import COMMANDS

    covered = {c.argv[0] for c in CASES} | {f"pi {c.argv[1]}" for c in CASES
                                            if c.argv[0] == "pi" and len(c.argv) > 1}
    assert {c.name for c in COMMANDS} <= covered
    assert {"pi stream", "pi calib", "pi pair", "pi live"} <= covered
    assert len(CASES) >= 35 and len({c.id for c in CASES}) == len(CASES)
