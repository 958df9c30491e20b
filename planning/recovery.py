"""Recovery behaviours: what a stuck robot tries before it gives up (after nav2's).

:class:`Recoveries` watches each step of :class:`planning.stack.NavigationStack`. A recovery
starts when the navigator has no path, the goal reads blocked, the safety layer
(:mod:`planning.safety`) stopped the robot, or the remaining path has not shrunk by
``progress_distance`` in ``progress_timeout`` s. The behaviours of
:class:`planning.settings.RecoveryConfig` are then tried in order, one per trigger:

- ``clear``: forget the map within ``clear_radius`` of the robot where its cameras look (unknown
  again; the next frame maps it anew, so false obstacles there go while real ones return; what
  lies beside and behind the robot is kept, since nothing would see it again); takes one step;
- ``spin``: turn in place by ``spin_angle`` (the cameras sweep the surroundings into the map);
- ``back_up``: reverse ``back_up_distance`` at ``back_up_speed``, only when the map shows the
  footprint swept behind as seen free floor (the cameras cannot see there now; otherwise it is
  skipped);
- ``wait``: stand still ``wait_time`` s (for something moving to pass).

Progress (the remaining path shrinking by ``progress_distance``) resets the sequence. After
``rounds`` rounds without progress the robot gives up and stays stopped: :attr:`Recoveries.gave_up`
holds why.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from planning.navigator import Navigator, Plan
from planning.settings import RecoveryConfig

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class RecoveryAttempt:
    """One behaviour tried: its name, what triggered it, the time it started (s) and the
    round (0-based)."""

    behaviour: str
    trigger: str
    t: float
    round: int


class _Active:
    """The behaviour under way: where and when it began."""

    def __init__(self, attempt: RecoveryAttempt, pose: np.ndarray) -> None:
        self.attempt = attempt
        self.start = np.asarray(pose, np.float64).copy()
        self.turned = 0.0
        self.last_yaw = float(pose[2])


class Recoveries:
    """The trigger watch and the behaviour sequence for one run (see the module docstring).

    navigator: the stack's (``clear`` edits its map, ``back_up`` and ``spin`` read it); radius:
    the robot's turning radius (the disc it sweeps turning in place), m; view: (half angle,
    rad, nearest range, m) of what the cameras see, the wedge ``clear`` forgets.
    """

    def __init__(self, config: RecoveryConfig, navigator: Navigator, radius: float,
                 view: tuple[float, float] = (math.pi, 0.0)) -> None:
        self.config = config
        self.navigator = navigator
        self.radius = float(radius)
        self.view = view
        self.attempts: list[RecoveryAttempt] = []
        self.gave_up = ""
        self._active: _Active | None = None
        self._next = 0
        self._best = math.inf
        self._best_t: float | None = None

    @property
    def active(self) -> str:
        """The behaviour under way ("" when none)."""
        return self._active.attempt.behaviour if self._active is not None else ""

    def counts(self) -> dict[str, int]:
        """Attempts so far per behaviour."""
        out = dict.fromkeys(self.config.behaviours, 0)
        for a in self.attempts:
            out[a.behaviour] += 1
        return out

    def watch(self, plan: Plan, remaining: float, t: float, *, safety_stop: bool) -> str:
        """After a normal step: the trigger that calls for a recovery now ("" for none).

        plan: the navigator's answer; remaining: m of path left (nan without a path); t: s.
        """
        cfg = self.config
        if self._best_t is None:
            self._best_t = t
        if math.isfinite(remaining) and remaining < self._best - cfg.progress_distance:
            self._best, self._best_t = remaining, t
            self._next = 0
        if not plan.ok:
            return plan.status.replace("_", " ")
        if safety_stop:
            return "safety stop"
        if t - self._best_t >= cfg.progress_timeout:
            return "no progress"
        return ""

    def begin(self, trigger: str, pose: np.ndarray, t: float) -> bool:
        """Start the next behaviour for ``trigger``; False when none is left (then
        :attr:`gave_up` says why)."""
        cfg = self.config
        total = len(cfg.behaviours) * cfg.rounds
        while self._next < total:
            i = self._next
            self._next += 1
            name = cfg.behaviours[i % len(cfg.behaviours)]
            if name == "back_up" and not self.clear_behind(pose, cfg.back_up_distance):
                logger.info("recovery back_up skipped: the map shows an obstacle behind")
                continue
            if name == "spin" and not self._room_to_turn(pose):
                logger.info("recovery spin skipped: an obstacle within the turning radius")
                continue
            attempt = RecoveryAttempt(name, trigger, float(t), i // len(cfg.behaviours))
            self.attempts.append(attempt)
            self._active = _Active(attempt, pose)
            logger.info("recovery %s (round %d, trigger: %s) at t=%.2f s", name,
                        attempt.round, trigger, t)
            if name == "clear":
                self.navigator.forget(pose, cfg.clear_radius, half_angle=self.view[0],
                                      min_range=self.view[1])
            return True
        self.gave_up = trigger
        logger.warning("gave up after %d recovery attempts (trigger: %s)", len(self.attempts),
                       trigger)
        return False

    def cancel(self, t: float) -> None:
        """Drop the behaviour under way (something more urgent took the drive at time t, s);
        the robot gets the full timeout to make progress again."""
        if self._active is not None:
            logger.info("recovery %s dropped at t=%.2f s", self.active, t)
            self._active = None
        self._best_t = t

    def command(self, pose: np.ndarray, t: float) -> tuple[float, float] | None:
        """The active behaviour's (v, ω) now, or None when it has finished (and is no longer
        active)."""
        a = self._active
        if a is None:
            return None
        cfg = self.config
        yaw = float(pose[2])
        a.turned += abs(math.remainder(yaw - a.last_yaw, math.tau))
        a.last_yaw = yaw
        name, elapsed = a.attempt.behaviour, t - a.attempt.t
        moved = float(np.hypot(*(np.asarray(pose[:2], float) - a.start[:2])))
        done = {"clear": elapsed > 0,
                "spin": a.turned >= cfg.spin_angle,
                "back_up": moved >= cfg.back_up_distance
                or elapsed >= 2.0 * cfg.back_up_distance / cfg.back_up_speed + 1.0,
                "wait": elapsed >= cfg.wait_time}[name]
        if done:
            self._active = None
            self._best_t = t  # give the robot the full timeout to make progress again
            self.navigator.forget_path()
            return None
        if name == "spin":
            return 0.0, cfg.spin_omega
        if name == "back_up":
            return -cfg.back_up_speed, 0.0
        return 0.0, 0.0

    def _room_to_turn(self, pose: np.ndarray) -> bool:
        """Whether the map shows no obstacle within the turning radius of the robot (a robot
        longer than it is wide sweeps that disc turning in place)."""
        nav = self.navigator
        return not nav.occupied_within(np.asarray(pose, float)[:2], self.radius)

    def clear_behind(self, pose: np.ndarray, distance: float) -> bool:
        """Whether the footprint swept backing up ``distance`` m lies on floor seen free: the
        cameras look forward, so unknown space behind may hold anything."""
        nav = self.navigator
        x, y, yaw = (float(v) for v in pose)
        s = np.arange(0.0, distance + 1e-9, nav.grid.resolution)
        xy = np.column_stack([x - s * math.cos(yaw), y - s * math.sin(yaw)])
        cells = nav.grid.world_to_cell(xy)
        if not bool(nav.grid.contains(cells).all()):
            return False
        r, c = cells[:, 0], cells[:, 1]
        return not bool((nav.blocked[r, c] | nav.near_unknown[r, c]).any())
