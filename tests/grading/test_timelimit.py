"""The time limit on the checker's work (lib.grading.timelimit): blocks that nest, re-arm the
timer around them, and say when the enclosing block's time is up."""

import signal
import threading
import time

import pytest

from lib.grading.timelimit import TimeLimit, time_is_up, time_limit


def test_time_limits_nest_and_restore_the_outer_one():
    start = time.monotonic()
    with pytest.raises(TimeLimit):
        with time_limit(0.5):
            with time_limit(5.0):  # the inner block cannot outlive the outer
                time.sleep(2.0)
    assert time.monotonic() - start < 1.5
    with time_limit(1.0):
        with pytest.raises(TimeLimit):
            with time_limit(0.05):
                time.sleep(0.5)
        time.sleep(0.1)  # the outer block's timer is re-armed, not fired early


def test_the_outer_block_is_still_limited_after_an_inner_block_ends():
    start = time.monotonic()
    with pytest.raises(TimeLimit):
        with time_limit(0.3):
            with time_limit(5.0):
                pass
            time.sleep(2.0)
    assert time.monotonic() - start < 1.5


def test_the_time_limit_is_a_base_exception_that_sympy_cannot_swallow():
    assert not issubclass(TimeLimit, Exception)
    with pytest.raises(TimeLimit):
        with time_limit(0.05):
            try:
                time.sleep(1.0)
            except Exception:  # what sympy does in places
                pass


def test_time_is_up_tells_an_inner_block_s_time_out_from_the_outer_one_s():
    assert not time_is_up()  # outside every block
    with time_limit(5.0):
        with pytest.raises(TimeLimit):
            with time_limit(0.05):
                time.sleep(0.5)
        assert not time_is_up()  # only the inner block's time ran out
    with pytest.raises(TimeLimit):
        with time_limit(0.2):
            try:
                with time_limit(5.0):
                    time.sleep(1.0)
            except TimeLimit:
                assert time_is_up()  # the outer block's deadline has passed
                raise
    assert not time_is_up()


def test_a_caller_s_timer_and_handler_are_restored_after_the_block():
    fired = []
    previous = signal.signal(signal.SIGALRM, lambda *args: fired.append(True))
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.5)
        with time_limit(5.0):
            time.sleep(0.1)
        remaining, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 0.2 < remaining < 0.45  # the caller's timer, minus the time spent in the block
        time.sleep(0.6)
        assert fired == [True]  # and its own handler, not TimeLimit
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def test_outside_the_main_thread_the_block_runs_without_a_limit():
    done = []

    def work():
        with time_limit(0.01):
            time.sleep(0.1)
        done.append(True)

    thread = threading.Thread(target=work)
    thread.start()
    thread.join(10)
    assert done == [True]
