"""One configuration per scenario: the matcher, navigator and follower an episode runs with are
the scenario's ``agent:`` section wherever it runs (a suite's episode check, ``stereonav
episode``, the env's agents, the Pi's live config); a check's fields override them explicitly.

Issue 12 item 5: the suite's episode check used to apply its own ``backend: sgbm+wls``, so the
``full`` suite's episode-stereo job on box-2m-v0 collided while ``stereonav episode box-2m-v0``
reached the goal. These tests compare what each entry point resolves and runs."""

import json

import pytest

from hardware.camera_config import LiveConfig
from planning.settings import AGENT_MATCHER, AgentConfig, PoseConfig
from sim.envs.env import StereoNavEnv
from sim.episodes.agents import agent_config, make_agent
from sim.harness.checks import run_job
from sim.harness.suite import agent_overrides, expand_jobs, load_suite, matcher_config
from sim.harness.world import job_scenario
from sim.scenario.schema import AgentSpec
from stereo.console import main

#: box-2m-v0 at a size the tests can afford (the matcher's 128 px fit at 320 px).
SCENARIO = """
extends: box_2m.yaml
name: box-2m-small
rig: {resolution: [320, 240]}
"""

SUITE = """
name: agent-settings
scenarios:
  - scenario: box.yaml
    checks:
      - {kind: episode, agent: stereo, name: episode-stereo, max_steps: 5}
      - {kind: episode, agent: oracle, name: episode-oracle, max_steps: 5}
      - {kind: episode, agent: stereo, name: wls, max_steps: 5, matcher: {backend: sgbm+wls}}
      - {kind: episode, agent: stereo, name: tuned, max_steps: 5, matcher: tuned.yaml,
         navigator: {max_deviation: 0.5, inflation: {cost_weight: 2.0}},
         follower: {lookahead: 0.5}}
      - {kind: stereo, name: stereo}
      - {kind: stereo, name: stereo-wls, backend: sgbm+wls, matcher: {block_size: 7}}
      - {kind: stereo, name: stereo-file, matcher: tuned.yaml}
"""

#: Metrics that a step of the stack decides (deterministic: equal bit for bit).
COMPARED = ("path_length_m", "min_clearance_m", "replans", "distance_to_goal_m",
            "epe_px_mean", "density_pct_mean", "occ_recall_mean", "occ_precision_mean")


@pytest.fixture(scope="module")
def jobs(tmp_path_factory):
    d = tmp_path_factory.mktemp("agent")
    (d / "box.yaml").write_text(SCENARIO)
    (d / "tuned.yaml").write_text("{backend: bm, num_disparities: 64, block_size: 9}\n")
    (d / "s.yaml").write_text(SUITE)
    suite, path = load_suite(d / "s.yaml")
    return {j.check.label: j for j in expand_jobs(suite, path)}


def _task(job):
    env = StereoNavEnv(job_scenario(job), randomize=False)
    env.reset(seed=job.seed)
    return env


def test_every_entry_point_resolves_the_scenarios_agent(jobs):
    job = jobs["episode-stereo"]
    spec = job_scenario(job)
    env = _task(job)
    try:
        task = env.task
        harness = agent_config(task, **agent_overrides(job.check, spec.agent, job.base_dir))
        cli = agent_config(task)  # stereonav episode without --matcher
        assert harness == cli
        assert make_agent("stereo", task).config == cli  # the env's agent
        assert make_agent("oracle", task, **agent_overrides(
            jobs["episode-oracle"].check, spec.agent, job.base_dir)).config == cli
        assert cli.matcher == spec.agent.matcher == AGENT_MATCHER
        agv = spec.agv  # the band it sweeps driving straight, the disc it sweeps turning
        assert cli.navigator.inflation.inscribed_radius == max(
            agv.footprint[1] / 2, agv.wheel_base / 2 + agv.wheel_width / 2) < task.robot_radius
        assert cli.navigator.inflation.circumscribed_radius == task.robot_radius
        # the Pi's live config: the same model, the same defaults
        assert AgentSpec().resolve() == AgentConfig()
        # ... but its poses by default from the commands sent (a robot has no truth)
        assert LiveConfig().resolve() == AgentConfig(pose=PoseConfig(source="commands"))
    finally:
        env.close()


def test_a_checks_fields_override_the_scenarios_sections(jobs):
    spec = job_scenario(jobs["wls"])
    env = _task(jobs["wls"])
    try:
        task = env.task
        base = agent_config(task)
        wls = agent_config(task, **agent_overrides(jobs["wls"].check, spec.agent, "."))
        # inline fields lie over the scenario's section: only the backend changed
        assert wls.matcher == base.matcher.model_copy(update={"backend": "sgbm+wls"})
        assert (wls.navigator, wls.follower) == (base.navigator, base.follower)
        job = jobs["tuned"]
        tuned = agent_config(task, **agent_overrides(job.check, spec.agent, job.base_dir))
        # a file is the whole section (MatcherConfig's defaults beneath it)
        assert (tuned.matcher.backend, tuned.matcher.num_disparities) == ("bm", 64)
        assert tuned.matcher.min_texture != base.matcher.min_texture
        assert tuned.navigator.max_deviation == 0.5
        assert tuned.navigator.inflation.cost_weight == 2.0
        # the robot's radius still decides the inflation
        assert tuned.navigator.inflation == base.navigator.inflation.model_copy(
            update={"cost_weight": 2.0})
        assert tuned.follower == base.follower.model_copy(update={"lookahead": 0.5})
    finally:
        env.close()


def test_the_suite_job_and_stereonav_episode_drive_the_same_episode(jobs, tmp_path):
    job = jobs["episode-stereo"]
    suite = run_job(job)
    assert suite.ok, suite.error
    out = tmp_path / "episode.json"
    assert main(["episode", str(job.scenario), "--no-variants", "--max-steps", "5",
                 "--json", str(out)]) == 0
    (cli,) = json.loads(out.read_text())
    for name in COMPARED:
        assert suite.metrics[name] == cli[name], name
    # an explicit override changes what runs
    wls = run_job(jobs["wls"])
    assert wls.ok, wls.error
    assert wls.metrics["epe_px_mean"] != suite.metrics["epe_px_mean"]


def test_a_stereo_check_measures_the_scenarios_matcher_unless_it_says_otherwise(jobs):
    """The stereo checks of ``full`` score the map the robot would build: the matcher is the
    scenario's ``agent.matcher``; inline fields lie over it, a file replaces it, ``backend``
    overrides either."""
    spec = job_scenario(jobs["stereo"])
    same = [matcher_config(jobs[k].check, jobs[k].base_dir, spec.agent.matcher)
            for k in ("stereo", "stereo-wls", "stereo-file")]
    assert same[0] == spec.agent.matcher == AGENT_MATCHER
    assert same[1] == spec.agent.matcher.model_copy(update={"backend": "sgbm+wls",
                                                            "block_size": 7})
    assert (same[2].backend, same[2].num_disparities, same[2].block_size) == ("bm", 64, 9)
    assert same[2].min_texture != spec.agent.matcher.min_texture
