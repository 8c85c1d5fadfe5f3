"""The submissions folder (lib.grading.roster): every entry is graded or accounted for — links
are never followed, what is not a regular file is named, odd names are shown escaped, any case
of .ipynb counts — and what is graded is a private copy of the bytes, not the path."""

import os
import socket
from pathlib import Path

import pytest

from lib.grading import roster

NOTEBOOK = b'{"cells": [], "metadata": {}, "nbformat": 4, "nbformat_minor": 5}'


@pytest.fixture
def folder(tmp_path):
    """A submissions folder with one of everything, and a classmate's notebook elsewhere."""
    hand_in = tmp_path / "hand-in"
    hand_in.mkdir()
    (hand_in / "ann.ipynb").write_bytes(NOTEBOOK)
    (hand_in / "BOB.IPYNB").write_bytes(NOTEBOOK)
    (hand_in / "cy.Ipynb").write_bytes(NOTEBOOK)
    (hand_in / "notes.txt").write_text("my notes")
    (hand_in / ".ipynb_checkpoints").mkdir()
    (hand_in / "old").mkdir()
    os.symlink(tmp_path / "hand-in" / "ann.ipynb", hand_in / "copycat.ipynb")
    os.symlink("/etc/shadow", hand_in / "shadow.ipynb")
    os.symlink("/etc/passwd", hand_in / "passwd")
    os.mkfifo(hand_in / "pipe.ipynb")
    with socket.socket(socket.AF_UNIX) as server:
        server.bind(str(hand_in / "sock.ipynb"))
    (hand_in / os.fsdecode(b"bad\xff.ipynb")).write_bytes(NOTEBOOK)
    (hand_in / "ctrl\x1bname.ipynb").write_bytes(NOTEBOOK)
    (hand_in / "=cmd.ipynb").write_bytes(NOTEBOOK)
    return hand_in


def _by_student(found):
    return {e.student: e for e in found.entries}


def test_every_entry_is_graded_or_given_a_reason(folder, tmp_path):
    private = tmp_path / "private"
    private.mkdir()
    found = roster.collect([str(folder)], private, 10**6)
    entries = _by_student(found)
    graded = {s for s, e in entries.items() if e.copy is not None}
    assert graded == {"ann", "BOB", "cy", "=cmd"}
    reasons = {s: e.reason for s, e in entries.items() if e.copy is None}
    assert set(reasons) == {"copycat", "shadow", "passwd", "pipe", "sock", "old",
                            "bad\udcff", "ctrl\x1bname"}
    for link in ("copycat", "shadow", "passwd"):
        assert "a symbolic link (links are never followed)" in reasons[link]
    assert "FIFO" in reasons["pipe"] and "socket" in reasons["sock"]
    assert "a folder inside the submissions folder" in reasons["old"]
    assert "not valid UTF-8" in reasons["bad\udcff"]
    assert "control characters" in reasons["ctrl\x1bname"]
    assert all(" is not graded: " in r for r in reasons.values())
    assert sorted(found.skipped) == [f"{folder}/.ipynb_checkpoints: hidden",
                                     f"{folder}/notes.txt: not a notebook (.ipynb)"]
    assert found.problems == []


def test_graded_notebooks_are_private_copies_of_the_bytes(folder, tmp_path):
    private = tmp_path / "private"
    private.mkdir()
    found = roster.collect([str(folder)], private, 10**6)
    copies = [e.copy for e in found.entries if e.copy is not None]
    assert all(c.parent == private and not c.is_symlink() for c in copies)
    assert all(c.read_bytes() == NOTEBOOK for c in copies)
    assert {p.name for p in private.iterdir()} == {c.name for c in copies}
    # the shadow file's content never reached the copies
    assert not any(b"root:" in p.read_bytes() for p in private.iterdir())


def test_files_named_on_the_command_line(folder, tmp_path):
    private = tmp_path / "private"
    private.mkdir()
    found = roster.collect([str(folder / "copycat.ipynb"), str(folder / "ann.ipynb"),
                            str(folder / "notes.txt"), str(tmp_path / "nope")], private, 10**6)
    entries = _by_student(found)
    assert "symbolic link" in entries["copycat"].reason
    assert entries["ann"].copy is not None
    assert entries["notes.txt"].copy is not None  # named: graded whatever its suffix
    assert found.problems == [f"no such file or folder: {tmp_path / 'nope'}"]


def test_a_notebook_over_the_size_cap_is_refused(tmp_path):
    (tmp_path / "big.ipynb").write_bytes(b" " * 2000)
    private = tmp_path / "private"
    private.mkdir()
    (entry,) = roster.collect([str(tmp_path / "big.ipynb")], private, 1000).entries
    assert entry.copy is None and "larger than the grader takes" in entry.reason
    assert list(private.iterdir()) == []


def test_a_folder_without_notebooks_is_a_problem(tmp_path):
    (tmp_path / "empty").mkdir()
    found = roster.collect([str(tmp_path / "empty")], tmp_path, 1000)
    assert found.entries == [] and "no .ipynb files in the folder" in found.problems[0]


def test_student_ids_come_from_file_names():
    assert roster.student_ids(["a/jdoe.ipynb", "b/jdoe.IPYNB", "b/ann.ipynb"]) == \
        ["a/jdoe", "b/jdoe", "ann"]
    assert roster.student_id(".ipynb") == ".ipynb" and roster.student_id("x.ipynb") == "x"
    assert Path(roster.student_id("dir/x.Ipynb")).name == "x"


def test_the_copy_itself_never_follows_a_link(folder, tmp_path):
    """Should a file become a link between the check and the copy, the copy refuses it: it is
    opened with O_NOFOLLOW and checked on the open descriptor."""
    private = tmp_path / "private"
    private.mkdir()
    for name in ("copycat.ipynb", "shadow.ipynb"):
        copy, reason = roster._copy(os.fsencode(folder / name), private, 0, 10**6)
        assert copy is None and "symbolic link" in reason
    copy, reason = roster._copy(os.fsencode(folder / "pipe.ipynb"), private, 1, 10**6)
    assert copy is None and "FIFO" in reason  # and it did not block
    assert list(private.iterdir()) == []
