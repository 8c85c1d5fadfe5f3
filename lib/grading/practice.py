"""The practice problems on the student's side: their symbols and their checks, from the
fingerprints file alone (``book/assignments/practice.json``: statements, symbol names, points,
hints and values at points — never a solution; :mod:`lib.problems.fingerprints` writes it).

A student gets a problem's symbols without its solution, in the order its statement declares
them, and checks an answer with the homework's own ``check`` (a problem's key is a part like
any other, :mod:`lib.grading.registry`):

>>> x, theta, M, m, l, g, F = symbols("cart_pendulum_lagrange")
>>> theta
theta(t)
>>> from lib.grading.checks import grade
>>> grade("cart_pendulum_lagrange", [theta.diff(t, 2)]).verdict
'wrong'

:func:`exercise` builds the :class:`~lib.grading.answers.Exercise` of a problem's declared
symbols, so that answers are read by the homework's machinery (names matched in every
spelling; what the problem does not have is named); :func:`grade_problem` judges an answer by
the problem's kind (:mod:`lib.grading.problem_kinds`).
"""

from __future__ import annotations

import functools
import json
from pathlib import Path

import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from lib.grading.answers import Exercise
from lib.grading.feedback import Result, Wrong
from lib.grading.language import N_, _
from lib.symbols import t

__all__ = ["PATH", "exercise", "grade_problem", "keys", "load", "problem", "statement",
           "symbols", "t"]

#: The roles whose symbols move: functions of time, with derivatives up to the second.
#: The practice fingerprints to read instead of the default (tests and tools set it); None: the
#: repository's book/assignments/practice.json, or the installed package's copy.
PATH = None
MOVING = ("angles", "coordinates")
#: The roles that enter without derivatives and may be plain symbols or functions of time.
FREE = ("multipliers", "unknowns")


def load(path=None) -> dict:
    """The practice fingerprints (cached per path; read-only), numbers as numpy arrays: by
    default ``book/assignments/practice.json``, or the installed package's copy
    (:func:`lib.grading.checks.assignment_file`)."""
    from lib.grading.checks import assignment_file  # checks imports this module

    return _load(str(Path(path or PATH or assignment_file("practice.json")).resolve()))


@functools.lru_cache(maxsize=8)
def _load(path: str) -> dict:
    from lib.grading.checks import arrays

    with open(path, encoding="utf-8") as file:
        return arrays(json.load(file))


def keys(data=None) -> tuple:
    """The problems' keys, or () when there is no fingerprints file."""
    try:
        data = load() if data is None else data
    except (OSError, ValueError):
        return ()
    return tuple(data["problems"])


def problem(key: str, data=None) -> dict:
    """One problem's entry of the fingerprints; a clear KeyError when there is none."""
    data = load() if data is None else data
    if key not in data["problems"]:
        raise KeyError(f"there is no practice problem {key!r}; the problems are "
                       f"{', '.join(data['problems'])}")
    return data["problems"][key]


def symbols(key: str, data=None) -> tuple:
    """The problem's symbols, in the order its statement declares them: coordinates and
    multipliers as functions of time, the others plain (masses and lengths positive)."""
    out = []
    for entry in problem(key, data)["symbols"]:
        name, role = entry["name"], entry["role"]
        if role in (*MOVING, "multipliers"):
            out.append(dynamicsymbols(name, real=True))
        elif role == "positive":
            out.append(sp.Symbol(name, positive=True))
        else:
            out.append(sp.Symbol(name, real=True))
    return tuple(out)


def statement(key: str, data=None) -> str:
    """The problem's title and statement, in Markdown."""
    entry = problem(key, data)
    return _("**{title}** ({points} points). {statement}").format(
        title=_(entry["title"]), points=f"{entry['max_points']:g}", statement=entry["statement"])


def exercise(key: str, data=None) -> Exercise:
    """The Exercise of a problem's declared symbols (cached)."""
    entry = problem(key, data)
    signature = json.dumps([entry["symbols"], entry["angles"]])
    return _exercise(key, signature)


@functools.lru_cache(maxsize=64)
def _exercise(key: str, signature: str) -> Exercise:
    declared, angles = json.loads(signature)
    parameters = [e["name"] for e in declared if e["role"] not in (*MOVING, *FREE)]
    functions = {e["name"]: 2 if e["role"] in MOVING else 0 for e in declared
                 if e["role"] in (*MOVING, *FREE)}
    aliases = {}
    multipliers = [e["name"] for e in declared if e["role"] == "multipliers"]
    if len(multipliers) == 1:  # LagrangesMethod names its multiplier lam1(t)
        aliases = {spelling: multipliers[0] for spelling in ("lam1", "lambda1", "lambda")
                   if spelling not in functions}
    return Exercise.declared(key, parameters, functions, aliases,
                             source=N_("in symbols({key})"), angles=angles)


def grade_problem(key: str, answer, data) -> Result:
    """Judge an answer to a practice problem by its kind (``motion``, ``quantities``,
    ``equivalence``). Raises Wrong or Undecided, as the homework's judges do."""
    from lib.grading import problem_kinds

    entry = problem(key, data)
    judge = problem_kinds.JUDGES.get(entry["kind"])
    if judge is None:
        raise Wrong(_("The problem {key} has a kind this checker does not know ({kind}); "
                      "update the student edition.").format(key=repr(key),
                                                           kind=repr(entry["kind"])))
    return judge(key, answer, data)
