"""The stereo agent's perception against the simulator's truth: the scenes give the matcher one
match only, and the agent's own reprojection and fusion of the TRUE disparity rebuild the true map
(so the map's errors are the matcher's, not a transform, range band or floor-removal bug)."""

import numpy as np
import pytest

from planning.occupancy import LogOddsMap
from sim.envs.env import StereoNavEnv
from sim.episodes.agents import StereoAgent
from sim.episodes.metrics import fov_mask, occupancy_scores
from sim.scenario.loading import load_scenario
from sim.scenario.registry import entries
from sim.scenario.schema import TextureSpec
from sim.world.textures import make_texture
from stereo.geometry import point_cloud

NAVIGATION = [e.id for e in entries() if "calibration" not in e.tags]
SMALLEST_WIDTH = 320  # the tests' image width; f (px) and so every repeat in px scale with it


def _row_autocorrelation(grey: np.ndarray) -> np.ndarray:
    """Mean over rows of the normalised circular autocorrelation of |d/dx|, by lag."""
    g = np.abs(np.diff(grey, axis=1, append=grey[:, :1]))
    g -= g.mean(axis=1, keepdims=True)
    spectrum = np.fft.rfft(g, axis=1)
    ac = np.fft.irfft(spectrum * spectrum.conj(), n=g.shape[1], axis=1)
    return (ac / np.maximum(ac[:, :1], 1e-12)).mean(axis=0)


def test_bricks_do_not_repeat_along_a_row():
    # A matcher compares rows; its prefilter sees the vertical joints. Equal bricks put them
    # at a fixed period, a second match at every multiple of it.
    # (Equal bricks in a running bond: 0.12-0.14 at two bricks' length; irregular: ~0.015.)
    tex = TextureSpec(kind="bricks", scale=0.07, tile=1.0)
    for seed in range(3):
        img = make_texture(tex, (0.6, 0.3, 0.2), 256, np.random.default_rng(seed))
        ac = _row_autocorrelation(img.astype(np.float64).mean(axis=2))
        assert ac[4:128].max() < 0.06, seed


@pytest.mark.parametrize("scenario", NAVIGATION)
def test_large_surfaces_do_not_repeat_within_the_disparity_search(scenario):
    spec = load_scenario(scenario)
    x0, x1, y0, y1 = spec.world.bounds
    farthest = float(np.hypot(x1 - x0, y1 - y0))
    width, height = spec.rig.resolution
    focal = spec.rig.camera_matrix(SMALLEST_WIDTH, SMALLEST_WIDTH * height // width)[0, 0]
    search = spec.agent.matcher.num_disparities
    surfaces = {"floor": spec.floor.texture}
    if spec.walls.enabled:
        surfaces["walls"] = spec.walls.texture
    for name, tex in surfaces.items():
        if tex.kind == "textureless":
            continue
        period_px = focal * tex.tile / farthest  # the repeat's disparity offset, at its nearest
        assert period_px > search, f"{scenario} {name}: tile {tex.tile} m repeats at " \
                                   f"{period_px:.0f} px < {search} disparities"


def test_fusing_the_true_disparity_rebuilds_the_true_map():
    env = StereoNavEnv("cluttered-room-v0", truth=True, width=320, height=240, randomize=False)
    obs, _ = env.reset(seed=0)
    task = env.task
    agent = StereoAgent(task)
    # exact disparities: no depth error to spread the hits over (disparity_error_px 0)
    cfg = agent.navigator.config.occupancy.model_copy(update={"disparity_error_px": 0.0})
    fused = LogOddsMap(task.truth_map.grid, cfg)
    heights = tuple(np.linspace(cfg.floor_height + 0.02,
                                min(cfg.robot_height, task.scenario.agv.camera.height), 3))
    for _ in range(12):
        action = agent.act(obs)
        truth = env.frame.truth
        cloud = point_cloud(truth.disparity.astype(np.float32),
                            np.asarray(agent.calibration.Q),
                            z_range=(cfg.min_depth, cfg.max_depth))
        fused.update(cloud.points, agent.trace.T_world_cam)  # the pose the agent believes
        cal = truth.calibration
        mask = fov_mask(task.truth_map.grid, cal.P1[:, :3], cal.image_size, truth.T_world_cam,
                        min_range=cfg.min_depth, max_range=cfg.max_depth, heights=heights,
                        depth=truth.depth)
        scores = occupancy_scores(fused.occupied, task.truth_map.occupied, mask)
        assert scores["occ_precision"] >= 0.99 and scores["occ_recall"] >= 0.95, scores
        obs, *_ = env.step(action)
    env.close()
