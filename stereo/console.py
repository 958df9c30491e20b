"""The ``stereonav`` command line: one thin dispatcher over the packages' command modules.

Each package owns its commands (``stereo.cli``, ``planning.cli``, ``hardware.cli``,
``sim.cli``); a command module adds its subcommands through ``register(subparsers)``.
:data:`COMMANDS` lists them explicitly, and only the module of the command being run is
imported, so ``stereonav --help`` stays fast and a command never loads what another needs: a
core install (no simulator) runs ``calibrate``, ``disparity``, ``measure``, ``eval``, ``plan`` and
``pi``.

Errors a user can cause (:class:`stereo.errors.StereonavError`) print one line and exit with
status 2; ``--debug`` shows the traceback instead. So does a command that needs a package of an
extra that is not installed (``stereonav render needs mujoco: pip install 'stereonav[sim]'``).
A command line argparse refuses is one line too (``stereonav calibrate: error: the following
arguments are required: --pattern (see stereonav calibrate --help)``), and OpenCV's own log
lines are off unless ``--verbose`` or ``--debug``. An OSError nothing caught (a disk that filled
up) is one line and status 2 too. Ctrl-C, SIGTERM and SIGHUP unwind the same way (staged outputs
discarded, workers stopped), print one line and exit with 128 + the signal's number: 130, 143,
129.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import re
import signal
import sys
from dataclasses import dataclass

from stereo.atomic import interrupt_on_signals
from stereo.errors import StereonavError

EXIT_USER_ERROR = 2
EXIT_INTERRUPTED = 130


@dataclass(frozen=True)
class Command:
    """name: the subcommand; module: the module whose ``register`` adds it; help: its line in
    ``stereonav --help``."""

    name: str
    module: str
    help: str


#: Every subcommand, in the order ``stereonav --help`` lists them.
COMMANDS = (
    Command("calib-session", "sim.cli.calib_session",
            "render a chessboard calibration session (and check calibration)"),
    Command("calibrate", "stereo.cli.calibrate",
            "calibrate a stereo rig from chessboard image pairs"),
    Command("episode", "sim.cli.episode", "drive closed-loop episodes in a scenario"),
    Command("pi", "hardware.cli", "Raspberry Pi cameras: capture, pair, run live"),
    Command("plan", "planning.cli",
            "shortest path on a saved map (A*, optionally checked against OMPL)"),
    Command("run", "sim.cli.run", "run a regression suite (default: smoke)"),
    Command("history", "sim.cli.history",
            "each metric's trend across a suite's runs in the results store"),
    Command("tune", "sim.cli.run",
            "search matcher parameters against ground truth on a suite's frames"),
    Command("rehearse", "sim.cli.rehearse",
            "rehearse the Pi workflow on a simulated scenario (fake cameras, the Pi commands)"),
    Command("render", "sim.cli.render", "render stereo frames with exact ground truth"),
    Command("scenarios", "sim.cli.render", "list the registered scenarios"),
    Command("disparity", "stereo.cli.disparity",
            "disparity, depth and point cloud of one stereo pair"),
    Command("measure", "stereo.cli.disparity",
            "3-D distance between two pixels of the left image"),
    Command("eval", "stereo.cli.eval",
            "score the stack on a benchmark folder (Middlebury, KITTI 2015, ETH3D)"),
)

#: Optional packages -> how to install them (top-level import name -> instruction).
EXTRAS = {
    **dict.fromkeys(("mujoco", "gymnasium", "ompl", "rerun", "matplotlib", "mcap", "mcap_ros2"),
                    "pip install 'stereonav[sim]'"),
    "gpiozero": "pip install 'stereonav[pi]'",
    "ray": "pip install 'stereonav[ray]'",
    "picamera2": "sudo apt install python3-picamera2 (Raspberry Pi OS)",
}


def _selected(argv: list[str]) -> Command | None:
    """The command named by the first positional argument, if it is one."""
    names = {c.name: c for c in COMMANDS}
    for arg in argv:
        if not arg.startswith("-"):
            return names.get(arg)
    return None


#: An argument that starts with "-" but is a number or a comma-separated list of numbers
#: ("-5,10", "-1e-3", "-.5,-2"): a value, not an option (argparse itself knows "-5" and "-.5").
NEGATIVE_NUMBERS = re.compile(
    r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(,\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)*$")


class ArgumentParser(argparse.ArgumentParser):
    """argparse with the command line's conventions, for the dispatcher and (as argparse makes
    subparsers of their parent's class) every subcommand:

    - an error is ONE line naming the command, then "(see PROG --help)", exit status 2, instead
      of the usage block followed by the message;
    - negative numbers and pairs are values: ``--points -5,10 20,20``, ``--start -1,2``;
    - ``--opt=A B`` is ``--opt A B`` for an option that takes several values (``--points=-5,10
      20,20``: argparse would give ``--points`` the one value after ``=``).
    """

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBERS

    def error(self, message: str):
        text = " ".join(str(message).split())
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {text} (see {self.prog} --help)\n")

    def parse_args(self, args=None, namespace=None):
        """As argparse's, but arguments nobody recognised are reported by the (sub)command
        whose line they were on: ``stereonav scenarios: error: unrecognized arguments: -x``."""
        namespace, extras = self.parse_known_args(args, namespace)
        where = vars(namespace).pop("_unrecognized_in", self.prog)
        if extras:
            text = " ".join(" ".join(extras).split())
            self.exit(EXIT_USER_ERROR, f"{where}: error: unrecognized arguments: {text} (see "
                                       f"{where} --help)\n")
        return namespace

    def parse_known_args(self, args=None, namespace=None):
        namespace, extras = self._parse_known_args_split(args, namespace)
        if extras and not hasattr(namespace, "_unrecognized_in"):  # the innermost parser
            namespace._unrecognized_in = self.prog
        return namespace, extras

    def _parse_known_args_split(self, args, namespace):
        args = list(sys.argv[1:] if args is None else args)
        multi = {opt for action in self._actions
                 if isinstance(action.nargs, int) and action.nargs > 1
                 for opt in action.option_strings}
        split: list[str] = []
        for i, arg in enumerate(args):
            if arg == "--":
                split += args[i:]
                break
            opt, eq, value = arg.partition("=")
            split += [opt, value] if eq and opt in multi else [arg]
        return super().parse_known_args(split, namespace)


def _quiet_opencv(level: str) -> None:
    """OpenCV's own log lines (``[ WARN:0@0.1] global loadsave.cpp ...``) off stderr: the
    command says what went wrong in one line. An OPENCV_LOG_LEVEL the user set is kept."""
    if "OPENCV_LOG_LEVEL" in os.environ:
        return
    os.environ["OPENCV_LOG_LEVEL"] = level  # read when cv2 is first imported
    if "cv2" in sys.modules:  # already imported (main() called in-process)
        import cv2

        cv2.utils.logging.setLogLevel(getattr(cv2.utils.logging, f"LOG_LEVEL_{level}"))


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The parser: the selected command's module registers its full subcommands; every other
    command gets a placeholder with its help line."""
    parser = ArgumentParser(
        prog="stereonav",
        description="Simulation-first test harness for stereo-vision robot navigation.",
    )
    parser.add_argument("--debug", action="store_true", help="show tracebacks and debug logs")
    parser.add_argument("-v", "--verbose", action="store_true", help="show the libraries' logs")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    selected = _selected(sys.argv[1:] if argv is None else argv)
    for command in COMMANDS:
        if command.name in sub.choices:
            continue
        if selected is not None and command.module == selected.module:
            importlib.import_module(command.module).register(sub)
        else:
            sub.add_parser(command.name, help=command.help)
    return parser


def _missing_extra(exc: ModuleNotFoundError) -> str | None:
    top = (exc.name or "").split(".")[0]
    return f"needs {top}: {EXTRAS[top]}" if top in EXTRAS else None


def main(argv: list[str] | None = None) -> int:
    """Run ``stereonav ARGV``; returns the exit status. SIGTERM and SIGHUP are handled as
    Ctrl-C (staged outputs discarded, workers stopped, one line), with the status a shell gives
    a process the signal killed: 128 + the signal's number (130 SIGINT, 143 SIGTERM, 129 SIGHUP).
    """
    with interrupt_on_signals():
        return _main(argv)


def _main(argv: list[str] | None) -> int:
    name = "stereonav"
    given = sys.argv[1:] if argv is None else argv
    _quiet_opencv("INFO" if "--debug" in given else "WARNING" if {"-v", "--verbose"} & set(given)
                  else "SILENT")
    try:
        command = _selected(sys.argv[1:] if argv is None else argv)
        name = f"stereonav {command.name}" if command else name
        parser = build_parser(argv)
        args = parser.parse_args(argv)
        level = logging.DEBUG if args.debug else logging.INFO if args.verbose else logging.WARNING
        logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
        debug = args.debug
        try:
            status = args.func(args)
        except StereonavError as exc:
            if debug:
                raise
            print(f"{name}: error: {exc}", file=sys.stderr)
            return EXIT_USER_ERROR
        except OSError as exc:  # what no check foresaw (a full disk...): still one line
            if debug:
                raise
            where = f"{exc.filename}: " if exc.filename else ""
            print(f"{name}: error: {where}{exc.strerror or exc}", file=sys.stderr)
            return EXIT_USER_ERROR
    except ModuleNotFoundError as exc:
        message = _missing_extra(exc)
        if message is None or "--debug" in (sys.argv[1:] if argv is None else argv):
            raise
        print(f"{name} {message}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt as exc:
        signum = getattr(exc, "signum", signal.SIGINT)  # stereo.atomic.Interrupted has one
        how = "" if signum == signal.SIGINT else f" ({signal.Signals(signum).name})"
        print(f"{name}: interrupted{how}", file=sys.stderr)
        return EXIT_INTERRUPTED - signal.SIGINT + signum
    return int(status or 0)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
