"""Inflation and the nav2 cost convention, against brute-force distances."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planning.costmap import (
    INSCRIBED,
    LETHAL,
    NO_INFORMATION,
    InflationConfig,
    cost_map,
    inflate,
    obstacle_distance,
    planning_cost,
)
from planning.grid import GridSpec


@given(st.integers(0, 2**32 - 1), st.floats(0.0, 0.5))
def test_inflation_matches_brute_force(seed, radius):
    rng = np.random.default_rng(seed)
    occ = rng.random((15, 12)) < 0.08
    grid = GridSpec(0.05, (0.0, 0.0), occ.shape)
    cells = np.argwhere(occ)
    all_cells = np.stack(np.indices(occ.shape), axis=-1).reshape(-1, 2)
    if len(cells):
        d = np.hypot(*(all_cells[:, None, :] - cells[None, :, :]).transpose(2, 0, 1)).min(1)
    else:
        d = np.full(len(all_cells), np.inf)
    d = d.reshape(occ.shape) * 0.05
    np.testing.assert_allclose(obstacle_distance(occ, grid), d)
    np.testing.assert_array_equal(inflate(occ, grid, radius), d <= radius + 1e-9)


def test_nav2_cost_profile():
    occ = np.zeros((1, 40), bool)
    occ[0, 0] = True
    grid = GridSpec(0.05, (0.0, 0.0), occ.shape)
    cfg = InflationConfig(inscribed_radius=0.15, inflation_radius=0.5, cost_scaling_factor=10.0)
    unknown = np.zeros_like(occ)
    unknown[0, 39] = True
    c = cost_map(occ, grid, cfg, unknown=unknown)
    assert c[0, 0] == LETHAL
    assert (c[0, 1:4] == INSCRIBED).all()  # 0.05 .. 0.15 m
    assert c[0, 4] == int(252 * np.exp(-10.0 * 0.05))  # 0.20 m
    assert (np.diff(c[0, 4:11].astype(int)) < 0).all()  # decays out to 0.5 m
    assert (c[0, 11:39] == 0).all() and c[0, 39] == NO_INFORMATION
    p = planning_cost(c, weight=2.0)
    assert np.isinf(p[0, :4]).all() and p[0, 39] == 0.0
    assert p[0, 4] == pytest.approx(2.0 * c[0, 4] / 252)


@given(st.integers(0, 2**32 - 1), st.floats(0.05, 0.5))
def test_distance_to_surface_points_matches_brute_force_within_max_distance(seed, max_d):
    rng = np.random.default_rng(seed)
    occ = rng.random((15, 12)) < 0.08
    occ[7, 6] = True
    grid = GridSpec(0.05, (0.0, 0.0), occ.shape)
    cells = np.argwhere(occ)
    surface = np.full((*occ.shape, 2), np.nan)
    corner = np.array([grid.origin[0] + cells[:, 1] * 0.05, grid.origin[1] + cells[:, 0] * 0.05])
    points = corner.T + rng.random((len(cells), 2)) * 0.05  # anywhere inside its cell
    keep = rng.random(len(cells)) < 0.7  # the others: no point seen, the centre stands in
    surface[cells[keep, 0], cells[keep, 1]] = points[keep]
    points[~keep] = grid.cell_to_world(cells[~keep])
    centres = grid.cell_to_world(np.stack(np.indices(occ.shape), axis=-1)).reshape(-1, 2)
    brute = np.hypot(*(centres[:, None, :] - points[None, :, :]).transpose(2, 0, 1)).min(1)
    brute = brute.reshape(occ.shape)
    d = obstacle_distance(occ, grid, surface_xy=surface, max_distance=max_d)
    near = brute <= max_d
    np.testing.assert_allclose(d[near], brute[near], atol=1e-12)
    assert (d[~near] > max_d - 0.05 * np.sqrt(0.5) - 1e-9).all()  # beyond: never nearer
