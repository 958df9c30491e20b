"""An episode with each of ``agent.pose``'s sources: the stack drives on the pose the source
gives, and the episode scores its drift from the simulator's truth."""

from __future__ import annotations

import math

import pytest

from planning.settings import PoseConfig
from sim.episodes.runner import run_episode
from sim.scenario.loading import load_scenario

STEPS = 15


def _episode(**pose):
    spec = load_scenario("box-1m-v0")
    spec = spec.model_copy(update={"agent": spec.agent.model_copy(
        update={"pose": PoseConfig.model_validate(pose)})})
    return run_episode(spec, "stereo", seed=0, randomize=False, width=320, height=240,
                       max_steps=STEPS).metrics


@pytest.fixture(scope="module")
def metrics():
    return {name: _episode(**pose) for name, pose in {
        "truth": {}, "commands": {"source": "commands"},
        "wheels": {"source": "wheel_odometry"},
        "slipping": {"source": "wheel_odometry", "wheels": {"slip": 0.2}},
        "visual": {"source": "visual_odometry"}}.items()}


def test_every_source_drives_and_its_drift_is_scored(metrics):
    for m in metrics.values():
        assert m["steps"] == STEPS and m["path_length_m"] > 0.1
        assert math.isfinite(m["pose_ate_m"]) and m["latency_pose_ms"] >= 0
    assert metrics["truth"]["pose_ate_m"] < 1e-5  # float32 observations
    assert 0 < metrics["commands"]["pose_ate_m"] < 0.05  # the commands run ahead of the wheels
    assert metrics["wheels"]["pose_ate_m"] < 0.01
    assert metrics["slipping"]["pose_ate_m"] > 3 * metrics["wheels"]["pose_ate_m"]
    assert metrics["visual"]["pose_ate_m"] < 0.02


def test_visual_odometry_gives_the_same_poses_run_to_run(metrics):
    """The same frames, the same poses: OpenCV's PnP once started from memory it had not
    filled, and the same episode drifted differently each time."""
    again = _episode(source="visual_odometry")
    assert again["pose_ate_m"] == metrics["visual"]["pose_ate_m"]
    assert again["path_length_m"] == metrics["visual"]["path_length_m"]
