"""Pictures for the report, drawn with matplotlib (Agg) from the checks' artifacts.

Each figure kind is a function ``(artifact data, title) -> PNG bytes``; :data:`FIGURES` maps the
artifact names checks use to them. Artifact data are plain dicts of numpy arrays and numbers:

- ``disparity_maps``: left (h, w, 3) uint8, truth / estimate (h, w) float32 px (NaN = none).
- ``depth_vs_distance``: z (n,) m and abs_err (n,) m samples, bin edges, focal px, baseline m,
  delta_d px (the disparity error the theoretical curve assumes).
- ``calibration``: names, true, recovered, error, tolerance (k,) and units (k,) strings.
- ``occupancy``: truth (r, c) bool, estimate (r, c) int8 (-1 unknown, 0 free, 1 occupied),
  extent (x_min, x_max, y_min, y_max) m, optional fov (r, c) bool.
- ``paths``: occupied (r, c) bool (inflated true map), extent, paths {name: (n, 2) x, y m},
  start and goal (x, y).
Grids follow planning.grid: rows along +y, columns along +x; drawn with +y up.
"""

from __future__ import annotations

import io
import itertools
from collections.abc import Callable, Mapping, Sequence

import numpy as np


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=80, bbox_inches="tight")
    _plt().close(fig)
    return buf.getvalue()


def disparity_maps(data: Mapping, title: str) -> bytes:
    plt = _plt()
    truth, est = np.asarray(data["truth"]), np.asarray(data["estimate"])
    err = np.abs(est - truth)
    vmax = float(np.nanmax(truth)) if np.isfinite(truth).any() else 1.0
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.4))
    cmap = plt.get_cmap("viridis").with_extremes(bad="0.6")
    axes[0].imshow(data["left"])
    axes[0].set_title("left (rectified)")
    axes[1].imshow(truth, cmap=cmap, vmin=0, vmax=vmax)
    axes[1].set_title("true disparity")
    im = axes[2].imshow(est, cmap=cmap, vmin=0, vmax=vmax)
    axes[2].set_title("estimated disparity")
    fig.colorbar(im, ax=axes[1:3], fraction=0.025, label="px")
    hot = plt.get_cmap("magma").with_extremes(bad="0.6")
    im = axes[3].imshow(err, cmap=hot, vmin=0, vmax=3.0)
    axes[3].set_title("|error| (grey: missing)")
    fig.colorbar(im, ax=axes[3], fraction=0.046, label="px")
    for ax in axes:
        ax.set_axis_off()
    fig.suptitle(title)
    return _png(fig)


def depth_vs_distance(data: Mapping, title: str) -> bytes:
    from stereo.geometry import depth_error

    plt = _plt()
    z, err = np.asarray(data["z"], float), np.asarray(data["abs_err"], float)
    edges = np.asarray(data["edges"], float)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.scatter(z, err, s=2, alpha=0.25, color="tab:blue", label="pixels (sample)")
    centres, med, p90 = [], [], []
    for lo, hi in itertools.pairwise(edges):
        sel = (z >= lo) & (z < hi) & np.isfinite(err)
        if sel.any():
            centres.append(0.5 * (lo + hi))
            med.append(np.median(err[sel]))
            p90.append(np.percentile(err[sel], 90))
    if centres:
        ax.plot(centres, med, "o-", color="tab:orange", label="median per bin")
        ax.plot(centres, p90, "s--", color="tab:red", label="90th percentile per bin")
    zz = np.linspace(max(edges[0], 1e-3), edges[-1], 100)
    ax.plot(zz, depth_error(zz, data["focal_px"], data["baseline_m"], data["delta_d_px"]),
            "k-", label=f"ΔZ = Z²·Δd/(f·B), Δd = {data['delta_d_px']:.2g} px")
    ax.set_xlabel("true depth Z (m)")
    ax.set_ylabel("|depth error| (m)")
    top = np.nanpercentile(err, 99) if np.isfinite(err).any() else 1.0
    ax.set_ylim(0, max(float(top), 1e-3) * 1.2)
    ax.legend(fontsize=8)
    ax.set_title(title)
    return _png(fig)


def calibration(data: Mapping, title: str) -> bytes:
    """Each quantity's error as a share of its tolerance (1 = at the limit), annotated with the
    true and recovered values."""
    plt = _plt()
    names = list(data["names"])
    share = np.asarray(data["error"], float) / np.asarray(data["tolerance"], float)
    fig, ax = plt.subplots(figsize=(7.5, 0.42 * len(names) + 1.3))
    ax.barh(names, share, color=["tab:red" if v > 1 else "tab:green" for v in share])
    ax.axvline(1.0, color="k", lw=0.8, ls="--")
    for i, (t, r, e, u) in enumerate(zip(data["true"], data["recovered"], data["error"],
                                         data["units"], strict=True)):
        ax.annotate(f"true {t:.5g}, recovered {r:.5g}; error {e:.3g} {u}", (max(share[i], 0), i),
                    xytext=(4, 0), textcoords="offset points", va="center", fontsize=8)
    ax.set_xlim(0, max(2.0, float(np.nanmax(share)) * 2.0))
    ax.set_xlabel("|recovered − true| / tolerance  (dashed: the tolerance)")
    ax.invert_yaxis()
    ax.set_title(title)
    return _png(fig)


def _map_axes(ax, extent):
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")


def occupancy(data: Mapping, title: str) -> bytes:
    plt = _plt()
    truth = np.asarray(data["truth"], bool)
    est = np.asarray(data["estimate"])
    img = np.full((*truth.shape, 3), 0.85)
    img[est == 0] = (1.0, 1.0, 1.0)
    img[(est == 1) & truth] = (0.1, 0.6, 0.1)      # true positive
    img[(est == 1) & ~truth] = (0.85, 0.1, 0.1)    # false positive
    img[(est != 1) & truth] = (0.2, 0.3, 0.9)      # missed
    fov = data.get("fov")
    if fov is not None:
        img[~np.asarray(fov, bool)] *= 0.75
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.imshow(img, origin="lower", extent=data["extent"], interpolation="nearest")
    from matplotlib.patches import Patch

    ax.legend(handles=[Patch(color=c, label=n) for c, n in [
        ((0.1, 0.6, 0.1), "occupied, correct"), ((0.85, 0.1, 0.1), "occupied, wrong"),
        ((0.2, 0.3, 0.9), "obstacle missed"), ((1, 1, 1), "free"), ((0.85,) * 3, "unknown")]],
        fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    _map_axes(ax, data["extent"])
    ax.set_title(title)
    return _png(fig)


def paths(data: Mapping, title: str) -> bytes:
    plt = _plt()
    occ = np.asarray(data["occupied"], bool)
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.imshow(np.where(occ, 0.25, 1.0), origin="lower", extent=data["extent"], cmap="gray",
              vmin=0, vmax=1, interpolation="nearest")
    for (name, xy), style in zip(data["paths"].items(), ["-", "--", ":", "-.", "-", "--"],
                                 strict=False):
        xy = np.asarray(xy, float)
        if len(xy):
            ax.plot(xy[:, 0], xy[:, 1], style, lw=1.8, label=name)
    ax.plot(*data["start"], "go", ms=8, label="start")
    ax.plot(*data["goal"], "r*", ms=12, label="goal")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    _map_axes(ax, data["extent"])
    ax.set_title(title)
    return _png(fig)


def latency(labels: Sequence[str], stages: Mapping[str, Sequence[float]], title: str) -> bytes:
    """Stacked horizontal bars: mean time of each stage per check (s)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 0.5 * len(labels) + 1.5))
    left = np.zeros(len(labels))
    colours = plt.get_cmap("tab20").colors
    for i, (stage, values) in enumerate(stages.items()):
        v = np.nan_to_num(np.asarray(values, float))
        ax.barh(labels, v, left=left, label=stage, color=colours[i % len(colours)])
        left += v
    ax.set_xlabel("mean time per job (s)")
    ax.invert_yaxis()
    ax.legend(fontsize=7, ncol=3)
    ax.set_title(title)
    return _png(fig)


def panels(xlabel: str,
           series: Mapping[str, Mapping[str, tuple[Sequence[float], Sequence[float]]]],
           title: str, integer_x: bool = False) -> bytes:
    """One panel per metric, one line per job (group): a sweep's metrics against the swept rig
    error, or the trends of stored runs against the run's number (``integer_x``).
    series: metric -> line label -> (x values, metric values)."""
    plt = _plt()
    n = max(1, len(series))
    cols = min(3, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.5 * cols, 3.2 * rows), squeeze=False)
    for ax, (metric, groups) in zip(axes.flat, series.items(), strict=False):
        for label, (x, y) in groups.items():
            ax.plot(x, y, "o-", label=label)
        ax.set_xlabel(xlabel)
        ax.set_title(metric, fontsize=9)
        ax.grid(alpha=0.3)
        if integer_x:
            ax.xaxis.get_major_locator().set_params(integer=True)
    for ax in list(axes.flat)[n:]:
        ax.set_axis_off()
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8,
               bbox_to_anchor=(0.5, 1.0))
    fig.suptitle(title, y=1.0 + 0.04 * (1 + len(labels) // 2))
    fig.tight_layout()
    return _png(fig)


FIGURES: dict[str, Callable[[Mapping, str], bytes]] = {
    "disparity_maps": disparity_maps,
    "depth_vs_distance": depth_vs_distance,
    "calibration": calibration,
    "occupancy": occupancy,
    "paths": paths,
}


def draw_artifacts(artifacts: Mapping, key: str) -> dict[str, bytes]:
    """Every artifact with a figure kind drawn as PNG bytes (others dropped); a figure that
    fails to draw is logged and left out, never failing the job."""
    import logging

    out = {}
    for name, data in artifacts.items():
        draw = FIGURES.get(name)
        if draw is None:
            continue
        try:
            out[name] = draw(data, f"{key}: {name.replace('_', ' ')}")
        except Exception:
            logging.getLogger(__name__).exception("figure %s of %s failed", name, key)
    return out
