"""Settings of the planning stack as frozen models, apart from the modules that compile
kernels (numba) or load scipy: reading a configuration (a scenario's agent, a Pi's live config)
stays cheap, and a model imported from here is the one those modules use.

:class:`AgentConfig` is what a robot's stack runs with (matcher, navigator, follower): the
scenario's ``agent:`` section and the Pi's ``live:`` section both are one, and
:meth:`AgentConfig.resolve` is the one rule that turns it and explicit overrides into the
settings an episode or a live run uses.
"""

from __future__ import annotations

from pydantic import Field, model_validator

from planning.follow import FollowerConfig
from stereo.config import Config
from stereo.matcher_config import DEFAULT_Z_RANGE, MatcherConfig


class OccupancyConfig(Config):
    """Point filtering and log-odds fusion (m; log-odds are natural logs of p/(1-p))."""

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


#: The matcher an agent runs unless told otherwise: semi-global matching (3-way) without the WLS
#: post-filter, 128 disparities, the fastest SGBM variant that keeps a step at 640x480 above 5
#: steps/s on two CPU cores, with blocks that have no texture at all (``min_texture: 0.1`` grey
#: levels/px) invalidated: semi-global smoothing would fill a textureless surface with its
#: surroundings' disparities and put false obstacles behind it.
AGENT_MATCHER = MatcherConfig(backend="sgbm", confidence=False, min_texture=0.1)

#: How far beyond the robot's radius the decaying inflation cost reaches at least, m.
INFLATION_MARGIN = 0.3


class AgentConfig(Config):
    """What a robot's stack runs with: matcher (:class:`stereo.matcher_config.MatcherConfig`,
    default :data:`AGENT_MATCHER`), navigator (mapping, inflation, replanning) and follower
    (pure pursuit). Every field has a default, so ``{}`` is today's agent."""

    matcher: MatcherConfig = AGENT_MATCHER
    navigator: NavigatorConfig = NavigatorConfig()
    follower: FollowerConfig = FollowerConfig()

    def resolve(self, *, matcher: MatcherConfig | None = None,
                navigator: NavigatorConfig | None = None, follower: FollowerConfig | None = None,
                robot_radius: float | None = None) -> AgentConfig:
        """The settings a run uses: each given section replaces this config's (an explicit
        override: a suite check's, a command line's); None keeps this config's. With
        ``robot_radius`` (m; the simulator knows the robot's geometry) the obstacles are inflated
        by it: ``inscribed_radius`` = the radius, ``inflation_radius`` at least the radius plus
        :data:`INFLATION_MARGIN`. Returns a plain :class:`AgentConfig`."""
        nav = navigator or self.navigator
        if robot_radius is not None:
            inflation = InflationConfig.model_validate({
                **nav.inflation.model_dump(), "inscribed_radius": robot_radius,
                "inflation_radius": max(nav.inflation.inflation_radius,
                                        robot_radius + INFLATION_MARGIN)})
            nav = nav.model_copy(update={"inflation": inflation})
        return AgentConfig(matcher=matcher or self.matcher, navigator=nav,
                           follower=follower or self.follower)
