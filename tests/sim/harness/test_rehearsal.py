"""The README's Pi workflow rehearsed end to end on simulated folders (``stereonav rehearse``):
pi calib --fake-from -> calibrate -> pi stream --fake-from -> pi pair -> pi live --replay, each
run as the user runs it, against the simulator's truth and its stereo agent."""

import json

import pytest
import yaml

from sim.envs.env import StereoNavEnv
from sim.harness.rehearsal import agent_on_frames, rehearse
from sim.scenario.loading import load_scenario
from sim.scenario.registry import SCENARIOS_DIR
from stereo.console import main

FRAMES = 10
WORKFLOW = ["session", "pi calib", "calibrate", "drive", "pi stream", "pi pair", "pi live"]


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    """The calibration session's rig (lens distortion, misalignment, noise) with a goal behind
    a textured box."""
    path = tmp_path_factory.mktemp("scenario") / "rig.yaml"
    path.write_text(yaml.safe_dump({
        "extends": str(SCENARIOS_DIR / "calib_session.yaml"),
        "goal": {"x": 2.18, "y": 0.0},
        "obstacles": [{"type": "box", "pose": {"x": 1.28, "y": 0.0}, "size": [0.4, 0.6, 0.6],
                       "texture": {"kind": "noise", "scale": 0.01}}]}))
    return path


@pytest.fixture(scope="module")
def rehearsal(scenario, tmp_path_factory):
    out = tmp_path_factory.mktemp("rehearsal")
    spec = load_scenario(scenario)
    return rehearse(spec, out, seed=spec.seed, max_steps=FRAMES), out


def test_the_workflow_runs_and_recovers_the_rig(rehearsal):
    result, _ = rehearsal
    assert [s.name for s in result.steps] == WORKFLOW
    assert all(s.ok for s in result.steps), [s for s in result.steps if not s.ok]
    failed = [r.quantity for r in result.calibration if not r.ok]
    assert not failed  # within the calibration session's tolerances
    assert result.episode.metrics["steps"] == FRAMES
    assert result.ok


def test_pi_live_sends_what_the_simulators_agent_sends_on_the_same_frames(rehearsal):
    result, out = rehearsal
    live = [json.loads(line) for line in (out / "live.jsonl").read_text().splitlines()]
    paired = sorted((out / "paired" / "left").iterdir())
    assert len(live) == len(paired) >= FRAMES - 2  # every pair streamed, paired and driven on
    assert result.versus_agent.frames == len(live) and result.versus_agent.equal
    # every pose pi live used is one of the drive's (by the frames' times, not their numbers)
    assert result.versus_episode.frames == len(live)
    drive = [json.loads(line) for line in (out / "drive" / "poses.jsonl").read_text()
             .splitlines()]
    assert (live[-1]["x"], live[-1]["y"]) != (drive[0]["x"], drive[0]["y"])  # it moved


def test_the_comparison_sees_a_robot_5_cm_off(rehearsal, scenario):
    """The same frames with every pose 5 cm to the left: the simulator's agent then steers
    otherwise, so "equal" above is a finding, not a tautology."""
    _, out = rehearsal
    spec = load_scenario(scenario)
    env = StereoNavEnv(spec, truth=False)
    try:
        env.reset(seed=spec.seed)
        task = env.unwrapped.task
    finally:
        env.close()
    live = [json.loads(line) for line in (out / "live.jsonl").read_text().splitlines()]
    shifted = [{**r, "y": r["y"] + 0.05} for r in live]
    other = agent_on_frames(task, out / "calib.yaml", out / "paired", shifted)
    assert other.frames == len(live) and other.max_domega > 0.01


@pytest.mark.parametrize(("scenario_text", "message"), [
    ("extends: {base}\n", "an episode needs a goal"),
])
def test_bad_input_is_one_line(tmp_path, capsys, scenario_text, message):
    path = tmp_path / "s.yaml"
    path.write_text(scenario_text.format(base=SCENARIOS_DIR / "calib_session.yaml"))
    assert main(["rehearse", str(path), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
    assert not (tmp_path / "r").exists()


def test_a_used_output_folder_is_refused_before_any_work(tmp_path, capsys):
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "keep.txt").write_text("mine")
    assert main(["rehearse", "box-1m-v0", "--out", str(tmp_path / "r")]) == 2
    assert "--out" in capsys.readouterr().err
    assert sorted(p.name for p in (tmp_path / "r").iterdir()) == ["keep.txt"]


def test_pi_live_on_fake_cameras_showing_a_render(tmp_path, capsys):
    """pi live on the cameras themselves (no --replay): as many frames as the folder holds."""
    render = tmp_path / "render"
    assert main(["render", "box-1m-v0", "--frames", "4", "--size", "320x240", "--drive",
                 "0.2,0", "--out", str(render)]) == 0
    camera = {"size": [320, 240], "fps": 10}
    config = tmp_path / "pi.yaml"
    config.write_text(yaml.safe_dump({"left": {"camera": 0, **camera},
                                      "right": {"camera": 1, **camera}}))
    capsys.readouterr()
    assert main(["pi", "live", "--fake-from", str(render), "--config", str(config), "--calib",
                 str(render / "calibration.yaml"), "--goal", "2,0", "--poses",
                 str(render / "poses.jsonl"), "--log", str(tmp_path / "live.jsonl")]) == 0
    assert capsys.readouterr().out.count("nearest obstacle") == 4
    live = [json.loads(line) for line in (tmp_path / "live.jsonl").read_text().splitlines()]
    drive = [json.loads(line) for line in (render / "poses.jsonl").read_text().splitlines()]
    assert [r["x"] for r in live] == sorted(r["x"] for r in live)  # the world moves on in time
    assert {r["x"] for r in live} <= {r["x"] for r in drive}
