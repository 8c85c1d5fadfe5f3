"""The submissions: which files the grader grades, under which student ids, and why the others
are not — nothing in a submissions folder is passed over without a word.

The arguments are notebooks and folders of them. The folders named on the command line are the
instructor's and are followed; **everything inside them, and every file named, is taken as it
is and never followed**:

- a regular file whose name ends in ``.ipynb`` — in any case: ``.IPYNB``, ``.Ipynb`` — is
  graded; its student id is the name without that suffix (where two coincide, the relative
  path without the suffix tells them apart); a regular file named on the command line is
  graded whatever its suffix;
- a symbolic link (a link to a classmate's notebook, or to ``/etc/shadow``), a folder inside
  the folder, a FIFO (reading one would block), a socket or a device, a name that is not
  valid UTF-8 or has control characters, or a notebook larger than the runner takes: a row
  of zero points with the reason (the ids and paths are ``os.fsdecode``'d: the output files
  show what is not UTF-8 escaped, :func:`lib.grading.report.visible`);
- any other regular file (``notes.txt``) is *skipped*: listed, with a warning, but no row;
- a hidden entry (a name starting with ``.``: ``.ipynb_checkpoints``, ``.DS_Store``) is
  skipped as well — editors and Jupyter leave them, students do not hand them in.

The runner then reads a notebook from a path that is not a link, and that no one else can
change: the accepted files' bytes are copied (opened with ``O_NOFOLLOW``, checked to be a
regular file with ``fstat``, read up to the size cap) into a private folder of the grader's.

>>> student_id("jdoe.IPYNB"), student_id("notes.txt")
('jdoe', 'notes.txt')
"""

from __future__ import annotations

import os
import stat
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["Entry", "Roster", "collect", "student_id", "student_ids"]

SUFFIX = ".ipynb"


@dataclass
class Entry:
    """One submission: ``copy`` (the private copy to grade) or ``reason`` (why it is not)."""

    student: str
    source: str  # the path, os.fsdecode'd (a name that is not UTF-8 holds surrogates)
    copy: Path | None = None
    reason: str | None = None


@dataclass
class Roster:
    entries: list[Entry] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)  # "path: why", for the JSON and stderr
    problems: list[str] = field(default_factory=list)  # arguments that name nothing


def student_id(name: str) -> str:
    """A file name without its ``.ipynb`` suffix, in any case."""
    return name[:-len(SUFFIX)] if name.lower().endswith(SUFFIX) and len(name) > len(SUFFIX) \
        else name


def student_ids(sources: list[str]) -> list[str]:
    """File names without the suffix; where two coincide, the paths (without it) tell them
    apart."""
    stems = [student_id(os.path.basename(s)) for s in sources]
    return [stem if stems.count(stem) == 1 else student_id(source)
            for stem, source in zip(stems, sources, strict=True)]


def _kind(mode: int) -> str | None:
    """What a non-regular file is, in words (None for a regular file)."""
    for test, name in ((stat.S_ISLNK, "a symbolic link (links are never followed)"),
                       (stat.S_ISDIR, "a folder inside the submissions folder"),
                       (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISSOCK, "a socket"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device")):
        if test(mode):
            return name
    return None if stat.S_ISREG(mode) else "not a regular file"


def _name_problem(name: bytes) -> str | None:
    try:
        text = name.decode("utf-8")
    except UnicodeDecodeError:
        return "the file name is not valid UTF-8"
    if any(ord(c) < 32 or ord(c) == 127 for c in text):
        return "the file name has control characters"
    return None


def _copy(path: bytes, into: Path, index: int, max_bytes: int) -> tuple[Path | None, str | None]:
    """The file's bytes copied into ``into``; or why not. Opened without following a link and
    without blocking on a FIFO, checked regular on the open descriptor (no race)."""
    flags = os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0)
    try:
        handle = os.open(path, flags)
    except OSError as error:
        if error.errno == getattr(os, "ELOOP", -1):
            return None, "a symbolic link (links are never followed)"
        return None, f"cannot be read ({error.strerror})"
    try:
        kind = _kind(os.fstat(handle).st_mode)
        if kind:
            return None, kind
        data, size = [], 0
        while size <= max_bytes:
            chunk = os.read(handle, min(1 << 20, max_bytes + 1 - size))
            if not chunk:
                break
            data.append(chunk)
            size += len(chunk)
    except OSError as error:
        return None, f"cannot be read ({error.strerror})"
    finally:
        os.close(handle)
    if size > max_bytes:
        return None, f"larger than the grader takes ({max_bytes // 2**20} MB)"
    target = into / f"{index:04d}{SUFFIX}"
    target.write_bytes(b"".join(data))
    return target, None


def collect(arguments, into: Path, max_bytes: int) -> Roster:
    """The submissions the arguments name, accepted ones copied into ``into`` (a private
    folder), in the order of the arguments (a folder's entries sorted by name)."""
    roster = Roster()
    found: list[tuple[bytes, bool]] = []  # (path, named on the command line)
    for argument in arguments:
        path = os.fsencode(argument)
        try:
            mode = os.lstat(path).st_mode
            if stat.S_ISLNK(mode) and stat.S_ISDIR(os.stat(path).st_mode):
                mode = stat.S_IFDIR  # a folder the instructor named may be a link to one
        except OSError:
            roster.problems.append(f"no such file or folder: {argument}")
            continue
        if not stat.S_ISDIR(mode):
            found.append((path, True))
            continue
        with os.scandir(path) as scan:
            names = sorted(entry.name for entry in scan)
        if not any(student_id(os.fsdecode(n)) != os.fsdecode(n) for n in names):
            roster.problems.append(f"no .ipynb files in the folder {argument}")
        found.extend((os.path.join(path, name), False) for name in names)
    sources = [os.fsdecode(p) for p, _ in found]
    ids = student_ids(sources)
    for index, ((path, named), source, student) in enumerate(zip(found, sources, ids,
                                                                 strict=True)):
        name = os.path.basename(path)
        problem = _name_problem(name)
        if name.startswith(b".") and not named:
            roster.skipped.append(f"{source}: hidden")
            continue
        try:
            kind = _kind(os.lstat(path).st_mode)
        except OSError as error:
            kind = f"cannot be read ({error.strerror})"
        if problem is None and kind is None and not named \
                and student_id(os.fsdecode(name)) == os.fsdecode(name):
            roster.skipped.append(f"{source}: not a notebook (.ipynb)")
            continue
        entry = Entry(student, source)
        entry.reason = problem or kind
        if entry.reason is None:
            entry.copy, entry.reason = _copy(path, into, index, max_bytes)
        if entry.reason:
            entry.reason = f"{source} is not graded: {entry.reason}"
        roster.entries.append(entry)
    return roster
