"""The grader's client of a kernel (lib/grading/kernel.py): it never reconnects, reads no
message larger than its limit, counts output without keeping it, and starts, runs and ends a
kernel in its sandbox."""

from __future__ import annotations

import pytest

from lib.grading import isolation, kernel
from lib.grading.kernel import KERNEL_ENV, Kernel, edition_copy
from tests.conftest import ROOT


def test_the_client_never_reconnects():
    """The kernel's socket folder is the student's: a symbolic link put there, followed through
    /proc/PID/root, would lead a reconnection to a host socket. The client connects once."""
    import zmq

    assert kernel._context().getsockopt(zmq.RECONNECT_IVL) == -1
    assert kernel._context().getsockopt(zmq.MAXMSGSIZE) == kernel.MAX_MESSAGE_BYTES


def test_the_kernel_gets_nothing_of_the_graders_environment(monkeypatch):
    monkeypatch.setenv("LIB_GRADE_TEST_TOKEN", "secret")
    assert "LIB_GRADE_TEST_TOKEN" not in KERNEL_ENV
    assert KERNEL_ENV["HOME"] == isolation.INSIDE_HOME and KERNEL_ENV["TMPDIR"] == "/tmp"


def test_the_edition_copy_holds_the_student_files_only():
    from lib.grading.edition import STUDENT_FILES

    folder = edition_copy(ROOT)
    assert edition_copy(ROOT) == folder  # once per process
    copied = {str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()}
    assert copied == {name for name in STUDENT_FILES
                      if not name.endswith(".ipynb") and (ROOT / name).is_file()}
    assert "lib/grading/sympy_text.py" in copied and "lib/grading/number_sizes.py" in copied


@pytest.mark.skipif(isolation.unavailable() is not None,
                    reason=f"no sandbox here: {isolation.unavailable()}")
def test_a_kernel_runs_code_in_its_sandbox_and_ends_with_it():
    running = Kernel(edition_copy(ROOT), isolation.Limits(memory=1024 * 2**20), 120,
                     isolate=True)
    try:
        assert running.start(60) is None
        outcome, _ = running.execute("answer = 6 * 7", 30, 1000, {"a": "answer"})
        assert (outcome.status, outcome.error) == ("done", None)
        assert outcome.reply["user_expressions"]["a"]["data"]["text/plain"] == "42"
        outcome, _ = running.execute("1 / 0", 30, 1000)
        assert outcome.status == "done" and outcome.error.startswith("ZeroDivisionError")
        flood = "import time\nfor _ in range(3000):\n    print('x' * 1000)\n    time.sleep(0.01)\n"
        outcome, size = running.execute(flood, 30, 1000)
        assert outcome.status == "output" and size > 1000  # stopped past its output budget
        assert running.interrupt()  # the flood is stopped, the kernel answers again
    finally:
        assert running.close() == []
    assert not running.alive()


@pytest.mark.skipif(isolation.unavailable() is not None,
                    reason=f"no sandbox here: {isolation.unavailable()}")
def test_a_check_in_the_sandbox_gives_chinese_feedback_from_the_editions_catalog():
    """The sandbox sees the edition copy only: lib.grading.language and its catalog are in it
    (and babel, in the kernel's environment), so a notebook in zh_CN gets Chinese feedback."""
    running = Kernel(edition_copy(ROOT), isolation.Limits(memory=1024 * 2**20), 120,
                     isolate=True)
    try:
        assert running.start(60) is None
        code = ("from lib.grading.language import set_language\n"
                "from lib.grading.checks import grade\n"
                "set_language('zh_CN')\n"
                "line = grade('1a', 'F = m a').line()\n")
        outcome, _size = running.execute(code, 60, 1000, {"line": "line"})
        assert (outcome.status, outcome.error) == ("done", None)
        line = outcome.reply["user_expressions"]["line"]["data"]["text/plain"]
        assert line[1:].startswith("✗ 1a — 0/10 分。answer_1a 是一个 Python 字符串"), line
    finally:
        assert running.close() == []
