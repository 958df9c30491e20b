"""``make bench`` fails on a missed target: the benchmarks' harness (tests/benchmarks/conftest.py)
run on two stand-in benchmarks, one meeting its target and one missing it."""

import shutil
import subprocess
import sys
from pathlib import Path

BENCH_CONFTEST = Path(__file__).resolve().parent / "benchmarks" / "conftest.py"

BENCHMARKS = '''
def test_fast(report):
    report("fast thing", 1.0, "ms", 2.0, target=1.0)


def test_informative(report):
    report("informative", 5.0, "ms", 1.0)
'''


def _run(folder: Path, slow_ratio: float) -> subprocess.CompletedProcess[str]:
    shutil.copy(BENCH_CONFTEST, folder / "conftest.py")
    (folder / "test_stand_in.py").write_text(
        BENCHMARKS + f'''

def test_slow(report):
    report("slow thing", {slow_ratio}, "ms", 1.0, target=1.5)
''')
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           "-o", "addopts=", str(folder)], capture_output=True, text=True,
                          cwd=folder, timeout=120)


def test_a_missed_target_fails_the_run_after_every_figure_is_reported(tmp_path):
    proc = _run(tmp_path, slow_ratio=2.0)
    assert proc.returncode == 1, proc.stdout
    assert "3 passed" in proc.stdout  # every benchmark ran and reported
    table = proc.stdout[proc.stdout.index("benchmarks"):]
    assert "PASS     fast thing" in table and "FAIL     slow thing" in table
    assert "-        informative" in table
    assert "FAIL: 1 target(s) missed: slow thing" in table


def test_every_target_met_passes(tmp_path):
    proc = _run(tmp_path, slow_ratio=1.2)
    assert proc.returncode == 0, proc.stdout
    assert "PASS: every target met" in proc.stdout
