"""Two pieces of a frame's work side by side (stereo.concurrent.both)."""

import threading

import pytest

from stereo.concurrent import both


def test_both_returns_each_result_in_order():
    assert both(lambda: "first", lambda: 2) == ("first", 2)


def test_both_runs_the_two_at_the_same_time():
    # each waits for the other at the barrier: run one after the other, the first would time out
    meet = threading.Barrier(2, timeout=5)
    assert both(meet.wait, meet.wait) in {(0, 1), (1, 0)}


@pytest.mark.parametrize("which", ["first", "second"])
def test_an_exception_of_either_reaches_the_caller_after_both_ended(which):
    ended = []

    def fail():
        raise KeyError(which)

    def work():
        ended.append(True)
        return 1

    calls = (fail, work) if which == "first" else (work, fail)
    with pytest.raises(KeyError, match=which):
        both(*calls)
    assert ended == [True]
