"""Shared fixtures of the Pi tool tests."""

import pytest
import yaml


@pytest.fixture
def config(tmp_path, request):
    """A stereo Pi config with both cameras set to the test module's ``CAMERA`` and a 5x4
    chessboard; the path, as a string."""
    camera = request.module.CAMERA
    path = tmp_path / "pi.yaml"
    path.write_text(yaml.safe_dump({"left": {"camera": 0, **camera},
                                    "right": {"camera": 1, **camera}, "chessboard": [5, 4]}))
    return str(path)
