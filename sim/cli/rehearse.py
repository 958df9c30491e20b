"""``stereonav rehearse``: the Pi workflow on a simulated scenario, before the robot exists."""

from __future__ import annotations

import argparse

from stereo.cli.common import format_table, nonnegative_int, positive_int

EXIT_REHEARSAL_FAILED = 1

HELP = """\
Rehearse the README's Pi workflow on SCENARIO before buying the hardware: render its
calibration session and a drive of the stereo agent (the scenario's resolution, baseline, lens
and noise), run the Pi's own commands on them through fake cameras that serve the rendered
frames (pi calib --fake-from, calibrate, pi stream --fake-from, pi pair, pi live --replay), and
print each step's outcome, the recovered calibration against the truth, the drive's figures and
whether pi live sends the commands the simulator's stereo agent sends on the same frames.
DIR (new or empty) keeps everything: pi.yaml, session/, calib-images/, calib.yaml, drive/,
stream/, paired/, live.jsonl and logs/ (each command's output). Exit status 1 when a step
fails, the calibration misses a tolerance or the commands differ."""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("rehearse", description=HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", metavar="SCENARIO", help="registry id or scenario YAML file "
                   "(its calibration_session:, else the default session)")
    p.add_argument("--out", required=True, metavar="DIR", help="rehearsal folder (new or empty)")
    p.add_argument("--seed", type=nonnegative_int, metavar="S",
                   help="episode seed (default: the scenario's)")
    p.add_argument("--frames", type=positive_int, metavar="N",
                   help="frames of driving at most (default: the scenario's episode, to the "
                        "goal or its time limit; pi stream records them in real time)")
    p.add_argument("--views", type=positive_int, metavar="N",
                   help="calibration views (default: the session's)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from sim.harness.rehearsal import rehearse
    from sim.scenario.loading import load_scenario
    from stereo.atomic import OutputSet
    from stereo.errors import ConfigError
    from stereo.outputs import check_outputs, folder_output

    check_outputs([folder_output("--out", args.out)], inputs=(args.scenario,))
    spec = load_scenario(args.scenario)
    if spec.goal is None:
        raise ConfigError(f"{args.scenario}: goal: an episode needs a goal (x, y) to drive the "
                          "rehearsal's drive to")
    seed = spec.seed if args.seed is None else args.seed

    def said(step) -> None:
        print(f"{'ok  ' if step.ok else 'FAIL'} {step.name:<10} {step.seconds:6.1f} s  "
              f"{step.detail}", flush=True)

    with OutputSet() as outputs:  # the rehearsal folder appears complete, or not at all
        result = rehearse(spec, outputs.folder(args.out), seed=seed, max_steps=args.frames,
                          views=args.views, on_step=said)
    print()
    print(format_table(("step", "command"), [(s.name, s.command) for s in result.steps]))
    if result.calibration is not None:
        print()
        print(format_table(("quantity", "true", "recovered", "error", "tolerance", "unit", ""),
                           [(r.quantity, r.true, r.recovered, r.error, r.tolerance, r.unit,
                             "ok" if r.ok else "FAIL") for r in result.calibration]))
    if result.episode is not None:
        m = result.episode.metrics
        print()
        print(format_table(("termination", "steps", "success", "collision", "SPL", "path m",
                            "min clearance m", "to goal m"),
                           [(result.episode.termination, int(m["steps"]), m["success"],
                             m["collision"], m["spl"], m["path_length_m"],
                             m["min_clearance_m"], m["distance_to_goal_m"])]))
    rows = [(what, c.frames, c.max_dv, c.max_domega, c.status_mismatches,
             "equal" if c.equal else "differ")
            for what, c in (("simulator's agent, same frames", result.versus_agent),
                            ("episode, lossless frames", result.versus_episode))
            if c is not None]
    if rows:
        print()
        print(format_table(("pi live against", "frames", "max |dv| m/s", "max |dω| rad/s",
                            "status differs", ""), rows))
    print()
    print(f"rehearsal {'passed' if result.ok else 'FAILED'}; everything is in {args.out}")
    return 0 if result.ok else EXIT_REHEARSAL_FAILED
