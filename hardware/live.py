"""The live loop: stereo frames from any source in, (v, ω) to any drive out.

A thin shell over :class:`planning.stack.NavigationStack`, the loop the simulator's agents run
(built by the same :func:`planning.stack.build_stack`): per frame the pose source says where
the robot was, the stack runs stereo, mapping, planning and following, and the command goes to
the drive if there is one. The Pi has no wheel odometry, so by default the pose is dead-reckoned
from the commands actually sent (:class:`planning.stack.DeadReckoning`; with no drive the robot
stays at its start pose and the loop only observes); ``live.pose`` may choose wheel odometry
(encoders, :mod:`hardware.encoders`) or visual odometry on the stack's own stereo output
(:mod:`planning.odometry`, the simulator's code). Poses, the goal and the map are in the
start frame (REP-103: the robot's frame at the first frame) unless another grid is given. The
same loop runs on :class:`hardware.picamera.PiStereoSource`, :class:`hardware.replay
.FolderSource` or the simulator's rig, with :class:`hardware.motors.GpioDrive` or any other
Drive.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

import numpy as np

from hardware.camera_config import LiveConfig
from planning.drive import Drive, DriveLimits
from planning.grid import GridSpec
from planning.odometry import make_pose_source
from planning.stack import DeadReckoning, PoseSource, StackStep, build_stack
from stereo.frame import FrameSource, StereoFrame
from stereo.matcher_config import MatcherConfig
from stereo.stereo_calibration import StereoCalibration


def live_grid(cfg: LiveConfig) -> GridSpec:
    """The map of ``cfg.map_bounds``, else the map around the start pose (see
    :class:`LiveConfig`) shifted by half a cell so that the start (0, 0) is a cell centre: a
    path straight ahead then heads exactly 0."""
    if cfg.map_bounds is not None:
        x0, x1, y0, y1 = cfg.map_bounds
        return GridSpec.covering((x0, x1), (y0, y1), cfg.map_resolution)
    e, h = cfg.map_extent, cfg.map_resolution / 2
    return GridSpec.covering((-1.0 - h, e + h), (-e / 2 - h, e / 2 + h), cfg.map_resolution)


class LiveLoop:
    """One robot's stack with a pose source and (optionally) a drive.

    calibration: what the stack believes; cfg: the mount, map and agent settings;
    goal_xy: the goal in the poses' frame, m; frame_period: the nominal seconds between frames
    (1/fps; the first frame's interval). matcher: an explicit override of ``cfg.matcher``
    (:meth:`planning.settings.AgentConfig.resolve`, as a scenario's agent); limits: the
    drive's (default DriveLimits()); drive: None to observe
    only; pose_source: where the robot was at each frame (default: ``cfg.pose``'s source, dead
    reckoning from the commands sent to ``drive`` unless it says otherwise); encoders: the
    wheels' (left, right) tick counts now, and wheel_base (m), for wheel odometry; grid: the
    map (default :func:`live_grid`, around the start).
    """

    def __init__(self, calibration: StereoCalibration, cfg: LiveConfig,
                 goal_xy: tuple[float, float] | np.ndarray, *, frame_period: float,
                 matcher: MatcherConfig | None = None, limits: DriveLimits | None = None,
                 drive: Drive | None = None, pose_source: PoseSource | None = None,
                 grid: GridSpec | None = None,
                 encoders: Callable[[], Sequence[int]] | None = None,
                 wheel_base: float | None = None) -> None:
        self.cfg = cfg
        self.agent = cfg.resolve(matcher=matcher)
        self.stack = build_stack(
            live_grid(cfg) if grid is None else grid, goal_xy,
            limits=limits or DriveLimits(), frame_period=frame_period,
            navigator=self.agent.navigator, follower=self.agent.follower,
            calibration=calibration, matcher=self.agent.matcher, mount=cfg.camera)
        if pose_source is None:
            commands = DeadReckoning(drive, limits=self.stack.follower.limits)
            drive = commands if drive is not None else None
            pose_source = make_pose_source(
                cfg.pose, commands=commands, read_ticks=encoders, wheel_base=wheel_base,
                calibration_P1=calibration.P1, T_robot_rect=self.stack.T_robot_rect)
        self.pose_source = pose_source
        self.drive = drive

    def step(self, frame: StereoFrame) -> StackStep:
        """Run the stack on one frame and send its command to the drive."""
        step = self.stack.step(frame, self.pose_source)
        if self.drive is not None:
            self.drive.command(step.command.v, step.command.omega)
        return step


def run_live(source: FrameSource, loop: LiveLoop, *, max_frames: int | None = None,
             ) -> Iterator[StackStep]:
    """Step ``loop`` on each frame of ``source`` until it ends, ``max_frames`` were processed
    or the goal is reached. The drive is stopped when the iteration ends, however it ends
    (exhausted source, an exception, or the caller closing the generator)."""
    try:
        for n, frame in enumerate(source):
            step = loop.step(frame)
            yield step
            if step.command.status == "reached" or (max_frames is not None
                                                    and n + 1 >= max_frames):
                return
    finally:
        if loop.drive is not None:
            loop.drive.stop()
