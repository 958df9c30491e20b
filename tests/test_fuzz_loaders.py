"""Fuzzing the loaders of the files users write: a valid object or a StereonavError, nothing else.

Documents are random YAML — random mappings over each format's own field names, random
scalars (NaN, ±inf, huge integers, dates, tags PyYAML cannot build, aliases) — and valid files
with one field replaced at a random path (which reaches the validators behind the first key).
Each loader runs on a real file, as the CLI reads it: scenarios (``extends`` included: the
packaged bases resolve), suites, the matcher and Pi configurations, calibration files (random
FileStorage-like text) and map_server maps (with a valid, a broken or no image).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from scenarios import DIR as SCENARIOS_DIR
from stereo.errors import StereonavError

#: Examples per loader unit (a few loaders get 2-3x); FUZZ_EXAMPLES=1000 for a deeper search.
EXAMPLES = int(os.environ.get("FUZZ_EXAMPLES", "100"))

# -------------------------------------------------------------------------- documents

RAW = [  # YAML source for values safe_dump never writes
    "!!float abc", "2020-13-45", "2021-02-30 25:61:00", "!!int 0xZZ", "!!bool maybe",
    "!!binary '@@@'", "!!set {a, b}", "!!omap [1]", "!!python/name:os.system", "!!str [1]",
    "&r [*r]", "*undefined", ".nan", "-.inf", "1e400", "-1e400", "0o777", "0b101", "1_000",
    "~", "''", "[[[[[[]]]]]]", "{? [1] : 2}", "!<tag:yaml.org,2002:timestamp> x", "<<: 1",
    "!custom 3", "'\\u0000'", "\"\\x00\"", "\"\\ud800\"",
]


def scalars() -> st.SearchStrategy:
    return st.one_of(
        st.none(), st.booleans(),
        st.integers(-(10**30), 10**30), st.sampled_from([0, -1, 1, 2**31, 2**63, -(2**63)]),
        st.floats(allow_nan=True, allow_infinity=True),
        st.text(max_size=12),
        st.sampled_from(["", "nan", "inf", "-5", "1e400", "0x10", "yes", "no", "on", "null",
                         "sgbm", "bm", "box", "stereo", "left", "right", "trinary", "x" * 300,
                         "base.yaml", "../x.yaml", "/etc/passwd", "smoke", "box-2m-v0",
                         "a\0b", "x" * 300 + ".yaml", "\n\t", "é/ü"]),
        st.sampled_from([f"__RAW_{i}__" for i in range(len(RAW))]),
    )


def field_names(schema: dict) -> list[str]:
    """Every property name in a JSON schema (the model's fields at any depth)."""
    names: set[str] = set()

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            names.update(node.get("properties", {}))
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)
    walk(schema)
    return sorted(names)


def documents(keys: list[str], depth: int = 3) -> st.SearchStrategy:
    key = st.one_of(st.sampled_from(keys), st.text(max_size=8), st.integers(-3, 3))
    return st.recursive(
        scalars(),
        lambda inner: st.one_of(st.lists(inner, max_size=5),
                                st.dictionaries(key, inner, max_size=6)),
        max_leaves=12 if depth else 1)


def _paths(doc: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out += _paths(v, (*prefix, i))
    return out


@st.composite
def mutated(draw, bases: list[Any], keys: list[str]) -> Any:
    """A valid document with one to three nodes replaced (or a key added) at random paths."""
    import copy

    doc = copy.deepcopy(draw(st.sampled_from(bases)))
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(doc)
        path = draw(st.sampled_from(paths))
        value = draw(st.one_of(scalars(), documents(keys)))
        if not path:
            doc = value
            continue
        parent = doc
        for part in path[:-1]:
            parent = parent[part]
        if isinstance(parent, dict) and draw(st.booleans()):
            parent[draw(st.sampled_from(keys))] = value  # a sibling field, maybe unknown
        else:
            parent[path[-1]] = value
    return doc


def to_yaml(doc: Any) -> str:
    text = yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, allow_unicode=True)
    for i, raw in enumerate(RAW):
        text = text.replace(f"__RAW_{i}__", raw)
    return text


@st.composite
def yaml_texts(draw, bases: list[Any], keys: list[str]) -> bytes:
    kind = draw(st.sampled_from(["mutated", "mutated", "random", "text", "bytes"]))
    if kind == "mutated":
        return to_yaml(draw(mutated(bases, keys))).encode()
    if kind == "random":
        return to_yaml(draw(documents(keys))).encode()
    if kind == "text":
        return draw(st.text(max_size=200)).encode("utf-8", "surrogatepass")
    return draw(st.binary(max_size=200))


def load_packaged(name: str) -> Any:
    return yaml.safe_load((SCENARIOS_DIR / name).read_text())


# ------------------------------------------------------------------------------ loaders


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


def outcome(load, path: Path, expected: type) -> None:
    """``load(path)`` gives an ``expected`` or raises a StereonavError; anything else fails."""
    try:
        result = load(path)
    except StereonavError as exc:
        assert str(exc).strip() and "\n" not in str(exc).strip(), repr(exc)
        return
    assert isinstance(result, expected), type(result)


def scenario_case():
    from sim.scenario.schema import ScenarioSpec

    keys = [*field_names(ScenarioSpec.model_json_schema()), "extends", "variants",
            "obstacles.0.pose.y", "lighting.ambient", "choices"]
    bases = [load_packaged(n) for n in ("box_2m.yaml", "calib_session.yaml",
                                        "cluttered_room.yaml", "base.yaml")]
    bases.append(ScenarioSpec().model_dump(mode="json", exclude={"name"}))
    return keys, bases


SCENARIO_KEYS, SCENARIO_BASES = scenario_case()


@settings(max_examples=3 * EXAMPLES)
@given(text=yaml_texts(SCENARIO_BASES, SCENARIO_KEYS))
def test_scenario_files(folder, text):
    from sim.scenario.loading import load_scenario_file
    from sim.scenario.schema import ScenarioSpec

    path = folder / "scenario.yaml"
    path.write_bytes(text)
    outcome(load_scenario_file, path, ScenarioSpec)


def suite_case():
    from sim.scenario.suite_schema import SuiteSpec

    keys = field_names(SuiteSpec.model_json_schema())
    bases = [yaml.safe_load((SCENARIOS_DIR / "suites" / n).read_text())
             for n in ("smoke.yaml", "full.yaml", "sweep-yaw.yaml")]
    return keys, bases


SUITE_KEYS, SUITE_BASES = suite_case()


@settings(max_examples=2 * EXAMPLES)
@given(text=yaml_texts(SUITE_BASES, SUITE_KEYS))
def test_suite_files(folder, text):
    from sim.harness.suite import load_suite

    path = folder / "suite.yaml"
    path.write_bytes(text)
    outcome(lambda p: load_suite(p)[0], path, object)


def matcher_case():
    from stereo.matcher_config import MatcherConfig

    return (field_names(MatcherConfig.model_json_schema()),
            [MatcherConfig().model_dump(mode="json"),
             {"backend": "bm", "num_disparities": 64, "block_size": 15},
             {"backend": "sgbm", "mode": "3way", "right_downscale": 2}])


MATCHER_KEYS, MATCHER_BASES = matcher_case()


@settings(max_examples=EXAMPLES)
@given(text=yaml_texts(MATCHER_BASES, MATCHER_KEYS))
def test_matcher_configs(folder, text):
    from stereo.config import load_config
    from stereo.matcher_config import MatcherConfig

    path = folder / "matcher.yaml"
    path.write_bytes(text)
    outcome(lambda p: load_config(MatcherConfig, p), path, MatcherConfig)


def pi_case():
    from hardware.camera_config import PiConfig

    example = Path(__file__).resolve().parents[1] / "hardware" / "example-pi.yaml"
    return (field_names(PiConfig.model_json_schema()),
            [yaml.safe_load(example.read_text()), PiConfig().model_dump(mode="json")])


PI_KEYS, PI_BASES = pi_case()


@settings(max_examples=2 * EXAMPLES)
@given(text=yaml_texts(PI_BASES, PI_KEYS))
def test_pi_configs(folder, text):
    from hardware.camera_config import PiConfig, load_pi_config

    path = folder / "pi.yaml"
    path.write_bytes(text)
    outcome(load_pi_config, path, PiConfig)


MAP_KEYS = ["image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh",
            "mode"]
MAP_BASES = [{"image": "map.png", "resolution": 0.05, "origin": [-1.0, -2.0, 0.0], "negate": 0,
              "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"},
             {"image": "map.png", "resolution": 1, "origin": [0, 0, 0]}]


@settings(max_examples=EXAMPLES)
@given(text=yaml_texts(MAP_BASES, MAP_KEYS),
       image=st.sampled_from(["png", "garbage", "empty", "missing", "folder"]))
def test_map_files(folder, text, image):
    import shutil

    import cv2

    from planning.grid import OccupancyMap
    from planning.map_io import load_map

    png = folder / "map.png"
    if png.is_dir():
        shutil.rmtree(png)
    else:
        png.unlink(missing_ok=True)
    if image == "png":
        png.write_bytes(cv2.imencode(".png", np.full((4, 5), 205, np.uint8))[1].tobytes())
    elif image == "garbage":
        png.write_bytes(b"\x89PNG not really")
    elif image == "empty":
        png.write_bytes(b"")
    elif image == "folder":
        png.mkdir()
    path = folder / "map.yaml"
    path.write_bytes(text)
    outcome(load_map, path, OccupancyMap)


# ------------------------------------------------------------------- calibration files

CALIB_NAMES = ["image_width", "image_height", "K1", "D1", "K2", "D2", "R", "T", "E", "F", "R1",
               "R2", "P1", "P2", "Q", "rms_left", "rms_right", "rms_stereo"]


def valid_calibration_text() -> str:
    from stereo.stereo_calibration import StereoCalibration, calibration_to_yaml

    K = np.array([[200.0, 0, 80], [0, 200.0, 60], [0, 0, 1]])
    calib = StereoCalibration.from_rig((160, 120), K, np.zeros(5), K, np.zeros(5), np.eye(3),
                                       np.array([-0.1, 0.0, 0.0]))
    return calibration_to_yaml(calib)


CALIB_TEXT = valid_calibration_text()


def fs_value() -> st.SearchStrategy[str]:
    numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                        st.integers(-(10**20), 10**20).map(str),
                        st.sampled_from([".nan", ".Inf", "-.Inf", "1e400", "x", ""]))
    matrix = st.builds(
        lambda r, c, dt, data: (f"!!opencv-matrix\n   rows: {r}\n   cols: {c}\n   dt: {dt}\n"
                                f"   data: [ {', '.join(data)} ]"),
        st.integers(-1, 5), st.integers(-1, 5), st.sampled_from(["d", "f", "i", "u", "x", "3d"]),
        st.lists(numbers, max_size=20))
    return st.one_of(numbers, matrix, st.text(max_size=20).map(repr),
                     st.sampled_from(["[]", "{}", "[ 1, 2 ]", "{ a: 1 }", "\"str\""]))


@st.composite
def calibration_texts(draw) -> bytes:
    kind = draw(st.sampled_from(["fields", "mutated", "mutated", "text", "bytes"]))
    if kind == "text":
        return draw(st.text(max_size=300)).encode("utf-8", "surrogatepass")
    if kind == "bytes":
        return draw(st.binary(max_size=300))
    if kind == "fields":
        names = draw(st.lists(st.sampled_from(CALIB_NAMES), max_size=18))
        body = "".join(f"{n}: {draw(fs_value())}\n" for n in names)
        return ("%YAML:1.0\n---\n" + body).encode()
    lines = CALIB_TEXT.splitlines()
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["replace", "delete", "truncate", "value"]))
        if op == "delete":
            del lines[i]
        elif op == "truncate":
            lines = lines[:i]
        elif op == "replace":
            lines[i] = draw(st.text(max_size=30))
        elif ":" in lines[i]:
            lines[i] = lines[i].split(":", 1)[0] + ": " + draw(fs_value())
        if not lines:
            break
    return ("\n".join(lines) + "\n").encode("utf-8", "surrogatepass")


@settings(max_examples=3 * EXAMPLES)
@given(text=calibration_texts())
def test_calibration_files(folder, text):
    from stereo.stereo_calibration import StereoCalibration, load_calibration

    path = folder / "calib.yaml"
    path.write_bytes(text)
    outcome(load_calibration, path, StereoCalibration)


def test_the_valid_bases_load(folder):
    """The fuzzer's starting points are valid, so a mutation tests the fields it changed."""
    import cv2

    from hardware.camera_config import load_pi_config
    from planning.map_io import load_map
    from sim.harness.suite import load_suite
    from sim.scenario.loading import load_scenario_file
    from stereo.config import load_config
    from stereo.matcher_config import MatcherConfig
    from stereo.stereo_calibration import load_calibration

    def written(name: str, doc: Any) -> Path:
        (folder / name).write_text(to_yaml(doc))
        return folder / name

    for doc in SCENARIO_BASES:
        load_scenario_file(written("scenario-base.yaml", doc))
    for doc in SUITE_BASES:
        load_suite(written("suite-base.yaml", doc))
    for doc in MATCHER_BASES:
        load_config(MatcherConfig, written("matcher-base.yaml", doc))
    for doc in PI_BASES:
        load_pi_config(written("pi-base.yaml", doc))
    if (folder / "map.png").is_dir():
        (folder / "map.png").rmdir()
    (folder / "map.png").unlink(missing_ok=True)
    (folder / "map.png").write_bytes(cv2.imencode(".png", np.zeros((4, 5), np.uint8))[1])
    for doc in MAP_BASES:
        assert load_map(written("map-base.yaml", doc)).grid.shape == (4, 5)
    (folder / "calib-base.yaml").write_text(CALIB_TEXT)
    assert math.isfinite(load_calibration(folder / "calib-base.yaml").baseline)
