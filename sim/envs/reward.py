"""The episode reward of :class:`sim.envs.env.StereoNavEnv` and its configuration.

Per step, with ``d`` the straight-line distance from the robot to the goal (m) before and after
the step and ``dt`` the step's simulated duration (s)::

    reward = progress · (d_before − d_after)     # + per metre gained toward the goal
           + time · dt                           # a small cost per simulated second (negative)
           + collision   [on the step that collides]
           + goal        [on the step that reaches the goal]

A scenario sets the weights under ``reward:`` (every key optional)::

    reward: {progress: 1.0, time: -0.1, collision: -10.0, goal: 10.0}
"""

from __future__ import annotations

from sim.scenario.schema import RewardConfig


def reward_terms(cfg: RewardConfig, *, distance_before: float, distance_after: float,
                 dt: float, collided: bool, reached: bool) -> dict[str, float]:
    """The reward's terms for one step, keyed ``reward_<term>``; their sum is the reward."""
    return {
        "reward_progress": cfg.progress * (distance_before - distance_after),
        "reward_time": cfg.time * dt,
        "reward_collision": cfg.collision if collided else 0.0,
        "reward_goal": cfg.goal if reached else 0.0,
    }
