"""Baseline files (``scenarios/baselines/<suite>.json``): the metrics a suite is held to.

Format::

    {"format": 1, "suite": "smoke", "created": "...", "versions": {...},
     "metrics": {"<job key>": {"<metric>": value, ...}, ...}}

NaN and infinities are written as the strings "nan", "inf", "-inf" (JSON has no such numbers).
"""

from __future__ import annotations

import json
import os
from collections.abc import Collection
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from sim.harness.runner import SuiteRun, json_float, metrics_of, versions
from sim.harness.suite import BASELINES_DIR
from stereo.atomic import write_text_atomic
from stereo.errors import InputFileError

BASELINE_FORMAT = 1


@dataclass(frozen=True)
class Baseline:
    suite: str
    metrics: dict[str, dict[str, float]]
    versions: dict[str, str]
    path: Path | None = None


def default_baseline_path(suite: str) -> Path:
    return BASELINES_DIR / f"{suite}.json"


def load_baseline(path: str | os.PathLike[str]) -> Baseline | None:
    """The baseline at ``path``; None when the file does not exist yet."""
    p = Path(path)
    if not p.exists():
        return None
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
        metrics = {key: metrics_of({"metrics": m}) for key, m in data["metrics"].items()}
        return Baseline(str(data["suite"]), metrics, dict(data.get("versions", {})), p)
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise InputFileError(f"{p}: not a stereonav baseline file "
                             f"({type(exc).__name__}: {exc})") from None


def write_baseline(run: SuiteRun, path: str | os.PathLike[str],
                   previous: Baseline | None = None,
                   only: Collection[str] | None = None) -> list[str]:
    """Write the metrics of ``run``'s successful jobs as the new baseline, atomically.

    Jobs that failed keep their previous baseline entries (returned, so the caller can say so);
    entries of jobs no longer in the suite are dropped. only: the job keys to record (None:
    every job; a run over extra seeds records the suite's own)."""
    metrics: dict[str, dict[str, float | str]] = {}
    kept = []
    for i, job in enumerate(run.jobs):
        if only is not None and job.key not in only:
            continue
        result = run.results.get(i)
        if result is not None and result.ok:
            metrics[job.key] = {k: json_float(float(v)) for k, v in sorted(result.metrics.items())}
        elif previous is not None and job.key in previous.metrics:
            metrics[job.key] = {k: json_float(v) for k, v in previous.metrics[job.key].items()}
            kept.append(job.key)
    doc = {"format": BASELINE_FORMAT, "suite": run.suite,
           "created": datetime.now(UTC).isoformat(timespec="seconds"),
           "versions": versions(), "metrics": metrics}
    write_text_atomic(Path(path), json.dumps(doc, indent=1) + "\n")
    return kept
