"""The matchers' signed disparity error on rendered planes, against the simulator's truth.

OpenCV's own sub-pixel step (a parabola through three costs) is pixel-locked: on a
fronto-parallel plane every pixel has the same fractional disparity and SGBM missed it by up to
0.26 px (walls 2-3 grid cells near); on a slanted plane the locking shows as a sawtooth in the
true disparity's fractional part. The matcher's refinement must leave neither: the mean signed
error on the plane, and its mean within each quarter of the fractional part, stay within
0.05 px for every backend, distance, slant, texture and resolution here.

Not covered: sgbm+wls on the plane slanted at 0.5 m (disparity slope B·tan(slant)/Z = 0.1 px
per px). The WLS filter (lambda 8000) flattens it into steps: on bricks at 640x480 18-100 % of
the pixels are more than 1 px off, with or without the refinement (a smoothing failure, not a
sub-pixel bias).
"""

import math

import numpy as np
import pytest

from sim.scenario.schema import Pose2D, ScenarioSpec
from sim.world.rig import SimStereoRig
from stereo.config import parse_config
from stereo.matcher_config import MatcherConfig
from stereo.matching import Matcher

CAM_X = 0.08  # the default mount: the left camera 8 cm ahead of the robot origin, at y = 0
WALL_X = 5.0  # the plane's face
BIAS_PX = 0.05
STEEP_SLOPE = 0.05  # px/px: sgbm+wls is not held to planes whose disparity changes faster
MATCHERS = {
    "agent sgbm": MatcherConfig(backend="sgbm", confidence=False, min_texture=0.1),
    "sgbm+wls": MatcherConfig(),
    "bm": MatcherConfig(backend="bm", confidence=False),
}
TEXTURES = {"noise": {"kind": "noise", "scale": 0.01, "tile": 2.0},
            "bricks": {"kind": "bricks", "scale": 0.07, "tile": 4.0}}


def plane_rig(texture: str, width: int, height: int) -> SimStereoRig:
    """A plane 30 m wide and 10 m tall at x = WALL_X, the floor below; no walls."""
    spec = parse_config(ScenarioSpec, {
        "walls": {"enabled": False}, "world": {"bounds": [-1.0, 6.0, -2.5, 2.5]},
        "render": {"texture_size": 2048},
        "obstacles": [{"type": "box", "pose": {"x": WALL_X + 0.1, "y": 0.0},
                       "size": [0.2, 30.0, 10.0], "texture": TEXTURES[texture]}]}, "test")
    return SimStereoRig(spec, width=width, height=height)


def view(rig: SimStereoRig, distance: float, slant: float):
    """Frame with the plane ``distance`` m ahead along the optical axis, turned by ``slant``."""
    cam_x = WALL_X - distance * math.cos(slant)
    rig.reset(Pose2D(x=cam_x - CAM_X * math.cos(slant), y=-CAM_X * math.sin(slant), yaw=slant))
    return rig.read()


@pytest.mark.parametrize(("texture", "width", "height"),
                         [("noise", 320, 240), ("bricks", 640, 480)])
def test_signed_disparity_error_on_planes_is_within_005_px(texture, width, height):
    failures = []
    with plane_rig(texture, width, height) as rig:
        for slant in (0.0, 0.7):
            for distance in (0.5, 1.0, 2.0, 4.0):
                frame = view(rig, distance, slant)
                truth = frame.truth.disparity
                face = np.isfinite(truth)
                face[height // 2 - 8:] = False  # the floor, below the horizon
                face[:8] = False
                for name, cfg in MATCHERS.items():
                    if name == "sgbm+wls" and STEEP_SLOPE * distance < math.tan(slant) * 0.06:
                        continue  # see the module's docstring
                    d = Matcher(cfg).compute(frame.left, frame.right).disparity
                    inside = face.copy()
                    inside[:, :cfg.num_disparities + 8] = False
                    inside[:, -8:] = False
                    inside &= truth < cfg.max_disparity - 4  # near side of a near slant
                    ok = inside & np.isfinite(d)
                    assert ok.sum() > 0.8 * inside.sum(), (name, distance, slant)
                    error = (d - truth)[ok]
                    assert np.mean(np.abs(error) > 1.0) < 0.01, (name, distance, slant)
                    error = error[np.abs(error) <= 1.0]  # the odd mismatch is not bias
                    quarter = np.floor(4 * np.mod(truth[ok][np.abs((d - truth)[ok]) <= 1.0],
                                                  1.0)).astype(int)
                    means = [float(np.mean(error))] + [
                        float(np.mean(error[quarter == q])) for q in range(4)
                        if np.count_nonzero(quarter == q) > 200]
                    worst = max(means, key=abs)
                    if abs(worst) > BIAS_PX:
                        failures.append(f"{name} at {distance} m, slant {slant}: {worst:+.3f} px")
    assert not failures, failures
