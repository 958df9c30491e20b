"""Small matchers that plug in through ``backend: plugin_matchers:ClassName`` (tests only)."""

import cv2
import numpy as np


class SadMatcher:
    """Winner-takes-all block matching on grey levels (sum of absolute differences over
    ``block_size`` squared), whole pixels, over the configuration's range; NaN where the
    block's match would leave the right image."""

    def __init__(self, config):
        self.config = config

    def compute(self, left, right):
        cfg = self.config
        grey = [cv2.cvtColor(img, cv2.COLOR_RGB2GRAY).astype(np.float32) for img in (left, right)]
        h, w = grey[0].shape
        disparities = np.arange(cfg.min_disparity, cfg.max_disparity + 1)
        costs = np.full((len(disparities), h, w), np.inf, np.float32)
        for i, d in enumerate(disparities):  # one shifted image per disparity, not per pixel
            diff = np.abs(grey[0][:, d:] - grey[1][:, : w - d])
            costs[i, :, d:] = cv2.blur(diff, (cfg.block_size, cfg.block_size))
        best = np.argmin(costs, axis=0)
        disparity = disparities[best].astype(np.float32)
        disparity[~np.isfinite(np.min(costs, axis=0))] = np.nan
        confidence = np.where(np.isfinite(disparity), 1.0, 0.0).astype(np.float32)
        return disparity, confidence


class TenPixels:
    """10 px everywhere, as float64, whatever the configuration's range."""

    def __init__(self, config):
        pass

    def compute(self, left, right):
        return np.full(left.shape[:2], 10.0)


class WrongShape:
    """Returns a disparity of the wrong size."""

    def __init__(self, config):
        pass

    def compute(self, left, right):
        return np.zeros((3, 3), np.float32)


class NoCompute:
    """Has no compute method."""

    def __init__(self, config):
        pass


class FailsToBuild:
    """Raises when built (a model file it cannot find)."""

    def __init__(self, config):
        raise FileNotFoundError("weights.pt")

    def compute(self, left, right):
        return None
