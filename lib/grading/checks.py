"""The graded checks: an answer judged by what it means, against fingerprints.

:func:`check` prints a one-line verdict in the student's notebook; :func:`grade` returns it as a
:class:`Result` for the instructor's grader. Neither raises for any answer. What the answers
are and how they are judged is the package's docstring (:mod:`lib.grading`); in short, an
answer is evaluated at the seeded points of the fingerprints (:func:`load_fingerprints`:
values of the reference, never its expressions, made by :mod:`lib.grading.fingerprints`),
solved there for its unknowns, and compared. Known mistakes are recognised by their own
fingerprints — the mistaken formulation's values at the same points — and named.

>>> from lib.symbols import ex1, t
>>> r = grade("1a", [ex1.x1.diff(t, 2)])     # one equation where three are needed
>>> r.verdict, r.points
('wrong', 0)
>>> check("1a", "F = m a")
✗ 1a — 0/10 points. answer_1a is a Python string ('F = m a'): write sympy expressions (not
text in quotes), e.g. [sp.Eq(lhs, rhs), ...] with the symbols of lib.symbols.

Every sympy call on an answer runs under a time limit (:func:`time_limit`); when it runs out,
the verdict is ``"undecided"`` and a human looks at the answer.

This module is the entry point; the work is done by the modules it dispatches to, one per
responsibility: :mod:`lib.grading.answers` (an answer read as residuals in the exercise's
placeholders), :mod:`lib.grading.evaluation` (their numbers at the points, solved and
compared), :mod:`lib.grading.equations` (1a–1c, 2a), :mod:`lib.grading.proofs` (1d, 1e),
:mod:`lib.grading.forces` (2b), :mod:`lib.grading.feedback` (the verdict and its words) and
:mod:`lib.grading.timelimit`.
"""

from __future__ import annotations

import functools
import json
import os
from pathlib import Path

import numpy as np

import lib
from lib import homework
from lib.grading import practice, registry
from lib.grading.equations import grade_2a, grade_motion
from lib.grading.feedback import Result, Undecided, Wrong, fill, text_of
from lib.grading.forces import grade_2b
from lib.grading.language import _
from lib.grading.proofs import grade_1d, grade_1e
from lib.grading.timelimit import TimeLimit, time_limit

__all__ = [
    "ASSIGNMENTS",
    "JUDGES",
    "PACKAGED_ASSIGNMENTS",
    "PARTS",
    "TIME_LIMIT",
    "WIDTH",
    "Result",
    "TimeLimit",
    "arrays",
    "assignment_file",
    "check",
    "grade",
    "load_fingerprints",
    "time_limit",
]

#: Set in a graded kernel's environment: :func:`check` then only prints a line.
QUIET_VARIABLE = "LIB_GRADING_QUIET"
#: The parts, in the homework's order.
PARTS = tuple(p.key for p in homework.PARTS)
#: Characters per line of check()'s output: a notebook cell's width, so it does not scroll.
WIDTH = 92
#: Seconds of work one :func:`grade` call may take; then the verdict is "undecided".
TIME_LIMIT = 10.0

#: The assignment's data (the fingerprints of the homework and of the practice problems): the
#: repository's folder, where :mod:`lib.problems.fingerprints` writes them and from which the
#: student edition ships them; and the copy an installed package carries (``pip install .``:
#: setup.py copies the files into the wheel; git holds them once).
ASSIGNMENTS = Path(lib.__file__).resolve().parents[1] / "book" / "assignments"
PACKAGED_ASSIGNMENTS = Path(__file__).resolve().parent / "assignments"


# =========================================================================== fingerprints
def assignment_file(name: str, folders=(ASSIGNMENTS, PACKAGED_ASSIGNMENTS)) -> Path:
    """The assignment's data file ``name``: the repository's (``book/assignments/``) when this
    ``lib`` sits in a clone or in the student edition, else the installed package's copy.

    >>> assignment_file("fingerprints.json").name
    'fingerprints.json'
    """
    for folder in folders:
        if (folder / name).is_file():
            return folder / name
    raise FileNotFoundError(
        f"{name} is in none of {', '.join(map(str, folders))}: in a clone of the book's "
        "repository, write it with `python -m lib.problems.fingerprints`; an installed package "
        "built without it is broken: install it again from the repository (`pip install .`)")


def load_fingerprints(path=None) -> dict:
    """The fingerprints (``book/assignments/fingerprints.json`` by default, or the installed
    package's copy: :func:`assignment_file`), their number lists as numpy arrays. Cached per
    path: treat the result as read-only."""
    path = assignment_file("fingerprints.json") if path is None else Path(path)
    return _load(str(path.resolve()))


@functools.lru_cache(maxsize=8)
def _load(path: str) -> dict:
    with open(path, encoding="utf-8") as file:
        return arrays(json.load(file))


def arrays(value):
    """JSON values with their number lists as numpy arrays."""
    if isinstance(value, dict):
        return {k: arrays(v) for k, v in value.items()}
    if isinstance(value, list) and value and all(isinstance(x, (int, float)) for x in value):
        return np.array(value, dtype=float)
    if isinstance(value, list):
        return [arrays(v) for v in value]
    return value


# =========================================================================== the verdicts
def grade(part: str, answer, fingerprints: dict | None = None) -> Result:
    """Judge ``answer`` to ``part`` ("1a" ... "2b", or a practice problem's key:
    :mod:`lib.grading.registry`) against the fingerprints (default: :func:`load_fingerprints`,
    and for a problem :func:`lib.grading.practice.load`; a practice fingerprints dict may be
    given instead). Never raises: a malformed answer is ``wrong`` with the reason,
    a time-out or an internal failure ``undecided``; an unknown part is ``wrong`` with a list
    of the parts."""
    problems = fingerprints if isinstance(fingerprints, dict) and "problems" in fingerprints \
        else None
    try:
        known = registry.entry(part, problems)
    except (KeyError, TypeError):
        known = None
    if known is None:
        label = part[:40] if isinstance(part, str) else type(part).__name__
        others = practice.keys(problems)
        text = _("There is no part {part}; the parts are {parts}, and the practice problems "
                 "{problems}.") if others else _("There is no part {part}; the parts are {parts}.")
        return Result(label, "wrong", 0, 0, text.format(part=repr(label), parts=", ".join(PARTS),
                                                        problems=", ".join(others)))
    max_points = known.points
    try:
        with time_limit(TIME_LIMIT):
            if not known.homework:
                return practice.grade_problem(part, answer, problems or practice.load())
            fp = load_fingerprints() if fingerprints is None else fingerprints
            judge = JUDGES.get(known.kind)
            if judge is None:
                raise ValueError(f"the fingerprints name no known judge for part {part}")
            return judge(part, answer, fp)
    except TimeLimit:
        return Result(part, "undecided", 0, max_points,
                      _("The check ran out of time ({seconds} s) on this answer; a human will "
                        "look at it. (Very long expressions are slow to check: simplify "
                        "them.)").format(seconds=f"{TIME_LIMIT:g}"))
    except Wrong as wrong:
        return Result(part, "wrong", 0, max_points, wrong.message, wrong.mistakes)
    except Undecided as undecided:
        return Result(part, "undecided", 0, max_points, str(undecided))
    except (OSError, ValueError, KeyError, TypeError) as error:
        if fingerprints is None and not _fingerprints_readable():
            return Result(part, "undecided", 0, max_points,
                          _("The check data (fingerprints) cannot be read: {error}.").format(
                              error=error))
        return _internal_error(part, max_points, error)
    except Exception as error:  # the check must not crash, whatever the answer does
        return _internal_error(part, max_points, error)


def _internal_error(part, max_points, error) -> Result:
    return Result(part, "undecided", 0, max_points,
                  _("The checker could not judge this answer (internal error: {kind}: "
                    "{error}); a human will look at it.").format(
                      kind=type(error).__name__, error=text_of(error)[:200]))


def _fingerprints_readable() -> bool:
    try:
        load_fingerprints()
        return True
    except (OSError, ValueError):
        return False


def check(part: str, answer) -> None:
    """Print the verdict on ``answer``: ✓/✗/? with the points and feedback (a check cell),
    wrapped to the width of a notebook cell (continuation lines indented).

    In a graded run (``LIB_GRADING_QUIET`` set in the kernel's environment by the grader) it
    only prints a line: the grader judges the answers itself, outside the notebook."""
    if os.environ.get(QUIET_VARIABLE):
        print(_("check({part}): not run here; the grader checks the answers after the "
                "notebook").format(part=repr(part)))
        return
    try:
        print(fill(grade(part, answer).line(), width=WIDTH))
    except BaseException as error:
        if isinstance(error, KeyboardInterrupt):
            raise
        label = part if isinstance(part, str) else "?"
        print(_("? {part} — the check failed ({kind}); ask your instructor.").format(
            part=label, kind=type(error).__name__))


#: The homework's judges, by the name a part file gives (``Problem.judge``): each takes the
#: part's key, the answer and the fingerprints. The practice problems' generic judges are
#: :data:`lib.grading.problem_kinds.JUDGES`.
JUDGES = {
    "exercise1_motion": grade_motion,
    "exercise1_proof": lambda part, answer, fp: {"1d": grade_1d, "1e": grade_1e}[part](answer, fp),
    "fourbar_torque": lambda part, answer, fp: grade_2a(answer, fp),
    "fourbar_forces": lambda part, answer, fp: grade_2b(answer, fp),
}
