"""Independent checks of the simulator's truth: code that shares nothing with the renderer, the
lens model or :class:`~stereo.stereo_calibration.StereoCalibration` beyond MuJoCo's own state.

The truth the rig attaches to a frame (depth, disparity, calibration) is produced by the code
under test; these functions recompute it another way, for tests to compare:

- :func:`cast_depth`: z-depth by ray casting (``mujoco.mj_multiRay``, MuJoCo's collision
  geometry, not OpenGL) through given pixels of a camera with given intrinsics;
- :func:`project`: a plain pinhole projection (numpy) of world points into a camera;
- :func:`camera_pose`: a MuJoCo camera's pose in OpenCV axes, read from ``MjData`` (its own
  conversion, deliberately not :func:`sim.world.rig.T_world_cam_opencv`);
- :func:`geom_vertices`: the corners of the scene's boxes and meshes, from ``MjModel``/``MjData``;
- :func:`check_frame`: all of them against one frame's truth (:class:`TruthErrors`).

Rays see what the renderer draws: geom groups 0–2 (MuJoCo's visualisation default), static
geoms included.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sim.world.mj import load_mujoco

#: Geom groups the default visualisation options draw (mjvOption.geomgroup: 1, 1, 1, 0, 0, 0).
VISIBLE_GROUPS = np.array([1, 1, 1, 0, 0, 0], np.uint8)


def camera_pose(data, camera: int) -> np.ndarray:
    """(4, 4) world pose of MuJoCo camera ``camera`` in OpenCV axes (x right, y down, z
    forward): MuJoCo's camera looks along its -z with y up."""
    T = np.eye(4)
    R = np.asarray(data.cam_xmat[camera], np.float64).reshape(3, 3)
    T[:3, 0], T[:3, 1], T[:3, 2] = R[:, 0], -R[:, 1], -R[:, 2]
    T[:3, 3] = data.cam_xpos[camera]
    return T


def cast_depth(model, data, T_world_cam: np.ndarray, K: np.ndarray,
               pixels: np.ndarray) -> np.ndarray:
    """z-depth along the optical axis of the camera at ``T_world_cam`` ((4, 4), OpenCV axes)
    with intrinsics ``K`` (3, 3), through ``pixels`` (N, 2) (u, v) px; (N,) float64 m, NaN
    where the ray hits nothing."""
    mj = load_mujoco()
    px = np.asarray(pixels, np.float64).reshape(-1, 2)
    rays_cam = np.column_stack([(px - K[:2, 2]) / np.diag(K)[:2], np.ones(len(px))])
    norm = np.linalg.norm(rays_cam, axis=1)
    dirs = (rays_cam / norm[:, None]) @ T_world_cam[:3, :3].T
    n = len(px)
    dist = np.empty(n)
    mj.mj_multiRay(model, data, np.ascontiguousarray(T_world_cam[:3, 3], np.float64),
                   np.ascontiguousarray(dirs.ravel()), VISIBLE_GROUPS, 1, -1,
                   np.empty(n, np.int32), dist, None, n, 1e6)
    return np.where(dist >= 0, dist / norm, np.nan)  # range along the ray -> z


def project(points_world: np.ndarray, T_world_cam: np.ndarray,
            K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pinhole projection of (N, 3) world points into the camera at ``T_world_cam`` with
    intrinsics ``K``: (N, 2) pixels (u, v) and (N,) z-depths, m (<= 0: behind the camera)."""
    pts = (np.asarray(points_world, np.float64) - T_world_cam[:3, 3]) @ T_world_cam[:3, :3]
    z = pts[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = pts[:, :2] / z[:, None] * np.diag(K)[:2] + K[:2, 2]
    return uv, z


def geom_vertices(model, data) -> np.ndarray:
    """(N, 3) world points known exactly: the corners of every visible box geom and the
    vertices of every visible mesh geom (the scene's obstacles are textured box meshes)."""
    mj = load_mujoco()
    signs = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T
    out = []
    for g in np.flatnonzero(model.geom_group < 3):
        if model.geom_type[g] == mj.mjtGeom.mjGEOM_BOX:
            local = signs * model.geom_size[g]
        elif model.geom_type[g] == mj.mjtGeom.mjGEOM_MESH:
            mesh = model.geom_dataid[g]
            start = model.mesh_vertadr[mesh]
            local = model.mesh_vert[start:start + model.mesh_vertnum[mesh]]
        else:
            continue
        out.append(data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T)
    return np.concatenate(out) if out else np.zeros((0, 3))


@dataclass(frozen=True)
class TruthErrors:
    """How far a frame's truth is from the independent recomputation.

    depth_m: (N,) |truth depth - ray-cast depth| at sampled pixels where both see a surface.
    disparity_px: (N,) |truth disparity - independent disparity| there (ideal rigs: the hit
        point projected into both MuJoCo cameras with the configured intrinsics; NaN-free,
        empty for a rig with lens geometry).
    calibration_px: (M,) distance, px, between where the true calibration projects the scene's
        geom vertices in view (cv2.projectPoints, left and right raw images) and where the
        configured cameras do (configured intrinsics, principal offsets, distortion and
        misalignment, the cameras' poses from MjData).
    """

    depth_m: np.ndarray
    disparity_px: np.ndarray
    calibration_px: np.ndarray


def _configured_cameras(rig) -> list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """Per raw camera (left, right): K, distortion (5,), T_world_cam, as the scenario states
    them: the rig's K at the image size plus the lens's principal offset, the right camera's
    axes turned by the misalignment (yaw about y, then pitch about x, then roll about z)."""
    from scipy.spatial.transform import Rotation

    spec, (w, h) = rig.spec, rig.image_size
    lens = spec.lens
    A = Rotation.from_euler("YXZ", lens.misalignment_rad).as_matrix()
    out = []
    for cam, mj_cam, turn in ((lens.left, rig.scene.cam_left, np.eye(3)),
                              (lens.right, rig.scene.cam_right, A)):
        K = spec.rig.camera_matrix(w, h)
        K[:2, 2] += cam.principal_offset_px
        T = camera_pose(rig.data, mj_cam)
        T[:3, :3] = T[:3, :3] @ turn
        D = np.array([cam.k1, cam.k2, cam.p1, cam.p2, cam.k3])
        out.append((K, D, T))
    return out


def check_frame(rig, frame, samples: int = 400, seed: int = 0) -> TruthErrors:
    """Compare ``frame``'s truth (read from ``rig`` just now, the world unchanged since) with
    the independent recomputation at ``samples`` random pixels and the geom vertices in view."""
    import cv2

    truth = frame.truth
    calib = truth.calibration
    h, w = truth.depth.shape
    geometric = rig.spec.lens.geometric
    (K_l, D_l, T_l), (K_r, D_r, T_r) = _configured_cameras(rig)
    rng = np.random.default_rng(seed)
    px = np.column_stack([rng.integers(0, w, samples), rng.integers(0, h, samples)])
    if geometric:  # the truth's frame is the calibration's rectified left camera
        K_ray, T_ray = calib.P1[:, :3], T_l.copy()
        T_ray[:3, :3] = T_l[:3, :3] @ calib.R1.T
    else:
        K_ray, T_ray = K_l, T_l
    z = cast_depth(rig.model, rig.data, T_ray, K_ray, px)
    t = truth.depth[px[:, 1], px[:, 0]].astype(np.float64)
    both = np.isfinite(z) & np.isfinite(t)
    depth_err = np.abs(t - z)[both]
    disparity_err = np.zeros(0)
    if not geometric:
        uv = px[both].astype(np.float64)
        rays = np.column_stack([(uv - K_l[:2, 2]) / np.diag(K_l)[:2], np.ones(len(uv))])
        X = (rays * z[both, None]) @ T_l[:3, :3].T + T_l[:3, 3]
        uv_r, _ = project(X, T_r, K_r)
        disparity_err = np.abs(truth.disparity[px[both, 1], px[both, 0]] - (uv[:, 0] - uv_r[:, 0]))
    corners = geom_vertices(rig.model, rig.data)
    pts_left = (corners - T_l[:3, 3]) @ T_l[:3, :3]
    errs = []
    for (K, D, T), (Kc, Dc, R, Tc) in zip(
            ((K_l, D_l, T_l), (K_r, D_r, T_r)),
            ((calib.K1, calib.D1, np.eye(3), np.zeros(3)),
             (calib.K2, calib.D2, calib.R, np.asarray(calib.T, np.float64).ravel())),
            strict=True):
        pts = (corners - T[:3, 3]) @ T[:3, :3]
        uv = cv2.projectPoints(pts, np.zeros(3), np.zeros(3), K, D)[0].reshape(-1, 2)
        uv_c = cv2.projectPoints(pts_left, cv2.Rodrigues(R)[0], Tc, Kc, Dc)[0].reshape(-1, 2)
        seen = (pts[:, 2] > 0.1) & (uv >= 0).all(axis=1) & (uv < [w, h]).all(axis=1)
        errs.append(np.linalg.norm(uv - uv_c, axis=1)[seen])
    return TruthErrors(depth_err, disparity_err, np.concatenate(errs))
