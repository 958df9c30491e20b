"""Settings of the planning stack as frozen models, apart from the modules that compile
kernels (numba) or load scipy: reading a configuration (a scenario's agent, a Pi's live config)
stays cheap, and a model imported from here is the one those modules use."""

from __future__ import annotations

from pydantic import Field, model_validator

from stereo.config import Config
from stereo.geometry import DEFAULT_Z_RANGE, depth_error


class OccupancyConfig(Config):
    """Point filtering and log-odds fusion (m; log-odds are natural logs of p/(1-p)).

    Depth error: a stereo point at depth Z is uncertain along its ray by
    ΔZ = Z²·Δd/(f·B) (``disparity_error_px`` = Δd; ``focal_baseline`` = f·B, px·m, of the
    rectified rig, which the stack sets from its calibration; None: points are exact). A hit's
    evidence is shared over the cells ±ΔZ spans (:mod:`planning.occupancy`, step 5). The
    default Δd is the matcher's measured spread on rendered planes 0.5-4 m (robust standard
    deviation 0.04-0.14 px after the sub-pixel refinement).
    """

    min_depth: float = Field(DEFAULT_Z_RANGE[0], ge=0)
    max_depth: float = Field(DEFAULT_Z_RANGE[1], gt=0)
    floor_height: float = Field(0.05, ge=0)
    robot_height: float = Field(0.5, gt=0)
    fit_floor: bool = False
    floor_fit_band: float = Field(0.15, gt=0)
    min_points: int = Field(2, ge=1)
    log_odds_hit: float = Field(0.9, gt=0)
    log_odds_miss: float = Field(-0.7, lt=0)
    log_odds_min: float = Field(-1.2, lt=0)
    log_odds_max: float = Field(2.0, gt=0)
    occupied_threshold: float = 0.5
    free_threshold: float = -0.5
    disparity_error_px: float = Field(0.1, ge=0)
    focal_baseline: float | None = Field(None, gt=0)

    @property
    def depth_error_per_m(self) -> float:
        """Δd / (f·B), 1/m (ΔZ = Z² times this); 0 without ``focal_baseline``."""
        if self.focal_baseline is None:
            return 0.0
        return float(depth_error(1.0, self.focal_baseline, 1.0, self.disparity_error_px))

    @model_validator(mode="after")
    def _check(self) -> OccupancyConfig:
        if self.min_depth >= self.max_depth:
            raise ValueError(f"min_depth {self.min_depth} must be below max_depth "
                             f"{self.max_depth}")
        if self.floor_height >= self.robot_height:
            raise ValueError(f"floor_height {self.floor_height} must be below robot_height "
                             f"{self.robot_height}")
        if not self.log_odds_min < self.free_threshold < self.occupied_threshold \
                < self.log_odds_max:
            raise ValueError("need log_odds_min < free_threshold < occupied_threshold < "
                             "log_odds_max")
        return self


class InflationConfig(Config):
    """inscribed_radius: the robot's radius, m; inflation_radius: where the decaying cost ends,
    m; cost_scaling_factor: 1/m; cost_weight: A* cost (in cells) of entering a cell of cost
    INSCRIBED - 1, scaled linearly below it."""

    inscribed_radius: float = Field(0.18, gt=0)
    inflation_radius: float = Field(0.5, gt=0)
    cost_scaling_factor: float = Field(10.0, ge=0)
    cost_weight: float = Field(1.0, ge=0)

    @model_validator(mode="after")
    def _check(self) -> InflationConfig:
        if self.inflation_radius < self.inscribed_radius:
            raise ValueError(f"inflation_radius {self.inflation_radius} is below "
                             f"inscribed_radius {self.inscribed_radius}")
        return self


class NavigatorConfig(Config):
    """occupancy, inflation: the map and cost settings; allow_unknown: plan through unknown
    cells; use_cost: add the decaying inflation cost (else uniform costs, JPS); max_deviation:
    replan when the robot is farther than this from its path, m; clear_footprint: mark the
    cells under the robot (within the inscribed radius) free on every pose update."""

    occupancy: OccupancyConfig = OccupancyConfig()
    inflation: InflationConfig = InflationConfig()
    allow_unknown: bool = True
    use_cost: bool = True
    max_deviation: float = Field(0.3, gt=0)
    clear_footprint: bool = True
