"""Pure pursuit for a differential drive: a path of world waypoints in, (v, ω) commands out.

Each :meth:`PurePursuit.command` finds the robot's progress along the path (the nearest point,
never moving backwards along the same path), aims at the point ``lookahead`` m further along it
(or the path's end) and steers on the circle through it: curvature κ = 2·y_r / (x_r² + y_r²)
with (x_r, y_r) the aim point in the robot frame, ω = κ·v. The speed is the largest that keeps
|ω| ≤ max_omega, stays below max_v and lets the robot brake to a stop at the goal
(v ≤ √(2·max_accel·d)). When the aim point is more than ``rotate_threshold`` off the heading the
robot turns in place first. Commands then respect the acceleration limits of
:class:`planning.drive.DriveLimits` (|Δv| ≤ max_accel·dt, |Δω| ≤ max_alpha·dt).

An empty path (no safe path: :class:`planning.navigator.Plan` with status other than "ok")
brakes to a standstill as fast as the limits allow; within ``goal_tolerance`` of the last
waypoint the robot stops and reports "reached".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydantic import Field

from planning.drive import DriveLimits
from stereo.config import Config


class FollowerConfig(Config):
    """lookahead: m; goal_tolerance: m; rotate_threshold: rad; heading_gain: ω per rad of
    heading error when turning in place, 1/s."""

    lookahead: float = Field(0.35, gt=0)
    goal_tolerance: float = Field(0.08, gt=0)
    rotate_threshold: float = Field(1.0, gt=0, le=math.pi)
    heading_gain: float = Field(2.0, gt=0)


@dataclass(frozen=True)
class Command:
    """v: m/s along the robot's x; omega: rad/s about z up; status: "tracking", "turning",
    "reached" or "stopping" (no path); distance_to_goal: m along the remaining path (nan with
    no path)."""

    v: float
    omega: float
    status: str
    distance_to_goal: float


def _project(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """(distance from p to segment ab, fraction t in [0, 1] of the nearest point)."""
    ab = b - a
    denom = float(ab @ ab)
    t = 0.0 if denom == 0.0 else min(1.0, max(0.0, float((p - a) @ ab) / denom))
    return float(np.hypot(*(a + t * ab - p))), t


class PurePursuit:
    """Stateful follower (remembers its progress along the path and its last command)."""

    def __init__(self, limits: DriveLimits | None = None,
                 config: FollowerConfig | None = None) -> None:
        self.limits = limits or DriveLimits()
        self.config = config or FollowerConfig()
        self.reset()

    @property
    def velocity(self) -> tuple[float, float]:
        """The last command's (v, ω), m/s and rad/s: what the acceleration limits start from."""
        return self._v, self._omega

    def restore(self, velocity: tuple[float, float]) -> None:
        """Take back the commands since :attr:`velocity` was ``velocity`` (one that was
        computed but not sent), keeping the path."""
        self._v, self._omega = (float(x) for x in velocity)

    def reset(self, v: float = 0.0, omega: float = 0.0) -> None:
        """Forget the path; the robot currently moves at (v, omega)."""
        self._v, self._omega = float(v), float(omega)
        self._path: np.ndarray | None = None
        self._segment = 0

    def command(self, pose: np.ndarray, path_xy: np.ndarray, dt: float, *,
                speed_scale: float = 1.0) -> Command:
        """pose: (x, y, yaw) world, m and rad; path_xy: (N, 2) world waypoints, m (N = 0: no
        safe path); dt: s since the previous command (for the acceleration limits);
        speed_scale: fraction of ``max_v`` allowed now (e.g. near unknown space)."""
        path = np.asarray(path_xy, np.float64).reshape(-1, 2)
        x, y, yaw = (float(v) for v in pose)
        p = np.array([x, y])
        if len(path) == 0:
            self._path = None
            return self.limit(0.0, 0.0, dt, "stopping", math.nan)
        if self._path is None or self._path.shape != path.shape or not np.array_equal(
                self._path, path):
            self._path, self._segment = path.copy(), 0
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
        s_here = self._progress(p, path, cum)
        remaining = float(cum[-1] - s_here)
        cfg = self.config
        if remaining <= cfg.goal_tolerance or (len(path) == 1 and np.hypot(*(path[0] - p))
                                               <= cfg.goal_tolerance):
            return self.limit(0.0, 0.0, dt, "reached", remaining)
        aim = self._point_at(path, cum, s_here + cfg.lookahead)
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = aim - p
        xr, yr = c * dx + s * dy, -s * dx + c * dy
        lim = self.limits
        heading_error = math.atan2(yr, xr)
        if abs(heading_error) > cfg.rotate_threshold:
            omega = max(-lim.max_omega, min(lim.max_omega, cfg.heading_gain * heading_error))
            return self.limit(0.0, omega, dt, "turning", remaining)
        kappa = 2.0 * yr / max(xr * xr + yr * yr, 1e-12)
        v = min(lim.max_v * speed_scale, math.sqrt(2.0 * lim.max_accel * remaining))
        if abs(kappa) * v > lim.max_omega:
            v = lim.max_omega / abs(kappa)
        return self.limit(v, kappa * v, dt, "tracking", remaining)

    def _progress(self, p: np.ndarray, path: np.ndarray, cum: np.ndarray) -> float:
        """Arc length of the nearest point on the path at or after the current segment."""
        if len(path) == 1:
            return 0.0
        best = (math.inf, self._segment, 0.0)
        for i in range(self._segment, len(path) - 1):
            d, t = _project(p, path[i], path[i + 1])
            if d < best[0] - 1e-12:
                best = (d, i, t)
        _, self._segment, t = best
        return float(cum[self._segment] + t * (cum[self._segment + 1] - cum[self._segment]))

    @staticmethod
    def _point_at(path: np.ndarray, cum: np.ndarray, s: float) -> np.ndarray:
        if s >= cum[-1]:
            return path[-1]
        i = int(np.searchsorted(cum, s, side="right")) - 1
        t = (s - cum[i]) / max(cum[i + 1] - cum[i], 1e-12)
        return path[i] + t * (path[i + 1] - path[i])

    def limit(self, v: float, omega: float, dt: float, status: str,
              remaining: float = math.nan) -> Command:
        """The command (v, ω) as the acceleration limits allow it ``dt`` s after the last one.
        Anything else that commands the drive (a recovery, a safety stop) goes through here, so
        the limits hold and the follower knows the robot's speed."""
        lim = self.limits
        dv, dw = lim.max_accel * dt, lim.max_alpha * dt
        self._v = max(self._v - dv, min(self._v + dv, v))
        self._omega = max(self._omega - dw, min(self._omega + dw, omega))
        return Command(self._v, self._omega, status, remaining)
