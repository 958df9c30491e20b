"""Image, point-cloud and disparity files. Every write is atomic (:mod:`stereo.atomic`).

- Images: :func:`read_image` / :func:`write_image`, RGB uint8 in memory whatever the file holds.
- PLY point clouds (xyz float32 + rgb uint8; binary little-endian or ASCII), opened by MeshLab,
  Open3D and ``plyfile``; header comments give units, frame and calibration source.
- PFM (Middlebury's float disparity format): rows are stored bottom to top, little-endian.
  Middlebury marks unknown disparities with ``inf``; we write NaN (our invalid) as ``+inf`` and
  read every non-finite value back as NaN. The format has no place for comments, so PFM files
  carry no metadata.
- KITTI disparity PNG: 16-bit grey, value = round(256·d), 0 = invalid. Metadata goes into PNG
  ``tEXt`` chunks, which KITTI's devkit and image viewers ignore.

Reading a missing or malformed file raises :class:`stereo.errors.InputFileError` naming the path;
so does an image its decoder reports as damaged (:func:`decode_image`: a corrupt or truncated
JPEG, whose "Corrupt JPEG data" lines libjpeg would print to stderr).
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import struct
import sys
import tempfile
import threading
import zlib
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path

import cv2
import numpy as np

from stereo.atomic import atomic_write, write_bytes_atomic
from stereo.errors import InputFileError
from stereo.geometry import PointCloud

PathLike = str | os.PathLike[str]

CLOUD_FRAME = "OpenCV camera frame of the rectified left camera (x right, y down, z forward)"


def _read_bytes(path: PathLike) -> bytes:
    p = Path(path)
    try:
        return p.read_bytes()
    except FileNotFoundError:
        raise InputFileError(f"{p}: file not found") from None
    except (IsADirectoryError, PermissionError) as exc:
        raise InputFileError(f"{p}: cannot read ({exc.__class__.__name__})") from None
    except (OSError, ValueError) as exc:  # a name too long, a link loop, a NUL in the name
        raise InputFileError(f"{p}: cannot read ({getattr(exc, 'strerror', None) or exc})"
                             ) from None


# --- images ----------------------------------------------------------------------------------

#: What libjpeg writes to stderr when it decodes a damaged file (it still returns an image,
#: with grey or repeated blocks where the data was): "Corrupt JPEG data: premature end of data
#: segment", "Premature end of JPEG file", "Invalid JPEG file structure: ...". libpng and libtiff
#: warn the same way.
_DECODER_LINE = re.compile(r"JPEG|JFIF|Huffman|libpng|TIFF|marker 0x", re.IGNORECASE)
#: The one libjpeg warning that loses nothing: junk between two markers.
_HARMLESS_JPEG = re.compile(r"extraneous bytes before marker", re.IGNORECASE)
_STDERR_LOCK = threading.Lock()
logger = logging.getLogger(__name__)


@contextlib.contextmanager
def _decoder_messages() -> Iterator[list[str]]:
    """Collect what image decoders write straight to the process's stderr (file descriptor 2)
    while the block runs; the list holds the lines once the block ends. Lines that are not a
    decoder's (another thread's output meanwhile) go on to stderr. Decodes are serialised."""
    lines: list[str] = []
    with _STDERR_LOCK:
        try:
            sys.stderr.flush()
            saved = os.dup(2)
        except (OSError, ValueError, AttributeError):  # no usable stderr: nothing to capture
            yield lines
            return
        try:
            with tempfile.TemporaryFile() as tmp:
                os.dup2(tmp.fileno(), 2)
                try:
                    yield lines
                finally:
                    os.dup2(saved, 2)
                    tmp.seek(0)
                    other = []
                    for line in tmp.read().decode("utf-8", "replace").splitlines():
                        (lines if _DECODER_LINE.search(line) else other).append(line.strip())
                    if other:
                        os.write(2, "\n".join(other).encode() + b"\n")
        finally:
            os.close(saved)


def decode_image(data: bytes, path: PathLike, flags: int = cv2.IMREAD_COLOR) -> np.ndarray:
    """``cv2.imdecode`` of a file's bytes (BGR or grey, as ``flags`` asks) that never returns a
    damaged picture: data OpenCV cannot decode, and a JPEG that libjpeg reports as corrupt or
    truncated (it would return the image with grey blocks and print to stderr), raise
    :class:`InputFileError` naming ``path``. The decoders' own stderr lines are kept off stderr.
    """
    if not data:  # cv2.imdecode asserts on an empty buffer
        raise InputFileError(f"{path}: empty file, not an image")
    with _decoder_messages() as messages:
        img = cv2.imdecode(np.frombuffer(data, np.uint8), flags)
    if img is None or img.size == 0:
        why = f" ({messages[0]})" if messages else ""
        raise InputFileError(f"{path}: not an image file OpenCV can decode{why}")
    is_jpeg = data[:2] == b"\xff\xd8"
    damaged = [m for m in messages if not (is_jpeg and _HARMLESS_JPEG.search(m))]
    if damaged and is_jpeg:
        raise InputFileError(f"{path}: corrupt or truncated JPEG ({damaged[0]})")
    for m in messages:
        logger.info("%s: %s", path, m)
    return img


def read_image(path: PathLike) -> np.ndarray:
    """Read an image file as (H, W, 3) uint8 RGB (grey files are replicated to 3 channels)."""
    img = decode_image(_read_bytes(path), path, cv2.IMREAD_COLOR)
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def read_gray_image(path: PathLike) -> np.ndarray:
    """Read an image file as (H, W) uint8 grey (colour files are converted)."""
    return decode_image(_read_bytes(path), path, cv2.IMREAD_GRAYSCALE)


def _encode(path: PathLike, img: np.ndarray) -> bytes:
    ext = Path(path).suffix.lower()
    try:
        ok, buf = cv2.imencode(ext, img)
    except cv2.error:
        ok = False
    if not ok:
        raise InputFileError(f"{path}: cannot write an image with extension {ext!r} "
                             "(use .png, .jpg, .bmp, .tiff...)")
    return buf.tobytes()


def write_image(path: PathLike, rgb: np.ndarray) -> None:
    """Write (H, W, 3) uint8 RGB or (H, W) grey; the format follows the file extension."""
    img = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR) if rgb.ndim == 3 else rgb
    write_bytes_atomic(path, _encode(path, img))


def colorize_disparity(disparity: np.ndarray, max_disparity: float | None = None) -> np.ndarray:
    """A viewable (H, W, 3) uint8 RGB rendering of disparity: turbo colours from 0 to
    ``max_disparity`` (the largest valid value if None), black where invalid."""
    valid = np.isfinite(disparity)
    top = max_disparity if max_disparity is not None else (
        float(disparity[valid].max()) if valid.any() else 1.0)
    scaled = np.zeros(disparity.shape, np.uint8)
    scaled[valid] = np.clip(disparity[valid] * (255.0 / max(top, 1e-6)), 0, 255)
    rgb = cv2.cvtColor(cv2.applyColorMap(scaled, cv2.COLORMAP_TURBO), cv2.COLOR_BGR2RGB)
    rgb[~valid] = 0
    return rgb


# --- PLY -------------------------------------------------------------------------------------

_PLY_VERTEX = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                        ("red", "u1"), ("green", "u1"), ("blue", "u1")])


def write_ply(path: PathLike, cloud: PointCloud, *, binary: bool = True,
              calibration_source: str | None = None, comments: Sequence[str] = ()) -> None:
    """Write a coloured point cloud as PLY (binary little-endian by default, or ASCII).

    Header comments record the units (metres), the frame and, when given, the calibration the
    cloud came from; ``comments`` adds more lines.
    """
    lines = ["stereonav point cloud", "units: metres", f"frame: {CLOUD_FRAME}"]
    if calibration_source is not None:
        lines.append(f"calibration: {calibration_source}")
    lines += list(comments)
    header = ["ply", f"format {'binary_little_endian' if binary else 'ascii'} 1.0"]
    header += ["comment " + " ".join(str(c).split()) for c in lines]
    header += [f"element vertex {len(cloud)}",
               "property float x", "property float y", "property float z",
               "property uchar red", "property uchar green", "property uchar blue",
               "end_header"]
    head = ("\n".join(header) + "\n").encode("ascii", errors="replace")
    with atomic_write(path, "wb") as f:
        f.write(head)
        if binary:
            vertices = np.empty(len(cloud), _PLY_VERTEX)
            for i, axis in enumerate("xyz"):
                vertices[axis] = cloud.points[:, i]
            for i, channel in enumerate(("red", "green", "blue")):
                vertices[channel] = cloud.colors[:, i]
            f.write(vertices.tobytes())
        else:
            rows = np.column_stack([cloud.points.astype(np.float64), cloud.colors])
            np.savetxt(f, rows, fmt="%.9g %.9g %.9g %d %d %d")


# --- PFM -------------------------------------------------------------------------------------

_PFM_HEADER = re.compile(rb"\A(P[Ff])\s+(\d+)\s+(\d+)\s+([-+0-9.eE]+)\s")


def write_pfm(path: PathLike, data: np.ndarray) -> None:
    """Write (H, W) or (H, W, 3) float32 as little-endian PFM; NaN is written as +inf."""
    arr = np.asarray(data, dtype="<f4")
    if arr.ndim not in (2, 3) or (arr.ndim == 3 and arr.shape[2] != 3):
        raise ValueError(f"PFM holds (H, W) or (H, W, 3) arrays, got shape {arr.shape}")
    arr = np.where(np.isnan(arr), np.float32(np.inf), arr)
    magic = "Pf" if arr.ndim == 2 else "PF"
    head = f"{magic}\n{arr.shape[1]} {arr.shape[0]}\n-1.0\n".encode("ascii")
    write_bytes_atomic(path, head + np.ascontiguousarray(arr[::-1]).tobytes())


def read_pfm(path: PathLike) -> np.ndarray:
    """Read a PFM file as (H, W) or (H, W, 3) float32 (rows top to bottom); non-finite → NaN."""
    data = _read_bytes(path)
    m = _PFM_HEADER.match(data)
    if m is None:
        raise InputFileError(f"{path}: not a PFM file (no 'Pf'/'PF' header)")
    channels = 3 if m.group(1) == b"PF" else 1
    w, h, scale = int(m.group(2)), int(m.group(3)), float(m.group(4))
    body = data[m.end():]
    if len(body) < w * h * channels * 4:
        raise InputFileError(f"{path}: truncated PFM ({len(body)} bytes of data for {w}x{h}"
                             f"x{channels} floats)")
    arr = np.frombuffer(body, "<f4" if scale < 0 else ">f4", count=w * h * channels)
    shape = (h, w) if channels == 1 else (h, w, 3)
    arr = arr.reshape(shape)[::-1].astype(np.float32)
    arr[~np.isfinite(arr)] = np.nan
    return arr


# --- KITTI disparity PNG ---------------------------------------------------------------------

def _png_with_text(png: bytes, metadata: Mapping[str, str]) -> bytes:
    """Insert ``tEXt`` chunks right after IHDR (signature 8 bytes + IHDR chunk 25 bytes)."""
    chunks = []
    for key, value in metadata.items():
        body = key.encode("latin-1", "replace")[:79] + b"\0" + str(value).encode("latin-1",
                                                                                  "replace")
        chunks.append(struct.pack(">I", len(body)) + b"tEXt" + body
                      + struct.pack(">I", zlib.crc32(b"tEXt" + body)))
    return png[:33] + b"".join(chunks) + png[33:]


def read_png_metadata(path: PathLike) -> dict[str, str]:
    """The ``tEXt`` key/value pairs of a PNG file."""
    data = _read_bytes(path)
    if not data.startswith(b"\x89PNG\r\n\x1a\n"):
        raise InputFileError(f"{path}: not a PNG file")
    out, pos = {}, 8
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"tEXt":
            key, _, value = data[pos + 8:pos + 8 + length].partition(b"\0")
            out[key.decode("latin-1")] = value.decode("latin-1")
        if kind == b"IEND":
            break
        pos += 12 + length
    return out


def write_kitti_disparity(path: PathLike, disparity: np.ndarray,
                          metadata: Mapping[str, str] | None = None) -> None:
    """Write (H, W) float disparity, px, NaN = invalid, as a KITTI 16-bit PNG (256·d, 0 = invalid).

    Valid disparities must lie in [0, 255.998] px; those that would round to the reserved 0
    are stored as 1/256 px. ``metadata`` goes into tEXt chunks.
    """
    d = np.asarray(disparity, dtype=np.float64)
    valid = np.isfinite(d)
    if valid.any() and (d[valid].min() < 0 or d[valid].max() > 65535 / 256):
        raise ValueError("KITTI PNG disparities must lie in [0, 255.998] px, got "
                         f"[{d[valid].min():.4g}, {d[valid].max():.4g}]")
    values = np.zeros(d.shape, np.uint16)
    values[valid] = np.clip(np.rint(d[valid] * 256.0), 1, 65535)
    _, png = cv2.imencode(".png", values)
    write_bytes_atomic(path, _png_with_text(png.tobytes(), metadata or {}))


def read_kitti_disparity(path: PathLike) -> np.ndarray:
    """Read a KITTI disparity PNG as (H, W) float32 px, NaN where the file holds 0."""
    data = _read_bytes(path)
    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED) if data else None
    if img is None or img.dtype != np.uint16 or img.ndim != 2:
        raise InputFileError(f"{path}: not a 16-bit single-channel PNG (KITTI disparity)")
    disparity = img.astype(np.float32) / np.float32(256.0)
    disparity[img == 0] = np.nan
    return disparity


# --- by extension ----------------------------------------------------------------------------

def write_disparity(path: PathLike, disparity: np.ndarray,
                    metadata: Mapping[str, str] | None = None) -> None:
    """Write disparity (or depth) as ``.pfm`` or as KITTI ``.png`` (metadata only in PNG)."""
    ext = Path(path).suffix.lower()
    if ext == ".pfm":
        write_pfm(path, disparity)
    elif ext == ".png":
        write_kitti_disparity(path, disparity, metadata)
    else:
        raise InputFileError(f"{path}: disparity files are .pfm (Middlebury) or .png (KITTI), "
                             f"not {ext!r}")


def read_disparity(path: PathLike) -> np.ndarray:
    """Read a ``.pfm`` or KITTI ``.png`` disparity file as (H, W) float32 px, NaN = invalid."""
    ext = Path(path).suffix.lower()
    if ext == ".pfm":
        return read_pfm(path)
    if ext == ".png":
        return read_kitti_disparity(path)
    raise InputFileError(f"{path}: disparity files are .pfm (Middlebury) or .png (KITTI), "
                         f"not {ext!r}")
