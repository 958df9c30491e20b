"""The models of scenario files: one YAML file describes a world, an AGV, its stereo rig and how
it is scored. Pydantic and numpy only, no behaviour (``tests/test_layering.py`` checks it).

A scenario is a frozen :class:`ScenarioSpec`, one model per section (``world``, ``walls``,
``obstacles``, ``lighting``, ``agv``, ``rig``, ``lens``, ``render``, ``episode``, ``reward``,
``agent``, ``calibration_session``...). Every field has a default, so the smallest valid file
is ``{}`` (an empty room); unknown keys are errors and every problem is reported with the file,
the field path and the value (:mod:`stereo.config`). Units are SI (m, rad, s), image quantities
px; the world frame is REP-103 (x forward, y left, z up, the floor at z = 0).

``variants:`` maps a field path (``obstacles.0.pose.x``) to ``[low, high]`` or
``{choices: [...]}`` (:class:`VariantChoices`); :class:`ScenarioSpec` checks every path and
bound when the file loads (:func:`resolve_path`, :func:`assign_path`).

Reading files (``extends`` chains), registry ids and drawing variants (``sample_variant``,
``load_scenario``): :mod:`sim.scenario.loading`; the ids: :mod:`sim.scenario.registry`; the
suite files' models: :mod:`sim.scenario.suite_schema`.
"""
from __future__ import annotations

import copy
import difflib
import math
from typing import Annotated, Any, Literal

import numpy as np
import pydantic
from pydantic import Field, ValidationInfo, field_validator, model_validator

from planning.drive import DriveLimits
from planning.mount import CameraMount
from planning.settings import AgentConfig
from stereo.config import Config

PositiveFloat = Annotated[float, Field(gt=0)]
Unit = Annotated[float, Field(ge=0, le=1)]
Colour = tuple[Unit, Unit, Unit]
Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]


class TextureSpec(Config):
    """A procedural, seeded surface texture (:mod:`sim.world.textures`).

    kind: ``noise`` (multi-scale value noise), ``bricks`` (jittered bricks and mortar),
        ``checker`` (checkerboard with random marks) or ``textureless`` (flat colour, matte:
        stereo's known failure case).
    scale: feature size, m (finest noise grain, brick height, checker square).
    contrast: 0 (flat) .. 1 (full range) around the surface's colour.
    tile: side of the world square one texture image covers, m (it repeats beyond).
    """

    kind: Literal["noise", "bricks", "checker", "textureless"] = "noise"
    scale: PositiveFloat = 0.02
    contrast: Unit = 0.6
    tile: PositiveFloat = 1.0


class Pose2D(Config):
    """A planar pose in the world frame: x, y in m, yaw in rad (about z up, 0 = facing +x)."""

    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0


class Point2D(Config):
    """A point on the floor, world frame, m."""

    x: float
    y: float


#: The longest side of a room, m: the true maps cover it at a few cm per cell.
MAX_WORLD_SPAN = 100.0


class WorldSpec(Config):
    """bounds: room interior (x_min, x_max, y_min, y_max), m, at most :data:`MAX_WORLD_SPAN` on
    a side; timestep: physics step, s."""

    bounds: tuple[float, float, float, float] = (-1.0, 5.0, -2.5, 2.5)
    timestep: PositiveFloat = 0.004

    @field_validator("bounds")
    @classmethod
    def _ordered(cls, b: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        if not (b[0] < b[1] and b[2] < b[3]):
            raise ValueError(f"bounds must be (x_min, x_max, y_min, y_max) with min < max, "
                             f"got {list(b)}")
        if max(b[1] - b[0], b[3] - b[2]) > MAX_WORLD_SPAN:
            raise ValueError(f"a room of {b[1] - b[0]:g} x {b[3] - b[2]:g} m is over "
                             f"{MAX_WORLD_SPAN:g} m on a side (its maps would not fit in memory)")
        return b


class FloorSpec(Config):
    colour: Colour = (0.55, 0.5, 0.45)
    texture: TextureSpec = TextureSpec(kind="noise", scale=0.01)
    friction: PositiveFloat = 1.0


class WallsSpec(Config):
    """Four walls whose inner faces are the world bounds (``enabled: false`` for none)."""

    enabled: bool = True
    height: PositiveFloat = 1.2
    thickness: PositiveFloat = 0.1
    colour: Colour = (0.75, 0.7, 0.62)
    texture: TextureSpec = TextureSpec(kind="bricks", scale=0.07)


class ObstaclePath(Config):
    """A scripted path that makes an obstacle move (a kinematic MuJoCo mocap body).

    The obstacle starts at its ``pose`` (t = 0) and moves at ``speed`` m/s along straight
    segments through ``waypoints`` ((x, y), world frame, m), keeping its yaw. mode ``loop``:
    from the last waypoint back to the pose, and round again; ``pingpong``: back along the
    waypoints to the pose, and again. The whole footprint must stay inside ``world.bounds``
    (checked when the file loads). Where it is at time t: :func:`sim.scenario.footprints.
    obstacle_xy`.
    """

    waypoints: list[Vec2] = Field(min_length=1)
    speed: PositiveFloat = 0.3
    mode: Literal["loop", "pingpong"] = "pingpong"


class BoxObstacle(Config):
    """A box standing on the floor. size: full lengths (lx, ly, lz) along its own axes, m;
    pose: centre x, y and yaw; z: height of its bottom above the floor, m (a table top is a box
    with z > 0: only what lies below the robot's camera mount is an obstacle on the true map);
    path: a scripted motion (None: static)."""

    type: Literal["box"]
    name: str | None = None
    pose: Pose2D
    z: Annotated[float, Field(ge=0)] = 0.0
    size: tuple[PositiveFloat, PositiveFloat, PositiveFloat]
    colour: Colour = (0.6, 0.35, 0.25)
    texture: TextureSpec = TextureSpec()
    path: ObstaclePath | None = None


class CylinderObstacle(Config):
    """An upright cylinder: pose (centre, yaw turns its texture), radius and height in m;
    path: a scripted motion (None: static; a person is a cylinder of radius 0.25, 1.7 m)."""

    type: Literal["cylinder"]
    name: str | None = None
    pose: Pose2D
    z: Annotated[float, Field(ge=0)] = 0.0
    radius: PositiveFloat
    height: PositiveFloat
    colour: Colour = (0.3, 0.45, 0.6)
    texture: TextureSpec = TextureSpec()
    path: ObstaclePath | None = None


Obstacle = Annotated[BoxObstacle | CylinderObstacle, Field(discriminator="type")]


class LightSpec(Config):
    """A light. Directional lights use only ``dir``; point and spot lights sit at ``pos``."""

    type: Literal["directional", "point", "spot"] = "directional"
    pos: Vec3 = (0.0, 0.0, 3.0)
    dir: Vec3 = (0.3, 0.2, -1.0)
    diffuse: Unit = 0.5


class LightingSpec(Config):
    """ambient: light reaching every surface (0..1); headlight: diffuse light along the viewing
    camera's axis (0..1); lights: further lights; specular: surfaces' specular reflectance
    (0 = matte, photometrically identical in both cameras)."""

    ambient: Unit = 0.35
    headlight: Unit = 0.35
    lights: list[LightSpec] = Field(default_factory=lambda: [LightSpec()])
    specular: Unit = 0.0


class AgvSpec(Config):
    """The differential-drive AGV (see :mod:`sim.world.agv` for the wheel and controller model).

    The robot frame's origin is on the floor below the midpoint of the wheel axle (x forward,
    y left, z up). footprint: chassis (length, width), m, centred at chassis_x (so that the
    centre of mass lies between the axle and the caster); wheel_base: distance between the two
    wheels' mid-planes, m; caster_x: caster position along x, m (behind the axle when < 0);
    motor_gain: velocity-servo gain, N·m·s/rad; motor_torque: torque limit per wheel, N·m;
    motor_armature: the gear motor's rotor inertia as seen at the wheel, kg·m².
    camera: where the stereo rig sits (:class:`planning.mount.CameraMount`: the LEFT camera's
    optical centre in the robot frame, its height and downward pitch); the right camera is
    ``rig.baseline`` m to its right.
    """

    footprint: tuple[PositiveFloat, PositiveFloat] = (0.30, 0.22)
    chassis_x: float = -0.05
    chassis_height: PositiveFloat = 0.08
    ground_clearance: PositiveFloat = 0.03
    mass: PositiveFloat = 3.0
    wheel_base: PositiveFloat = 0.26
    wheel_radius: PositiveFloat = 0.04
    wheel_width: PositiveFloat = 0.025
    wheel_mass: PositiveFloat = 0.15
    caster_radius: PositiveFloat = 0.02
    caster_x: float = -0.16
    friction: PositiveFloat = 1.0
    motor_gain: PositiveFloat = 1.0
    motor_torque: PositiveFloat = 1.5
    motor_armature: PositiveFloat = 0.003
    camera: CameraMount = CameraMount()
    limits: DriveLimits = DriveLimits()

    @model_validator(mode="after")
    def _geometry(self) -> AgvSpec:
        if self.wheel_base <= self.wheel_width:
            raise ValueError(f"wheel_base {self.wheel_base} must exceed wheel_width "
                             f"{self.wheel_width}")
        half = self.footprint[0] / 2
        if not self.chassis_x - half < self.caster_x < self.chassis_x + half:
            raise ValueError(f"caster_x {self.caster_x} must lie under the chassis "
                             f"({self.chassis_x - half} .. {self.chassis_x + half})")
        if self.caster_radius * 2 > self.wheel_radius + self.ground_clearance:
            raise ValueError(f"caster_radius {self.caster_radius} is too large for "
                             f"wheel_radius {self.wheel_radius}")
        return self


class RigSpec(Config):
    """The stereo rig: two identical pinhole cameras, the right one ``baseline`` m to the right.

    resolution: (width, height), px. Intrinsics: ``focal`` (px, square pixels) or ``fovy``
    (vertical field of view, rad); neither = a 60° horizontal field of view. principal: (cx,
    cy) px in OpenCV's convention (pixel centres at integers); None = the image centre
    ((W-1)/2, (H-1)/2). near, far: clipping distances, m (nothing nearer renders; beyond far
    there is no surface: NaN depth).
    """

    baseline: PositiveFloat = 0.06
    resolution: tuple[Annotated[int, Field(ge=16, le=4096)],
                      Annotated[int, Field(ge=16, le=4096)]] = (640, 480)
    focal: PositiveFloat | None = None
    fovy: Annotated[float, Field(gt=0, lt=math.pi)] | None = None
    principal: Vec2 | None = None
    near: PositiveFloat = 0.05
    far: PositiveFloat = 30.0

    @model_validator(mode="after")
    def _one_intrinsic(self) -> RigSpec:
        if self.focal is not None and self.fovy is not None:
            raise ValueError("give focal or fovy, not both")
        if self.near >= self.far:
            raise ValueError(f"near {self.near} must be below far {self.far}")
        return self

    def camera_matrix(self, width: int | None = None, height: int | None = None) -> np.ndarray:
        """(3, 3) float64 K of each camera for images of width x height px (default: resolution).

        A different size keeps the horizontal field of view and square pixels: the focal length
        scales with the width, the principal point with width and height.
        """
        w0, h0 = self.resolution
        w, h = width or w0, height or h0
        if self.focal is not None:
            f0 = self.focal
        elif self.fovy is not None:
            f0 = h0 / 2 / math.tan(self.fovy / 2)
        else:
            f0 = w0 / 2 / math.tan(math.radians(30.0))
        cx0, cy0 = self.principal if self.principal is not None else ((w0 - 1) / 2, (h0 - 1) / 2)
        sx, sy = w / w0, h / h0
        return np.array([[f0 * sx, 0.0, (cx0 + 0.5) * sx - 0.5],
                         [0.0, f0 * sx, (cy0 + 0.5) * sy - 0.5],
                         [0.0, 0.0, 1.0]])


class RenderSpec(Config):
    """Rendering quality. The defaults are the cheap, exact ones; on a CPU (llvmpipe) shadows
    and multisampling multiply the cost of a frame (see README, Scenario files)."""

    shadows: bool = False
    shadow_size: Annotated[int, Field(ge=256, le=8192)] = 1024
    multisamples: Annotated[int, Field(ge=0, le=16)] = 0
    texture_size: Annotated[int, Field(ge=16, le=4096)] = 256


class EpisodeSpec(Config):
    """time_limit: s of simulated time; goal_tolerance: m; control_dt: s between frames."""

    time_limit: PositiveFloat = 60.0
    goal_tolerance: PositiveFloat = 0.25
    control_dt: PositiveFloat = 0.1


class TimingConfig(Config):
    """How frames reach the stack, as a camera delivers them (the scenario's ``timing:``; absent:
    every step's frame at once, the command applied at once — the accuracy suites' setting).

    fps: the camera's frame rate, Hz (null: one frame per ``episode.control_dt``); a frame
        period must be a whole number of control periods. latency_s: seconds from a frame to its
        command reaching the wheels, a number or ``measured`` (the stack's own wall-clock time
        per frame: the verdict then depends on the machine, and reruns are not bit-identical);
        the robot keeps driving the previous command meanwhile. drop_rate: the share of frames
        lost on the way (seeded); the command holds through a lost frame. The left/right skew is
        the lens's ``capture_skew_s``.
    """

    fps: PositiveFloat | None = None
    latency_s: Annotated[float, Field(ge=0.0)] | Literal["measured"] = 0.0
    drop_rate: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.0


class CameraLensConfig(Config):
    """One camera's lens and sensor. Distortion coefficients follow OpenCV's model."""

    k1: float = 0.0
    k2: float = 0.0
    p1: float = 0.0
    p2: float = 0.0
    k3: float = 0.0
    principal_offset_px: tuple[float, float] = (0.0, 0.0)
    """Shift (dx, dy) of the real principal point from the ideal one, px."""
    exposure: float = Field(1.0, gt=0.0)
    """Relative light collected (exposure time × aperture); scales the signal before shot noise."""
    gain: float = Field(1.0, gt=0.0)
    """Analogue gain: scales the signal and its shot noise, not the read noise."""
    blur_sigma_px: float = Field(0.0, ge=0.0)
    """Gaussian blur (defocus) applied to the distorted image, px; 0 = off."""

    @property
    def distortion(self) -> np.ndarray:
        """(5,) float64 (k1, k2, p1, p2, k3)."""
        return np.array([self.k1, self.k2, self.p1, self.p2, self.k3], np.float64)


class NoiseConfig(Config):
    """Sensor noise shared by both cameras (same sensor model)."""

    read_sigma_dn: float = Field(0.0, ge=0.0)
    """Gaussian read noise, digital numbers (0..255 scale); 0 = off."""
    electrons_at_white: float | None = Field(None, gt=0.0)
    """Photo-electrons that produce DN 255 at exposure 1, gain 1 (shot noise: variance of a
    signal s DN is s·255/electrons_at_white before gain); None = no shot noise."""


class LensConfig(Config):
    """The lens and sensor axes of a scenario; every axis is off by default.

    Axes: ``left``/``right`` distortion, principal point offset, exposure, gain and blur;
    ``misalignment_rad`` (yaw, pitch, roll of the right camera, rad); ``noise``;
    ``jpeg_quality`` (1–100, None = no compression); ``capture_skew_s`` (right after left, s).
    """

    left: CameraLensConfig = CameraLensConfig()
    right: CameraLensConfig = CameraLensConfig()
    misalignment_rad: tuple[float, float, float] = (0.0, 0.0, 0.0)
    noise: NoiseConfig = NoiseConfig()
    jpeg_quality: int | None = Field(None, ge=1, le=100)
    capture_skew_s: float = Field(0.0, ge=0.0)

    @property
    def geometric(self) -> bool:
        """True when distortion, principal point offsets or misalignment are on."""
        cams = (self.left, self.right)
        return (any(c.distortion.any() or any(c.principal_offset_px) for c in cams)
                or any(self.misalignment_rad))


class CalibSessionConfig(Config):
    """A calibration session (the scenario's ``calibration_session:`` block).

    board_cols, board_rows: INNER corners of the chessboard (a board of 10 x 7 squares is 9 x 6);
    square: side of one square, m; border_squares: white margin around the squares, in squares.
    views: number of poses. distance_m: (near, far) range of the board centre's depth in the left
    camera, m. tilt_rad: largest tilt of the board out of the image plane; roll_rad: largest
    rotation in the image plane. margin_px: the whole board (border included) stays this far
    inside both images. seed: pose seed (None = the scenario's seed).
    """

    board_cols: Annotated[int, Field(ge=3)] = 9
    board_rows: Annotated[int, Field(ge=3)] = 6
    square: Annotated[float, Field(gt=0)] = 0.025
    border_squares: Annotated[float, Field(ge=0.5)] = 1.0
    views: Annotated[int, Field(ge=5, le=500)] = 24
    distance_m: tuple[Annotated[float, Field(gt=0)], Annotated[float, Field(gt=0)]] = (0.4, 1.3)
    tilt_rad: Annotated[float, Field(ge=0, le=1.2)] = 0.75
    roll_rad: Annotated[float, Field(ge=0, le=np.pi)] = 0.3
    margin_px: Annotated[float, Field(ge=0)] = 3.0
    seed: int | None = None

    @model_validator(mode="after")
    def _checks(self) -> CalibSessionConfig:
        if self.board_cols == self.board_rows:
            raise ValueError(f"board_cols = board_rows = {self.board_cols}: a square pattern of "
                             "inner corners is ambiguous; use counts that differ (e.g. 9 x 6)")
        if not self.distance_m[0] < self.distance_m[1]:
            raise ValueError(f"distance_m must be (near, far) with near < far, got "
                             f"{list(self.distance_m)}")
        return self

    @property
    def pattern(self) -> tuple[int, int]:
        """Inner corners (cols, rows), as :func:`stereo.calibration.calibrate_stereo_folder`
        takes them."""
        return self.board_cols, self.board_rows

    @property
    def board_size(self) -> tuple[float, float]:
        """(width, height) of the printed board including its border, m."""
        return ((self.board_cols + 1 + 2 * self.border_squares) * self.square,
                (self.board_rows + 1 + 2 * self.border_squares) * self.square)


class RewardConfig(Config):
    """Weights of the reward terms (:mod:`sim.envs.reward`)."""

    progress: float = Field(1.0, description="reward per metre of progress toward the goal")
    time: float = Field(-0.1, le=0.0, description="reward per simulated second (a cost, ≤ 0)")
    collision: float = Field(-10.0, le=0.0, description="on the step that collides (≤ 0)")
    goal: float = Field(10.0, ge=0.0, description="on the step that reaches the goal (≥ 0)")


#: ``agent.calibration`` that means "calibrate from the scenario's session, then drive".
SESSION = "session"


class AgentSpec(AgentConfig):
    """The ``agent:`` section of a scenario: what the agents run with, wherever the episode runs
    (``stereonav episode``, a suite's episode check, the Gymnasium env's agents); a suite check
    or ``stereonav episode --matcher`` may override a section explicitly
    (:meth:`planning.settings.AgentConfig.resolve`).

    calibration: a calibration YAML (``stereonav calibrate`` output, or a calibration session's) the
        stereo stack uses instead of the rig's true calibration, so calibration error propagates
        into driving; a relative path is looked up from the working directory, then from
        ``scenarios/``. ``session``: calibrate, then drive — the scenario's
        ``calibration_session:`` is rendered and calibrated as ``stereonav calibrate`` does, and
        the stack drives with what it recovered. None: the true calibration.
    matcher: the stereo agent's matcher (:class:`stereo.matcher_config.MatcherConfig`); default
        :data:`planning.settings.AGENT_MATCHER` (SGBM 3-way without WLS, ``min_texture: 0.1``,
        adapted to the image noise).
    navigator: mapping, inflation and replanning (:class:`planning.settings.NavigatorConfig`);
        the oracle uses it too. ``inflation.inscribed_radius`` is always the AGV's half width,
        ``circumscribed_radius`` its radius (the disc about the axle that holds it) and
        ``inflation_radius`` at least that plus 0.3 m.
    follower: pure pursuit (:class:`planning.follow.FollowerConfig`); the oracle's too.
    """

    calibration: str | None = Field(None, description="calibration YAML, or 'session'; None "
                                                      "= the truth")


class VariantChoices(Config):
    choices: list[Any] = Field(min_length=1)


#: ``[low, high]`` (integers stay integers) or ``{choices: [...]}``.
Variant = tuple[int, int] | tuple[float, float] | VariantChoices


class ScenarioSpec(Config):
    """A complete scenario (every section has defaults; see the module docstring)."""

    name: str = ""
    description: str = ""
    seed: int = 0
    world: WorldSpec = WorldSpec()
    floor: FloorSpec = FloorSpec()
    walls: WallsSpec = WallsSpec()
    obstacles: list[Obstacle] = Field(default_factory=list)
    lighting: LightingSpec = LightingSpec()
    agv: AgvSpec = AgvSpec()
    rig: RigSpec = RigSpec()
    lens: LensConfig = LensConfig()
    render: RenderSpec = RenderSpec()
    start: Pose2D = Pose2D()
    goal: Point2D | None = None
    episode: EpisodeSpec = EpisodeSpec()
    reward: RewardConfig = RewardConfig()
    agent: AgentSpec = AgentSpec()
    thresholds: dict[str, float | dict[Literal["min", "max"], float]] = Field(
        default_factory=dict)
    """Bounds a regression run holds the scenario to: metric name -> number (an upper or lower
    bound, whichever way the metric improves) or ``{max: x}`` / ``{min: x}``."""
    calibration_session: CalibSessionConfig | None = None
    timing: TimingConfig | None = None
    variants: dict[str, Variant] = Field(default_factory=dict)

    @field_validator("start", "goal")
    @classmethod
    def _inside_the_room(cls, point: Pose2D | Point2D | None, info: ValidationInfo
                         ) -> Pose2D | Point2D | None:
        """The start and the goal lie inside ``world.bounds`` (the room's interior)."""
        world = info.data.get("world")
        if point is None or world is None:
            return point
        x0, x1, y0, y1 = world.bounds
        if not (x0 < point.x < x1 and y0 < point.y < y1):
            raise ValueError(f"({point.x:g}, {point.y:g}) is outside world.bounds "
                             f"[{x0:g}, {x1:g}, {y0:g}, {y1:g}] (x_min, x_max, y_min, y_max, m)")
        return point

    @field_validator("obstacles")
    @classmethod
    def _paths_inside_the_room(cls, obstacles: list, info: ValidationInfo) -> list:
        """A moving obstacle's footprint stays inside ``world.bounds`` along its whole path
        (its segments are straight, so checking the pose and the waypoints suffices)."""
        world = info.data.get("world")
        if world is None:
            return obstacles
        x0, x1, y0, y1 = world.bounds
        for i, ob in enumerate(obstacles):
            if ob.path is None:
                continue
            if isinstance(ob, BoxObstacle):
                c, s = abs(math.cos(ob.pose.yaw)), abs(math.sin(ob.pose.yaw))
                ex = ob.size[0] / 2 * c + ob.size[1] / 2 * s
                ey = ob.size[0] / 2 * s + ob.size[1] / 2 * c
            else:
                ex = ey = ob.radius
            points = [("pose", (ob.pose.x, ob.pose.y))] + [
                (f"path.waypoints.{j}", p) for j, p in enumerate(ob.path.waypoints)]
            for where, (x, y) in points:
                if not (x0 + ex <= x <= x1 - ex and y0 + ey <= y <= y1 - ey):
                    raise ValueError(
                        f"obstacles.{i}.{where}: the moving obstacle at ({x:g}, {y:g}) leaves "
                        f"the room: its footprint (±{ex:g}, ±{ey:g} m) must stay inside "
                        f"world.bounds [{x0:g}, {x1:g}, {y0:g}, {y1:g}]")
        return obstacles

    @model_validator(mode="after")
    def _frames_on_control_steps(self) -> ScenarioSpec:
        if self.timing is not None and self.timing.fps is not None:
            steps = 1.0 / (self.timing.fps * self.episode.control_dt)
            if steps < 1.0 - 1e-9 or abs(steps - round(steps)) > 1e-6:
                raise ValueError(f"timing.fps {self.timing.fps:g}: a frame period must be a "
                                 f"whole number of episode.control_dt "
                                 f"({self.episode.control_dt:g} s), e.g. fps "
                                 f"{1.0 / self.episode.control_dt:g} or "
                                 f"{0.5 / self.episode.control_dt:g}")
        return self

    @model_validator(mode="after")
    def _session_to_calibrate_from(self) -> ScenarioSpec:
        if self.agent.calibration == SESSION and self.calibration_session is None:
            raise ValueError("agent.calibration: session calibrates from the scenario's "
                             "calibration_session: block, and there is none (add one, e.g. "
                             "from scenarios/calib_session.yaml)")
        return self

    @field_validator("variants", mode="before")
    @classmethod
    def _variant_shape(cls, value: Any) -> Any:
        if isinstance(value, dict):
            for path, v in value.items():
                if isinstance(v, list | tuple) and not (
                        len(v) == 2 and all(isinstance(x, int | float) for x in v)):
                    raise ValueError(f"{path}: a range is [low, high] (two numbers); write a "
                                     f"list of choices as {{choices: [...]}}")
        return value

    @field_validator("variants")
    @classmethod
    def _variant_values(cls, variants: dict[str, Variant], info: ValidationInfo
                        ) -> dict[str, Variant]:
        """Every path exists and both bounds (or every choice) give a valid scenario."""
        if not variants or set(info.data) != set(cls.model_fields) - {"variants"}:
            return variants  # nothing to check, or other fields failed already
        data = cls.model_construct(**info.data).model_dump(mode="json", exclude={"variants"})
        for path, variant in variants.items():
            resolve_path(data, path)
            if isinstance(variant, VariantChoices):
                candidates = variant.choices
            else:
                low, high = variant
                if low > high:
                    raise ValueError(f"{path}: low {low} exceeds high {high}")
                candidates = [low, high]
            for value in candidates:
                trial = copy.deepcopy(data)
                assign_path(trial, path, value)
                try:
                    cls.model_validate(trial)
                except pydantic.ValidationError as exc:
                    first = exc.errors(include_url=False)[0]
                    raise ValueError(f"{path}: value {value!r} is invalid: "
                                     f"{first['msg']}") from None
        return variants


# ---------------------------------------------------------------------------- field paths


def _step(node: Any, key: str, path: str) -> tuple[Any, str | int]:
    if isinstance(node, dict):
        if key not in node:
            close = difflib.get_close_matches(key, [str(k) for k in node], n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ValueError(f"{path}: no field {key!r}{hint}")
        return node[key], key
    if isinstance(node, list):
        try:
            index = int(key)
        except ValueError:
            raise ValueError(f"{path}: {key!r} is not a list index") from None
        if not 0 <= index < len(node):
            raise ValueError(f"{path}: index {index} out of range (the list has "
                             f"{len(node)} entries)")
        return node[index], index
    raise ValueError(f"{path}: {key!r} goes below a value that has no fields")


def resolve_path(data: Any, path: str) -> Any:
    node = data
    for key in path.split("."):
        node, _ = _step(node, key, path)
    return node


def assign_path(data: Any, path: str, value: Any) -> None:
    keys = path.split(".")
    node = data
    for key in keys[:-1]:
        node, _ = _step(node, key, path)
    _, last = _step(node, keys[-1], path)
    node[last] = value
