"""``agent.calibration: session``: the stereo agent calibrates from the scenario's session, as
``stereonav calibrate`` does, then drives with what it recovered."""

import numpy as np
import pytest
import yaml

from sim.envs.env import StereoNavEnv
from sim.episodes.agents import StereoAgent
from sim.episodes.runner import run_episode
from sim.scenario.loading import load_scenario
from sim.scenario.registry import SCENARIOS_DIR
from sim.world.calib_session import calibrate_session, worst_errors
from stereo.console import main
from stereo.errors import ConfigError

SESSION = {"square": 0.04, "distance_m": [0.35, 0.8], "views": 8}


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    path = tmp_path_factory.mktemp("s") / "calibrated.yaml"
    path.write_text(yaml.safe_dump({
        "extends": str(SCENARIOS_DIR / "box_2m.yaml"), "rig": {"resolution": [320, 240]},
        "lens": {"right": {"principal_offset_px": [2.0, -1.0]}},
        "agent": {"calibration": "session"}, "calibration_session": SESSION}))
    return path


def test_the_agent_drives_with_the_calibration_it_recovered(scenario):
    spec = load_scenario(scenario)
    env = StereoNavEnv(spec, truth=False, randomize=False)
    try:
        env.reset(seed=spec.seed)
        task = env.unwrapped.task
        agent = StereoAgent(task)
    finally:
        env.close()
    check = calibrate_session(task.scenario)  # the episode's world: its seed, its lighting
    recovered, truth = check.result.calibration, task.calibration
    assert np.array_equal(agent.calibration.K2, recovered.K2)
    assert not np.array_equal(agent.calibration.K2, truth.K2)  # recovered, not the truth
    assert abs(recovered.K2[0, 2] - truth.K2[0, 2]) < 2.0  # ... and close to it
    result = run_episode(spec, "stereo", max_steps=2, randomize=False)
    assert result.calibration == check.rows
    assert {f"calib_{k}": v for k, v in worst_errors(check.rows).items()}.items() \
        <= result.metrics.items()


def test_session_without_a_session_block_is_refused(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"extends": str(SCENARIOS_DIR / "box_2m.yaml"),
                                    "agent": {"calibration": "session"}}))
    with pytest.raises(ConfigError, match=r"agent\.calibration: session calibrates from"):
        load_scenario(path)
    assert main(["episode", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bad.yaml" in err and "calibration_session" in err
