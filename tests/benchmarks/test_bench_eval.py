"""``stereonav eval`` on a folder of 20 Middlebury-layout pairs of 640x480 exported by ``stereonav
render --export``, against ``stereonav disparity --rectified`` run on each pair with the pair's
range (both in this process, interleaved rounds): reading the layout, scoring, results.json and
the HTML report may cost at most 20 % on top of matching (``eval.overhead``, target <= 1.2)."""

import contextlib
import io
import itertools

from stereo.console import main
from stereo.datasets import find_benchmark

PAIRS = 20
TARGET = 1.2


def test_eval_against_disparity_on_each_pair(tmp_path, report, timings):
    data = tmp_path / "data"
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["render", "cluttered-room-v0", "--frames", str(PAIRS), "--size", "640x480",
                     "--drive", "0.3,0.2", "--export", "middlebury", "--out", str(data)]) == 0
    pairs = find_benchmark(data)
    assert len(pairs) == PAIRS
    runs = itertools.count()

    def evaluate():
        with contextlib.redirect_stdout(io.StringIO()):
            assert main(["eval", str(data), "--out", str(tmp_path / f"eval{next(runs)}")]) == 0

    def disparity_each():
        with contextlib.redirect_stdout(io.StringIO()):
            for p in pairs:
                assert main(["disparity", str(p.left), str(p.right), "--rectified",
                             "--num-disparities", str(p.num_disparities), "--out",
                             str(tmp_path / "d.pfm")]) == 0

    samples = timings({"eval": evaluate, "disparity": disparity_each}, repeat=5, warmup=1)
    report("eval.overhead", samples.median("eval"), "s", samples.median("disparity"),
           target=TARGET, ratio=samples.ratio("eval", "disparity"))
