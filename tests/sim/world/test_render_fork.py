"""Rendering in processes forked after their parent rendered (issue 14, cause 0), and in the
harness's pool: each case a script in a subprocess with a timeout (a hang fails, never stalls).

A forked child renders through an OpenGL context of its own (sim.world.gl) and gets the same
pictures as its parent; a child of a child that rendered too gets a RenderError naming the start
method; the harness's local pool (spawn) and a plain fork pool run rendering jobs after the
parent rendered."""

import pytest
from script_run import run_script

FORKS = '''
import os
import sys

import numpy as np

from sim.scenario.loading import load_scenario
from sim.world.rig import SimStereoRig
from stereo.errors import RenderError


def rig():
    return SimStereoRig(load_scenario("box-2m-v0"), truth=False, width=64, height=48)


def in_child(fn):
    """Run fn in a forked child that exits as multiprocessing's do; its exit status."""
    pid = os.fork()
    if pid == 0:
        code = 0
        try:
            code = fn() or 0
        except BaseException:
            import traceback
            traceback.print_exc()
            code = 1
        sys.stdout.flush()
        os._exit(code)
    return os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])


parent = rig()
first = parent.read().left


def child():
    inherited = parent.read().left  # the parent's rig: a context of the child's own
    own = rig().read().left
    assert np.array_equal(inherited, first) and np.array_equal(own, first)

    def grandchild():  # forked from a child that rendered: refused, with the way out
        try:
            rig().read()
        except RenderError as exc:
            message = str(exc)
            assert "'fork'" in message and "spawn" in message and "forkserver" in message
            print("grandchild:", message)
            return 0
        return 3

    assert in_child(grandchild) == 0
    assert np.array_equal(rig().read().left, first)  # the child still renders after its fork


assert in_child(child) == 0
assert np.array_equal(parent.read().left, first)  # and so does the parent
parent.close()
print("ok")
'''

POOLS = '''
import multiprocessing
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import gymnasium as gym

import sim.envs  # noqa: F401
from sim.harness.checks import run_job
from sim.harness.executors import LocalExecutor
from sim.harness.suite import expand_jobs, load_suite

SCENARIO = "obstacles: [{type: box, pose: {x: 1.5, y: 0.0}, size: [0.4, 0.6, 0.5]}]\\n" \\
           "rig: {resolution: [64, 48]}\\n"
SUITE = "name: fork\\n" \\
        "checks: [{kind: stereo, frames: 1, matcher: {num_disparities: 16, block_size: 5}}]\\n" \\
        "scenarios: [{scenario: box.yaml, seeds: [0, 1]}]\\n"


def main(pool):
    env = gym.make("stereonav/StereoNav-v0", scenario="box-2m-v0", width=64, height=48)
    env.reset(seed=0)
    env.step(env.action_space.sample())  # this process has rendered
    (Path("box.yaml")).write_text(SCENARIO)
    (Path("s.yaml")).write_text(SUITE)
    suite, path = load_suite(Path("s.yaml"))
    jobs = expand_jobs(suite, path)
    if pool == "local":
        with LocalExecutor(2) as ex:
            results = [r for _, r in ex.run(jobs)]
    else:
        with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("fork")) as ex:
            results = list(ex.map(run_job, jobs))
    assert len(results) == 2 and all(r.ok for r in results), [r.error for r in results]
    assert all(r.metrics for r in results)
    env.step(env.action_space.sample())
    env.close()
    print("ok", pool)


if __name__ == "__main__":
    main(sys.argv[1])
'''


def test_forked_children_render_their_own_context_and_grandchildren_are_refused(tmp_path):
    proc = run_script(tmp_path / "forks.py", FORKS)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.endswith("ok\n"), proc.stdout
    assert "grandchild: cannot render in process" in proc.stdout
    assert "Traceback" not in proc.stderr and "EGL_BAD" not in proc.stderr, proc.stderr


@pytest.mark.parametrize("pool", ["local", "fork"])
def test_pool_jobs_render_after_the_parent_rendered(pool, tmp_path):
    proc = run_script(tmp_path / "pools.py", POOLS, pool)
    assert proc.returncode == 0, proc.stderr
    assert f"ok {pool}" in proc.stdout
    assert "Traceback" not in proc.stderr, proc.stderr
