"""Procedural, seeded textures: something for stereo to match, reproducible bit for bit.

Every generator returns a (size, size, 3) uint8 RGB image that tiles seamlessly (it repeats
across large surfaces), built with vectorised numpy from a ``numpy.random.Generator``:

- ``noise``: band-limited noise with a 1/sqrt(f) amplitude spectrum (white noise filtered in
  the Fourier domain, so it is periodic by construction) and no detail finer than ``scale``:
  texture at every distance, strongest at the fine end.
- ``bricks``: rows of bricks of height ``scale`` with mortar joints, random brick lengths and
  row offsets (an irregular bond: the vertical joints do not repeat along a row, which a
  matcher would take for other disparities), per-brick colour jitter and fine noise inside
  each brick.
- ``checker``: squares of side ``scale`` with 2 % random marks, so the pattern is not periodic
  for a matcher.
- ``textureless``: no image at all (:func:`make_texture` returns None); the surface is one matte
  colour.

The calibration target is exact instead: :func:`stereo.chessboard.board_image` draws a
chessboard whose corners fall on texel boundaries.
"""

from __future__ import annotations

import numpy as np

from sim.scenario.schema import TextureSpec

#: The texture generators' version: bump it when any generator's pixels change for the same
#: spec and seed. Every released scenario id records it (scenarios/pins.json, sim.world.pins),
#: so a bump shows as a change of every released id's meaning.
TEXTURE_VERSION = 1

MARK_FRACTION = 0.02
#: Bricks' lengths vary by up to this share of the mean length, row by row.
BRICK_LENGTH_JITTER = 0.3


def _noise_field(size: int, feature_texels: float, rng: np.random.Generator) -> np.ndarray:
    """(size, size) float64 periodic noise in [0, 1], amplitude ∝ 1/sqrt(f), no period shorter
    than ``feature_texels``."""
    white = rng.standard_normal((size, size))
    f = np.fft.fftfreq(size)
    radius = np.hypot(f[:, None], f[None, :])
    cutoff = 1.0 / max(feature_texels, 2.0)
    with np.errstate(divide="ignore"):
        gain = np.where((radius > 0) & (radius <= cutoff), 1.0 / np.sqrt(radius), 0.0)
    field = np.fft.ifft2(np.fft.fft2(white) * gain).real
    std = field.std()
    field = field / std if std > 0 else field
    return np.clip(0.5 + field / 5.0, 0.0, 1.0)


def _shade(colour: tuple[float, float, float], lum: np.ndarray, contrast: float) -> np.ndarray:
    """RGB uint8 of ``colour`` modulated by ``lum`` in [0, 1] with the given contrast."""
    factor = 1.0 - contrast / 2 + contrast * lum
    rgb = np.asarray(colour, np.float64)[None, None, :] * factor[..., None]
    return np.clip(np.rint(rgb * 255.0), 0, 255).astype(np.uint8)


def _even_count(length: float, unit: float) -> int:
    """How many cells of about ``unit`` fit ``length``: even and at least 2 (so they tile)."""
    return max(2, 2 * round(length / unit / 2))


def _brick_index(u: np.ndarray, row: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """How many of its row's brick ends (``ends[row]``, ascending) each texel's position along
    the row ``u`` has reached (``u >= end``): (H, W) int. Texel rows of one brick row are
    contiguous, so each brick row is one binary search over its band of texels (comparing
    every texel with every end would build an (H, W, bricks) array: 35 s at 2048 texels)."""
    out = np.empty(u.shape, np.intp)
    first = np.flatnonzero(np.diff(row[:, 0], prepend=-1))  # each band's first texel row
    for lo, hi in zip(first, [*first[1:], len(row)], strict=True):
        out[lo:hi] = np.searchsorted(ends[row[lo, 0]], u[lo:hi], side="right")
    return out


def noise_texture(colour, size, feature_texels, contrast, rng) -> np.ndarray:
    return _shade(colour, _noise_field(size, feature_texels, rng), contrast)


def bricks_texture(colour, size, brick_texels, contrast, rng) -> np.ndarray:
    rows = _even_count(size, brick_texels)
    cols = max(1, round(size / (2 * brick_texels)))
    row_h = size / rows
    mortar = max(1.0, 0.06 * row_h)  # joint width, texels: never thinner than one texel
    # Irregular bond: each row has its own random brick lengths (±BRICK_LENGTH_JITTER around
    # size / cols, summing to size so the row still tiles) and its own random offset, so the
    # vertical joints (what a matcher's horizontal gradient sees) do not repeat along a row.
    lengths = 1.0 + rng.uniform(-BRICK_LENGTH_JITTER, BRICK_LENGTH_JITTER, (rows, cols))
    edges = np.concatenate([np.zeros((rows, 1)), np.cumsum(lengths, axis=1)], axis=1)
    edges *= size / edges[:, -1:]
    offset = rng.uniform(0.0, size, rows)
    yy, xx = np.mgrid[0:size, 0:size] + 0.5
    row = np.floor(yy / row_h).astype(int)
    u = (xx - offset[row]) % size  # position along the row, texels in [0, size)
    col = np.minimum(_brick_index(u, row, edges[:, 1:]), cols - 1)
    along = np.minimum(u - edges[row, col], edges[row, col + 1] - u)  # to the nearer joint
    joint = ((yy - row * row_h) < mortar) | (along < mortar / 2)
    jitter = rng.uniform(0.0, 1.0, (rows, cols))
    fine = _noise_field(size, max(2.0, brick_texels / 8), rng)
    lum = 0.55 * jitter[row, col] + 0.45 * fine
    lum = np.where(joint, 0.95 * fine + 0.05, lum)
    return _shade(colour, lum, contrast)


def checker_texture(colour, size, square_texels, contrast, rng) -> np.ndarray:
    n = _even_count(size, square_texels)
    yy, xx = np.mgrid[0:size, 0:size]
    lum = ((yy * n // size + xx * n // size) % 2).astype(np.float64)
    marks = rng.random((size, size)) < MARK_FRACTION
    lum[marks] = rng.random(int(marks.sum()))
    return _shade(colour, lum, contrast)


_GENERATORS = {"noise": noise_texture, "bricks": bricks_texture, "checker": checker_texture}


def make_texture(tex: TextureSpec, colour: tuple[float, float, float], size: int,
                 rng: np.random.Generator) -> np.ndarray | None:
    """(size, size, 3) uint8 RGB covering a ``tex.tile`` x ``tex.tile`` m square, or None for
    ``textureless``."""
    if tex.kind == "textureless":
        return None
    feature_texels = tex.scale * size / tex.tile
    return _GENERATORS[tex.kind](colour, size, feature_texels, tex.contrast, rng)
