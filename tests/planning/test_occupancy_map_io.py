"""ROS map_server PNG + YAML round trips and errors."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planning.grid import GridSpec, OccupancyMap
from planning.map_io import PIXEL_FREE, PIXEL_OCCUPIED, PIXEL_UNKNOWN, load_map, save_map
from stereo.errors import ConfigError, InputFileError


@given(st.integers(1, 12), st.integers(1, 12), st.integers(0, 2**32 - 1),
       st.floats(0.01, 1.0), st.floats(-50, 50), st.floats(-50, 50))
def test_round_trip_is_exact(tmp_path_factory, rows, cols, seed, res, ox, oy):
    rng = np.random.default_rng(seed)
    state = rng.integers(0, 3, (rows, cols))
    m = OccupancyMap(GridSpec(res, (ox, oy), (rows, cols)), state == 1, state == 2)
    path = tmp_path_factory.mktemp("map") / "m.yaml"
    save_map(path, m)
    back = load_map(path)
    assert back.grid == m.grid
    np.testing.assert_array_equal(back.occupied, m.occupied)
    np.testing.assert_array_equal(back.unknown, m.unknown)


def test_image_has_y_up_and_map_saver_values(tmp_path):
    import cv2

    occ = np.zeros((3, 4), bool)
    occ[0, 0] = True  # lowest row (smallest y) -> bottom of the image
    unk = np.zeros((3, 4), bool)
    unk[2, 3] = True
    save_map(tmp_path / "a.yaml", OccupancyMap(GridSpec(0.5, (1.0, 2.0), (3, 4)), occ, unk))
    img = cv2.imread(str(tmp_path / "a.png"), cv2.IMREAD_GRAYSCALE)
    assert img[2, 0] == PIXEL_OCCUPIED and img[0, 3] == PIXEL_UNKNOWN and img[1, 1] == PIXEL_FREE
    text = (tmp_path / "a.yaml").read_text()
    assert "image: a.png" in text and "origin: [1.0, 2.0, 0.0]" in text


def test_missing_files_and_bad_fields_are_named(tmp_path):
    with pytest.raises(InputFileError, match=r"nope\.yaml"):
        load_map(tmp_path / "nope.yaml")
    (tmp_path / "b.yaml").write_text("image: b.png\nresolution: 0.1\norigin: [0, 0, 0]\n")
    with pytest.raises(InputFileError, match=r"b\.png"):
        load_map(tmp_path / "b.yaml")
    (tmp_path / "c.yaml").write_text("image: c.png\nresolution: -1\norigin: [0, 0, 0.5]\n")
    with pytest.raises(ConfigError, match=r"c\.yaml.*resolution"):
        load_map(tmp_path / "c.yaml")
