"""The HTML report of a run: one self-contained page (images embedded as base64 PNG, no external
URL) plus ``results.json``, written atomically into the report folder.

Sections: verdict and problems, the suite aggregate, a metric table per scenario coloured by
status (pass / fail = misses its threshold / regress = worse than the baseline / info), time per
check with the latency breakdown, the sensitivity sweep's plots, then each job's pictures.
With the results store's runs of the suite, ``trends.html`` (linked from the page) plots each
metric across the stored runs made like this one (:func:`render_trends`).
"""

from __future__ import annotations

import html
import math
import os
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path

from sim.harness import figures, summary
from sim.harness.checks import CheckResult
from sim.harness.runner import SuiteRun
from sim.harness.store import StoredRun, comparable, trends
from sim.harness.suite import Job
from sim.harness.verdicts import Evaluation
from sim.scenario.suite_schema import SWEEP_AXES, SuiteSpec
from stereo.atomic import write_text_atomic
from stereo.html_page import CSS as _CSS
from stereo.html_page import img as _img
from stereo.html_page import table as _table


def _job_figures(job: Job, result: CheckResult) -> list[str]:
    """The job's pictures: drawn already by the worker (PNG bytes) or drawn here from data."""
    drawn = {k: v for k, v in result.artifacts.items() if isinstance(v, bytes)}
    drawn |= figures.draw_artifacts({k: v for k, v in result.artifacts.items()
                                     if not isinstance(v, bytes)}, job.key)
    return [_img(png, name) for name, png in drawn.items()]


def _latency_section(pairs: Sequence[tuple[Job, CheckResult]]) -> str:
    headers, rows = summary.timing_rows(pairs)
    stages = headers[4:]
    parts = [_table(headers, rows)]
    if stages and rows:
        # the stack's and the simulator's stages; drawing the report's pictures is not one
        series = {s[:-2]: [r[4 + i] if r[4 + i] != "" else math.nan for r in rows]
                  for i, s in enumerate(stages) if s != "figures s"}
        parts.append(_img(figures.latency([r[0] for r in rows], series,
                                          "latency breakdown per stage"), "latency"))
    return "".join(parts)


#: What a sweep's plot shows, where the jobs produced it: depth bias and disparity error,
#: occupancy against the true map, and the closed loop's outcome and its failures' classes.
SWEEP_METRICS = ("depth_bias_pct", "epe_px", "bad2_pct", "occ_iou", "occ_precision",
                 "occ_recall", "success_rate", "collision_rate", "spl",
                 "failure_calibration_rate", "failure_perception_rate", "failure_planning_rate")


def _sweep_section(suite: SuiteSpec, pairs: Sequence[tuple[Job, CheckResult]]) -> str:
    if suite.sweep is None:
        return ""
    axis = suite.sweep.axis
    # metric -> job group (the key without the sweep value) -> [(axis value, metric value)]
    points: dict[str, dict[str, list[tuple[float, float]]]] = defaultdict(
        lambda: defaultdict(list))
    for job, result in pairs:
        if job.sweep is None or not result.ok:
            continue
        group = job.key.split("@", 1)[0]
        for metric in SWEEP_METRICS:
            if metric in result.metrics:
                points[metric][group].append((job.sweep[1], result.metrics[metric]))
    series = {m: {g: tuple(zip(*sorted(pts), strict=True)) for g, pts in groups.items()}
              for m in SWEEP_METRICS if (groups := points.get(m))}
    if not series:
        return ""
    return (f"<h2>Sensitivity sweep: {html.escape(axis)}</h2>"
            + _img(figures.panels(f"{axis} ({SWEEP_AXES[axis]})", series,
                                  f"effect of {axis} ({SWEEP_AXES[axis]})"), f"sweep {axis}"))


def render_html(suite: SuiteSpec, run: SuiteRun, evaluation: Evaluation,
                with_trends: bool = False) -> str:
    """The report page as a string (linking to ``trends.html`` when ``with_trends``)."""
    pairs = run.pairs()
    problems = evaluation.problems()
    state = "complete" if run.complete else f"INCOMPLETE ({len(run.results)}/{len(run.jobs)} jobs)"
    verdict = ('<span class="ok">PASS</span>' if not problems and run.complete
               else f'<span class="bad">{"FAIL" if problems else "INCOMPLETE"}</span>')
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>stereonav: {html.escape(suite.name)}</title><style>{_CSS}</style></head><body>",
        f"<h1>Suite {html.escape(suite.name)}</h1>",
        f"<p>{html.escape(suite.description)}</p>",
        f"<p class='verdict'>{verdict}</p>",
        f"<p>Run {state} on executor <b>{html.escape(run.executor)}</b> in {run.wall_s:.1f} s "
        f"(started {html.escape(run.started)}).</p>",
    ]
    if with_trends:
        parts.append('<p><a href="trends.html">Trends across the stored runs</a></p>')
    if problems:
        parts.append("<h2>Problems</h2><ul>" + "".join(
            f"<li>{html.escape(p)}</li>" for p in problems) + "</ul>")

    parts.append("<h2>Suite aggregate</h2><p>Over the jobs outside the sweep.</p>")
    agg = summary.aggregate(evaluation)

    def agg_table(rows: list) -> str:
        return _table(
            ["check", "metric", "jobs", "mean", "worst", "worst job", "better", "thresholds met"],
            [[a.check, a.metric, a.n, a.mean, "" if not a.worst_key else a.worst, a.worst_key,
              a.direction or "", f"{a.passed}/{a.bounded}" if a.bounded else ""] for a in rows],
            [("fail" if a.passed < a.bounded else "pass") if a.bounded else "info"
             for a in rows], left=2)

    parts.append(agg_table([a for a in agg if not summary.is_binned(a.metric)]))
    binned = [a for a in agg if summary.is_binned(a.metric)]
    if binned:
        parts.append("<details><summary>per range bin</summary>" + agg_table(binned)
                     + "</details>")

    parts.append("<h2>Metrics per scenario</h2>")
    for scen, verdicts in summary.by_scenario(evaluation).items():
        parts.append(f"<h3>{html.escape(scen)}</h3>")
        parts.append(_table(
            ["check", "metric", "value", "threshold", "baseline", "status"],
            [[v.key.rsplit("/", 1)[1], v.metric, v.value, str(v.bound or ""),
              "" if v.baseline is None else v.baseline, v.status] for v in verdicts],
            [v.status for v in verdicts], left=2))
    failed = [(j, r) for j, r in pairs if not r.ok]
    if failed:
        parts.append("<h2>Failed jobs</h2>")
        for job, result in failed:
            parts.append(f"<details><summary>{html.escape(job.key)}: "
                         f"{html.escape(result.error or '')}</summary>"
                         f"<pre>{html.escape(result.traceback or '')}</pre></details>")

    diagnosed = [(j, r.artifacts["diagnoses"]) for j, r in pairs if r.artifacts.get("diagnoses")]
    if diagnosed:
        parts.append("<h2>Failed episodes</h2><p>Each classified against the oracle's rerun of "
                     "the same seed: perception, planning/control or calibration.</p><ul>")
        parts += [f"<li><b>{html.escape(j.key)}</b>: {html.escape(d)}</li>"
                  for j, ds in diagnosed for d in ds]
        parts.append("</ul>")

    parts.append("<h2>Time per check</h2>")
    parts.append(_latency_section(pairs))
    parts.append(_sweep_section(suite, pairs))

    parts.append("<h2>Pictures</h2>")
    for job, result in pairs:
        imgs = _job_figures(job, result)
        if imgs:
            parts.append(f"<h3>{html.escape(job.key)}</h3>" + "".join(imgs))
    parts.append("</body></html>")
    return "\n".join(parts)


#: Most runs the trend page plots, and the runs its table shows.
TREND_RUNS = 30
TREND_TABLE_RUNS = 5


def render_trends(suite: SuiteSpec, runs: Sequence[StoredRun]) -> str:
    """The trend page: the stored runs made like the last one (same ``--max-frames``), one
    figure per check kind (a panel per metric, a line per job, against the run's number), and
    the table ``stereonav history`` prints."""
    shown = comparable(runs)[-TREND_RUNS:]
    series = [t for t in trends(shown) if not summary.is_binned(t.metric)]
    ids = [r.id for r in shown]
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>stereonav: {html.escape(suite.name)} trends</title><style>{_CSS}</style>"
        "</head><body>",
        f"<h1>Suite {html.escape(suite.name)}: trends</h1>",
        f"<p><a href='index.html'>This run's report</a>. The last {len(shown)} stored runs "
        f"made like this one (of {len(runs)} runs of the suite in the store; runs with another "
        "--max-frames are left out).</p>",
        _table(["run", "started (UTC)", "commit", "verdict", "max frames"],
               [[f"#{r.id}", r.started, (r.git_commit or "")[:10] + ("+" if r.git_dirty else ""),
                 r.verdict, "" if r.max_frames is None else r.max_frames] for r in shown],
               ["pass" if r.verdict == "PASS" else "fail" for r in shown], left=4),
    ]
    for kind in dict.fromkeys(t.kind for t in series):
        panels: dict[str, dict[str, tuple[Sequence[float], Sequence[float]]]] = defaultdict(dict)
        for t in series:
            if t.kind == kind:
                panels[t.metric][t.key] = (ids, t.values)
        parts.append(f"<h2>{html.escape(kind or 'unknown')} checks</h2>")
        parts.append(_img(figures.panels("run", panels, f"{kind} metrics per run",
                                         integer_x=True), f"trends {kind}"))
    last = shown[-TREND_TABLE_RUNS:]
    parts.append(f"<h2>Last {len(last)} runs</h2>")
    parts.append(_table(["job", "metric", *(f"#{r.id}" for r in last), "change"],
                        [[t.key, t.metric, *t.values, t.change]
                         for t in trends(last) if not summary.is_binned(t.metric)], left=2))
    parts.append("</body></html>")
    return "\n".join(parts)


def write_report(out_dir: str | os.PathLike[str], suite: SuiteSpec, run: SuiteRun,
                 evaluation: Evaluation, stored: Sequence[StoredRun] | None = None) -> Path:
    """Write ``index.html`` and ``results.json`` into ``out_dir``, and ``trends.html`` from
    ``stored`` (the suite's runs in the results store, this one last) when given; returns
    the page's path."""
    out = Path(out_dir)
    run.save(out / "results.json")
    page = out / "index.html"
    write_text_atomic(page, render_html(suite, run, evaluation, with_trends=bool(stored)))
    if stored:
        write_text_atomic(out / "trends.html", render_trends(suite, stored))
    return page
