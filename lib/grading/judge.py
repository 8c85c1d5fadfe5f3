"""The judge: parses and grades one answer's text at a time, each in a process of its own with
limits on memory and time, so that no answer — however it was made to blow up — costs the
other answers, the other students or the grader.

An answer's text comes from a student's kernel and is hostile until graded: :func:`wire.loads`
refuses what it can foresee, but sympy and the checker then work on whatever was accepted. So
one :class:`Judge` per grading worker starts a *judge server* (``python -I -B``: no user site,
no environment's PYTHON* settings), a single-threaded process that imports sympy, numpy and the
checker and loads the fingerprints once. For each answer the server **forks** a child (cheap: the
imports are shared; safe: the server has one thread) which sets ``RLIMIT_AS`` (the memory
limit), ``RLIMIT_CPU`` and an alarm, parses the text, grades it and writes the record to a pipe;
the server waits for it with a wall-clock limit and kills it at the limit. The grading worker
itself never forks.

:meth:`Judge.grade` returns a part's record ``{"verdict", "points", "max_points", "feedback",
"mistakes"}`` and never raises:

- text the wire refuses (too large, not what ``dumps`` writes, a blow-up it foresees): verdict
  ``missing``, with the refusal;
- an answer that exceeds the judge's memory or time, or whose child dies: ``undecided``, 0
  points, the feedback naming the limit — a person should look (the CSV's review column);
- a judge server that died is started again; one that stops answering is killed and started
  again.

>>> record = unjudged("1a", "undecided", "a person should look")
>>> record["verdict"], record["points"], record["max_points"]
('undecided', 0.0, 10)
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import math
import os
import resource
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

from lib.grading import registry

__all__ = ["DEFAULT_MEMORY_MB", "DEFAULT_SECONDS", "Judge", "unjudged"]

ROOT = Path(__file__).resolve().parents[2]
CHECKER = "lib.grading.checks"
#: Address space of one answer's child, MB: the server's own is about 400 (sympy, numpy, the
#: fingerprints), real answers need a few tens more.
DEFAULT_MEMORY_MB = 1500
#: Wall-clock seconds for one answer's parsing and checking: the checker's own limit
#: (checks.TIME_LIMIT, 10 s) with room for the parsing and a loaded machine.
DEFAULT_SECONDS = 30.0
START_SECONDS = 120.0  # importing sympy and the checker in a fresh server, on a loaded machine
_REPLY_MARGIN = 15.0  # seconds the worker waits for the server beyond the child's limit
_MEMORY_EXIT = 86  # a child's exit status: MemoryError, at the address-space limit
_READY = "READY"
_SEEN_ENTRIES = 5000  # records remembered per worker (a few kB each)
# numerical libraries must not start threads in the server: it forks
_THREADS = {name: "1" for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                                   "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS")}
_BOOT = ("import os, sys; sys.path[:0] = sys.argv[1].split(os.pathsep); "
         "from lib.grading.judge import _serve; sys.exit(_serve(sys.argv[2:]))")


def unjudged(key: str, verdict: str, feedback: str) -> dict:
    """The record of a part the judge gave no points: ``verdict`` and the reason."""
    known = registry.entry(key)
    return {"verdict": verdict, "points": 0.0, "max_points": known.points if known else 0,
            "feedback": feedback, "mistakes": []}


class JudgeUnavailable(RuntimeError):
    """The judge server could not be started (or did not say it was ready in time)."""


class Judge:
    """One grading worker's judge (a context manager): ``grade(key, text) -> record``.

    ``memory_mb`` and ``seconds`` bound one answer's child (address space; wall clock, and as
    much CPU time); ``checker`` is the module whose ``grade(key, answer, fingerprints)`` and
    ``load_fingerprints()`` the server uses, found also on ``path`` (tests give their own)."""

    def __init__(self, *, memory_mb: int = DEFAULT_MEMORY_MB, seconds: float = DEFAULT_SECONDS,
                 checker: str = CHECKER, path=(), log=None):
        if not isinstance(memory_mb, int) or memory_mb < 100:
            raise ValueError(f"memory_mb must be a whole number of MB, at least 100, "
                             f"got {memory_mb!r}")
        if not seconds > 0:
            raise ValueError(f"seconds must be greater than 0, got {seconds!r}")
        self.memory_mb, self.seconds, self.checker = memory_mb, float(seconds), checker
        self.path = [str(ROOT), *map(str, path)]
        self.log = log if log is not None else subprocess.DEVNULL
        self.server: subprocess.Popen | None = None
        self.buffer = b""
        self.seen: dict = {}  # (part, digest of the text) -> its record

    def __enter__(self) -> Judge:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- the answers
    def grade(self, key: str, text) -> dict:
        """The record of ``text`` (wire text) as the answer to part ``key``. Never raises."""
        from lib.grading import wire

        if not isinstance(text, str):
            return unjudged(key, "missing", f"answer_{key}: answer text refused: the text is a "
                                            f"{type(text).__name__}, not a str")
        if len(text) > wire.LIMITS["text_chars"]:  # refused before it travels anywhere
            return unjudged(key, "missing", f"answer_{key}: answer text refused: {len(text)} "
                                            f"characters (at most {wire.LIMITS['text_chars']})")
        # a verdict is a function of the part and the text alone: the same text (students who
        # derive the same expression the same way) is judged once per worker
        seen = (key, hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest())
        if seen in self.seen:
            return copy.deepcopy(self.seen[seen])
        request = (json.dumps({"key": key, "text": text}) + "\n").encode()
        problem = ""
        for _attempt in range(2):  # a server found dead, or dying now, is started again once
            try:
                self._start()
                self.server.stdin.write(request)
                self.server.stdin.flush()
                record = json.loads(self._reply(self.seconds + _REPLY_MARGIN))
            except (OSError, ValueError, JudgeUnavailable) as error:
                problem = str(error)
                self._stop()
                continue
            # not an undecided one: a limit hit on a loaded machine may not be hit again
            if isinstance(record, dict) and record.get("verdict") in ("correct", "wrong",
                                                                       "missing"):
                if len(self.seen) >= _SEEN_ENTRIES:
                    self.seen.pop(next(iter(self.seen)))
                self.seen[seen] = copy.deepcopy(record)
            return record
        return unjudged(key, "undecided", f"the grader's judge failed on this answer "
                                          f"({problem[:200]}); a person should look")

    def close(self) -> None:
        """Stop the server (it ends when its input does; it is killed if it does not)."""
        if self.server is not None:
            try:
                self.server.stdin.close()
                self.server.wait(timeout=self.seconds + 5)
            except (OSError, subprocess.TimeoutExpired):
                pass
            self._stop()

    # -- the server
    def _start(self) -> None:
        if self.server is not None and self.server.poll() is None:
            return
        self._stop()
        env = {**os.environ, **_THREADS}
        command = [sys.executable, "-I", "-B", "-c", _BOOT, os.pathsep.join(self.path),
                   "--memory", str(self.memory_mb), "--seconds", repr(self.seconds),
                   "--checker", self.checker]
        self.server = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                       stderr=self.log, cwd=ROOT, env=env,
                                       start_new_session=True)  # killed as one group
        self.buffer = b""
        try:
            ready = self._reply(START_SECONDS)
        except OSError as error:
            raise JudgeUnavailable(f"the judge server did not start: {error}") from None
        if ready != _READY:
            raise JudgeUnavailable(f"the judge server did not start: {ready[:200]!r}")

    def _reply(self, seconds: float) -> str:
        deadline = time.monotonic() + seconds
        out = self.server.stdout.fileno()
        while b"\n" not in self.buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise OSError(f"the judge server did not answer within {seconds:g} s")
            if select.select([out], [], [], min(remaining, 1.0))[0]:
                chunk = os.read(out, 1 << 16)
                if not chunk:
                    raise OSError(f"the judge server stopped (exit status "
                                  f"{self.server.wait()})")
                self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        return line.decode()

    def _stop(self) -> None:
        if self.server is None:
            return
        try:
            os.killpg(self.server.pid, signal.SIGKILL)
        except OSError:
            pass
        self.server.wait()
        for stream in (self.server.stdin, self.server.stdout):
            try:
                stream.close()
            except OSError:
                pass
        self.server = None


# ----------------------------------------------------------------------------- the server
def _serve(argv) -> int:
    """The judge server: requests (JSON lines ``{"key", "text"}``) on stdin, one record per
    line on stdout; each request judged in a forked child (:func:`_judge`)."""
    import argparse
    import gc

    parser = argparse.ArgumentParser(prog="judge server")
    parser.add_argument("--memory", type=int, required=True)
    parser.add_argument("--seconds", type=float, required=True)
    parser.add_argument("--checker", required=True)
    options = parser.parse_args(argv)
    # the replies get a descriptor of their own; anything else printed goes to stderr
    replies = os.fdopen(os.dup(1), "wb", buffering=0)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    import importlib

    import numpy  # noqa: F401  (imported once, shared by every child)
    import sympy  # noqa: F401

    from lib.grading import wire

    checker = importlib.import_module(options.checker)
    fingerprints = checker.load_fingerprints()
    if options.checker == CHECKER:  # the practice problems' fingerprints, read once
        from lib.grading import practice

        practice.keys()
    if options.checker == CHECKER:  # the book's own: trusted to judge its own answers
        _warm(wire, checker, fingerprints)
    gc.freeze()  # the children then do not copy the imported objects' pages to count them
    replies.write(f"{_READY}\n".encode())
    for line in sys.stdin.buffer:
        request = json.loads(line)
        key, text = str(request["key"]), request["text"]
        work = functools.partial(_verdict, wire, checker, key, text, fingerprints)
        record = _judge(work, key, options.memory, options.seconds, replies.fileno())
        replies.write((json.dumps(record, ensure_ascii=True) + "\n").encode())
    return 0


def warm_up_answers() -> dict:
    """One answer of each part's form, made here (never a student's), which the server judges
    itself before it forks anything: the first answer a process judges pays for sympy's caches
    and the checker's lazy set-up, and without this every forked child would be the first."""
    import sympy as sp

    from lib.symbols import ex1, fourbar, t

    a = [sp.Eq(q.diff(t, 2), 0) for q in (ex1.x1, ex1.y1, ex1.theta)]
    b = [sp.Eq(q.diff(t, 2), ex1.lam) for q in (ex1.x1, ex1.y1, ex1.x2, ex1.y2)]
    pins = {f"F_{p}": (0, 0) for p in "OABC"}
    return {
        "1a": a, "1b": b, "1c": a,
        "1d": {"a": a, "b": b, "b_implies_a": sp.zeros(3, 4),
               "a_implies_b": {"lam": 0, "C": sp.zeros(4, 3)}},
        "1e": {"a": a, "c": a, "c_implies_a": sp.eye(3), "a_implies_c": sp.eye(3)},
        "2a": sp.Eq(fourbar.tau, fourbar.m1 * fourbar.theta.diff(t, 2)),
        "2b": {"tau": fourbar.m1 * fourbar.theta.diff(t, 2), **pins},
    }


def _warm(wire, checker, fingerprints, seconds: int = 20) -> None:
    signal.signal(signal.SIGALRM, _no_more_warming)
    signal.alarm(seconds)  # a slow machine waits for its first answers instead
    try:
        for key, answer in warm_up_answers().items():
            _verdict(wire, checker, key, wire.dumps(answer), fingerprints)
    except Exception as error:  # only slower without it
        print(f"judge: warming up failed: {type(error).__name__}: {error}", file=sys.stderr)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, signal.SIG_DFL)


def _no_more_warming(signum, frame):
    raise TimeoutError("warming up took too long")


def _verdict(wire, checker, key: str, text: str, fingerprints) -> dict:
    """In the child: the text parsed and graded."""
    try:
        answer = wire.loads(text)
    except wire.WireError as error:
        return unjudged(key, "missing", f"answer_{key}: {error}")
    try:
        result = checker.grade(key, answer, fingerprints)
    except MemoryError:
        raise
    except Exception as error:  # a checker bug must not cost the student: a person decides
        return unjudged(key, "undecided", f"the checker failed on this answer "
                                          f"({type(error).__name__}: {str(error)[:200]})")
    record = {"verdict": str(result.verdict), "points": float(result.points),
              "max_points": int(result.max_points), "feedback": str(result.feedback),
              "mistakes": [str(m) for m in result.mistakes]}
    if record["verdict"] == "undecided" and "MemoryError" in record["feedback"]:
        raise MemoryError  # the checker's catch-all took it for an internal error
    return record


def _limit_message(what: str, memory_mb: int, seconds: float) -> str:
    limit = f"memory limit for one answer ({memory_mb} MB)" if what == "memory" \
        else f"time limit for one answer ({seconds:g} s)"
    return f"the grader's {limit} was exceeded while reading/checking it; a person should look"


def _judge(work, key: str, memory_mb: int, seconds: float, reply_fd: int) -> dict:
    """Run ``work()`` in a forked child under the limits; its record, or why there is none."""
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        status = 1
        try:
            os.close(read)
            os.close(reply_fd)
            limit = memory_mb * 2**20
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
            cpu = math.ceil(seconds) + 1
            resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
            resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
            signal.signal(signal.SIGALRM, signal.SIG_DFL)
            signal.alarm(math.ceil(seconds) + 2)  # should the server not kill it in time
            data = (json.dumps(work(), ensure_ascii=True)).encode()
            while data:
                data = data[os.write(write, data):]
            status = 0
        except MemoryError:
            status = _MEMORY_EXIT
        finally:
            os._exit(status)
    os.close(write)
    deadline = time.monotonic() + seconds
    chunks, timed_out = [], False
    try:
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                timed_out = True
                break
            if select.select([read], [], [], remaining)[0]:
                chunk = os.read(read, 1 << 16)
                if not chunk:
                    break
                chunks.append(chunk)
    finally:
        os.close(read)
    if timed_out:
        os.kill(pid, signal.SIGKILL)
    status = _wait(pid, max(deadline - time.monotonic(), 0) + 2)
    if timed_out or status in (-signal.SIGXCPU, -signal.SIGALRM):
        return unjudged(key, "undecided", _limit_message("time", memory_mb, seconds))
    if status == _MEMORY_EXIT:
        return unjudged(key, "undecided", _limit_message("memory", memory_mb, seconds))
    if status == 0:
        try:
            return json.loads(b"".join(chunks))
        except ValueError:
            pass
    how = f"signal {-status} ({signal.Signals(-status).name})" if status < 0 \
        else f"exit status {status}"
    return unjudged(key, "undecided", f"the grader's process reading/checking this answer died "
                                      f"({how}; near the memory limit of {memory_mb} MB, "
                                      f"perhaps); a person should look")


def _wait(pid: int, seconds: float) -> int:
    """The child's exit status (negative: the signal that ended it); killed after ``seconds``."""
    deadline = time.monotonic() + seconds
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return os.waitstatus_to_exitcode(status)
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            return os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
        time.sleep(0.005)
