"""Bad input that reaches outside what a command was given, or asks for unbounded memory.

Each row runs ``stereonav`` in a fresh folder (``tmp_path/work``) and asserts the contract of
:mod:`tests.cli_contract`: exit 2, one stderr line naming the culprit, no traceback, nothing
created or changed. The "outside" files live in ``tmp_path`` beside that folder.

- ``extends:`` may name only files in the extending scenario's folder tree or the packaged
  scenarios (absolute paths, ``..`` out of the tree and symlinks escaping it are refused);
- a recording's ``index.jsonl`` may name only files inside the recording's folder;
- YAML files are refused when their alias expansion (billion laughs), nesting or size is
  excessive;
- ``tune`` refuses a suite whose frames would not fit its memory bound before rendering any.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from tests.cli_contract import Case, check_bad_input

SECRET = "secret: do not echo me\n"


def _secret(folder: Path, name: str = "secret.yaml") -> Path:
    """A readable file outside the folder the command runs in."""
    path = folder.parent / name
    path.write_text(SECRET)
    return path


def _scenario(text: str, name: str = "scen.yaml"):
    def setup(folder: Path) -> None:
        _secret(folder)
        (folder / name).write_text(text.format(parent=folder.parent))
    return setup


def _symlinked_base(folder: Path) -> None:
    target = _secret(folder)
    os.symlink(target, folder / "base.yaml")
    (folder / "scen.yaml").write_text("extends: base.yaml\n")


def _laughs(levels: int = 9, key: str = "obstacles") -> str:
    """The billion laughs: ``levels`` anchors, each a list of ten aliases of the one before."""
    lines = ['l0: &l0 ["lol"]']
    for i in range(1, levels + 1):
        lines.append(f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]")
    return "\n".join(["anchors:", *(f"  {line}" for line in lines), f"{key}: *l{levels}", ""])


def _file(name: str, text: str):
    def setup(folder: Path) -> None:
        (folder / name).write_text(text)
    return setup


def _recording(folder: Path, name: str, files: list[str], fps: float = 20.0) -> Path:
    """A one-camera recording as `pi stream` writes it; ``files`` are the index's `file`s."""
    rec = folder / name
    rec.mkdir()
    lines = []
    for seq, file in enumerate(files):
        if "/" not in file and not file.startswith("."):
            (rec / file).write_bytes(b"\xff\xd8 not really a jpeg \xff\xd9")
        lines.append(json.dumps({"seq": seq, "file": file, "t": 10.0 + seq / fps}))
    (rec / "index.jsonl").write_text("\n".join(lines) + "\n")
    (rec / "stream.json").write_text(json.dumps({"start_t": 10.0, "nominal_fps": fps}))
    return rec


def _pair_setup(bad: str | None = None, symlink: bool = False):
    def setup(folder: Path) -> None:
        secret = _secret(folder, "secret.jpg")
        files = ["000000.jpg", "000001.jpg"]
        if symlink:
            left = _recording(folder, "L", files)
            (left / "000001.jpg").unlink()
            os.symlink(secret, left / "000001.jpg")
        else:
            _recording(folder, "L", [files[0], bad.format(secret=secret)])
        _recording(folder, "R", files)
    return setup


def _replay_setup(index_file: str | None = None, symlink: bool = False):
    """A paired recording of a wall (left/, right/, index.jsonl) and its calibration."""
    def setup(folder: Path) -> None:
        from stereo.io import write_image
        from stereo.stereo_calibration import save_calibration
        from stereo.testing import slanted_plane_pair

        secret = _secret(folder, "secret.png")
        pair = slanted_plane_pair((96, 72), d0=10.0, du=0.0, dv=0.0, focal=120.0,
                                  baseline=0.2, seed=0)
        rec = folder / "rec"
        for k in range(2):
            write_image(rec / "left" / f"{k:06d}.png", pair.left)
            write_image(rec / "right" / f"{k:06d}.png", pair.right)
        secret.write_bytes((rec / "left" / "000001.png").read_bytes())
        if symlink:
            (rec / "left" / "000001.png").unlink()
            os.symlink(secret, rec / "left" / "000001.png")
        records = [{"seq": 0, "file": "000000.png", "t_left": 0.0, "t_right": 0.0},
                   {"seq": 1, "file": index_file or "000001.png", "t_left": 0.05,
                    "t_right": 0.05}]
        (rec / "index.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
        save_calibration(pair.calibration, folder / "calib.yaml")
        (folder / "matcher.yaml").write_text("backend: bm\nnum_disparities: 16\n")
    return setup


def _huge_tune_suite(folder: Path) -> None:
    (folder / "huge.yaml").write_text(
        "name: huge\nchecks: [{kind: stereo, frames: 100000}]\n"
        "scenarios: [{scenario: box-1m-v0}]\n")


LIVE = ("pi", "live", "--calib", "calib.yaml", "--matcher", "matcher.yaml", "--replay", "rec",
        "--frames", "2", "--goal", "3,0")

CASES = [
    Case("render-extends-absolute", ("render", "scen.yaml", "--out", "out"),
         r"scen\.yaml: extends: .*secret\.yaml.* outside",
         _scenario("extends: {parent}/secret.yaml\n")),
    Case("render-extends-dotdot", ("render", "scen.yaml", "--out", "out"),
         r"scen\.yaml: extends: '\.\./secret\.yaml' .*outside",
         _scenario("extends: ../secret.yaml\n")),
    Case("episode-extends-etc", ("episode", "scen.yaml", "--max-steps", "1"),
         r"scen\.yaml: extends: .*etc/hostname.* outside",
         _scenario("extends: ../../../../../../../../../../etc/hostname\n")),
    Case("render-extends-symlink-out", ("render", "scen.yaml", "--out", "out"),
         r"scen\.yaml: extends: 'base\.yaml' .*outside", _symlinked_base),
    Case("render-billion-laughs", ("render", "lol.yaml", "--out", "out"),
         r"lol\.yaml: .*alias", _file("lol.yaml", _laughs())),
    Case("episode-recursive-alias", ("episode", "rec.yaml", "--max-steps", "1"),
         r"rec\.yaml: .*recursive", _file("rec.yaml", "obstacles: &a [*a]\n")),
    Case("render-yaml-too-large", ("render", "big.yaml", "--out", "out"),
         r"big\.yaml: .*too large",
         _file("big.yaml", "description: " + "x" * (3 << 20) + "\n")),
    Case("run-suite-aliases", ("run", "lol.yaml", "--results", "r.json"),
         r"lol\.yaml: .*alias", _file("lol.yaml", "name: lol\n" + _laughs(key="description"))),
    Case("tune-suite-aliases", ("tune", "lol.yaml", "--out", "best.yaml"),
         r"lol\.yaml: .*alias", _file("lol.yaml", "name: lol\n" + _laughs(key="scenarios"))),
    Case("plan-map-aliases", ("plan", "map.yaml", "--start", "0,0", "--goal", "1,1"),
         r"map\.yaml: .*alias", _file("map.yaml", "image: map.png\n" + _laughs(key="origin"))),
    Case("tune-over-memory-bound", ("tune", "huge.yaml", "--out", "best.yaml"),
         r"huge.*GiB.*--max-frames", _huge_tune_suite),
    Case("pair-index-dotdot", ("pi", "pair", "L", "R", "--out", "P"),
         r"L/index\.jsonl:2: file '\.\./\.\./secret\.jpg' .*outside",
         _pair_setup("../../secret.jpg")),
    Case("pair-index-absolute", ("pi", "pair", "L", "R", "--out", "P"),
         r"L/index\.jsonl:2: file '.*secret\.jpg' .*absolute", _pair_setup("{secret}")),
    Case("pair-index-symlink-out", ("pi", "pair", "L", "R", "--out", "P"),
         r"L/index\.jsonl:2: file '000001\.jpg' .*outside", _pair_setup(symlink=True)),
    Case("live-replay-index-dotdot", LIVE,
         r"rec/index\.jsonl:2: file '\.\./\.\./secret\.png' .*outside",
         _replay_setup("../../secret.png")),
    Case("live-replay-symlink-out", LIVE,
         r"rec/left/000001\.png.* outside", _replay_setup(symlink=True)),
]


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_is_refused_in_one_line(case, tmp_path):
    folder = tmp_path / "work"
    folder.mkdir()
    line = check_bad_input(case, folder)
    assert "do not echo me" not in line
