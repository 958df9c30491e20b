"""Wrappers for :class:`sim.envs.env.StereoNavEnv` users who want something other than (v, ω)."""

from __future__ import annotations

from collections.abc import Sequence

import gymnasium as gym
import numpy as np

#: (forward speed, yaw rate) as fractions of the AGV's limits: stop, ahead, ahead-left,
#: ahead-right, turn left on the spot, turn right on the spot.
DEFAULT_ACTIONS: tuple[tuple[float, float], ...] = (
    (0.0, 0.0), (1.0, 0.0), (0.6, 0.5), (0.6, -0.5), (0.0, 1.0), (0.0, -1.0),
)


class DiscreteActions(gym.ActionWrapper):
    """A ``Discrete(n)`` action space: action ``i`` commands ``actions[i]``.

    actions: (v, ω) pairs as fractions in [-1, 1] of the wrapped env's action bounds (its
    ``action_space.high``), so the same table works for normalised and SI action spaces.
    """

    def __init__(self, env: gym.Env,
                 actions: Sequence[tuple[float, float]] = DEFAULT_ACTIONS) -> None:
        super().__init__(env)
        table = np.asarray(actions, np.float64)
        if table.ndim != 2 or table.shape[1] != 2 or len(table) == 0:
            raise ValueError(f"actions must be a non-empty list of (v, omega) pairs, got "
                             f"shape {table.shape}")
        if np.abs(table).max() > 1.0:
            raise ValueError("actions are fractions of the limits and must lie in [-1, 1]")
        box = env.action_space
        assert isinstance(box, gym.spaces.Box)
        self._table = (table * box.high).astype(box.dtype)
        self.action_space = gym.spaces.Discrete(len(table))

    def action(self, action: int) -> np.ndarray:
        return self._table[int(action)].copy()
