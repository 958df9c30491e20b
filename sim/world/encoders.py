"""The simulated AGV's wheel encoders: tick counts from the wheels' hinge angles, with the
error model of :class:`planning.settings.WheelOdometryConfig` (slip, and noise per metre and
per radian, as nav2's and Habitat's odometry noise models parametrise it).

Per update (one control step), from the wheels' rotation since the last one: each wheel
rolled d = r·Δθ (m); the robot's distance Δs = (d_l + d_r)/2 and turn Δφ = (d_r − d_l)/b. The
encoders report Δs' = (1 + slip)·Δs + n_s and Δφ' = (1 + slip)·Δφ + n_φ with zero-mean
Gaussian n_s of variance ``noise_per_m``²·|Δs| and n_φ of variance
``rotation_noise_per_rad``²·|Δφ| + ``rotation_noise_per_m``²·|Δs| (the error's variance grows
linearly with the distance and the turn: a random walk, whatever the step rate), turned back
into the two wheels' distances and accumulated as ticks (``ticks_per_rev`` per revolution,
floored to whole ticks). The physics' own slip (the soft contact rolls ~0.5 % short) comes on
top, as on a real floor.
"""

from __future__ import annotations

import math

import numpy as np

from planning.settings import WheelOdometryConfig
from sim.world.agv import SimAgv

#: Mixed into the episode's seed for the encoders' noise (its own stream: the render noise and
#: the variants do not move when the encoders' settings change).
ENCODER_STREAM = 0x0E7C0DE5


class SimEncoders:
    """Encoder ticks of ``agv``'s wheels under ``config``'s error model, seeded by ``seed``.

    :meth:`reset` at the episode's start (after the rig's reset), :meth:`update` after each
    control step; :attr:`ticks` is (2,) int64 (left, right), cumulative, positive = forward.
    """

    def __init__(self, agv: SimAgv, config: WheelOdometryConfig, seed: int) -> None:
        self.agv = agv
        self.config = config
        self.seed = int(seed)
        self.reset()

    def reset(self) -> None:
        self._rng = np.random.default_rng([self.seed, ENCODER_STREAM])
        self._angles = self.agv.wheel_angles
        self._counts = np.zeros(2)

    def update(self) -> None:
        cfg, agv = self.config, self.agv
        angles = self.agv.wheel_angles
        left, right = (angles - self._angles) * agv.wheel_radius
        self._angles = angles
        ds, dphi = (left + right) / 2, (right - left) / agv.wheel_base
        n_s, n_phi = self._rng.standard_normal(2)
        ds_read = (1 + cfg.slip) * ds + n_s * cfg.noise_per_m * math.sqrt(abs(ds))
        dphi_read = (1 + cfg.slip) * dphi + n_phi * math.sqrt(
            cfg.rotation_noise_per_rad ** 2 * abs(dphi) + cfg.rotation_noise_per_m ** 2 * abs(ds))
        half = dphi_read * agv.wheel_base / 2
        wheels = np.array([ds_read - half, ds_read + half])
        self._counts += wheels / (2 * math.pi * agv.wheel_radius) * cfg.ticks_per_rev

    @property
    def ticks(self) -> np.ndarray:
        return np.floor(self._counts).astype(np.int64)
