"""Shared helpers of the benchmarks (``make bench``; not part of ``make test``).

Every figure is reported against a reference measured in the same run, as one line::

    BENCH <name>: <value> <unit> (reference <ref> <unit>, ratio <r>, target <t>)

Fixtures:

- ``report(name, value, unit, reference, target=None, ratio=None)`` prints that line and returns
  the ratio (``value / reference`` unless given); ``target`` is the largest acceptable ratio
  (None: informative figure). The terminal summary repeats every figure in one PASS/FAIL
  table, and a missed target fails the run (exit status 1) once every benchmark has reported.
- ``timings(functions, repeat, warmup)`` runs named callables in rounds, one call of each per
  round (so load changes on a shared machine hit every candidate alike), and returns a
  :class:`Samples`: wall times in seconds per name, their medians, and ratios to a reference
  taken as the median of the per-round ratios (robust to load that changes between rounds).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import pytest


@dataclass(frozen=True)
class Figure:
    """One reported figure: its ratio to the reference and the largest acceptable ratio
    (None: informative)."""

    name: str
    ratio: float
    target: float | None

    @property
    def verdict(self) -> str:
        if self.target is None:
            return "-"
        return "PASS" if self.ratio <= self.target else "FAIL"


_FIGURES: list[Figure] = []


def _fmt(x: float) -> str:
    return f"{x:.4g}"


@pytest.fixture
def report():
    def _report(name: str, value: float, unit: str, reference: float,
                target: float | None = None, ratio: float | None = None) -> float:
        if ratio is None:
            ratio = value / reference if reference else float("nan")
        shown = "-" if target is None else f"<= {target:g}"
        line = (f"BENCH {name}: {_fmt(value)} {unit} (reference {_fmt(reference)} {unit}, "
                f"ratio {ratio:.3f}, target {shown})")
        print(line)
        _FIGURES.append(Figure(name, ratio, target))
        return ratio

    return _report


@dataclass(frozen=True)
class Samples:
    """Wall times in seconds, one list per name, index = round."""

    times: dict[str, list[float]]

    def median(self, name: str) -> float:
        return statistics.median(self.times[name])

    def ratio(self, name: str, reference: str) -> float:
        """Median over rounds of time(name) / time(reference) in the same round."""
        return statistics.median(a / b for a, b in zip(self.times[name], self.times[reference],
                                                      strict=True))


@pytest.fixture
def timings():
    def _timings(functions: Mapping[str, Callable[[], object]], repeat: int = 15,
                 warmup: int = 2) -> Samples:
        samples: dict[str, list[float]] = {name: [] for name in functions}
        for i in range(warmup + repeat):
            for name, fn in functions.items():
                t0 = time.perf_counter()
                fn()
                if i >= warmup:
                    samples[name].append(time.perf_counter() - t0)
        return Samples(samples)

    return _timings


def pytest_sessionfinish(session):
    """A missed target fails the run, after every benchmark has reported its figures."""
    if any(f.verdict == "FAIL" for f in _FIGURES) and session.exitstatus == 0:
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


def pytest_terminal_summary(terminalreporter):
    if not _FIGURES:
        return
    terminalreporter.section("benchmarks")
    width = max(len(f.name) for f in _FIGURES)
    terminalreporter.write_line(f"{'verdict':7}  {'figure':{width}}  {'ratio':>7}  target")
    for f in _FIGURES:
        target = "-" if f.target is None else f"<= {f.target:g}"
        terminalreporter.write_line(f"{f.verdict:7}  {f.name:{width}}  {f.ratio:7.3f}  {target}")
    missed = [f.name for f in _FIGURES if f.verdict == "FAIL"]
    terminalreporter.write_line(f"FAIL: {len(missed)} target(s) missed: {', '.join(missed)}"
                                if missed else "PASS: every target met")
