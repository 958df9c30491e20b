"""The results store: runs read back as written, one transaction per run (an error or a killed
process leaves it as it was), refused when damaged or newer; JUnit XML; the trend page."""

import math
import signal
import sqlite3
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
from headless_chromium import find_chromium, open_page

from sim.harness import store
from sim.harness.checks import LOWER, CheckResult
from sim.harness.junit import junit_xml
from sim.harness.report import write_report
from sim.harness.runner import SuiteRun
from sim.harness.suite import expand_jobs, load_suite
from sim.harness.verdicts import evaluate
from stereo.errors import InputFileError, OutputError

SUITE = """
name: trend
checks: [{kind: stereo, frames: 1}]
scenarios: [{scenario: room.yaml, seeds: [1, 2, 3]}]
"""


class Unconvertible(float):
    """A metric value whose conversion fails: an error in the middle of writing a run."""

    def __float__(self):
        raise RuntimeError("cannot convert")


@pytest.fixture
def judged(tmp_path):
    """make(epe, failed=None, unfinished=None) -> (suite, run, evaluation): three stereo jobs
    with EPE epe + i (job i == failed raised, job i == unfinished never finished), judged
    against epe_px <= 1."""
    (tmp_path / "room.yaml").write_text("thresholds: {epe_px: 1.0}\n")
    (tmp_path / "trend.yaml").write_text(SUITE)
    suite, path = load_suite(tmp_path / "trend.yaml")
    jobs = expand_jobs(suite, path)

    def make(epe, failed=None, unfinished=None, density=0.9):
        run = SuiteRun(suite.name, jobs, "local", complete=True, wall_s=2.0,
                       meta={"suite_file": str(path), "workers": 1, "max_frames": 1})
        for i, job in enumerate(jobs):
            run.results[i] = (
                CheckResult(job.key, error="RuntimeError: boom", traceback="Traceback\nboom")
                if i == failed else
                CheckResult(job.key, metrics={"epe_px": epe + i, "density": density},
                            timings={"total": 1.5}))
        run.results.pop(unfinished, None)
        ev = evaluate(suite, run.pairs(), lambda job: {"epe_px": 1.0},
                      lambda kind, m: LOWER if m == "epe_px" else None, None)
        return suite, run, ev

    return make


@pytest.fixture
def location(tmp_path):
    return store.StoreLocation("--store", tmp_path / "s.sqlite")


def append(location, suite_run_ev):
    _, run, ev = suite_run_ev
    with store.appending(location, run, ev) as stored:
        return stored


def test_runs_are_read_back_as_written(judged, location):
    assert store.load_runs(location, "trend") == []  # no file yet: no runs, nothing created
    assert not location.path.exists()
    append(location, judged(0.5))
    stored = append(location, judged(0.75, failed=1, density=math.nan))
    assert stored == store.load_runs(location, "trend") and len(stored) == 2
    first, second = stored
    keys = [j.key for j in judged(0)[1].jobs]
    assert second.id > first.id
    assert first.metrics == {**{(k, "epe_px"): 0.5 + i for i, k in enumerate(keys)},
                             **{(k, "density"): 0.9 for k in keys}}
    assert second.statuses == {keys[0]: "ok", keys[1]: "failed", keys[2]: "ok"}
    assert (keys[1], "epe_px") not in second.metrics
    assert math.isnan(second.metrics[(keys[0], "density")])  # NaN survives (stored as NULL)
    assert set(second.kinds.values()) == {"stereo"}
    # job 0 meets epe_px <= 1 in the first run; jobs 1 and 2 miss it: FAIL
    assert first.verdict == second.verdict == "FAIL" and first.max_frames == 1
    with sqlite3.connect(location.path) as conn:
        statuses = dict(conn.execute("SELECT key, status FROM metrics WHERE run = ? AND "
                                     "metric = 'epe_px'", (first.id,)).fetchall())
    assert statuses == {keys[0]: "pass", keys[1]: "fail", keys[2]: "fail"}
    # the checkout's commit, as git itself says
    head = subprocess.run(["git", "-C", str(store.PROJECT_ROOT), "rev-parse", "HEAD"],
                          capture_output=True, text=True).stdout.strip()
    assert first.git_commit == head and isinstance(first.git_dirty, bool)
    trend = {(t.key, t.metric): t for t in store.trends(stored, metric="epe_px")}
    assert set(trend) == {(k, "epe_px") for k in keys}
    assert trend[(keys[0], "epe_px")].values == (0.5, 0.75)
    assert trend[(keys[0], "epe_px")].change == pytest.approx(0.25)
    assert math.isnan(trend[(keys[1], "epe_px")].change)  # measured once only


def test_runs_of_another_max_frames_are_not_compared(judged, location):
    append(location, judged(0.5))
    _, run, ev = judged(0.6)
    run.meta["max_frames"] = None
    with store.appending(location, run, ev):
        pass
    runs = store.load_runs(location, "trend")
    assert [r.max_frames for r in store.comparable(runs)] == [None]
    assert [r.max_frames for r in store.comparable(runs[:1])] == [1]


def test_an_error_while_writing_a_run_leaves_the_store_as_it_was(judged, location):
    append(location, judged(0.5))
    before = location.path.read_bytes()
    _, run, ev = judged(0.5)
    run.results[2] = CheckResult(run.jobs[2].key, metrics={"epe_px": Unconvertible(1.0)})
    with pytest.raises(RuntimeError, match="cannot convert"):  # after jobs 0 and 1 were written
        append(location, (None, run, ev))
    with pytest.raises(KeyboardInterrupt), store.appending(location, *judged(0.5)[1:]):
        raise KeyboardInterrupt  # the report failed, Ctrl-C...: nothing of the run is kept
    elsewhere = store.StoreLocation("--store", location.path.with_name("new.sqlite"))
    with pytest.raises(KeyboardInterrupt), store.appending(elsewhere, *judged(0.5)[1:]):
        raise KeyboardInterrupt
    assert not elsewhere.path.exists()  # a store the run would have created is not left empty
    assert len(store.load_runs(location, "trend")) == 1
    assert location.path.read_bytes() == before


KILLED_MID_WRITE = """
import os, signal, sqlite3, sys
conn = sqlite3.connect(sys.argv[1], isolation_level=None)
conn.execute("PRAGMA cache_size = 1")  # spill pages into the file before the commit
conn.execute("BEGIN IMMEDIATE")
run, = conn.execute("SELECT max(id) FROM runs").fetchone()
conn.execute("INSERT INTO runs (run_id, suite, started, recorded, versions, verdict, problems) "
             "VALUES ('x', 'trend', 't', 't', '{}', 'PASS', 0)")
conn.executemany("INSERT INTO metrics VALUES (?, ?, ?, ?, ?)",
                 [(run + 1, f"job{i}", "epe_px", 0.5, None) for i in range(20000)])
os.kill(os.getpid(), signal.SIGKILL)
"""


def test_a_run_killed_while_writing_leaves_no_part_of_it(judged, location):
    append(location, judged(0.5))
    proc = subprocess.run([sys.executable, "-c", KILLED_MID_WRITE, str(location.path)])
    assert proc.returncode == -signal.SIGKILL
    journal = location.path.with_name(location.path.name + "-journal")
    assert journal.stat().st_size > 0  # killed mid-transaction: a hot journal was left
    assert len(store.load_runs(location, "trend")) == 1  # rolled back on the next open
    store.check_store(location)  # and intact
    assert len(append(location, judged(0.5))) == 2


def _damaged(location, size):
    """A store of many runs, then cut to ``size`` bytes (a negative size: that many less)."""
    with sqlite3.connect(location.path) as conn:
        for statement in filter(str.strip, store.SCHEMA_SQL.split(";")):
            conn.execute(statement)
        conn.execute("INSERT INTO runs VALUES (1, 'x', 'trend', NULL, 't', 't', 1, 'local', 1, "
                     "NULL, NULL, NULL, '{}', 'PASS', 0)")
        conn.executemany("INSERT INTO metrics VALUES (1, ?, 'epe_px', 0.5, NULL)",
                         [(f"job{i}",) for i in range(5000)])
    data = location.path.read_bytes()
    assert len(data) > 8 * 4096
    location.path.write_bytes(data[:size])


@pytest.mark.parametrize("size", [50, 4096 + 100, -4096])
def test_a_truncated_store_is_refused_naming_the_file(location, size):
    _damaged(location, size)
    before = location.path.read_bytes()
    with pytest.raises(InputFileError, match=f"^{location.path}: not a readable stereonav "
                                             "results store"):
        store.check_store(location)
    with pytest.raises(InputFileError, match=str(location.path)):
        store.load_runs(location, "trend")
    assert location.path.read_bytes() == before  # reading changed nothing


def test_a_newer_schema_and_other_databases_are_refused(judged, location, tmp_path):
    append(location, judged(0.5))
    with sqlite3.connect(location.path) as conn:
        conn.execute(f"PRAGMA user_version = {store.SCHEMA_VERSION + 1}")
    with pytest.raises(InputFileError, match=f"^{location.path}: results store of schema "
                                             f"version {store.SCHEMA_VERSION + 1}, newer"):
        store.check_store(location)
    with pytest.raises(OutputError, match="newer"):  # and never written to
        append(location, judged(0.5))

    other = store.StoreLocation("--store", tmp_path / "other.db")
    with sqlite3.connect(other.path) as conn:
        conn.execute("CREATE TABLE t (x)")
    with pytest.raises(InputFileError, match="another application's SQLite database"):
        store.check_store(other)


def test_junit_has_a_case_per_job_failing_with_its_problems(judged):
    _, run, ev = judged(0.5, failed=1, unfinished=2)  # an interrupted run
    root = ET.fromstring(junit_xml(run, ev))
    suite, = root
    cases = suite.findall("testcase")
    assert [c.get("classname") + "/" + c.get("name") for c in cases] == [j.key for j in run.jobs]
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors"),
            suite.get("skipped")) == ("3", "0", "1", "1")
    ok, crashed, skipped = cases
    assert ok.find("failure") is None and ok.find("error") is None
    assert {p.get("name"): float(p.get("value")) for p in ok.iter("property")} == {
        "epe_px": 0.5, "density": 0.9}
    assert crashed.find("error").get("message") == "RuntimeError: boom"
    assert skipped.find("skipped") is not None

    _, run, ev = judged(0.5)
    failing = ET.fromstring(junit_xml(run, ev)).find("testsuite").findall("testcase")
    assert [c.find("failure") is not None for c in failing] == [False, True, True]
    assert failing[2].find("failure").text == (f"{run.jobs[2].key}: epe_px = 2.5 misses its "
                                               "threshold <= 1")


@pytest.mark.skipif(find_chromium() is None, reason="chromium is not installed")
def test_the_trend_page_plots_every_stored_run_and_renders(judged, location, tmp_path):
    for epe in (0.5, 0.4, 0.3):
        stored = append(location, judged(epe))
    suite, run, ev = judged(0.3)
    page = write_report(tmp_path / "rep", suite, run, ev, stored)
    assert 'href="trends.html"' in page.read_text()
    trends = page.parent / "trends.html"
    text = trends.read_text()
    assert all(f"#{r.id}" in text for r in stored)
    seen = open_page(trends, tmp_path / "profile")
    assert seen.errors == [] and seen.broken == [] and seen.external == []
    assert seen.images == 1  # one figure per check kind: stereo
    # the runs, then 3 jobs x 2 metrics (a header row each)
    assert seen.tables == 2 and seen.rows == (1 + 3) + (1 + 6)
    assert open_page(page, tmp_path / "profile2").external == []


def test_where_the_store_lives(tmp_path, monkeypatch):
    monkeypatch.setenv("STEREONAV_STORE", str(tmp_path / "env.sqlite"))
    assert store.store_location("given.db") == store.StoreLocation("--store",
                                                                   store.Path("given.db"))
    assert store.store_location().path == tmp_path / "env.sqlite"
    monkeypatch.delenv("STEREONAV_STORE")
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    assert store.store_location() == store.StoreLocation(
        "results store", tmp_path / "data" / "stereonav" / "results.sqlite")
    (tmp_path / "data" / "stereonav" / "results.sqlite").mkdir(parents=True)
    with pytest.raises(InputFileError, match="not a file"):
        store.check_store(store.store_location())


HISTORY = """
import sys
from stereo.console import main
status = main(sys.argv[1:])
print(sorted({"cv2", "mujoco", "scipy", "numba", "gymnasium", "matplotlib"} & set(sys.modules)))
sys.exit(status)
"""


def test_history_prints_the_last_runs_of_the_jobs_asked_for_and_loads_nothing_heavy(
        judged, location):
    for epe in (0.5, 0.4, 0.3, 0.2):
        stored = append(location, judged(epe))
    keys = [j.key for j in judged(0)[1].jobs]
    proc = subprocess.run([sys.executable, "-c", HISTORY, "history", "trend", "--store",
                           str(location.path), "--last", "2", "--job", "*/s2/*"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    *out, heavy = proc.stdout.strip().splitlines()
    assert heavy == "[]"
    assert "suite trend: 4 run(s)" in out[0]
    assert [line.split()[0] for line in out if line.startswith("#")] == [
        f"#{r.id}" for r in stored[-2:]]
    rows = {tuple(line.split()[:2]): line.split()[2:] for line in out
            if line.startswith(keys[0].split("/")[0])}
    assert set(rows) == {(keys[1], "epe_px"), (keys[1], "density")}
    assert [float(v) for v in rows[(keys[1], "epe_px")]] == pytest.approx([1.3, 1.2, -0.1])
