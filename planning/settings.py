"""Settings of the planning stack as frozen models, apart from the modules that compile
kernels (numba) or load scipy: reading a configuration (a scenario's agent, a Pi's live config)
stays cheap, and a model imported from here is the one those modules use.

:class:`AgentConfig` is what a robot's stack runs with (matcher, navigator, follower): the
scenario's ``agent:`` section and the Pi's ``live:`` section both are one, and
:meth:`AgentConfig.resolve` is the one rule that turns it and explicit overrides into the
settings an episode or a live run uses.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from planning.follow import FollowerConfig
from stereo.config import Config
from stereo.matcher_config import DEFAULT_Z_RANGE, MatcherConfig


def _require_below(config: Config, low: str, high: str) -> None:
    """Raise ValueError naming both fields unless ``config.low < config.high``."""
    lo, hi = getattr(config, low), getattr(config, high)
    if lo >= hi:
        raise ValueError(f"{low} {lo} must be below {high} {hi}")


class OccupancyConfig(Config):
    """Point filtering and log-odds fusion (m; log-odds are natural logs of p/(1-p)).

    Depth error: a stereo point at depth Z is uncertain along its ray by
    ΔZ = Z²·Δd/(f·B) (``disparity_error_px`` = Δd; ``focal_baseline`` = f·B, px·m, of the
    rectified rig, which the stack sets from its calibration; None: points are exact). A hit's
    evidence is shared over the cells ±ΔZ spans (:mod:`planning.occupancy`, step 5). The
    default Δd is the matcher's measured spread on rendered planes 0.5-4 m (robust standard
    deviation 0.04-0.14 px after the sub-pixel refinement). ``surface_memory``: how many frames'
    worth of evidence (full-weight hits) the position of a cell's obstacle points averages over
    (step 7). ``floor_boundary_height``: where the seen floor ends below a region with no depth
    that spans at least as many image rows as a vertical face this tall (m) would there, an
    obstacle stands (a textureless wall; :mod:`planning.floor_boundary`); 0: off.
    ``near_memory``: cells holding obstacle evidence nearer than this (m) to the camera are not
    seen free by its rays (step 5); 0: off.
    ``opaque_points``: a cell holding at least this many of the frame's obstacle points is not
    seen free by the frame's rays, hit or not (step 5); None: ``min_points`` (only hit cells).
    A box's corner seen at a grazing angle puts a few points in its cell; with ``min_points``
    above that, the rays cast to the floor beside it (to cell centres, not along the pixels'
    own rays) would clear it.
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
    surface_memory: float = Field(10.0, gt=0)
    floor_boundary_height: float = Field(0.0, ge=0)
    near_memory: float = Field(0.0, ge=0)
    opaque_points: int | None = Field(None, ge=1)

    @property
    def opaque_count(self) -> int:
        """The obstacle points that keep a cell from being seen free (``opaque_points``, by
        default ``min_points``)."""
        return self.min_points if self.opaque_points is None else self.opaque_points

    @property
    def depth_error_per_m(self) -> float:
        """Δd / (f·B), 1/m, of the depth-error model (ΔZ = Z² times this,
        :func:`stereo.geometry.depth_error`, not imported: configuration loads without OpenCV,
        ``tests/test_layering.py``): 0 without ``focal_baseline`` (exact points)."""
        if self.focal_baseline is None:
            return 0.0
        return self.disparity_error_px / self.focal_baseline

    @model_validator(mode="after")
    def _check(self) -> OccupancyConfig:
        _require_below(self, "min_depth", "max_depth")
        _require_below(self, "floor_height", "robot_height")
        if self.opaque_points is not None and self.opaque_points > self.min_points:
            raise ValueError(f"opaque_points {self.opaque_points} must not exceed min_points "
                             f"{self.min_points} (a hit cell is never seen free)")
        if not self.log_odds_min < self.free_threshold < self.occupied_threshold \
                < self.log_odds_max:
            raise ValueError("need log_odds_min < free_threshold < occupied_threshold < "
                             "log_odds_max")
        return self


class InflationConfig(Config):
    """The robot's size as the planner sees it, after nav2's inscribed and circumscribed radii
    (m, about the axle midpoint the robot turns on):

    inscribed_radius: half the width of the band the robot sweeps driving straight (its centre
    nearer an obstacle than this is a collision); circumscribed_radius: the radius of the disc
    it sweeps turning in place (None: the inscribed radius, a round robot). Between the two the
    robot fits only heading along its path: A* pays ``turn_cost`` cells more per cell entered
    there, so a path passes such a place only where there is no roomier way (a door barely
    wider than the robot), and the robot drives straight through it.
    inflation_radius: where the decaying cost ends, m; cost_scaling_factor: 1/m; cost_weight:
    A* cost (in cells) of entering a cell of cost INSCRIBED - 1, scaled linearly below it."""

    inscribed_radius: float = Field(0.18, gt=0)
    circumscribed_radius: float | None = Field(None, gt=0)
    turn_cost: float = Field(20.0, ge=0)
    inflation_radius: float = Field(0.5, gt=0)
    cost_scaling_factor: float = Field(10.0, ge=0)
    cost_weight: float = Field(3.0, ge=0)

    @property
    def turning_radius(self) -> float:
        """The circumscribed radius, or the inscribed one for a round robot, m."""
        return self.circumscribed_radius or self.inscribed_radius

    @model_validator(mode="after")
    def _check(self) -> InflationConfig:
        if self.turning_radius < self.inscribed_radius:
            raise ValueError(f"circumscribed_radius {self.circumscribed_radius} is below "
                             f"inscribed_radius {self.inscribed_radius}")
        if self.inflation_radius < self.turning_radius:
            raise ValueError(f"inflation_radius {self.inflation_radius} is below the robot's "
                             f"radius {self.turning_radius}")
        return self


#: The recovery behaviours, by name (:mod:`planning.recovery`).
RECOVERIES = ("spin", "back_up", "clear", "wait")


class RecoveryConfig(Config):
    """What the robot does when it is stuck (:mod:`planning.recovery`, after nav2's recovery
    behaviours): ``behaviours`` in the order tried, each once per round, ``rounds`` rounds
    before it gives up and stays stopped. A recovery starts when no path exists, the goal reads
    blocked, the safety layer stopped the robot, or the distance to the goal has not shrunk by
    ``progress_distance`` m in ``progress_timeout`` s.

    clear_radius: "clear" forgets the map (log-odds 0: unknown) within this many m of the robot,
    where the cameras look;
    spin_angle, spin_omega: "spin" turns in place by this angle (rad) at this rate (rad/s);
    back_up_distance, back_up_speed: "back_up" reverses this far (m) at this speed (m/s) when
    the map shows no obstacle behind; wait_time: "wait" holds still this long (s).
    """

    behaviours: tuple[Literal[RECOVERIES], ...] = RECOVERIES
    rounds: int = Field(2, ge=0)
    progress_distance: float = Field(0.1, gt=0)
    progress_timeout: float = Field(8.0, gt=0)
    clear_radius: float = Field(1.0, gt=0)
    spin_angle: float = Field(6.283185307179586, gt=0)
    spin_omega: float = Field(0.8, gt=0)
    back_up_distance: float = Field(0.25, gt=0)
    back_up_speed: float = Field(0.1, gt=0)
    wait_time: float = Field(2.0, gt=0)


class SafetyConfig(Config):
    """The safety layer (:mod:`planning.safety`): checks each frame's depth, not the map.

    enabled: run it. reaction_time: s between a frame and the command it leads to taking
    effect (added to the braking distance); margin: m added to the stopping distance and to the
    robot's radius; min_points: obstacle points inside the swept footprint that stop the robot
    (fewer are noise); look_distance: m ahead (along the command's arc) over which the floor
    must show valid depth; max_invalid: largest fraction of those floor samples with no valid
    depth before the robot stops (a textureless wall, glare, darkness ahead); min_depth: the
    nearest depth, m, of the frame's points it checks (None: the map's, ``occupancy.min_depth``;
    else below it).
    The matcher measures nearer than the map fuses (down to f·B over its largest disparity:
    0.12 m for a 6 cm pair at f = 259 px), and there a person or cart that steps within the map's
    near limit of the cameras is seen by nothing else: the footprint the robot sweeps before it
    can stop lies mostly nearer than 0.3 m.
    """

    enabled: bool = True
    reaction_time: float = Field(0.1, ge=0)
    margin: float = Field(0.05, ge=0)
    min_points: int = Field(30, ge=1)
    look_distance: float = Field(0.9, gt=0)
    max_invalid: float = Field(0.6, gt=0, le=1)
    min_depth: float | None = Field(None, gt=0)


class MoversConfig(Config):
    """Moving obstacles the stack sees (:class:`planning.movers.MoverTracker`), and how far
    ahead the planner keeps clear of where they are going.

    Each frame, the cells the frame hit fall into blobs (8-connected within one cell); a blob
    no wider than ``max_extent`` m and within ``max_range`` m of the camera (farther, the
    depth's noise moves blobs about) is matched to the track whose predicted position lies
    nearest, within ``gate`` m. A track's velocity is the least-squares slope of its blob
    centres over the last ``window`` s (at least ``min_observations`` of them, spanning half
    the window; only blobs of at least ``partial`` times the track's most cells: one leaving
    the view, half seen, has its centre off the obstacle's). It is *moving* when that speed
    lies in ``min_speed``..``max_speed`` m/s and at least ``min_fresh`` of the cells it hit
    over the window had been seen free before (a box that is only seen from a new side hits
    cells that were unknown, not free), at least ``min_fresh_share`` of them (a box's face
    seen from a changing angle slides its blob while depth noise lets a few of its cells read
    free: a person walking into floor seen free hits a fifth to a half fresh), and one of its
    views over the window held at least ``min_cells`` cells (a run of single free cells that
    depth noise hits, each within the gate of the last, is no person). For ``horizon`` s
    ahead, a moving track's disc (its blob's radius plus ``margin`` m) swept along its
    velocity is an obstacle to the planner, and it is predicted so for ``memory`` s after it
    was last seen (a cart that leaves the 60° view keeps coming into the robot's way), its
    disc grown by ``spread`` m per second since then (where it is grows less certain: it may
    slow, turn or stop). The oracle keeps clear of the ground the movers' scripts will cover
    over the same horizon. ``enabled``: track (default off: on corridors' walls and door
    frames, seen piecemeal while the robot drives past, it reads static structure as movers
    at 0.15-0.3 m/s; a scenario with people turns it on, as ``gen-moving-v1`` and
    ``gen-moving-v2`` do).

    ``evade``: when a moving track's disc would reach the robot (its turning radius) within this
    many s were the robot to stand still, the robot drives, before anything else (recoveries
    included), the command that keeps it farthest from every moving track over that time
    (:func:`planning.movers.evasive_command`; command status "evading"): a person walking
    into a robot that stops or spins in place for a recovery walks into it (0: never).
    ``evade_turn`` (rad): the evasions also include turning in place by up to this much either
    way (in steps of 22.5°) and then driving straight on at full speed, judged by the map's sweep
    check alone until the cameras face the way (0: only commands held as they are: a robot
    facing a wall, a person walking up behind it, had no held command that got out of the way
    and stood still).
    """

    enabled: bool = False
    horizon: float = Field(1.0, ge=0)
    memory: float = Field(6.0, ge=0)
    gate: float = Field(0.5, gt=0)
    window: float = Field(1.0, gt=0)
    min_observations: int = Field(4, ge=2)
    min_speed: float = Field(0.15, ge=0)
    max_speed: float = Field(2.0, gt=0)
    min_fresh: int = Field(5, ge=0)
    min_fresh_share: float = Field(0.0, ge=0, le=1)
    min_cells: int = Field(1, ge=1)
    max_extent: float = Field(1.0, gt=0)
    max_range: float = Field(3.0, gt=0)
    partial: float = Field(0.7, ge=0, le=1)
    margin: float = Field(0.1, ge=0)
    spread: float = Field(0.0, ge=0)
    evade: float = Field(0.0, ge=0)
    evade_turn: float = Field(0.0, ge=0, le=3.1416)

    @model_validator(mode="after")
    def _check(self) -> MoversConfig:
        _require_below(self, "min_speed", "max_speed")
        return self


class NavigatorConfig(Config):
    """occupancy, inflation: the map and cost settings; allow_unknown: plan through unknown
    cells (at ``unknown_cost``: A* cost, in cells, added on entering one, so that paths prefer
    seen free space, as nav2's costmap does with NO_INFORMATION); unknown_margin, flank_cost:
    unknown cells within ``unknown_margin`` m of a seen obstacle are its likely unseen flank (the
    sides of a box seen face-on, the far side of a wall): a footprint touching one costs
    ``flank_cost`` cells more per cell, so paths keep clear of it unless there is no other way
    (a door seen at an angle); unknown_speed: fraction of max_v the robot keeps while its
    footprint, swept along the next ``look_ahead`` m of path, touches unknown cells; use_cost:
    add the decaying inflation cost (else uniform costs, JPS); max_shortcut_cost: smoothing the
    A* path may cut through known cells whose entry cost is at most this (in cells); costlier
    ones and unknown ones only where A* went (so the smoothed path keeps its clearance and stays
    on seen floor);
    max_deviation: replan when the robot is farther than this from its path, m;
    look_closer_range, look_closer_cost: when the map holds no path (or the goal reads
    blocked), plan through the obstacle cells farther than ``look_closer_range`` m from the
    robot at ``look_closer_cost`` cells each (a ``"provisional"`` plan, driven at
    ``unknown_speed``): stereo's depth error grows with the square of the distance, so a far
    obstacle that closes the way (a door's floor seen at a grazing angle, noise in low light) is
    looked at from nearer, where it is seen free or confirmed; nearer than the range obstacles
    block as always (0: never);
    clear_footprint: mark the cells under the robot (within the inscribed radius) free on every
    pose update; sweep_horizon: stop a command whose footprint, driven for this many s, would
    enter a cell the map holds occupied (a box beside the robot, out of view, that a turning
    corner would strike; :meth:`planning.navigator.Navigator.sweep_blocked`; a safety stop,
    reason "map sweep", then the recoveries, whose own spin or reverse it would stop is
    dropped for the next behaviour; 0: never); movers, recovery, safety: see
    :class:`MoversConfig`, :class:`RecoveryConfig`, :class:`SafetyConfig`."""

    occupancy: OccupancyConfig = OccupancyConfig()
    inflation: InflationConfig = InflationConfig()
    allow_unknown: bool = True
    unknown_cost: float = Field(0.3, ge=0)
    unknown_margin: float = Field(0.3, ge=0)
    flank_cost: float = Field(20.0, ge=0)
    unknown_speed: float = Field(0.5, gt=0, le=1)
    look_ahead: float = Field(1.0, ge=0)
    use_cost: bool = True
    max_shortcut_cost: float = Field(1.0, ge=0)
    max_deviation: float = Field(0.3, gt=0)
    look_closer_range: float = Field(1.0, ge=0)
    look_closer_cost: float = Field(50.0, ge=0)
    clear_footprint: bool = True
    sweep_horizon: float = Field(0.0, ge=0)
    movers: MoversConfig = MoversConfig()
    recovery: RecoveryConfig = RecoveryConfig()
    safety: SafetyConfig = SafetyConfig()

    @model_validator(mode="after")
    def _check(self) -> NavigatorConfig:
        near = self.safety.min_depth
        if near is not None and near >= self.occupancy.min_depth:
            raise ValueError(f"safety.min_depth {near} must be below occupancy.min_depth "
                             f"{self.occupancy.min_depth} (the safety layer checks every "
                             "depth the map fuses)")
        return self


#: The matcher an agent runs unless told otherwise: semi-global matching (3-way) without the WLS
#: post-filter, 128 disparities, the fastest SGBM variant that keeps a step at 640x480 above 5
#: steps/s on two CPU cores, with blocks that have no texture at all (``min_texture: 0.1`` grey
#: levels/px) invalidated: semi-global smoothing would fill a textureless surface with its
#: surroundings' disparities and put false obstacles behind it. The threshold rises with the
#: image's noise (``min_texture_per_noise: 0.2``): in a dim, amplified frame the black regions'
#: clipped noise is no texture either (low-light-v0: matched pixels with no surface 9 % -> 0.5 %),
#: and a frame whose noise reads above 2 grey levels (``noisy_sigma``; rendered frames without
#: sensor noise read 0.25-1.0, low-light-v0's 3.2-4.4) is matched with 9 px blocks and refined
#: over 41 px (the defaults of ``noisy_block_size``, ``noisy_refine_window``): the precision of
#: low-light-v0's map of 4 frames (5 variants) rose from 0.40-0.45 to 0.83-0.96.
AGENT_MATCHER = MatcherConfig(backend="sgbm", confidence=False, min_texture=0.1,
                              min_texture_per_noise=0.2, noisy_sigma=2.0)

#: How far beyond the robot's radius the decaying inflation cost reaches at least, m.
INFLATION_MARGIN = 0.3


#: Where the stack's pose comes from (:class:`PoseConfig`).
POSE_SOURCES = ("truth", "commands", "wheel_odometry", "visual_odometry")


class WheelOdometryConfig(Config):
    """Wheel encoders (:class:`planning.odometry.WheelOdometry`): ``ticks_per_rev`` counts per
    wheel revolution; ``wheel_radius``: m (None: the simulated AGV's; the Pi needs it).

    The simulated encoders' error model (:mod:`sim.world.encoders`; ignored on a robot, whose
    floor supplies its own), per control step, on the distance Δs the wheels rolled (m, their
    mean) and the turn Δφ they made (rad), as nav2's and Habitat's odometry noise models
    parametrise it: ``slip``: the encoders read both wheels ``slip`` (a fraction) farther than
    they rolled; ``noise_per_m``: zero-mean Gaussian distance noise whose variance grows
    linearly with the distance, its standard deviation after 1 m (m); ``rotation_noise_per_rad``
    and ``rotation_noise_per_m``: the same for the turn, per radian turned (rad) and per metre
    driven (rad). Seeded by the episode's seed.
    left_pins, right_pins: on the Pi, the (A, B) BCM pins of each wheel's quadrature encoder
    (gpiozero ``RotaryEncoder``); None: no encoders there.
    """

    ticks_per_rev: int = Field(1024, ge=1)
    wheel_radius: float | None = Field(None, gt=0)
    slip: float = Field(0.0, ge=0, lt=1)
    noise_per_m: float = Field(0.0, ge=0)
    rotation_noise_per_rad: float = Field(0.0, ge=0)
    rotation_noise_per_m: float = Field(0.0, ge=0)
    left_pins: tuple[int, int] | None = None
    right_pins: tuple[int, int] | None = None


class VisualOdometryConfig(Config):
    """Stereo visual odometry (:class:`planning.odometry.VisualOdometry`) on the stack's own
    rectified left images and depth.

    max_features, quality, min_distance: Shi-Tomasi corners a keyframe gets
    (``cv2.goodFeaturesToTrack``: at most this many, this fraction of the best corner's score,
    this many px apart), where its depth is valid within max_depth m and smooth (its 3×3
    neighbourhood within ``depth_step`` of its depth, a fraction: not on an occlusion edge);
    they are tracked frame to frame by pyramidal Lucas-Kanade and kept when tracking back lands
    within ``max_track_error`` px; the motion since the keyframe is ``cv2.solvePnPRansac`` of
    the keyframe's 3-D points on their tracked pixels (``reprojection_error`` px), refined on the
    inliers. A new keyframe starts when fewer than ``keyframe_tracks`` of its features remain
    tracked. When fewer than ``min_inliers`` agree, or the camera would have moved more than
    ``max_step`` m or turned more than ``max_turn`` rad since the previous frame (a degenerate
    solution), or its turn differs from the fallback's by more than ``max_turn_disagreement``
    rad plus ``turn_disagreement`` times the fallback's turn (a turning robot's tracks locked
    onto the wrong course of a repetitive texture all agree on a wrong rotation; the commands
    or the wheels are never that far off), the frame's motion is the ``fallback`` source's
    (``commands`` or ``wheel_odometry``) and a new keyframe starts. ``nonholonomic``: the robot is a
    differential drive, so each frame's motion is taken as the arc nearest the measured step
    (:func:`planning.transforms.nearest_arc`: its sideways part, which such a robot cannot
    make, is dropped); False: the measured pose as it is. ``planar``: the pose is refined on
    the inliers over the robot's motion on the floor alone (x, y, yaw: the camera rides on a
    robot that neither rolls, pitches nor rises); False: over all six degrees of freedom
    (``cv2.solvePnPRefineLM``).
    """

    max_features: int = Field(500, ge=8)
    quality: float = Field(0.01, gt=0, lt=1)
    min_distance: float = Field(8.0, gt=0)
    max_depth: float = Field(4.5, gt=0)
    depth_step: float = Field(0.03, gt=0)
    max_track_error: float = Field(1.0, gt=0)
    reprojection_error: float = Field(0.5, gt=0)
    min_inliers: int = Field(20, ge=6)
    keyframe_tracks: int = Field(200, ge=6)
    max_step: float = Field(0.3, gt=0)
    max_turn: float = Field(0.5, gt=0)
    max_turn_disagreement: float = Field(0.01, gt=0)
    turn_disagreement: float = Field(0.1, ge=0)
    fallback: Literal["commands", "wheel_odometry"] = "commands"
    nonholonomic: bool = True
    planar: bool = True


class PoseConfig(Config):
    """Where the stack's pose comes from (a scenario's ``agent.pose``, the Pi's ``live.pose``):
    ``truth`` (simulation only: the simulator's pose, ideal odometry), ``commands`` (dead
    reckoning from the commanded (v, ω)), ``wheel_odometry`` (encoder ticks, ``wheels``) or
    ``visual_odometry`` (``visual``)."""

    source: Literal[POSE_SOURCES] = "truth"
    wheels: WheelOdometryConfig = WheelOdometryConfig()
    visual: VisualOdometryConfig = VisualOdometryConfig()

    @property
    def uses_wheels(self) -> bool:
        """The source reads the wheel encoders (wheel odometry, or visual odometry falling
        back on it)."""
        return self.source == "wheel_odometry" or (
            self.source == "visual_odometry" and self.visual.fallback == "wheel_odometry")


class AgentConfig(Config):
    """What a robot's stack runs with: matcher (:class:`stereo.matcher_config.MatcherConfig`,
    default :data:`AGENT_MATCHER`), navigator (mapping, inflation, replanning), follower
    (pure pursuit) and pose (:class:`PoseConfig`). Every field has a default, so ``{}`` is
    today's agent."""

    matcher: MatcherConfig = AGENT_MATCHER
    navigator: NavigatorConfig = NavigatorConfig()
    follower: FollowerConfig = FollowerConfig()
    pose: PoseConfig = PoseConfig()

    def resolve(self, *, matcher: MatcherConfig | None = None,
                navigator: NavigatorConfig | None = None, follower: FollowerConfig | None = None,
                robot_radius: float | None = None,
                robot_half_width: float | None = None) -> AgentConfig:
        """The settings a run uses: each given section replaces this config's (an explicit
        override: a suite check's, a command line's); None keeps this config's. With
        ``robot_radius`` (m; the simulator knows the robot's geometry: the disc about the axle
        that holds it) and ``robot_half_width`` (m; None: the radius) the obstacles are inflated
        by them: ``circumscribed_radius`` = the radius, ``inscribed_radius`` = the half width,
        ``inflation_radius`` at least the radius plus :data:`INFLATION_MARGIN`. Returns a plain
        :class:`AgentConfig`."""
        nav = navigator or self.navigator
        if robot_radius is not None:
            inflation = InflationConfig.model_validate({
                **nav.inflation.model_dump(), "circumscribed_radius": robot_radius,
                "inscribed_radius": robot_half_width or robot_radius,
                "inflation_radius": max(nav.inflation.inflation_radius,
                                        robot_radius + INFLATION_MARGIN)})
            nav = nav.model_copy(update={"inflation": inflation})
        return AgentConfig(matcher=matcher or self.matcher, navigator=nav,
                           follower=follower or self.follower, pose=self.pose)
