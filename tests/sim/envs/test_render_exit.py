"""A renderer left open at interpreter exit is freed before EGL shuts down: no traceback."""

import subprocess
import sys


def test_unclosed_env_exits_cleanly():
    code = (
        "import gymnasium as gym, sim.envs.env\n"
        "e = gym.make('stereonav/StereoNav-v0', scenario='box-2m-v0', width=160, height=120)\n"
        "e.reset(seed=0)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr and "EGL_BAD_DISPLAY" not in proc.stderr
