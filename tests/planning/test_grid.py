"""The grid convention: columns along +x, rows along +y, origin at the minimum corner."""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from planning.grid import GridSpec


def test_rows_follow_y_and_columns_follow_x():
    g = GridSpec(0.1, (-1.0, -2.0), (40, 20))
    assert g.world_to_cell(np.array([-0.95, -1.95])).tolist() == [0, 0]
    assert g.world_to_cell(np.array([-0.95 + 0.3, -1.95])).tolist() == [0, 3]  # +x -> col
    assert g.world_to_cell(np.array([-0.95, -1.95 + 0.5])).tolist() == [5, 0]  # +y -> row
    assert g.extent == (-1.0, 1.0, -2.0, 2.0)


@given(st.integers(0, 49), st.integers(0, 29),
       st.floats(0.01, 1.0), st.floats(-10, 10), st.floats(-10, 10))
def test_cell_centre_round_trip(r, c, res, ox, oy):
    g = GridSpec(res, (ox, oy), (50, 30))
    rc = np.array([r, c])
    assert g.world_to_cell(g.cell_to_world(rc)).tolist() == [r, c]
    assert bool(g.contains(rc))


def test_covering_grid_covers_rectangle():
    g = GridSpec.covering((0.0, 1.05), (-0.5, 0.5), 0.1)
    assert g.shape == (10, 11)
    assert g.extent[1] >= 1.05
