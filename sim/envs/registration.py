"""Gymnasium registration of the stereonav environments, cheap to import.

``import sim.envs`` registers ``stereonav/StereoNav-v0`` (any scenario, passed as a kwarg) and
one id per released scenario of :data:`sim.scenario.registry.SCENARIOS`, the scenario fixed
as Gymnasium registers ``FrozenLake8x8-v1``; gymnasium imports the environment module only
when an env is made::

    env = gymnasium.make("stereonav/StereoNav-v0", scenario="box-2m-v0")
    env = gymnasium.make("stereonav/box-2m-v0")
    env = gymnasium.make("sim.envs:stereonav/box-2m-v0")   # without importing sim first
"""

from __future__ import annotations

import gymnasium as gym

from sim.scenario.registry import entries

NAMESPACE = "stereonav"
ENV_ID = f"{NAMESPACE}/StereoNav-v0"
ENTRY_POINT = "sim.envs.env:StereoNavEnv"


def scenario_env_id(scenario_id: str) -> str:
    """The Gymnasium id of a registered scenario: ``stereonav/<scenario id>``."""
    return f"{NAMESPACE}/{scenario_id}"


def register() -> None:
    """Register :data:`ENV_ID` and every registered scenario's id (once; later calls do
    nothing)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point=ENTRY_POINT, nondeterministic=False,
                     disable_env_checker=False)
    for entry in entries():
        env_id = scenario_env_id(entry.id)
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=ENTRY_POINT, kwargs={"scenario": entry.id},
                         nondeterministic=False, disable_env_checker=False)


register()
