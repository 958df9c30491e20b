"""``stereonav plan``: A* (optionally cross-checked against OMPL) on a saved map."""

from __future__ import annotations

import argparse

from stereo.cli.common import bounded_float, float_pair, format_table, nonnegative_float


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plan",
        description="Plan from --start to --goal (world x,y in metres) on a ROS map_server map "
                    "(YAML + image) with 8-connected A* without corner cutting, after inflating "
                    "obstacles by --radius; shortcut the path by line of sight. Prints length, "
                    "time and nodes expanded; --ompl adds the cross-check table against OMPL's "
                    "RRT*, PRM* and BIT* (exit status 1 when they disagree or no path exists).")
    p.add_argument("map", metavar="MAP.yaml", help="map_server YAML file (image beside it)")
    p.add_argument("--start", required=True, type=float_pair, metavar="X,Y",
                   help="start position, world m (a negative X is fine: --start -1,2)")
    p.add_argument("--goal", required=True, type=float_pair, metavar="X,Y",
                   help="goal position, world m")
    p.add_argument("--radius", type=nonnegative_float, default=0.0, metavar="M",
                   help="inflate obstacles by the robot's radius, m (default 0)")
    p.add_argument("--no-unknown", action="store_true",
                   help="treat unknown cells as obstacles (default: passable)")
    p.add_argument("--snap", action="store_true",
                   help="move a blocked start or goal to the nearest free cell")
    p.add_argument("--ompl", action="store_true", help="cross-check against OMPL planners")
    p.add_argument("--time-budget", type=bounded_float(0.001, 600.0, "s"), default=1.0,
                   metavar="S", help="with --ompl: seconds per OMPL planner (default 1)")
    p.add_argument("--png", metavar="IMAGE", help="write a picture of the map and the paths")
    p.set_defaults(func=run_plan)


def _endpoint(name: str, xy: tuple[float, float], occ, blocked, args) -> tuple[int, int]:
    import numpy as np

    from stereo.errors import PlanningError

    grid = occ.grid
    rc = grid.world_to_cell(np.array(xy))
    r, c = int(rc[0]), int(rc[1])
    x0, x1, y0, y1 = grid.extent
    where = f"--{name} {xy[0]:g},{xy[1]:g}"
    if not bool(grid.contains(rc)):
        raise PlanningError(f"{where} is outside the map {args.map} "
                            f"(x {x0:g}..{x1:g}, y {y0:g}..{y1:g} m)")
    if blocked[r, c] and not args.snap:
        why = ("in an obstacle" if occ.occupied[r, c]
               else "in an unknown cell (--no-unknown)" if occ.unknown[r, c] and args.no_unknown
               else f"within --radius {args.radius:g} m of an obstacle")
        raise PlanningError(f"{where} is {why} (cell row {r}, col {c} of {args.map}); --snap "
                            "moves it to the nearest free cell")
    return r, c


def run_plan(args: argparse.Namespace) -> int:
    import time

    from planning.astar import astar, warm_up
    from planning.costmap import inflate
    from planning.map_io import load_map
    from planning.smoothing import length_m, shortcut

    # --ompl and --png need the [sim] extra: a missing package stops the command before it plans.
    if args.ompl:
        import ompl  # noqa: F401
    if args.png:
        import matplotlib  # noqa: F401
    from stereo.outputs import check_outputs, file_output

    check_outputs([file_output("--png", args.png, (".png",))], inputs=(args.map,))
    occ = load_map(args.map)
    grid = occ.grid
    inflated = inflate(occ.occupied, grid, args.radius) if args.radius > 0 else occ.occupied
    blocked = inflated | occ.unknown if args.no_unknown else inflated
    start = _endpoint("start", args.start, occ, blocked, args)
    goal = _endpoint("goal", args.goal, occ, blocked, args)
    warm_up()  # load the compiled kernels first: the time printed is the search's
    t0 = time.perf_counter()
    path = astar(blocked, start, goal, snap=args.snap)
    elapsed = time.perf_counter() - t0
    if path is None:
        print(f"no path from {args.start[0]:g},{args.start[1]:g} to "
              f"{args.goal[0]:g},{args.goal[1]:g} on {args.map}")
        return 1
    for name, asked, got in (("start", start, path.cells[0]), ("goal", goal, path.cells[-1])):
        if tuple(got) != asked:
            x, y = grid.cell_to_world(got)
            print(f"{name} snapped to the nearest free cell, at {x:.3f},{y:.3f}")
    smooth = shortcut(path.cells, blocked)
    print(f"A*: {length_m(path.cells, grid):.3f} m, smoothed {length_m(smooth, grid):.3f} m "
          f"({len(smooth)} waypoints), {elapsed * 1e3:.1f} ms, {path.expanded} nodes expanded")
    paths = {"A*": grid.cell_to_world(path.cells), "A* smoothed": grid.cell_to_world(smooth)}
    status = 0
    if args.ompl:
        from planning.ompl_check import cross_check

        result = cross_check(blocked, grid, paths["A*"][0], paths["A*"][-1],
                             time_budget=args.time_budget, verbose=args.debug)
        print(format_table(result.HEADERS, result.rows()))
        verdict = ("agree" if result.agrees else "DISAGREE" if result.ompl_solved
                   else "no OMPL planner solved it")
        print(f"cross-check: {verdict} (smoothed A* {result.smoothed_length:.3f} m, best OMPL "
              f"{result.best_ompl_length:.3f} m, tolerance {result.tolerance:.3f} m)")
        paths.update({p.name: p.path_xy for p in result.planners if p.solved})
        status = 0 if result.agrees else 1
    if args.png:
        from planning.figures import plot_paths

        plot_paths(args.png, grid, occ.occupied, paths, inflated=inflated & ~occ.occupied,
                   unknown=occ.unknown, title=f"{args.map}: {length_m(smooth, grid):.2f} m")
        print(f"wrote {args.png}")
    return status
