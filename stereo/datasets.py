"""Public stereo benchmarks' folder layouts, both ways: finding and reading their pairs, scoring a
disparity with each benchmark's own measures, and writing pairs in their layouts.

Layouts (:func:`find_benchmark` looks in this order; one scene may be ``DIR`` itself):

- ``kitti``, KITTI 2015 (``DIR`` or ``DIR/training``): ``image_2/NNNNNN_10.png`` (left),
  ``image_3/NNNNNN_10.png`` (right), ``disp_occ_0/`` (all pixels) and ``disp_noc_0/``
  (non-occluded) as 16-bit PNG, ``d = value / 256``, 0 = unknown; ``obj_map/`` (foreground
  objects > 0) and ``calib_cam_to_cam/NNNNNN.txt`` (``P_rect_02``, ``P_rect_03``) where present.
  KITTI gives no disparity range: :data:`KITTI_NUM_DISPARITIES`.
- ``middlebury``, Middlebury 2014/2021 (one folder per scene): ``im0.png``, ``im1.png``,
  ``disp0.pfm`` (inf = unknown), ``calib.txt`` (``cam0``, ``cam1``, ``doffs``, ``baseline`` in
  mm, ``width``, ``height``, ``ndisp``, ``vmin``, ``vmax``), ``mask0nocc.png`` where present
  (255 = non-occluded, 128 = occluded).
- ``eth3d``, ETH3D two-view (one folder per scene): ``im0.png``, ``im1.png``, ``disp0GT.pfm``,
  ``mask0nocc.png`` (255 = non-occluded), ``calib.txt`` as Middlebury's.

Measures (percentages; a pixel without an estimate counts as bad, so every rate comes with the
density, the share of truth pixels estimated; mean errors are over the estimated pixels):

- Middlebury: bad-0.5/1/2/4 and avgerr, over all and over non-occluded pixels.
- KITTI: D1 (error > 3 px and > 5 % of the truth) over all pixels (disp_occ), background and
  foreground (obj_map; without it D1-bg/fg are not computed and a note says so), and over
  non-occluded pixels (disp_noc).
- ETH3D: bad-1/2 and avgerr, over all and over non-occluded pixels.

Problems with a dataset (no layout, a calib.txt without ``ndisp``, a disparity file or mask of
another size than its images) raise :class:`~stereo.errors.StereonavError` subclasses naming
the file.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from stereo.errors import ConfigError, ImageSizeError, InputFileError
from stereo.io import (
    read_gray_image,
    read_image,
    read_kitti_disparity,
    read_pfm,
    write_image,
    write_kitti_disparity,
    write_pfm,
)
from stereo.metrics import bad_pixels, disparity_metrics

LAYOUTS = ("middlebury", "kitti", "eth3d")
#: Disparities searched on KITTI pairs (its files give no range; 192 px holds KITTI 2015's truth).
KITTI_NUM_DISPARITIES = 192
#: Values of mask0nocc.png (Middlebury's convention; ETH3D's non-occluded value is the same).
NONOCC, OCCLUDED = 255, 128
_CALIB_FIELDS = ("cam0", "cam1", "doffs", "baseline", "width", "height", "ndisp")


@dataclass(frozen=True)
class BenchmarkPair:
    """One pair of a benchmark folder.

    name: the scene (folder) or frame name; layout: one of :data:`LAYOUTS`; left, right:
    image files; truth: the disparity file of all pixels, or None (a test split); nonocc: the
    non-occluded mask (Middlebury, ETH3D) or disparity (KITTI disp_noc_0) file, or None;
    objects: KITTI's obj_map file, or None; min_disparity, num_disparities: the range to search
    (px; num_disparities a multiple of 16); calib: the calibration fields read (numbers).
    """

    name: str
    layout: str
    left: Path
    right: Path
    truth: Path | None
    nonocc: Path | None = None
    objects: Path | None = None
    min_disparity: int = 0
    num_disparities: int = KITTI_NUM_DISPARITIES
    calib: dict[str, float] = field(default_factory=dict)


def _round16(ndisp: float) -> int:
    return max(16, 16 * math.ceil(ndisp / 16))


def read_calib_txt(path: Path) -> dict[str, float]:
    """Middlebury/ETH3D ``calib.txt``: ``key=value`` lines; ``cam0``/``cam1`` (``[fx 0 cx; 0 fy
    cy; 0 0 1]``) give ``f``, ``cx0``, ``cx1``, ``cy``; every other value a number. A missing
    field of :data:`_CALIB_FIELDS` or a value that is not a number is a ConfigError naming
    the file and field."""
    if not path.is_file():
        raise InputFileError(f"{path}: file not found")
    fields: dict[str, str] = {}
    for line in path.read_text(errors="replace").splitlines():
        key, eq, value = line.partition("=")
        if eq:
            fields[key.strip()] = value.strip()
    missing = [k for k in _CALIB_FIELDS if k not in fields]
    if missing:
        what = {"ndisp": " (the scene's disparity range)"}
        raise ConfigError(f"{path}: no {', '.join(missing)}"
                          + "".join(what.get(k, "") for k in missing))
    out: dict[str, float] = {}
    for key, value in fields.items():
        try:
            if key in ("cam0", "cam1"):
                m = np.array([[float(v) for v in row.split()]
                              for row in value.strip("[] ").split(";")])
                if m.shape != (3, 3):
                    raise ValueError
                out["f"], out["cy"], out[f"cx{key[-1]}"] = m[0, 0], m[1, 2], m[0, 2]
            else:
                out[key] = float(value)
        except ValueError:
            if key in _CALIB_FIELDS or key in ("vmin", "vmax"):
                raise ConfigError(f"{path}: {key}: expected a number (cam0/cam1: a 3x3 matrix "
                                  f"[fx 0 cx; 0 fy cy; 0 0 1]), got {value!r}") from None
    if not out["ndisp"] > 0:
        raise ConfigError(f"{path}: ndisp: expected a positive number of disparities, got "
                          f"{fields['ndisp']!r}")
    return out


def _scene(folder: Path) -> BenchmarkPair | None:
    """A Middlebury or ETH3D scene folder (im0.png, im1.png, calib.txt), else None."""
    if not all((folder / n).is_file() for n in ("im0.png", "im1.png", "calib.txt")):
        return None
    eth3d = (folder / "disp0GT.pfm").is_file()
    truth = folder / ("disp0GT.pfm" if eth3d else "disp0.pfm")
    mask = folder / "mask0nocc.png"
    calib = read_calib_txt(folder / "calib.txt")
    return BenchmarkPair(folder.name, "eth3d" if eth3d else "middlebury", folder / "im0.png",
                         folder / "im1.png", truth if truth.is_file() else None,
                         mask if mask.is_file() else None, None, 0, _round16(calib["ndisp"]),
                         calib)


def _kitti_calib(path: Path) -> dict[str, float]:
    """f, cx, cy and baseline (m) from KITTI's P_rect_02 / P_rect_03, when the file has them."""
    rows = {}
    for line in path.read_text(errors="replace").splitlines():
        key, _, value = line.partition(":")
        rows[key.strip()] = value
    try:
        p2, p3 = (np.array([float(v) for v in rows[k].split()]).reshape(3, 4)
                  for k in ("P_rect_02", "P_rect_03"))
    except (KeyError, ValueError):
        return {}
    return {"f": p2[0, 0], "cx0": p2[0, 2], "cy": p2[1, 2],
            "baseline": 1000.0 * (p2[0, 3] - p3[0, 3]) / p2[0, 0]}


def _kitti(root: Path) -> list[BenchmarkPair] | None:
    base = next((r for r in (root, root / "training") if (r / "image_2").is_dir()
                 and (r / "image_3").is_dir()), None)
    if base is None:
        return None
    pairs = []
    for left in sorted((base / "image_2").glob("*_10.png")):
        name = left.name

        def opt(folder: str, file: str = name) -> Path | None:
            p = base / folder / file
            return p if p.is_file() else None

        calib = opt("calib_cam_to_cam", name.replace("_10.png", ".txt"))
        pairs.append(BenchmarkPair(left.stem, "kitti", left, base / "image_3" / name,
                                   opt("disp_occ_0"), opt("disp_noc_0"), opt("obj_map"),
                                   0, KITTI_NUM_DISPARITIES,
                                   _kitti_calib(calib) if calib else {}))
    return pairs


def find_benchmark(folder: str | os.PathLike[str]) -> list[BenchmarkPair]:
    """Every pair of a benchmark folder (module docstring: the layouts), in name order.

    Raises InputFileError when ``folder`` is missing or in no known layout (saying what was
    looked for), ConfigError for a calib.txt without a field it needs.
    """
    root = Path(folder)
    if not root.is_dir():
        raise InputFileError(f"{root}: dataset folder not found" if not root.exists()
                             else f"{root}: not a folder")
    pairs = _kitti(root)
    if not pairs:
        one = _scene(root)
        pairs = [one] if one else [p for d in sorted(root.iterdir()) if d.is_dir()
                                   for p in [_scene(d)] if p]
    if not pairs:
        raise InputFileError(
            f"{root}: no benchmark layout found (looked for Middlebury or ETH3D scenes: "
            "im0.png, im1.png and calib.txt, with disp0.pfm or disp0GT.pfm, in the folder or "
            "its subfolders; and KITTI 2015: image_2/ and image_3/ with *_10.png, in the "
            "folder or its training/)")
    return pairs


@dataclass(frozen=True)
class PairData:
    """A pair read: left, right (H, W, 3) uint8 RGB; truth (H, W) float32 px, NaN = unknown,
    or None; nonocc, objects: (H, W) bool masks or None."""

    left: np.ndarray
    right: np.ndarray
    truth: np.ndarray | None
    nonocc: np.ndarray | None
    objects: np.ndarray | None


def _sized(arr: np.ndarray, path: Path, image: Path, shape: tuple[int, ...]) -> np.ndarray:
    if arr.shape[:2] != shape:
        raise ImageSizeError(f"{path}: {arr.shape[1]}x{arr.shape[0]} px but {image.name} is "
                             f"{shape[1]}x{shape[0]} px")
    return arr


def read_pair(pair: BenchmarkPair) -> PairData:
    """Read a pair's images, truth and masks; every file checked against the left image's
    size (ImageSizeError naming the file otherwise)."""
    left, right = read_image(pair.left), read_image(pair.right)
    shape = left.shape[:2]
    _sized(right, pair.right, pair.left, shape)
    truth = nonocc = objects = None
    if pair.truth is not None:
        reader = read_kitti_disparity if pair.layout == "kitti" else read_pfm
        truth = _sized(reader(pair.truth), pair.truth, pair.left, shape)
        if truth.ndim != 2:
            raise InputFileError(f"{pair.truth}: expected a one-channel disparity")
    if pair.nonocc is not None:
        if pair.layout == "kitti":
            nonocc = np.isfinite(_sized(read_kitti_disparity(pair.nonocc), pair.nonocc,
                                        pair.left, shape))
        else:
            nonocc = _sized(read_gray_image(pair.nonocc), pair.nonocc, pair.left,
                            shape) == NONOCC
    if pair.objects is not None:
        objects = _sized(read_gray_image(pair.objects), pair.objects, pair.left, shape) > 0
    return PairData(left, right, truth, nonocc, objects)


# --- measures ----------------------------------------------------------------------------------

def _rates(estimate: np.ndarray, truth: np.ndarray, mask: np.ndarray | None,
           thresholds: tuple[float, ...]) -> dict[str, float]:
    m = disparity_metrics(estimate, truth, mask=mask)
    rates = bad_pixels(estimate, truth, thresholds, mask=mask)
    return {**{f"bad-{t:g}": r for t, r in zip(thresholds, rates, strict=True)},
            "avgerr": m.epe, "density": m.density}


def _middlebury(est: np.ndarray, data: PairData) -> tuple[dict[str, dict[str, float]], list[str]]:
    regions = {"all": None, "nonocc": data.nonocc}
    notes = [] if data.nonocc is not None else ["no mask0nocc.png: nonocc not computed"]
    return {r: _rates(est, data.truth, m, (0.5, 1, 2, 4)) for r, m in regions.items()
            if r == "all" or m is not None}, notes


def _eth3d(est: np.ndarray, data: PairData) -> tuple[dict[str, dict[str, float]], list[str]]:
    notes = [] if data.nonocc is not None else ["no mask0nocc.png: nonocc not computed"]
    return {r: _rates(est, data.truth, m, (1, 2)) for r, m in
            (("all", None), ("nonocc", data.nonocc)) if r == "all" or m is not None}, notes


def _kitti_scores(est: np.ndarray, data: PairData) -> tuple[dict[str, dict[str, float]],
                                                             list[str]]:
    def d1(truth: np.ndarray, mask: np.ndarray | None) -> dict[str, float]:
        m = disparity_metrics(est, truth, mask=mask)
        return {"D1": m.d1, "density": m.density}

    scores = {"all": d1(data.truth, None)}
    notes = []
    if data.objects is not None:
        scores["bg"], scores["fg"] = d1(data.truth, ~data.objects), d1(data.truth, data.objects)
    else:
        notes.append("no obj_map/: D1-bg and D1-fg not computed")
    if data.nonocc is not None:
        noc = np.where(data.nonocc, data.truth, np.nan)
        scores["noc"] = d1(noc, None)
    return scores, notes


#: Each layout's scoring: (estimate, pair data) → ({region: {measure: value}}, notes).
SCORERS: dict[str, Callable[[np.ndarray, PairData],
                            tuple[dict[str, dict[str, float]], list[str]]]] = {
    "middlebury": _middlebury, "kitti": _kitti_scores, "eth3d": _eth3d}


def score(pair: BenchmarkPair, data: PairData, estimate: np.ndarray
          ) -> tuple[dict[str, dict[str, float]], list[str]]:
    """The benchmark's own measures of ``estimate`` ((H, W) float32 px, NaN = invalid) for a
    pair with truth: ({region: {measure: value}}, notes on what could not be computed)."""
    return SCORERS[pair.layout](estimate, data)


# --- writing the layouts -------------------------------------------------------------------------

def occlusion_mask(disparity: np.ndarray, tolerance: float = 1.0) -> np.ndarray:
    """Non-occluded pixels of a left-view disparity ((H, W) px, NaN = unknown): the pixel's
    match ``u - d`` lies in the right image and no pixel of the same row that lands on the same
    right-image column is nearer (larger disparity by more than ``tolerance`` px). (H, W) bool."""
    h, w = disparity.shape
    known = np.isfinite(disparity)
    d = np.where(known, disparity, -np.inf)
    xr = np.rint(np.arange(w)[None, :] - np.where(known, disparity, 0)).astype(np.int64)
    inside = known & (xr >= 0) & (xr < w)
    rows = np.broadcast_to(np.arange(h)[:, None], (h, w))
    nearest = np.full((h, w), -np.inf)
    np.maximum.at(nearest, (rows[inside], xr[inside]), d[inside])
    visible = np.zeros((h, w), bool)
    visible[inside] = d[inside] >= nearest[rows[inside], xr[inside]] - tolerance
    return visible


def _calib_txt(f: float, cx0: float, cx1: float, cy: float, baseline_m: float,
               size: tuple[int, int], disparity: np.ndarray) -> str:
    finite = disparity[np.isfinite(disparity)]
    vmin, vmax = (math.floor(finite.min()), math.ceil(finite.max())) if finite.size else (0, 0)
    w, h = size
    return (f"cam0=[{f:.6f} 0 {cx0:.6f}; 0 {f:.6f} {cy:.6f}; 0 0 1]\n"
            f"cam1=[{f:.6f} 0 {cx1:.6f}; 0 {f:.6f} {cy:.6f}; 0 0 1]\n"
            f"doffs={cx1 - cx0:.6f}\nbaseline={1000.0 * baseline_m:.6f}\nwidth={w}\n"
            f"height={h}\nndisp={vmax + 1}\nisint=0\nvmin={vmin}\nvmax={vmax}\n")


def write_pair(folder: str | os.PathLike[str], layout: str, name: str, left: np.ndarray,
               right: np.ndarray, disparity: np.ndarray, focal: float, baseline: float,
               principal: tuple[float, float, float]) -> None:
    """Write a rectified pair and its truth in a benchmark layout under ``folder``.

    left, right: (H, W, 3) uint8 RGB, rectified; disparity: (H, W) float32 px of the left
    view, NaN = unknown; focal: px; baseline: m; principal: (cx left, cx right, cy) px.
    Middlebury and ETH3D: ``folder/name/`` (``ndisp`` = the largest true disparity + 1);
    KITTI: ``folder/training/*/name_10.png`` (``name`` a number). The non-occluded mask comes
    from :func:`occlusion_mask`.
    """
    from stereo.atomic import write_text_atomic

    root = Path(folder)
    h, w = disparity.shape
    nonocc = occlusion_mask(disparity)
    cx0, cx1, cy = principal
    if layout == "kitti":
        base = root / "training"
        finite = disparity[np.isfinite(disparity)]
        if finite.size and finite.max() > 65535 / 256:
            raise ConfigError(f"{name}: a true disparity of {finite.max():.1f} px does not fit "
                              "KITTI's 16-bit PNG (at most 255.99 px)")
        write_image(base / "image_2" / f"{name}_10.png", left)
        write_image(base / "image_3" / f"{name}_10.png", right)
        write_kitti_disparity(base / "disp_occ_0" / f"{name}_10.png", disparity)
        write_kitti_disparity(base / "disp_noc_0" / f"{name}_10.png",
                              np.where(nonocc, disparity, np.nan))
        p2 = f"{focal:.6e} 0 {cx0:.6e} 0 0 {focal:.6e} {cy:.6e} 0 0 0 1 0"
        p3 = (f"{focal:.6e} 0 {cx1:.6e} {-focal * baseline:.6e} 0 {focal:.6e} {cy:.6e} 0 "
              "0 0 1 0")
        write_text_atomic(base / "calib_cam_to_cam" / f"{name}.txt",
                          f"S_rect_02: {w:.6e} {h:.6e}\nP_rect_02: {p2}\n"
                          f"S_rect_03: {w:.6e} {h:.6e}\nP_rect_03: {p3}\n")
        return
    if layout not in LAYOUTS:
        raise ConfigError(f"export: expected one of {', '.join(LAYOUTS)}, got {layout!r}")
    scene = root / name
    write_image(scene / "im0.png", left)
    write_image(scene / "im1.png", right)
    write_pfm(scene / ("disp0GT.pfm" if layout == "eth3d" else "disp0.pfm"), disparity)
    mask = np.where(nonocc, NONOCC, np.where(np.isfinite(disparity), OCCLUDED, 0))
    write_image(scene / "mask0nocc.png", mask.astype(np.uint8))
    write_text_atomic(scene / "calib.txt",
                      _calib_txt(focal, cx0, cx1, cy, baseline, (w, h), disparity))

