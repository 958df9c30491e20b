"""Lens and sensor model: what a real camera pair does to MuJoCo's ideal pinhole images.

MuJoCo renders an *ideal* rig: two identical pinhole cameras with intrinsics ``K_ideal``, the
right one ``baseline`` metres along the left camera's +x axis, both with the same orientation.
This module turns those renders into what a real pair would deliver and keeps the truth exact:

- Geometry (per camera): radial and tangential distortion (k1, k2, p1, p2, k3), principal point
  offsets, and a small misalignment of the right camera (an extra rotation about its own centre).
  All three are realised by one inverse-mapping ``cv2.remap`` per camera: for every output
  (distorted) pixel, ``cv2.undistortPoints`` gives its undistorted ray in the real camera, the
  misalignment rotates that ray into the ideal camera, and the ideal camera's projection gives the
  place to sample the render. A rotation about the camera centre is an exact homography, so no
  MuJoCo camera needs to move: the render stays ideal and the truth stays exact.
- Photometry (per camera): exposure and gain, shot noise (Gaussian approximation of Poisson
  photon noise, variance proportional to the signal) and Gaussian read noise, optional Gaussian
  blur (before the sensor), then 8-bit quantisation and optional JPEG compression (the Pi streams
  MJPEG). Pixel values are treated as linear in the collected light (no gamma curve).
- Capture skew: the right image is taken ``capture_skew_s`` after the left. Only the simulator
  can realise it (by rendering the right camera at the later time); this module just carries it.

Truth: the true calibration is ``StereoCalibration.from_rig`` of the real cameras (K1, D1, K2, D2,
R, T below), and :meth:`LensModel.truth` resamples the ideal left camera's z-depth into the
*rectified* left image of that calibration, so ``FrameTruth.depth``/``disparity`` are
pixel-aligned with ``stereo.rectify.Rectifier(calibration).rectify_left(left)``. Distortion
cancels out of that mapping exactly (rectification undoes what was applied); the rectifying
rotation R1 does not: a rectified pixel's ray is rotated back into the left camera
(``R1.T @ inv(P1[:, :3]) @ (u, v, 1)``), the ideal depth is sampled where that ray meets the
render, the 3-D point is rebuilt and rotated into the rectified frame, and its z is the truth.
Inverse depth is interpolated bilinearly (exact on planes); where the four neighbours straddle a
depth edge or a hole, the nearest sample is used instead. With the right camera misaligned,
R1 ≠ I, so z in the rectified frame differs from the render's z; with every geometric axis off,
R1 = I, P1 = K and the truth is the render's depth itself.

Every axis is off by default; with all of them off, :meth:`LensModel.apply` returns the renders
unchanged (bit-exact), ``render_K``/``render_size`` equal ``K_ideal``/``image_size`` and
:meth:`LensModel.truth` returns the render's depth.

How ``sim/world/rig.py`` calls it::

    model = LensModel.build(spec.lens, K_ideal, baseline, image_size)
    # Render BOTH MuJoCo cameras (and the left depth) with model.render_K at model.render_size:
    # with distortion or misalignment on, this is the ideal camera enlarged by a margin so that
    # every pixel of the real cameras falls inside the render (same focal length, principal
    # point shifted by the margin). Without geometric axes it is K_ideal at image_size.
    rng = np.random.default_rng([seed, frame_index])       # per-frame noise, order-independent
    left, right = model.apply(ideal_left, ideal_right, rng)  # RGB uint8 at image_size
    depth, disparity = model.truth(ideal_depth_left)         # float32 at image_size, NaN = none
    truth = FrameTruth(depth, disparity, pose, T_world_cam, model.calibration)
    # capture skew: render the right camera at t_left + spec.lens.capture_skew_s (t_right)

Conventions: OpenCV camera frame (x right, y down, z forward); ``R``, ``T`` map left-camera
points to the right camera, ``X_right = R @ X_left + T``; the real right camera's axes, written
in the ideal right camera's frame, are the columns of ``A = Ry(yaw) @ Rx(pitch) @ Rz(roll)``, so
``R = A.T`` and ``T = A.T @ (-baseline, 0, 0)``. Positive yaw turns the optical axis towards +x
(image right), positive pitch towards -y (image up), positive roll turns x towards y.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from sim.scenario.schema import CameraLensConfig, LensConfig
from stereo.errors import ImageSizeError
from stereo.stereo_calibration import StereoCalibration

# cv2.undistortPoints iterations: 30 bring the round trip through projectPoints below 1e-9 px.
_UNDISTORT_CRITERIA = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 30, 1e-14)
# Relative spread of inverse depth among 4 neighbours above which truth uses the nearest sample.
_EDGE_SPREAD = 0.05


def misalignment_matrix(yaw: float, pitch: float, roll: float) -> np.ndarray:
    """``A = Ry(yaw) @ Rx(pitch) @ Rz(roll)``: the real right camera's axes in the ideal frame."""
    cy, sy = np.cos(yaw), np.sin(yaw)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cr, sr = np.cos(roll), np.sin(roll)
    ry = np.array([[cy, 0.0, sy], [0.0, 1.0, 0.0], [-sy, 0.0, cy]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cp, -sp], [0.0, sp, cp]])
    rz = np.array([[cr, -sr, 0.0], [sr, cr, 0.0], [0.0, 0.0, 1.0]])
    return ry @ rx @ rz


def _pixel_grid(size: tuple[int, int]) -> np.ndarray:
    """(H*W, 1, 2) float64 pixel centres (u, v) of an image of ``size`` (w, h), row-major."""
    w, h = size
    u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    return np.stack([u.ravel(), v.ravel()], axis=-1).reshape(-1, 1, 2)


def _ideal_rays(K: np.ndarray, D: np.ndarray, A: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Normalised ideal-camera coordinates (x, y) seen by each pixel of a real camera.

    Returns (H, W, 2) float64: the undistorted ray of each real pixel, rotated by ``A`` into the
    ideal camera, divided by its z.
    """
    pts = cv2.undistortPoints(_pixel_grid(size), K, D, R=A, criteria=_UNDISTORT_CRITERIA)
    return pts.reshape(size[1], size[0], 2)


@dataclass(frozen=True, eq=False)
class LensModel:
    """A configured lens/sensor pair with its remap tables, ready for every frame.

    lens: the configuration it realises.
    image_size: (w, h) px of the real images (the calibration's image size).
    render_K: (3, 3) float64 intrinsics to render both ideal MuJoCo cameras with.
    render_size: (w, h) px to render at (``image_size`` plus a symmetric margin).
    calibration: the true calibration of the real pair.
    """

    lens: LensConfig
    image_size: tuple[int, int]
    render_K: np.ndarray
    render_size: tuple[int, int]
    calibration: StereoCalibration
    _maps: tuple[np.ndarray, np.ndarray] | None  # per camera (H, W, 2) float32 into the render
    _truth_map: _TruthMap | None

    @classmethod
    def build(
        cls,
        lens: LensConfig,
        K_ideal: np.ndarray,
        baseline: float,
        image_size: tuple[int, int],
    ) -> LensModel:
        """Model the real pair for an ideal rig (K_ideal (3, 3) px, baseline m, (w, h) px)."""
        K_ideal = np.asarray(K_ideal, np.float64).reshape(3, 3)
        size = (int(image_size[0]), int(image_size[1]))
        cams = (lens.left, lens.right)
        Ks = []
        for cam in cams:
            K = K_ideal.copy()
            K[0, 2] += cam.principal_offset_px[0]
            K[1, 2] += cam.principal_offset_px[1]
            Ks.append(K)
        A = misalignment_matrix(*lens.misalignment_rad)
        calib = StereoCalibration.from_rig(
            size, Ks[0], cams[0].distortion, Ks[1], cams[1].distortion,
            A.T, A.T @ np.array([-float(baseline), 0.0, 0.0]),
        )
        if not lens.geometric:
            return cls(lens, size, K_ideal, size, calib, None, None)

        rays = [_ideal_rays(K, cam.distortion, R, size)
                for K, cam, R in zip(Ks, cams, (np.eye(3), A), strict=True)]
        rect = cv2.undistortPoints(_pixel_grid(size), calib.P1[:, :3], None,
                                   R=calib.R1.T).reshape(size[1], size[0], 2)
        f = K_ideal[[0, 1], [0, 1]]
        c = K_ideal[:2, 2]
        w_h = np.array(size, np.float64)
        # Margin so that every sample (and its bilinear neighbours) lies inside the render;
        # the tolerance keeps round-off from adding a pixel to an exact fit.
        coords = np.concatenate([r.reshape(-1, 2) for r in (*rays, rect)]) * f + c
        excess = np.maximum(-coords.min(axis=0), coords.max(axis=0) - (w_h - 1))
        pad = np.where(excess > 1e-6, np.ceil(excess) + 1, 0).astype(int)
        render_K = K_ideal.copy()
        render_K[:2, 2] += pad
        render_size = (size[0] + 2 * int(pad[0]), size[1] + 2 * int(pad[1]))
        c_r = render_K[:2, 2]
        maps = tuple((r * f + c_r).astype(np.float32) for r in rays)
        return cls(lens, size, render_K, render_size, calib, maps,
                   _TruthMap.build(rect * f + c_r, render_K, calib.R1))

    def _check_render(self, img: np.ndarray, name: str) -> None:
        w, h = self.render_size
        if img.shape[:2] != (h, w):
            raise ImageSizeError(
                f"ideal {name} render is {img.shape[1]}x{img.shape[0]} px but the lens model "
                f"expects {w}x{h} px (render with LensModel.render_K at render_size)"
            )

    def apply(
        self, ideal_left: np.ndarray, ideal_right: np.ndarray, rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray]:
        """Turn ideal renders into the real pair's images.

        ideal_left, ideal_right: (h, w, 3) uint8 RGB at ``render_size``.
        rng: noise source; left's noise is drawn before right's.
        Returns (left, right): (H, W, 3) uint8 RGB at ``image_size``. With every axis off these
        are the inputs themselves.
        """
        self._check_render(ideal_left, "left")
        self._check_render(ideal_right, "right")
        cams = (self.lens.left, self.lens.right)
        maps = self._maps if self._maps is not None else (None, None)
        return tuple(self._camera(img, cam, m, rng)
                     for img, cam, m in zip((ideal_left, ideal_right), cams, maps, strict=True))

    def _camera(self, img: np.ndarray, cam: CameraLensConfig, m: np.ndarray | None,
                rng: np.random.Generator) -> np.ndarray:
        noise = self.lens.noise
        photometric = (cam.exposure != 1.0 or cam.gain != 1.0 or cam.blur_sigma_px > 0
                       or noise.read_sigma_dn > 0 or noise.electrons_at_white is not None)
        if m is None and not photometric:
            out = img
        else:
            x = img.astype(np.float32)
            if m is not None:
                x = cv2.remap(x, m[..., 0], m[..., 1], cv2.INTER_LINEAR,
                              borderMode=cv2.BORDER_REPLICATE)
            if cam.blur_sigma_px > 0:
                x = cv2.GaussianBlur(x, (0, 0), cam.blur_sigma_px, borderType=cv2.BORDER_REFLECT)
            x *= np.float32(cam.exposure)
            if noise.electrons_at_white is not None:
                dn_per_e = np.float32(255.0 / noise.electrons_at_white)
                x += np.sqrt(np.maximum(x, 0.0) * dn_per_e) * rng.standard_normal(
                    x.shape, dtype=np.float32)
            x *= np.float32(cam.gain)
            if noise.read_sigma_dn > 0:
                x += np.float32(noise.read_sigma_dn) * rng.standard_normal(x.shape,
                                                                           dtype=np.float32)
            out = np.clip(np.rint(x), 0, 255).astype(np.uint8)
        if self.lens.jpeg_quality is not None:
            out = jpeg_roundtrip(out, self.lens.jpeg_quality)
        return out

    def truth(self, ideal_depth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Depth and disparity truth in the rectified left image of :attr:`calibration`.

        ideal_depth: (h, w) float, m, z-depth of the ideal left render at ``render_size``;
            NaN, inf or <= 0 where no surface.
        Returns (depth, disparity): (H, W) float32 at ``image_size``; depth in m along the
        rectified left camera's axis, disparity f·B/Z in px; NaN where no surface.
        """
        self._check_render(ideal_depth, "left depth")
        z = np.asarray(ideal_depth, np.float64)
        z = np.where(np.isfinite(z) & (z > 0), z, np.nan)
        depth = z if self._truth_map is None else self._rectified_depth(z)
        depth = depth.astype(np.float32)
        calib = self.calibration
        disparity = (calib.focal * calib.rectified_baseline / depth).astype(np.float32)
        return depth, disparity

    def _rectified_depth(self, z: np.ndarray) -> np.ndarray:
        """Resample render z-depth (h, w) float64 at the rectified-left pixels → rectified z."""
        t = self._truth_map
        inv = (1.0 / z).astype(np.float32)  # NaN at holes
        hole = np.isnan(inv)
        filled = np.where(hole, np.float32(0), inv)
        box = np.ones((2, 2), np.uint8)  # max/min over the 2x2 block right-below each pixel
        top = cv2.dilate(filled, box, anchor=(0, 0), borderType=cv2.BORDER_REPLICATE)
        low = cv2.erode(filled, box, anchor=(0, 0), borderType=cv2.BORDER_REPLICATE)
        gap = cv2.dilate(hole.astype(np.uint8), box, anchor=(0, 0))

        def sample(img: np.ndarray, maps: tuple[np.ndarray, np.ndarray], how: int) -> np.ndarray:
            return cv2.remap(img, *maps, how, borderMode=cv2.BORDER_CONSTANT,
                             borderValue=float("nan"))

        bilinear = sample(inv, t.subpixel, cv2.INTER_LINEAR)
        nearest = sample(inv, t.nearest, cv2.INTER_NEAREST)
        block = tuple(sample(a, t.block, cv2.INTER_NEAREST) for a in (top, low))
        with np.errstate(invalid="ignore"):
            smooth = ((sample(gap, t.block, cv2.INTER_NEAREST) == 0)
                      & (block[0] - block[1] <= _EDGE_SPREAD * block[0]))
        inv_z = np.where(smooth & np.isfinite(bilinear), bilinear, nearest)
        return t.rotation / inv_z.astype(np.float64)


@dataclass(frozen=True, eq=False)
class _TruthMap:
    """Where each rectified left pixel samples the render, for :meth:`LensModel.truth`.

    subpixel: (map_x, map_y) (H, W) float32 render coordinates; nearest: the same rounded;
    block: the same floored (top-left pixel of the 2x2 bilinear block); rotation: (H, W) float64
    ``R1[2] @ (x, y, 1)`` with (x, y) the normalised render coordinates, so that a render
    z-depth ``z`` becomes ``z * rotation`` in the rectified frame.
    """

    subpixel: tuple[np.ndarray, np.ndarray]
    nearest: tuple[np.ndarray, np.ndarray]
    block: tuple[np.ndarray, np.ndarray]
    rotation: np.ndarray

    @classmethod
    def build(cls, coords: np.ndarray, render_K: np.ndarray, R1: np.ndarray) -> _TruthMap:
        """coords: (H, W, 2) float64 render pixel coordinates of the rectified left pixels."""
        xy = (coords - render_K[:2, 2]) / render_K[[0, 1], [0, 1]]
        def split(m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            return m[..., 0].astype(np.float32), m[..., 1].astype(np.float32)

        return cls(split(coords), split(np.rint(coords)), split(np.floor(coords)),
                   R1[2, 0] * xy[..., 0] + R1[2, 1] * xy[..., 1] + R1[2, 2])


def jpeg_roundtrip(rgb: np.ndarray, quality: int) -> np.ndarray:
    """Encode (H, W, 3) uint8 RGB as JPEG at ``quality`` (1–100) and decode it again."""
    ok, buf = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR),
                           [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:  # pragma: no cover - OpenCV fails only on invalid input, checked by the caller
        raise RuntimeError("cv2.imencode failed to encode a JPEG")
    return cv2.cvtColor(cv2.imdecode(buf, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
