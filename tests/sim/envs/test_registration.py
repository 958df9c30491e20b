"""The Gymnasium ids: ``stereonav/StereoNav-v0`` and one per scenario of the registry."""

import gymnasium as gym
import pytest

import sim.envs  # noqa: F401  (registers the ids)
from sim.envs.env import StereoNavEnv
from sim.envs.registration import ENV_ID, NAMESPACE, scenario_env_id
from sim.scenario.loading import list_scenarios, load_scenario
from stereo.errors import ConfigError

SCENARIOS = {e.id: load_scenario(e.id) for e in list_scenarios()}


def test_the_ids_are_the_registry_s():
    ours = {i for i in gym.registry if i.startswith(NAMESPACE + "/")}
    assert ours == {ENV_ID} | {scenario_env_id(i) for i in SCENARIOS}


@pytest.mark.parametrize("scenario_id", sorted(i for i, s in SCENARIOS.items() if s.goal))
def test_every_scenario_with_a_goal_has_a_gymnasium_id(scenario_id):
    spec = gym.spec(scenario_env_id(scenario_id))
    assert spec.entry_point == "sim.envs.env:StereoNavEnv"
    assert spec.kwargs == {"scenario": scenario_id}


def test_a_scenario_id_makes_an_env_of_that_scenario():
    env = gym.make("stereonav/box-2m-v0", width=64, height=48)
    try:
        assert isinstance(env.unwrapped, StereoNavEnv)
        assert env.unwrapped.base_scenario == SCENARIOS["box-2m-v0"]
        obs, _ = env.reset(seed=0)
        assert obs["left"].shape == (48, 64, 3)
    finally:
        env.close()


@pytest.mark.parametrize("scenario_id", sorted(i for i, s in SCENARIOS.items() if not s.goal))
def test_a_scenario_without_a_goal_says_so_when_made(scenario_id):
    with pytest.raises(ConfigError, match="goal"):
        gym.make(scenario_env_id(scenario_id), width=64, height=48)
