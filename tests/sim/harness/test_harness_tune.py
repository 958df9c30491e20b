"""stereonav tune: the search, its outputs and what it says about the parameters."""

import numpy as np
import pytest

from sim.harness import tune
from stereo.config import load_config
from stereo.console import main
from stereo.matcher_config import MatcherConfig

BOX = """
obstacles: [{type: box, pose: {x: 1.2, y: 0.1}, size: [0.4, 0.6, 0.5]}]
rig: {resolution: [320, 240]}
"""
SUITE = """
name: t
checks: [{kind: stereo, frames: 2, drive: [0.3, 0.0]}]
scenarios: [{scenario: box.yaml, seeds: [0, 1]}]
sweep: {axis: camera_yaw, values: [0.01], scenarios: [{scenario: box.yaml}]}
"""


@pytest.fixture(scope="module")
def suite_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("tune")
    (d / "box.yaml").write_text(BOX)
    (d / "t.yaml").write_text(SUITE)
    return d / "t.yaml"


@pytest.fixture(scope="module")
def frames(suite_file):
    from sim.harness.suite import expand_jobs, load_suite

    suite, path = load_suite(suite_file)
    return tune.collect_frames(expand_jobs(suite, path))


def test_frames_come_from_stereo_jobs_outside_sweeps_interleaved(frames):
    assert [f.key for f in frames] == ["box/v0/s0/stereo#0", "box/v0/s1/stereo#0",
                                       "box/v0/s0/stereo#1", "box/v0/s1/stereo#1"]
    assert frames[0].left.shape == (240, 320, 3) and np.isfinite(frames[0].disparity).any()


def test_sampled_configurations_are_valid_matcher_configs():
    rng = np.random.default_rng(1)
    for _ in range(200):
        cfg = tune.make_config(MatcherConfig(), tune.sample_params(rng, tune.SPACE))
        assert cfg.p2 > cfg.p1 > 0 and cfg.block_size % 2 == 1 and cfg.num_disparities % 16 == 0


def test_search_is_seeded_halves_and_never_loses_to_the_default(frames):
    result = tune.tune(frames, trials=7, seed=3)
    again = tune.tune(frames, trials=7, seed=3)
    assert [t.objective for t in result.trials] == [t.objective for t in again.trials]
    seen = [t.frames for t in result.trials]
    assert max(seen) == 4 and min(seen) == 1 and seen.count(4) < len(seen)
    assert result.reference.frames == 4  # the default is carried to the end for comparison
    # The winner's and the default's scores, recomputed here from their configs (scores filed
    # under the wrong trial, or the wrong objective, would show)...
    from stereo.matching import Matcher
    from stereo.metrics import disparity_metrics

    for trial in (result.best, result.reference):
        matcher = Matcher(trial.config)
        again = np.mean([disparity_metrics(matcher.compute(f.left, f.right).disparity,
                                           f.disparity).as_dict()["bad_2"] for f in frames])
        assert trial.objective == pytest.approx(again, abs=1e-9)
    # ...and the winner is the lowest of all trials that saw every frame
    full = [t.objective for t in result.trials if t.frames == 4]
    assert result.best.objective == min(full) and len(full) >= 2
    assert set(result.importance) == set(tune.SPACE)
    assert all(0.0 <= v <= 1.0 for v in result.importance.values())
    assert 0.5 < result.confidence_auc <= 1.0


def test_importance_finds_the_parameter_that_drives_the_objective():
    trials = []
    rng = np.random.default_rng(0)
    for i in range(40):
        params = tune.sample_params(rng, tune.SPACE)
        t = tune.Trial(i + 1, params, None)
        t.scores[0] = 100.0 * params["wls_sigma"] + rng.normal(0, 1)
        trials.append(t)
    share = tune.importance(trials, [0], tune.SPACE)
    assert share["wls_sigma"] > 0.8
    assert max(v for k, v in share.items() if k != "wls_sigma") < 0.3


def test_tune_command_writes_a_loadable_config_and_the_trials(suite_file, tmp_path, capsys):
    out = tmp_path / "best.yaml"
    assert main(["tune", str(suite_file), "--out", str(out), "--trials", "3", "--jobs", "1",
                 "--max-frames", "1"]) == 0
    cfg = load_config(MatcherConfig, out)
    rows = (tmp_path / "best.trials.csv").read_text().splitlines()
    assert rows[0].startswith("trial,bad2_pct") and len(rows) == 5
    text = capsys.readouterr().out
    assert "AUC" in text and "eta^2" in text
    assert f"{cfg.block_size}" in rows[1].split(",")[4]


def test_a_search_wider_than_the_frames_is_refused_before_any_trial():
    # frames of 160x120: the defaults (128 disparities) fit, the search (up to 160) does not
    rng = np.random.default_rng(0)
    img = rng.integers(0, 256, (120, 160, 3), dtype=np.uint8)
    frames = [tune.TuneFrame("x#0", img, img, np.zeros((120, 160), np.float32))]
    from stereo.errors import ImageSizeError

    with pytest.raises(ImageSizeError, match=r"tune: the search \(num_disparities and "
                                             r"block_size up to 160 and 11\) on frames of "
                                             r"160x120 px: num_disparities 160 .*at least 170"):
        tune.tune(frames, trials=2)
    with pytest.raises(ImageSizeError, match=r"tune: the base configuration on frames of "
                                             r"160x120 px: num_disparities 256"):
        tune.tune(frames, trials=2, base=MatcherConfig(num_disparities=256))
