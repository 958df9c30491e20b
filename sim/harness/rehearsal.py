"""Rehearse the Pi workflow on a simulated scenario, before the robot exists (``stereonav
rehearse``).

The simulator writes what the robot's cameras would see; the Pi's own commands then run on it
through their fake cameras (``--fake-from``; ``sim`` never imports ``hardware``: the seam is the
folder layouts and the command line), as the README's Pi workflow runs them on the robot:

1. ``pi.yaml``: the Pi configuration of the scenario's rig and robot (resolution, frame rate =
   1 / control period, chessboard, drive limits, the scenario's agent settings and camera mount,
   the map in the world frame).
2. The calibration session rendered (``session/``, as ``stereonav calib-session``, in the
   scenario's room emptied of obstacles, at table height:
   :func:`sim.world.calib_session.session_scenario`), then
   ``stereonav pi calib --fake-from session`` (one view per simulated button press) and
   ``stereonav calibrate``: the recovered calibration against the true one
   (:func:`sim.world.calib_session.compare_calibrations`, the session's tolerances).
3. A drive: the stereo agent's episode with that calibration, its frames written
   (``drive/``, as ``stereonav episode --frames``): the navigation figures.
4. ``stereonav pi stream --fake-from drive`` (MJPEG at the frame rate), ``stereonav pi pair``,
   ``stereonav pi live --replay paired --poses drive/poses.jsonl --log live.jsonl`` with the
   recovered calibration.
5. The simulator's stereo agent (the same calibration, settings and map) stepped on the very
   frames ``pi live`` read, with the poses and times it used: the commands must be equal (one
   loop); and against the commands the agent sent in the episode, on lossless frames.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from sim.envs.env import StereoNavEnv, Task
from sim.episodes.agents import StereoAgent, agent_config
from sim.episodes.runner import EpisodeRecording, EpisodeResult, run_episode
from sim.scenario.schema import CalibSessionConfig, ScenarioSpec
from sim.world.calib_session import (
    TRUE_CALIBRATION,
    CheckRow,
    compare_calibrations,
    render_session,
    session_scenario,
)
from sim.world.frame_folder import POSES_NAME
from sim.world.rig import SimStereoRig
from stereo.calibration_images import find_pairs
from stereo.frame import StereoFrame
from stereo.io import read_image
from stereo.stereo_calibration import load_calibration

#: How the Pi's commands are run: the ``stereonav`` of this interpreter.
STEREONAV = (sys.executable, "-m", "stereo.console")


@dataclass(frozen=True)
class RehearsalStep:
    """One command of the workflow: as a user types it, whether it succeeded, its time and
    its last line of output (the error's, when it failed)."""

    name: str
    command: str
    ok: bool
    seconds: float
    detail: str


@dataclass(frozen=True)
class CommandComparison:
    """``pi live``'s commands against another run's on the same frames: frames compared, the
    largest differences of v (m/s) and ω (rad/s), and statuses that differ."""

    frames: int
    max_dv: float
    max_domega: float
    status_mismatches: int

    @property
    def equal(self) -> bool:
        return (self.frames > 0 and self.max_dv == 0.0 and self.max_domega == 0.0
                and self.status_mismatches == 0)


@dataclass(frozen=True)
class Rehearsal:
    """What the rehearsal found (see the module docstring); None for what it never reached."""

    steps: tuple[RehearsalStep, ...]
    calibration: tuple[CheckRow, ...] | None = None
    episode: EpisodeResult | None = None
    versus_agent: CommandComparison | None = None
    versus_episode: CommandComparison | None = None

    @property
    def ok(self) -> bool:
        """Every command ran, the calibration is within tolerance, and ``pi live`` sent what
        the simulator's agent sends on the same frames."""
        return (all(s.ok for s in self.steps) and self.calibration is not None
                and all(r.ok for r in self.calibration) and self.versus_agent is not None
                and self.versus_agent.equal)


def pi_config(task: Task, session: CalibSessionConfig) -> dict:
    """The Pi configuration (``hardware.camera_config.PiConfig`` as YAML data) of the task's
    rig and robot: what ``pi calib``, ``pi stream`` and ``pi live`` are run with."""
    spec = task.scenario
    fps = 1.0 / task.control_dt
    camera = {"size": list(spec.rig.resolution), "fps": fps}
    grid = task.truth_map.grid
    agent = agent_config(task).model_dump(mode="json")
    agent["pose"] = {"source": "commands"}  # the Pi has no truth; pi live --poses gives the sim's
    return {
        "role": "stereo",
        "left": {"camera": 0, **camera},
        "right": {"camera": 1, **camera},
        "chessboard": [session.board_cols, session.board_rows],
        "motors": {"limits": task.limits.model_dump(mode="json")},
        "live": {**agent, "camera": spec.agv.camera.model_dump(mode="json"),
                 "map_resolution": grid.resolution,
                 "map_bounds": [float(v) for v in grid.extent]},
    }


class _Runner:
    """Runs the workflow's commands, keeping each one's output in ``logs/``."""

    def __init__(self, out: Path, on_step: Callable[[RehearsalStep], object] | None) -> None:
        self.out = out
        self.steps: list[RehearsalStep] = []
        self.on_step = on_step
        (out / "logs").mkdir(parents=True, exist_ok=True)

    def _done(self, step: RehearsalStep) -> bool:
        self.steps.append(step)
        if self.on_step is not None:
            self.on_step(step)
        return step.ok

    def command(self, name: str, *args: str) -> bool:
        """``stereonav ARGS`` in the rehearsal folder (paths relative to it)."""
        t0 = time.perf_counter()
        proc = subprocess.run([*STEREONAV, *args], cwd=self.out, capture_output=True,
                              text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        (self.out / "logs" / f"{name}.txt").write_text(proc.stdout + proc.stderr,
                                                       encoding="utf-8")
        lines = (proc.stdout if proc.returncode == 0 else proc.stderr).strip().splitlines()
        return self._done(RehearsalStep(name, "stereonav " + " ".join(args),
                                        proc.returncode == 0, time.perf_counter() - t0,
                                        lines[-1] if lines else ""))

    def inline(self, name: str, command: str, work: Callable[[], str]) -> bool:
        """A step the simulator does itself (rendering, an episode)."""
        t0 = time.perf_counter()
        detail = work()
        return self._done(RehearsalStep(name, command, True, time.perf_counter() - t0, detail))


def rehearse(spec: ScenarioSpec, out: str | os.PathLike[str], *, seed: int,
             max_steps: int | None = None, views: int | None = None,
             on_step: Callable[[RehearsalStep], object] | None = None) -> Rehearsal:
    """Run the workflow for ``spec`` (episode seed ``seed``; its calibration session, else the
    default one, with ``views`` poses if given; at most ``max_steps`` frames of driving) in
    ``out`` (an empty folder). ``on_step`` hears of each step as it ends."""
    out = Path(out)
    calib_spec = session_scenario(spec, views=views)
    session = calib_spec.calibration_session
    assert session is not None
    env = StereoNavEnv(spec, truth=False)
    try:
        env.reset(seed=seed)
        task = env.unwrapped.task
    finally:
        env.close()
    run = _Runner(out, on_step)
    (out / "pi.yaml").write_text(yaml.safe_dump(pi_config(task, session), sort_keys=False),
                                 encoding="utf-8")

    def render() -> str:
        with SimStereoRig(calib_spec, seed=seed, truth=False) as rig:
            names = render_session(rig, out / "session")
        return f"{len(names)} chessboard pairs in session/"

    pattern = f"{session.board_cols}x{session.board_rows}"
    if not (run.inline("session", f"stereonav calib-session SCENARIO --out session "
                                  f"--seed {seed}", render)
            and run.command("pi calib", "pi", "calib", "--fake-from", "session", "--config",
                            "pi.yaml", "--out", "calib-images")
            and run.command("calibrate", "calibrate", "calib-images", "--pattern", pattern,
                            "--square", repr(session.square), "--out", "calib.yaml")):
        return Rehearsal(tuple(run.steps))
    rows = tuple(compare_calibrations(load_calibration(out / "session" / TRUE_CALIBRATION),
                                      load_calibration(out / "calib.yaml")))
    episode: list[EpisodeResult] = []

    def drive() -> str:
        with EpisodeRecording(frames=out / "drive") as recording:
            episode.append(run_episode(spec, "stereo", seed=seed, max_steps=max_steps,
                                       calibration=out / "calib.yaml", recording=recording))
        r = episode[0]
        return (f"{r.termination} after {int(r.metrics['steps'])} steps, SPL "
                f"{r.metrics['spl']:.3f}")

    gx, gy = (float(v) for v in task.goal_xy)
    ok = (run.inline("drive", f"stereonav episode SCENARIO --seed {seed} --calibration "
                              "calib.yaml --frames drive", drive)
          and run.command("pi stream", "pi", "stream", "--fake-from", "drive", "--config",
                          "pi.yaml", "--out", "stream")
          and run.command("pi pair", "pi", "pair", "stream/left", "stream/right", "--out",
                          "paired")
          and run.command("pi live", "pi", "live", "--replay", "paired", "--calib",
                          "calib.yaml", "--config", "pi.yaml", "--goal", f"{gx!r},{gy!r}",
                          "--poses", f"drive/{POSES_NAME}", "--log", "live.jsonl"))
    if not ok:
        return Rehearsal(tuple(run.steps), rows, episode[0] if episode else None)
    live = [json.loads(line) for line in (out / "live.jsonl").read_text().splitlines()]
    return Rehearsal(tuple(run.steps), rows, episode[0],
                     agent_on_frames(task, out / "calib.yaml", out / "paired", live),
                     against_drive(live, out / "drive" / POSES_NAME))


def agent_on_frames(task: Task, calibration: Path, folder: Path,
                    live: list[dict]) -> CommandComparison:
    """The simulator's stereo agent for ``task``, believing ``calibration``, stepped on the
    frames of the paired ``folder`` with the poses and times ``pi live`` logged (``live``)."""
    agent = StereoAgent(task, calibration=calibration)
    pairs = find_pairs(folder).pairs
    times = {r["file"]: r for r in map(json.loads,
                                       (folder / "index.jsonl").read_text().splitlines())}
    ours = []
    for pair, record in zip(pairs, live, strict=False):
        t = times[pair.name]
        frame = StereoFrame(read_image(pair.left), read_image(pair.right), t["t_left"],
                            t["t_right"], index=record["index"])
        step = agent.stack.step(frame, np.array([record["x"], record["y"], record["yaw"]]))
        ours.append({"v": step.command.v, "omega": step.command.omega,
                     "status": step.command.status})
    return compare_commands(live, ours)


def against_drive(live: list[dict], poses: Path) -> CommandComparison:
    """``pi live``'s commands against the episode's on the frames of the same poses."""
    drive = {(r["x"], r["y"], r["yaw"]): r
             for r in map(json.loads, poses.read_text().splitlines())}
    matched = [(rec, drive[key]) for rec in live
               if (key := (rec["x"], rec["y"], rec["yaw"])) in drive]
    return compare_commands([a for a, _ in matched], [b for _, b in matched])


def compare_commands(a: list[dict], b: list[dict]) -> CommandComparison:
    """Frame by frame (as many as both have)."""
    n = min(len(a), len(b))
    dv = [abs(a[i]["v"] - b[i]["v"]) for i in range(n)]
    dw = [abs(a[i]["omega"] - b[i]["omega"]) for i in range(n)]
    return CommandComparison(n, max(dv, default=math.nan), max(dw, default=math.nan),
                             sum(a[i]["status"] != b[i]["status"] for i in range(n)))
