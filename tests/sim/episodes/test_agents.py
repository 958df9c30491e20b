"""The agents in closed loop: the oracle everywhere, the stereo stack where stereo can work, and
its failure where it cannot, reported as perception's."""

from dataclasses import replace

import numpy as np
import pytest

from planning.transforms import invert
from sim.envs.env import StereoNavEnv
from sim.episodes.agents import OracleAgent, StereoAgent, make_agent, resolve_calibration
from sim.episodes.runner import run_episode
from sim.scenario.loading import load_scenario
from sim.scenario.registry import entries
from sim.scenario.suite_schema import AGENTS
from stereo.errors import InputFileError
from stereo.stereo_calibration import StereoCalibration, save_calibration

NAVIGATION = [e.id for e in entries() if "calibration" not in e.tags]


@pytest.mark.parametrize("scenario", NAVIGATION)
def test_oracle_reaches_the_goal_in_every_starter_scenario(scenario):
    result = run_episode(scenario, "oracle", seed=0, randomize=False, width=64, height=48)
    assert result.termination == "goal", result.diagnosis
    m = result.metrics
    assert m["success"] == 1.0 and m["collision"] == 0.0
    # against the true shortest path (the visibility graph, less the goal tolerance): the
    # oracle's berth round obstacles costs it 0.81 (box-0.5m-v0) to 1.0 (empty room) here
    assert 0.8 <= m["spl"] <= 1.0
    assert m["path_length_m"] >= m["optimal_length_m"]  # nothing is shorter than the shortest
    assert m["min_clearance_m"] > -0.06  # the disc about the axle may graze, the body does not


@pytest.mark.parametrize("scenario", ["empty-room-v0", "box-2m-v0"])
def test_stereo_agent_reaches_the_goal_in_easy_scenarios(scenario):
    result = run_episode(scenario, "stereo", seed=0, randomize=False, width=320, height=240)
    assert result.termination == "goal", result.diagnosis
    m = result.metrics
    assert m["spl"] > 0.8
    assert m["occ_recall_final"] > 0.5 and m["occ_precision_final"] > 0.5
    assert m["epe_px_mean"] < 15 and 0 < m["density_pct_mean"] <= 100
    # No frame of false matches (a texture repeating within the disparity search gave 64 px).
    assert m["epe_px_max"] < 2.0
    for stage in ("render", "rectify", "match", "reproject", "occupancy", "plan", "follow"):
        assert m[f"latency_{stage}_ms"] > 0
    assert len(result.frames) == m["steps"]
    assert result.diagnosis == "" and result.failure == "" and result.oracle is None
    assert m["failure_perception"] == m["failure_planning"] == m["failure_calibration"] == 0.0


def test_textureless_wall_ends_without_a_collision():
    """The panel has no texture, so its points never reach the map: the safety layer sees the
    floor ahead vanish, stops the robot and marks the place, and the robot goes round it or
    stops for good, saying why; it never drives into it."""
    stereo = run_episode("textureless-wall-v0", "stereo", seed=0, randomize=False, width=320,
                         height=240)
    assert stereo.termination in ("goal", "stopped"), stereo.diagnosis
    assert stereo.metrics["safety_stops"] >= 1 and stereo.metrics["min_clearance_m"] > 0


def test_textureless_wall_fails_as_a_perception_failure():
    """Without the safety layer the agent's map never holds the panel and the robot drives into
    it, while the oracle's rerun of the same seed drives around it."""
    spec = load_scenario("textureless-wall-v0")
    blind = spec.agent.navigator.model_copy(update={
        "safety": spec.agent.navigator.safety.model_copy(update={"enabled": False})})
    stereo = run_episode(spec, "stereo", seed=0, randomize=False, width=320, height=240,
                         navigator=blind)
    assert stereo.termination == "collision"
    m = stereo.metrics
    assert stereo.failure == "perception" and m["failure_perception"] == 1.0
    assert m["failure_planning"] == m["failure_calibration"] == 0.0
    assert m["occ_recall_final"] < 0.5  # the panel is not in the map
    assert stereo.oracle is not None and stereo.oracle.success
    assert stereo.oracle.agent == "oracle" and stereo.oracle.seed == stereo.seed
    assert stereo.diagnosis.startswith("perception failure: the stereo agent collided")
    assert "never in its map" in stereo.diagnosis


def test_a_goal_nobody_can_reach_fails_as_planning_or_control():
    """A wall across the room: the stereo agent sees it and stops, the oracle cannot get
    through either, so the failure is not perception's however good or bad the map was."""
    spec = load_scenario("box-2m-v0")
    _, _, y0, y1 = spec.world.bounds
    wall = {"type": "box", "pose": {"x": 2.3, "y": 0.0}, "size": [0.2, y1 - y0, 0.6]}
    spec = spec.model_validate({**spec.model_dump(), "obstacles": [wall],
                                "episode": {**spec.episode.model_dump(), "time_limit": 2.0}})
    stereo = run_episode(spec, "stereo", seed=0, randomize=False, width=160, height=120)
    assert stereo.termination == "time_limit"
    assert stereo.failure == "planning/control" and stereo.metrics["failure_planning"] == 1.0
    assert stereo.oracle is not None and stereo.oracle.termination == "time_limit"
    assert "the oracle on the true map (same seed) failed too" in stereo.diagnosis


def test_a_calibration_the_rig_does_not_have_fails_as_calibration():
    """A stack that believes a baseline 40 % short sees everything nearer than it is (false
    obstacles in front of it) and never gets there; the oracle's rerun does: the class is
    calibration, the map's evidence still reported."""
    spec = load_scenario("box-1m-v0")
    spec = spec.model_copy(update={"episode": spec.episode.model_copy(update={"time_limit": 12.0})})
    env = StereoNavEnv(spec, width=320, height=240, randomize=False)
    env.reset(seed=0)
    t = env.task.calibration
    env.close()
    short = StereoCalibration.from_rig(t.image_size, t.K1, t.D1, t.K2, t.D2, t.R, t.T * 0.6)
    stereo = run_episode(spec, "stereo", seed=0, randomize=False, width=320, height=240,
                         calibration=short)
    assert not stereo.success and stereo.oracle is not None and stereo.oracle.success
    assert stereo.failure == "calibration" and stereo.metrics["failure_calibration"] == 1.0
    assert stereo.metrics["failure_perception"] == stereo.metrics["failure_planning"] == 0.0
    assert "differs from the rig's" in stereo.diagnosis and "false obstacle" in stereo.diagnosis


def test_stereo_agent_believes_the_calibration_the_scenario_names(tmp_path):
    env = StereoNavEnv("box-2m-v0", width=160, height=120, randomize=False)
    obs, _ = env.reset(seed=0)
    true = env.task.calibration
    K = true.K1
    wrong = StereoCalibration.from_rig(true.image_size, K, true.D1, true.K2, true.D2, true.R,
                                       true.T * 1.5)  # a baseline 50 % too long
    path = tmp_path / "wrong.yaml"
    save_calibration(wrong, path)
    task = env.task
    named = task.scenario.model_copy(update={"agent": task.scenario.agent.model_copy(
        update={"calibration": str(path)})})
    agent = StereoAgent(replace(task, scenario=named))
    assert agent.calibration.baseline == pytest.approx(1.5 * true.baseline)
    truthful = StereoAgent(task)
    assert truthful.calibration is true
    agent.act(obs)
    truthful.act(obs)
    # The same disparities through a 1.5x baseline put every point 1.5x farther away.
    z_wrong = np.nanmedian(agent.trace.stereo.depth)
    z_true = np.nanmedian(truthful.trace.stereo.depth)
    assert z_wrong == pytest.approx(1.5 * z_true, rel=0.02)
    # The camera the agent believes in is the rectified left camera on the robot.
    np.testing.assert_allclose(invert(agent.trace.T_world_cam) @ truthful.trace.T_world_cam,
                               np.eye(4), atol=1e-6)
    with pytest.raises(InputFileError, match=r"missing\.yaml"):
        resolve_calibration("missing.yaml", task)
    env.close()


def test_oracle_plans_on_the_true_map():
    env = StereoNavEnv("cluttered-room-v0", width=64, height=48, randomize=False)
    obs, _ = env.reset(seed=0)
    agent = OracleAgent(env.task)
    action = agent.act(obs)
    assert env.action_space.contains(action)
    assert np.array_equal(agent.trace.occupancy.occupied, env.task.truth_map.occupied)
    assert agent.trace.plan.ok and agent.trace.stereo is None
    blocked = agent.navigator.blocked
    cells = env.task.truth_map.grid.world_to_cell(agent.trace.plan.path_xy)
    assert not blocked[cells[:, 0], cells[:, 1]].any()
    env.close()


def test_make_agent_builds_every_agent_a_suite_may_name():
    assert {StereoAgent.name, OracleAgent.name} == set(AGENTS)
    env = StereoNavEnv("box-1m-v0", width=160, height=120)  # the matcher's 128 px must fit
    env.reset(seed=0)
    try:
        for kind in AGENTS:
            assert make_agent(kind, env.task).name == kind
        with pytest.raises(ValueError, match="stereo, oracle"):
            make_agent("rl", env.task)
    finally:
        env.close()
