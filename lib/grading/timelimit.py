"""The time limit on the checker's work: a block that raises :class:`TimeLimit` when its time is up.

Every sympy call on an answer runs inside one: :func:`lib.grading.checks.grade` opens it for
the whole check, and a proof's symbolic confirmation opens a shorter one inside it
(:mod:`lib.grading.proofs`). It uses SIGALRM, so it limits the main thread of a Unix process
only; blocks nest, an inner one never outliving the one around it.

>>> with time_limit(5):
...     time_is_up()
False
"""

from __future__ import annotations

import signal
import threading
import time
from contextlib import contextmanager

__all__ = ["TimeLimit", "time_is_up", "time_limit"]


class TimeLimit(BaseException):
    """Raised inside a :func:`time_limit` block when its time is up.

    A BaseException, so that sympy's own ``except Exception`` clauses cannot swallow it."""


_deadlines: list[float] = []


def _on_alarm(signum, frame):
    raise TimeLimit("time limit")


@contextmanager
def time_limit(seconds: float):
    """Raise :class:`TimeLimit` in the block after ``seconds`` (wall clock).

    Uses SIGALRM, so it works in the main thread of a Unix process; elsewhere the block runs
    without a limit. Blocks nest: an inner block never outlives the outer one, and a timer that
    was armed before (by a caller) is restored afterwards.

    >>> with time_limit(5):
    ...     sum(range(10))
    45
    """
    if threading.current_thread() is not threading.main_thread() or not hasattr(
            signal, "setitimer"):
        yield
        return
    start = time.monotonic()
    deadline = start + seconds
    outer = _deadlines[-1] if _deadlines else None
    if outer is not None:
        deadline = min(deadline, outer)
    previous_handler = signal.signal(signal.SIGALRM, _on_alarm)
    previous_timer, _ = signal.setitimer(signal.ITIMER_REAL, max(deadline - start, 1e-4))
    _deadlines.append(deadline)
    try:
        yield
    finally:
        _disarm()
        _deadlines.pop()
        signal.signal(signal.SIGALRM, previous_handler)
        now = time.monotonic()
        if outer is not None:  # the enclosing block keeps its own deadline
            signal.setitimer(signal.ITIMER_REAL, max(outer - now, 1e-4))
        elif previous_timer > 0:  # a caller's timer, minus the time spent here
            signal.setitimer(signal.ITIMER_REAL, max(previous_timer - (now - start), 1e-4))


def _disarm():
    """Stop the timer, even if its alarm goes off while we do (it is then ignored)."""
    while True:
        try:
            signal.setitimer(signal.ITIMER_REAL, 0)
            return
        except TimeLimit:
            continue


def time_is_up() -> bool:
    """Whether the innermost open :func:`time_limit` block has run out of time (False outside
    every block). Right after an inner block's :class:`TimeLimit`, it tells whether the block
    around it is out of time too."""
    return bool(_deadlines) and time.monotonic() >= _deadlines[-1]
