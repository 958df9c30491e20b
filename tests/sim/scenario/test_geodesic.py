"""The shortest path SPL is scored against, by the visibility graph (independent of A*):
exact on cases with a closed form, never longer than the planner under test finds."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sim.episodes.metrics import optimal_path
from sim.scenario.footprints import robot_radius, truth_occupancy
from sim.scenario.geodesic import SIDES, inflated_polygon, shortest_length
from sim.scenario.loading import load_scenario
from sim.scenario.schema import ScenarioSpec

ROOM = {"world": {"bounds": [-1.0, 5.0, -3.0, 3.0]}, "start": {"x": 0.0, "y": 0.0},
        "goal": {"x": 4.0, "y": 0.0}}
#: How much longer than the round outline the circumscribed polygon can make a path, relative.
SLACK = 1.0 / math.cos(math.pi / SIDES) - 1.0


def spec_with(*obstacles) -> ScenarioSpec:
    return ScenarioSpec.model_validate({**ROOM, "obstacles": list(obstacles)})


def test_an_empty_room_is_a_straight_line():
    assert shortest_length(spec_with(), (0.0, 0.0), (4.0, 0.0), 0.2) == pytest.approx(4.0)


@given(radius=st.floats(0.05, 0.6), y=st.floats(-0.3, 0.3), r=st.floats(0.1, 0.3))
@settings(max_examples=25, deadline=None)
def test_round_a_cylinder_is_tangent_arc_tangent(radius, y, r):
    """Start and goal 2 m either side of a pillar's centre line: two tangents and an arc."""
    spec = spec_with({"type": "cylinder", "pose": {"x": 2.0, "y": 0.0}, "radius": radius,
                      "height": 0.5})
    rho = radius + r
    start, goal = (0.0, y), (4.0, y)
    d = math.hypot(2.0, y)
    if abs(y) >= rho:  # the straight line clears it
        expected = 4.0
    else:  # the exact path about the round outline (start and goal symmetric about x = 2)
        a = math.atan2(abs(y), 2.0)              # each end's bearing to the centre, off axis
        alpha = math.acos(rho / d)               # tangent point off that bearing
        arc = math.pi - 2 * alpha - 2 * a        # between the two tangent points
        expected = 2 * math.sqrt(d * d - rho * rho) + rho * arc
    length = shortest_length(spec, start, goal, r)
    assert expected - 1e-6 <= length <= expected * (1 + SLACK) + 1e-6


def test_a_wall_across_the_room_leaves_no_path():
    spec = spec_with({"type": "box", "pose": {"x": 2.0, "y": 0.0}, "size": [0.1, 6.0, 0.5]})
    assert shortest_length(spec, (0.0, 0.0), (4.0, 0.0), 0.2) == math.inf


def test_the_polygon_holds_the_round_outline():
    poly = inflated_polygon(("box", 1.0, 2.0, 0.3, 0.5, 0.2), 0.25)
    angles = np.linspace(0, 2 * math.pi, 400)
    corner = np.array([[0.5, 0.2], [-0.5, 0.2], [-0.5, -0.2], [0.5, -0.2]])
    c, s = math.cos(0.3), math.sin(0.3)
    outline = ((corner @ np.array([[c, s], [-s, c]]))[:, None, :] + 0.25 * np.stack(
        [np.cos(angles), np.sin(angles)], -1)[None]).reshape(-1, 2) + np.array([1.0, 2.0])
    edges = np.roll(poly, -1, axis=0) - poly
    normals = np.column_stack([edges[:, 1], -edges[:, 0]])
    inside = outline - poly[:, None, :]
    assert np.all(np.einsum("kj,knj->kn", normals, inside) <= 1e-9)


@pytest.mark.parametrize("scenario", ["box-1m-v0", "box-2m-v0", "cluttered-room-v0",
                                      "gen-office-v0:0"])
def test_the_planner_under_test_never_beats_it(scenario):
    """A* on the inflated grid (what the stack plans with) can only be as short or longer."""
    spec = load_scenario(scenario)
    r = robot_radius(spec.agv)
    start, goal = (spec.start.x, spec.start.y), (spec.goal.x, spec.goal.y)
    geodesic = shortest_length(spec, start, goal, r)
    occupied, grid = truth_occupancy(spec, 0.05)
    xy = optimal_path(occupied, grid, np.array(start), np.array(goal), r)
    astar = float(np.sum(np.hypot(*np.diff(xy, axis=0).T)))
    assert math.hypot(goal[0] - start[0], goal[1] - start[1]) <= geodesic <= astar + 1e-9
