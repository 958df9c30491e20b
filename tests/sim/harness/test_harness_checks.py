"""The harness's checks against ground truth: the stereo check, sweeps and the world they run in."""

import numpy as np
import pytest

from sim.harness.checks import run_job
from sim.harness.stats import rank_auc
from sim.harness.suite import expand_jobs, load_suite
from sim.harness.world import job_scenario, stack_calibration, truth_in
from sim.world.lens import misalignment_matrix
from stereo.stereo_calibration import StereoCalibration

BOX = """
obstacles: [{type: box, pose: {x: 1.5, y: 0.0}, size: [0.4, 0.6, 0.5]}]
goal: {x: 3.5, y: 0.0}
rig: {resolution: [320, 240]}
"""


@pytest.fixture(scope="module")
def suite_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("suite")
    (d / "box.yaml").write_text(BOX)
    return d


def _jobs(suite_dir, text):
    (suite_dir / "s.yaml").write_text(text)
    suite, path = load_suite(suite_dir / "s.yaml")
    return expand_jobs(suite, path)


def test_rank_auc_matches_the_pairwise_definition():
    rng = np.random.default_rng(3)
    scores = rng.integers(0, 8, 300).astype(float)  # many ties
    labels = rng.random(300) < 0.4
    pos, neg = scores[labels], scores[~labels]
    pairwise = ((pos[:, None] > neg[None, :]) + 0.5 * (pos[:, None] == neg[None, :])).mean()
    assert rank_auc(scores, labels) == pytest.approx(pairwise, abs=1e-12)
    assert rank_auc(labels.astype(float), labels) == 1.0
    assert np.isnan(rank_auc(scores, np.zeros(300, bool)))


K_SMALL = np.array([[300.0, 0, 159.5], [0, 300.0, 119.5], [0, 0, 1]])


def _rig(yaw=0.0, pitch=0.0, K=K_SMALL):
    A = misalignment_matrix(yaw, pitch, 0.0)
    return StereoCalibration.from_rig((320, 240), K, np.zeros(5), K, np.zeros(5), A.T,
                                      A.T @ np.array([-0.06, 0, 0]))


def _plane_depth(calib, d=2.0):
    """z-depth in calib's rectified left frame of the plane Z_left = d."""
    u, v = np.meshgrid(np.arange(320.0), np.arange(240.0))
    rays = np.stack([u, v, np.ones_like(u)], -1) @ np.linalg.inv(calib.P1[:, :3]).T
    return (d / (rays @ calib.R1)[..., 2]).astype(np.float32)


def test_truth_is_re_expressed_in_the_stacks_rectified_frame():
    truth, nominal = _rig(yaw=0.02, pitch=0.02), _rig()
    assert not np.allclose(truth.R1, np.eye(3)) and not np.allclose(truth.P1, nominal.P1)
    depth_true_frame = _plane_depth(truth)
    z, d = truth_in(depth_true_frame, truth, nominal)
    inside = np.isfinite(z)
    assert inside.mean() > 0.85  # the rest falls outside the true rectified image
    np.testing.assert_allclose(z[inside], _plane_depth(nominal)[inside], atol=2e-4)
    np.testing.assert_allclose(d[inside], nominal.focal * truth.rectified_baseline / z[inside],
                               rtol=1e-6)
    same, _ = truth_in(depth_true_frame, truth, truth)
    np.testing.assert_array_equal(same, depth_true_frame)


def test_sweeps_put_the_error_in_the_world_and_keep_the_stack_nominal(suite_dir):
    jobs = _jobs(suite_dir, """
name: s
checks: [{kind: stereo, frames: 1}]
sweep: {axis: camera_yaw, values: [0.01], scenarios: [{scenario: box.yaml}]}
""")
    (job,) = jobs
    spec = job_scenario(job)
    assert spec.lens.misalignment_rad == (0.01, 0.0, 0.0)
    K = spec.rig.camera_matrix()
    true = _rig(0.01, K=K)
    calib = stack_calibration(job, true, K)
    np.testing.assert_allclose(calib.R, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(calib.T, [-0.06, 0, 0], atol=1e-12)


def test_stereo_check_scores_the_stack_against_truth_and_is_deterministic(suite_dir):
    jobs = _jobs(suite_dir, """
name: s
checks: [{kind: stereo, frames: 1, backend: sgbm+wls,
          matcher: {num_disparities: 64, confidence: true}}]
scenarios: [{scenario: box.yaml}]
sweep: {axis: baseline_error, values: [0.05], scenarios: [{scenario: box.yaml}]}
""")
    plain, again, swept = run_job(jobs[0]), run_job(jobs[0]), run_job(jobs[1])
    assert plain.ok and swept.ok, (plain.error, swept.error)
    m = plain.metrics
    assert m["epe_px"] < 0.6 and m["density_pct"] > 70 and m["depth_absrel"] < 0.06
    assert 0.5 < m["confidence_auc"] <= 1.0  # confidence says something about error
    assert again.metrics == m  # bit-identical
    # the stack believes a 5 % longer baseline: the same disparities, depth 5 % too far
    assert swept.metrics["epe_px"] == m["epe_px"]
    expected = ((1 + m["depth_bias_pct"] / 100) * 1.05 - 1) * 100
    assert swept.metrics["depth_bias_pct"] == pytest.approx(expected, abs=0.3)
    # the box's front face is mapped where the cameras see it
    assert m["occ_recall"] > 0.3 and m["occ_precision"] > 0.15
    assert set(plain.artifacts) == {"disparity_maps", "depth_vs_distance", "occupancy"}
    assert {"render", "match", "total"} <= set(plain.timings)


def test_a_failing_job_is_a_result_with_its_error(suite_dir):
    jobs = _jobs(suite_dir, """
name: s
checks: [{kind: stereo, frames: 1, matcher: missing.yaml}]
scenarios: [{scenario: box.yaml}]
""")
    result = run_job(jobs[0])
    assert not result.ok and "InputFileError" in result.error and "missing.yaml" in result.error


def test_planning_check_agrees_with_ompl_on_the_true_map(suite_dir):
    jobs = _jobs(suite_dir, """
name: s
checks: [{kind: planning, iterations: 500, planners: [RRTstar]}]
scenarios: [{scenario: box.yaml}]
""")
    result = run_job(jobs[0])
    assert result.ok, result.error
    m = result.metrics
    assert m["agrees"] == 1.0 and m["collision_free"] == 1.0
    # around the box: longer than the straight 3.5 m, shorter than a wide detour
    assert 3.5 < m["smoothed_length_m"] <= m["astar_length_m"] < 4.5
    assert set(result.artifacts["paths"]["paths"]) == {"A*", "A* smoothed", "RRTstar"}
    assert run_job(jobs[0]).metrics == m  # seeded and iteration-bounded: exactly again


def test_a_time_bound_planner_in_a_planning_check_is_refused(suite_dir):
    from stereo.errors import ConfigError

    with pytest.raises(ConfigError, match=r"s\.yaml.*planners"):
        _jobs(suite_dir, """
name: s
checks: [{kind: planning, planners: [PRMstar]}]
scenarios: [{scenario: box.yaml}]
""")


def test_episode_check_scores_the_oracle_and_times_the_stereo_agent(suite_dir):
    jobs = _jobs(suite_dir, """
name: s
checks: [{kind: episode, agent: oracle, name: oracle}, {kind: episode, agent: stereo}]
scenarios: [{scenario: box.yaml}]
sweep: {axis: baseline_error, values: [0.1], scenarios: [{scenario: box.yaml}],
        checks: [{kind: episode, agent: stereo, max_steps: 2}]}
""")
    oracle = run_job(jobs[0])
    assert oracle.ok, oracle.error
    assert oracle.metrics["success_rate"] == 1.0 and oracle.metrics["collision_rate"] == 0.0
    assert 0.8 < oracle.metrics["spl"] <= 1.0
    stereo = run_job(type(jobs[1])(**{**jobs[1].__dict__, "max_frames": 2}))
    assert stereo.ok, stereo.error
    assert stereo.metrics["timeout_rate"] == 1.0  # stopped by the step cap
    assert {"render", "match", "plan"} <= set(stereo.timings)
    driven = next(iter(stereo.artifacts["paths"]["paths"].values()))
    assert driven.shape[1] == 2
    swept = run_job(jobs[2])
    assert swept.ok, swept.error
    # the agent believed the swept calibration, not the truth: its disparities are not scored
    # against the truth's rectified frame, its map still is
    assert "epe_px_mean" in stereo.metrics and "epe_px_mean" not in swept.metrics
    assert "occ_recall_mean" in swept.metrics
