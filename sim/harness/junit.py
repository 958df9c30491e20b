"""JUnit XML of a judged run (``stereonav run --junit FILE``), for CI systems.

One ``<testsuite>`` named after the suite; one ``<testcase>`` per job (``classname`` its
scenario, ``name`` its check, ``time`` its total seconds, each metric a ``<property>``). A job
that raised is an ``<error>`` with the job's traceback; a job with missed thresholds,
regressions or missing metrics is a ``<failure>`` whose text lists those problem lines (the
lines ``stereonav run`` prints). A problem that names no job (none today) fails one more test
case, ``suite``. Jobs an interrupted run never finished are ``<skipped>``.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

from sim.harness.runner import SuiteRun
from sim.harness.verdicts import Evaluation
from stereo.atomic import write_text_atomic


def _first_line(text: str) -> str:
    return text.strip().splitlines()[0] if text.strip() else ""


def junit_xml(run: SuiteRun, evaluation: Evaluation) -> str:
    """The document as a string."""
    problems = evaluation.problems()
    claimed: set[int] = set()
    root = ET.Element("testsuites")
    suite = ET.SubElement(root, "testsuite", name=run.suite, timestamp=run.started,
                          time=f"{run.wall_s:.3f}")
    counts = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}
    for i, job in enumerate(run.jobs):
        case = ET.SubElement(suite, "testcase", classname=job.key.rsplit("/", 1)[0],
                             name=job.key.rsplit("/", 1)[1])
        counts["tests"] += 1
        result = run.results.get(i)
        if result is None:
            ET.SubElement(case, "skipped", message="not run (the run was interrupted)")
            counts["skipped"] += 1
            continue
        case.set("time", f"{result.timings.get('total', 0.0):.3f}")
        props = ET.SubElement(case, "properties")
        for metric, value in sorted(result.metrics.items()):
            ET.SubElement(props, "property", name=metric, value=f"{float(value):.9g}")
        mine = [n for n, line in enumerate(problems) if line.startswith(f"{job.key}: ")]
        claimed.update(mine)
        if not result.ok:
            error = ET.SubElement(case, "error", message=_first_line(result.error or "failed"))
            error.text = result.traceback or result.error or ""
            counts["errors"] += 1
        elif mine:
            failure = ET.SubElement(case, "failure", message=problems[mine[0]])
            failure.text = "\n".join(problems[n] for n in mine)
            counts["failures"] += 1
    rest = [line for n, line in enumerate(problems) if n not in claimed]
    if rest:
        case = ET.SubElement(suite, "testcase", classname=run.suite, name="suite")
        failure = ET.SubElement(case, "failure", message=rest[0])
        failure.text = "\n".join(rest)
        counts["tests"] += 1
        counts["failures"] += 1
    for name, n in counts.items():
        suite.set(name, str(n))
    root.attrib.update({k: suite.get(k) for k in ("tests", "failures", "errors")})
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, "unicode") + "\n"


def write_junit(path: str | os.PathLike[str], run: SuiteRun, evaluation: Evaluation) -> None:
    write_text_atomic(Path(path), junit_xml(run, evaluation))
