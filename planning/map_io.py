"""Save and load occupancy maps as ROS map_server files: a PNG image plus a YAML description.

The YAML has the map_server keys ``image`` (path relative to the YAML file), ``resolution``
(m/cell), ``origin`` ([x, y, yaw] of the image's lower-left corner, m and rad), ``negate``,
``occupied_thresh``, ``free_thresh`` and optionally ``mode`` (``trinary`` or ``scale``).
Saving writes map_saver's trinary values (occupied 0, free 254, unknown 205) with +y up in the
image, i.e. image rows are the grid's rows flipped (see :mod:`planning.grid`). Loading classifies
each pixel p as map_server does: occupancy probability (255 - p) / 255 (or p / 255 when
``negate``) above ``occupied_thresh`` is occupied, below ``free_thresh`` free, else unknown.
Only unrotated maps (yaw 0) are supported. Both files are written atomically, image first.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Literal

import cv2
import numpy as np
import yaml
from pydantic import Field, model_validator

from planning.grid import GridSpec, OccupancyMap
from stereo.atomic import write_bytes_atomic, write_text_atomic
from stereo.config import Config, load_config
from stereo.errors import InputFileError
from stereo.io import read_gray_image

PIXEL_OCCUPIED = 0
PIXEL_FREE = 254
PIXEL_UNKNOWN = 205


class MapMetadata(Config):
    """The map_server YAML file."""

    image: str
    resolution: float = Field(gt=0)
    origin: tuple[float, float, float]
    negate: Literal[0, 1] = 0
    occupied_thresh: float = Field(0.65, ge=0, le=1)
    free_thresh: float = Field(0.196, ge=0, le=1)
    mode: Literal["trinary", "scale"] = "trinary"

    @model_validator(mode="after")
    def _check(self) -> MapMetadata:
        if self.free_thresh > self.occupied_thresh:
            raise ValueError(f"free_thresh {self.free_thresh} exceeds occupied_thresh "
                             f"{self.occupied_thresh}")
        if not np.isfinite(self.origin).all():
            raise ValueError(f"origin {list(self.origin)} is not finite")
        if self.origin[2] != 0.0:
            raise ValueError(f"origin yaw {self.origin[2]} is not supported (only 0)")
        return self


def map_image(occupancy: OccupancyMap) -> np.ndarray:
    """(rows, cols) uint8 trinary image with +y up (row 0 of the image = the grid's last row)."""
    img = np.full(occupancy.grid.shape, PIXEL_FREE, np.uint8)
    img[occupancy.unknown] = PIXEL_UNKNOWN
    img[occupancy.occupied] = PIXEL_OCCUPIED
    return img[::-1]


def save_map(yaml_path: str | os.PathLike[str], occupancy: OccupancyMap) -> Path:
    """Write ``<stem>.png`` beside ``yaml_path`` and then ``yaml_path``; returns the image path."""
    yaml_path = Path(yaml_path)
    png_path = yaml_path.with_suffix(".png")
    ok, buf = cv2.imencode(".png", map_image(occupancy))
    if not ok:  # pragma: no cover - OpenCV's PNG encoder does not fail on uint8 images
        raise InputFileError(f"{png_path}: PNG encoding failed")
    write_bytes_atomic(png_path, buf.tobytes())
    grid = occupancy.grid
    meta = {"image": png_path.name, "resolution": float(grid.resolution),
            "origin": [float(grid.origin[0]), float(grid.origin[1]), 0.0], "negate": 0,
            "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"}
    write_text_atomic(yaml_path, yaml.safe_dump(meta, sort_keys=False, default_flow_style=None))
    return png_path


def load_map(yaml_path: str | os.PathLike[str]) -> OccupancyMap:
    """Read a map_server YAML file and its image; errors name the file and field."""
    yaml_path = Path(yaml_path)
    meta = load_config(MapMetadata, yaml_path)
    png_path = yaml_path.parent / meta.image
    try:
        found = png_path.is_file()
    except (OSError, ValueError) as exc:  # a name too long, a NUL in it
        shown = meta.image if len(meta.image) <= 60 else meta.image[:57] + "..."
        raise InputFileError(f"{yaml_path}: image: {shown!r} is not a usable file name "
                             f"({getattr(exc, 'strerror', None) or exc})") from None
    if not found:
        shown = str(png_path) if str(png_path).isprintable() else repr(str(png_path))
        raise InputFileError(f"{yaml_path}: image: {shown} not found")
    img = read_gray_image(png_path)  # undecodable or damaged: InputFileError naming it
    p = img[::-1].astype(np.float64) / 255.0
    occ_prob = p if meta.negate else 1.0 - p
    occupied = occ_prob > meta.occupied_thresh
    free = occ_prob < meta.free_thresh
    grid = GridSpec(meta.resolution, (meta.origin[0], meta.origin[1]), img.shape)
    return OccupancyMap(grid, occupied, ~(occupied | free))
