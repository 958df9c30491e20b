"""Scenario -> MuJoCo model, generated in code with ``mujoco.MjSpec`` (no XML files).

World frame = MuJoCo's world frame = REP-103 (x forward, y left, z up), the floor at z = 0.

What :func:`build_scene` puts in the model (names are stable; other modules look them up):

- ``floor``: a plane covering the room and its walls; ``wall_{north,south,east,west}``: boxes
  whose inner faces are ``world.bounds`` (north at y_max, east at x_max); ``obstacle_<i>``: the
  scenario's obstacles in file order (or their ``name``), with contacts. Static ones are geoms of
  the world body; an obstacle with a ``path`` is the one geom of a mocap body of the same name
  (:attr:`Scene.moving`: the rig moves it along its script before every physics step). Walls and
  obstacles are meshes (:mod:`sim.world.meshes`, texture coordinates in world units); a box mesh is
  the box exactly, a cylinder a prism within 0.2 mm of it, for rendering and for contacts.
- ``agv``: the robot's body on a free joint, its origin on the floor below the wheel axle's
  midpoint: the ``chassis`` box, two wheel bodies ``wheel_left`` (+y) / ``wheel_right`` (-y)
  on hinge joints of the same names (axis +y, positive = rolling forward) driven by velocity
  actuators of the same names, touching the floor through spheres (group 3, not drawn; the
  drawn ``*_tyre`` cylinders do not collide), and a frictionless ball ``caster`` (see
  :mod:`sim.world.agv`).
- ``rig``: a body on the chassis, pitched down by the mount's ``pitch``, at the rig's centre:
  half the baseline to the right of the mount (``agv.camera``: the left camera's optical
  centre). It carries the cameras ``cam_left`` (+y, baseline/2: at the mount) and ``cam_right``
  (-y, baseline/2), both looking along the rig's +x with intrinsics set exactly:
  ``focal_pixel``/``principal_pixel`` at the render size (MuJoCo's principal offset is measured
  from the image centre in the opposite direction of OpenCV's cx, cy; :func:`camera_intrinsics`
  converts, tests check it numerically).
- ``calib_target`` (only with ``calibration_session``): a mocap body carrying a flat
  chessboard (see :func:`calib_target_points`), posed through ``data.mocap_pos/mocap_quat``.

Rendering settings from ``render``: shadow map size 0 (off) unless ``shadows``, ``multisamples``
off-screen samples, ``texture_size`` texels per procedural texture; near/far clipping from the rig.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from sim.scenario.schema import BoxObstacle, ScenarioSpec, TextureSpec
from sim.world.meshes import board_mesh, box_mesh, cylinder_mesh
from sim.world.mj import load_mujoco
from sim.world.textures import make_texture
from stereo.chessboard import board_image

if TYPE_CHECKING:
    import mujoco

#: Pixel pitch given to MuJoCo's camera sensor (the value is arbitrary: only px matter).
PIXEL_PITCH_M = 1e-5
#: Chessboard texels per square (exact corners; enough for a board filling the view).
BOARD_SQUARE_TEXELS = 48
BOARD_THICKNESS_M = 0.005

#: R_rig_mjcam: MuJoCo camera axes (x right, y up, looking along -z) in the rig frame
#: (x forward, y left, z up): camera x = -y, camera y = +z, camera -z = +x.
R_RIG_MJCAM = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


@dataclass(frozen=True)
class CalibTarget:
    """A chessboard: cols x rows *inner* corners, square side (m), white border (squares)."""

    cols: int
    rows: int
    square: float
    border_squares: float = 1.0

    @property
    def size(self) -> tuple[float, float]:
        """(width, height) of the whole board including the border, m."""
        return ((self.cols + 1 + 2 * self.border_squares) * self.square,
                (self.rows + 1 + 2 * self.border_squares) * self.square)


#: How far under the floor the chessboard waits between sessions, m.
BOARD_PARKED_DEPTH_M = 10.0


def calib_target_points(target: CalibTarget) -> np.ndarray:
    """(rows*cols, 3) float64 inner-corner positions in the ``calib_target`` body frame, m.

    The printed side faces the body's +z; the board lies in its x-y plane (z = 0) centred on
    the origin. Corner (i, j) (column i along +x, row j) is point ``j*cols + i`` (the order of
    OpenCV's ``findChessboardCorners`` for an upright view) at
    ``((i - (cols-1)/2) * square, -(j - (rows-1)/2) * square, 0)``: row 0 is the top row for a
    camera looking along -z with its image x along +x.
    """
    i, j = np.meshgrid(np.arange(target.cols), np.arange(target.rows))
    x = (i.ravel() - (target.cols - 1) / 2) * target.square
    y = -(j.ravel() - (target.rows - 1) / 2) * target.square
    return np.stack([x, y, np.zeros_like(x)], axis=1)


def camera_intrinsics(K: np.ndarray, size: tuple[int, int]) -> tuple[list[float], list[float]]:
    """MuJoCo ``focal_pixel`` and ``principal_pixel`` realising OpenCV intrinsics ``K`` (3, 3)
    for images of ``size`` (w, h)."""
    w, h = size
    focal = [float(K[0, 0]), float(K[1, 1])]
    principal = [w / 2 - 0.5 - float(K[0, 2]), h / 2 - 0.5 - float(K[1, 2])]
    return focal, principal


def yaw_quat(yaw: float) -> list[float]:
    """(w, x, y, z) quaternion of a rotation by ``yaw`` rad about +z."""
    return [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]


def _mat_quat(R: np.ndarray) -> list[float]:
    mj = load_mujoco()
    q = np.zeros(4)
    mj.mju_mat2Quat(q, np.ascontiguousarray(R, np.float64).ravel())
    return q.tolist()


def _rot_y(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@dataclass(frozen=True, eq=False)
class Scene:
    """A compiled scenario.

    model: the MuJoCo model. K: (3, 3) float64 intrinsics both cameras render with, at
    ``size`` (w, h) px. The ``*_id`` fields index model arrays; ``obstacle_geoms``: geom ids of
    walls and static obstacles (what the AGV can collide with); ``agv_geoms``: the robot's
    geoms; ``moving``: one :class:`MovingBody` per obstacle with a ``path``, in file order.
    """

    spec: ScenarioSpec
    model: mujoco.MjModel
    K: np.ndarray
    size: tuple[int, int]
    cam_left: int
    cam_right: int
    agv_body: int
    free_qpos: int
    free_qvel: int
    wheel_qpos: tuple[int, int]
    wheel_qvel: tuple[int, int]
    wheel_actuators: tuple[int, int]
    floor_geom: int
    obstacle_geoms: tuple[int, ...]
    agv_geoms: tuple[int, ...]
    calib_mocap: int | None
    calib_target: CalibTarget | None
    moving: tuple[MovingBody, ...] = ()


@dataclass(frozen=True)
class MovingBody:
    """A moving obstacle: ``obstacle`` indexes ``spec.obstacles``; ``mocap`` its row of
    ``data.mocap_pos``; ``geom`` its geom id; ``z``: height of the body's origin, m."""

    obstacle: int
    mocap: int
    geom: int
    z: float


class _Builder:
    def __init__(self, spec: ScenarioSpec, K: np.ndarray, size: tuple[int, int],
                 target: CalibTarget | None):
        self.mj = load_mujoco()
        self.s = spec
        self.K = np.asarray(K, np.float64)
        self.size = (int(size[0]), int(size[1]))
        self.target = target
        self.ms = self.mj.MjSpec()
        self.ms.modelname = spec.name or "stereonav"
        self.rng = np.random.default_rng([spec.seed, 7919])
        self.n_materials = 0

    # --- materials
    def material(self, colour, texture: TextureSpec, planar: bool = False) -> str:
        """A material for meshes with world-unit texcoords, or for a plane (``planar``)."""
        mj = self.mj
        name = f"mat{self.n_materials}"
        self.n_materials += 1
        mat = self.ms.add_material(name=name)
        mat.specular = self.s.lighting.specular
        mat.shininess = 0.3
        img = make_texture(texture, colour, self.s.render.texture_size, self.rng)
        if img is None:
            mat.rgba = [*colour, 1.0]
            mat.specular = 0.0
            return name
        self.texture(name, img)
        mat.textures[mj.mjtTextureRole.mjTEXROLE_RGB] = name
        if planar:  # MuJoCo maps planes uniformly: texrepeat per metre
            mat.texuniform = True
            mat.texrepeat = [1.0 / texture.tile, 1.0 / texture.tile]
        return name

    def mesh_geom(self, body, name: str, mesh, material: str, **kwargs):
        """A mesh geom (vertices, texcoords, faces from :mod:`sim.world.meshes`)."""
        verts, tex, faces = mesh
        m = self.ms.add_mesh(name=name)
        m.uservert = np.asarray(verts, np.float64).ravel().tolist()
        m.usertexcoord = np.asarray(tex, np.float64).ravel().tolist()
        m.userface = np.asarray(faces).ravel().tolist()
        m.userfacetexcoord = m.userface
        return body.add_geom(name=name, type=self.mj.mjtGeom.mjGEOM_MESH, meshname=name,
                             material=material, **kwargs)

    def texture(self, name: str, img: np.ndarray) -> None:
        if img.ndim == 2:
            img = np.repeat(img[..., None], 3, axis=2)
        h, w = img.shape[:2]
        tex = self.ms.add_texture(name=name, type=self.mj.mjtTexture.mjTEXTURE_2D,
                                  width=w, height=h, nchannel=3)
        tex.data = np.ascontiguousarray(img, np.uint8).tobytes()

    # --- world
    def world(self) -> None:
        """Floor, walls and obstacles; added nearest-first (obstacles, walls, floor) so that the
        depth test rejects hidden fragments before they are shaded (MuJoCo draws opaque geoms
        in model order)."""
        mj, s, wb = self.mj, self.s, self.ms.worldbody
        x0, x1, y0, y1 = s.world.bounds
        t = s.walls.thickness
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        hx, hy = (x1 - x0) / 2 + t, (y1 - y0) / 2 + t
        floor_mat = self.material(s.floor.colour, s.floor.texture, planar=True)
        wall_mat = self.material(s.walls.colour, s.walls.texture) if s.walls.enabled else None
        for i, ob in enumerate(s.obstacles):
            p = ob.pose
            mat = self.material(ob.colour, ob.texture)
            name = ob.name or f"obstacle_{i}"
            tile = ob.texture.tile
            if isinstance(ob, BoxObstacle):
                lx, ly, lz = ob.size
                mesh, z = box_mesh((lx / 2, ly / 2, lz / 2), tile), ob.z + lz / 2
            else:
                mesh, z = cylinder_mesh(ob.radius, ob.height / 2, tile), ob.z + ob.height / 2
            if ob.path is None:
                self.mesh_geom(wb, name, mesh, mat, pos=[p.x, p.y, z], quat=yaw_quat(p.yaw))
            else:
                body = wb.add_body(name=name, mocap=True, pos=[p.x, p.y, z],
                                   quat=yaw_quat(p.yaw))
                self.mesh_geom(body, name, mesh, mat)
        if wall_mat is not None:
            h = s.walls.height
            walls = {
                "north": ([cx, y1 + t / 2, h / 2], [hx, t / 2, h / 2]),
                "south": ([cx, y0 - t / 2, h / 2], [hx, t / 2, h / 2]),
                "east": ([x1 + t / 2, cy, h / 2], [t / 2, hy, h / 2]),
                "west": ([x0 - t / 2, cy, h / 2], [t / 2, hy, h / 2]),
            }
            for side, (pos, half) in walls.items():
                self.mesh_geom(wb, f"wall_{side}", box_mesh(half, s.walls.texture.tile),
                               wall_mat, pos=pos)
        wb.add_geom(name="floor", type=mj.mjtGeom.mjGEOM_PLANE, pos=[cx, cy, 0.0],
                    size=[hx, hy, 0.5], material=floor_mat,
                    friction=[s.floor.friction, 0.005, 0.0001])

    def lights(self) -> None:
        mj, s = self.mj, self.s
        types = {"directional": mj.mjtLightType.mjLIGHT_DIRECTIONAL,
                 "point": mj.mjtLightType.mjLIGHT_POINT, "spot": mj.mjtLightType.mjLIGHT_SPOT}
        head = self.ms.visual.headlight
        head.active = 1
        head.ambient = [s.lighting.ambient] * 3
        head.diffuse = [s.lighting.headlight] * 3
        head.specular = [0.0] * 3
        for i, light in enumerate(s.lighting.lights):
            self.ms.worldbody.add_light(
                name=f"light{i}", type=types[light.type], pos=list(light.pos),
                dir=list(light.dir), diffuse=[light.diffuse] * 3, specular=[0.0] * 3,
                ambient=[0.0] * 3, castshadow=int(s.render.shadows))

    # --- robot
    def agv(self) -> None:
        mj, a = self.mj, self.s.agv
        st = self.s.start
        body = self.ms.worldbody.add_body(name="agv", pos=[st.x, st.y, 0.0], quat=yaw_quat(st.yaw))
        body.add_freejoint(name="agv_free")
        grey = [0.25, 0.25, 0.28, 1.0]
        body.add_geom(name="chassis", type=mj.mjtGeom.mjGEOM_BOX,
                      pos=[a.chassis_x, 0.0, a.ground_clearance + a.chassis_height / 2],
                      size=[a.footprint[0] / 2, a.footprint[1] / 2, a.chassis_height / 2],
                      mass=a.mass, rgba=grey)
        # A ball caster: frictionless (condim 1; priority makes its contact parameters win over
        # the floor's), so it slides and carries load only.
        body.add_geom(name="caster", type=mj.mjtGeom.mjGEOM_SPHERE,
                      pos=[a.caster_x, 0.0, a.caster_radius], size=[a.caster_radius, 0, 0],
                      mass=0.05, condim=1, priority=1, rgba=grey)
        # Each wheel touches the floor through a sphere of its radius: one contact point in the
        # wheel's mid-plane (an ideal thin wheel; a cylinder's two rim contacts scrub when
        # turning). The cylinder is what is drawn.
        axle = _mat_quat(np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]))
        for side, y in (("left", a.wheel_base / 2), ("right", -a.wheel_base / 2)):
            wheel = body.add_body(name=f"wheel_{side}", pos=[0.0, y, a.wheel_radius])
            wheel.add_joint(name=f"wheel_{side}", type=mj.mjtJoint.mjJNT_HINGE, axis=[0, 1, 0],
                            damping=0.001, armature=a.motor_armature)
            wheel.add_geom(name=f"wheel_{side}", type=mj.mjtGeom.mjGEOM_SPHERE,
                           size=[a.wheel_radius, 0.0, 0.0], mass=a.wheel_mass,
                           friction=[a.friction, 0.005, 0.0001], group=3)
            wheel.add_geom(name=f"wheel_{side}_tyre", type=mj.mjtGeom.mjGEOM_CYLINDER, quat=axle,
                           size=[a.wheel_radius, a.wheel_width / 2, 0.0], mass=0.0,
                           contype=0, conaffinity=0, rgba=[0.05, 0.05, 0.05, 1])
            act = self.ms.add_actuator(name=f"wheel_{side}", target=f"wheel_{side}",
                                       trntype=mj.mjtTrn.mjTRN_JOINT)
            act.set_to_velocity(kv=a.motor_gain)
            act.forcelimited = mj.mjtLimited.mjLIMITED_TRUE
            act.forcerange = [-a.motor_torque, a.motor_torque]
        self.rig(body)

    def rig(self, agv) -> None:
        mj, mount, r = self.mj, self.s.agv.camera, self.s.rig
        # The pitch turns the rig about its y axis, which is the robot's: the centre is half
        # the baseline to the mount's right in the robot frame too.
        rig = agv.add_body(name="rig", pos=[mount.x, mount.y - r.baseline / 2, mount.height],
                           quat=_mat_quat(_rot_y(mount.pitch)))
        # The camera bar sits behind the lenses, so no camera sees it.
        rig.add_geom(name="rig_bar", type=mj.mjtGeom.mjGEOM_BOX, pos=[-0.02, 0.0, 0.0],
                     size=[0.015, r.baseline / 2 + 0.02, 0.012], mass=0.1,
                     contype=0, conaffinity=0, rgba=[0.1, 0.1, 0.1, 1])
        focal, principal = camera_intrinsics(self.K, self.size)
        quat = _mat_quat(R_RIG_MJCAM)
        for side, y in (("left", r.baseline / 2), ("right", -r.baseline / 2)):
            cam = rig.add_camera(name=f"cam_{side}", pos=[0.0, y, 0.0], quat=quat)
            cam.resolution = list(self.size)
            cam.sensor_size = [self.size[0] * PIXEL_PITCH_M, self.size[1] * PIXEL_PITCH_M]
            cam.focal_pixel = focal
            cam.principal_pixel = principal

    def calib_target(self) -> None:
        if self.target is None:
            return
        mj, t = self.mj, self.target
        img = board_image((t.cols, t.rows), BOARD_SQUARE_TEXELS, t.border_squares)
        self.texture("chessboard", img)
        mat = self.ms.add_material(name="chessboard")
        mat.textures[mj.mjtTextureRole.mjTEXROLE_RGB] = "chessboard"
        mat.specular = 0.0
        w, h = t.size
        # parked under the floor, out of every view, until a session poses it (a driving
        # episode of a scenario that has a session must not see a board floating ahead)
        body = self.ms.worldbody.add_body(name="calib_target", mocap=True,
                                          pos=[0.0, 0.0, -BOARD_PARKED_DEPTH_M])
        self.mesh_geom(body, "calib_board", board_mesh(w, h, BOARD_THICKNESS_M), "chessboard",
                       contype=0, conaffinity=0)

    def options(self) -> None:
        mj, s = self.mj, self.s
        self.ms.option.timestep = s.world.timestep
        # The wheel servos are stiff; implicit integration of their damping keeps them stable.
        # (Without the motors' armature, wheel inertia / kv was far below the time step and
        # the body ran ahead of its ramp with either integrator: tests/test_agv.py.)
        self.ms.option.integrator = mj.mjtIntegrator.mjINT_IMPLICITFAST
        q = self.ms.visual.quality
        q.shadowsize = s.render.shadow_size if s.render.shadows else 0
        q.offsamples = s.render.multisamples
        g = self.ms.visual.global_
        g.offwidth, g.offheight = self.size

    def compile(self) -> mujoco.MjModel:
        self.options()
        self.world()
        self.lights()
        self.agv()
        self.calib_target()
        model = self.ms.compile()
        extent = float(model.stat.extent)
        model.vis.map.znear = self.s.rig.near / extent
        model.vis.map.zfar = self.s.rig.far / extent
        return model


def scene_calib_target(spec: ScenarioSpec) -> CalibTarget | None:
    """The chessboard of the scenario's calibration session, if it has one."""
    session = spec.calibration_session
    if session is None:
        return None
    return CalibTarget(session.board_cols, session.board_rows, session.square,
                       session.border_squares)


def build_scene(spec: ScenarioSpec, K: np.ndarray | None = None,
                size: tuple[int, int] | None = None) -> Scene:
    """Compile ``spec`` into a MuJoCo model whose cameras render ``size`` (w, h) px images with
    intrinsics ``K`` (3, 3) (default: the rig's resolution and :meth:`RigSpec.camera_matrix`)."""
    size = tuple(size) if size is not None else tuple(spec.rig.resolution)
    K = spec.rig.camera_matrix(*size) if K is None else np.asarray(K, np.float64)
    target = scene_calib_target(spec)
    builder = _Builder(spec, K, size, target)
    model = builder.compile()
    mj = builder.mj

    def ident(kind, name: str) -> int:
        i = mj.mj_name2id(model, kind, name)
        if i < 0:  # pragma: no cover - the builder above names every object
            raise KeyError(name)
        return i

    obj = mj.mjtObj
    agv_body = ident(obj.mjOBJ_BODY, "agv")
    free = ident(obj.mjOBJ_JOINT, "agv_free")
    wheels = [ident(obj.mjOBJ_JOINT, f"wheel_{s}") for s in ("left", "right")]
    body_root = model.body_rootid[model.geom_bodyid]
    agv_geoms = tuple(int(g) for g in np.flatnonzero(body_root == agv_body))
    floor = ident(obj.mjOBJ_GEOM, "floor")
    static = np.flatnonzero((model.geom_bodyid == 0) & (np.arange(model.ngeom) != floor))
    calib_mocap = None
    if target is not None:
        calib_mocap = int(model.body_mocapid[ident(obj.mjOBJ_BODY, "calib_target")])
    moving = []
    for i, ob in enumerate(spec.obstacles):
        if ob.path is not None:
            name = ob.name or f"obstacle_{i}"
            body = ident(obj.mjOBJ_BODY, name)
            z = ob.z + (ob.size[2] if isinstance(ob, BoxObstacle) else ob.height) / 2
            moving.append(MovingBody(i, int(model.body_mocapid[body]),
                                     ident(obj.mjOBJ_GEOM, name), float(z)))
    return Scene(
        spec=spec, model=model, K=K, size=(int(size[0]), int(size[1])),
        cam_left=ident(obj.mjOBJ_CAMERA, "cam_left"),
        cam_right=ident(obj.mjOBJ_CAMERA, "cam_right"),
        agv_body=agv_body,
        free_qpos=int(model.jnt_qposadr[free]), free_qvel=int(model.jnt_dofadr[free]),
        wheel_qpos=(int(model.jnt_qposadr[wheels[0]]), int(model.jnt_qposadr[wheels[1]])),
        wheel_qvel=(int(model.jnt_dofadr[wheels[0]]), int(model.jnt_dofadr[wheels[1]])),
        wheel_actuators=(ident(obj.mjOBJ_ACTUATOR, "wheel_left"),
                         ident(obj.mjOBJ_ACTUATOR, "wheel_right")),
        floor_geom=floor,
        obstacle_geoms=tuple(int(g) for g in static),
        agv_geoms=agv_geoms,
        calib_mocap=calib_mocap,
        calib_target=target,
        moving=tuple(moving),
    )
