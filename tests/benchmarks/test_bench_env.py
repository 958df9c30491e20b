"""The closed loop's speed on this machine's CPUs.

- ``env.stereo_step.<stage>``: one StereoAgent step at 640x480 with 128 disparities (the
  scenario's default matcher: SGBM 3-way) in ``box-2m-v1`` — render, physics, rectify, match,
  reproject, occupancy, plan, follow — each against a bare ``cv2.StereoSGBM.compute`` on the
  same pair with the same parameters, timed interleaved in the same rounds.
- ``env.stereo_step.budget``: the whole step (agent + env, the safety layer and recoveries
  included) against the 100 ms budget (10 steps/s), target <= 1; ``env.stereo_step.cpu``: its
  CPU time (all threads) against the 2 cores x 100 ms the budget allows, the same figure without
  the wall-clock noise of a shared machine. ``env.stereo_step_vo.*``: the same with the stack's
  pose from its own stereo visual odometry (``agent.pose.source: visual_odometry``), the Pi's
  loop: the whole stack at 10 frames/s. ``<name>.stack``: the stack's own time in the step
  (the simulator's render and physics left out: what the Pi's loop runs per frame) against the
  same 100 ms.
- ``env.step_320``: ``StereoNavEnv.step`` without an agent at 320x240 against the bare rig doing
  the same work (physics for one control period, then the stereo pair with truth) on the same
  OpenGL context: the env's own overhead (contacts, observations, reward), target <= 1.3.
- ``env.step_320.budget``: the same step against the 30 steps/s floor (33.3 ms), target <= 1.
"""

import dataclasses
import statistics
import time

import cv2
import numpy as np
import pytest

from sim.envs.env import StereoNavEnv
from sim.episodes.agents import StereoAgent
from stereo.matching import create_sgbm

STEREO_FLOOR_S = 1 / 10
ENV_FLOOR_S = 1 / 30


@pytest.mark.parametrize("source", ["truth", "visual_odometry"])
def test_stereo_agent_step_640x480(report, timings, source):
    env = StereoNavEnv("box-2m-v1", width=640, height=480, randomize=False)
    obs, _ = env.reset(seed=0)
    spec = env.task.scenario
    agent_spec = spec.agent.model_copy(update={
        "pose": spec.agent.pose.model_copy(update={"source": source})})
    agent = StereoAgent(dataclasses.replace(
        env.task, scenario=spec.model_copy(update={"agent": agent_spec})))
    name = "env.stereo_step" if source == "truth" else "env.stereo_step_vo"
    cfg = agent.matcher_config
    assert cfg.num_disparities == 128
    bare = create_sgbm(cfg.model_copy(update={"mode": "3way"}))
    grey = [cv2.cvtColor(obs[k], cv2.COLOR_RGB2GRAY) for k in ("left", "right")]
    state = {"obs": obs}
    stages: list[dict[str, float]] = []
    cpu: list[float] = []

    def step():
        c0 = time.process_time()
        action = agent.act(state["obs"])
        obs, _, terminated, truncated, _ = env.step(action)
        cpu.append(time.process_time() - c0)
        stages.append({**agent.trace.timings, **env.timings})
        if terminated or truncated:
            obs, _ = env.reset(seed=0)
            agent.reset()
        state["obs"] = obs

    samples = timings({"bare": lambda: bare.compute(*grey), "step": step}, repeat=30, warmup=3)
    env.close()
    ref = samples.median("bare")
    print()
    measured = stages[-30:]
    for stage in ("render", "physics", "rectify", "match", "reproject", "pose", "occupancy",
                  "plan", "follow"):
        report(f"{name}.{stage}", 1e3 * statistics.median(s[stage] for s in measured),
               "ms", 1e3 * ref)
    total = samples.median("step")
    report(f"{name}.total", 1e3 * total, "ms", 1e3 * ref,
           ratio=samples.ratio("step", "bare"))
    report(f"{name}.budget", 1e3 * total, "ms", 1e3 * STEREO_FLOOR_S, target=1.0)
    report(f"{name}.cpu", 1e3 * statistics.median(cpu[-30:]), "ms",
           2e3 * STEREO_FLOOR_S, target=1.0)
    report(f"{name}.stack", 1e3 * statistics.median(s["total"] for s in measured), "ms",
           1e3 * STEREO_FLOOR_S, target=1.0)
    print(f"{name}: {1 / total:.2f} steps/s (floor 10)")


def test_env_step_without_agent_320x240(report, timings):
    env = StereoNavEnv("empty-room-v0", width=320, height=240, randomize=False)
    env.reset(seed=0)
    rig = env.rig
    still = np.zeros(2, np.float32)

    def env_step():
        _, _, terminated, truncated, _ = env.step(still)
        assert not (terminated or truncated)

    def bare_step():
        rig.step(env.control_dt)
        rig.read()

    samples = timings({"bare": bare_step, "env": env_step}, repeat=60, warmup=5)
    env.close()
    step = samples.median("env")
    print()
    report("env.step_320", 1e3 * step, "ms", 1e3 * samples.median("bare"), target=1.3,
           ratio=samples.ratio("env", "bare"))
    report("env.step_320.budget", 1e3 * step, "ms", 1e3 * ENV_FLOOR_S, target=1.0)
    print(f"env.step_320: {1 / step:.1f} steps/s (floor 30)")
