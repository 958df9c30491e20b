"""Released scenario ids keep their meaning: scenarios/pins.json against the scenarios now."""

import json

import numpy as np
import pytest

import sim.world.pins as pins
from sim.scenario.loading import load_scenario
from stereo.errors import ConfigError


def test_every_registered_id_is_pinned_and_none_changed():
    doc = pins.load_pins()
    assert pins.unpinned(doc) == [], "new ids: pin them with `stereonav scenarios --pin`"
    assert pins.problems(doc) == []


def _moved_box(monkeypatch):
    """box-1m-v0's box 5 cm further away, as an edit of its file would move it."""
    def load(sid):
        spec = load_scenario(sid)
        if sid != "box-1m-v0":
            return spec
        box = spec.obstacles[0]
        moved = box.model_copy(update={"pose": box.pose.model_copy(
            update={"x": box.pose.x + 0.05})})
        return spec.model_copy(update={"obstacles": [moved, *spec.obstacles[1:]]})

    monkeypatch.setattr(pins, "load_scenario", load)


def test_a_changed_released_id_is_named_and_pinning_is_refused(monkeypatch, tmp_path):
    path = tmp_path / "pins.json"
    path.write_text(pins.PINS_FILE.read_text())
    _moved_box(monkeypatch)
    found = pins.problems(pins.load_pins(path))
    assert len(found) == 1 and found[0].startswith("box-1m-v0: its content changed")
    before = path.read_bytes()
    with pytest.raises(ConfigError, match="box-1m-v0: its content changed"):
        pins.pin_new(path)
    assert path.read_bytes() == before


def test_changed_texture_pixels_need_a_new_version_and_a_new_version_every_new_id(
        monkeypatch):
    doc = pins.load_pins()
    real = pins.make_texture
    monkeypatch.setattr(pins, "make_texture",
                        lambda *a: np.roll(real(*a), 1, axis=1))  # one texel over
    assert [p for p in pins.problems(doc) if "TEXTURE_VERSION" in p]
    monkeypatch.setattr(pins, "TEXTURE_VERSION", pins.TEXTURE_VERSION + 1)
    named = {p.split(":")[0] for p in pins.problems(doc)}
    assert named == set(doc["scenarios"])  # every released id's textures changed


def test_pinning_adds_new_ids_only(tmp_path):
    doc = json.loads(pins.PINS_FILE.read_text())
    dropped = doc["scenarios"].pop("gen-room-v0")
    doc["scenarios"]["box-2m-v0"]["spec"] = "kept as it was"  # not recomputed: not new
    path = tmp_path / "pins.json"
    path.write_text(json.dumps(doc))
    found = pins.problems(pins.load_pins(path))
    assert [p.split(":")[0] for p in found] == ["box-2m-v0"]
    doc["scenarios"]["box-2m-v0"]["spec"] = pins.merged_spec("box-2m-v0")
    path.write_text(json.dumps(doc))
    assert pins.pin_new(path) == ["gen-room-v0"]
    repinned = json.loads(path.read_text())["scenarios"]["gen-room-v0"]
    assert repinned["textures"] == dropped["textures"]
    assert pins.spec_changes(dropped["spec"], repinned["spec"]) == []


def test_a_field_the_schema_gained_is_no_change_a_field_gone_is(tmp_path):
    doc = json.loads(pins.PINS_FILE.read_text())
    spec = doc["scenarios"]["box-1m-v0"]["spec"]
    del spec["agent"]["navigator"]  # pinned before the schema had it: a default fills it now
    assert pins.problems(doc) == []
    spec["retired_field"] = 1.0  # pinned with a field the schema no longer has
    spec["obstacles"][0]["pose"]["x"] += 0.01
    found = pins.problems(doc)
    assert len(found) == 1 and "retired_field 1.0 gone" in found[0] \
        and "obstacles.0.pose.x" in found[0]


def test_a_corrupt_pins_file_is_an_input_file_error(tmp_path):
    from stereo.errors import InputFileError

    path = tmp_path / "pins.json"
    path.write_text("{\"format\": 1")
    with pytest.raises(InputFileError, match=r"pins\.json: not a stereonav pins file"):
        pins.load_pins(path)
