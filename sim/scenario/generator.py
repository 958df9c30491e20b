"""Seeded room generator: a scenario file's ``generate:`` section turns into a world.

A file with ``generate:`` (a :class:`RoomConfig`) is a scenario *family*: its ``seed`` picks the
member. :func:`generate_room` is a pure function of (config, seed, robot radius): the same
inputs give the same scenario data, bit for bit (``numpy.random.default_rng(seed)`` drives every
draw, in a fixed order). It returns the ``world``, ``walls``, ``floor``, ``obstacles``, ``start``
and ``goal`` sections; the file's own keys are merged over them (:mod:`sim.scenario.loading`).
Registered families and member ids (``gen-room-v0:17``): :mod:`sim.scenario.registry`.

The room is ``length`` x ``width`` m (x from 0 to length, y centred on 0); the robot starts
near x = 0 facing +x and its goal lies near the far wall. Inside:

- ``partitions`` interior walls across the room, each with one door ``door_width`` wide
  (corridors and doors: a narrow room with partitions is a corridor of rooms);
- clutter, ``density`` objects per m² of floor, of the kinds in ``mix``: ``box`` (textured
  crates), ``pillar`` (thin cylinders), ``table`` (a top above the stereo map's obstacle band
  standing on four thin legs: the robot drives under it, between the legs), ``bench`` (a low
  top the robot cannot pass under, on legs), ``panel`` (a thin, weakly textured board);
  ``on_route`` of them are placed within :data:`ON_ROUTE_M` of the straight line from start
  to goal, so the direct route is usually blocked;
- ``moving`` people (cylinders of 0.25 m radius, 1.7 m tall) or carts walking back and forth
  across the room between the start and the goal (:class:`~sim.scenario.schema.ObstaclePath`),
  at ``moving_speed`` m/s, in lanes kept clear of static clutter;
- textures drawn from the procedural set (:mod:`sim.world.textures`: noise, bricks)
  with tiles far larger than the matcher's search range.

Solvability: every layout is checked on the true map (:func:`sim.scenario.footprints.
footprints`: walls and static obstacles) with footprints grown by the robot's radius plus
:data:`SLACK_M`; a layout whose start cannot reach its goal through free cells (4-connected,
which is what 8-connected A* without corner cutting can reach) is drawn again, up to ``tries``
layouts. :data:`OVERLAP_LAYOUTS` layouts in which some object found no free spot (``tries``
attempts each), or ``tries`` layouts that never leave a path, are a
:class:`~stereo.errors.ConfigError` naming ``generate.density``: the density asked for is
impossible.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, model_validator

from sim.scenario.footprints import Footprint, footprints, map_grid, rasterize
from sim.scenario.schema import ScenarioSpec
from stereo.config import Config
from stereo.errors import ConfigError

#: The clutter kinds.
KINDS = ("box", "pillar", "table", "bench", "panel")
#: Grown footprints: the robot's radius plus this margin must fit through every gap used.
SLACK_M = 0.05
#: Free ground kept around the start and the goal, beyond the robot's radius, m.
KEEP_OUT_M = 0.4
#: Half width of the band along the start-goal line where ``on_route`` objects go, m.
ON_ROUTE_M = 0.35
#: Layouts in which some object found no free spot before the density counts as impossible.
OVERLAP_LAYOUTS = 5
#: Free ground kept on both sides of a door, beyond the robot's radius, m.
DOOR_KEEP_OUT_M = 0.15
#: Gap between placed objects' bounding discs, m.
GAP_M = 0.05
#: Distance of the start and the goal from the end walls, m.
END_MARGIN_M = 0.6
#: Resolution of the solvability check, m.
CHECK_RESOLUTION_M = 0.05
#: Procedural texture kinds and their feature sizes (m) drawn from (no checker: its period is a
#: second exact match for the matcher).
TEXTURES = {"noise": (0.008, 0.02), "bricks": (0.05, 0.09)}
#: Every generated texture covers this many metres before it repeats (the walls' and the
#: floor's: ``texture_tile``).
TEXTURE_TILE_M = 4.0
#: Height of interior walls and of people, m.
PARTITION_HEIGHT_M = 1.2
PERSON = (0.25, 1.7)  # radius, height

NonNegative = Annotated[float, Field(ge=0)]
Range = tuple[NonNegative, NonNegative]
Count = tuple[Annotated[int, Field(ge=0, le=8)], Annotated[int, Field(ge=0, le=8)]]


class RoomConfig(Config):
    """The ``generate:`` section of a scenario family (see the module docstring). Ranges are
    ``[low, high]``: each member draws its value uniformly (counts: integers, both ends in).

    length, width: the room's interior, m; density: static objects per m² of floor; mix: weight
    of each kind of object (:data:`KINDS`); partitions: interior walls across the room, each
    with a door of door_width m; moving: people and carts on scripted paths, moving_speed m/s;
    on_route: share of the clutter placed within ON_ROUTE_M of the start-goal line; tries: placement
    attempts per object, and layouts drawn before giving up; texture_tile: m the walls' and the
    floor's textures cover before they repeat (a repeat within the matcher's search is a second
    exact match: f·tile/Z must exceed the disparities searched at the farthest Z).
    """

    length: Range = (5.0, 8.0)
    width: Range = (4.0, 6.0)
    density: Range = (0.08, 0.2)
    mix: dict[Literal[KINDS], NonNegative] = Field(
        default_factory=lambda: {"box": 1.0, "pillar": 1.0, "table": 1.0})
    partitions: Count = (0, 0)
    door_width: Range = (0.8, 1.0)
    moving: Count = (0, 0)
    moving_speed: Range = (0.2, 0.4)
    on_route: Annotated[float, Field(ge=0, le=1)] = 0.4
    tries: Annotated[int, Field(ge=1, le=1000)] = 60
    texture_tile: Annotated[float, Field(gt=0)] = TEXTURE_TILE_M

    @model_validator(mode="after")
    def _ranges(self) -> RoomConfig:
        for name in ("length", "width", "density", "partitions", "door_width", "moving",
                     "moving_speed"):
            low, high = getattr(self, name)
            if low > high:
                raise ValueError(f"{name}: low {low} exceeds high {high}")
        if self.length[0] < 2 * END_MARGIN_M + 1.5:
            raise ValueError(f"length: a room shorter than {2 * END_MARGIN_M + 1.5:g} m leaves "
                             f"no room between start and goal (got {self.length[0]:g})")
        if self.width[0] < 1.2:
            raise ValueError(f"width: at least 1.2 m (got {self.width[0]:g})")
        if self.door_width[0] < 0.5:
            raise ValueError(f"door_width: at least 0.5 m (got {self.door_width[0]:g})")
        if self.moving_speed[0] <= 0:
            raise ValueError("moving_speed: must be > 0")
        if self.density[1] > 0 and not any(self.mix.values()):
            raise ValueError("mix: every weight is 0, yet density asks for objects")
        return self


def _texture(rng: np.random.Generator, kind: str | None = None,
             contrast: tuple[float, float] = (0.4, 0.8),
             tile: float = TEXTURE_TILE_M) -> dict[str, Any]:
    kind = kind or list(TEXTURES)[int(rng.integers(len(TEXTURES)))]
    lo, hi = TEXTURES[kind]
    return {"kind": kind, "scale": float(rng.uniform(lo, hi)),
            "contrast": float(rng.uniform(*contrast)), "tile": tile}


def _colour(rng: np.random.Generator) -> list[float]:
    return [float(v) for v in rng.uniform(0.25, 0.8, 3)]


def _uniform(rng: np.random.Generator, r: tuple[float, float]) -> float:
    return float(rng.uniform(r[0], r[1]))


def _count(rng: np.random.Generator, r: tuple[int, int]) -> int:
    return int(rng.integers(r[0], r[1] + 1))


def _box(name: str, x: float, y: float, yaw: float, size, rng, *, z: float = 0.0,
         texture: dict | None = None, colour=None) -> dict[str, Any]:
    return {"type": "box", "name": name, "pose": {"x": x, "y": y, "yaw": yaw}, "z": z,
            "size": [float(s) for s in size], "colour": colour or _colour(rng),
            "texture": texture or _texture(rng)}


def _cylinder(name: str, x: float, y: float, radius: float, height: float, rng, *,
              colour=None) -> dict[str, Any]:
    return {"type": "cylinder", "name": name, "pose": {"x": x, "y": y}, "radius": radius,
            "height": height, "colour": colour or _colour(rng), "texture": _texture(rng)}


def _object(kind: str, name: str, x: float, y: float, rng) -> tuple[list[dict], float]:
    """The obstacle entries of one object of ``kind`` centred at (x, y), and the radius of its
    bounding disc, m."""
    yaw = float(rng.uniform(-math.pi, math.pi))
    if kind == "box":
        size = (rng.uniform(0.3, 0.7), rng.uniform(0.3, 0.7), rng.uniform(0.4, 1.0))
        return [_box(name, x, y, yaw, size, rng)], math.hypot(size[0], size[1]) / 2
    if kind == "pillar":
        r = float(rng.uniform(0.06, 0.18))
        return [_cylinder(name, x, y, r, float(rng.uniform(0.8, 1.5)), rng)], r
    if kind == "panel":
        size = (0.04, rng.uniform(0.6, 1.2), rng.uniform(0.7, 1.2))
        tex = _texture(rng, "noise", contrast=(0.15, 0.3))
        return [_box(name, x, y, yaw, size, rng, texture=tex)], size[1] / 2
    # table: a top above the stereo map's band (0.5 m), the robot fits under; bench: a low top
    if kind == "table":
        lx, ly, top_z, leg_r = rng.uniform(0.8, 1.4), rng.uniform(0.6, 0.9), \
            rng.uniform(0.6, 0.75), 0.025
    else:
        lx, ly, top_z, leg_r = rng.uniform(0.8, 1.2), rng.uniform(0.35, 0.5), \
            rng.uniform(0.12, 0.2), 0.02
    colour = _colour(rng)
    parts = [_box(f"{name}_top", x, y, yaw, (lx, ly, 0.04), rng, z=float(top_z),
                  colour=colour)]
    c, s = math.cos(yaw), math.sin(yaw)
    for k, (u, v) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
        du, dv = u * (lx / 2 - 0.06), v * (ly / 2 - 0.06)
        parts.append(_cylinder(f"{name}_leg{k}", x + du * c - dv * s, y + du * s + dv * c,
                               leg_r, float(top_z), rng, colour=colour))
    return parts, math.hypot(lx, ly) / 2


def _grown(fp: Footprint, margin: float) -> Footprint:
    if fp[0] == "box":
        return (*fp[:4], fp[4] + margin, fp[5] + margin)
    return (*fp[:3], fp[3] + margin)


def _reachable(free: np.ndarray, start: tuple[int, int]) -> np.ndarray:
    """Cells 4-connected to ``start`` through ``free`` cells ((rows, cols) bool)."""
    reach = np.zeros_like(free)
    if not free[start]:
        return reach
    reach[start] = True
    while True:
        grown = reach.copy()
        grown[1:] |= reach[:-1]
        grown[:-1] |= reach[1:]
        grown[:, 1:] |= reach[:, :-1]
        grown[:, :-1] |= reach[:, 1:]
        grown &= free
        if np.array_equal(grown, reach):
            return reach
        reach = grown


def has_path(spec: ScenarioSpec, robot_radius: float, slack: float = SLACK_M) -> bool:
    """Whether the robot (a disc of ``robot_radius`` + ``slack``) can get from the start to the
    goal among the walls and static obstacles (moving ones are left out)."""
    grid = map_grid(spec, CHECK_RESOLUTION_M)
    blocked = rasterize([_grown(fp, robot_radius + slack) for fp in footprints(spec)], grid)
    cells = [tuple(int(v) for v in grid.world_to_cell(np.array([p.x, p.y])))
             for p in (spec.start, spec.goal)]
    return bool(_reachable(~blocked, cells[0])[cells[1]])


def generate_room(config: RoomConfig, seed: int, robot_radius: float, *,
                  source: str = "generate") -> dict[str, Any]:
    """The generated sections of member ``seed`` of the family ``config`` (JSON-like data for
    :class:`~sim.scenario.schema.ScenarioSpec`); see the module docstring. source: the file,
    for errors."""
    rng = np.random.default_rng([int(seed), 104729])
    length, width = _uniform(rng, config.length), _uniform(rng, config.width)
    x0, x1, y0, y1 = 0.0, length, -width / 2, width / 2
    room: dict[str, Any] = {
        "world": {"bounds": [x0, x1, y0, y1]},
        "walls": {"height": PARTITION_HEIGHT_M, "colour": _colour(rng),
                  "texture": _texture(rng, "bricks", tile=config.texture_tile)},
        "floor": {"colour": _colour(rng), "texture": _texture(rng, "noise",
                                                             tile=config.texture_tile)},
    }
    side = max(width / 2 - END_MARGIN_M, 0.0) / 2
    start = (END_MARGIN_M, _uniform(rng, (-side, side)))
    goal = (length - END_MARGIN_M, _uniform(rng, (-side, side)))
    room["start"] = {"x": start[0], "y": start[1],
                     "yaw": math.atan2(goal[1] - start[1], goal[0] - start[0])}
    room["goal"] = {"x": goal[0], "y": goal[1]}
    keep = robot_radius + KEEP_OUT_M
    base = {**room, "obstacles": []}

    # partitions with doors, evenly spaced between start and goal
    n_part = _count(rng, config.partitions)
    fixed: list[dict] = []
    discs: list[tuple[float, float, float]] = [(*start, keep), (*goal, keep)]
    walls_x: list[float] = []
    span = goal[0] - start[0] - 2 * keep
    if n_part and span / n_part < 2 * keep:
        raise ConfigError(f"{source}: generate.partitions: {n_part} partitions do not fit "
                          f"between start and goal in a {length:.2f} m long room")
    for k in range(n_part):
        xp = start[0] + keep + span * (k + 0.5) / n_part
        door = _uniform(rng, config.door_width)
        door = min(door, width - 0.2)
        yd = _uniform(rng, (y0 + door / 2 + 0.1, y1 - door / 2 - 0.1))
        tex, colour = room["walls"]["texture"], room["walls"]["colour"]
        for part, (lo, hi) in (("a", (y0, yd - door / 2)), ("b", (yd + door / 2, y1))):
            if hi - lo > 1e-3:
                fixed.append(_box(f"partition{k}{part}", xp, (lo + hi) / 2, 0.0,
                                  (0.1, hi - lo, PARTITION_HEIGHT_M), rng, texture=tex,
                                  colour=colour))
        walls_x.append(xp)
        door_keep = robot_radius + DOOR_KEEP_OUT_M
        discs += [(xp - 0.05 - door_keep, yd, door_keep), (xp + 0.05 + door_keep, yd, door_keep)]

    # moving people and carts: lanes across the room, between start and goal, off partitions
    moving: list[dict] = []
    lanes: list[tuple[float, float]] = []  # (x, half width) of each lane
    for k in range(_count(rng, config.moving)):
        person = bool(rng.random() < 0.6)
        r = PERSON[0] if person else float(rng.uniform(0.2, 0.3))
        half = r + GAP_M
        for _ in range(config.tries):
            xm = _uniform(rng, (start[0] + keep + half + 0.5, goal[0] - keep - half - 0.5))
            if all(abs(xm - xp) > half + 0.3 for xp in walls_x) and \
                    all(abs(xm - xl) > half + hl + 0.3 for xl, hl in lanes):
                break
        else:
            raise ConfigError(f"{source}: generate.moving: no lane for moving obstacle {k} "
                              f"after {config.tries} tries in a {length:.2f} m long room")
        lanes.append((xm, half))
        ends = (y0 + r + 0.05, y1 - r - 0.05)
        if rng.random() < 0.5:
            ends = ends[::-1]
        speed = _uniform(rng, config.moving_speed)
        phase = float(rng.uniform(ends[0], ends[1])) if ends[0] < ends[1] else \
            float(rng.uniform(ends[1], ends[0]))
        path = {"waypoints": [[xm, ends[1]], [xm, ends[0]]], "speed": speed, "mode": "pingpong"}
        if person:
            ob = _cylinder(f"person{k}", xm, phase, r, PERSON[1], rng)
        else:
            ob = _box(f"cart{k}", xm, phase, 0.0, (2 * r / math.sqrt(2),) * 2 + (0.8,), rng)
        moving.append({**ob, "path": path})

    # clutter
    area = length * width
    density = _uniform(rng, config.density)
    n = round(density * area)
    kinds = [k for k in KINDS if config.mix.get(k, 0.0) > 0]
    weights = np.array([config.mix[k] for k in kinds], np.float64)
    weights = weights / weights.sum() if len(kinds) else weights
    overlaps = 0
    for _layout in range(config.tries):
        obstacles, placed = list(fixed), list(discs)
        for i in range(n):
            kind = kinds[int(rng.choice(len(kinds), p=weights))]
            near_route = bool(rng.random() < config.on_route)
            for _ in range(config.tries):
                if near_route:
                    a = rng.uniform(0.15, 0.85)
                    x = start[0] + a * (goal[0] - start[0])
                    y = start[1] + a * (goal[1] - start[1]) + rng.uniform(-ON_ROUTE_M, ON_ROUTE_M)
                else:
                    x, y = rng.uniform(x0 + 0.2, x1 - 0.2), rng.uniform(y0 + 0.2, y1 - 0.2)
                parts, r = _object(kind, f"{kind}{i}", float(x), float(y), rng)
                g = r + GAP_M
                inside = x0 + g < x < x1 - g and y0 + g < y < y1 - g
                if inside and all(math.hypot(x - px, y - py) > r + pr + GAP_M
                                  for px, py, pr in placed) \
                        and all(abs(x - xp) > r + 0.05 + GAP_M for xp in walls_x) \
                        and all(abs(x - xl) > r + hl for xl, hl in lanes):
                    break
            else:
                break
            obstacles += parts
            placed.append((float(x), float(y), r))
        else:
            data = {**base, "obstacles": obstacles + moving}
            if has_path(ScenarioSpec.model_validate(data), robot_radius):
                return data
            continue
        overlaps += 1
        if overlaps >= OVERLAP_LAYOUTS:
            raise ConfigError(
                f"{source}: generate.density: cannot place {n} obstacles ({density:.3g} per "
                f"m²) in a {length:.2f} x {width:.2f} m room without overlaps ({overlaps} "
                f"layouts, {config.tries} tries per object); lower the density")
    raise ConfigError(f"{source}: generate.density: no layout of {n} obstacles ({density:.3g} "
                      f"per m²) in a {length:.2f} x {width:.2f} m room leaves the robot a path "
                      f"from start to goal ({config.tries} layouts tried); lower the density")
