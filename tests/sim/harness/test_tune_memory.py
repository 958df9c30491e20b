"""tune's frame set is bounded in memory, and refused before anything renders."""

import re

import pytest

from sim.harness import tune
from sim.harness.suite import expand_jobs, load_suite
from stereo.errors import ConfigError

SUITE = """
name: mem
checks: [{kind: stereo, frames: 3}]
scenarios:
  - {scenario: box.yaml}
  - {scenario: box.yaml, seeds: [1], checks: [{kind: stereo, frames: 1}]}
"""


@pytest.fixture
def jobs(tmp_path):
    (tmp_path / "box.yaml").write_text("rig: {resolution: [200, 100]}\n")
    (tmp_path / "s.yaml").write_text(SUITE)
    suite, path = load_suite(tmp_path / "s.yaml")
    return expand_jobs(suite, path)


def test_the_frame_set_size_is_frames_times_pixels_times_ten_bytes(jobs):
    assert tune.check_memory(jobs) == (3 + 1) * 200 * 100 * 10
    assert tune.check_memory(jobs, max_frames=2) == (2 + 1) * 200 * 100 * 10


def test_over_the_bound_names_the_suite_and_the_largest_cap_that_fits(jobs):
    with pytest.raises(ConfigError) as err:
        tune.check_memory(jobs, max_bytes=3 * 200_000)  # 3 frames of 200 kB fit, not 4
    text = str(err.value)
    assert text.startswith("suite 'mem': tune would keep 4 frames in memory")
    assert re.search(r"--max-frames 2$", text)  # 2 + 1 frames
    assert tune.check_memory(jobs, max_frames=2, max_bytes=3 * 200_000) == 600_000
    with pytest.raises(ConfigError, match="even one frame per check is over it"):
        tune.check_memory(jobs, max_bytes=200_000)


def test_collect_frames_refuses_before_rendering(jobs, monkeypatch):
    import sim.harness.check_stereo as check_stereo

    def no_render(*args, **kwargs):
        raise AssertionError("rendered")

    monkeypatch.setattr(check_stereo, "render_frames", no_render)
    monkeypatch.setattr(tune, "MAX_FRAME_BYTES", 1000)
    with pytest.raises(ConfigError, match="over its bound"):
        tune.collect_frames(jobs)
