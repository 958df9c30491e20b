"""``stereonav calib-session``: render a simulated calibration session and optionally check it."""

from __future__ import annotations

import argparse

from stereo.cli.common import format_table, nonnegative_int, positive_int, progress

EXIT_CHECK_FAILED = 1


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calib-session",
        description="Render the calibration session of SCENARIO (a file or registry id with a "
                    "calibration_session: block): chessboard pairs through the scenario's lens "
                    "model in DIR/left/NNN.png and DIR/right/NNN.png, and the true calibration "
                    "in DIR/true_calibration.yaml. With --check, calibrate DIR the way "
                    "'stereonav calibrate' does, write DIR/recovered_calibration.yaml and print "
                    "recovered vs true; exit status 1 when a tolerance fails.")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file or registry id, e.g. "
                   "calib-session-v0")
    p.add_argument("--out", required=True, metavar="DIR",
                   help="folder to write the session to (new or empty)")
    p.add_argument("--check", action="store_true",
                   help="calibrate the rendered session and compare with the truth")
    p.add_argument("--seed", type=nonnegative_int, metavar="S",
                   help="scenario seed (textures, sensor noise and, unless the session sets "
                        "its own, the board poses)")
    p.add_argument("--views", type=positive_int, metavar="N",
                   help="number of board poses (default: the scenario's "
                        "calibration_session.views)")
    p.set_defaults(func=run_calib_session)


def run_calib_session(args: argparse.Namespace) -> int:
    from functools import partial

    from sim.scenario.loading import load_scenario
    from sim.world.calib_session import render_session, run_calibration_check
    from sim.world.rig import SimStereoRig
    from stereo.atomic import OutputSet
    from stereo.config import parse_config
    from stereo.errors import ConfigError
    from stereo.outputs import check_outputs, folder_output

    check_outputs([folder_output("--out", args.out)])
    spec = load_scenario(args.scenario)
    session = spec.calibration_session
    if session is None:
        raise ConfigError(f"{args.scenario}: no calibration_session: block (try "
                          "calib-session-v0 or see scenarios/calib_session.yaml)")
    if args.views is not None:
        session = parse_config(type(session), {**session.model_dump(), "views": args.views},
                               source="--views")
        spec = spec.model_copy(update={"calibration_session": session})
    # The session (and --check's recovered calibration) goes to a temporary folder beside
    # --out, renamed onto it once complete: never a mixture with an older session.
    with OutputSet() as outputs:
        staged = outputs.folder(args.out)
        with SimStereoRig(spec, seed=args.seed, truth=False) as rig:
            names = render_session(rig, staged, progress=partial(progress, desc="rendering"))
        outcome = run_calibration_check(staged, session,
                                        progress=partial(progress, desc="chessboards")
                                        ) if args.check else None
    print(f"{len(names)} chessboard pairs ({session.board_cols}x{session.board_rows} inner "
          f"corners, {session.square * 1000:g} mm squares) written to {args.out}")
    if outcome is None:
        return 0
    report = outcome.result.report
    print(f"calibration used {len(report.used)} of {len(report.views)} detected pairs; "
          f"RMS {report.rms_stereo_px:.3f} px")
    rows = [(r.quantity, r.true, r.recovered, r.error, r.tolerance, r.unit,
             "ok" if r.ok else "FAIL") for r in outcome.rows]
    print(format_table(("quantity", "true", "recovered", "error", "tolerance", "unit", ""), rows))
    if outcome.passed:
        print("all within tolerance")
        return 0
    print("outside tolerance: " + ", ".join(r.quantity for r in outcome.failures))
    return EXIT_CHECK_FAILED
