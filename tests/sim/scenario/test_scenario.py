"""Scenario files: schema errors that name file/field/value, extends, variants, the registry."""

import math

import numpy as np
import pytest

from sim.scenario.loading import (
    deep_merge,
    list_scenarios,
    load_scenario,
    load_scenario_file,
    sample_variant,
)
from sim.scenario.registry import SCENARIOS_DIR
from sim.scenario.schema import ScenarioSpec
from stereo.config import parse_config
from stereo.errors import ConfigError


def write(path, text):
    path.write_text(text)
    return path


def test_empty_file_is_a_valid_scenario_with_defaults(tmp_path):
    spec = load_scenario_file(write(tmp_path / "room.yaml", ""))
    assert spec.name == "room"
    assert spec.rig.baseline == 0.06 and spec.rig.resolution == (640, 480)
    assert spec.render.shadows is False and spec.render.multisamples == 0
    K = spec.rig.camera_matrix()
    assert K[0, 0] == pytest.approx(320 / math.tan(math.radians(30)))
    assert (K[0, 2], K[1, 2]) == (319.5, 239.5)


def test_typo_and_wrong_type_name_file_field_and_value(tmp_path):
    p = write(tmp_path / "bad.yaml",
              "rig:\n  baselin: 0.06\n  resolution: [640, wide]\nobstacles:\n"
              "  - {type: box, pose: {x: 1}, size: [1, 1, -2]}\n")
    with pytest.raises(ConfigError) as err:
        load_scenario_file(p)
    msg = str(err.value)
    assert str(p) in msg
    assert "rig.baselin: unknown field" in msg
    assert "rig.resolution.1" in msg and "'wide'" in msg
    assert "obstacles.0.box.size.2" in msg and "-2" in msg


def test_unknown_obstacle_type_is_reported(tmp_path):
    p = write(tmp_path / "o.yaml", "obstacles:\n  - {type: cone, pose: {x: 1}}\n")
    with pytest.raises(ConfigError, match=r"obstacles\.0.*cone"):
        load_scenario_file(p)


def test_focal_and_fovy_are_exclusive_and_scale_with_size():
    with pytest.raises(ConfigError, match="focal or fovy"):
        parse_config(ScenarioSpec, {"rig": {"focal": 500, "fovy": 1.0}}, "x.yaml")
    rig = parse_config(ScenarioSpec, {"rig": {"focal": 500, "principal": [300, 200]}}).rig
    K = rig.camera_matrix(320, 240)
    np.testing.assert_allclose(K, [[250, 0, 149.75], [0, 250, 99.75], [0, 0, 1]])
    wide = rig.camera_matrix(320, 200)  # another aspect: pixels stay square
    assert wide[0, 0] == wide[1, 1] == 250 and wide[1, 2] == pytest.approx(200.5 * 200 / 480 - 0.5)
    fovy = parse_config(ScenarioSpec, {"rig": {"fovy": math.pi / 2}}).rig
    assert fovy.camera_matrix()[1, 1] == pytest.approx(240.0)


def test_extends_deep_merges_and_reports_the_chain(tmp_path):
    write(tmp_path / "base.yaml", "name: base\nrig: {baseline: 0.1, resolution: [320, 240]}\n"
          "seed: 4\n"
          "obstacles: [{type: box, pose: {x: 1}, size: [1, 1, 1]}]\n")
    write(tmp_path / "mid.yaml", "extends: base.yaml\nrig: {baseline: 0.2}\nobstacles: []\n")
    child = write(tmp_path / "child.yaml", "extends: mid.yaml\nseed: 9\n")
    spec = load_scenario_file(child)
    assert spec.rig.baseline == 0.2 and spec.rig.resolution == (320, 240)  # merged mapping
    assert spec.obstacles == [] and spec.seed == 9  # list replaced, scalar replaced
    assert spec.name == "child"
    bad = write(tmp_path / "bad.yaml", "extends: mid.yaml\nrig: {baseline: -1}\n")
    with pytest.raises(ConfigError) as err:
        load_scenario_file(bad)
    assert "bad.yaml" in str(err.value) and "extends" in str(err.value)
    assert "rig.baseline" in str(err.value)


def test_extends_cycle_and_missing_base(tmp_path):
    write(tmp_path / "a.yaml", "extends: b.yaml\n")
    write(tmp_path / "b.yaml", "extends: a.yaml\n")
    with pytest.raises(ConfigError, match="cycle"):
        load_scenario_file(tmp_path / "a.yaml")
    write(tmp_path / "c.yaml", "extends: nope.yaml\n")
    with pytest.raises(ConfigError, match=r"nope\.yaml"):
        load_scenario_file(tmp_path / "c.yaml")


def test_deep_merge_does_not_alias_its_inputs():
    base = {"a": {"b": [1, 2]}, "c": 1}
    out = deep_merge(base, {"a": {"d": 3}})
    out["a"]["b"].append(3)
    assert out == {"a": {"b": [1, 2, 3], "d": 3}, "c": 1} and base["a"]["b"] == [1, 2]


VARIANT_FILE = """
obstacles: [{type: box, pose: {x: 2, y: 0}, size: [0.4, 0.4, 0.4]}]
variants:
  obstacles.0.pose.y: [-0.5, 0.5]
  rig.resolution.0: [300, 310]
  floor.texture.kind: {choices: [noise, checker, bricks]}
"""


def test_variants_sample_within_ranges_reproducibly(tmp_path):
    spec = load_scenario_file(write(tmp_path / "v.yaml", VARIANT_FILE))
    draws = [sample_variant(spec, s) for s in range(30)]
    ys = [d.obstacles[0].pose.y for d in draws]
    widths = [d.rig.resolution[0] for d in draws]
    assert all(-0.5 <= y <= 0.5 for y in ys) and len(set(ys)) == 30
    assert all(isinstance(w, int) and 300 <= w <= 310 for w in widths)
    assert {d.floor.texture.kind for d in draws} == {"noise", "checker", "bricks"}
    assert sample_variant(spec, 7) == sample_variant(spec, 7)
    assert draws[3].seed == 3 and draws[3].variants == {}
    assert spec.obstacles[0].pose.y == 0.0  # the file as written is unchanged


@pytest.mark.parametrize(("variants", "message"), [
    ("obstacles.3.pose.y: [0, 1]", "index 3 out of range"),
    ("obstacles.0.pose.why: [0, 1]", "no field 'why'"),
    ("rig.baseline: [-1, 0.1]", "value -1"),
    ("rig.baseline: [0.2, 0.1]", "exceeds high"),
    ("floor.texture.kind: [noise, checker, bricks]", "choices"),
    ("floor.texture.kind: {choices: [noise, marble]}", "marble"),
])
def test_bad_variants_are_reported_at_load(tmp_path, variants, message):
    p = write(tmp_path / "v.yaml", "obstacles: [{type: box, pose: {x: 2}, size: [1, 1, 1]}]\n"
              f"variants:\n  {variants}\n")
    with pytest.raises(ConfigError) as err:
        load_scenario_file(p)
    assert str(p) in str(err.value) and message in str(err.value)


@pytest.mark.parametrize(("text", "message"), [
    ("start: {x: 7.0}\n", r"start: Value error, \(7, 0\) is outside world.bounds "
                          r"\[-1, 5, -2.5, 2.5\]"),
    ("start: {x: 0.0, y: -2.5}\n", r"start: .*\(0, -2.5\) is outside"),  # on the wall
    ("goal: {x: 300.0, y: 0.0}\n", r"goal: Value error, \(300, 0\) is outside world.bounds"),
    ("world: {bounds: [1, 4, -1, 1]}\ngoal: {x: 2, y: 0}\n",
     r"start: .*\(0, 0\) is outside world.bounds \[1, 4, -1, 1\]"),  # the default start
    ("goal: {x: 3, y: 0}\nvariants:\n  goal.x: [3.0, 6.0]\n",
     r"variants: .*goal.x: value 6 is invalid: .*\(6, 0\) is outside world.bounds"),
])
def test_start_and_goal_must_lie_inside_the_world_bounds(tmp_path, text, message):
    p = write(tmp_path / "out.yaml", text)
    with pytest.raises(ConfigError, match=message) as err:
        load_scenario_file(p)
    assert str(err.value).startswith(f"{p}: ")
    assert "np." not in str(err.value) and "Pose2D(" not in str(err.value)  # plain values


def test_start_and_goal_inside_the_bounds_load():
    spec = parse_config(ScenarioSpec, {"world": {"bounds": [-1, 5, -2, 2]},
                                       "start": {"x": -0.9, "y": 1.9}, "goal": {"x": 4.9, "y": 0}})
    assert (spec.start.x, spec.goal.x) == (-0.9, 4.9)


def test_registry_ids_resolve_and_unknown_ids_suggest():
    ids = [e.id for e in list_scenarios()]
    assert {"empty-room-v0", "box-0.5m-v0", "box-1m-v0", "box-2m-v0", "box-4m-v0",
            "cluttered-room-v0", "corridor-gap-v0", "textureless-wall-v0", "low-light-v0",
            "calib-session-v0"} <= set(ids)
    assert {e.id for e in list_scenarios("smoke")} <= set(ids)
    assert load_scenario("box-2m-v0") == load_scenario(SCENARIOS_DIR / "box_2m.yaml")
    with pytest.raises(ConfigError, match="box-2m-v0"):
        load_scenario("box-2n-v0")


def test_every_scenario_file_is_registered_or_a_base():
    registered = {e.path.name for e in list_scenarios()}
    files = {p.name for p in SCENARIOS_DIR.glob("*.yaml")}
    assert files - registered == {"base.yaml", "starter_v2_map.yaml"}


def test_box_scenarios_sweep_the_range():
    """The box's front face is 0.5 / 1 / 2 / 4 m ahead of the cameras."""
    for dist in ("0.5", "1", "2", "4"):
        spec = load_scenario(f"box-{dist}m-v0")
        box = spec.obstacles[0]
        face = box.pose.x - box.size[0] / 2
        assert face - spec.agv.camera.x == pytest.approx(float(dist), abs=1e-6)


def test_a_room_over_100_m_on_a_side_is_refused():
    with pytest.raises(ConfigError, match=r"world.bounds: .*a room of 1000 x 5 m is over 100 m"):
        parse_config(ScenarioSpec, {"world": {"bounds": [-1, 999, -2.5, 2.5]}}, "x.yaml")


def test_the_starter_v2s_are_their_v1s_with_the_hit_rule_and_the_generated_families_memory():
    """Each starter scene's -v2 is its -v1 but for the map's hit and opaque counts and the near
    memory and map sweep the static generated families drive with (gen-room-v1)."""
    from sim.scenario.loading import load_scenario

    family = load_scenario("gen-room-v1:0").agent.navigator
    for name in ("empty-room", "box-0.5m", "box-1m", "box-2m", "box-4m", "cluttered-room",
                 "corridor-gap", "textureless-wall", "low-light"):
        v1, v2 = load_scenario(f"{name}-v1"), load_scenario(f"{name}-v2")
        assert v1.model_copy(update={"agent": v2.agent, "description": v2.description,
                                     "name": v2.name}) == v2
        n1, n2 = v1.agent.navigator, v2.agent.navigator
        assert (n1.occupancy.min_points, n2.occupancy.min_points) == (2, 8)
        assert n1.occupancy.opaque_points is None and n2.occupancy.opaque_points == 2
        assert n2.occupancy.near_memory == family.occupancy.near_memory > 0
        assert n2.sweep_horizon == family.sweep_horizon > 0
        assert n1.model_copy(update={
            "occupancy": n1.occupancy.model_copy(update={
                "min_points": 8, "opaque_points": 2, "near_memory": n2.occupancy.near_memory}),
            "sweep_horizon": n2.sweep_horizon}) == n2
        assert v1.agent.model_copy(update={"navigator": n2}) == v2.agent
