"""The runner (lib/grading/runner.py): answers come out of band, after every cell, and a
notebook cannot make reading them cost more than a bounded time."""

from __future__ import annotations

import time

import pytest

from lib.grading import isolation, runner, wire
from tests.conftest import ROOT
from tests.grading.corpus import submissions

pytestmark = pytest.mark.skipif(isolation.unavailable() is not None,
                                reason=f"no sandbox here: {isolation.unavailable()}")

SLOW_ANSWER = """\
import time
class Slow(dict):  # every read-out of it takes a second
    def items(self):
        time.sleep(1)
        return super().items()
answer_2b = Slow(tau=1)
"""


def test_slow_answers_cannot_stretch_the_read_outs(tmp_path, monkeypatch):
    monkeypatch.setattr(runner, "READ_OUT_BUDGET", 3.0)
    notebook = submissions.Notebook("slow", (
        submissions.SETUP, submissions.CORRECT["1a"], SLOW_ANSWER, *["pass\n"] * 20))
    path = submissions.write(notebook, tmp_path, ROOT, tmp_path / "never")
    start = time.monotonic()
    submission = runner.run_submission(path, timeout=60, cell_timeout=30)
    assert time.monotonic() - start < 15  # not 20 cells x 1 s
    assert any("they are read at the end" in e for e in submission.errors)
    assert wire.loads(submission.texts["answer_2b"]) == {"tau": 1}  # still read, at the end
    assert "answer_1a" in submission.texts


@pytest.mark.parametrize("value, entry", [
    ({"status": "error", "ename": "NameError"}, {"missing": True}),
    ({"status": "ok", "data": {"text/plain": "'[1]'"}}, {"text": "[1]"}),
    ({"status": "ok", "data": {"text/plain": "(12000000,)"}}, "too large"),
    ({"status": "ok", "data": {"text/plain": "__import__('os')"}}, "not readable"),
    ({"status": "ok", "data": {"text/plain": "(" * 10000}}, "not readable"),
    ({"status": "ok", "data": "nonsense"}, "not readable"),
    ("not a dict", "not readable"),
])
def test_a_read_out_entry_is_taken_as_text_or_refused(value, entry):
    """The kernel's reply is untrusted: exactly a string literal, or the size marker."""
    parsed = runner.parse_read_out(value)
    if isinstance(entry, dict):
        assert parsed == entry
    else:
        assert entry in parsed["error"]
