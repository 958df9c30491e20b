"""The episode runner and ``stereonav episode``: determinism, any agent, recordings and videos."""

import json
import math
import re

import cv2
import numpy as np
import pytest
from rerun_cli import rerun_cli, rows_per_entity

from sim.envs.env import velocity_action
from sim.episodes.runner import run_episode
from sim.scenario.schema import ScenarioSpec
from stereo.config import parse_config
from stereo.console import main


def without_latency(metrics):
    return {k: v for k, v in metrics.items() if not k.startswith("latency_")}


def same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(
        (math.isnan(a[k]) and math.isnan(b[k])) or a[k] == b[k] for k in a)


def test_same_seed_same_episode():
    runs = [run_episode("box-2m-v0", "stereo", seed=5, width=160, height=120, max_steps=12)
            for _ in range(2)]
    a, b = runs
    assert np.array_equal(a.driven_xy, b.driven_xy)
    assert same(without_latency(a.metrics), without_latency(b.metrics))
    assert len(a.frames) == 12 and all(same(fa, fb) for fa, fb in zip(a.frames, b.frames,
                                                                       strict=True))
    assert a.termination == "max_steps" and "step limit" in a.diagnosis
    other = run_episode("box-2m-v0", "stereo", seed=6, width=160, height=120, max_steps=12)
    assert not same(other.frames[0], a.frames[0])  # another variant, other images
    json.dumps(a.metrics)  # flat floats, JSON-serialisable


class Ahead:
    """A user's policy: full speed ahead, whatever it sees."""

    def __init__(self, action_space, limits):
        self.action = velocity_action(limits.max_v, 0.0, action_space, limits)
        self.resets = 0

    def reset(self):
        self.resets += 1

    def act(self, observation):
        assert observation["left"].dtype == np.uint8
        return self.action


def test_any_policy_drives_and_a_collision_is_reported():
    spec = parse_config(ScenarioSpec, {
        "rig": {"resolution": [64, 48]}, "goal": {"x": 3.0, "y": 0.0},
        "obstacles": [{"type": "box", "name": "crate", "pose": {"x": 1.5, "y": 0.0},
                       "size": [0.3, 0.8, 0.5]}]})
    from gymnasium import spaces

    from planning.drive import DriveLimits
    policy = Ahead(spaces.Box(-1.0, 1.0, (2,), np.float32), DriveLimits())
    result = run_episode(spec, policy, seed=0)
    assert policy.resets == 1
    assert result.termination == "collision" and result.collision.what == "crate"
    assert result.collision.where[0] == pytest.approx(1.35, abs=0.03)
    m = result.metrics
    assert m["collision"] == 1.0 and m["spl"] == 0.0 and math.isnan(m["time_to_goal_s"])
    assert m["latency_act_ms"] >= 0 and m["min_clearance_m"] < 0.05
    assert result.frames == () and "planning or control" in result.diagnosis
    assert result.agent == "Ahead"


def test_spl_vs_oracle_is_the_ratio_to_the_oracles_rerun_of_the_same_seed():
    spec = parse_config(ScenarioSpec, {
        "rig": {"resolution": [64, 48]}, "goal": {"x": 2.0, "y": 0.0},
        "obstacles": [{"type": "box", "name": "crate", "pose": {"x": 1.0, "y": 0.3},
                       "size": [0.3, 0.4, 0.5]}]})
    oracle = run_episode(spec, "oracle", seed=0, compare_oracle=True)
    assert oracle.termination == "goal" and oracle.oracle is not None
    assert np.array_equal(oracle.oracle.driven_xy, oracle.driven_xy)  # itself, same seed
    assert oracle.metrics["spl_vs_oracle"] == 1.0 and oracle.metrics["spl"] > 0.0
    assert "spl_vs_oracle" not in run_episode(spec, "oracle", seed=0).metrics  # not asked
    from gymnasium import spaces

    from planning.drive import DriveLimits
    ahead = run_episode(spec, Ahead(spaces.Box(-1.0, 1.0, (2,), np.float32), DriveLimits()),
                        seed=0, compare_oracle=True)
    assert ahead.termination != "goal" and ahead.metrics["spl_vs_oracle"] == 0.0
    assert ahead.oracle.metrics["spl"] == oracle.metrics["spl"]


def test_cli_runs_episodes_with_recording_and_video(tmp_path, capsys):
    rrd, mp4, out = tmp_path / "ep.rrd", tmp_path / "ep.mp4", tmp_path / "ep.json"
    status = main(["episode", "box-2m-v0", "--agent", "oracle", "--episodes", "2", "--seed", "3",
                   "--max-steps", "4", "--record", str(rrd), "--video", str(mp4),
                   "--json", str(out)])
    assert status == 0
    text = capsys.readouterr().out
    assert re.search(r"^\s+3\s+max_steps\s+-\s+4\s", text, re.M)  # no failure class
    assert re.search(r"^\s+4\s+max_steps\s+-\s+4\s", text, re.M)
    assert "success rate" in text and f"rerun {rrd}" in text
    rows = rows_per_entity(rrd)
    for seed in (3, 4):
        assert rows[f"/seed_{seed}/images/left"] == 5  # 4 steps and the final frame
        assert rows[f"/seed_{seed}/world/map/truth"] == 1
        assert rows[f"/seed_{seed}/world/path/planned"] >= 4
    rerun_cli("rrd", "verify", str(rrd))
    video = cv2.VideoCapture(str(mp4))
    frames = 0
    while video.read()[0]:
        frames += 1
    assert frames == 10
    records = json.loads(out.read_text())
    assert [r["seed"] for r in records] == [3, 4] and records[0]["steps"] == 4.0


def test_cli_reports_bad_input_in_one_line(capsys):
    assert main(["episode", "no-such-scenario-v0"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no-such-scenario-v0" in err
    with pytest.raises(SystemExit) as exc:  # argparse's range: one line too
        main(["episode", "box-2m-v0", "--episodes", "0"])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and err.count("\n") == 1 and "--episodes" in err
