"""``stereonav eval``: the stereo stack on every pair of a benchmark folder (Middlebury, KITTI
2015, ETH3D; :mod:`stereo.datasets`), scored with each benchmark's own measures."""

from __future__ import annotations

import argparse

from stereo.cli.common import format_table

EVAL_HELP = """\
Find the benchmark layout of DIR (Middlebury 2014/2021 or ETH3D two-view scene folders, KITTI
2015's training/), match every pair with the pair's disparity range (ndisp of calib.txt rounded
up to a multiple of 16; 192 for KITTI) and score it with the benchmark's own measures:
  Middlebury  bad-0.5/1/2/4 and avgerr, all and non-occluded pixels
  KITTI       D1 over all pixels, background, foreground (obj_map/) and non-occluded ones
  ETH3D       bad-1/2 and avgerr, all and non-occluded pixels
A pixel without a disparity counts as bad; density (% of the truth's pixels estimated) is given
with every figure, avgerr is over the estimated pixels. Writes into OUT (empty or new):
  results.json          every pair's range, measures, density and time, and the means
  report.html           the tables, and per pair the disparity and its errors > 2 px
  disparity/NAME.pfm    the stack's disparity of each pair (px, inf = none)"""


def register(sub: argparse._SubParsersAction) -> None:
    from stereo.cli.disparity import MATCHER_OPTIONS
    from stereo.matcher_config import BACKENDS

    p = sub.add_parser("eval", description=EVAL_HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dir", metavar="DIR", help="benchmark folder")
    p.add_argument("--out", required=True, metavar="OUT", help="output folder (empty or new)")
    p.add_argument("--config", metavar="YAML", help="matcher configuration (MatcherConfig fields)")
    p.add_argument("--backend", metavar="BACKEND",
                   help=f"matcher backend: {', '.join(BACKENDS)} or a plug-in "
                        "package.module:ClassName (overrides the configuration's)")
    for option, what in MATCHER_OPTIONS.items():
        extra = ", instead of each pair's range" if "disparit" in option else ""
        p.add_argument(option, type=int, metavar="PX", help=f"{what}{extra}")
    p.set_defaults(func=run_eval)


#: The measures shown in the table, per layout: (region, measure).
COLUMNS = {
    "middlebury": [("all", "bad-0.5"), ("all", "bad-1"), ("all", "bad-2"), ("all", "bad-4"),
                   ("all", "avgerr"), ("all", "density"), ("nonocc", "bad-2"),
                   ("nonocc", "avgerr"), ("nonocc", "density")],
    "kitti": [("all", "D1"), ("bg", "D1"), ("fg", "D1"), ("noc", "D1"), ("all", "density")],
    "eth3d": [("all", "bad-1"), ("all", "bad-2"), ("all", "avgerr"), ("all", "density"),
              ("nonocc", "bad-1"), ("nonocc", "bad-2"), ("nonocc", "avgerr")],
}


def _label(region: str, measure: str) -> str:
    if measure == "D1":
        return f"D1-{region} %"
    unit = " px" if measure == "avgerr" else " %"
    return f"{measure} {region}{unit}"


def _png(rgb) -> bytes:
    import cv2

    _, png = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR),
                          [cv2.IMWRITE_PNG_COMPRESSION, 1])
    return png.tobytes()


#: Width of the report's pictures, px.
THUMBNAIL_WIDTH = 320


def _pictures(data, disparity, max_disparity: int) -> tuple[bytes, bytes]:
    """Colour disparity, and errors > 2 px in red (missing in grey) over the dimmed left image
    (the left image itself without truth), at :data:`THUMBNAIL_WIDTH` (nearest samples of the
    disparities)."""
    import cv2
    import numpy as np

    from stereo.io import colorize_disparity

    h, w = disparity.shape
    size = (min(w, THUMBNAIL_WIDTH), max(1, round(h * min(w, THUMBNAIL_WIDTH) / w)))
    left = cv2.resize(data.left, size, interpolation=cv2.INTER_AREA)
    est = cv2.resize(disparity, size, interpolation=cv2.INTER_NEAREST)
    disparity_png = _png(colorize_disparity(est, max_disparity))
    if data.truth is None:
        return disparity_png, _png(left)
    truth = cv2.resize(data.truth, size, interpolation=cv2.INTER_NEAREST)
    known = np.isfinite(truth)
    dim = cv2.cvtColor(cv2.cvtColor(left, cv2.COLOR_RGB2GRAY) // 2, cv2.COLOR_GRAY2RGB)
    with np.errstate(invalid="ignore"):
        dim[known & (np.abs(est - truth) > 2)] = (230, 30, 30)
    dim[known & ~np.isfinite(est)] = (150, 150, 150)
    return disparity_png, _png(dim)


def _html(results: dict, tables: dict[str, tuple[list[str], list[list]]],
          pictures: dict[str, tuple[bytes, bytes]]) -> str:
    import html

    from stereo.html_page import CSS, img, table

    parts = ["<!doctype html><html><head><meta charset='utf-8'>",
             f"<title>stereonav eval: {html.escape(results['dataset'])}</title>",
             f"<style>{CSS}</style></head><body>",
             f"<h1>stereonav eval: {html.escape(results['dataset'])}</h1>",
             f"<p>Matcher backend <b>{html.escape(results['matcher']['backend'])}</b>; "
             f"{len(results['pairs'])} pair(s). A pixel without a disparity counts as bad; "
             "density is the share of the truth's pixels estimated.</p>"]
    for layout, (headers, rows) in tables.items():
        parts += [f"<h2>{html.escape(layout)}</h2>", table(headers, rows, left=2)]
    notes = sorted({n for p in results["pairs"] for n in p["notes"]})
    if notes:
        parts.append("<ul>" + "".join(f"<li>{html.escape(n)}</li>" for n in notes) + "</ul>")
    for name, (disp, errors) in pictures.items():
        parts.append(f"<details><summary>{html.escape(name)}</summary>" + img(disp, "disparity")
                     + img(errors, "errors > 2 px (red), missing (grey) over the left image")
                     + "</details>")
    parts.append("</body></html>")
    return "\n".join(parts)


def run_eval(args: argparse.Namespace) -> int:
    import json
    import math
    import time
    from pathlib import Path

    import numpy as np

    from stereo.atomic import OutputSet, write_text_atomic
    from stereo.cli.disparity import _matcher_config
    from stereo.datasets import find_benchmark, read_pair, score
    from stereo.errors import ImageSizeError
    from stereo.io import write_pfm
    from stereo.outputs import check_outputs, folder_output
    from stereo.plugins import create_matcher

    out = Path(args.out)
    check_outputs([folder_output("--out", out)], inputs=(args.dir, args.config))
    base = _matcher_config(args)
    pairs = find_benchmark(args.dir)
    records, pictures = [], {}
    tables: dict[str, tuple[list[str], list[list]]] = {}
    with OutputSet() as outputs:
        staged = outputs.folder(out)
        for pair in pairs:
            cfg = base
            if args.num_disparities is None and args.min_disparity is None:
                cfg = base.model_copy(update={"num_disparities": pair.num_disparities,
                                              "min_disparity": pair.min_disparity})
            data = read_pair(pair)
            h, w = data.left.shape[:2]
            try:
                cfg.check_image_size(w, h)
            except ImageSizeError as exc:
                raise ImageSizeError(f"{pair.left}: {exc}") from None
            t0 = time.perf_counter()
            disparity = create_matcher(cfg).compute(data.left, data.right).disparity
            seconds = time.perf_counter() - t0
            scores, notes = score(pair, data, disparity) if data.truth is not None else (
                {"all": {"density": 100.0 * float(np.isfinite(disparity).mean())}},
                ["no truth: density of the whole image only"])
            write_pfm(staged / "disparity" / f"{pair.name}.pfm", disparity)
            pictures[pair.name] = _pictures(data, disparity, cfg.max_disparity)
            records.append({"name": pair.name, "layout": pair.layout, "size": [w, h],
                            "min_disparity": cfg.min_disparity,
                            "num_disparities": cfg.num_disparities, "seconds": seconds,
                            "scores": scores, "notes": notes})
            columns = COLUMNS[pair.layout]
            headers, rows = tables.setdefault(pair.layout, (
                ["pair", "range px", *(_label(*c) for c in columns), "ms"], []))
            rows.append([pair.name, f"{cfg.min_disparity}..{cfg.max_disparity}",
                         *(scores.get(r, {}).get(m, math.nan) for r, m in columns),
                         1e3 * seconds])
        for headers, rows in tables.values():
            if len(rows) > 1:
                rows.append(["mean", "", *(float(np.nanmean([r[i] for r in rows]))
                                           if any(not math.isnan(r[i]) for r in rows)
                                           else math.nan for i in range(2, len(headers)))])
        results = {"dataset": str(args.dir), "matcher": base.model_dump(mode="json"),
                   "pairs": records,
                   "means": {layout: dict(zip(headers[2:], rows[-1][2:], strict=True))
                             for layout, (headers, rows) in tables.items()}}
        write_text_atomic(staged / "results.json",
                          json.dumps(results, indent=1, allow_nan=True) + "\n")
        write_text_atomic(staged / "report.html", _html(results, tables, pictures))
    for layout, (headers, rows) in tables.items():
        print(f"{layout}: {len([r for r in rows if r[0] != 'mean'])} pair(s)")
        print(format_table(headers, rows))
    for note in sorted({n for r in records for n in r["notes"]}):
        print(f"note: {note}")
    print(f"wrote {out / 'results.json'}, {out / 'report.html'}, {out / 'disparity'}/")
    return 0
