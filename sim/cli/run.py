"""``stereonav run``: regression suites; ``stereonav tune``: matcher parameters against truth."""

from __future__ import annotations

import argparse

from stereo.cli.common import (
    bounded_int,
    format_table,
    nonnegative_int,
    positive_float,
    positive_int,
    progress,
)

EXIT_REGRESSION = 1
#: Most worker processes a run or tune may start (each renders and matches on its own).
MAX_JOBS = 256


def register(sub: argparse._SubParsersAction) -> None:
    from sim.harness.thresholds import K
    from sim.harness.tune import OBJECTIVES
    from stereo.matcher_config import SGBM_BACKENDS

    p = sub.add_parser(
        "run",
        description="Run a suite of scenarios and checks, compare every metric with the "
                    "scenario's thresholds and the suite's baseline, and print a table per "
                    "scenario and the suite's aggregate. Exit status 1 names every failed "
                    "job, missed threshold and regression.")
    p.add_argument("suite", nargs="?", default="smoke",
                   help="suite name (scenarios/suites/NAME.yaml) or path (default: smoke)")
    p.add_argument("--jobs", type=bounded_int(1, MAX_JOBS), default=2,
                   help="parallel jobs (local processes, or CPUs of a local Ray cluster)")
    p.add_argument("--executor", choices=("local", "ray"), default="local",
                   help="local process pool (default) or Ray tasks")
    p.add_argument("--address", help="Ray cluster address (e.g. auto, ray://host:10001); "
                                     "default: start a local cluster of --jobs CPUs")
    p.add_argument("--report", metavar="DIR", help="write DIR/index.html and DIR/results.json")
    p.add_argument("--results", metavar="FILE",
                   help="results.json kept current while running (default: DIR/results.json "
                        "with --report, else out/runs/SUITE/results.json)")
    p.add_argument("--baseline", metavar="FILE",
                   help="baseline file (default: scenarios/baselines/SUITE.json)")
    p.add_argument("--update-baseline", action="store_true",
                   help="rewrite the baseline with this run's metrics (refused when a job "
                        "failed or a threshold was missed, unless --force)")
    p.add_argument("--force", action="store_true",
                   help="with --update-baseline: write it even when the run has problems")
    p.add_argument("--max-frames", type=positive_int, metavar="N",
                   help="cap stereo frames and episode steps per job (a quick, trimmed run; "
                        "calibration sessions keep their views)")
    p.add_argument("--all-metrics", action="store_true",
                   help="also print the per-range-bin metrics (always in the report)")
    p.add_argument("--junit", metavar="FILE",
                   help="also write JUnit XML: a test case per job, failing with its problems")
    where = p.add_mutually_exclusive_group()
    add_store_options(where)
    where.add_argument("--no-store", action="store_true",
                       help="do not append this run to the results store")
    p.add_argument("--seeds", type=positive_int, metavar="N",
                   help="run every job with N seeds from its own (s .. s+N-1): the spread "
                        "over seeds, held to the same thresholds")
    p.add_argument("--derive-thresholds", nargs="?", const="", metavar="FILE",
                   help="with --seeds N (N >= 2): write each job's thresholds, K standard "
                        "deviations beyond the mean over the seeds in the worse direction "
                        "(rates: the worst seen), to FILE (default: the file the suite's "
                        "thresholds: names)")
    p.add_argument("--k", type=positive_float, default=K, metavar="K",
                   help=f"standard deviations for --derive-thresholds (default {K:g})")
    p.set_defaults(func=cmd_run)

    t = sub.add_parser(
        "tune",
        description="Render the frames of a suite's stereo checks once, then search the "
                    "matcher's parameters (block size, P1/P2, uniqueness, number of "
                    "disparities, WLS lambda/sigma) with a seeded random search and successive "
                    "halving. Writes the best configuration as YAML (for --config of the "
                    "disparity command, or a suite's matcher:) and the table of trials, and "
                    "prints how much each parameter matters and the AUC of the WLS confidence "
                    "against bad-2 pixels.")
    t.add_argument("suite", nargs="?", default="smoke", help="suite name or path (default: smoke)")
    t.add_argument("--out", required=True, metavar="FILE", help="best MatcherConfig, YAML")
    t.add_argument("--trials-csv", metavar="FILE",
                   help="table of trials (default: OUT with .trials.csv)")
    t.add_argument("--trials", type=positive_int, default=24, help="sampled configurations")
    t.add_argument("--seed", type=nonnegative_int, default=0, help="search seed")
    t.add_argument("--objective", default="bad2_pct",
                   choices=OBJECTIVES,
                   help="what to minimise (missing pixels count as errors)")
    t.add_argument("--base", metavar="FILE",
                   help="MatcherConfig YAML for the fields not searched (default: defaults)")
    t.add_argument("--backend", choices=SGBM_BACKENDS,
                   help="backend to tune (default: the base config's, sgbm+wls)")
    t.add_argument("--jobs", type=bounded_int(1, MAX_JOBS), default=2,
                   help="parallel worker processes")
    t.add_argument("--max-frames", type=positive_int, metavar="N",
                   help="cap frames per stereo check")
    t.set_defaults(func=cmd_tune)


def _print_outcome(outcome, all_metrics: bool) -> None:
    from sim.harness import summary

    ev = outcome.evaluation
    for scen, verdicts in summary.by_scenario(ev).items():
        shown = [v for v in verdicts if all_metrics or not summary.is_binned(v.metric)]
        print(f"\n{scen}")
        print(format_table(
            ["check", "metric", "value", "threshold", "baseline", "status"],
            [[v.key.rsplit("/", 1)[1], v.metric, v.value, str(v.bound or ""),
              "" if v.baseline is None else v.baseline, v.status] for v in shown]))
    agg = [a for a in summary.aggregate(ev) if all_metrics or not summary.is_binned(a.metric)]
    if agg:
        print(f"\nsuite {outcome.suite.name}: aggregate over the jobs outside the sweep")
        print(format_table(
            ["check", "metric", "jobs", "mean", "worst", "worst job", "thresholds met"],
            [[a.check, a.metric, a.n, a.mean, a.worst if a.worst_key else "", a.worst_key,
              f"{a.passed}/{a.bounded}" if a.bounded else ""] for a in agg]))
    headers, rows = summary.timing_rows(outcome.run.pairs())
    if rows:
        print("\ntime per check")
        print(format_table(headers, rows))


def add_store_options(p: argparse.ArgumentParser | argparse._ActionsContainer) -> None:
    """``--store``, shared by ``run`` and ``history``."""
    p.add_argument("--store", metavar="FILE",
                   help="results store, SQLite (default: $STEREONAV_STORE, else "
                        "$XDG_DATA_HOME/stereonav/results.sqlite, i.e. "
                        "~/.local/share/stereonav/results.sqlite)")


def cmd_run(args: argparse.Namespace) -> int:
    from sim.harness.regression import run_regression
    from sim.harness.store import store_location

    store = None if args.no_store else store_location(args.store)

    outcome = run_regression(
        args.suite, executor=args.executor, jobs=args.jobs, address=args.address,
        report_dir=args.report, results_path=args.results, baseline_path=args.baseline,
        update_baseline=args.update_baseline, force=args.force, max_frames=args.max_frames,
        store=store, junit_path=args.junit,
        seeds=args.seeds, derive_thresholds=args.derive_thresholds is not None,
        thresholds_out=args.derive_thresholds or None, k=args.k,
        progress=lambda it, total, desc: progress(it, total=total, desc=desc))
    _print_outcome(outcome, args.all_metrics)
    if args.derive_thresholds is not None:
        return _print_derived(outcome, args.update_baseline)
    run = outcome.run
    print(f"\n{len(run.results)}/{len(run.jobs)} jobs in {run.wall_s:.1f} s "
          f"({run.executor}, {args.jobs} {'jobs' if args.executor == 'local' else 'CPUs'}); "
          f"results: {outcome.results_path}")
    if outcome.report_path:
        print(f"report: {outcome.report_path}")
    if store is not None and run.complete and outcome.write_error is None:
        print(f"appended to the results store {store.path} (stereonav history "
              f"{outcome.suite.name})")
    if outcome.baseline_written:
        print(f"baseline written: {outcome.baseline_path}")
        for key in outcome.baseline_kept:
            print(f"  kept the previous entry of {key} (the job failed)")
    elif outcome.baseline_refused:
        print(f"baseline not written: {outcome.baseline_path} would record a run with the "
              "problems below (--force writes it anyway)")
    elif outcome.baseline is None:
        if not args.update_baseline:  # else it could not be written: raised below
            print(f"no baseline at {outcome.baseline_path} (create it with --update-baseline)")
    else:
        from sim.harness.runner import versions

        now = versions()
        changed = [f"{k} {v} -> {now.get(k, 'absent')}"
                   for k, v in outcome.baseline.versions.items() if now.get(k) != v]
        if changed:
            print(f"note: the baseline was made with other versions ({', '.join(changed)}): "
                  "metrics need not agree bit for bit")
    problems = outcome.evaluation.problems()
    if problems:
        print(f"\nFAIL: {len(problems)} problem(s)")
        for line in problems:
            print(f"  {line}")
    elif outcome.write_error is None:
        print("\nPASS")
    if outcome.write_error is not None:  # the run is shown above; the files are not written
        raise outcome.write_error
    return EXIT_REGRESSION if problems else 0


def _print_derived(outcome, update_baseline: bool) -> int:
    """The thresholds a --derive-thresholds run proposed (and what it misses of the scenarios'
    and the checks' own thresholds); 1 when none were written."""
    run, spec = outcome.run, outcome.derived
    print(f"\n{len(run.results)}/{len(run.jobs)} jobs in {run.wall_s:.1f} s")
    problems = outcome.evaluation.problems()
    if problems:
        print(f"\nmissed thresholds of the scenarios and checks ({len(problems)} job(s), "
              "none derived for them):")
        for line in problems:
            print(f"  {line}")
    if update_baseline:
        print(f"baseline {'written' if outcome.baseline_written else 'NOT written'}: "
              f"{outcome.baseline_path}" + ("" if outcome.baseline_written or not
                                           outcome.baseline_refused else " (--force)"))
    if spec is None:
        failed = outcome.evaluation.failed_jobs
        print(f"\nFAIL: no thresholds written to {outcome.derived_path}: "
              f"{len(failed) or 'some'} job(s) did not complete")
        for key, err in failed:
            print(f"  {key}: job failed: {err}")
        if outcome.write_error is not None:
            raise outcome.write_error
        return EXIT_REGRESSION
    print(f"\nthresholds written: {outcome.derived_path}: "
          f"{sum(len(m) for m in spec.jobs.values())} bounds on {len(spec.jobs)} jobs, "
          f"{spec.k:g} std beyond the mean over {spec.seeds} seeds in the worse direction "
          "(rates: the worst seen)")
    return 0


def cmd_tune(args: argparse.Namespace) -> int:
    from pathlib import Path

    from sim.harness import tune
    from sim.harness.suite import expand_jobs, load_suite
    from stereo.atomic import OutputSet
    from stereo.config import load_config
    from stereo.matcher_config import MatcherConfig
    from stereo.outputs import check_outputs, file_output

    out = Path(args.out)
    csv_path = (Path(args.trials_csv) if args.trials_csv
                else out.with_suffix(".trials.csv") if out.suffix else None)  # else --out fails
    check_outputs([file_output("--out", out, (".yaml", ".yml")),
                   file_output("--trials-csv", csv_path, (".csv",))],
                  inputs=(args.base,))
    suite, path = load_suite(args.suite)
    base = load_config(MatcherConfig, args.base) if args.base else MatcherConfig()
    if args.backend:
        base = base.model_copy(update={"backend": args.backend})
    frames = tune.collect_frames(
        expand_jobs(suite, path), args.max_frames,
        progress=lambda it, n: progress(it, total=n, desc="rendering"))
    result = tune.tune(frames, trials=args.trials, seed=args.seed, objective=args.objective,
                       base=base, jobs=args.jobs,
                       progress=lambda it, n: progress(it, total=n, desc="trials"))
    with OutputSet():  # both or neither
        tune.write_outputs(result, out, csv_path)
    headers, rows = tune.trials_table(result)
    print(format_table(headers, rows))
    print(f"\nhow much each parameter matters (share of the {result.objective} variance it "
          f"explains over {len(result.trials)} trials):")
    print(format_table(["parameter", "eta^2"],
                       sorted(result.importance.items(), key=lambda kv: -(kv[1] or 0))))
    auc = result.confidence_auc
    verdict = ("no confidence map (backend without the right matcher)" if auc != auc else
               "predicts error" if auc >= 0.7 else "weakly predicts error" if auc > 0.55
               else "does not predict error")
    print(f"\nWLS confidence vs bad-2 pixels: AUC {auc:.3f} ({verdict})")
    print(f"best: trial {result.best.index}, {result.objective} {result.best.objective:.4g} "
          f"(default {result.reference.objective:.4g}) over {result.frames} frames")
    print(f"wrote {out} and {csv_path}")
    return 0
