"""The room generator and its registered families: determinism, valid layouts (no overlaps, the
start and the goal free, a path on the true map inflated by the robot's radius, checked with
the episode scorer's visibility graph, not the generator's own flood fill), impossible requests
refused."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planning.costmap import inflate
from sim.scenario.footprints import (
    footprint_distance,
    footprints,
    obstacle_footprint,
    obstacle_xy,
    rasterize,
    robot_radius,
    truth_occupancy,
    wall_footprints,
)
from sim.scenario.generator import RoomConfig, generate_room
from sim.scenario.geodesic import shortest_length
from sim.scenario.loading import load_scenario
from sim.scenario.registry import entries
from stereo.errors import ConfigError

FAMILIES = [e.id for e in entries("generated")]


def test_the_families_are_registered():
    assert set(FAMILIES) == {"gen-room-v0", "gen-corridor-v0", "gen-office-v0", "gen-room-v1",
                             "gen-corridor-v1", "gen-office-v1", "gen-moving-v0", "gen-moving-v1",
                             "gen-moving-v2", "gen-moving-v3", "gen-moving-v4", "gen-moving-v5",
                             "gen-moving-v6", "gen-moving-v7"}


@pytest.mark.parametrize("family", ["gen-room", "gen-corridor", "gen-office"])
def test_a_static_v1_is_v0_checking_its_sweep_and_remembering_what_is_beside_it(family):
    for i in range(3):
        v0, v1 = load_scenario(f"{family}-v0:{i}"), load_scenario(f"{family}-v1:{i}")
        assert v0.obstacles == v1.obstacles and v0.start == v1.start and v0.goal == v1.goal
        assert v0.rig == v1.rig and v0.world == v1.world
        n0, n1 = v0.agent.navigator, v1.agent.navigator
        assert n0.sweep_horizon == 0 < n1.sweep_horizon
        assert n0.occupancy.near_memory == 0 < n1.occupancy.near_memory
        occupancy = n0.occupancy.model_copy(update={"near_memory": n1.occupancy.near_memory})
        assert n0.model_copy(update={"sweep_horizon": n1.sweep_horizon,
                                     "occupancy": occupancy}) == n1


def test_gen_moving_v1_is_v0s_rooms_with_the_mover_tracker_on():
    for i in range(3):
        v0, v1 = load_scenario(f"gen-moving-v0:{i}"), load_scenario(f"gen-moving-v1:{i}")
        assert v0.obstacles == v1.obstacles and v0.start == v1.start and v0.goal == v1.goal
        assert not v0.agent.navigator.movers.enabled and v1.agent.navigator.movers.enabled


def test_gen_moving_v2_is_v1_remembering_movers_farther_and_longer_and_checking_its_sweep():
    for i in range(3):
        v1, v2 = load_scenario(f"gen-moving-v1:{i}"), load_scenario(f"gen-moving-v2:{i}")
        assert v1.obstacles == v2.obstacles and v1.start == v2.start and v1.goal == v2.goal
        n1, n2 = v1.agent.navigator, v2.agent.navigator
        m1, m2 = n1.movers, n2.movers
        assert m2.enabled and m2.max_range > m1.max_range and m2.memory > m1.memory
        assert m1.spread == 0 < m2.spread and n1.sweep_horizon == 0 < n2.sweep_horizon
        assert n1.model_copy(update={"sweep_horizon": n2.sweep_horizon, "movers": m1.model_copy(
            update={k: getattr(m2, k) for k in ("max_range", "memory", "spread")})}) == n2


def test_gen_moving_v3_is_v2_through_a_wide_angle_pair_that_evades_movers():
    for i in range(3):
        v2, v3 = load_scenario(f"gen-moving-v2:{i}"), load_scenario(f"gen-moving-v3:{i}")
        assert v2.obstacles == v3.obstacles and v2.start == v3.start and v2.goal == v3.goal
        fov = [2 * math.degrees(math.atan2(s.rig.resolution[0] / 2, s.rig.camera_matrix()[0, 0]))
               for s in (v2, v3)]
        assert fov == pytest.approx([60.0, 102.0], abs=0.05)
        assert v3.rig.baseline == v2.rig.baseline and v3.rig.resolution == (640, 360)
        n2, n3 = v2.agent.navigator, v3.agent.navigator
        assert n2.movers.evade == 0 < n3.movers.evade
        assert n2.model_copy(update={"movers": n2.movers.model_copy(
            update={"evade": n3.movers.evade})}) == n3


@pytest.mark.parametrize("family", FAMILIES)
def test_a_member_is_the_same_every_time_and_members_differ(family):
    a, b = load_scenario(f"{family}:5"), load_scenario(f"{family}:5")
    assert a.model_dump() == b.model_dump()
    assert a.name == f"{family}:5" and a.seed == 5
    c = load_scenario(f"{family}:6")
    assert c.obstacles != a.obstacles and c.world.bounds != a.world.bounds


def _group(name: str) -> str:
    """Parts of one object share the name before '_' (a table's top and legs); partitions
    join the walls they abut."""
    return "walls" if name.startswith("partition") else name.split("_")[0]


@settings(max_examples=12)
@given(seed=st.integers(0, 10**6), family=st.sampled_from(FAMILIES))
def test_every_member_is_a_valid_solvable_room(seed, family):
    spec = load_scenario(f"{family}:{seed}")
    r = robot_radius(spec.agv)
    occ, grid = truth_occupancy(spec, 0.05)
    start, goal = np.array([spec.start.x, spec.start.y]), np.array([spec.goal.x, spec.goal.y])
    # objects do not overlap each other or the walls (cells at 2 cm: shared cells = overlap)
    fine = grid.__class__.covering(grid.extent[:2], grid.extent[2:], 0.02)
    top = spec.agv.camera.height
    groups: dict[str, list] = {"walls": wall_footprints(spec)}
    for ob in spec.obstacles:
        if ob.path is None and ob.z < top:
            groups.setdefault(_group(ob.name), []).append(obstacle_footprint(ob))
    layers = [rasterize(fps, fine) for fps in groups.values()]
    assert np.sum(layers, axis=0).max() <= 1
    # the start and the goal are free on the true map inflated by the robot's radius
    blocked = inflate(occ, grid, r)
    for p in (start, goal):
        assert not blocked[tuple(grid.world_to_cell(p))]
    # a path exists (the episode scorer's visibility graph)
    assert np.isfinite(shortest_length(spec, start, goal, r))
    # moving obstacles never come near the start or the goal
    for t in np.arange(0.0, 60.0, 0.25):
        for fp in footprints(spec, t=float(t), static=False):
            assert float(footprint_distance(fp, start)) > r
            assert float(footprint_distance(fp, goal)) > r


@pytest.mark.parametrize("old, new, section, settings", [
    ("gen-moving-v3", "gen-moving-v4", "occupancy", {"near_memory": 0.5}),  # too near to measure
    ("gen-moving-v5", "gen-moving-v6", "movers", {"evade_turn": 1.5708}),  # turn, then drive
    ("gen-moving-v6", "gen-moving-v7", "movers",  # tracks that look like something walking
     {"min_cells": 8, "min_fresh_share": 0.1}),
])
def test_a_gen_moving_version_is_the_last_with_its_settings_changed(old, new, section, settings):
    for i in range(3):
        a, b = load_scenario(f"{old}:{i}"), load_scenario(f"{new}:{i}")
        assert a.obstacles == b.obstacles and a.rig == b.rig
        na, nb = a.agent.navigator, b.agent.navigator
        was = getattr(na, section)
        assert all(getattr(was, k) != v for k, v in settings.items())
        changed = was.model_copy(update=settings)
        assert na.model_copy(update={section: changed}) == nb


def test_gen_moving_v5_is_v4_with_a_safety_layer_that_sees_nearer_than_the_map():
    for i in range(3):
        v4, v5 = load_scenario(f"gen-moving-v4:{i}"), load_scenario(f"gen-moving-v5:{i}")
        assert v4.obstacles == v5.obstacles and v4.rig == v5.rig
        n4, n5 = v4.agent.navigator, v5.agent.navigator
        assert n4.safety.min_depth is None and n5.safety.min_depth < n5.occupancy.min_depth
        assert n4.model_copy(update={"safety": n5.safety}) == n5


def test_the_families_have_what_they_promise():
    rooms = [load_scenario(f"{f}:{i}") for f in FAMILIES for i in range(6)]
    by = {f: [s for s in rooms if s.name.startswith(f)] for f in FAMILIES}
    names = {f: {o.name.split("_")[0].rstrip("0123456789ab") for s in ss for o in s.obstacles}
             for f, ss in by.items()}
    assert {"partition"} <= names["gen-corridor-v0"] and {"partition"} <= names["gen-office-v0"]
    assert {"table", "bench", "panel"} <= names["gen-office-v0"]
    moving = {f for f in FAMILIES if f.startswith("gen-moving-")}
    assert all(any(o.path is not None for o in s.obstacles) for f in moving for s in by[f])
    assert not any(o.path is not None for f in FAMILIES if f not in moving
                   for s in by[f] for o in s.obstacles)
    # a table top lies above the camera (the robot drives under it), its legs are thin
    table = next(o for s in by["gen-office-v0"] for o in s.obstacles if o.name.endswith("_top")
                 and o.name.startswith("table"))
    assert table.z > by["gen-office-v0"][0].agv.camera.height


def test_the_direct_route_is_blocked_in_cluttered_rooms():
    """Not trivially easy: the straight line from start to goal crosses the inflated true map
    (measured over 40 members: 40/40 rooms, 39/40 offices)."""
    blocked = []
    for i in range(10):
        spec = load_scenario(f"gen-room-v0:{i}")
        occ, grid = truth_occupancy(spec, 0.05)
        inflated = inflate(occ, grid, robot_radius(spec.agv))
        t = np.linspace(0.0, 1.0, 400)[:, None]
        xy = (1 - t) * [spec.start.x, spec.start.y] + t * [spec.goal.x, spec.goal.y]
        rc = grid.world_to_cell(xy)
        blocked.append(inflated[rc[:, 0], rc[:, 1]].any())
    assert np.mean(blocked) >= 0.9


def test_an_impossible_density_names_the_field():
    with pytest.raises(ConfigError, match=r"^f.yaml: generate.density: cannot place \d+ "
                                          r"obstacles .* without overlaps"):
        generate_room(RoomConfig(density=(20.0, 20.0)), 0, 0.23, source="f.yaml")


def test_a_density_that_leaves_no_path_names_the_field():
    # big boxes only, dense enough to wall the room off but not to overlap
    config = RoomConfig(length=(4.0, 4.0), width=(1.5, 1.5), density=(1.5, 1.5),
                        mix={"pillar": 1.0}, on_route=1.0, tries=5)
    with pytest.raises(ConfigError, match=r"generate.density: (no layout|cannot place)"):
        generate_room(config, 0, 0.23, source="f.yaml")


@pytest.mark.parametrize(("ref", "message"), [
    ("gen-room-v0:x", r"member index after gen-room-v0: must be a whole number >= 0"),
    ("gen-room-v0:-1", r"must be a whole number >= 0, got '-1'"),
    ("box-2m-v0:3", r"box-2m-v0 is a single scenario, not a family"),
    ("gen-rooom-v0:3", r"not a registered scenario family; did you mean gen-room-v0"),
])
def test_bad_member_ids_say_why(ref, message):
    with pytest.raises(ConfigError, match=message):
        load_scenario(ref)


def test_obstacle_xy_follows_the_script():
    spec = load_scenario("gen-moving-v0:0")
    ob = next(o for o in spec.obstacles if o.path is not None)
    pts = np.vstack([[ob.pose.x, ob.pose.y], ob.path.waypoints])
    legs = np.hypot(*np.diff(pts, axis=0).T)
    # pingpong: at the first waypoint after legs[0]/speed, at the second after both legs, then
    # back at the first, then at the pose again (one period = twice the polyline)
    times = np.cumsum([legs[0], legs[1], legs[1], legs[0]]) / ob.path.speed
    expect = [pts[1], pts[2], pts[1], pts[0]]
    np.testing.assert_allclose(obstacle_xy(ob, times), expect, atol=1e-9)
    period = 2 * legs.sum() / ob.path.speed
    np.testing.assert_allclose(obstacle_xy(ob, 0.3 + period), obstacle_xy(ob, 0.3), atol=1e-9)
    on_lane = legs[0] / ob.path.speed + np.linspace(0.1, 0.6, 6)  # mid-way along the long leg
    speed = np.hypot(*np.diff(obstacle_xy(ob, on_lane), axis=0).T) / 0.1
    np.testing.assert_allclose(speed, ob.path.speed, rtol=1e-6)
