"""``stereonav history``: each metric's trend across the runs in the results store."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from sim.cli.run import add_store_options
from stereo.cli.common import bounded_int, format_table

#: Most runs ``--last`` may show side by side.
MAX_LAST = 100


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "history",
        description="Print each metric's trend across the runs of SUITE in the results store "
                    "(every `stereonav run` appends one): the stored runs, then per job and "
                    "metric its values in the last N runs made like the last one (the same "
                    "--max-frames) and the change from the first shown value to the last.")
    p.add_argument("suite", help="suite name, or the path of its file (its name is used)")
    p.add_argument("--last", type=bounded_int(1, MAX_LAST), default=5, metavar="N",
                   help="runs shown (default 5)")
    p.add_argument("--job", default="*", metavar="PATTERN",
                   help="only jobs whose key matches this fnmatch pattern, e.g. 'box-1m-v0/*'")
    p.add_argument("--metric", default="*", metavar="PATTERN",
                   help="only metrics matching this fnmatch pattern, e.g. 'epe_px'")
    p.add_argument("--all-metrics", action="store_true",
                   help="also the per-range-bin metrics")
    add_store_options(p)
    p.set_defaults(func=cmd_history)


def _suite_name(ref: str) -> str:
    if Path(ref).suffix in (".yaml", ".yml") and Path(ref).is_file():
        from sim.harness.suite import load_suite

        return load_suite(ref)[0].name
    return ref


def _change(v: float) -> float | str:
    return "" if math.isnan(v) else v


def cmd_history(args: argparse.Namespace) -> int:
    from sim.harness.store import comparable, load_runs, store_location, trends
    from sim.harness.summary import is_binned
    from stereo.errors import InputFileError

    store = store_location(args.store)
    suite = _suite_name(args.suite)
    runs = load_runs(store, suite)
    if not runs:
        raise InputFileError(f"{store.path}: no runs of suite {suite} (stereonav run {suite} "
                             "appends one)")
    shown = comparable(runs)[-args.last:]
    rows = [[t.key, t.metric, *t.values, _change(t.change)]
            for t in trends(shown, args.job, args.metric)
            if args.all_metrics or not is_binned(t.metric)]
    if not rows:
        raise InputFileError(f"{store.path}: no metric of suite {suite} matches --job "
                             f"{args.job} --metric {args.metric}")
    frames = shown[-1].max_frames
    print(f"suite {suite}: {len(runs)} run(s) in {store.path}; the last {len(shown)} made "
          f"like the last one ({'--max-frames ' + str(frames) if frames else 'untrimmed'})")
    print(format_table(["run", "started (UTC)", "commit", "verdict"],
                       [[f"#{r.id}", r.started,
                         (r.git_commit or "")[:10] + ("+" if r.git_dirty else ""), r.verdict]
                        for r in shown]))
    print()
    print(format_table(["job", "metric", *(f"#{r.id}" for r in shown), "change"], rows))
    return 0
