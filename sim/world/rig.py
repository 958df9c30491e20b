"""The simulated stereo rig: a frame source with exact ground truth, and the world it lives in.

:class:`SimStereoRig` compiles a scenario (:mod:`sim.world.scene`), owns its MuJoCo data, the AGV
(:mod:`sim.world.agv`), one off-screen renderer (one OpenGL context for both cameras, created on the
first :meth:`~SimStereoRig.read`) and the lens model (:mod:`sim.world.lens`).

Time: :meth:`~SimStereoRig.step` advances physics (the AGV's controller runs before every
physics step); :meth:`~SimStereoRig.read` renders the world as it is now and does not advance
it. With ``lens.capture_skew_s`` > 0 the right image is rendered that much later: physics is
stepped on by the skew (in whole physics steps), the right camera rendered, and the state
restored, so ``t_right = t_left + skew`` and the world stays at ``t_left``.

Moving obstacles (scenario obstacles with a ``path``) are mocap bodies: before every physics
step the rig puts each where its script (:func:`sim.scenario.footprints.obstacle_xy`) has it at
``data.time``, and after :meth:`~SimStereoRig.step` where it is at the new time, so that what
renders, what collides and :meth:`~SimStereoRig.obstacle_poses` agree.

Truth (``truth=True``): ``depth``/``disparity`` of the left camera, pixel-aligned with the
*rectified* left image of ``calibration`` (identical to the raw image for an ideal rig), in the
rectified left camera frame (OpenCV axes); ``T_world_cam`` is the pose of that frame in the world
(the left camera's centre; rotated by the rectifying R1 when the lens model makes R1 ≠ I), so
``T_world_cam @ (X, Y, Z, 1)`` of a point reprojected with ``calibration.Q`` is in the world;
``pose`` is the robot's (x, y, yaw) when the left image was taken.

MuJoCo's camera frame (x right, y up, looking along -z) becomes OpenCV's (x right, y down,
z forward) in :func:`T_world_cam_opencv` and nowhere else.
"""

from __future__ import annotations

import logging

import numpy as np

from sim.scenario.footprints import obstacle_xy
from sim.scenario.schema import Pose2D, ScenarioSpec
from sim.world.agv import SimAgv
from sim.world.lens import LensModel
from sim.world.mj import load_mujoco
from sim.world.render import OffscreenRenderer
from sim.world.scene import Scene, build_scene
from stereo.frame import FrameSourceBase, FrameTruth, StereoFrame
from stereo.stereo_calibration import StereoCalibration

logger = logging.getLogger(__name__)

#: MuJoCo camera axes -> OpenCV camera axes (flip y and z).
_MJ_TO_CV = np.diag([1.0, -1.0, -1.0])


def T_world_cam_opencv(xpos: np.ndarray, xmat: np.ndarray) -> np.ndarray:
    """(4, 4) pose in the world of a camera in OpenCV axes, from MuJoCo's ``cam_xpos`` (3,) and
    ``cam_xmat`` (9,) of that camera. The one MuJoCo -> OpenCV camera-frame conversion."""
    T = np.eye(4)
    T[:3, :3] = np.asarray(xmat, np.float64).reshape(3, 3) @ _MJ_TO_CV
    T[:3, 3] = xpos
    return T


class SimStereoRig(FrameSourceBase):
    """A scenario's world with its twin-camera AGV, as a :class:`stereo.frame.FrameSource`.

    spec: the scenario (variants already sampled: see :func:`sim.scenario.schema.sample_variant`).
    seed: replaces ``spec.seed`` (textures and sensor noise); None keeps it.
    truth: attach :class:`~stereo.frame.FrameTruth` to every frame.
    width, height: image size (default ``rig.resolution``); the horizontal field of view is kept
        (see :meth:`sim.scenario.schema.RigSpec.camera_matrix`).
    """

    def __init__(self, spec: ScenarioSpec, *, seed: int | None = None, truth: bool = True,
                 width: int | None = None, height: int | None = None) -> None:
        self._mj = load_mujoco()
        if seed is not None:
            spec = spec.model_copy(update={"seed": int(seed)})
        self.spec = spec
        w = int(width or spec.rig.resolution[0])
        h = int(height or spec.rig.resolution[1])
        self.image_size = (w, h)
        self.K_ideal = spec.rig.camera_matrix(w, h)
        self.lens = LensModel.build(spec.lens, self.K_ideal, spec.rig.baseline, (w, h))
        self.scene: Scene = build_scene(spec, self.lens.render_K, self.lens.render_size)
        self.model = self.scene.model
        self.data = self._mj.MjData(self.model)
        self.agv = SimAgv(self.scene, self.data)
        self.truth = truth
        self._renderer: OffscreenRenderer | None = None
        self._state = np.empty(self._mj.mj_stateSize(self.model, self._state_kind()))
        self.index = 0
        self.reset()

    def _state_kind(self) -> int:
        return self._mj.mjtState.mjSTATE_INTEGRATION.value

    # --- world
    @property
    def calibration(self) -> StereoCalibration:
        """The true calibration of the images this rig delivers."""
        return self.lens.calibration

    @property
    def time(self) -> float:
        """Simulation time, s."""
        return float(self.data.time)

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    def reset(self, pose: Pose2D | None = None) -> None:
        """Back to t = 0: the robot at ``pose`` (default: the scenario's start), at rest; frame
        numbering restarts."""
        mj = self._mj
        mj.mj_resetData(self.model, self.data)
        self.agv.reset(pose)
        self._place_moving()
        mj.mj_forward(self.model, self.data)
        self.index = 0

    def step(self, dt: float) -> None:
        """Advance physics by ``dt`` s (rounded to whole physics steps, at least one), the AGV's
        controller updating before each step."""
        mj, ts = self._mj, self.timestep
        for _ in range(max(1, round(dt / ts))):
            self._place_moving()
            self.agv.apply(ts)
            mj.mj_step(self.model, self.data)
        if self.scene.moving:  # positions (and cameras) at the new time, as rendered
            self._place_moving()
            mj.mj_kinematics(self.model, self.data)
            mj.mj_camlight(self.model, self.data)

    def _place_moving(self) -> None:
        """Move the moving obstacles' mocap bodies to where their scripts have them now."""
        obstacles, t = self.spec.obstacles, self.time
        for m in self.scene.moving:
            x, y = obstacle_xy(obstacles[m.obstacle], t)
            self.data.mocap_pos[m.mocap] = (x, y, m.z)

    def obstacle_poses(self) -> dict[str, np.ndarray]:
        """The moving obstacles' true poses now: name -> (3,) float64 (x, y, yaw), m and rad,
        read from the MuJoCo bodies (world frame)."""
        mj, out = self._mj, {}
        for m in self.scene.moving:
            body = int(self.model.geom_bodyid[m.geom])
            name = mj.mj_id2name(self.model, mj.mjtObj.mjOBJ_BODY, body)
            x, y = self.data.xpos[body][:2]
            R = self.data.xmat[body].reshape(3, 3)
            out[name] = np.array([x, y, np.arctan2(R[1, 0], R[0, 0])])
        return out

    def forward(self) -> None:
        """Recompute positions after editing ``data`` by hand (e.g. ``mocap_pos``)."""
        self._mj.mj_forward(self.model, self.data)

    # --- rendering
    @property
    def renderer(self) -> OffscreenRenderer:
        """The off-screen renderer (created on first use; raises RenderError without OpenGL)."""
        if self._renderer is None:
            w, h = self.lens.render_size
            self._renderer = OffscreenRenderer(self.model, w, h)
        return self._renderer

    def T_world_cam(self, camera: int | None = None) -> np.ndarray:
        """(4, 4) pose of a MuJoCo camera (default the left one) in OpenCV axes, world frame."""
        cam = self.scene.cam_left if camera is None else camera
        return T_world_cam_opencv(self.data.cam_xpos[cam], self.data.cam_xmat[cam])

    def read(self) -> StereoFrame:
        """Render the current stereo pair (and its truth); does not advance time."""
        r, sc = self.renderer, self.scene
        t_left = self.time
        ideal_left, ideal_depth = r.render(self.data, sc.cam_left, depth=self.truth)
        pose = self.agv.pose
        T_world_left = self.T_world_cam()
        skew = self.spec.lens.capture_skew_s
        if skew > 0:
            ideal_right, t_right = self._render_later(sc.cam_right, skew)
        else:
            ideal_right, _ = r.render(self.data, sc.cam_right, depth=False)
            t_right = t_left
        rng = np.random.default_rng([self.spec.seed, self.index])
        left, right = self.lens.apply(ideal_left, ideal_right, rng)
        truth = None
        if self.truth:
            depth, disparity = self.lens.truth(ideal_depth)
            T_world_cam = T_world_left.copy()
            T_world_cam[:3, :3] = T_world_left[:3, :3] @ self.calibration.R1.T
            truth = FrameTruth(depth=depth, disparity=disparity, pose=pose,
                               T_world_cam=T_world_cam, calibration=self.calibration)
        frame = StereoFrame(left=left, right=right, t_left=t_left, t_right=t_right,
                            index=self.index, truth=truth)
        self.index += 1
        return frame

    def _render_later(self, camera: int, delay: float) -> tuple[np.ndarray, float]:
        """Render ``camera`` ``delay`` s from now, then put the world back as it was."""
        mj, kind = self._mj, self._state_kind()
        mj.mj_getState(self.model, self.data, self._state, kind)
        setpoint = self.agv.setpoint
        self.step(delay)
        t = self.time
        rgb, _ = self.renderer.render(self.data, camera, depth=False)
        mj.mj_setState(self.model, self.data, self._state, kind)  # ctrl and warm start included
        self.agv.setpoint = setpoint
        mj.mj_forward(self.model, self.data)
        return rgb, t

    def close(self) -> None:
        """Release the OpenGL context; safe to call twice."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
