"""The one per-frame navigation loop: a stereo frame and the robot's pose in, (v, ω) out.

Per frame, :meth:`NavigationStack.step` runs the stereo stack (:class:`stereo.pipeline
.StereoPipeline`: rectify → match → reproject, a point cloud in the rectified left camera's
OpenCV frame), places that camera in the world through the robot's pose and the rectified
mount ``T_robot_rect`` (:meth:`planning.mount.CameraMount.T_robot_rect`), fuses the cloud into
the navigator's map (:class:`planning.navigator.Navigator`), keeps or replans the path to the
goal and turns it into (v, ω) with the pure-pursuit follower (:class:`planning.follow
.PurePursuit`). Without a pipeline (the simulator's oracle) the map is fixed and only the last
two stages run. The simulator's agents (:mod:`sim.episodes.agents`) and the Pi's live loop
(:mod:`hardware.live`) are thin shells over it, built by the same :func:`build_stack`.

Cores: the map's fusion and the frame's obstacle points in the robot frame (the safety layer's
input) share nothing and run side by side (:func:`stereo.concurrent.both`), as the matcher's
threads do; the results are those of running them one after the other.

Time: the follower's acceleration limits need the seconds since the previous command; the stack
takes them from the frames' timestamps (:func:`frame_interval`), the first frame counting as
one nominal ``frame_period``.

Pose: the shells supply it, as (x, y, yaw) or as a pose source (:class:`PoseSource`:
``pose(frame, stereo) -> (x, y, yaw)``, asked after the stereo stack so that visual odometry
reuses its rectified images and depth): the truth in simulation, :class:`DeadReckoning` from
the commands, wheel or visual odometry (:mod:`planning.odometry`, chosen by
:class:`planning.settings.PoseConfig`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from threadpoolctl import threadpool_limits

from planning.drive import Drive, DriveLimits
from planning.follow import Command, FollowerConfig, PurePursuit
from planning.grid import GridSpec, OccupancyMap
from planning.mount import CameraMount
from planning.movers import Evasion, evasive_command, time_to_contact
from planning.navigator import Navigator, Plan
from planning.occupancy import for_rig
from planning.recovery import Recoveries
from planning.safety import GO, SafetyVerdict, obstacle_xy, points_from_depth
from planning.safety import check as safety_check
from planning.settings import NavigatorConfig
from planning.transforms import arc_step, pose_matrix, transform_points
from stereo.concurrent import both
from stereo.frame import StereoFrame
from stereo.matcher_config import MatcherConfig
from stereo.pipeline import StereoOutput, StereoPipeline
from stereo.stereo_calibration import StereoCalibration

#: The stages a step times, in loop order (``latency_<stage>_ms`` in episode metrics); a step's
#: timings also hold ``"total"``.
STAGES = ("rectify", "match", "reproject", "pose", "occupancy", "plan", "follow")
#: A flank the robot looks at counts as in view within this fraction of the half field of view.
LOOK_FRACTION = 0.6
#: Decimal places (of a second) at which frame times are differenced: 1 µs. Finer digits are
#: clock noise; the simulator's frame times, sums of physics steps, differ from its control
#: period in the 17th digit only.
TIME_DECIMALS = 6


def frame_interval(t: float, t_previous: float | None, nominal: float) -> float:
    """Seconds between a frame taken at ``t`` and the previous one at ``t_previous`` (s, same
    clock), rounded to :data:`TIME_DECIMALS`, never negative; ``nominal`` for the first frame
    (``t_previous`` None)."""
    if t_previous is None:
        return float(nominal)
    return max(0.0, round(float(t) - float(t_previous), TIME_DECIMALS))


@runtime_checkable
class PoseSource(Protocol):
    """Anything that says where the robot was when a frame was taken (:mod:`planning.odometry`:
    dead reckoning, wheel and visual odometry; the Pi's pose log)."""

    def pose(self, frame: StereoFrame, stereo: StereoOutput | None = None) -> np.ndarray:
        """(3,) float64 (x, y, yaw) of the robot frame when ``frame``'s left image was taken:
        world (or start) frame, REP-103, m and rad. stereo: the stack's output for the frame
        (its rectified images and depth; None without perception), for sources that see."""
        ...


class DeadReckoning:
    """A pose source for a robot without odometry: the start pose advanced by the commands
    sent through it.

    It is a :class:`planning.drive.Drive` in front of ``drive``: commands and stops pass on to
    it (None: nothing is driven; the commands are only remembered, as the simulator's agent
    sends its own). :meth:`pose` advances the pose by the last command sent, held since the
    previous frame (:func:`frame_interval`), along the arc of the distance and turn it drove
    (a robot that was never commanded stays at ``start``). With ``limits`` the velocity runs
    from the one the previous interval ended at toward the command at the drive's
    ``max_accel`` and ``max_alpha`` (a trapezoidal profile, as motor controllers and the
    simulated AGV ramp it), else it jumps to the command at once. start: (x, y, yaw), m and rad.
    """

    def __init__(self, drive: Drive | None = None,
                 start: tuple[float, float, float] = (0.0, 0.0, 0.0), *,
                 limits: DriveLimits | None = None) -> None:
        self.drive = drive
        self.limits = limits
        self._pose = np.array(start, np.float64)
        self._command = (0.0, 0.0)
        self._velocity = (0.0, 0.0)  # where the previous interval's profile ended
        self._t: float | None = None

    def command(self, v: float, omega: float) -> None:
        """Send (v, ω) (m/s, rad/s) to the drive and remember it."""
        if self.drive is not None:
            self.drive.command(v, omega)
        self._command = (float(v), float(omega))

    def stop(self) -> None:
        """Stop the drive."""
        if self.drive is not None:
            self.drive.stop()
        self._command = (0.0, 0.0)

    def pose(self, frame: StereoFrame, stereo: StereoOutput | None = None) -> np.ndarray:
        dt = frame_interval(frame.t_left, self._t, 0.0)
        self._t = frame.t_left
        if dt <= 0:
            return self._pose.copy()
        lim = self.limits
        rates = (math.inf, math.inf) if lim is None else (lim.max_accel, lim.max_alpha)
        (ds, v), (dyaw, w) = (ramp(start, target, rate, dt) for start, target, rate in
                              zip(self._velocity, self._command, rates, strict=True))
        self._velocity = (v, w)
        if ds or dyaw:
            self._pose = arc_step(self._pose, ds, dyaw)
        return self._pose.copy()


def ramp(start: float, target: float, rate: float, dt: float) -> tuple[float, float]:
    """(integral over dt, final value) of a quantity going from ``start`` toward ``target`` at
    ``rate`` per second for ``dt`` s, then holding: a trapezoidal velocity profile (an infinite
    rate jumps to the target at once)."""
    step = target - start
    if abs(step) <= rate * dt:  # reached within the interval
        t, end = abs(step) / rate, target
    else:
        t, end = dt, start + math.copysign(rate * dt, step)
    return (start + end) / 2 * t + end * (dt - t), end


def nearest_obstacle(obstacles_xy: np.ndarray) -> float:
    """Smallest horizontal distance from the robot's origin of the obstacle points (K, 2)
    (robot-frame x, y, m: :func:`planning.safety.obstacle_xy`); inf when there are none."""
    if not len(obstacles_xy):
        return math.inf
    return float(np.hypot(obstacles_xy[:, 0], obstacles_xy[:, 1]).min())


def path_heading(pose: np.ndarray, path_xy: np.ndarray, distance: float) -> float:
    """Direction of the point ``distance`` m along the path (from its start), relative to the
    robot's heading, rad; nan for an empty path."""
    if len(path_xy) == 0:
        return math.nan
    seg = np.hypot(*np.diff(path_xy, axis=0).T) if len(path_xy) > 1 else np.zeros(0)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    target = np.array([np.interp(distance, cum, path_xy[:, 0]),
                       np.interp(distance, cum, path_xy[:, 1])])
    dx, dy = target - np.asarray(pose[:2], float)
    if math.hypot(dx, dy) < 1e-9:
        return 0.0
    return float(math.remainder(math.atan2(dy, dx) - float(pose[2]), math.tau))


@dataclass(frozen=True)
class StackStep:
    """What the stack did with one frame.

    index: the frame's index (the number of earlier steps when there is no frame).
    t: the frame's time, s; dt: seconds since the previous frame (:func:`frame_interval`).
    pose: (3,) float64 (x, y, yaw) of the robot the step used, world frame (REP-103), m and
        rad, before the command.
    stereo: the stereo stack's output (None without perception).
    occupancy: the navigator's map after this step (the fixed map without perception).
    plan: the navigator's answer; command: the follower's (v, ω) and status.
    T_world_cam: (4, 4) float64 pose in the world of the rectified left camera (OpenCV axes),
        the frame of ``stereo.cloud``; None without perception.
    nearest_obstacle: horizontal distance from the robot's origin to the nearest point of the
        cloud between the floor and the robot's height (the map's band), m; inf when none.
    heading: direction of the planned path ``lookahead`` m ahead, relative to the robot's
        heading, rad (positive = to the left); nan without a path.
    replans: the navigator's searches so far.
    speed_scale: the fraction of the top speed the follower was allowed (near unknown space).
    safety: the safety layer's verdict on the follower's command (:mod:`planning.safety`).
    recovery: the recovery behaviour that commanded the drive this step ("" for none; the
        command's status is then ``"recovery: <behaviour>"``); recoveries: attempts so far per
        behaviour; safety_stops: steps the safety layer stopped the robot so far; evasions:
        steps so far the robot drove out of a mover's way (``navigator.movers.evade``);
        provisional_steps: steps so far on a provisional plan (``look_closer_range``); gave_up: why
        the robot stopped for good ("" while it is still trying).
    timings: seconds per stage (:data:`STAGES`, those that ran) and "total" (the whole step).
    """

    index: int
    t: float
    dt: float
    pose: np.ndarray
    stereo: StereoOutput | None
    occupancy: OccupancyMap
    plan: Plan
    command: Command
    T_world_cam: np.ndarray | None
    nearest_obstacle: float
    heading: float
    replans: int
    speed_scale: float
    safety: SafetyVerdict
    recovery: str
    recoveries: dict[str, int]
    safety_stops: int
    evasions: int
    provisional_steps: int
    gave_up: str
    timings: dict[str, float]

    def __str__(self) -> str:
        heading = "none" if math.isnan(self.heading) else f"{math.degrees(self.heading):+6.1f}°"
        nearest = ("none" if math.isinf(self.nearest_obstacle)
                   else f"{self.nearest_obstacle:5.2f} m")
        why = f" ({self.plan.reason})" if self.plan.replanned else ""
        if self.safety.stop:
            why += f", safety: {self.safety.reason}"
        return (f"frame {self.index:5d}  nearest obstacle {nearest}  heading {heading}  "
                f"plan {self.plan.status}{why}  v {self.command.v:+.2f} m/s  "
                f"ω {self.command.omega:+.2f} rad/s  {self.command.status}  "
                f"{self.timings['total'] * 1e3:.0f} ms")


class NavigationStack:
    """Pipeline → map → plan → follow, one :meth:`step` per frame (see the module docstring).

    pipeline: the stereo stack, or None for no perception (the navigator's map, filled by the
    caller, stays as it is). navigator: map and planner, on the grid of the poses' frame.
    follower: pure pursuit with the drive's limits. goal_xy: (2,) goal in that frame, m.
    T_robot_rect: (4, 4) pose of the rectified left camera in the robot frame (with a pipeline).
    frame_period: the nominal seconds between frames, the first frame's ``dt``.

    Before the follower, the robot turns its cameras toward an unseen flank its path will pass
    (:meth:`planning.navigator.Navigator.flank_ahead`, command status "looking"); after it, the
    map's check of the footprint's sweep (``navigator.sweep_horizon``) and the safety layer
    (with perception) may stop the command, and the recovery behaviours
    (:mod:`planning.recovery`, ``navigator.config.recovery``) take over the drive when the robot
    is stuck; once they are exhausted the robot stays stopped. Before all of these, a tracked
    mover about to reach the robot (``navigator.movers.evade``) makes it drive out of the way
    (command status "evading"; a recovery under way is dropped).
    """

    def __init__(self, pipeline: StereoPipeline | None, navigator: Navigator,
                 follower: PurePursuit, goal_xy: np.ndarray, *,
                 T_robot_rect: np.ndarray | None, frame_period: float) -> None:
        if pipeline is not None and T_robot_rect is None:
            raise ValueError("a stack with a pipeline needs the camera's T_robot_rect")
        self.pipeline = pipeline
        self.navigator = navigator
        self.follower = follower
        self.goal_xy = np.asarray(goal_xy, np.float64)
        self.T_robot_rect = None if T_robot_rect is None else np.asarray(T_robot_rect,
                                                                         np.float64)
        self.frame_period = float(frame_period)
        self._fixed_map = navigator.occupancy() if pipeline is None else None
        recovery = navigator.config.recovery
        if pipeline is None:  # a fixed (true) map is never forgotten
            recovery = recovery.model_copy(update={"behaviours": tuple(
                b for b in recovery.behaviours if b != "clear")})
        view = (math.pi, 0.0)
        if pipeline is not None:
            w, _ = pipeline.calibration.image_size
            fx = float(pipeline.calibration.P1[0, 0])
            view = (math.atan2(w / 2, fx), navigator.config.occupancy.min_depth)
        self.recoveries = Recoveries(recovery, navigator,
                                     navigator.config.inflation.turning_radius, view)
        self.safety_stops = 0
        self.evasions = 0
        self.provisional_steps = 0
        self._looked: set[tuple[int, int]] = set()
        self._t: float | None = None
        self._steps = 0

    # BLAS on one thread: the step's matrix products are (N, 3) by (3, 3), which OpenBLAS's
    # workers do not speed up, and after each one they spin for about 0.1 s on the other core,
    # which the matcher's threads then share (a 640x480 step took 101 ms instead of 78 on 2 cores)
    @threadpool_limits.wrap(limits=1, user_api="blas")
    def step(self, frame: StereoFrame | None, pose: np.ndarray | PoseSource, *,
             t: float | None = None) -> StackStep:
        """One frame. frame: the stereo pair (None without perception); pose: (x, y, yaw) of the
        robot when it was taken, m and rad, or a :class:`PoseSource` asked for it once the
        stereo stack has run (it gets the frame's :class:`StereoOutput`; stage "pose"); t: its
        time, s (default ``frame.t_left``; needed without a frame)."""
        t0 = time.perf_counter()
        if t is None:
            if frame is None:
                raise ValueError("a step without a frame needs its time t")
            t = frame.t_left
        dt = frame_interval(t, self._t, self.frame_period)
        self._t = float(t)
        source = pose if isinstance(pose, PoseSource) else None
        nav = self.navigator
        timings: dict[str, float] = {}
        stereo = T_world_cam = None
        nearest = math.inf
        obstacles_xy = None
        if self.pipeline is not None:
            if frame is None:
                raise ValueError("a stack with a pipeline needs a frame at every step")
            stereo = self.pipeline.process(frame.left, frame.right)
            timings.update((k, stereo.timings[k]) for k in ("rectify", "match", "reproject"))
        t1 = time.perf_counter()
        pose = np.asarray(pose if source is None else source.pose(frame, stereo), np.float64)
        timings["pose"] = time.perf_counter() - t1
        if self.pipeline is None:
            occupancy = self._fixed_map
        else:
            t1 = time.perf_counter()
            points = stereo.cloud.points
            T_world_cam = pose_matrix(pose) @ self.T_robot_rect
            K = self.pipeline.calibration.P1[:, :3]
            # the map's fusion and the frame's obstacle points in the robot frame (what the
            # safety layer checks) share no state: side by side on two cores
            _, obstacles_xy = both(
                lambda: nav.update(points, T_world_cam=T_world_cam, pose=pose, t=t,
                                   depth=stereo.depth, K=K),
                lambda: self._obstacles_xy(points, stereo.depth, K))
            occupancy = nav.occupancy()
            nearest = nearest_obstacle(obstacles_xy)
            timings["occupancy"] = time.perf_counter() - t1
        t2 = time.perf_counter()
        plan = nav.plan(pose, self.goal_xy)
        self.provisional_steps += plan.status == "provisional"
        t3 = time.perf_counter()
        command, scale, safety, recovery = self._drive(pose, plan, dt, t, stereo, obstacles_xy)
        t4 = time.perf_counter()
        timings["plan"], timings["follow"] = t3 - t2, t4 - t3
        heading = path_heading(pose, plan.path_xy, self.follower.config.lookahead)
        index = frame.index if frame is not None else self._steps
        self._steps += 1
        timings["total"] = time.perf_counter() - t0
        rec = self.recoveries
        return StackStep(index=index, t=float(t), dt=dt, pose=pose, stereo=stereo,
                         occupancy=occupancy, plan=plan, command=command,
                         T_world_cam=T_world_cam, nearest_obstacle=nearest, heading=heading,
                         replans=nav.replans, speed_scale=scale, safety=safety,
                         recovery=recovery, recoveries=rec.counts(),
                         safety_stops=self.safety_stops, evasions=self.evasions,
                         provisional_steps=self.provisional_steps, gave_up=rec.gave_up,
                         timings=timings)

    def _obstacles_xy(self, points: np.ndarray, depth: np.ndarray, K: np.ndarray
                      ) -> np.ndarray:
        """(K, 2) robot-frame x, y (m) of the frame's points between the floor and the robot's
        height (:func:`planning.safety.obstacle_xy`, the map's band): of its cloud
        (``points``, rectified camera frame) and, with ``safety.min_depth``, of the depth
        image's pixels nearer than the map fuses (``depth``, z-depth, m; K its camera matrix).
        What the safety layer checks."""
        cfg = self.navigator.config
        points_robot = transform_points(self.T_robot_rect, points)
        near = cfg.safety.min_depth
        if near is not None:
            near_cam = points_from_depth(depth, K, (near, cfg.occupancy.min_depth))
            points_robot = np.vstack([points_robot, transform_points(self.T_robot_rect, near_cam)])
        return obstacle_xy(points_robot, (cfg.occupancy.floor_height, cfg.occupancy.robot_height))

    def _look(self, pose: np.ndarray, plan: Plan, dt: float) -> Command | None:
        """Turn the cameras toward the unseen flank the path will pass (once per flank) while
        it is out of view and far enough to be measured; None when there is nothing to look at.
        """
        nav = self.navigator
        if self.pipeline is None or not plan.ok:
            return None
        target = nav.flank_ahead(pose, plan.path_xy)
        if target is None:
            return None
        key = tuple(int(v) for v in nav.grid.world_to_cell(target))
        if key in self._looked:
            return None
        cam = (pose_matrix(pose) @ self.T_robot_rect)[:2, 3]
        dx, dy = target - cam
        bearing = math.remainder(math.atan2(dy, dx) - float(pose[2]), math.tau)
        if (abs(bearing) <= LOOK_FRACTION * self.recoveries.view[0]
                or math.hypot(dx, dy) < nav.config.occupancy.min_depth):
            self._looked.add(key)  # in view now (or too near to be seen): mapped if visible
            return None
        follower = self.follower
        omega = max(-follower.limits.max_omega,
                    min(follower.limits.max_omega, follower.config.heading_gain * bearing))
        horizon = nav.config.sweep_horizon
        if horizon > 0 and nav.sweep_blocked(pose, 0.0, omega, horizon):
            self._looked.add(key)  # no room to turn toward it here
            return None
        return follower.limit(0.0, omega, dt, "looking")

    def _evade(self, pose: np.ndarray, t: float, dt: float, stereo: StereoOutput | None,
               obstacles_xy: np.ndarray | None) -> Command | None:
        """The command that drives the robot out of a tracked mover's way when one would reach
        it within ``movers.evade`` s (:func:`planning.movers.evasive_command`, among the
        commands that neither the map's sweep check nor the safety layer would stop), or None
        when none threatens."""
        nav = self.navigator
        cfg = nav.config
        horizon = cfg.movers.evade
        if horizon <= 0 or nav.movers is None:
            return None
        discs = nav.movers.discs(t)
        reach = cfg.inflation.turning_radius
        if not discs or time_to_contact(discs, pose[:2], reach, horizon) > horizon:
            return None
        lim = self.follower.limits
        sweep = cfg.sweep_horizon

        def blocked(ev: Evasion) -> bool:
            if ev.turn:  # a turn in place, then a drive where the cameras do not look yet:
                # only the map can judge it (the safety layer does once the robot faces it)
                _, spin = ev.command(lim.max_omega)
                return sweep > 0 and (nav.sweep_blocked(pose, 0.0, spin, ev.turn / spin)
                                      or nav.sweep_blocked(ev.turned(pose), ev.v, ev.omega, sweep))
            v, omega = ev.v, ev.omega
            if sweep > 0 and nav.sweep_blocked(pose, v, omega, sweep):
                return True
            if v < 0 and not self.recoveries.clear_behind(pose, -v * horizon):
                return True
            return v > 0 and stereo is not None and self._safety(v, omega, stereo,
                                                                 obstacles_xy, dt).stop

        v, omega = evasive_command(discs, pose, self.goal_xy, reach=reach, horizon=horizon,
                                   max_v=lim.max_v, max_omega=lim.max_omega, blocked=blocked,
                                   max_turn=cfg.movers.evade_turn)
        self.evasions += 1
        self.recoveries.cancel(t)
        nav.forget_path()
        return self.follower.limit(v, omega, dt, "evading")

    def _safety(self, v: float, omega: float, stereo: StereoOutput,
                obstacles_xy: np.ndarray, dt: float) -> SafetyVerdict:
        """The safety layer's verdict on (v, ω) for this frame (:func:`planning.safety.check`)."""
        cfg = self.navigator.config
        band = cfg.occupancy
        return safety_check(
            v, omega, obstacles_xy=obstacles_xy, disparity=stereo.disparity,
            P_rect=self.pipeline.calibration.P1, T_robot_rect=self.T_robot_rect,
            radius=cfg.inflation.inscribed_radius, min_depth=band.min_depth,
            columns=self.pipeline.matcher.config.matchable_range(stereo.disparity.shape[1]),
            limits=self.follower.limits, dt=dt, config=cfg.safety)

    def _drive(self, pose: np.ndarray, plan: Plan, dt: float, t: float,
               stereo: StereoOutput | None, obstacles_xy: np.ndarray | None
               ) -> tuple[Command, float, SafetyVerdict, str]:
        """The command of this step: a recovery's while one is under way, else the follower's
        unless the safety layer stops it; a stop once the recoveries gave up. Returns (command,
        speed scale, safety verdict, recovery behaviour or "")."""
        follower, rec = self.follower, self.recoveries
        evasive = self._evade(pose, t, dt, stereo, obstacles_xy)
        if evasive is not None:
            return evasive, 1.0, GO, ""
        if rec.gave_up:
            return follower.limit(0.0, 0.0, dt, "gave up"), 1.0, GO, ""
        vw = rec.command(pose, t)
        cfg = self.navigator.config
        if vw is not None and cfg.sweep_horizon > 0 and self.navigator.sweep_blocked(
                pose, *vw, cfg.sweep_horizon):
            rec.cancel(t)  # a turn or a reverse into something beside or behind: the next one
            vw = None
        if vw is not None:
            return follower.limit(*vw, dt, f"recovery: {rec.active}"), 1.0, GO, rec.active
        look = self._look(pose, plan, dt)
        if look is not None:
            return look, 1.0, GO, ""
        before = follower.velocity
        scale = self.navigator.speed_limit(pose, plan.path_xy)
        command = follower.command(pose, plan.path_xy, dt, speed_scale=scale)
        if command.status == "reached":
            return command, scale, GO, ""
        safety = GO
        if cfg.sweep_horizon > 0 and self.navigator.sweep_blocked(
                pose, command.v, command.omega, cfg.sweep_horizon):
            safety = SafetyVerdict(True, "map sweep", 0, math.nan, 0.0)
        elif stereo is not None:
            safety = self._safety(command.v, command.omega, stereo, obstacles_xy, dt)
        if safety.stop:
            self.safety_stops += 1
            if len(safety.blind_xy):
                c, s = math.cos(pose[2]), math.sin(pose[2])
                self.navigator.mark_occupied(
                    pose[:2] + safety.blind_xy @ np.array([[c, s], [-s, c]]))
            follower.restore(before)
            command = follower.limit(0.0, 0.0, dt, f"safety stop: {safety.reason}",
                                     command.distance_to_goal)
        trigger = rec.watch(plan, command.distance_to_goal, t, safety_stop=safety.stop)
        if not trigger:
            return command, scale, safety, ""
        follower.restore(before)
        if rec.begin(trigger, pose, t):
            vw = rec.command(pose, t)
            if vw is not None:
                return (follower.limit(*vw, dt, f"recovery: {rec.active}"), scale, safety,
                        rec.active)
        status = "gave up" if rec.gave_up else command.status
        return follower.limit(0.0, 0.0, dt, status), scale, safety, ""


def build_stack(grid: GridSpec, goal_xy: np.ndarray | tuple[float, float], *,
                limits: DriveLimits, frame_period: float, navigator: NavigatorConfig,
                follower: FollowerConfig | None = None,
                calibration: StereoCalibration | None = None,
                matcher: MatcherConfig | None = None, mount: CameraMount | None = None,
                known_occupied: np.ndarray | None = None) -> NavigationStack:
    """The stack every shell runs, from settings.

    grid: the map, in the frame of the poses and the goal (world in simulation, the start pose
    on the Pi); goal_xy: m. limits: the drive's. frame_period: the nominal seconds between
    frames. navigator, follower: planning settings (follower default: FollowerConfig()).
    With perception: calibration (what the stack believes), matcher (default MatcherConfig())
    and mount (where the left camera sits); the point cloud keeps the depths the map fuses
    (``navigator.occupancy`` min_depth..max_depth). Without (the oracle): known_occupied,
    (rows, cols) bool on ``grid``, becomes the fixed map (log-odds at their bounds), never
    approached to look closer.
    """
    if calibration is not None:  # the map's depth-error model needs the rig's f·B
        navigator = navigator.model_copy(
            update={"occupancy": for_rig(navigator.occupancy, calibration)})
    else:  # a known map is exact: nothing to look at closer
        navigator = navigator.model_copy(update={"look_closer_range": 0.0})
    nav = Navigator(grid, navigator)
    pursuit = PurePursuit(limits, follower)
    if calibration is None:
        if known_occupied is None:
            raise ValueError("build_stack needs a calibration and mount, or a known map")
        occ = navigator.occupancy
        nav.map.log_odds[:] = np.where(known_occupied, occ.log_odds_max, occ.log_odds_min)
        nav.invalidate()
        return NavigationStack(None, nav, pursuit, goal_xy, T_robot_rect=None,
                               frame_period=frame_period)
    if mount is None:
        raise ValueError("a stack with perception needs the camera's mount")
    occ = navigator.occupancy
    pipeline = StereoPipeline(calibration, matcher, z_range=(occ.min_depth, occ.max_depth))
    return NavigationStack(pipeline, nav, pursuit, goal_xy,
                           T_robot_rect=mount.T_robot_rect(calibration.R1),
                           frame_period=frame_period)
