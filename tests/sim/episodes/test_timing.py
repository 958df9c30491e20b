"""Frames as a camera delivers them (``timing:``): frame period, lost frames, command latency."""

import numpy as np
import pytest
import yaml

from sim.episodes.timing import IMMEDIATE, CameraTiming
from sim.scenario.loading import load_scenario
from sim.scenario.registry import SCENARIOS_DIR
from sim.scenario.schema import TimingConfig
from stereo.console import main
from stereo.errors import ConfigError

IDLE = np.zeros(2)


def drive(timing: CameraTiming, steps: int, compute_s: float = 0.0):
    """(steps whose frame arrived, the command driving each step); command k = the step's
    number, so which frame's command drives is readable."""
    seen, driving = [], []
    for step in range(steps):
        if timing.frame_arrives(step):
            seen.append(step)
            timing.submit(step, np.array([step, 0.0]), compute_s)
        driving.append(timing.action(step)[0])
    return seen, driving


def test_without_timing_every_frame_drives_its_own_step():
    seen, driving = drive(CameraTiming(IMMEDIATE, 0.1, 0, IDLE), 6)
    assert seen == list(range(6)) and driving == list(range(6))


def test_frame_period_and_latency():
    timing = CameraTiming(TimingConfig(fps=5.0, latency_s=0.25), 0.1, 0, IDLE)
    seen, driving = drive(timing, 9)
    assert seen == [0, 2, 4, 6, 8]
    # 0.25 s is 3 control steps (rounded up): frame 0's command drives from step 3 on
    assert driving == [0, 0, 0, 0, 0, 2, 2, 4, 4]
    assert timing.metrics()["command_delay_s"] == pytest.approx(0.3)


def test_measured_latency_is_the_agents_own_time():
    timing = CameraTiming(TimingConfig(latency_s="measured"), 0.1, 0, IDLE)
    _, driving = drive(timing, 4, compute_s=0.15)  # 2 steps late
    assert driving == [0, 0, 0, 1]


def test_lost_frames_are_seeded_and_hold_the_command():
    config = TimingConfig(drop_rate=0.3)
    a, b = (drive(CameraTiming(config, 0.1, 7, IDLE), 200) for _ in range(2))
    assert a == b  # the same seed loses the same frames
    seen, driving = a
    assert 0.2 < 1 - len(seen) / 200 < 0.4
    lost = sorted(set(range(200)) - set(seen))
    assert all(driving[k] == driving[k - 1] for k in lost if k > 0)
    assert drive(CameraTiming(config, 0.1, 8, IDLE), 200)[0] != seen


@pytest.mark.parametrize(("timing", "message"), [
    ({"fps": 0}, "timing.fps"),
    ({"fps": 3}, "a frame period must be a whole number of episode.control_dt"),
    ({"latency_s": -0.1}, "timing.latency_s"),
    ({"drop_rate": 1.0}, "timing.drop_rate"),
])
def test_bad_timing_is_one_line_naming_the_field(tmp_path, capsys, timing, message):
    path = tmp_path / "timed.yaml"
    path.write_text(yaml.safe_dump({"extends": str(SCENARIOS_DIR / "box_1m.yaml"),
                                    "timing": timing}))
    with pytest.raises(ConfigError, match=message):
        load_scenario(path)
    assert main(["episode", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "timed.yaml" in err and message in err
