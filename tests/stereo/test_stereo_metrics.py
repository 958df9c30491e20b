"""Disparity and depth metrics on hand-made cases whose figures are known exactly."""

import math

import numpy as np
import pytest

from stereo.metrics import by_distance, depth_metrics, disparity_metrics

NAN = np.nan


def test_disparity_metrics_by_hand():
    truth = np.array([[10.0, 10.0, 10.0, 100.0, 100.0, NAN]])
    est = np.array([[10.0, 10.6, 13.5, 104.0, NAN, 50.0]])
    # errors over the 4 estimated valid-truth pixels: 0, 0.6, 3.5, 4; one missing
    m = disparity_metrics(est, truth)
    assert m.count == 5
    assert m.epe == pytest.approx((0 + 0.6 + 3.5 + 4) / 4)
    assert m.bad_0_5 == pytest.approx(100 * 4 / 5)  # 0.6, 3.5, 4 and the missing one
    assert m.bad_1 == pytest.approx(100 * 3 / 5)
    assert m.bad_3 == pytest.approx(100 * 3 / 5)
    assert m.d1 == pytest.approx(100 * 2 / 5)  # 3.5 > 5 % of 10; 4 is not > 5 % of 100
    assert m.density == pytest.approx(80.0)
    lenient = disparity_metrics(est, truth, missing_as_error=False)
    assert lenient.bad_0_5 == pytest.approx(75.0) and lenient.d1 == pytest.approx(25.0)
    assert lenient.epe == m.epe


def test_mask_and_empty_selection():
    truth = np.array([[1.0, 2.0], [3.0, 4.0]])
    est = truth + np.array([[0.0, 5.0], [0.0, 0.0]])
    m = disparity_metrics(est, truth, mask=np.array([[True, False], [True, True]]))
    assert m.count == 3 and m.epe == 0.0 and m.bad_3 == 0.0
    empty = disparity_metrics(est, truth, mask=np.zeros((2, 2), bool))
    assert empty.count == 0 and math.isnan(empty.epe) and math.isnan(empty.bad_1)
    with pytest.raises(ValueError, match="differ in shape"):
        disparity_metrics(est, truth[:1])


def test_depth_metrics_by_hand():
    truth = np.array([2.0, 2.0, 4.0, 1.0, 0.0, NAN])  # the last two are not valid truth
    est = np.array([2.0, 3.0, 3.0, NAN, 1.0, 1.0])
    m = depth_metrics(est, truth)
    assert m.count == 4 and m.density == pytest.approx(75.0)
    assert m.abs_rel == pytest.approx((0 + 0.5 + 0.25) / 3)
    assert m.rmse == pytest.approx(math.sqrt((0 + 1 + 1) / 3))
    # ratios 1, 1.5, 1.333: one of four below 1.25 (the missing one fails)
    assert m.delta_1_25 == pytest.approx(25.0)
    assert depth_metrics(est, truth, missing_as_error=False).delta_1_25 == pytest.approx(100 / 3)
    assert m.as_dict() == {"abs_rel": m.abs_rel, "rmse": m.rmse, "delta_1_25": 25.0,
                           "density": 75.0, "count": 4}


def test_binned_by_true_distance():
    depth = np.array([0.5, 0.8, 1.5, 3.0, 6.0])
    truth = 50.0 / depth
    est = truth + np.array([0.0, 1.0, 2.0, NAN, 9.0])
    bins = by_distance(disparity_metrics, est, truth, depth, (0.3, 1.0, 2.0, 4.5))
    assert [(b.near, b.far, b.metrics.count) for b in bins] == [(0.3, 1.0, 2), (1.0, 2.0, 1),
                                                               (2.0, 4.5, 1)]
    assert bins[0].metrics.epe == pytest.approx(0.5) and bins[1].metrics.epe == 2.0
    assert bins[2].metrics.density == 0.0 and bins[2].metrics.bad_1 == 100.0
    row = bins[0].as_dict()
    assert row["near"] == 0.3 and row["far"] == 1.0 and row["epe"] == pytest.approx(0.5)
    zbins = by_distance(depth_metrics, 50.0 / est, depth, depth, [0.3, 4.5, 10])
    assert zbins[1].metrics.count == 1  # 6 m
    with pytest.raises(ValueError, match="increasing"):
        by_distance(depth_metrics, est, truth, depth, [1.0, 1.0])
