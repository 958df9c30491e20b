"""Frames as a camera delivers them: the scenario's ``timing:`` (:class:`sim.scenario.schema.
TimingConfig`) between the simulator and the agent.

Every control step the simulator advances ``control_dt``; a frame reaches the agent only on
the camera's frame period and when it is not lost (seeded), and the command the agent computes
from it reaches the wheels ``latency`` later (whole control steps, rounded up: fixed, or the
agent's own measured time), the previous command driving meanwhile. Without a ``timing:``
section every frame arrives and its command applies at once (:data:`IMMEDIATE`).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from sim.scenario.schema import TimingConfig

IMMEDIATE = TimingConfig()


class CameraTiming:
    """Which steps' frames the agent sees, and which command drives each step.

    config: the timing; control_dt: s per step; seed: the episode's (drops); idle: the
    command before the first one arrives (the robot stands).
    """

    def __init__(self, config: TimingConfig, control_dt: float, seed: int,
                 idle: np.ndarray) -> None:
        self.config = config
        self.control_dt = control_dt
        period = 1 if config.fps is None else round(1.0 / (config.fps * control_dt))
        self.period_steps = max(period, 1)
        self._rng = np.random.default_rng([seed, 0x7131])
        self._pending: deque[tuple[int, np.ndarray]] = deque()
        self._current = np.asarray(idle)
        self.delivered = 0
        self.dropped = 0
        self.delays: list[float] = []

    def frame_arrives(self, step: int) -> bool:
        """Whether the frame of ``step`` reaches the agent (on the frame period, not lost)."""
        if step % self.period_steps:
            return False
        lost = self.config.drop_rate > 0 and self._rng.random() < self.config.drop_rate
        self.dropped += bool(lost)
        self.delivered += not lost
        return not lost

    def submit(self, step: int, action: np.ndarray, compute_s: float) -> None:
        """The agent's command from the frame of ``step``, computed in ``compute_s`` s."""
        latency = compute_s if self.config.latency_s == "measured" else self.config.latency_s
        delay = math.ceil(latency / self.control_dt - 1e-9)
        self.delays.append(delay * self.control_dt)
        self._pending.append((step + delay, np.asarray(action)))

    def action(self, step: int) -> np.ndarray:
        """The command driving ``step``: the newest that has arrived by then."""
        while self._pending and self._pending[0][0] <= step:
            self._current = self._pending.popleft()[1]
        return self._current

    def metrics(self) -> dict[str, float]:
        return {"frames_delivered": float(self.delivered), "frames_dropped": float(self.dropped),
                "command_delay_s": float(np.mean(self.delays)) if self.delays else math.nan}
