"""The stereo stack's overhead over OpenCV: rectify → match → reproject on a 640x480 raw pair with
128 disparities, against a bare ``StereoSGBM.compute`` (3WAY) on the same rectified pair with the
same parameters and the same left padding (the matched left band, ``fill_left_band``: 127 more
columns), timed interleaved in the same run; what the padding costs, the bare matcher with it
against without it (reported, no target: it is the price of a dense left band); and the
sub-pixel refinement the matcher adds to OpenCV's output, against the bare matcher."""

import statistics

import cv2
import numpy as np

from stereo.matcher_config import MatcherConfig
from stereo.matching import create_sgbm, refine_subpixel
from stereo.metrics import disparity_metrics
from stereo.pipeline import StereoPipeline
from stereo.testing import example_rig, raw_pair, slanted_plane_pair

TARGETS = {"sgbm": 1.3, "sgbm+wls": 2.4, "sgbm+wls-half-right": 2.4}
#: The sub-pixel refinement (stereo.matching.refine_subpixel) against the bare matcher.
REFINE_TARGET = 0.25
FIELDS = {"sgbm": {"backend": "sgbm"}, "sgbm+wls": {"backend": "sgbm+wls"},
          "sgbm+wls-half-right": {"backend": "sgbm+wls", "right_downscale": 2}}


def test_pipeline_overhead_over_bare_sgbm(report, timings):
    calib = example_rig((640, 480))
    truth = slanted_plane_pair((640, 480), d0=40.0, du=0.05, dv=0.02, focal=calib.focal,
                               baseline=calib.rectified_baseline, seed=5)
    left, right = raw_pair(truth, calib)
    configs = {name: MatcherConfig(mode="3way", num_disparities=128, **fields)
               for name, fields in FIELDS.items()}
    pipes = {b: StereoPipeline(calib, cfg) for b, cfg in configs.items()}

    cfg = configs["sgbm"]
    bare = create_sgbm(cfg.model_copy(update={"mode": "3way"}))
    # without the left band's padding, the pipeline's sgbm disparity is exactly the bare
    # matcher's, in pixels, refined (the default pads: the band costs its extra columns)
    rect = StereoPipeline(calib, cfg.model_copy(update={"fill_left_band": False})).process(
        left, right)
    grey_l, grey_r = (cv2.cvtColor(i, cv2.COLOR_RGB2GRAY) for i in (rect.left_rect,
                                                                    rect.right_rect))
    fixed = bare.compute(grey_l, grey_r)
    bare_px = np.where(fixed >= 0, fixed / np.float32(16), np.float32(np.nan))
    refined = refine_subpixel(bare_px.astype(np.float32), grey_l, grey_r)
    np.testing.assert_array_equal(np.isfinite(rect.disparity), np.isfinite(refined))
    np.testing.assert_array_equal(rect.disparity[np.isfinite(refined)],
                                  refined[np.isfinite(refined)])

    stages: dict[str, list[dict[str, float]]] = {b: [] for b in pipes}

    def run(backend):
        def _run():
            out = pipes[backend].process(left, right)
            stages[backend].append(out.timings)
        return _run

    pad = cfg.max_disparity
    padded_l, padded_r = (cv2.copyMakeBorder(g, 0, 0, pad, 0, cv2.BORDER_CONSTANT, value=0)
                          for g in (grey_l, grey_r))
    samples = timings({"bare": lambda: bare.compute(padded_l, padded_r),
                       "bare-unpadded": lambda: bare.compute(grey_l, grey_r),
                       "refine": lambda: refine_subpixel(bare_px, grey_l, grey_r),
                       **{b: run(b) for b in pipes}}, repeat=15)
    ref = samples.median("bare")
    report("stereo.refine_subpixel", 1e3 * samples.median("refine"), "ms", 1e3 * ref,
           REFINE_TARGET, ratio=samples.ratio("refine", "bare"))
    report("stereo.left_band_padding", 1e3 * samples.median("bare"), "ms",
           1e3 * samples.median("bare-unpadded"), ratio=samples.ratio("bare", "bare-unpadded"))
    print()
    for backend, target in TARGETS.items():
        keys = stages[backend][0].keys()
        for key in keys:
            stage = statistics.median(t[key] for t in stages[backend])
            report(f"stereo.{backend}.{key}", 1e3 * stage, "ms", 1e3 * ref)
        report(f"stereo.{backend}.rectify_match_reproject", 1e3 * samples.median(backend), "ms",
               1e3 * ref, target, ratio=samples.ratio(backend, "bare"))

    for backend, pipe in pipes.items():  # the timed outputs are right, not only fast
        out = pipe.process(left, right)
        mask = np.zeros((480, 640), bool)
        mask[30:-30, 160:-30] = True
        assert disparity_metrics(out.disparity, truth.disparity, mask=mask).epe < 0.5, backend
