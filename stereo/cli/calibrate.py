"""``stereonav calibrate``: stereo calibration from a folder of chessboard pairs."""

from __future__ import annotations

import argparse
import re

CALIBRATION_SUFFIXES = (".yaml", ".yml")
PREVIEW_SUFFIXES = (".png", ".jpg", ".jpeg")
PATTERN_HELP = ("chessboard size in INNER corners, COLSxROWS (the points where four squares "
                "meet: a board of 10x7 squares is 9x6)")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calibrate",
        description="Calibrate a stereo rig from chessboard pairs in DIR (DIR/left/NAME with "
                    "DIR/right/NAME, or names that differ only by the side word: "
                    "left/left01.jpg with right/right01.jpg, img_L_3.png with img_R_3.png). "
                    "Says how it paired the files, prints the quality report and "
                    "writes the calibration as OpenCV FileStorage YAML, unless it fails the "
                    "sanity checks (exit status 2).")
    p.add_argument("dir", metavar="DIR", help="folder of calibration image pairs")
    p.add_argument("--pattern", required=True, metavar="COLSxROWS", help=PATTERN_HELP)
    p.add_argument("--square", required=True, metavar="METRES",
                   help="side of one chessboard square in metres (e.g. 0.025)")
    p.add_argument("--out", required=True, metavar="YAML", help="calibration file to write")
    p.add_argument("--preview", metavar="IMAGE",
                   help="also write a rectified pair side by side with horizontal lines "
                        "(.png or .jpg)")
    p.add_argument("--ros-dir", metavar="DIR",
                   help="also write ROS camera_info files left.yaml and right.yaml there")
    p.add_argument("--swap", action="store_true",
                   help="the cameras were labelled the wrong way round: take the left images "
                        "from the right side and the right images from the left")
    p.add_argument("--force", action="store_true",
                   help="write the calibration even if it fails the sanity checks (left/right "
                        "swapped, implausible baseline or focal, rectified rows disagree)")
    p.set_defaults(func=run_calibrate)


def parse_pattern(text: str) -> tuple[int, int]:
    """'9x6' -> (9, 6); anything else is a ConfigError naming --pattern."""
    from stereo.errors import ConfigError

    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise ConfigError(f"--pattern: expected COLSxROWS inner corners such as 9x6, got {text!r}")
    return int(m.group(1)), int(m.group(2))


def parse_square(text: str) -> float:
    """A positive finite square size in metres; anything else is a ConfigError naming --square."""
    import math

    from stereo.errors import ConfigError

    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (math.isfinite(value) and value > 0):
        raise ConfigError(f"--square: expected the side of a square in metres (> 0), got {text!r}")
    return value


def _encode_preview(folder: str, path: str, result, swap: bool) -> bytes:
    """The first used pair of ``result`` rectified, side by side, a horizontal line every 32 px,
    encoded for ``path``'s suffix."""
    from pathlib import Path

    import cv2
    import numpy as np

    from stereo.calibration_images import find_pairs
    from stereo.errors import InputFileError
    from stereo.io import read_image
    from stereo.rectify import Rectifier

    name = result.report.used[0].name
    pair = next(p for p in find_pairs(folder, swap=swap).pairs if p.name == name)
    images = [cv2.cvtColor(read_image(p), cv2.COLOR_RGB2BGR) for p in (pair.left, pair.right)]
    both = np.hstack(Rectifier(result.calibration).rectify(*images))
    for y in range(16, both.shape[0], 32):
        cv2.line(both, (0, y), (both.shape[1] - 1, y), (0, 255, 0), 1)
    ok, data = cv2.imencode(Path(path).suffix or ".png", both)
    if not ok:
        raise InputFileError(f"{path}: cannot encode the preview image")
    return data.tobytes()


def run_calibrate(args: argparse.Namespace) -> int:
    import functools
    from pathlib import Path

    from stereo.atomic import OutputSet, write_bytes_atomic, write_text_atomic
    from stereo.calibration import calibrate_stereo_folder
    from stereo.calibration_images import find_pairs
    from stereo.cli.common import progress
    from stereo.errors import CalibrationError
    from stereo.outputs import check_outputs, file_output, folder_output
    from stereo.stereo_calibration import (
        SWAP_CHECKS,
        calibration_to_yaml,
        export_ros_camera_info,
    )

    pattern, square = parse_pattern(args.pattern), parse_square(args.square)
    ros = Path(args.ros_dir) if args.ros_dir else None
    check_outputs([file_output("--out", args.out, CALIBRATION_SUFFIXES),
                   file_output("--preview", args.preview, PREVIEW_SUFFIXES),
                   folder_output("--ros-dir", ros, reuse=True),
                   *(file_output("--ros-dir", ros / f"{side}.yaml" if ros else None)
                     for side in ("left", "right"))])
    print(find_pairs(args.dir, swap=args.swap).how)
    result = calibrate_stereo_folder(
        args.dir, pattern, square, progress=functools.partial(progress, desc="chessboards"),
        swap=args.swap)
    # Everything is computed before anything is written: a failure leaves no output behind.
    calib_text = calibration_to_yaml(result.calibration)
    preview = (_encode_preview(args.dir, args.preview, result, args.swap) if args.preview
               else None)
    print(result.format())
    print()
    if not args.force:
        try:
            result.check()
        except CalibrationError as exc:
            swapped = any(p.startswith(SWAP_CHECKS) for p in result.report.problems)
            if not swapped:
                raise
            hint = ("without --swap: these are the cameras as labelled" if args.swap else
                    "if the cameras were labelled the wrong way round, rerun with --swap")
            raise CalibrationError(f"{exc} ({hint})") from None
    written = [args.out]
    with OutputSet():  # all of them or none
        write_text_atomic(args.out, calib_text)
        if preview is not None:
            write_bytes_atomic(args.preview, preview)
            written.append(args.preview)
        if ros is not None:
            written += export_ros_camera_info(result.calibration, ros)
    for path in written:
        print(f"wrote {path}")
    return 0
