"""A recording's index names files inside its folder only: pairing and replay refuse the rest."""

import json
import os

import pytest

from hardware.pairing import load_recording, pair_recordings, write_paired
from hardware.recording import read_index, recording_file
from hardware.replay import FolderSource
from stereo.errors import InputFileError
from stereo.io import write_image
from stereo.testing import slanted_plane_pair


def write_recording(folder, files, fps=20.0):
    folder.mkdir(parents=True, exist_ok=True)
    lines = [json.dumps({"seq": i, "file": f, "t": 1.0 + i / fps}) for i, f in enumerate(files)]
    (folder / "index.jsonl").write_text("\n".join(lines) + "\n")
    (folder / "stream.json").write_text(json.dumps({"start_t": 1.0, "nominal_fps": fps}))
    for f in files:
        if "/" not in f and f != "..":
            (folder / f).write_bytes(b"jpeg bytes")
    return folder


@pytest.fixture
def outside(tmp_path):
    secret = tmp_path / "secret.jpg"
    secret.write_bytes(b"not yours")
    return secret


@pytest.mark.parametrize("name, why", [
    ("../secret.jpg", "outside"),
    ("sub/../../secret.jpg", "outside"),
    ("{secret}", "absolute"),
    ("/etc/passwd", "absolute"),
    ("", "expected the name of a file"),
    ("a\0b", "expected the name of a file"),
    (".", "not a file"),
    ("sub/..", "outside"),
])
def test_an_index_file_outside_the_folder_is_refused_naming_index_line_and_value(
        tmp_path, outside, name, why):
    name = name.format(secret=outside)
    rec = write_recording(tmp_path / "L", ["000000.jpg"])
    with (rec / "index.jsonl").open("a") as f:
        f.write(json.dumps({"seq": 1, "file": name, "t": 1.05}) + "\n")
    with pytest.raises(InputFileError) as err:
        load_recording(rec)
    assert f"{rec / 'index.jsonl'}:2: file {name!r}" in str(err.value)
    assert why in str(err.value) and "not yours" not in str(err.value)


def test_a_symlink_out_of_the_folder_is_refused_one_within_it_is_not(tmp_path, outside):
    rec = write_recording(tmp_path / "L", ["000000.jpg", "000001.jpg"])
    (rec / "000001.jpg").unlink()
    os.symlink(rec / "000000.jpg", rec / "000001.jpg")  # within: fine
    assert [e.file for e in read_index(rec)] == ["000000.jpg", "000001.jpg"]
    (rec / "000001.jpg").unlink()
    os.symlink(outside, rec / "000001.jpg")
    with pytest.raises(InputFileError, match=r"index\.jsonl:2: file '000001\.jpg' is a link "
                                             r"that resolves outside"):
        read_index(rec)


def test_a_linked_recording_folder_is_fine(tmp_path):
    """The folder given may itself be a symlink: only what is inside it is confined."""
    write_recording(tmp_path / "real", ["000000.jpg"])
    os.symlink(tmp_path / "real", tmp_path / "link")
    assert recording_file(tmp_path / "link", "000000.jpg", "i", 1) == tmp_path / "link" / \
        "000000.jpg"
    assert len(read_index(tmp_path / "link")) == 1


def test_pairing_refuses_before_writing_anything(tmp_path, outside):
    left = write_recording(tmp_path / "L", ["000000.jpg", "../secret.jpg"])
    write_recording(tmp_path / "R", ["000000.jpg", "000001.jpg"])
    with pytest.raises(InputFileError, match=r"L/index\.jsonl:2"):
        write_paired(pair_recordings(load_recording(left), load_recording(tmp_path / "R")),
                     load_recording(left), load_recording(tmp_path / "R"), tmp_path / "P")
    assert not (tmp_path / "P").exists()


def test_index_times_must_be_finite(tmp_path):
    rec = write_recording(tmp_path / "L", ["000000.jpg"])
    (rec / "index.jsonl").write_text('{"seq": 0, "file": "000000.jpg", "t": NaN}\n'
                                     '{"seq": 1, "file": "000000.jpg", "t": 2}\n')
    with pytest.raises(InputFileError, match=r"index\.jsonl:1: t nan is not a finite time"):
        read_index(rec)
    (rec / "index.jsonl").write_text('{"seq": 1e999, "file": "000000.jpg", "t": 1}\n{}\n')
    with pytest.raises(InputFileError, match=r"index\.jsonl:1: a record needs 'seq'"):
        read_index(rec)


def paired_folder(root):
    pair = slanted_plane_pair((64, 48), d0=8.0, du=0.0, dv=0.0, focal=80.0, baseline=0.2,
                              seed=0)
    for k in range(2):
        write_image(root / "left" / f"{k:06d}.png", pair.left)
        write_image(root / "right" / f"{k:06d}.png", pair.right)
    return root


@pytest.mark.parametrize("index_file, message", [
    ("../../secret.png", r"index\.jsonl:2: file '\.\./\.\./secret\.png' leads outside"),
    ("/etc/hostname", r"index\.jsonl:2: file '/etc/hostname' is an absolute path"),
    (7, r"index\.jsonl:2: file 7: expected the name of a file"),
])
def test_replay_refuses_a_paired_index_naming_other_files(tmp_path, index_file, message):
    root = paired_folder(tmp_path / "rec")
    records = [{"seq": 0, "file": "000000.png", "t_left": 0.0, "t_right": 0.0},
               {"seq": 1, "file": index_file, "t_left": 0.05, "t_right": 0.05}]
    (root / "index.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    with pytest.raises(InputFileError, match=message):
        FolderSource(root)


def test_replay_refuses_a_side_index_naming_other_files_and_bad_times(tmp_path):
    root = paired_folder(tmp_path / "rec")
    (root / "left" / "index.jsonl").write_text('{"seq": 0, "file": "../../x.png", "t": 0}\n')
    with pytest.raises(InputFileError, match=r"left/index\.jsonl:1: file '\.\./\.\./x\.png'"):
        FolderSource(root)
    (root / "left" / "index.jsonl").write_text('{"seq": 0, "file": "000000.png", "t": "a"}\n')
    with pytest.raises(InputFileError, match=r"left/index\.jsonl:1: t 'a' is not a finite"):
        FolderSource(root)


def test_replay_refuses_an_image_linked_out_of_its_folder(tmp_path):
    root = paired_folder(tmp_path / "rec")
    (tmp_path / "elsewhere.png").write_bytes((root / "left" / "000001.png").read_bytes())
    (root / "left" / "000001.png").unlink()
    os.symlink(tmp_path / "elsewhere.png", root / "left" / "000001.png")
    with pytest.raises(InputFileError, match=r"left/000001\.png: a link that resolves outside"):
        FolderSource(root)
    # a linked side folder is the user's choice, and is read
    os.symlink(root / "right", tmp_path / "right-elsewhere")
    (root / "left" / "000001.png").unlink()
    (root / "left" / "000001.png").write_bytes((tmp_path / "elsewhere.png").read_bytes())
    linked = tmp_path / "linked"
    linked.mkdir()
    os.symlink(root / "left", linked / "left")
    os.symlink(tmp_path / "right-elsewhere", linked / "right")
    with FolderSource(linked) as src:
        assert len(list(src)) == 2
