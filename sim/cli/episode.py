"""``stereonav episode``: closed-loop episodes with the stereo or the oracle agent, run with the
scenario's ``agent:`` settings (``--matcher`` overrides its matcher), as a suite's episode check
runs them; a failed episode is classified against the oracle's rerun
(:mod:`sim.episodes.diagnosis`)."""

from __future__ import annotations

import argparse

from stereo.cli.common import format_table, nonnegative_int, positive_int, progress

#: Columns of the per-episode table: (header, metric key); the first three are the seed, the
#: termination and the failure class.
COLUMNS = (
    ("seed", None), ("result", None), ("failure", None), ("steps", "steps"),
    ("time s", "sim_time_s"), ("path m", "path_length_m"), ("SPL", "spl"),
    ("clear m", "min_clearance_m"), ("replans", "replans"), ("occ recall", "occ_recall_mean"),
    ("EPE px", "epe_px_mean"),
    ("step ms", "latency_total_ms"),
)


def register(sub: argparse._SubParsersAction) -> None:
    from sim.scenario.suite_schema import AGENTS

    p = sub.add_parser(
        "episode",
        description="Run N episodes of a scenario with the stereo stack (or the oracle on the "
                    "true map) driving, print a table per episode and a summary.")
    p.add_argument("scenario", help="registry id (stereonav scenarios) or scenario YAML file")
    p.add_argument("--agent", choices=AGENTS, default="stereo",
                   help="stereo: the real stack; oracle: the same planner on the true map")
    p.add_argument("--seed", type=nonnegative_int, default=None,
                   help="seed of the first episode (default: the scenario's); episode i uses "
                        "seed + i")
    p.add_argument("--episodes", type=positive_int, default=1, metavar="N",
                   help="episodes to run")
    p.add_argument("--max-steps", type=positive_int, default=None, metavar="N",
                   help="stop each episode after N steps (default: the scenario's time limit)")
    p.add_argument("--no-variants", action="store_true",
                   help="run the scenario file as written instead of sampling its variants")
    p.add_argument("--calibration", metavar="YAML", default=None,
                   help="calibration the stereo agent uses (default: the scenario's, else the "
                        "true one)")
    p.add_argument("--matcher", metavar="YAML", default=None,
                   help="matcher configuration (stereo.matcher_config.MatcherConfig) for the "
                        "stereo agent, instead of the scenario's agent.matcher")
    p.add_argument("--record", metavar="OUT.rrd", default=None,
                   help="write a Rerun recording (open it with `rerun OUT.rrd`)")
    p.add_argument("--video", metavar="OUT.mp4", default=None,
                   help="write a top-down video of the episodes")
    p.add_argument("--mcap", metavar="OUT.mcap", default=None,
                   help="write the frames, disparity, depth, point clouds, maps, paths and "
                        "poses as ROS 2 messages (Foxglove, ros2 bag play)")
    p.add_argument("--json", metavar="OUT.json", default=None,
                   help="write every episode's metrics as JSON")
    p.add_argument("--frames", metavar="DIR", default=None,
                   help="write the frames the agent acted on, with their truth and the "
                        "commands, as `stereonav render` does (DIR/seed_S/ per episode when "
                        "several; the Pi tools' --fake-from reads it); DIR new or empty")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import json

    import numpy as np

    from sim.episodes.diagnosis import FAILURE_METRICS
    from sim.episodes.runner import EpisodeRecording, run_episode
    from sim.scenario.loading import load_scenario
    from stereo.atomic import OutputSet, write_text_atomic
    from stereo.config import load_config
    from stereo.errors import ConfigError, ImageSizeError
    from stereo.matcher_config import MatcherConfig
    from stereo.outputs import check_outputs, file_output, folder_output

    if args.episodes < 1:
        raise ConfigError(f"--episodes must be at least 1, got {args.episodes}")
    check_outputs([file_output("--record", args.record, (".rrd",)),
                   file_output("--video", args.video, (".mp4",)),
                   file_output("--mcap", args.mcap, (".mcap",)),
                   file_output("--json", args.json, (".json",)),
                   folder_output("--frames", args.frames)],
                  inputs=(args.scenario, args.calibration, args.matcher))
    spec = load_scenario(args.scenario)
    first = spec.seed if args.seed is None else args.seed
    matcher = load_config(MatcherConfig, args.matcher) if args.matcher else None
    if args.agent == "stereo":  # the range must fit the images before anything runs
        w, h = spec.rig.resolution
        try:
            spec.agent.resolve(matcher=matcher).matcher.check_image_size(w, h)
        except ImageSizeError as exc:
            which = f"--matcher {args.matcher}" if args.matcher else "agent.matcher"
            raise ImageSizeError(f"{args.scenario}: {which} at rig.resolution {w}x{h}: "
                                 f"{exc}") from None
    results = []
    # --record, --video, --json and --frames: all of them or none
    with OutputSet() as outputs, EpisodeRecording(
            record=args.record, video=args.video, episodes=args.episodes, mcap=args.mcap,
            frames=outputs.folder(args.frames) if args.frames else None,
            fps=1.0 / spec.episode.control_dt) as recording:
        for i in progress(range(args.episodes), total=args.episodes,
                          desc=f"{spec.name} ({args.agent})"):
            results.append(run_episode(
                spec, agent=args.agent, seed=first + i, max_steps=args.max_steps,
                randomize=not args.no_variants, calibration=args.calibration,
                matcher=matcher, recording=recording))
        if args.json:
            write_text_atomic(args.json, json.dumps(
                [{"scenario": r.scenario, "agent": r.agent, "seed": r.seed,
                  "termination": r.termination, "failure": r.failure or None,
                  "oracle_termination": r.oracle.termination if r.oracle else None,
                  "diagnosis": r.diagnosis, **r.metrics}
                 for r in results], indent=2))
    rows = []
    for r in results:
        m = r.metrics
        rows.append([m.get(key, float("nan")) if key else "" for _, key in COLUMNS])
        rows[-1][:3] = [r.seed, r.termination, r.failure or "-"]
    print(format_table([h for h, _ in COLUMNS], rows))
    for r in results:
        if r.collision is not None:
            c = r.collision
            print(f"seed {r.seed}: collided with {c.what} at ({c.where[0]:.2f}, "
                  f"{c.where[1]:.2f}) m, t = {c.t:.1f} s")
        if r.diagnosis:
            print(f"seed {r.seed}: {r.diagnosis}")
    ms = [r.metrics for r in results]
    success = float(np.mean([m["success"] for m in ms]))
    summary = {
        "episodes": len(ms), "success rate": success,
        "collision rate": float(np.mean([m["collision"] for m in ms])),
        **{f"{cls} failures": float(np.mean([m[key] for m in ms]))
           for cls, key in FAILURE_METRICS.items()},
        "mean SPL": float(np.mean([m["spl"] for m in ms])),
        "mean path m": float(np.mean([m["path_length_m"] for m in ms])),
        "mean step ms": float(np.nanmean([m.get("latency_total_ms", np.nan) for m in ms]))
        if any("latency_total_ms" in m for m in ms) else float("nan"),
    }
    print()
    print(format_table(list(summary), [list(summary.values())]))
    if args.record:
        print(f"recording: {args.record} (open with: rerun {args.record})")
    if args.video:
        print(f"video: {args.video}")
    if args.mcap:
        print(f"mcap: {args.mcap}")
    return 0
