"""``stereonav disparity`` and ``stereonav measure``: the stereo stack on one image pair."""

from __future__ import annotations

import argparse

from stereo.cli.common import (
    float_pair,
    format_table,
    nonnegative_int,
    positive_float,
)

DISPARITY_SUFFIXES = (".pfm", ".png")
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")


#: Matcher fields with an option of their own (``--num-disparities`` sets num_disparities).
MATCHER_OPTIONS = {
    "--num-disparities": "disparities searched, a positive multiple of 16",
    "--min-disparity": "smallest disparity searched, px",
    "--block-size": "matching block size, an odd number of px",
}


def _add_stack_options(p: argparse.ArgumentParser) -> None:
    from stereo.matcher_config import BACKENDS

    p.add_argument("left", metavar="LEFT", help="left image")
    p.add_argument("right", metavar="RIGHT", help="right image")
    p.add_argument("--rectified", action="store_true",
                   help="the pair is already rectified: skip rectification")
    p.add_argument("--config", metavar="YAML", help="matcher configuration (MatcherConfig fields)")
    p.add_argument("--backend", metavar="BACKEND",
                   help=f"matcher backend: {', '.join(BACKENDS)} or a plug-in "
                        "package.module:ClassName (overrides the configuration's)")
    for option, what in MATCHER_OPTIONS.items():
        p.add_argument(option, type=int, metavar="PX", help=f"{what} (overrides the "
                       "configuration's)")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "disparity",
        description="Rectify a raw pair with --calib (or take a rectified pair with --rectified), "
                    "match it and write the disparity; optionally a colour rendering, a depth map "
                    "and a PLY point cloud. Prints the time of each stage. With --rectified and no "
                    "--calib, depth and point cloud need --focal and --baseline.")
    _add_stack_options(p)
    p.add_argument("--calib", metavar="YAML", help="calibration of the rig (stereonav calibrate)")
    p.add_argument("--focal", type=positive_float, metavar="PX",
                   help="with --rectified and no --calib: rectified focal length in px")
    p.add_argument("--baseline", type=positive_float, metavar="M",
                   help="with --rectified and no --calib: baseline in metres")
    p.add_argument("--principal-point", type=float_pair, metavar="CX,CY",
                   help="with --focal: principal point in px (default: image centre)")
    p.add_argument("--out", required=True, metavar="FILE",
                   help="disparity to write: .pfm (Middlebury, float) or .png (KITTI, 256·d)")
    p.add_argument("--png", metavar="IMAGE", help="colour rendering of the disparity")
    p.add_argument("--depth", metavar="FILE", help="z-depth in metres: .pfm or .png (256·Z)")
    p.add_argument("--ply", metavar="FILE", help="coloured point cloud (PLY, binary)")
    p.add_argument("--ascii", action="store_true", help="write the PLY as ASCII")
    p.add_argument("--z-range", type=float_pair, metavar="NEAR,FAR", default=(0.3, 4.5),
                   help="depths kept in the point cloud, m (default 0.3,4.5)")
    p.set_defaults(func=run_disparity)

    m = sub.add_parser(
        "measure",
        description="Match the pair and print the 3-D distance between two pixels of the left "
                    "image (raw coordinates, or rectified ones with --rectified), with the "
                    "uncertainty of the depth-error model ΔZ = Z²·Δd/(f·B).")
    _add_stack_options(m)
    m.add_argument("--calib", required=True, metavar="YAML", help="calibration of the rig")
    m.add_argument("--points", required=True, nargs=2, type=float_pair, metavar="X,Y",
                   help="the two pixels, e.g. --points 120,200 410,215")
    m.add_argument("--disparity-error", type=positive_float, default=0.25, metavar="PX",
                   help="disparity uncertainty (1 sigma) in px (default 0.25)")
    m.add_argument("--radius", type=nonnegative_int, default=2, metavar="PX",
                   help="take the median disparity within this radius of each pixel (default 2)")
    m.set_defaults(func=run_measure)


def _matcher_config(args: argparse.Namespace):
    from stereo.config import load_config, parse_config
    from stereo.matcher_config import MatcherConfig

    cfg = load_config(MatcherConfig, args.config) if args.config else MatcherConfig()
    given = {option: getattr(args, option[2:].replace("-", "_"))
             for option in ("--backend", *MATCHER_OPTIONS)}
    given = {option: value for option, value in given.items() if value is not None}
    if given:
        options = " ".join(f"{option} {value}" for option, value in given.items())
        source = f"{args.config} with {options}" if args.config else options
        fields = {option[2:].replace("-", "_"): value for option, value in given.items()}
        cfg = parse_config(MatcherConfig, {**cfg.model_dump(), **fields}, source)
    return cfg


def _read_pair(args: argparse.Namespace):
    from stereo.errors import ImageSizeError
    from stereo.io import read_image

    left, right = read_image(args.left), read_image(args.right)
    if left.shape != right.shape:
        raise ImageSizeError(f"{args.left} is {left.shape[1]}x{left.shape[0]} px but "
                             f"{args.right} is {right.shape[1]}x{right.shape[0]} px")
    return left, right


def _ideal_calibration(size: tuple[int, int], focal: float, baseline: float,
                       principal_point: tuple[float, float] | None):
    """The calibration of an ideal rectified rig (no distortion) with this f and B."""
    import numpy as np

    from stereo.stereo_calibration import StereoCalibration

    w, h = size
    cx, cy = principal_point if principal_point else ((w - 1) / 2, (h - 1) / 2)
    K = np.array([[focal, 0.0, cx], [0.0, focal, cy], [0.0, 0.0, 1.0]])
    return StereoCalibration.from_rig(size, K, np.zeros(5), K, np.zeros(5), np.eye(3),
                                      np.array([-baseline, 0.0, 0.0]))


def _print_timings(timings: dict[str, float]) -> None:
    """Stages in the order they ran, each followed by its sub-stages ("match.left"...)."""
    top = [k for k in timings if k.split(".", 1)[0] == k or k.split(".", 1)[0] not in timings]
    rows = []
    for stage in top:
        rows.append((stage, 1e3 * timings[stage]))
        rows += [(k, 1e3 * v) for k, v in timings.items() if k.startswith(stage + ".")]
    rows.append(("total", 1e3 * sum(timings[k] for k in top)))
    print(format_table(["stage", "ms"], rows))


def run_disparity(args: argparse.Namespace) -> int:
    import numpy as np

    from stereo.errors import ConfigError

    if not (args.calib or args.rectified):
        raise ConfigError("give --calib YAML (raw pair) or --rectified (pair already rectified)")
    ideal = args.focal is not None or args.baseline is not None
    if ideal and (args.calib or not args.rectified):
        raise ConfigError("--focal/--baseline describe a rectified pair without calibration: "
                          "use them with --rectified and without --calib")
    if ideal and not (args.focal and args.focal > 0 and args.baseline and args.baseline > 0):
        raise ConfigError(f"--focal and --baseline must both be given and positive, got "
                          f"{args.focal} and {args.baseline}")
    if (args.depth or args.ply) and not (args.calib or ideal):
        raise ConfigError("--depth and --ply with --rectified need --calib, or --focal and "
                          "--baseline")
    near, far = args.z_range
    if not 0 <= near < far:
        raise ConfigError(f"--z-range: expected 0 <= NEAR < FAR (m), got {near:g},{far:g}")
    from stereo.atomic import OutputSet
    from stereo.outputs import check_outputs, file_output

    check_outputs([file_output("--out", args.out, DISPARITY_SUFFIXES),
                   file_output("--png", args.png, IMAGE_SUFFIXES),
                   file_output("--depth", args.depth, DISPARITY_SUFFIXES),
                   file_output("--ply", args.ply, (".ply",))],
                  inputs=(args.left, args.right, args.calib, args.config))

    from stereo.io import colorize_disparity, write_disparity, write_image, write_ply
    from stereo.pipeline import StereoPipeline
    from stereo.plugins import create_matcher
    from stereo.stereo_calibration import load_calibration

    cfg = _matcher_config(args)
    calib = load_calibration(args.calib) if args.calib else None
    left, right = _read_pair(args)
    if ideal:
        calib = _ideal_calibration((left.shape[1], left.shape[0]), args.focal, args.baseline,
                                   args.principal_point)
    source = args.calib or f"ideal rig f={args.focal} px B={args.baseline} m"
    out = None
    if calib is not None:
        out = StereoPipeline(calib, cfg, z_range=args.z_range,
                             rectified=args.rectified).process(left, right)
        disparity, timings = out.disparity, out.timings
    else:
        result = create_matcher(cfg).compute(left, right)
        disparity, timings = result.disparity, {f"match.{k}": v for k, v in
                                                result.timings.items()}
    meta = {"units": "px", "content": "disparity of the rectified left image",
            "backend": cfg.backend, "calibration": source}
    written = [args.out]
    with OutputSet():  # all of them or none
        write_disparity(args.out, disparity, meta)
        if args.png:
            write_image(args.png, colorize_disparity(disparity, cfg.max_disparity))
            written.append(args.png)
        if args.depth:
            write_disparity(args.depth, out.depth, {**meta, "units": "m",
                                                    "content": "z-depth, rectified left camera"})
            written.append(args.depth)
        if args.ply:
            write_ply(args.ply, out.cloud, binary=not args.ascii, calibration_source=source)
            written.append(args.ply)
    _print_timings(timings)
    density = 100.0 * float(np.isfinite(disparity).mean())
    extra = "" if out is None else (
        f", {len(out.cloud)} points within {args.z_range[0]:g}-{args.z_range[1]:g} m")
    print(f"{cfg.backend}: {density:.1f} % of pixels with a disparity{extra}")
    print("wrote " + ", ".join(written))
    return 0


def _to_rectified(calib, pixels: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Raw left-image pixels → rectified left-image pixels through the calibration."""
    import cv2
    import numpy as np

    pts = np.asarray(pixels, np.float64).reshape(-1, 1, 2)
    rect = cv2.undistortPoints(pts, calib.K1, calib.D1, R=calib.R1, P=calib.P1)
    return [(float(u), float(v)) for u, v in rect.reshape(-1, 2)]


def run_measure(args: argparse.Namespace) -> int:
    from stereo.errors import ConfigError
    from stereo.geometry import depth_error, measure_distance
    from stereo.pipeline import StereoPipeline
    from stereo.stereo_calibration import load_calibration

    if not args.disparity_error > 0:
        raise ConfigError(f"--disparity-error must be positive, got {args.disparity_error}")
    if args.radius < 0:
        raise ConfigError(f"--radius must be >= 0, got {args.radius}")
    cfg = _matcher_config(args)
    calib = load_calibration(args.calib)
    left, right = _read_pair(args)
    out = StereoPipeline(calib, cfg, rectified=args.rectified).process(left, right)
    pixels = list(args.points) if args.rectified else _to_rectified(calib, list(args.points))
    m = measure_distance(out.disparity, calib.Q, pixels[0], pixels[1],
                         disparity_error=args.disparity_error, radius=args.radius)
    f, b = calib.focal, calib.rectified_baseline
    rows = []
    for given, px, d, p in ((args.points[0], m.pixel_a, m.disparity_a, m.point_a),
                            (args.points[1], m.pixel_b, m.disparity_b, m.point_b)):
        rows.append((f"{given[0]:g},{given[1]:g}", f"{px[0]},{px[1]}", float(d),
                     float(p[0]), float(p[1]), float(p[2]),
                     depth_error(p[2], f, b, args.disparity_error)))
    print(format_table(["pixel", "rectified", "disparity px", "X m", "Y m", "Z m", "±Z m"],
                       rows))
    print(f"distance: {m.distance:.4f} m ± {m.sigma:.4f} m (1 sigma, disparity error "
          f"{args.disparity_error:g} px)")
    return 0
