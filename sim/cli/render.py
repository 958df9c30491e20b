"""``stereonav render`` (stereo frames with exact truth) and ``stereonav scenarios``."""

from __future__ import annotations

import argparse

from stereo.cli.common import (
    bounded_float,
    float_pair,
    format_table,
    nonnegative_int,
    positive_float,
    positive_int,
    progress,
)

#: The obstacle map's cell size, m, and the most cells it may have (a 1 mm map of a 5 m room
#: has 25 million).
MAP_RESOLUTION_RANGE = (0.001, 10.0)
MAX_MAP_CELLS = 25_000_000

RENDER_HELP = """\
Render N stereo frames of SCENARIO (registry id or YAML file) with their exact truth into DIR:
  left/NNNNNN.png, right/NNNNNN.png   images as the rig's lens model delivers them (RGB)
  depth/NNNNNN.pfm                    z-depth of the rectified left camera, m (inf = no surface)
  disparity/NNNNNN.pfm                f·B/Z in the rectified left image, px (inf = no surface)
  calibration.yaml                    the true calibration (OpenCV FileStorage)
  map.png, map.yaml                   the true obstacle map (ROS map_server)
  poses.jsonl                         per frame: index, t_left, t_right, x, y, yaw, T_world_cam
  scenario.yaml                       the scenario as rendered (variant and seed applied)
With --export middlebury|kitti|eth3d, DIR holds the frames (rectified) and their truth in that
benchmark's layout instead (stereonav eval reads it; so do the benchmarks' own tools):
  middlebury  NNNNNN/im0.png, im1.png, disp0.pfm, mask0nocc.png, calib.txt
  eth3d       NNNNNN/im0.png, im1.png, disp0GT.pfm, mask0nocc.png, calib.txt
  kitti       training/image_2/NNNNNN_10.png, image_3/, disp_occ_0/, disp_noc_0/,
              calib_cam_to_cam/NNNNNN.txt
with scenario.yaml beside. --mcap FILE also writes the frames as ROS 2 messages (MCAP).
The robot stands still unless --drive V,OMEGA is given: then it drives that command (m/s, rad/s;
clipped to the AGV's limits, reached under its acceleration limits), frames --dt seconds apart.
DIR must be empty or not exist (nothing is overwritten); it appears complete or not at all."""


def register(sub: argparse._SubParsersAction) -> None:
    from stereo.datasets import LAYOUTS

    p = sub.add_parser("render",
                       description=RENDER_HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", metavar="SCENARIO",
                   help="registry id (see `stereonav scenarios`) or scenario YAML file")
    p.add_argument("--frames", type=positive_int, default=1, metavar="N",
                   help="frames to render (1)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (empty or new)")
    p.add_argument("--seed", type=nonnegative_int, metavar="S",
                   help="seed: draws the scenario's variants and seeds textures and noise "
                        "(default: the file as written, its own seed)")
    p.add_argument("--drive", type=float_pair, metavar="V,OMEGA",
                   help="drive this (v, ω) command while rendering (default: stand still)")
    p.add_argument("--dt", type=positive_float, default=0.1, metavar="S",
                   help="simulated time between frames, s (0.1)")
    p.add_argument("--size", metavar="WxH", help="image size (default: the rig's resolution)")
    p.add_argument("--export", choices=LAYOUTS,
                   help="write the frames in this benchmark's layout instead")
    p.add_argument("--mcap", metavar="FILE.mcap",
                   help="also write the frames, their truth (depth, disparity, point cloud), the "
                        "obstacle map and the poses as ROS 2 messages (Foxglove, ros2 bag play)")
    p.add_argument("--map-resolution", type=bounded_float(*MAP_RESOLUTION_RANGE, "m"),
                   default=0.05, metavar="M", help="cell size of the obstacle map, m (0.05; "
                   f"{MAP_RESOLUTION_RANGE[0]:g} to {MAP_RESOLUTION_RANGE[1]:g})")
    p.set_defaults(func=run_render)

    s = sub.add_parser("scenarios",
                       description="List registered scenario ids with their tags and files. "
                                   "A generated family (tag 'generated') names its members "
                                   "FAMILY:INDEX, e.g. gen-room-v0:17 (the family's file with "
                                   "seed 17).")
    s.add_argument("--tag", help="only scenarios with this tag (smoke, regression, slow, ...)")
    s.add_argument("--pin", action="store_true",
                   help="record in scenarios/pins.json the merged spec of every registered id "
                        "not pinned yet; refused when a pinned (released) id's content changed")
    s.set_defaults(func=run_scenarios)


def _parse_size(text: str | None) -> tuple[int | None, int | None]:
    from stereo.errors import ConfigError

    if text is None:
        return None, None
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise ConfigError(f"--size: expected WIDTHxHEIGHT such as 640x480, got {text!r}") from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise ConfigError(f"--size: {w}x{h} is outside 16..4096 px")
    return w, h


def _log_truth(mcap, frame, truth_map) -> None:
    """A rendered frame and its truth (depth, disparity, the cloud they give) into an MCAP log;
    the obstacle map with the first."""
    from stereo.geometry import cloud_from_points, reproject

    truth = frame.truth
    cloud = cloud_from_points(reproject(truth.disparity, truth.calibration.Q), frame.left)
    mcap.log_frame(frame, disparity=truth.disparity, depth=truth.depth,
                   points_cam=cloud.points, colors=cloud.colors)
    if truth_map is not None:
        mcap.log_map(frame.t_left, truth_map)


def run_render(args: argparse.Namespace) -> int:
    import contextlib
    from pathlib import Path

    import numpy as np

    from planning.grid import OccupancyMap
    from planning.map_io import save_map
    from sim.episodes.mcap_log import McapLog
    from sim.scenario.loading import load_scenario, sample_variant
    from sim.world.frame_folder import BenchmarkExport, FrameFolder
    from sim.world.rig import SimStereoRig
    from sim.world.truth_map import truth_occupancy
    from stereo.atomic import OutputSet, write_text_atomic
    from stereo.config import dump_config
    from stereo.errors import ConfigError
    from stereo.outputs import check_outputs, file_output, folder_output
    from stereo.stereo_calibration import save_calibration

    if args.frames < 1:
        raise ConfigError(f"--frames: expected at least 1, got {args.frames}")
    if not args.dt > 0:
        raise ConfigError(f"--dt: expected a positive time step in s, got {args.dt}")
    if not args.map_resolution > 0:
        raise ConfigError(f"--map-resolution: expected a positive cell size in m, got "
                          f"{args.map_resolution}")
    width, height = _parse_size(args.size)
    out = Path(args.out)
    check_outputs([folder_output("--out", out), file_output("--mcap", args.mcap, (".mcap",))])
    spec = load_scenario(args.scenario)
    if args.seed is not None:
        spec = sample_variant(spec, args.seed)
    x0, x1, y0, y1 = spec.world.bounds
    wall = 2 * spec.walls.thickness if spec.walls.enabled else 0.0
    cells = (((x1 - x0 + wall) / args.map_resolution + 2)
             * ((y1 - y0 + wall) / args.map_resolution + 2))
    if cells > MAX_MAP_CELLS:
        raise ConfigError(f"--map-resolution {args.map_resolution:g}: the map of world.bounds "
                          f"[{x0:g}, {x1:g}, {y0:g}, {y1:g}] of {args.scenario} would have "
                          f"{cells:.3g} cells (at most {MAX_MAP_CELLS:.3g}): use a coarser "
                          "resolution")

    occupied, grid = truth_occupancy(spec, args.map_resolution)
    # The frames go to a temporary folder beside --out, renamed onto it once complete.
    with OutputSet() as outputs, SimStereoRig(spec, width=width, height=height) as rig, \
            (McapLog(args.mcap) if args.mcap else contextlib.nullcontext()) as mcap:
        staged = outputs.folder(out)
        truth_map = OccupancyMap(grid, occupied, np.zeros_like(occupied))
        write_text_atomic(staged / "scenario.yaml", dump_config(spec))
        if args.export is None:
            save_calibration(rig.calibration, staged / "calibration.yaml")
            save_map(staged / "map.yaml", truth_map)
        if args.drive is not None:
            rig.agv.command(*args.drive)
        frames = FrameFolder(staged) if args.export is None else BenchmarkExport(
            staged, args.export, rig.calibration)
        for i in progress(range(args.frames), total=args.frames, desc="render"):
            if i:
                rig.step(args.dt)
            frame = rig.read()
            frames.write(frame)
            if mcap is not None:
                _log_truth(mcap, frame, truth_map if i == 0 else None)
        frames.close()
    print(f"rendered {args.frames} frame(s) of {spec.name or args.scenario} "
          f"({rig.image_size[0]}x{rig.image_size[1]}) into {out}")
    return 0


def run_scenarios(args: argparse.Namespace) -> int:
    from sim.scenario.loading import list_scenarios

    if args.pin:
        from sim.world.pins import PINS_FILE, pin_new

        new = pin_new()
        print(f"pinned {', '.join(new)} in {PINS_FILE}" if new else "every id is pinned already")
        return 0
    rows = [(e.id, ",".join(sorted(e.tags)), e.path.name) for e in list_scenarios(args.tag)]
    print(format_table(["id", "tags", "file"], rows))
    return 0
