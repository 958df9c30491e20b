"""Async vector envs made after the parent process rendered, for every multiprocessing start
method (issue 14, cause 0: with 'fork' the workers inherited the parent's OpenGL state and
``reset`` never returned). Each case is the user's script in a subprocess with a timeout, so a
hang fails the test instead of stalling the suite."""

import pytest
from script_run import run_script

SCRIPT = '''
import multiprocessing
import sys

import gymnasium as gym
import numpy as np

import sim.envs  # noqa: F401

KW = dict(scenario="box-2m-v0", width=64, height=48)


def main(method):
    env = gym.make("stereonav/StereoNav-v0", **KW)
    first, _ = env.reset(seed=0)
    env.step(env.action_space.sample())  # this process has rendered
    vec = gym.make_vec("stereonav/StereoNav-v0", num_envs=2, vectorization_mode="async",
                       vector_kwargs={"context": method}, **KW)
    obs, _ = vec.reset(seed=0)
    assert obs["left"].shape == obs["right"].shape == (2, 48, 64, 3), obs["left"].shape
    assert obs["pose"].shape == (2, 3), obs["pose"].shape
    # env 0 is seeded 0 like the first env: a worker renders the same picture, not a blank one
    assert np.array_equal(obs["left"][0], first["left"])
    obs, reward, terminated, truncated, _ = vec.step(vec.action_space.sample())
    assert obs["left"].shape == (2, 48, 64, 3) and reward.shape == (2,)
    assert obs["left"].std() > 0
    vec.close()
    assert not multiprocessing.active_children()
    env.step(env.action_space.sample())  # this process still renders
    env.close()
    print("ok", method)


if __name__ == "__main__":
    main(sys.argv[1])
'''


@pytest.mark.parametrize("method", ["fork", "forkserver", "spawn"])
def test_async_vector_env_after_the_parent_rendered(method, tmp_path):
    proc = run_script(tmp_path / "user_script.py", SCRIPT, method)
    assert proc.returncode == 0, proc.stderr
    assert f"ok {method}" in proc.stdout
    assert "Traceback" not in proc.stderr and "EGL_BAD" not in proc.stderr, proc.stderr
