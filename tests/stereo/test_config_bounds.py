"""read_yaml's bounds: size, alias expansion, recursion, nesting; values PyYAML cannot build."""

import time

import pytest

from stereo import config
from stereo.config import MAX_YAML_BYTES, MAX_YAML_DEPTH, MAX_YAML_NODES, parse_config, read_yaml
from stereo.errors import ConfigError, InputFileError
from stereo.matcher_config import MatcherConfig


def laughs(levels: int) -> str:
    lines = ['l0: &l0 ["lol"]'] + [
        f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]" for i in range(1, levels + 1)]
    return "\n".join(lines) + "\n"


def written(tmp_path, text: str, name: str = "c.yaml"):
    path = tmp_path / name
    path.write_bytes(text.encode())
    return path


def test_the_billion_laughs_is_refused_quickly_naming_the_file(tmp_path):
    path = written(tmp_path, laughs(9))
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match=rf"^{path}: aliases expand the node at line \d+ to "
                                          rf"more than {MAX_YAML_NODES} nodes"):
        read_yaml(path)
    assert time.perf_counter() - t0 < 1.0


def test_ordinary_aliases_and_merge_keys_still_work(tmp_path):
    assert read_yaml(written(tmp_path, laughs(3)))["l3"][0][0][0] == ["lol"]  # 1000 leaves
    doc = read_yaml(written(tmp_path, "a: &x {b: 1}\nc: {<<: *x, d: 2}\ne: [*x, *x]\n"))
    assert doc == {"a": {"b": 1}, "c": {"b": 1, "d": 2}, "e": [{"b": 1}, {"b": 1}]}


@pytest.mark.parametrize("text", ["a: &a [*a]\n", "&m {b: *m}\n", "a: &s [1, {c: *s}]\n"])
def test_recursive_aliases_are_refused(tmp_path, text):
    with pytest.raises(ConfigError, match="recursive alias at line 1"):
        read_yaml(written(tmp_path, text))


def test_a_document_with_too_many_nodes_is_refused(tmp_path, monkeypatch):
    text = "x: [" + ",".join(["1"] * (MAX_YAML_NODES + 1)) + "]\n"
    assert len(text) < MAX_YAML_BYTES  # the size bound alone would let it through
    monkeypatch.setattr(config, "MAX_YAML_NODES", 1000)  # the same check, faster
    with pytest.raises(ConfigError, match="more than 1000 nodes"):
        read_yaml(written(tmp_path, text))
    assert len(read_yaml(written(tmp_path, "x: [" + ",".join(["1"] * 997) + "]\n"))["x"]) == 997


def test_nesting_is_bounded_before_python_recursion(tmp_path):
    ok = "[" * (MAX_YAML_DEPTH - 1) + "]" * (MAX_YAML_DEPTH - 1)
    assert read_yaml(written(tmp_path, ok)) is not None
    for depth in (MAX_YAML_DEPTH + 1, 100_000):
        with pytest.raises(ConfigError, match=f"nested deeper than {MAX_YAML_DEPTH} levels"):
            read_yaml(written(tmp_path, "[" * depth + "]" * depth))


def test_the_file_size_is_bounded_and_read_no_further(tmp_path, monkeypatch):
    path = written(tmp_path, "a: 1\n" + "#" * MAX_YAML_BYTES)
    with pytest.raises(ConfigError, match=rf"^{path}: file too large \(more than "):
        read_yaml(path)
    monkeypatch.setattr(config, "MAX_YAML_BYTES", 8)
    with pytest.raises(ConfigError, match="too large"):
        read_yaml(written(tmp_path, "a: 12345\n"))
    assert read_yaml(written(tmp_path, "a: 123\n")) == {"a": 123}


@pytest.mark.parametrize("text, shown", [
    ("d: 2020-13-45\n", "'2020-13-45' for timestamp"),
    ("d: !!timestamp x\n", "'x' for timestamp"),
    ("d: !!float abc\n", "'abc' for float"),
    ("d: !!int 0xZZ\n", "'0xZZ' for int"),
    ("d: !!bool maybe\n", "'maybe' for bool"),
])
def test_values_pyyaml_cannot_build_name_the_file_and_line(tmp_path, text, shown):
    path = written(tmp_path, "a: 1\n" + text)
    with pytest.raises(ConfigError, match=rf"^{path}: line 2: invalid YAML value {shown}"):
        read_yaml(path)


def test_unreadable_names_are_input_file_errors(tmp_path):
    with pytest.raises(InputFileError, match="File name too long"):
        read_yaml(tmp_path / ("x" * 300))
    with pytest.raises(InputFileError, match="cannot read file"):
        read_yaml(tmp_path)
    (tmp_path / "bad.yaml").write_bytes(b"a: \xff\n")
    with pytest.raises(InputFileError, match="UnicodeDecodeError"):
        read_yaml(tmp_path / "bad.yaml")


def test_crlf_files_read_as_before(tmp_path):
    assert read_yaml(written(tmp_path, "a: 1\r\nb: 'x'\r\n")) == {"a": 1, "b": "x"}


def test_odd_keys_are_shown_as_reprs_in_one_line():
    with pytest.raises(ConfigError) as err:
        parse_config(MatcherConfig, {"\n\n ": None, "a b": 1, "": 2}, "m.yaml")
    text = str(err.value)
    assert "\n" not in text
    assert "'\\n\\n ': unknown field" in text and "'a b': unknown field" in text
    assert "'': unknown field" in text
