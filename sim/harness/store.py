"""The results store: every ``stereonav run`` appends its run to one SQLite file, so a metric's
trend across runs (``stereonav history SUITE``, the report's ``trends.html``) can be read back.

Where it lives (:func:`store_location`): ``--store PATH``, else ``$STEREONAV_STORE``, else
``$XDG_DATA_HOME/stereonav/results.sqlite`` (``~/.local/share/stereonav/results.sqlite``): one
store per user, whatever folder a run starts in; each run records the git commit it ran.

Schema, version :data:`SCHEMA_VERSION` (``PRAGMA user_version``; ``PRAGMA application_id`` marks
the file as a stereonav store)::

    runs(id, run_id, suite, suite_file, started, recorded, wall_s, executor, workers,
         max_frames, git_commit, git_dirty, versions, verdict, problems)
    jobs(run, key, scenario, kind, status, error)        -- status: ok / failed
    metrics(run, key, metric, value, status)             -- status: pass / fail / regress / info

Times are UTC (ISO 8601), ``versions`` is the JSON of the versions a baseline records,
``git_commit``/``git_dirty`` are NULL when the project is not a git checkout, and a NaN value is
stored as NULL (SQLite has no NaN). A file of a newer schema version, of another application, or
damaged (a truncated copy) is refused with an error naming it.

A run is appended in ONE transaction, committed only once the run completed and its other
outputs were written (:func:`appending`): an interrupted or failed run leaves the store as it
was (SQLite's rollback journal undoes a transaction a killed process left open).

This module imports only the standard library (``stereonav history`` stays fast).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import sqlite3
import subprocess
import urllib.parse
import uuid
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from fnmatch import fnmatchcase
from pathlib import Path
from typing import TYPE_CHECKING

from stereo.errors import InputFileError, OutputError

if TYPE_CHECKING:
    from sim.harness.runner import SuiteRun
    from sim.harness.verdicts import Evaluation

SCHEMA_VERSION = 1
#: ``PRAGMA application_id`` of a stereonav store ("SNAV").
APPLICATION_ID = 0x534E4156
#: Endings a store file may have.
SUFFIXES = (".sqlite", ".sqlite3", ".db")
ENV_VAR = "STEREONAV_STORE"
#: How long a run waits for another process that is appending at the same time, s.
BUSY_TIMEOUT_S = 30.0
#: The project checkout (where a git commit is looked up).
PROJECT_ROOT = Path(__file__).resolve().parents[2]

SCHEMA_SQL = f"""
CREATE TABLE runs (
    id INTEGER PRIMARY KEY, run_id TEXT NOT NULL UNIQUE, suite TEXT NOT NULL,
    suite_file TEXT, started TEXT NOT NULL, recorded TEXT NOT NULL, wall_s REAL,
    executor TEXT, workers INTEGER, max_frames INTEGER, git_commit TEXT, git_dirty INTEGER,
    versions TEXT NOT NULL, verdict TEXT NOT NULL, problems INTEGER NOT NULL);
CREATE INDEX runs_suite ON runs (suite, id);
CREATE TABLE jobs (
    run INTEGER NOT NULL REFERENCES runs (id), key TEXT NOT NULL, scenario TEXT,
    kind TEXT, status TEXT NOT NULL, error TEXT, PRIMARY KEY (run, key));
CREATE TABLE metrics (
    run INTEGER NOT NULL REFERENCES runs (id), key TEXT NOT NULL, metric TEXT NOT NULL,
    value REAL, status TEXT, PRIMARY KEY (run, key, metric));
PRAGMA application_id = {APPLICATION_ID};
PRAGMA user_version = {SCHEMA_VERSION};
"""


@dataclass(frozen=True)
class StoreLocation:
    """Where the store is and how the user named it (``--store``, ``STEREONAV_STORE`` or
    ``results store`` for the default), for the messages of output checks."""

    option: str
    path: Path


def default_store_path() -> Path:
    data = os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share"
    return Path(data) / "stereonav" / "results.sqlite"


def store_location(path: str | os.PathLike[str] | None = None) -> StoreLocation:
    """``path`` (``--store``), else ``$STEREONAV_STORE``, else :func:`default_store_path`."""
    if path is not None:
        return StoreLocation("--store", Path(path))
    if os.environ.get(ENV_VAR):
        return StoreLocation(ENV_VAR, Path(os.environ[ENV_VAR]))
    return StoreLocation("results store", default_store_path())


@dataclass(frozen=True)
class StoredRun:
    """One run read back. metrics: (job key, metric) -> value (NaN where none); kinds: job key
    -> check kind; statuses: job key -> ok / failed."""

    id: int
    run_id: str
    started: str
    git_commit: str | None
    git_dirty: bool | None
    verdict: str
    max_frames: int | None
    metrics: dict[tuple[str, str], float]
    kinds: dict[str, str]
    statuses: dict[str, str]

    @property
    def label(self) -> str:
        """``#7 2024-05-01 3f2a9c1+`` (a + marks a checkout with uncommitted changes)."""
        commit = (self.git_commit or "")[:7] + ("+" if self.git_dirty else "")
        return " ".join(p for p in (f"#{self.id}", self.started[:10], commit) if p)


def _uri(path: Path, mode: str) -> str:
    return f"file:{urllib.parse.quote(str(path.absolute()))}?mode={mode}"


def _not_a_store(path: Path, why: str) -> InputFileError:
    return InputFileError(f"{path}: not a readable stereonav results store ({why})")


def _validate(conn: sqlite3.Connection, path: Path) -> bool:
    """Raise InputFileError for a damaged file, another application's database or a newer
    schema; True when the file holds a store, False when it is empty (a new store)."""
    try:
        app, = conn.execute("PRAGMA application_id").fetchone()
        version, = conn.execute("PRAGMA user_version").fetchone()
        tables = conn.execute("SELECT count(*) FROM sqlite_master").fetchone()[0]
        problems = [row[0] for row in conn.execute("PRAGMA quick_check")]
    except sqlite3.DatabaseError as exc:
        raise _not_a_store(path, str(exc)) from None
    if problems != ["ok"]:
        raise _not_a_store(path, f"damaged: {problems[0]}")
    if not tables and not app and not version:
        return False
    if app != APPLICATION_ID:
        raise _not_a_store(path, "another application's SQLite database")
    if version > SCHEMA_VERSION:
        raise InputFileError(f"{path}: results store of schema version {version}, newer than "
                             f"this stereonav's {SCHEMA_VERSION} (upgrade stereonav, or choose "
                             "another store with --store)")
    return True


@contextlib.contextmanager
def _reading(path: Path) -> Iterator[sqlite3.Connection | None]:
    """A connection for reading a valid store (None when the file does not exist or is
    empty); changes nothing but what a killed run left unfinished."""
    if not path.exists():
        yield None
        return
    if not path.is_file():
        raise InputFileError(f"{path}: not a readable stereonav results store (not a file)")
    # read-write where allowed: SQLite then rolls back what a killed run left in its journal
    mode = "rw" if os.access(path, os.W_OK) else "ro"
    try:
        conn = sqlite3.connect(_uri(path, mode), uri=True, timeout=BUSY_TIMEOUT_S)
    except sqlite3.Error as exc:
        raise _not_a_store(path, str(exc)) from None
    try:
        yield conn if _validate(conn, path) else None
    finally:
        conn.close()


def check_store(location: StoreLocation) -> None:
    """Before the work: an existing store must be readable and of a known schema (an
    InputFileError naming the file); creates nothing. The caller checks the location itself
    with :func:`stereo.outputs.check_outputs` (``file_output(option, path, SUFFIXES)``)."""
    with _reading(location.path):
        pass


def git_state(root: Path = PROJECT_ROOT) -> tuple[str | None, bool | None]:
    """(commit, dirty) of the project checkout; (None, None) when it is not a git checkout
    (an installed package) or git is missing."""
    if not (root / ".git").exists():
        return None, None
    try:
        top, head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "--show-toplevel", "HEAD"], check=True,
            capture_output=True, text=True, timeout=10).stdout.split()
        if Path(top).resolve() != root.resolve():
            return None, None
        status = subprocess.run(["git", "-C", str(root), "status", "--porcelain"], check=True,
                                capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError, ValueError):
        return None, None
    return head, bool(status.strip())


def _value(v: float) -> float | None:
    return None if math.isnan(v) else v


def _insert_run(conn: sqlite3.Connection, run: SuiteRun, evaluation: Evaluation,
                checkout: tuple[str | None, bool | None], versions: str) -> int:
    commit, dirty = checkout
    problems = evaluation.problems()
    cur = conn.execute(
        "INSERT INTO runs (run_id, suite, suite_file, started, recorded, wall_s, executor, "
        "workers, max_frames, git_commit, git_dirty, versions, verdict, problems) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        (uuid.uuid4().hex, run.suite, run.meta.get("suite_file"), run.started,
         datetime.now(UTC).isoformat(timespec="seconds"), run.wall_s, run.executor,
         run.meta.get("workers"), run.meta.get("max_frames"), commit,
         None if dirty is None else int(dirty), versions,
         "FAIL" if problems else "PASS", len(problems)))
    run_id = cur.lastrowid
    status = {(v.key, v.metric): v.status for v in evaluation.verdicts}
    for job, result in run.pairs():
        conn.execute("INSERT INTO jobs VALUES (?, ?, ?, ?, ?, ?)",
                     (run_id, job.key, job.scenario, job.check.kind,
                      "ok" if result.ok else "failed", result.error))
        conn.executemany("INSERT INTO metrics VALUES (?, ?, ?, ?, ?)",
                         [(run_id, job.key, m, _value(float(v)), status.get((job.key, m)))
                          for m, v in sorted(result.metrics.items())])
    return run_id


@contextlib.contextmanager
def appending(location: StoreLocation, run: SuiteRun, evaluation: Evaluation
              ) -> Iterator[list[StoredRun]]:
    """Append ``run`` (a complete run, judged) in one transaction and yield the suite's stored
    runs, this one last, for the report's trend page. The transaction is committed when the
    block ends without an error (write the run's other outputs inside it) and rolled back
    otherwise: the store has the whole run or nothing of it. Any problem is an OutputError
    naming the store."""
    from sim.harness.runner import versions

    path = location.path
    checkout, versions_json = git_state(), json.dumps(versions(), sort_keys=True)  # unlocked
    new = not path.exists()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        conn = sqlite3.connect(_uri(path, "rwc"), uri=True, timeout=BUSY_TIMEOUT_S,
                               isolation_level=None)
    except (OSError, sqlite3.Error) as exc:
        raise OutputError(f"{path}: cannot write: {getattr(exc, 'strerror', None) or exc}"
                          ) from None
    try:
        try:
            conn.execute("BEGIN IMMEDIATE")
            if not _validate(conn, path):
                for statement in filter(str.strip, SCHEMA_SQL.split(";")):
                    conn.execute(statement)
            run_key = _insert_run(conn, run, evaluation, checkout, versions_json)
            stored = _load(conn, run.suite)
        except InputFileError as exc:
            raise OutputError(str(exc)) from None
        except sqlite3.Error as exc:
            raise OutputError(f"{path}: cannot write: {exc}") from None
        assert stored and stored[-1].id == run_key
        yield stored
        try:
            conn.execute("COMMIT")
        except sqlite3.Error as exc:
            raise OutputError(f"{path}: cannot write: {exc}") from None
    finally:
        if conn.in_transaction:
            with contextlib.suppress(sqlite3.Error):
                conn.execute("ROLLBACK")
        conn.close()
        if new and path.is_file() and path.stat().st_size == 0:  # rolled back: no empty store
            with contextlib.suppress(OSError):
                path.unlink()


def _load(conn: sqlite3.Connection, suite: str, last: int | None = None) -> list[StoredRun]:
    rows = conn.execute(
        "SELECT id, run_id, started, git_commit, git_dirty, verdict, max_frames FROM runs "
        "WHERE suite = ? ORDER BY id DESC LIMIT ?", (suite, -1 if last is None else last)
    ).fetchall()[::-1]
    if not rows:
        return []
    first = rows[0][0]
    metrics: dict[int, dict[tuple[str, str], float]] = {r[0]: {} for r in rows}
    for run, key, metric, value in conn.execute(
            "SELECT m.run, m.key, m.metric, m.value FROM metrics m JOIN runs r ON r.id = m.run "
            "WHERE r.suite = ? AND m.run >= ? ORDER BY m.run, m.rowid", (suite, first)):
        metrics[run][(key, metric)] = math.nan if value is None else value
    jobs: dict[int, dict[str, tuple[str, str]]] = {r[0]: {} for r in rows}
    for run, key, kind, status in conn.execute(
            "SELECT j.run, j.key, j.kind, j.status FROM jobs j JOIN runs r ON r.id = j.run "
            "WHERE r.suite = ? AND j.run >= ? ORDER BY j.run, j.rowid", (suite, first)):
        jobs[run][key] = (kind, status)
    return [StoredRun(id_, run_id, started, commit, None if dirty is None else bool(dirty),
                      verdict, max_frames, metrics[id_],
                      {k: kind for k, (kind, _) in jobs[id_].items()},
                      {k: status for k, (_, status) in jobs[id_].items()})
            for id_, run_id, started, commit, dirty, verdict, max_frames in rows]


def load_runs(location: StoreLocation, suite: str, last: int | None = None) -> list[StoredRun]:
    """The suite's last ``last`` runs (all when None), oldest first; [] when the store does
    not exist yet."""
    with _reading(location.path) as conn:
        if conn is None:
            return []
        try:
            return _load(conn, suite, last)
        except sqlite3.DatabaseError as exc:
            raise _not_a_store(location.path, str(exc)) from None


def comparable(runs: Sequence[StoredRun]) -> list[StoredRun]:
    """The runs made like the last one (the same ``--max-frames``: a trimmed run's metrics
    are not a full run's)."""
    return [r for r in runs if r.max_frames == runs[-1].max_frames] if runs else []


@dataclass(frozen=True)
class Trend:
    """One metric of one job across runs: values[i] of runs[i] (NaN: not measured)."""

    key: str
    metric: str
    kind: str
    values: tuple[float, ...]

    @property
    def change(self) -> float:
        """Last measured value minus the first one (NaN with fewer than two)."""
        measured = [v for v in self.values if not math.isnan(v)]
        return measured[-1] - measured[0] if len(measured) >= 2 else math.nan


def trends(runs: Sequence[StoredRun], job: str = "*", metric: str = "*") -> list[Trend]:
    """Every (job, metric) of ``runs`` whose job key and metric match the fnmatch patterns,
    in the order they were first stored."""
    seen = dict.fromkeys(k for r in runs for k in r.metrics
                         if fnmatchcase(k[0], job) and fnmatchcase(k[1], metric))
    kinds = {k: kind for r in runs for k, kind in r.kinds.items()}
    return [Trend(key, name, kinds.get(key, ""),
                  tuple(r.metrics.get((key, name), math.nan) for r in runs))
            for key, name in seen]
