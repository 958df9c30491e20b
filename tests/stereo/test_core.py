"""The shared core: atomic writes, strict config loading, the CLI's error contract."""

import pytest

from stereo.atomic import atomic_write
from stereo.config import Config, load_config
from stereo.console import main
from stereo.errors import ConfigError, InputFileError


class Example(Config):
    block_size: int = 5
    name: str = "x"


def test_atomic_write_keeps_old_content_on_failure(tmp_path):
    p = tmp_path / "out.txt"
    p.write_text("old")
    with pytest.raises(RuntimeError), atomic_write(p, "w") as f:
        f.write("half")
        raise RuntimeError("boom")
    assert p.read_text() == "old"
    assert list(tmp_path.iterdir()) == [p]


def test_config_reports_every_problem_with_file_and_field(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("block_sise: 3\nblock_size: many\n")
    with pytest.raises(ConfigError) as err:
        load_config(Example, p)
    msg = str(err.value)
    assert str(p) in msg and "block_sise: unknown field" in msg and "block_size" in msg


def test_config_missing_file_and_bad_yaml(tmp_path):
    with pytest.raises(InputFileError, match="not found"):
        load_config(Example, tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1, 2\n")
    with pytest.raises(ConfigError, match=r"bad.yaml:\d+:\d+: invalid YAML"):
        load_config(Example, bad)


def test_cli_without_command_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exc:
        main([])
    assert exc.value.code == 2


def test_atomic_write_gives_normal_permissions(tmp_path):
    import os

    p = tmp_path / "perm.txt"
    with atomic_write(p, "w") as f:
        f.write("x")
    mask = os.umask(0)
    os.umask(mask)
    assert p.stat().st_mode & 0o777 == 0o666 & ~mask
