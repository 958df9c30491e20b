"""Tuning the matcher against ground truth: a seeded random search with successive halving.

The frames of a suite's stereo jobs (sweeps excluded) are rendered and rectified once
(:class:`FrameSet`); each trial only runs the matcher. Trials draw parameters from
:data:`SPACE` with ``numpy.random.default_rng(seed)``; the default :class:`MatcherConfig` is
trial 0, the reference. Successive halving: every trial is scored on the first rung's frames,
the best 1/η go on to η times as many frames, until the survivors have seen every frame. The
objective (lower is better; ``bad2_pct`` by default) is the mean over the frames a trial saw.

Also reported: how much each parameter matters — the share of the objective's variance over the
first rung that its value explains (η², the correlation ratio, with numeric parameters grouped
into quartiles) — and whether the best configuration's WLS confidence predicts error (the AUC of
confidence for pixels within 2 px of the truth).

Memory is bounded: the frame set (rectified left and right images, 3 bytes per pixel each, and
the true disparity, 4) may take at most :data:`MAX_FRAME_BYTES` (2 GiB; about 700 frames at
640x480). :func:`collect_frames` computes the set's size from the scenarios before rendering
anything and refuses a larger one with a ConfigError that names the suite and the largest
``--max-frames`` that fits. With ``jobs > 1`` each worker process receives a copy of the set.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from sim.harness.suite import Job

#: name -> (kind, arguments): "choice" values | "int" low high | "uniform" low high |
#: "log" low high (log-uniform). p1/p2 are factors of cn·block_size² (OpenCV's sample: 8, 32).
SPACE: dict[str, tuple] = {
    "block_size": ("choice", (3, 5, 7, 9, 11)),
    "p1_factor": ("uniform", 2.0, 16.0),
    "p2_factor": ("uniform", 16.0, 96.0),
    "uniqueness_ratio": ("int", 0, 20),
    "num_disparities": ("choice", (64, 96, 128, 160)),
    "wls_lambda": ("log", 1000.0, 32000.0),
    "wls_sigma": ("uniform", 0.5, 3.0),
}
WLS_ONLY = ("wls_lambda", "wls_sigma")
OBJECTIVES = ("bad2_pct", "bad1_pct", "bad3_pct", "epe_px", "d1_pct")

#: The bound on the frame set's memory (bytes) and what one pixel of a frame takes in it.
MAX_FRAME_BYTES = 2 << 30
BYTES_PER_PIXEL = 3 + 3 + 4  # rectified left and right (RGB uint8), true disparity (float32)


@dataclass(frozen=True)
class TuneFrame:
    """One rectified pair with its truth in the stack's frame. key: the job it came from."""

    key: str
    left: np.ndarray
    right: np.ndarray
    disparity: np.ndarray  # (H, W) float32 px, NaN = no truth


def collect_frames(jobs: Sequence[Job], max_frames: int | None = None,
                   progress: Callable[[Iterable, int], Iterable] | None = None
                   ) -> list[TuneFrame]:
    """Render and rectify the frames of every stereo job outside a sweep, interleaved across
    jobs (frame 0 of every job first, then frame 1, ...) so any prefix spans the scenarios."""
    from sim.harness.check_stereo import render_frames
    from sim.harness.world import truth_in
    from stereo.rectify import Rectifier

    chosen = [j for j in jobs if j.check.kind == "stereo" and j.sweep is None]
    check_memory(chosen, max_frames)
    per_job: list[list[TuneFrame]] = []
    items: Iterable = chosen
    if progress is not None:
        items = progress(chosen, len(chosen))
    for job in items:
        n = min(job.check.frames, max_frames or job.check.frames)
        frames, truth_calib, calib, _ = render_frames(job, n, job.check.drive)
        rect = Rectifier(calib)
        out = []
        for f in frames:
            left, right = rect.rectify(f.left, f.right)
            _, disparity = truth_in(f.truth.depth, truth_calib, calib)
            out.append(TuneFrame(f"{job.key}#{f.index}", left, right, disparity))
        per_job.append(out)
    longest = max((len(p) for p in per_job), default=0)
    return [p[i] for i in range(longest) for p in per_job if i < len(p)]


def check_memory(jobs: Sequence[Job], max_frames: int | None = None,
                 max_bytes: int | None = None) -> int:
    """The bytes the frame set of ``jobs`` (stereo jobs outside sweeps) will take; over
    ``max_bytes`` (default :data:`MAX_FRAME_BYTES`) a ConfigError naming the suite and the
    largest ``--max-frames`` that fits."""
    from sim.harness.world import job_scenario
    from stereo.errors import ConfigError

    max_bytes = MAX_FRAME_BYTES if max_bytes is None else max_bytes

    sizes = []  # (frames, pixels per frame) of each job
    for job in jobs:
        width, height = job_scenario(job).rig.resolution
        sizes.append((min(job.check.frames, max_frames or job.check.frames), width * height))

    def total(cap: int | None) -> int:
        return BYTES_PER_PIXEL * sum((n if cap is None else min(n, cap)) * px for n, px in sizes)

    need = total(None)
    if need <= max_bytes:
        return need
    low, high = 0, max(n for n, _ in sizes)  # the largest cap that fits: total(low) <= bound
    while low < high:
        mid = (low + high + 1) // 2
        low, high = (mid, high) if total(mid) <= max_bytes else (low, mid - 1)
    gib = 1 << 30
    hint = (f"cap the frames per stereo check with --max-frames {low}" if low else
            "even one frame per check is over it: tune on a suite with fewer stereo checks")
    raise ConfigError(
        f"suite {jobs[0].suite!r}: tune would keep {sum(n for n, _ in sizes)} frames in memory "
        f"({need / gib:.1f} GiB: rectified pair and true disparity, {BYTES_PER_PIXEL} bytes per "
        f"pixel), over its bound of {max_bytes / gib:g} GiB; {hint}")


def check_search_space(base, sizes: Iterable[tuple[int, int]]) -> None:
    """Every configuration the search can draw — ``base`` and :data:`SPACE`'s largest
    ``num_disparities`` and ``block_size`` with ``base``'s other fields — must be able to match
    the smallest frame (:meth:`stereo.matcher_config.MatcherConfig.check_image_size`); else an
    ImageSizeError naming the range and the size, before any trial runs."""
    from stereo.errors import ImageSizeError

    sizes = list(sizes)
    if not sizes:
        return
    w, h = min(s[0] for s in sizes), min(s[1] for s in sizes)
    widest = base.model_copy(update={"num_disparities": max(SPACE["num_disparities"][1]),
                                     "block_size": max(SPACE["block_size"][1])})
    for cfg, what in ((base, "the base configuration"),
                      (widest, "the search (num_disparities and block_size up to "
                               f"{widest.num_disparities} and {widest.block_size})")):
        try:
            cfg.check_image_size(w, h)
        except ImageSizeError as exc:
            raise ImageSizeError(f"tune: {what} on frames of {w}x{h} px: {exc}") from None


def sample_params(rng: np.random.Generator, space: dict[str, tuple]) -> dict[str, float]:
    out: dict[str, float] = {}
    for name, (kind, *args) in space.items():
        if kind == "choice":
            out[name] = args[0][int(rng.integers(len(args[0])))]
        elif kind == "int":
            out[name] = int(rng.integers(args[0], args[1] + 1))
        elif kind == "uniform":
            out[name] = float(rng.uniform(args[0], args[1]))
        else:
            out[name] = float(np.exp(rng.uniform(np.log(args[0]), np.log(args[1]))))
    return out


def make_config(base, params: dict[str, float]):
    """A MatcherConfig: ``base`` with the trial's parameters (p1/p2 from their factors)."""
    update = {k: v for k, v in params.items() if k not in ("p1_factor", "p2_factor")}
    area = base.channels * int(params["block_size"]) ** 2
    update["p1"] = max(1, round(params["p1_factor"] * area))
    update["p2"] = max(round(params["p2_factor"] * area), update["p1"] + 1)
    return base.model_validate({**base.model_dump(), **update})


# --- evaluation in worker processes (frames sent once, through the initializer)
_FRAMES: list[TuneFrame] = []


def _init(frames: list[TuneFrame]) -> None:
    global _FRAMES
    _FRAMES = frames


def _score(config, frame_ids: Sequence[int], objective: str) -> tuple[list[float], float]:
    """Per-frame objective values and the seconds the matcher took."""
    from stereo.metrics import disparity_metrics
    from stereo.plugins import create_matcher

    matcher = create_matcher(config)
    values, seconds = [], 0.0
    for i in frame_ids:
        f = _FRAMES[i]
        t0 = time.perf_counter()
        est = matcher.compute(f.left, f.right).disparity
        seconds += time.perf_counter() - t0
        m = disparity_metrics(est, f.disparity).as_dict()
        values.append(float(m[{"bad2_pct": "bad_2", "bad1_pct": "bad_1", "bad3_pct": "bad_3",
                               "epe_px": "epe", "d1_pct": "d1"}[objective]]))
    return values, seconds


def _task(args):
    trial, config, frame_ids, objective = args
    values, seconds = _score(config, frame_ids, objective)
    return trial, frame_ids, values, seconds


@dataclass
class Trial:
    index: int
    params: dict[str, float]
    config: object  # MatcherConfig
    scores: dict[int, float] = field(default_factory=dict)  # frame index -> objective
    seconds: float = 0.0

    @property
    def objective(self) -> float:
        return float(np.mean(list(self.scores.values()))) if self.scores else math.nan

    @property
    def frames(self) -> int:
        return len(self.scores)


@dataclass(frozen=True)
class TuneResult:
    objective: str
    trials: list[Trial]
    best: Trial
    reference: Trial          # the default configuration
    importance: dict[str, float]  # parameter -> share of variance explained (η²)
    confidence_auc: float     # of the best configuration, NaN without a confidence map
    frames: int


def importance(trials: Sequence[Trial], frame_ids: Sequence[int], space: dict[str, tuple]
               ) -> dict[str, float]:
    """η² of each parameter over the trials' mean objective on ``frame_ids`` (the rung all
    trials saw): between-group variance / total variance, numeric values grouped in quartiles."""
    scored = [t for t in trials if all(i in t.scores for i in frame_ids) and t.params]
    y = np.array([np.mean([t.scores[i] for i in frame_ids]) for t in scored])
    total = float(np.sum((y - y.mean()) ** 2)) if len(y) else 0.0
    out = {}
    for name, (kind, *_) in space.items():
        x = np.array([t.params[name] for t in scored], float)
        if total == 0.0 or len(y) < 4:
            out[name] = math.nan
            continue
        groups = x if kind == "choice" else np.searchsorted(
            np.quantile(x, [0.25, 0.5, 0.75]), x, side="right")
        between = sum(np.sum(groups == g) * (y[groups == g].mean() - y.mean()) ** 2
                      for g in np.unique(groups))
        out[name] = float(between / total)
    return out


def _map(pool, tasks) -> Iterator:
    return pool.map(_task, tasks) if pool is not None else map(_task, tasks)


def tune(frames: list[TuneFrame], *, trials: int = 24, seed: int = 0, objective: str = "bad2_pct",
         base=None, eta: int = 2, jobs: int = 1,
         progress: Callable[[Iterable, int], Iterable] | None = None) -> TuneResult:
    """Search the matcher's parameters on ``frames`` (see the module docstring).

    base: MatcherConfig supplying the fields not searched (default: the defaults, sgbm+wls);
    with a backend other than sgbm+wls the WLS parameters are not searched.
    """
    from stereo.matcher_config import MatcherConfig

    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {', '.join(OBJECTIVES)}, got {objective!r}")
    if not frames:
        from stereo.errors import ConfigError

        raise ConfigError("no frames to tune on: the suite has no stereo checks outside sweeps")
    base = base or MatcherConfig()
    check_search_space(base, [f.left.shape[:2][::-1] for f in frames])
    space = {k: v for k, v in SPACE.items() if base.backend == "sgbm+wls" or k not in WLS_ONLY}
    rng = np.random.default_rng(seed)
    pool_trials = [Trial(0, {}, base)]
    for i in range(1, trials + 1):
        params = sample_params(rng, space)
        pool_trials.append(Trial(i, params, make_config(base, params)))

    n = len(frames)
    rungs_wanted = min(math.ceil(math.log(trials + 1, eta)), int(math.log(n, eta)) + 1)
    budget = max(1, n // eta ** max(0, rungs_wanted - 1))
    alive = list(pool_trials)
    rungs = []
    pool = (ProcessPoolExecutor(jobs, initializer=_init, initargs=(frames,),
                                mp_context=multiprocessing.get_context("spawn"))
            if jobs > 1 else None)
    if pool is None:
        _init(frames)
    try:
        while True:
            ids = list(range(budget))
            rungs.append(ids)
            tasks = [(t.index, t.config, [i for i in ids if i not in t.scores], objective)
                     for t in alive]
            results: Iterable = _map(pool, tasks)
            if progress is not None:
                results = progress(results, len(tasks))
            by_index = {t.index: t for t in pool_trials}
            for idx, fids, values, seconds in results:
                by_index[idx].scores.update(zip(fids, values, strict=True))
                by_index[idx].seconds += seconds
            if budget >= n:
                break
            keep = max(1, math.ceil(len(alive) / eta))
            ranked = sorted(alive, key=lambda t: (t.objective, t.index))
            alive = ranked[:keep] + ([pool_trials[0]] if pool_trials[0] not in ranked[:keep]
                                     else [])
            budget = min(n, budget * eta)
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
    full = [t for t in pool_trials if t.frames == n]
    best = min(full, key=lambda t: (t.objective, t.index))
    return TuneResult(objective, pool_trials, best, pool_trials[0],
                      importance(pool_trials, rungs[0], space),
                      confidence_auc(best.config, frames), n)


def confidence_auc(config, frames: Sequence[TuneFrame]) -> float:
    """AUC of the matcher's confidence for pixels within 2 px of the truth, over ``frames``."""
    from sim.harness.stats import rank_auc
    from stereo.plugins import create_matcher

    matcher = create_matcher(config)
    scores, good = [], []
    for f in frames:
        out = matcher.compute(f.left, f.right)
        if out.confidence is None:
            return math.nan
        have = np.isfinite(f.disparity) & np.isfinite(out.disparity)
        scores.append(out.confidence[have])
        good.append(np.abs(out.disparity[have] - f.disparity[have]) <= 2.0)
    return rank_auc(np.concatenate(scores), np.concatenate(good))


def trials_table(result: TuneResult) -> tuple[list[str], list[list]]:
    """Headers and rows, best first: trial, objective, frames, matcher s/frame, parameters."""
    rows = []
    for t in sorted(result.trials, key=lambda t: (-t.frames, t.objective, t.index)):
        cfg = t.config
        rows.append([t.index if t.params else "0 (default)", t.objective, t.frames,
                     t.seconds / max(1, t.frames), cfg.block_size, cfg.resolved_p1,
                     cfg.resolved_p2, cfg.uniqueness_ratio, cfg.num_disparities,
                     cfg.wls_lambda, cfg.wls_sigma])
    return (["trial", result.objective, "frames", "s/frame", "block", "P1", "P2", "uniq",
             "ndisp", "wls_lambda", "wls_sigma"], rows)


def write_outputs(result: TuneResult, out: str | os.PathLike[str],
                  trials_csv: str | os.PathLike[str]) -> None:
    """The best configuration as YAML (loadable by load_config) and the trials as CSV, both
    atomically."""
    import csv
    import io

    from stereo.atomic import write_text_atomic
    from stereo.config import dump_config

    header = (f"# stereonav tune: best of {len(result.trials)} trials, {result.objective} = "
              f"{result.best.objective:.4g} over {result.frames} frames "
              f"(default: {result.reference.objective:.4g})\n")
    write_text_atomic(out, header + dump_config(result.best.config))
    headers, rows = trials_table(result)
    buf = io.StringIO()
    writer = csv.writer(buf)
    writer.writerow(headers)
    writer.writerows(rows)
    write_text_atomic(trials_csv, buf.getvalue())
