"""``stereonav pi``: capture, pairing and live runs on Raspberry Pi cameras (``hardware``)."""

from __future__ import annotations

import argparse
import contextlib
import sys

from stereo.cli.common import float_pair, format_table, positive_float, positive_int

FAKE_PRESS_INTERVAL_S = 0.3


def register(sub: argparse._SubParsersAction) -> None:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--config", metavar="PI.yaml",
                        help="rig configuration (cameras, button, motors); see "
                             "hardware/example-pi.yaml (default: its built-in values)")
    common.add_argument("--role", choices=("stereo", "left", "right"),
                        help="override the config's role: both cameras on this Pi, or this Pi's "
                             "camera of a two-Pi rig")
    common.add_argument("--fake", action="store_true",
                        help="use the fake camera and mock GPIO pins (the button presses "
                             "itself): try the tools without a Pi")
    common.add_argument("--fake-from", metavar="DIR",
                        help="the fake cameras (implies --fake) show the frames of a folder the "
                             "simulator wrote: DIR/left/ and DIR/right/ with the same names "
                             "(stereonav calib-session: a view per button press; stereonav "
                             "render or episode --frames: frame k of the sensor clock)")

    pi = sub.add_parser("pi",
                        description="Capture tools and the live stack on Raspberry Pi cameras "
                                    "(picamera2 from Raspberry Pi OS; see the README section "
                                    "'Swapping in Pi cameras').")
    pisub = pi.add_subparsers(dest="pi_command", metavar="PI_COMMAND", required=True)

    p = pisub.add_parser("stream", parents=[common], help="record MJPEG streams as numbered JPEGs",
                         description="Record each camera's MJPEG stream into OUT/<side>/ "
                                     "(numbered JPEGs, index.jsonl, stream.json) until --seconds "
                                     "have passed, the button is pressed again, or Ctrl-C "
                                     "(with --fake-from: the folder's frames, by default all).")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (new)")
    p.add_argument("--seconds", type=positive_float, metavar="S", help="recording length")
    p.add_argument("--wait-button", action="store_true",
                   help="start on a button press, stop on the next (starts two Pis together)")
    p.set_defaults(func=run_stream)

    p = pisub.add_parser("calib", parents=[common], help="calibration stills, one per press",
                         description="Save one image per camera for each button press as "
                                     "OUT/<side>/NNNN.png (never overwriting), saying whether "
                                     "the chessboard (INNER corners from the config) is visible.")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--count", type=positive_int, metavar="N",
                   help="stop after N views (default: Ctrl-C; with --fake-from: every view of "
                        "the folder)")
    p.set_defaults(func=run_calib)

    p = pisub.add_parser("pair", help="pair the recordings of a two-Pi rig",
                         description="Match the frames of two recordings by time (relative to "
                                     "the button press that started both) and copy the pairs to "
                                     "OUT/left/ and OUT/right/ with OUT/index.jsonl; lists the "
                                     "frames that have no partner.")
    p.add_argument("left", metavar="LEFT_DIR", help="the left camera's recording")
    p.add_argument("right", metavar="RIGHT_DIR", help="the right camera's recording")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (new)")
    p.add_argument("--tolerance", type=positive_float, metavar="S",
                   help="largest time difference of a pair, s (default: half a frame period)")
    p.set_defaults(func=run_pair)

    p = pisub.add_parser("live", parents=[common], help="run depth + planning on the cameras",
                         description="Run the stereo stack and the planner on camera frames "
                                     "(or a recorded folder), printing the distance to the "
                                     "nearest obstacle and the planned heading per frame; "
                                     "--motors drives the robot.")
    p.add_argument("--calib", required=True, metavar="YAML", help="stereo calibration file")
    p.add_argument("--matcher", metavar="YAML",
                   help="matcher configuration (MatcherConfig) instead of live.matcher")
    p.add_argument("--goal", type=float_pair, default=(3.0, 0.0), metavar="X,Y",
                   help="goal in the start frame of the robot, m (x forward, y left; 3,0)")
    p.add_argument("--replay", metavar="DIR",
                   help="read a recorded folder (DIR/left, DIR/right) instead of the cameras")
    p.add_argument("--frames", type=positive_int, metavar="N", help="stop after N frames")
    p.add_argument("--poses", metavar="JSONL",
                   help="where the robot was at each frame (index, x, y, yaw per line: motion "
                        "capture, or a simulated drive's poses.jsonl) instead of dead reckoning "
                        "from the commands; with live.map_bounds the map is in that frame")
    p.add_argument("--log", metavar="JSONL",
                   help="write each frame's pose and command (index, t, x, y, yaw, v, omega, "
                        "status, nearest) to this file (new), complete when the run ends")
    p.add_argument("--motors", action="store_true", help="drive the motors (config: motors)")
    p.set_defaults(func=run_live)


# -- shared set-up ---------------------------------------------------------------------------
def _config(args):
    from hardware.camera_config import PiConfig, load_pi_config
    from stereo.config import parse_config

    cfg = load_pi_config(args.config)
    if args.role and args.role != cfg.role:
        source = f"{args.config or 'defaults'} with --role {args.role}"
        cfg = parse_config(PiConfig, {**cfg.model_dump(), "role": args.role}, source)
    return cfg


class _Rig:
    """Camera backend and pin factory: the real ones, or fakes with ``--fake``; with
    ``--fake-from`` the fakes show a simulated folder (``frames``; :mod:`hardware.fake_folder`),
    a view per button press when ``per_press``."""

    def __init__(self, args, cfg, scene=None, *, per_press: bool = False) -> None:
        self.fake = args.fake or getattr(args, "fake_from", None) is not None
        self.backend = None
        self.pins = None
        self.stop = None
        self.frames = None
        self.devices = []
        if self.fake:
            import threading

            from gpiozero.pins.mock import MockFactory, MockPWMPin

            from hardware.fakes import FakeBackend

            if getattr(args, "fake_from", None) is not None:
                self._open_folder(args, cfg, per_press)
            else:
                self.backend = FakeBackend(cameras=2, scene=scene)
            self.pins = MockFactory(pin_class=MockPWMPin)
            self.stop = threading.Event()

    def _open_folder(self, args, cfg, per_press: bool) -> None:
        from hardware.fake_folder import FolderBackend, FolderFrames

        self.frames = FolderFrames.open(args.fake_from)
        cams = cfg.cameras()
        where = args.config or "the default config"
        for side, cam in cams.items():
            self.frames.check_size(cam.size, f"{side}.size of {where}")
        self.backend = FolderBackend(self.frames, {s: c.camera for s, c in cams.items()},
                                     per_press=per_press)

    def button(self, cfg):
        from hardware.capture import open_button

        button = open_button(cfg.button_pin, cfg.button_bounce_s, self.pins)
        self.devices.append(button)
        if self.fake:
            from hardware.fakes import press_repeatedly

            press_repeatedly(button, FAKE_PRESS_INTERVAL_S, self.stop,
                             before=self.backend.press if self.frames is not None else None)
        return button

    def close(self) -> None:
        if self.stop is not None:
            self.stop.set()
        for device in self.devices:
            device.close()


def _print(text: str = "") -> None:
    print(text, flush=True)


# -- stream ----------------------------------------------------------------------------------
def run_stream(args) -> int:
    import threading
    import time
    from pathlib import Path

    from hardware.capture import ButtonPresses, record_stream
    from hardware.picamera import open_cameras
    from hardware.recording import ensure_new_recording
    from stereo.outputs import check_outputs, folder_output

    check_outputs([folder_output("--out", args.out, reuse=True)])  # its recordings: below
    cfg = _config(args)
    rig = _Rig(args, cfg)
    seconds = args.seconds
    if rig.frames is not None:  # the folder's frames, and no more than it has
        fps = next(iter(cfg.cameras().values())).fps
        seconds = seconds or len(rig.frames) / fps
        rig.frames.require(round(seconds * fps), f"--seconds {seconds:g} at {fps:g} fps")
    with contextlib.ExitStack() as stack:
        stack.callback(rig.close)
        cameras = open_cameras(cfg.cameras(), backend=rig.backend)
        for cam in cameras.values():
            stack.callback(cam.close)
        for side in cameras:  # refuse a used folder now, not after the button press
            ensure_new_recording(Path(args.out) / side)
        stop = threading.Event()
        start_ns = None
        if args.wait_button:
            presses = iter(ButtonPresses(rig.button(cfg)))
            _print(f"waiting for the button on GPIO{cfg.button_pin} "
                   "(press again to stop)...")
            start_ns = next(presses)
            threading.Thread(target=lambda: (next(presses, None), stop.set()),
                             daemon=True).start()
        if rig.frames is not None:  # the simulated world starts with the recording
            start_ns = start_ns or time.monotonic_ns()
            rig.backend.world_start_ns = start_ns
        _print(f"recording {', '.join(cameras)} to {args.out}"
               + (f" for {seconds:g} s" if seconds else "") + " (Ctrl-C stops)")
        stats = record_stream(cameras, args.out, seconds=seconds, start_ns=start_ns,
                              stop=stop)
    rows = [(side, s.frames, s.seconds, s.fps, s.dropped, s.corrupt + s.truncated)
            for side, s in stats.items()]
    _print(format_table(["camera", "frames", "seconds", "fps", "dropped", "corrupt"], rows))
    if cfg.role == "stereo":
        _print(f"pair with: stereonav pi pair {args.out}/left {args.out}/right --out PAIRED")
    return 0


# -- calibration stills ----------------------------------------------------------------------
def run_calib(args) -> int:
    from hardware.capture import (
        ButtonPresses,
        StillsWriter,
        camera_grabber,
        capture_stills,
        stereo_grabber,
    )
    from hardware.picamera import PiStereoSource, open_cameras
    from stereo.outputs import check_outputs, folder_output

    check_outputs([folder_output("--out", args.out, reuse=True)])  # stills never overwrite
    cfg = _config(args)
    scene = None
    if args.fake:
        from hardware.fakes import chessboard_image

        def scene(camera, k, size):
            return chessboard_image(size, cfg.chessboard)

    rig = _Rig(args, cfg, scene, per_press=True)
    count = args.count
    if rig.frames is not None:  # one view of the folder per press, and no more than it has
        count = count or len(rig.frames)
        rig.frames.require(count, "--count")
    results = []
    with contextlib.ExitStack() as stack:
        stack.callback(rig.close)
        cameras = open_cameras(cfg.cameras(), backend=rig.backend)
        for cam in cameras.values():
            stack.callback(cam.close)
        stereo = None
        if cfg.role == "stereo":
            stereo = PiStereoSource(cameras["left"], cameras["right"], cfg.tolerance_s())
            grab = stereo_grabber(stereo)
        else:
            grab = camera_grabber(cfg.role, cameras[cfg.role])
        writer = StillsWriter(args.out, cameras, cfg.chessboard)
        presses = ButtonPresses(rig.button(cfg), limit=count)
        cols, rows = cfg.chessboard
        _print(f"press the button on GPIO{cfg.button_pin} for each view of the {cols}x{rows} "
               f"(inner corners) chessboard; Ctrl-C to finish")
        try:
            for result in capture_stills(grab, writer, presses):
                results.append(result)
                _print(str(result))
        except KeyboardInterrupt:
            pass
        if stereo is not None and results:
            _print(f"stereo cameras: {stereo.report()}")
    usable = sum(r.usable for r in results)
    _print(f"{len(results)} views saved in {args.out}, {usable} with the board visible in "
           "every image")
    if cfg.role == "stereo":
        _print(f"calibrate with: stereonav calibrate {args.out} --pattern {cols}x{rows} "
               "--square METRES --out calib.yaml")
    return 0


# -- pairing ---------------------------------------------------------------------------------
def _names(entries, limit: int = 12) -> str:
    names = [e.file for e in entries]
    return ", ".join(names[:limit]) + (f" ... (+{len(names) - limit})" if len(names) > limit
                                       else "") if names else "none"


def run_pair(args) -> int:
    import numpy as np

    from hardware.pairing import load_recording, pair_recordings, write_paired
    from stereo.atomic import OutputSet
    from stereo.outputs import check_outputs, folder_output

    check_outputs([folder_output("--out", args.out)])
    left, right = load_recording(args.left), load_recording(args.right)
    result = pair_recordings(left, right, args.tolerance)
    with OutputSet() as outputs:  # complete or not at all
        write_paired(result, left, right, outputs.folder(args.out))
    out = args.out
    skews = np.abs(result.skews)
    rows = [(len(left.entries), len(right.entries), len(result.pairs),
             len(result.unmatched_left), len(result.unmatched_right),
             float(np.mean(result.skews) * 1e3) if len(skews) else float("nan"),
             float(skews.max() * 1e3) if len(skews) else float("nan"))]
    _print(format_table(["left", "right", "pairs", "left alone", "right alone",
                         "skew ms (mean)", "|skew| ms (max)"], rows))
    _print(f"aligned on the {result.aligned_on} times; tolerance "
           f"{result.tolerance_s * 1e3:.1f} ms")
    _print(f"left frames with no partner: {_names(result.unmatched_left)}")
    _print(f"right frames with no partner: {_names(result.unmatched_right)}")
    _print(f"pairs written to {out}/left and {out}/right")
    if not result.pairs:
        print("stereonav pi pair: warning: no frames paired (were both Pis started by the same "
              "button press?)", file=sys.stderr)
    return 0


# -- live ------------------------------------------------------------------------------------
def run_live(args) -> int:
    import time

    from hardware.live import LiveLoop, run_live
    from hardware.picamera import PiStereoSource, open_cameras
    from hardware.replay import FolderSource, PoseLog
    from planning.drive import DriveLimits
    from stereo.atomic import write_text_atomic
    from stereo.config import load_config
    from stereo.errors import ConfigError
    from stereo.matcher_config import MatcherConfig
    from stereo.outputs import check_outputs, file_output
    from stereo.stereo_calibration import load_calibration

    if args.log is not None:
        check_outputs([file_output("--log", args.log, suffixes=(".jsonl",))])
    cfg = _config(args)
    if cfg.role != "stereo" and not args.replay:
        raise ConfigError(f"pi live needs both cameras on this Pi (role stereo, not "
                          f"{cfg.role!r}); a two-Pi rig runs live on a paired recording with "
                          "--replay")
    if cfg.live.pose.uses_wheels and args.poses is None and cfg.motors is None:
        raise ConfigError(f"{args.config or 'the default config'}: live.pose: wheel odometry "
                          "needs a 'motors' section (its wheel_base)")
    if args.motors and cfg.motors is None:
        raise ConfigError(f"{args.config or 'the default config'}: --motors needs a 'motors' "
                          "section (pins, wheel_base, max_wheel_speed)")
    calibration = load_calibration(args.calib)
    matcher = load_config(MatcherConfig, args.matcher) if args.matcher else None
    _check_live_inputs(args, cfg, calibration, matcher)
    poses = PoseLog(args.poses) if args.poses is not None else None
    rig = _Rig(args, cfg)
    max_frames = args.frames
    if rig.frames is not None and not args.replay:  # no more frames than the folder has
        max_frames = max_frames or len(rig.frames)
        rig.frames.require(max_frames, "--frames")
    log: list[str] = []
    with contextlib.ExitStack() as stack:
        stack.callback(rig.close)
        start_t = None  # of the recording or the run, on the frames' clock
        if args.replay:
            source = stack.enter_context(FolderSource(args.replay, fps=cfg.left.fps))
            start_t = source.start_t
        else:
            cams = open_cameras({"left": cfg.left, "right": cfg.right}, backend=rig.backend)
            source = stack.enter_context(PiStereoSource(cams["left"], cams["right"],
                                                        cfg.tolerance_s()))
            start_t = time.monotonic()
            if rig.frames is not None:  # the simulated world starts with the run
                rig.backend.world_start_ns = round(start_t * 1e9)
        if poses is not None:
            poses.start_t = start_t
        drive = None
        limits = cfg.motors.limits if cfg.motors is not None else DriveLimits()
        if args.motors:
            import signal

            from hardware.motors import GpioDrive

            drive = stack.enter_context(GpioDrive(cfg.motors, pin_factory=rig.pins))
            previous = signal.signal(signal.SIGTERM, _exit_on_sigterm)  # unwind: motors stop
            stack.callback(signal.signal, signal.SIGTERM, previous)
        encoders = None
        if poses is None and cfg.live.pose.uses_wheels:
            from hardware.encoders import GpioEncoders

            encoders = stack.enter_context(GpioEncoders(cfg.live.pose.wheels,
                                                        pin_factory=rig.pins))
        loop = LiveLoop(calibration, cfg.live, args.goal, frame_period=1.0 / cfg.left.fps,
                        matcher=matcher, limits=limits, drive=drive, pose_source=poses,
                        encoders=encoders,
                        wheel_base=cfg.motors.wheel_base if cfg.motors else None)
        mode = "driving" if drive is not None else "observing (no --motors)"
        _print(f"live: {mode}, goal {args.goal[0]:g},{args.goal[1]:g} m; Ctrl-C stops")
        last = None
        try:
            for last in run_live(source, loop, max_frames=max_frames):
                _print(str(last))
                log.append(_log_line(last))
        except KeyboardInterrupt:
            pass
        if isinstance(source, PiStereoSource):
            _print(f"stereo cameras: {source.report()}")
    if args.log is not None:
        write_text_atomic(args.log, "".join(log))
    if last is not None and last.command.status == "reached":
        _print("goal reached")
    return 0


def _log_line(step) -> str:
    """One frame of ``pi live --log``: the pose the stack used and the command it sent."""
    import json
    import math

    x, y, yaw = (float(v) for v in step.pose)
    nearest = step.nearest_obstacle
    return json.dumps({"index": step.index, "t": step.t, "x": x, "y": y, "yaw": yaw,
                       "v": step.command.v, "omega": step.command.omega,
                       "status": step.command.status,
                       "nearest": None if math.isinf(nearest) else nearest}) + "\n"


def _check_live_inputs(args, cfg, calibration, matcher) -> None:
    """Before any camera opens: the goal lies on the live map, and the matcher's range fits the
    calibration's image size."""
    from hardware.live import live_grid
    from stereo.errors import ConfigError, ImageSizeError

    x0, x1, y0, y1 = (float(v) for v in live_grid(cfg.live).extent)
    gx, gy = args.goal
    if not (x0 < gx < x1 and y0 < gy < y1):
        where = (f"live.map_bounds {list(cfg.live.map_bounds)}" if cfg.live.map_bounds
                 else f"around the start; live.map_extent {cfg.live.map_extent:g}")
        raise ConfigError(f"--goal {gx:g},{gy:g} is outside the live map (x {x0:g}..{x1:g}, "
                          f"y {y0:g}..{y1:g} m {where} in "
                          f"{args.config or 'the default config'})")
    try:
        cfg.live.resolve(matcher=matcher).matcher.check_image_size(*calibration.image_size)
    except ImageSizeError as exc:
        which = (f"--matcher {args.matcher}" if args.matcher
                 else f"live.matcher of {args.config or 'the default config'}")
        raise ImageSizeError(f"{which} on the images of --calib {args.calib}: {exc}") from None


def _exit_on_sigterm(signum, frame) -> None:
    raise SystemExit(128 + signum)
