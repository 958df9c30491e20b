"""Pair the recordings of a two-Pi rig (one camera per Pi) into one stereo recording.

Each Pi's clock is its own, but both saw the same button press start the recording, and each
stored the press time on its sensor clock (``start_t`` in ``stream.json``). Times relative to
that start are comparable across the Pis (to within the GPIO latency, well under a millisecond);
recordings without a start time are aligned on their first frames instead. Frames are then
matched as mutual nearest neighbours in time within a tolerance (default half a frame period:
free-running sensors have no better guarantee), so a frame dropped on one Pi leaves its partner
unmatched instead of shifting every later pair.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hardware.recording import (
    INDEX_NAME,
    IndexEntry,
    IndexWriter,
    ensure_new_recording,
    read_index,
    read_meta,
)
from stereo.atomic import write_bytes_atomic, write_text_atomic
from stereo.errors import InputFileError


@dataclass(frozen=True)
class Recording:
    """One camera's recording: its folder, frames, start time (s, own clock) and nominal fps."""

    folder: Path
    entries: tuple[IndexEntry, ...]
    start_t: float | None
    fps: float | None

    def times(self) -> np.ndarray:
        """(N,) float64, s: the frames' timestamps relative to the start (or first frame)."""
        t = np.array([e.t for e in self.entries], dtype=np.float64)
        return t - (self.start_t if self.start_t is not None else t[0])


def load_recording(folder: str | os.PathLike[str]) -> Recording:
    """Read ``folder/index.jsonl`` (+ ``stream.json``) as written by ``stereonav pi stream``."""
    p = Path(folder)
    if not p.is_dir():
        raise InputFileError(f"{p}: recording folder not found")
    if not (p / INDEX_NAME).exists():
        raise InputFileError(f"{p}: no {INDEX_NAME} (not a recording of `stereonav pi stream`)")
    entries = tuple(read_index(p))
    if not entries:
        raise InputFileError(f"{p}/{INDEX_NAME}: the recording holds no frames")
    missing = [e for e in entries if e.t is None]
    if missing:
        raise InputFileError(f"{p}/{INDEX_NAME}: frame {missing[0].seq} has no time 't'")
    meta = read_meta(p) or {}
    start = meta.get("start_t")
    fps = meta.get("nominal_fps")
    return Recording(p, entries, None if start is None else float(start),
                     None if fps is None else float(fps))


def match_times(t_left: np.ndarray, t_right: np.ndarray, tolerance: float,
                ) -> tuple[np.ndarray, np.ndarray]:
    """Mutual nearest neighbours within ``tolerance`` between two increasing time sequences.

    t_left: (N,), t_right: (M,) float64, s, sorted. Returns index arrays (il, ir) of equal
    length: left frame il[k] pairs with right frame ir[k], increasing in k.
    """
    if len(t_left) == 0 or len(t_right) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)

    def nearest(a: np.ndarray, b: np.ndarray) -> np.ndarray:  # index into b nearest each a
        if len(b) == 1:
            return np.zeros(len(a), np.int64)
        j = np.clip(np.searchsorted(b, a), 1, len(b) - 1)
        return np.where(a - b[j - 1] <= b[j] - a, j - 1, j)

    to_right = nearest(t_left, t_right)
    to_left = nearest(t_right, t_left)
    il = np.arange(len(t_left))
    keep = (to_left[to_right] == il) & (np.abs(t_right[to_right] - t_left) <= tolerance)
    return il[keep], to_right[keep]


@dataclass(frozen=True)
class PairingResult:
    """Pairs of a two-Pi recording and what was left over.

    pairs: (left entry, right entry) in time order. unmatched_left / unmatched_right: frames
    with no partner. skews: (len(pairs),) float64, s, t_right - t_left after alignment.
    offset_s: added to the right Pi's times to put them on the left Pi's clock.
    aligned_on: "start" (button press times) or "first frame".
    """

    pairs: tuple[tuple[IndexEntry, IndexEntry], ...]
    unmatched_left: tuple[IndexEntry, ...]
    unmatched_right: tuple[IndexEntry, ...]
    skews: np.ndarray
    offset_s: float
    tolerance_s: float
    aligned_on: str


def pair_recordings(left: Recording, right: Recording, tolerance_s: float | None = None,
                    ) -> PairingResult:
    """Match the frames of two recordings (see the module docstring)."""
    fps = left.fps or right.fps
    if tolerance_s is None:
        if fps is None:
            raise InputFileError(f"{left.folder}: no fps in stream.json; give --tolerance")
        tolerance_s = 0.5 / fps
    by_start = left.start_t is not None and right.start_t is not None
    tl, tr = left.times(), right.times()
    ol, or_ = np.argsort(tl, kind="stable"), np.argsort(tr, kind="stable")
    il, ir = match_times(tl[ol], tr[or_], tolerance_s)
    il, ir = ol[il], or_[ir]
    left_ref = left.start_t if by_start else left.entries[0].t
    right_ref = right.start_t if by_start else right.entries[0].t
    paired_l, paired_r = set(il.tolist()), set(ir.tolist())
    return PairingResult(
        pairs=tuple((left.entries[a], right.entries[b]) for a, b in zip(il, ir, strict=True)),
        unmatched_left=tuple(e for i, e in enumerate(left.entries) if i not in paired_l),
        unmatched_right=tuple(e for i, e in enumerate(right.entries) if i not in paired_r),
        skews=tr[ir] - tl[il],
        offset_s=float(left_ref - right_ref),
        tolerance_s=float(tolerance_s),
        aligned_on="start" if by_start else "first frame",
    )


def write_paired(result: PairingResult, left: Recording, right: Recording,
                 out: str | os.PathLike[str]) -> Path:
    """Copy the pairs into ``out/left/`` and ``out/right/`` under shared sequential names, with
    ``out/index.jsonl`` (t_left, t_right on the left Pi's clock) and ``out/pairing.json``.

    The result is what :class:`hardware.replay.FolderSource` and ``stereonav calibrate`` read.
    """
    root = ensure_new_recording(out)
    for side in ("left", "right"):
        ensure_new_recording(root / side)
    index = IndexWriter(root)
    try:
        for seq, (el, er) in enumerate(result.pairs):
            name = f"{seq:06d}{Path(el.file).suffix}"
            for side, rec, entry in (("left", left, el), ("right", right, er)):
                src = rec.folder / entry.file
                try:
                    data = src.read_bytes()
                except OSError as exc:
                    raise InputFileError(f"{src}: cannot read ({exc.strerror or exc})") from None
                write_bytes_atomic(root / side / name, data)
            index.append({"seq": seq, "file": name, "t_left": el.t,
                          "t_right": round(er.t + result.offset_s, 6),
                          "src_left": el.file, "src_right": er.file})
    finally:
        index.close()
    skews = result.skews
    summary = {
        "left": str(left.folder), "right": str(right.folder), "pairs": len(result.pairs),
        "aligned_on": result.aligned_on, "offset_s": result.offset_s,
        "start_t": left.start_t,
        "tolerance_s": result.tolerance_s,
        "skew_mean_s": float(skews.mean()) if len(skews) else None,
        "skew_max_abs_s": float(np.abs(skews).max()) if len(skews) else None,
        "unmatched_left": [e.file for e in result.unmatched_left],
        "unmatched_right": [e.file for e in result.unmatched_right],
    }
    write_text_atomic(root / "pairing.json", json.dumps(summary, indent=2) + "\n")
    return root
