"""stereo.outputs and stereo.atomic: output locations checked first, a command's outputs published
all or nothing, signals as Ctrl-C, the umask read without changing it."""

from __future__ import annotations

import os
import signal
import threading
from pathlib import Path

import pytest

from stereo import atomic
from stereo.atomic import (
    Interrupted,
    OutputSet,
    StagedOutput,
    discard,
    interrupt_on_signals,
    publish,
    staged_path,
    write_bytes_atomic,
    write_text_atomic,
)
from stereo.errors import OutputError
from stereo.outputs import check_outputs, file_output, folder_output


def listing(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


# -- check_outputs ---------------------------------------------------------------------------------
def test_check_outputs_accepts_new_files_reusable_folders_and_missing_options(tmp_path):
    (tmp_path / "ros").mkdir()
    (tmp_path / "ros" / "old.yaml").write_text("x")
    check_outputs([file_output("--out", tmp_path / "new" / "deeper" / "c.yaml", (".yaml",)),
                   file_output("--png", None, (".png",)),
                   folder_output("--ros-dir", tmp_path / "ros", reuse=True),
                   folder_output("--report", tmp_path / "fresh")])
    assert listing(tmp_path) == ["ros", "ros/old.yaml"]  # created nothing


@pytest.mark.parametrize(("output", "message"), [
    (file_output("--out", "d", (".pfm", ".png")), "--out d: expected a file ending in .pfm or "
                                                  ".png"),
    (file_output("--out", "dir/x.yaml"), "--out dir/x.yaml: is a folder"),
    (file_output("--out", "file/x.yaml"), "--out file/x.yaml: file is a file, not a folder"),
    (file_output("--out", "file/a/b/x.yaml"), "file is a file, not a folder"),
    (folder_output("--out", "file"), "--out file: exists and is a file, not a folder"),
    (folder_output("--out", "full"), "--out full: exists and is not an empty folder"),
    (file_output("--out", "/dev/null"), "--out /dev/null: exists and is not a regular file"),
])
def test_check_outputs_names_the_option_path_and_problem(tmp_path, monkeypatch, output, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dir" / "x.yaml").mkdir(parents=True)
    (tmp_path / "file").write_text("x")
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "f").write_text("x")
    before = listing(tmp_path)
    with pytest.raises(OutputError) as err:
        check_outputs([output])
    assert message in str(err.value)
    assert listing(tmp_path) == before


def test_check_outputs_refuses_one_file_twice_and_an_input(tmp_path):
    a = tmp_path / "a.pfm"
    with pytest.raises(OutputError, match=r"--depth .*a\.pfm: --out writes there too"):
        check_outputs([file_output("--out", a), file_output("--depth", tmp_path / "." / "a.pfm")])
    a.write_text("input")
    with pytest.raises(OutputError, match="is one of the inputs"):
        check_outputs([file_output("--out", a)], inputs=[None, str(a)])


@pytest.mark.skipif(os.geteuid() == 0, reason="root ignores permissions")
def test_check_outputs_refuses_a_read_only_folder(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        with pytest.raises(OutputError, match="permission denied"):
            check_outputs([file_output("--out", ro / "x.yaml")])
        with pytest.raises(OutputError, match="permission denied"):
            check_outputs([folder_output("--out", ro / "sub")])
    finally:
        ro.chmod(0o755)


# -- OutputSet -------------------------------------------------------------------------------------
def test_output_set_publishes_every_output_together_at_the_end(tmp_path):
    with OutputSet() as outputs:
        write_text_atomic(tmp_path / "a.txt", "a")
        write_bytes_atomic(tmp_path / "sub" / "b.bin", b"b")
        frames = outputs.folder(tmp_path / "frames")
        write_text_atomic(frames / "left" / "0.txt", "0")  # straight into the staged folder
        assert not (tmp_path / "a.txt").exists() and not (tmp_path / "frames").exists()
        assert (frames / "left" / "0.txt").read_text() == "0"
    assert listing(tmp_path) == ["a.txt", "frames", "frames/left", "frames/left/0.txt", "sub",
                                 "sub/b.bin"]
    assert (tmp_path / "a.txt").read_text() == "a"
    assert (tmp_path / "frames").stat().st_mode & 0o777 == 0o777 & ~atomic._umask()


@pytest.mark.parametrize("error", [RuntimeError("boom"), KeyboardInterrupt(),
                                   Interrupted(signal.SIGTERM)])
def test_output_set_discards_everything_on_an_error(tmp_path, error):
    (tmp_path / "a.txt").write_text("old")
    with pytest.raises(type(error)), OutputSet() as outputs:
        write_text_atomic(tmp_path / "a.txt", "new")
        write_text_atomic(tmp_path / "new" / "deeper" / "b.txt", "b")
        write_text_atomic(outputs.folder(tmp_path / "frames") / "x.txt", "x")
        raise error
    assert listing(tmp_path) == ["a.txt"]  # the folders made for staging are gone too
    assert (tmp_path / "a.txt").read_text() == "old"


def test_output_set_publishes_a_folder_onto_an_empty_one(tmp_path):
    (tmp_path / "out").mkdir()
    with OutputSet() as outputs:
        (outputs.folder(tmp_path / "out") / "f").write_text("f")
    assert listing(tmp_path) == ["out", "out/f"]


def test_a_write_failing_in_the_set_names_the_final_path_and_leaves_nothing(tmp_path):
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match=r"file/c.ply: cannot write: Not a directory"), \
            OutputSet():
        write_text_atomic(tmp_path / "d.pfm", "d")
        write_text_atomic(tmp_path / "file" / "c.ply", "c")
    assert listing(tmp_path) == ["file"]


class Writer(StagedOutput):
    """A writer that owns its file, as the Rerun recorder and the video writer do."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.tmp = staged_path(path, suffix=".mp4")

    def close(self) -> None:
        self.tmp.write_text("video")
        publish(self.tmp, self.path)

    def abort(self) -> None:
        discard(self.tmp)


def test_staged_output_writers_join_the_set(tmp_path):
    with OutputSet():
        with Writer(tmp_path / "v.mp4"):
            pass
        with pytest.raises(RuntimeError), Writer(tmp_path / "dropped.mp4"):
            raise RuntimeError  # aborted: the set forgets it
        assert listing(tmp_path)[0].startswith(".v.mp4.")  # staged, not yet published
    assert listing(tmp_path) == ["v.mp4"]


def test_a_nested_set_joins_the_outer_one(tmp_path):
    with pytest.raises(RuntimeError), OutputSet():
        with OutputSet():
            write_text_atomic(tmp_path / "inner.txt", "i")
        raise RuntimeError
    assert listing(tmp_path) == []


def test_without_a_set_writes_publish_at_once(tmp_path):
    write_text_atomic(tmp_path / "a.txt", "a")
    with pytest.raises(OutputError, match="cannot write"):
        write_text_atomic(tmp_path / "a.txt" / "b.txt", "b")
    assert listing(tmp_path) == ["a.txt"]


# -- umask ---------------------------------------------------------------------------------------
def test_the_umask_is_read_without_changing_it_so_threads_agree(tmp_path, monkeypatch):
    previous = os.umask(0o027)
    try:
        def no_umask(mask: int) -> int:
            raise AssertionError("os.umask changes it for every thread")

        monkeypatch.setattr(os, "umask", no_umask)
        assert atomic._umask() == 0o027

        def write(i: int) -> None:
            for k in range(50):
                write_text_atomic(tmp_path / f"t{i}" / f"{k}.txt", "x")

        threads = [threading.Thread(target=write, args=(i,)) for i in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        modes = {p.stat().st_mode & 0o777 for p in tmp_path.rglob("*.txt")}
        assert modes == {0o640}
    finally:
        monkeypatch.undo()
        os.umask(previous)


# -- signals -------------------------------------------------------------------------------------
@pytest.fixture
def default_signals():
    """SIGTERM and SIGHUP at their defaults for the test, as in a fresh ``stereonav`` process
    (an earlier test's library, Ray for one, may have installed handlers of its own)."""
    signums = (signal.SIGTERM, signal.SIGHUP)
    previous = {s: signal.signal(s, signal.SIG_DFL) for s in signums}
    yield
    for s, handler in previous.items():
        signal.signal(s, handler)


@pytest.mark.usefixtures("default_signals")
def test_sigterm_and_sighup_raise_interrupted_and_handlers_come_back():
    before = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGHUP)}
    for signum in (signal.SIGTERM, signal.SIGHUP):
        with pytest.raises(Interrupted) as exc, interrupt_on_signals():
            os.kill(os.getpid(), signum)
            for _ in range(1000):  # the handler runs between bytecodes
                pass
        assert exc.value.signum == signum and isinstance(exc.value, KeyboardInterrupt)
    assert {s: signal.getsignal(s) for s in before} == before


@pytest.mark.usefixtures("default_signals")
def test_a_signal_waits_for_a_publish_and_a_second_sigterm_is_ignored(tmp_path):
    with pytest.raises(Interrupted), interrupt_on_signals():
        with atomic.signals_deferred():
            os.kill(os.getpid(), signal.SIGTERM)
            for _ in range(1000):
                pass
            (tmp_path / "reached").write_text("the block went on")
        pytest.fail("the deferred signal is raised when the block ends")
    assert (tmp_path / "reached").exists()
    with pytest.raises(Interrupted), interrupt_on_signals():
        try:
            os.kill(os.getpid(), signal.SIGTERM)
            for _ in range(1000):
                pass
        finally:  # the clean-up of the first is not interrupted by a second one
            os.kill(os.getpid(), signal.SIGTERM)
            for _ in range(1000):
                pass
            (tmp_path / "cleaned").write_text("x")
    assert (tmp_path / "cleaned").exists()


def test_an_ignored_signal_stays_ignored():
    previous = signal.signal(signal.SIGHUP, signal.SIG_IGN)
    try:
        with interrupt_on_signals():
            assert signal.getsignal(signal.SIGHUP) is signal.SIG_IGN  # nohup
        assert signal.getsignal(signal.SIGHUP) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGHUP, previous)


def test_an_os_error_nothing_caught_is_one_line_and_exit_2(monkeypatch, capsys):
    import stereo.cli.disparity as disparity
    from stereo.console import main

    def measure(args):
        raise PermissionError(13, "Permission denied", "x.png")

    monkeypatch.setattr(disparity, "run_measure", measure)
    assert main(["measure", "l.png", "r.png", "--calib", "c.yaml", "--points", "1,2",
                 "3,4"]) == 2
    assert capsys.readouterr().err == "stereonav measure: error: x.png: Permission denied\n"
