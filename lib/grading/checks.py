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
"""

from __future__ import annotations

import difflib
import functools
import json
import os
import signal
import textwrap
import threading
import time
import unicodedata
from collections.abc import Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.polys.fields import sfield

import lib
from lib import homework
from lib.grading import linkage
from lib.symbols import DERIVATIVE_SUFFIX, ex1, fourbar

__all__ = [
    "PARTS",
    "TIME_LIMIT",
    "WIDTH",
    "Result",
    "TimeLimit",
    "check",
    "grade",
    "load_fingerprints",
    "time_limit",
]

#: Set in a graded kernel's environment: :func:`check` then only prints a line.
QUIET_VARIABLE = "LIB_GRADING_QUIET"
#: The parts, in the homework's order.
PARTS = tuple(p.key for p in homework.PARTS)
#: Seconds of work one :func:`grade` call may take; then the verdict is "undecided".
#: Characters per line of check()'s output: a notebook cell's width, so it does not scroll.
WIDTH = 92
TIME_LIMIT = 10.0
#: Seconds for the symbolic confirmation of one identity of 1d or 1e.
CONFIRM_TIME = 0.3
#: Answers with more nodes than this are refused (simplify them first).
MAX_SIZE = 200_000
#: More equations or entries than this in one answer are refused.
MAX_ENTRIES = 60

_DEFAULT_PATH = Path(lib.__file__).resolve().parents[1] / "book" / "assignments" / \
    "fingerprints.json"


# =========================================================================== the result
@dataclass(frozen=True)
class Result:
    """The verdict on one answer: ``correct``, ``wrong`` or ``undecided`` (flagged for a human),
    the points, and feedback that names any recognised mistake (``mistakes``: their ids)."""

    part: str
    verdict: str  # "correct" | "wrong" | "undecided"
    points: float
    max_points: int
    feedback: str
    mistakes: tuple[str, ...] = ()

    def line(self) -> str:
        """The one-line summary a check cell prints."""
        if self.verdict == "undecided":
            return (f"? {self.part} — undecided (flagged for a human), "
                    f"{_number(self.points)}/{self.max_points} points so far. {self.feedback}")
        mark = "✓" if self.verdict == "correct" else "✗"
        return f"{mark} {self.part} — {_number(self.points)}/{self.max_points} points. " \
               f"{self.feedback}"


def _number(x) -> str:
    return f"{x:g}"


# =========================================================================== time limit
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


# =========================================================================== fingerprints
def load_fingerprints(path=None) -> dict:
    """The fingerprints (``book/assignments/fingerprints.json`` by default), their number lists
    as numpy arrays. Cached per path: treat the result as read-only."""
    path = _DEFAULT_PATH if path is None else Path(path)
    return _load(str(path.resolve()))


@functools.lru_cache(maxsize=8)
def _load(path: str) -> dict:
    with open(path, encoding="utf-8") as file:
        return _arrays(json.load(file))


def _arrays(value):
    if isinstance(value, dict):
        return {k: _arrays(v) for k, v in value.items()}
    if isinstance(value, list) and value and all(isinstance(x, (int, float)) for x in value):
        return np.array(value, dtype=float)
    if isinstance(value, list):
        return [_arrays(v) for v in value]
    return value


# =========================================================================== the verdicts
class _Wrong(Exception):
    """The answer is wrong (or malformed): the message says why."""

    def __init__(self, message, mistakes=()):
        super().__init__(message)
        self.message, self.mistakes = message, tuple(mistakes)


class _Undecided(Exception):
    """The check cannot decide: flagged for a human."""


def grade(part: str, answer, fingerprints: dict | None = None) -> Result:
    """Judge ``answer`` to ``part`` ("1a" ... "2b") against the fingerprints (default:
    :func:`load_fingerprints`). Never raises: a malformed answer is ``wrong`` with the reason,
    a time-out or an internal failure ``undecided``; an unknown part is ``wrong`` with a list
    of the parts."""
    if not isinstance(part, str) or part not in PARTS:
        label = part[:20] if isinstance(part, str) else type(part).__name__
        return Result(label, "wrong", 0, 0,
                      f"There is no part {label!r}; the parts are {', '.join(PARTS)}.")
    max_points = homework.part(part).points
    try:
        with time_limit(TIME_LIMIT):
            fp = load_fingerprints() if fingerprints is None else fingerprints
            return _GRADERS[part](answer, fp)
    except TimeLimit:
        return Result(part, "undecided", 0, max_points,
                      f"The check ran out of time ({TIME_LIMIT:g} s) on this answer; a human "
                      "will look at it. (Very long expressions are slow to check: simplify "
                      "them.)")
    except _Wrong as wrong:
        return Result(part, "wrong", 0, max_points, wrong.message, wrong.mistakes)
    except _Undecided as undecided:
        return Result(part, "undecided", 0, max_points, str(undecided))
    except (OSError, ValueError, KeyError, TypeError) as error:
        if fingerprints is None and not _fingerprints_readable():
            return Result(part, "undecided", 0, max_points,
                          f"The check data (fingerprints) cannot be read: {error}.")
        return _internal_error(part, max_points, error)
    except Exception as error:  # the check must not crash, whatever the answer does
        return _internal_error(part, max_points, error)


def _internal_error(part, max_points, error) -> Result:
    return Result(part, "undecided", 0, max_points,
                  "The checker could not judge this answer (internal error: "
                  f"{type(error).__name__}: {_text_of(error)[:200]}); a human will look at it.")


def _text_of(value) -> str:
    """str(value), or a placeholder when even that fails (an object of the student's)."""
    try:
        return str(value)
    except Exception:  # any failure of a foreign __str__
        return f"<{type(value).__name__}>"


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
        print(f"check({part!r}): not run here; the grader checks the answers after the notebook")
        return
    try:
        print(textwrap.fill(grade(part, answer).line(), width=WIDTH, subsequent_indent="  ",
                            break_long_words=False, break_on_hyphens=False))
    except BaseException as error:
        if isinstance(error, KeyboardInterrupt):
            raise
        label = part if isinstance(part, str) else "?"
        print(f"? {label} — the check failed ({type(error).__name__}); ask your instructor.")


# =========================================================================== the variables
_DOT = {1: "\u0307", 2: "\u0308"}
_GREEK = {"theta": "θ", "lam": "λ", "phi": "φ", "psi": "ψ", "tau": "τ"}


def _dotted(label: str, order: int) -> str:
    """ẍ1 for ("x1", 2): the dots go on the first letter."""
    return label if order == 0 else unicodedata.normalize("NFC", label[0] + _DOT[order] + label[1:])


_GREEK_LETTERS = {"θ": "theta", "ϑ": "theta", "φ": "phi", "ϕ": "phi", "ψ": "psi",
                  "λ": "lambda", "τ": "tau"}


def _spelling(name: str) -> str:
    """A name with underscores dropped and Greek letters spelled out: "f_1x" and "f1x", "θ"
    and "theta" have the same spelling (case is kept: g and G differ in exercise 2)."""
    for letter, word in _GREEK_LETTERS.items():
        name = name.replace(letter, word)
    return name.replace("_", "")


class _Exercise:
    """The variables an exercise's answers may use, each a placeholder Dummy with a key (the
    fingerprints' name: "m1", "x1_dot", "lam") and a label for the feedback.

    Answers are matched by *name*, not by identity: a student's own ``Symbol("m1")`` or
    ``Function("x1")(t)`` (other assumptions) means the same as lib.symbols'. Every spelling
    the book shows is accepted — the sympy name (``f_1x``), the name in code (``ex1.f1x``,
    the notation table's "in code" column) — and any other with the same :func:`_spelling`
    (``m_1``, ``θ``), as long as it names one symbol of the exercise only."""

    def __init__(self, namespace, parameters, functions, aliases=None):
        self.title = "ex1" if namespace is ex1 else "fourbar"
        self.parameters = {}  # a spelling of a parameter -> key
        self.functions = {}  # a spelling of a function name -> (key, highest order)
        self.book_name = {}  # key -> (sympy name, name in code)
        self.label = {}
        spellings = {}
        for entry in namespace.table:
            if entry.name not in parameters and entry.name not in functions:
                continue
            sympy_name = entry.symbol.name if entry.name in parameters else \
                entry.symbol.func.__name__
            self.book_name[entry.name] = (sympy_name, entry.name)
            for spelling in {sympy_name, entry.name, _spelling(sympy_name),
                             _spelling(entry.name)}:
                spellings.setdefault(spelling, set()).add(entry.name)
            if entry.name in parameters:
                self.label[entry.name] = entry.name
        for spelling, key in (aliases or {}).items():
            spellings.setdefault(spelling, set()).add(key)
        for spelling, keys in spellings.items():
            if len(keys) != 1:
                continue  # two symbols share it: it names neither
            (key,) = keys
            if key in parameters:
                self.parameters[spelling] = key
            else:
                self.functions[spelling] = (key, functions[key])
        for key, top in set(self.functions.values()):
            for order in range(top + 1):
                self.label[key + DERIVATIVE_SUFFIX[order]] = _dotted(_GREEK.get(key, key), order)
        self.keys = tuple(self.label)
        self.symbol = {k: sp.Dummy(k, real=True) for k in self.keys}
        self.key_of = {s: k for k, s in self.symbol.items()}

    def parameter(self, name: str):
        """The key of the parameter a name spells, or None."""
        return self.parameters.get(name, self.parameters.get(_spelling(name)))

    def function(self, name: str):
        """(key, highest order) of the coordinate a function name spells, or None."""
        return self.functions.get(name, self.functions.get(_spelling(name)))

    def placeholder(self, function_name, order):
        key, top = self.function(function_name)
        return self.symbol[key + DERIVATIVE_SUFFIX[order]] if order <= top else None

    def spelled(self, key: str) -> str:
        """How the book writes a symbol: ``f_1x (lib.symbols.ex1.f1x)``."""
        sympy_name, code = self.book_name[key]
        return f"{sympy_name} (lib.symbols.{self.title}.{code})"


EX1 = _Exercise(ex1, ("m1", "m2", "h", "g", "f1x", "f1y", "f2x", "f2y"),
                {"x1": 2, "y1": 2, "theta": 2, "x2": 2, "y2": 2, "lam": 0},
                # sympy.physics.mechanics.LagrangesMethod names its multiplier lam1(t)
                aliases={"lam1": "lam", "lambda1": "lam"})
EX2 = _Exercise(fourbar, ("a", "h", "b", "g", "m1", "m2", "m3", "I1", "I2", "I3", "G",
                          "F_Ox", "F_Oy", "F_Ax", "F_Ay", "F_Bx", "F_By", "F_Cx", "F_Cy"),
                {"theta": 2, "phi": 2, "psi": 2, "tau": 0})
_PINS = ("F_Ox", "F_Oy", "F_Ax", "F_Ay", "F_Bx", "F_By", "F_Cx", "F_Cy")
_INERTIAS = ("I1", "I2", "I3")


def _labels(exercise, keys) -> str:
    return ", ".join(exercise.label.get(k, k) for k in keys)


# =========================================================================== answer → entries
_EXPECTED = {
    "1a": "a list of three equations (sp.Eq, or expressions meaning \"= 0\"), a 3×1 Matrix, "
          "or one Eq between matrices",
    "1b": "a list of the four Cartesian equations (sp.Eq or expressions; the constraint may "
          "be a fifth), a column Matrix, or Eq between matrices",
    "1c": "a list of three equations (sp.Eq or expressions), a 3×1 Matrix, or one Eq between "
          "matrices",
    "2a": "one equation (sp.Eq or an expression meaning \"= 0\") that contains τ",
    "2b": "a dict {\"tau\": τ, \"F_O\": (Fx, Fy), \"F_A\": ..., \"F_B\": ..., \"F_C\": ...} or "
          "the list of the nine Newton–Euler equations",
}


def _describe(value) -> str:
    """A short description of an object for the feedback: its type and, briefly, itself."""
    kind = type(value).__name__
    if isinstance(value, sp.MatrixBase):
        return f"a {value.rows}×{value.cols} Matrix"
    if isinstance(value, (list, tuple)):
        return f"a {kind} of {len(value)}"
    if isinstance(value, Mapping):
        return f"a dict with keys {sorted(map(_text_of, value))[:8]}"
    if value is None:
        return "None"
    text = _text_of(repr(str(value))) if isinstance(value, str) else \
        _text_of(value) if isinstance(value, (int, float, bool)) else ""
    return f"{kind} {text[:40]}".strip() if text else f"a {kind}"


def _entries(answer, name: str, expected: str, depth: int = 0) -> list[sp.Expr]:
    """The residuals (left − right) of an answer made of equations: a flat list of sympy
    expressions. Malformed answers raise _Wrong with what was expected and what came."""
    if depth > 6:  # [Eq(Matrix, Matrix), ...] is four levels deep
        raise _Wrong(f"{name} is nested too deeply; expected {expected}.")
    if answer is None:
        raise _Wrong(f"{name} is None — nothing was assigned yet; expected {expected}.")
    if depth == 0 and _as_number(answer) is not None:
        raise _Wrong(f"{name} is the number {answer!r}; expected {expected}.")
    if isinstance(answer, (str, bytes)):
        text = answer if isinstance(answer, str) else answer.decode("utf-8", "replace")
        raise _Wrong(f"{name} is a Python string ({text[:30]!r}): write sympy expressions "
                     "(not text in quotes), e.g. [sp.Eq(lhs, rhs), ...] with the symbols of "
                     "lib.symbols.")
    if isinstance(answer, (bool, np.bool_, sp.logic.boolalg.BooleanAtom)):
        raise _Wrong(f"{name} contains {answer}: sympy decided an equation at once — its two "
                     "sides are numbers or identical. Check that both sides contain the "
                     "symbols they should.")
    if isinstance(answer, Mapping):
        raise _Wrong(f"{name} is {_describe(answer)}; expected {expected}.")
    if isinstance(answer, sp.Equality):
        return _entries(_difference(answer, name), name, expected, depth + 1)
    if isinstance(answer, sp.core.relational.Relational):
        raise _Wrong(f"{name} contains the relation {str(answer)[:60]}: only equations (sp.Eq) "
                     "or expressions meaning \"= 0\" are equations of motion.")
    if isinstance(answer, sp.MatrixBase):
        if min(answer.shape) > 1:
            raise _Wrong(f"{name} is {_describe(answer)}; a column of equations has one "
                         f"column (expected {expected}).")
        return _entries(list(answer), name, expected, depth + 1)
    if isinstance(answer, sp.Expr):
        return [answer]
    number = _as_number(answer)
    if number is not None:
        return [number]
    if isinstance(answer, (list, tuple, sp.Tuple, np.ndarray)):
        items = list(np.ravel(answer)) if isinstance(answer, np.ndarray) else list(answer)
        if len(items) > MAX_ENTRIES:
            raise _Wrong(f"{name} has {len(items)} entries: too many; expected {expected}.")
        out = []
        for item in items:
            out.extend(_entries(item, name, expected, depth + 1))
        if len(out) > MAX_ENTRIES:
            raise _Wrong(f"{name} has {len(out)} equations: too many; expected {expected}.")
        return out
    raise _Wrong(f"{name} contains {_describe(answer)}, which is not an equation; expected "
                 f"{expected}.")


def _difference(eq: sp.Equality, name: str):
    lhs, rhs = eq.lhs, eq.rhs
    if isinstance(lhs, sp.MatrixBase) or isinstance(rhs, sp.MatrixBase):
        if not (isinstance(lhs, sp.MatrixBase) and isinstance(rhs, sp.MatrixBase)) or \
                lhs.shape != rhs.shape:
            raise _Wrong(f"{name} has an Eq between a {_shape(lhs)} and a {_shape(rhs)}: both "
                         "sides of a matrix equation must have the same shape.")
    return lhs - rhs


def _shape(value) -> str:
    return f"{value.rows}×{value.cols} matrix" if isinstance(value, sp.MatrixBase) else "scalar"


def _as_number(value):
    """A Python or numpy number as a sympy number; None for anything else."""
    if isinstance(value, (bool, np.bool_)):
        return None
    if isinstance(value, (int, np.integer)):
        return sp.Integer(int(value))
    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, (float, np.floating)):
        return sp.Float(float(value))
    return None


def _scalar(value, name: str) -> sp.Expr:
    """One expression (or number) — an entry of a matrix, λ*, τ."""
    if isinstance(value, sp.Expr):
        return value
    number = _as_number(value)
    if number is not None:
        return number
    raise _Wrong(f"{name} is {_describe(value)}; expected a sympy expression or a number.")


def _matrix(value, shape, name: str) -> list[list[sp.Expr]]:
    """The entries of a matrix answer (a sympy Matrix or nested lists), checked for shape.
    Entries are taken as they are — never sympified, so no text is ever evaluated."""
    if isinstance(value, sp.MatrixBase):
        rows = value.tolist()
    elif isinstance(value, (list, tuple)) and all(isinstance(r, (list, tuple)) for r in value):
        rows = [list(r) for r in value]
    else:
        raise _Wrong(f"{name} is {_describe(value)}; expected a {shape[0]}×{shape[1]} Matrix.")
    got = (len(rows), len(rows[0]) if rows else 0)
    if got != shape or any(len(r) != shape[1] for r in rows):
        raise _Wrong(f"{name} is {got[0]}×{got[1]}; expected {shape[0]}×{shape[1]}.")
    return [[_scalar(x, f"an entry of {name}") for x in r] for r in rows]


# =========================================================================== sympy → placeholders
def _size(exprs, cap: int) -> int:
    """The number of nodes of the expression trees (shared subtrees counted each time they
    occur, as every tree walk visits them), counted up to ``cap``."""
    count, stack = 0, list(exprs)
    while stack:
        count += 1
        if count > cap:
            break
        stack.extend(stack.pop().args)
    return count


@dataclass
class _Plain:
    """An answer's expressions in the exercise's placeholders, and which variables they use."""

    exprs: list
    used: set


def _plain(exprs, exercise: _Exercise, name: str) -> _Plain:
    """Replace the coordinates, their derivatives and the parameters by the exercise's
    placeholders (matched by name). Anything else — a symbol, a function, a derivative of the
    wrong kind — is listed in a _Wrong."""
    if _size(exprs, MAX_SIZE) > MAX_SIZE:
        raise _Wrong(f"{name} has more than {MAX_SIZE:,} terms and factors: too large to check. "
                     "Simplify it (e.g. sp.simplify or sp.expand on each equation).")
    exprs = [e.doit() if _needs_doit(e) else e for e in exprs]
    problems, replacements = [], {}
    for e in exprs:
        for d in e.atoms(sp.Derivative):
            replacements[d] = _derivative(d, exercise, problems)
        for f in e.atoms(AppliedUndef):
            replacements.setdefault(f, _function(f, exercise, problems))
    replacements = {k: v for k, v in replacements.items() if v is not None}
    exprs = [e.xreplace(replacements) for e in exprs]
    renames = {}
    for s in set().union(*(e.free_symbols for e in exprs)):
        if s in exercise.key_of:
            continue
        key = exercise.parameter(s.name)
        coordinate = exercise.function(s.name)
        if key is not None:
            renames[s] = exercise.symbol[key]
        elif coordinate is not None and coordinate[1] == 0:
            # λ and τ enter without derivatives: a plain symbol means the same as λ(t), τ(t)
            renames[s] = exercise.symbol[coordinate[0]]
        else:
            problems.append(_unknown_symbol(s, exercise))
    if problems:
        if any(p.startswith("the function") for p in problems):  # t is in its arguments
            problems = [p for p in problems if not p.startswith("t on its own")]
        unique = list(dict.fromkeys(problems))
        raise _Wrong(f"{name} uses what this exercise does not have: " + "; ".join(unique[:6])
                     + ".")
    exprs = [e.xreplace(renames) for e in exprs]
    used = {exercise.key_of[s] for e in exprs for s in e.free_symbols}
    return _Plain(exprs, used)


def _needs_doit(e) -> bool:
    """Unevaluated derivatives of compound expressions (sp.Derivative(L, t)) are carried out;
    derivatives of a coordinate are kept."""
    return any(not isinstance(d.expr, AppliedUndef) for d in e.atoms(sp.Derivative))


def _is_time(s) -> bool:
    return isinstance(s, sp.Symbol) and s.name == "t"


def _derivative(d, exercise, problems):
    f = d.expr
    order = len(d.variables)
    if not (isinstance(f, AppliedUndef) and len(f.args) == 1 and _is_time(f.args[0])
            and all(_is_time(v) for v in d.variables)):
        problems.append(f"the derivative {str(d)[:50]} (only time derivatives of the "
                        "coordinates are allowed)")
        return None
    name = f.func.__name__
    if exercise.function(name) is None:
        problems.append(f"the function {name}(t){_did_you_mean(name, exercise)}")
        return None
    placeholder = exercise.placeholder(name, order)
    if placeholder is None:
        key, top = exercise.function(name)
        label = _GREEK.get(key, key)
        what = ("differentiated: it enters without derivatives" if top == 0
                else f"differentiated {order} times: equations of motion are of second order")
        problems.append(f"{label} {what}")
    return placeholder


def _function(f, exercise, problems):
    name = f.func.__name__
    known = exercise.function(name) is not None
    if known and len(f.args) == 1 and _is_time(f.args[0]):
        return exercise.placeholder(name, 0)
    problems.append(f"the function {str(f)[:40]}{_did_you_mean(name, exercise)}" if not known
                    else f"{name} of {f.args} (coordinates are functions of t only)")
    return None


def _unknown_symbol(s, exercise) -> str:
    """What to say about a symbol the exercise does not have: a plain symbol with a coordinate's
    name (or λ's) gets the name of the function of time to use instead."""
    if _is_time(s):
        return "t on its own (time enters only through the coordinates)"
    namespace = exercise.title
    if exercise.function(s.name) is not None:
        key = exercise.function(s.name)[0]
        return f"the plain symbol {s.name} (use {namespace}.{key}, a function of time)"
    return f"the symbol {s.name}{_did_you_mean(s.name, exercise)}"


def _did_you_mean(name: str, exercise) -> str:
    """A hint for a name the exercise does not have: the book's spelling of the symbol it is
    closest to (same letters up to case, or nearly), or the other exercise's, or nothing."""
    other = EX2 if exercise is EX1 else EX1
    if (len(name) > 1 or name.isupper()) and (other.parameter(name) or other.function(name)):
        key = other.parameter(name) or other.function(name)[0]
        return f" (a symbol of exercise {1 if other is EX1 else 2}, {other.spelled(key)})"
    keys = {**exercise.parameters, **{k: v[0] for k, v in exercise.functions.items()}}
    folded = {spelling.casefold(): key for spelling, key in keys.items()}
    key = folded.get(_spelling(name).casefold())
    if key is None:
        close = difflib.get_close_matches(_spelling(name), list(keys), n=1, cutoff=0.75)
        key = keys[close[0]] if close else None
    return f" — did you mean {exercise.spelled(key)}?" if key else ""


# =========================================================================== numbers
class _Compiled:
    """Expressions in an exercise's placeholders, lambdified once: call with a dict of columns
    (key → array of n values); returns an (m, n) array. Unused keys may be missing."""

    def __init__(self, plain: _Plain, exercise: _Exercise):
        self.keys = sorted(plain.used)
        self.m = len(plain.exprs)
        symbols = [exercise.symbol[k] for k in self.keys]
        if any(e.has(sp.zoo, sp.nan, sp.oo, -sp.oo) for e in plain.exprs):
            raise _Wrong("Your answer contains zoo (complex infinity), nan or oo: sympy met a "
                         "division by zero or an undefined value while building it.")
        try:
            self.function = sp.lambdify(symbols, plain.exprs, modules="numpy")
        except (KeyError, TypeError, ValueError, NotImplementedError, SyntaxError) as error:
            raise _Wrong("Your answer cannot be evaluated numerically (it contains "
                         f"{type(error).__name__}: {_text_of(error)[:60]}).") from None

    def __call__(self, columns: Mapping, n: int) -> np.ndarray:
        with np.errstate(all="ignore"):
            try:
                results = self.function(*(columns[k] for k in self.keys))
            except (ArithmeticError, TypeError, ValueError, NameError, AttributeError) as error:
                raise _Wrong("Your answer cannot be evaluated numerically "
                             f"({type(error).__name__}: {_text_of(error)[:80]}).") from None
            out = np.empty((self.m, n), dtype=complex)
            for i, r in enumerate(results):
                try:
                    out[i] = np.broadcast_to(np.asarray(r, dtype=complex), (n,))
                except (TypeError, ValueError):
                    raise _Wrong(f"Entry {i + 1} of your answer does not evaluate to a number "
                                 f"(it gives {type(r).__name__}).") from None
        if not np.all(np.isfinite(out)):
            bad = ~np.isfinite(out)
            rows = sorted({int(i) + 1 for i in np.nonzero(bad)[0]})
            raise _Wrong(f"Your answer evaluates to nan or infinity (entry {rows[0]}, at "
                         f"{int(bad.any(axis=0).sum())} of {n} test points): a division by "
                         "zero or a zoo (complex infinity) in it?")
        if np.any(np.abs(out.imag) > 1e-9 * (1 + np.abs(out.real))):
            raise _Wrong("Your answer has complex values at the test points (sp.I, or a "
                         "square root or logarithm of a negative number?).")
        return out.real


def _compile(plain: _Plain, exercise: _Exercise) -> _Compiled:
    key = (exercise is EX1, tuple(plain.exprs))
    cached = _COMPILED.get(key)
    if cached is None:
        cached = _Compiled(plain, exercise)
        if len(_COMPILED) > 64:
            _COMPILED.clear()
        _COMPILED[key] = cached
    return cached


_COMPILED: dict = {}


def _tiled(points: Mapping, k: int) -> dict:
    """Every column of the points repeated k times (probe-major), as one long column."""
    return {key: np.tile(np.asarray(v, dtype=float), k) for key, v in points.items()
            if not isinstance(v, list)}


@dataclass
class _Linear:
    """A system A u = b per point: A (n, m, k), b (n, m); which unknowns enter non-linearly."""

    A: np.ndarray
    b: np.ndarray
    nonlinear: list


def _linear_system(compiled: _Compiled, points: Mapping, unknowns, n: int) -> _Linear:
    """Evaluate the residuals with the unknowns at 0, e_j, 2 e_j and e_i + e_j (one call,
    vectorised over probes and points); linear residuals give A and b exactly."""
    k = len(unknowns)
    probes = [np.zeros(k)]
    probes += [np.eye(k)[j] for j in range(k)]
    probes += [2 * np.eye(k)[j] for j in range(k)]
    pairs = [(i, j) for i in range(k) for j in range(i + 1, k)]
    probes += [np.eye(k)[i] + np.eye(k)[j] for i, j in pairs]
    U = np.array(probes)
    columns = _tiled(points, len(U))
    for j, key in enumerate(unknowns):
        columns[key] = np.repeat(U[:, j], n)
    F = compiled(columns, len(U) * n).reshape(compiled.m, len(U), n)
    f0, fe, f2 = F[:, 0], F[:, 1:k + 1], F[:, k + 1:2 * k + 1]
    scale = np.max(np.abs(F), axis=1) + 1e-300
    bad = set()
    for j in range(k):
        if np.any(np.abs(f2[:, j] - 2 * fe[:, j] + f0) > 1e-7 * scale):
            bad.add(unknowns[j])
    for p, (i, j) in enumerate(pairs):
        cross = F[:, 2 * k + 1 + p] - fe[:, i] - fe[:, j] + f0
        if np.any(np.abs(cross) > 1e-7 * scale):
            bad.update((unknowns[i], unknowns[j]))
    A = np.moveaxis(fe - f0[:, None, :], -1, 0)  # (n, m, k)
    return _Linear(A, -f0.T, sorted(bad, key=unknowns.index))


@dataclass
class _Solution:
    u: np.ndarray  # (n, k)
    determined: np.ndarray  # (k,) bool: fixed by the equations at every point
    consistent: np.ndarray  # (n,) bool
    rank: int  # the smallest rank over the points
    zero_rows: list  # equations that contain no unknown (and do not vanish)
    determined_at: np.ndarray = None  # (n, k) bool: fixed by the equations at each point
    unbounded: np.ndarray = None  # (n, m) bool: an equation far larger there than elsewhere


#: An equation whose size at a point is below this share of its typical size (its median over
#: the points) vanishes there: it was multiplied by a factor that is zero at that state (cos θ
#: at θ = π/2). Above the inverse share it is unbounded there (divided by such a factor).
#: Random points never come near either bound; special angles (stored to 12 digits) pass it.
COLLAPSE = 1e-8


def _row_anomalies(A: np.ndarray, b: np.ndarray):
    """(vanishing, unbounded): (n, m) masks of the equations that vanish at a point (their
    coefficients and right side together, relative to their median size over the points) or
    blow up there. The per-point scaling of :func:`_solve` would hide both."""
    size = np.maximum(np.max(np.abs(A), axis=2), np.abs(b))  # (n, m)
    typical = np.median(size, axis=0)  # (m,)
    live = typical > 0
    vanishing = live & (size < COLLAPSE * typical)
    unbounded = live & (size > typical / COLLAPSE)
    return vanishing, unbounded


def _solve(A: np.ndarray, b: np.ndarray) -> _Solution:
    """Least squares per point, on rows and columns scaled to unit size (an equation's scaling
    does not matter — unless it vanishes at a point where it does elsewhere, which makes the
    equation 0 = 0 there: :func:`_row_anomalies`); then which unknowns are determined and
    whether the system is consistent."""
    n, _, k = A.shape
    vanishing, unbounded = _row_anomalies(A, b)
    A, b = A * ~vanishing[:, :, None], b * ~vanishing
    A, b, zero_rows = _without_constant_rows(A, b)
    row = np.maximum(np.max(np.abs(A), axis=2), np.abs(b))  # (n, m)
    row = np.where(row > 0, row, 1.0)
    An, bn = A / row[:, :, None], b / row
    col = np.sqrt(np.mean(np.sum(An**2, axis=1), axis=0))  # (k,)
    col = np.where(col > 0, col, 1.0)
    An = An / col
    u = np.zeros((n, k))
    determined_at = np.ones((n, k), dtype=bool)
    consistent = np.ones(n, dtype=bool)
    rank = k
    for p in range(n):
        U, s, Vt = np.linalg.svd(An[p])
        r = int(np.sum(s > 1e-9 * max(s[0] if len(s) else 0.0, 1e-300)))
        rank = min(rank, r)
        x = Vt[:r].T @ ((U[:, :r].T @ bn[p]) / s[:r])
        u[p] = x / col
        null = Vt[r:]
        if len(null):
            determined_at[p] = np.all(np.abs(null) < 1e-6, axis=0)
        residual = An[p] @ x - bn[p]
        size = np.abs(An[p]) @ np.abs(x) + np.abs(bn[p])
        consistent[p] = np.all(np.abs(residual) <= 1e-8 * size + 1e-12)
    return _Solution(u, determined_at.all(axis=0), consistent, rank, zero_rows, determined_at,
                     unbounded)


def _without_constant_rows(A, b):
    """Rows without any unknown: dropped when they vanish (a constraint at position level holds
    at the points), listed when they do not (an equation that fails). "Vanish" is relative to
    the size of the other rows, as a constant row has no scale of its own."""
    size = np.max(np.abs(A), axis=2)  # (n, m)
    constant = size <= 1e-12 * (np.max(size, axis=1, keepdims=True) + 1e-300)
    scale = np.max(np.maximum(size, np.abs(b)) * ~constant, axis=1, keepdims=True) + 1.0
    failing = constant & (np.abs(b) > 1e-9 * scale)
    rows = [int(i) + 1 for i in np.nonzero(failing.any(axis=0))[0]]
    keep = ~constant
    return A * keep[:, :, None], b * keep, rows


def _agreement(value, reference, rtol):
    """Per point: |value − reference| ≤ rtol (|reference| + its rms over the points)."""
    reference = np.asarray(reference, dtype=float)
    scale = np.sqrt(np.mean(reference**2)) + 1e-12
    error = np.abs(value - reference) / (np.abs(reference) + scale)
    return error <= rtol, error


def _compare(values: Mapping, reference: Mapping, tol: Mapping) -> dict:
    """For each quantity: 'right' (every point), 'close' (undecided: right at most points, or
    everywhere to a loose tolerance) or 'wrong', with the count of points that fail."""
    out = {}
    for key, value in values.items():
        ok, error = _agreement(value, reference[key], tol["relative"])
        if ok.all():
            out[key] = ("right", 0)
        elif ok.mean() >= tol["agreement"] or error.max() <= tol["loose"]:
            out[key] = ("close", int((~ok).sum()))
        else:
            out[key] = ("wrong", int((~ok).sum()))
    return out


def _matches(values: Mapping, mistake_values: Mapping, tol: Mapping) -> bool:
    """Whether every value the student has agrees with a mistake's fingerprint."""
    if not values or not set(values) <= set(mistake_values):
        return False
    return all(_agreement(v, mistake_values[k], tol["mistake"])[0].all()
               for k, v in values.items())


# =========================================================================== exercise 1
_Q_DDOT = ("x1_ddot", "y1_ddot", "theta_ddot", "x2_ddot", "y2_ddot")
_COUNT_WORDS = {3: "three", 4: "four"}


@dataclass
class _Motion:
    """What an answer of equations of motion determines at the points."""

    values: dict  # the five accelerations (those known), each (n,)
    lam: np.ndarray | None  # λ, if the answer has it and determines it
    notes: list  # sentences for the feedback
    plain: _Plain


def _motion(part: str, answer, fp, name=None) -> _Motion:
    """Solve an exercise 1 answer (1a, 1b or 1c) for its accelerations at the fingerprint
    points. Raises _Wrong for malformed or inconsistent answers."""
    name = name or f"answer_{part}"
    exprs = _entries(answer, name, _EXPECTED[part])
    _check_count(part, len(exprs), name)
    plain = _plain(exprs, EX1, name)
    _check_variables(part, plain.used, name)
    points = fp["exercise1"]["points"]
    n = len(points["m1"])
    unknowns = [k for k in (*_Q_DDOT, "lam") if k in plain.used]
    linear = _linear_system(_compile(plain, EX1), points, unknowns, n)
    if linear.nonlinear:
        raise _Wrong(f"{name} is not linear in {_labels(EX1, linear.nonlinear)}: equations of "
                     "motion are linear in the accelerations (and in λ). Look for a product "
                     "or a power of them.")
    A, b, unknowns, notes = _with_kinematics(linear.A, linear.b, unknowns, points, part)
    solution = _solve(A, b)
    if solution.zero_rows:
        rows = ", ".join(map(str, solution.zero_rows))
        raise _Wrong(f"Equation {rows} of {name} contains no acceleration and is not zero at "
                     "the test states: it is not an equation of motion.")
    _check_rank(solution, unknowns, points, EX1, name, "the accelerations")
    if not solution.consistent.all():
        raise _Wrong(f"{name} is inconsistent: no accelerations satisfy all of its equations "
                     f"at {int((~solution.consistent).sum())} of {n} test points (one of them "
                     "contradicts the others).")
    values = dict(zip(unknowns, solution.u.T, strict=True))
    lam = values.pop("lam", None)
    return _Motion(_five(values, points), lam, notes, plain)


_SPECIAL = ((0.0, "0"), (np.pi / 2, "π/2"), (-np.pi / 2, "−π/2"), (np.pi, "π"), (-np.pi, "π"))


def _angle_text(value: float) -> str:
    for angle, text in _SPECIAL:
        if abs(value - angle) < 1e-9:
            return text
    return f"{value:.4g}"


def _state_text(points, p: int, how: str = "multiplied") -> tuple[str, str]:
    """The state at point p for the feedback, and a guess at the factor that vanishes there:
    ("θ = π/2", " (multiplied by cos θ?)")."""
    theta = float(points["theta"][p])
    guess = f" ({how} by cos θ?)" if abs(np.cos(theta)) < 1e-9 else \
        f" ({how} by sin θ?)" if abs(np.sin(theta)) < 1e-9 else ""
    return f"θ = {_angle_text(theta)}", guess


def _check_rank(solution, unknowns, points, exercise, name, what):
    """Raise _Wrong when the equations do not determine every unknown at every point: where
    they lose rank at some states only (the reference never does at the points), name the
    state and the likely cause; an equation unbounded at a state is not defined there."""
    if solution.unbounded is not None and solution.unbounded.any():
        p, row = (int(i) for i in np.argwhere(solution.unbounded)[0])
        at, guess = _state_text(points, p, "divided")
        raise _Wrong(f"At {at} equation {row + 1} of {name} is unbounded{guess}: far larger "
                     "than at every other test state, it is not defined there, where the "
                     "reference's equations are. Do not divide an equation by a factor that "
                     "can vanish.")
    undetermined = [k for k, ok in zip(unknowns, solution.determined, strict=True) if not ok]
    if not undetermined:
        return
    lost = ~solution.determined_at.all(axis=1)
    if lost.all():
        raise _Wrong(f"{name} does not determine {_labels(exercise, undetermined)}: its "
                     f"equations are not independent enough (rank {solution.rank} for "
                     f"{len(unknowns)} unknowns).")
    p = int(np.nonzero(lost)[0][0])
    keys = [k for k, ok in zip(unknowns, solution.determined_at[p], strict=True) if not ok]
    at, guess = _state_text(points, p)
    raise _Wrong(f"At {at} your equations do not determine {_labels(exercise, keys)}{guess}: "
                 f"{name} loses rank there ({int(lost.sum())} of "
                 f"{len(lost)} test states), while the reference's equations determine "
                 f"{what} at every state — equations multiplied by a factor that vanishes at "
                 "some state are not equivalent there.")


def _check_count(part, count, name):
    need = 4 if part == "1b" else 3
    if count < need:
        what = "the four Cartesian equations (one per coordinate x1, y1, x2, y2)" \
            if part == "1b" else f"{_COUNT_WORDS[need]} equations, one per coordinate x1, y1, θ"
        raise _Wrong(f"{name} has {count} equation{'s' * (count != 1)}; expected {what}.")


def _check_variables(part, used, name):
    if part in ("1a", "1c") and "lam" in used:
        why = "Approach 1's coordinates satisfy the constraint by construction" if part == "1a" \
            else "the rod's force is internal to the body and cancels"
        raise _Wrong(f"{name} contains λ, but there is no multiplier here: {why}.")
    if not used & set(_Q_DDOT):
        raise _Wrong(f"{name} contains no acceleration (no second time derivative such as "
                     "ex1.x1.diff(t, 2)): equations of motion determine the accelerations.")
    need = ("x1_ddot", "y1_ddot") if part == "1b" else ("x1_ddot", "y1_ddot", "theta_ddot")
    missing = [k for k in need if k not in used]
    if part == "1b" and "theta_ddot" not in used and not {"x2_ddot", "y2_ddot"} <= used:
        missing += [k for k in ("x2_ddot", "y2_ddot") if k not in used]
    if missing:
        raise _Wrong(f"{name} does not contain {_labels(EX1, missing)}: the equations must "
                     "determine every coordinate's acceleration.")


def _with_kinematics(A, b, unknowns, P, part):
    """Append what the problem statement itself says about the accelerations when the answer
    alone does not fix them: the rod's length is constant (c̈ = 0, for Cartesian unknowns) or
    q̈2 is the second derivative of the coordinate map (when θ̈ and q̈2 both appear). Neither
    is an answer: both are the statement's constraint."""
    if _solve(A, b).rank >= len(unknowns):
        return A, b, unknowns, []
    rows, rhs, notes = [], [], []
    h, th, w = P["h"], P["theta"], P["theta_dot"]
    s, c = np.sin(th), np.cos(th)
    cartesian = [k for k in ("x2_ddot", "y2_ddot") if k in unknowns]
    if "theta_ddot" in unknowns and cartesian:
        keys = list(unknowns)
        for k in ("x1_ddot", "y1_ddot"):
            if k not in keys:
                keys.append(k)
        if "x2_ddot" in cartesian:
            rows.append({"x2_ddot": 1.0, "x1_ddot": -1.0, "theta_ddot": h * s})
            rhs.append(-h * c * w**2)
        if "y2_ddot" in cartesian:
            rows.append({"y2_ddot": 1.0, "y1_ddot": -1.0, "theta_ddot": -h * c})
            rhs.append(-h * s * w**2)
        notes.append("(q̈2 by the second derivative of q2 = q1 + h (cos θ, sin θ) was added.)")
    elif cartesian and part == "1b":
        keys = list(unknowns)
        for k in ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot"):
            if k not in keys:
                keys.append(k)
        dx, dy = P["x1"] - P["x2"], P["y1"] - P["y2"]
        vx, vy = P["x1_dot"] - P["x2_dot"], P["y1_dot"] - P["y2_dot"]
        rows.append({"x1_ddot": dx, "y1_ddot": dy, "x2_ddot": -dx, "y2_ddot": -dy})
        rhs.append(-(vx**2 + vy**2))
        notes.append("(The rod's constraint at acceleration level, c̈ = 0, was added as the "
                     "fifth equation.)")
    else:
        return A, b, unknowns, []
    n = A.shape[0]
    extended = np.zeros((n, A.shape[1] + len(rows), len(keys)))
    extended[:, :A.shape[1], :len(unknowns)] = A
    for i, r in enumerate(rows):
        for key, coefficient in r.items():
            extended[:, A.shape[1] + i, keys.index(key)] = coefficient
    b = np.concatenate([b, np.array([np.broadcast_to(x, (n,)) for x in rhs]).T], axis=1)
    return extended, b, keys, notes


def _five(values: dict, P) -> dict:
    """Complete the five accelerations where the others determine them: θ̈ from q̈2 − q̈1 across
    the rod, q̈2 from θ̈ by the coordinate map."""
    v = dict(values)
    h, s, c, w = P["h"], np.sin(P["theta"]), np.cos(P["theta"]), P["theta_dot"]
    cartesian = ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot")
    if "theta_ddot" not in v and all(k in v for k in cartesian):
        v["theta_ddot"] = (-s * (v["x2_ddot"] - v["x1_ddot"]) + c * (v["y2_ddot"] - v["y1_ddot"])
                           ) / h
    if all(k in v for k in ("x1_ddot", "y1_ddot", "theta_ddot")):
        x2, y2 = _q2_ddot(h, P["theta"], w, v["x1_ddot"], v["y1_ddot"], v["theta_ddot"])
        v.setdefault("x2_ddot", x2)
        v.setdefault("y2_ddot", y2)
    return {k: v[k] for k in _Q_DDOT if k in v}


def _q2_ddot(h, theta, theta_dot, x1_ddot, y1_ddot, theta_ddot):
    """q̈2 by the second derivative of the coordinate map q2 = q1 + h (cos θ, sin θ):
    q̈1 + h θ̈ (−sin θ, cos θ) − h θ̇² (cos θ, sin θ)."""
    s, c = np.sin(theta), np.cos(theta)
    return (x1_ddot - h * (c * theta_dot**2 + s * theta_ddot),
            y1_ddot - h * (s * theta_dot**2 - c * theta_ddot))


def _lambda_convention(lam, fp) -> str:
    """Which multiplier convention the answer's λ has, compared with the book's (L̄ = T − V + λc,
    c = |q1 − q2|² − h²): a constant ratio (±1, ±2, ±½) or ±2h (c = |q1 − q2| − h)."""
    reference = fp["exercise1"]["reference"]["lam"]
    h = fp["exercise1"]["points"]["h"]
    usable = np.abs(reference) > 1e-6 * (np.sqrt(np.mean(reference**2)) + 1e-12)
    if not usable.any():
        return ""
    ratio = lam[usable] / reference[usable]
    for factor, per_length, text in _CONVENTIONS:
        target = factor * (h[usable] if per_length else 1.0)
        if np.allclose(ratio, target, rtol=1e-6, atol=0):
            return text
    return ("Your λ is a state-dependent multiple of the book's (another constraint function): "
            "fine, the accelerations decide.")


_BOOK = ("the book has L̄ = T − V + λc with c = |q1 − q2|² − h², whose force on particle 1 is "
         "2λ(q1 − q2)")
_CONVENTIONS = (
    (1.0, False, f"λ has the book's convention ({_BOOK})."),
    (-1.0, False, f"λ has the opposite sign to the book's, L̄ = T − V − λc ({_BOOK}): accepted."),
    (2.0, False, "λ is twice the book's: your constraint is ½(|q1 − q2|² − h²), i.e. the rod "
                 f"force λ(q1 − q2) ({_BOOK}): accepted."),
    (-2.0, False, "λ is −2 times the book's: the constraint ½(|q1 − q2|² − h²) with the "
                  f"opposite sign ({_BOOK}): accepted."),
    (0.5, False, f"λ is half the book's: the constraint 2(|q1 − q2|² − h²) ({_BOOK}): accepted."),
    (-0.5, False, f"λ is −½ times the book's ({_BOOK}): accepted."),
    (2.0, True, f"λ is 2h times the book's: your constraint is |q1 − q2| − h ({_BOOK}): "
                "accepted."),
    (-2.0, True, "λ is −2h times the book's: the constraint |q1 − q2| − h with the opposite "
                 f"sign ({_BOOK}): accepted."),
)


def _grade_motion(part: str, answer, fp) -> Result:
    motion = _motion(part, answer, fp)
    reference = fp["exercise1"]["reference"]
    tol = fp["tolerance"]
    comparison = _compare(motion.values, reference, tol)
    n = len(reference["x1_ddot"])
    # name the accelerations of the part's own coordinates (all five are compared)
    own = ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot") if part == "1b" else \
        ("x1_ddot", "y1_ddot", "theta_ddot")
    labels = _labels(EX1, [k for k in own if k in motion.values])
    max_points = homework.part(part).points
    if all(state == "right" for state, _ in comparison.values()):
        feedback = [f"Correct: your equations give the right {labels} at all {n} test points."]
        if part == "1b" and motion.lam is not None:
            feedback.append(_lambda_convention(motion.lam, fp))
        elif part == "1b":
            feedback.append("(λ is eliminated in your answer.)")
        return Result(part, "correct", max_points, max_points, " ".join(feedback + motion.notes))
    if any(state == "close" for state, _ in comparison.values()) and \
            not any(state == "wrong" for state, _ in comparison.values()):
        raise _Undecided(_close_message(comparison, EX1, n))
    raise _Wrong(*_wrong_motion(part, motion, comparison, fp, n))


def _close_message(comparison, exercise, n) -> str:
    close = [k for k, (state, _) in comparison.items() if state == "close"]
    worst = max(count for state, count in comparison.values() if state == "close")
    return (f"Your {_labels(exercise, close)} agree with the reference at most test points or "
            f"nearly (off at {worst} of {n}): a branch of a square root or an arctangent, or "
            "rounded numbers? A human will look at it.")


def _wrong_motion(part, motion, comparison, fp, n):
    """The feedback of a wrong answer of exercise 1: a recognised mistake, named, or which
    accelerations are off, with cheap hints."""
    tol = fp["tolerance"]
    for mistake in fp["parts"][part]["mistakes"]:
        if _matches(motion.values, mistake["values"], tol):
            return (f"✗ Recognised a common mistake: {mistake['name']}. {mistake['hint']}",
                    (mistake["id"],))
    shown = _Q_DDOT if part == "1b" else _Q_DDOT[:3]
    wrong = [k for k in shown if k in comparison and comparison[k][0] != "right"] or \
        [k for k, (state, _) in comparison.items() if state != "right"]
    right = [k for k in shown if k in comparison and comparison[k][0] == "right"]
    agree = f" ({_labels(EX1, right)} agree{'s' * (len(right) == 1)})." if right else "."
    text = [f"Your equations solve for the accelerations, but {_labels(EX1, wrong)} "
            f"differ{'s' * (len(wrong) == 1)} from the reference at "
            f"{max(comparison[k][1] for k in wrong)} of {n} test points{agree}"]
    text += _missing_inputs(motion.plain.used)
    return " ".join(text), ()


def _missing_inputs(used) -> list[str]:
    """Cheap hints: parameters every correct answer contains."""
    hints = []
    if "g" not in used:
        hints.append("g does not appear: gravity acts on both particles.")
    forces = [k for k in ("f1x", "f1y", "f2x", "f2y") if k not in used]
    if forces:
        hints.append(f"{', '.join(forces)} do{'es' * (len(forces) == 1)} not appear: both "
                     "applied forces act on the system.")
    masses = [k for k in ("m1", "m2") if k not in used]
    if masses:
        hints.append(f"{', '.join(masses)} do{'es' * (len(masses) == 1)} not appear.")
    return hints


# =========================================================================== 1d, 1e: identities
@functools.lru_cache(maxsize=4)
def _identity_points(seed: int, n: int) -> dict:
    """Random values of every variable of exercise 1 — accelerations and λ independent of the
    state — with particle 2 on the coordinate map (up to its accelerations)."""
    rng = np.random.default_rng(seed)
    P = {"m1": rng.uniform(0.5, 3, n), "m2": rng.uniform(0.5, 3, n),
         "h": rng.uniform(0.4, 2, n), "g": rng.uniform(5, 15, n)}
    for key in ("x1", "y1", "x1_dot", "y1_dot", "theta_dot", "f1x", "f1y", "f2x", "f2y",
                "x1_ddot", "y1_ddot", "theta_ddot", "lam"):
        P[key] = rng.uniform(-3, 3, n)
    P["theta"] = rng.uniform(-np.pi, np.pi, n)
    h, s, c, w = P["h"], np.sin(P["theta"]), np.cos(P["theta"]), P["theta_dot"]
    P |= {"x2": P["x1"] + h * c, "y2": P["y1"] + h * s,
          "x2_dot": P["x1_dot"] - h * s * w, "y2_dot": P["y1_dot"] + h * c * w}
    P["x2_ddot"], P["y2_ddot"] = _q2_ddot(h, P["theta"], w, P["x1_ddot"], P["y1_ddot"],
                                          P["theta_ddot"])
    return P


@dataclass
class _Own:
    """answer_1a/1b/1c inside a proof: its verdict as in its own part, and its residuals."""

    verdict: str  # as in its own part: "correct", "wrong" or "undecided"
    why: str
    plain: _Plain | None = None  # None: it cannot even be evaluated
    E: np.ndarray | None = None  # the residuals at the identity points, (equations, n)


def _own(sub: str, answer, name: str, P, n, fp) -> _Own:
    try:
        result = _grade_motion(sub, answer, fp)
        verdict, why = result.verdict, result.feedback
    except _Wrong as wrong:
        verdict, why = "wrong", wrong.message
    except _Undecided as undecided:
        verdict, why = "undecided", str(undecided)
    try:
        plain = _plain(_entries(answer, name, _EXPECTED[sub]), EX1, name)
        return _Own(verdict, why, plain, _compile(plain, EX1)(P, n))
    except _Wrong as wrong:
        return _Own("wrong", wrong.message)


def _values(exprs: list, name: str, P, n):
    """Expressions of exercise 1 (entries of a matrix, λ*) in placeholders, and their values at
    the identity points."""
    plain = _plain(exprs, EX1, name)
    return plain.exprs, _compile(plain, EX1)(P, n)


def _identity(terms, rhs, tol) -> tuple[bool, str]:
    """Whether Σ_j terms[i, j] = rhs[i] at every point, relative to the size of the terms:
    terms (rows, columns, n), rhs (rows, n)."""
    total = terms.sum(axis=1) - rhs
    scale = np.abs(terms).sum(axis=1) + np.abs(rhs)
    ok = np.abs(total) <= tol * scale + 1e-12
    if ok.all():
        return True, ""
    row = int(np.nonzero(~ok.all(axis=1))[0][0])
    return False, f"row {row + 1} fails at {int((~ok[row]).sum())} of {ok.shape[1]} test points"


def _grade_proof(part, answer, fp) -> Result:
    """1d and 1e: two identities between the student's own equations, each 7.5 points when it
    holds and the equations it combines are right."""
    spec = _PROOFS[part]
    max_points = homework.part(part).points
    name = f"answer_{part}"
    if not isinstance(answer, Mapping):
        raise _Wrong(f"{name} is {_describe(answer)}; expected a dict with the keys "
                     f"{', '.join(map(repr, spec['keys']))}.")
    P = _identity_points(int(fp["parts"][part]["identity_seed"]),
                         int(fp["parts"][part]["identity_points"]))
    n = len(P["m1"])
    own = {}
    for key, sub in spec["equations"].items():
        label = f"{name}[{key!r}]"
        own[key] = _own(sub, answer[key], label, P, n, fp) if key in answer else \
            _Own("wrong", f"{name} has no key {key!r} (your answer_{sub} belongs there)")
    points, feedback, undecided = 0.0, [], False
    for title, key, holds in spec["directions"]:
        credit, text, open_ = _direction(part, title, key, holds, answer, own, P, n, fp)
        points += credit
        feedback.append(text)
        undecided |= open_
    verdict = "undecided" if undecided else "correct" if points == max_points else "wrong"
    return Result(part, verdict, points, max_points, " ".join(feedback))


def _direction(part, title, key, holds_for, answer, own, P, n, fp):
    """(points, feedback, undecided) of one direction of a proof."""
    name = f"answer_{part}[{key!r}]"
    broken = [k for k, o in own.items() if o.E is None]
    if broken:
        return 0.0, f"{title}: cannot be checked — {_first_sentence(own[broken[0]].why)}", False
    if key not in answer:
        return 0.0, f"{title}: 0 — {name} is missing.", False
    try:
        holds, why, symbolic = holds_for(answer[key], own, P, n, fp["tolerance"]["identity"],
                                         name)
    except _Wrong as wrong:
        return 0.0, f"{title}: 0 — {wrong.message}", False
    if not holds:
        return 0.0, f"{title}: 0 — the identity does not hold ({why}).", False
    how = "confirmed symbolically" if symbolic else "confirmed numerically"
    for verdict, outcome in (("wrong", "is wrong"), ("undecided", "could not be decided")):
        bad = [k for k, o in own.items() if o.verdict == verdict]
        if bad:
            sub = _PROOFS[part]["equations"][bad[0]]
            text = (f"{title}: 0 — the identity holds ({how}), but your answer_{sub} {outcome}: "
                    f"{_first_sentence(own[bad[0]].why)}")
            return 0.0, text + (f" Fix {sub} first." if verdict == "wrong" else ""), \
                verdict == "undecided"
    return 7.5, f"{title}: holds ({how}), 7.5 points.", False


def _first_sentence(text: str) -> str:
    head = text.split(". ")[0].rstrip(".")
    return head[:300] + "."


def _matrix_values(value, shape, name, P, n):
    """A matrix answer's entries in placeholders (rows) and values, (rows, columns, n)."""
    flat, values = _values([x for row in _matrix(value, shape, name) for x in row], name, P, n)
    rows = [flat[i * shape[1]:(i + 1) * shape[1]] for i in range(shape[0])]
    return rows, values.reshape(shape[0], shape[1], n)


def _b_implies_a(value, own, P, n, tol, name):
    """T·E_b = E_a with q2 on the coordinate map, λ free."""
    E_a, E_b = own["a"].E, own["b"].E
    T, T_values = _matrix_values(value, (3, len(E_b)), name, P, n)
    holds, why = _identity(T_values * E_b[None], E_a, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_product(T, own["b"], own["a"]))


def _a_implies_b(value, own, P, n, tol, name):
    """E_b(λ = λ*) = C·E_a with q2 on the coordinate map."""
    if not isinstance(value, Mapping) or not {"lam", "C"} <= set(value):
        raise _Wrong(f"{name} must be a dict {{\"lam\": λ*, \"C\": C}}; got "
                     f"{_describe(value)}.")
    (lam,), (lam_values,) = _values([_scalar(value["lam"], f"{name}['lam']")],
                                    f"{name}['lam']", P, n)
    E_b_star = _compile(own["b"].plain, EX1)(dict(P) | {"lam": lam_values}, n)
    C, C_values = _matrix_values(value["C"], (len(E_b_star), 3), f"{name}['C']", P, n)
    holds, why = _identity(C_values * own["a"].E[None], E_b_star, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_a_implies_b(lam, C, own))


def _c_implies_a(value, own, P, n, tol, name):
    """M·E_c = E_a."""
    M, M_values = _matrix_values(value, (3, len(own["c"].E)), name, P, n)
    holds, why = _identity(M_values * own["c"].E[None], own["a"].E, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_product(M, own["c"], own["a"]))


def _a_implies_c(value, own, P, n, tol, name):
    """W·E_a = E_c."""
    W, W_values = _matrix_values(value, (len(own["c"].E), 3), name, P, n)
    holds, why = _identity(W_values * own["a"].E[None], own["c"].E, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_product(W, own["a"], own["c"]))


_PROOFS = {
    "1d": {"keys": ("a", "b", "b_implies_a", "a_implies_b"),
           "equations": {"a": "1a", "b": "1b"},
           "directions": (("(b) ⇒ (a), T·E_b = E_a", "b_implies_a", _b_implies_a),
                          ("(a) ⇒ (b), E_b(λ*) = C·E_a", "a_implies_b", _a_implies_b))},
    "1e": {"keys": ("a", "c", "c_implies_a", "a_implies_c"),
           "equations": {"a": "1a", "c": "1c"},
           "directions": (("(c) ⇒ (a), M·E_c = E_a", "c_implies_a", _c_implies_a),
                          ("(a) ⇒ (c), W·E_a = E_c", "a_implies_c", _a_implies_c))},
}


# --------------------------------------------------------------------------- symbolic check
def _confirm(compute) -> bool:
    """Run a symbolic confirmation under its own short time limit: True when it proves the
    identity, False when it cannot (too slow, or a form it does not reduce)."""
    try:
        with time_limit(CONFIRM_TIME):
            return bool(compute())
    except TimeLimit:
        if _deadlines and time.monotonic() >= _deadlines[-1]:
            raise  # the whole check is out of time, not just the confirmation
        return False
    except (Exception, RecursionError):
        return False


_S, _C = sp.Dummy("S"), sp.Dummy("C")


def _on_the_map(expr):
    """Particle 2 by the coordinate map, with its rates and accelerations."""
    y = EX1.symbol
    h, th, w, a = y["h"], y["theta"], y["theta_dot"], y["theta_ddot"]
    s, c = sp.sin(th), sp.cos(th)
    return expr.xreplace({
        y["x2"]: y["x1"] + h * c, y["y2"]: y["y1"] + h * s,
        y["x2_dot"]: y["x1_dot"] - h * s * w, y["y2_dot"]: y["y1_dot"] + h * c * w,
        y["x2_ddot"]: y["x1_ddot"] - h * (c * w**2 + s * a),
        y["y2_ddot"]: y["y1_ddot"] - h * (s * w**2 - c * a)})


def _vanishes(expr) -> bool:
    """Whether an expression in the placeholders is identically zero: as a rational function of
    the variables with sin θ, cos θ as two more (sympy's sparse fields, exact and fast), whose
    numerator must be a multiple of sin² θ + cos² θ − 1."""
    th = EX1.symbol["theta"]
    kinds = (sp.sin, sp.cos, sp.tan, sp.cot, sp.sec, sp.csc)
    if any(f.args[0] != th for f in expr.atoms(*kinds)):
        expr = sp.expand_trig(expr)
    trig = {sp.sin(th): _S, sp.cos(th): _C, sp.tan(th): _S / _C, sp.cot(th): _C / _S,
            sp.sec(th): 1 / _C, sp.csc(th): 1 / _S}
    expr = expr.xreplace(trig)
    if th in expr.free_symbols:
        return False
    if expr == 0:
        return True
    _, f = sfield(expr)
    numerator = f.numer
    ring = numerator.ring
    if _S not in ring.symbols or _C not in ring.symbols:
        return numerator == 0
    circle = ring(_S) ** 2 + ring(_C) ** 2 - 1
    return numerator.rem([circle]) == 0


def _symbolic_product(K, source: _Own, target: _Own) -> bool:
    """K·E_source − E_target ≡ 0, entry by entry."""
    E_s = [_on_the_map(e) for e in source.plain.exprs]
    E_t = [_on_the_map(e) for e in target.plain.exprs]
    K = [[_on_the_map(x) for x in row] for row in K]
    return all(_vanishes(sum((k * e for k, e in zip(row, E_s, strict=True)), sp.S.Zero) - E_t[i])
               for i, row in enumerate(K))


def _symbolic_a_implies_b(lam, C, own) -> bool:
    """E_b(λ*) − C·E_a ≡ 0, entry by entry."""
    lam = _on_the_map(lam)
    E_b = [_on_the_map(e).xreplace({EX1.symbol["lam"]: lam}) for e in own["b"].plain.exprs]
    E_a = [_on_the_map(e) for e in own["a"].plain.exprs]
    C = [[_on_the_map(x) for x in row] for row in C]
    return all(_vanishes(E_b[i] - sum((c * e for c, e in zip(row, E_a, strict=True)),
                                      sp.S.Zero))
               for i, row in enumerate(C))


def _grade_1d(answer, fp):
    return _grade_proof("1d", answer, fp)


def _grade_1e(answer, fp):
    return _grade_proof("1e", answer, fp)


# =========================================================================== exercise 2
# Which inertia models an answer is judged in and what its agreement on each assembly branch
# means: lib.grading.linkage.


def _fits_2(values: Mapping, fp, model) -> dict:
    """Per quantity (τ, F_Ox, ...): its per-point agreement with the model's reference."""
    reference = fp["exercise2"]["reference"][model]
    rtol = fp["tolerance"]["relative"]
    return {k: _agreement(v, reference[k], rtol)[0] for k, v in values.items()}


def _grade_2a(answer, fp) -> Result:
    name = "answer_2a"
    if isinstance(answer, (list, tuple)) and len(answer) == 1:
        answer = answer[0]
    exprs = _entries(answer, name, _EXPECTED["2a"])
    if len(exprs) != 1:
        raise _Wrong(f"{name} has {len(exprs)} equations; expected {_EXPECTED['2a']} — with θ "
                     "the only generalized coordinate there is one equation of motion.")
    plain = _plain(exprs, EX2, name)
    pins = sorted(plain.used & set(_PINS))
    if pins:
        raise _Wrong(f"{name} contains the pin forces {', '.join(pins)}: they do no work and do "
                     "not enter the Euler–Lagrange equation in θ.")
    if "tau" not in plain.used:
        raise _Wrong(f"{name} does not contain τ (fourbar.tau): the equation of motion relates "
                     "the actuation torque to the crank's motion.")
    points = fp["exercise2"]["points"]
    n = len(points["theta"])
    linear = _linear_system(_compile(plain, EX2), points, ["tau"], n)
    if linear.nonlinear:
        raise _Wrong(f"{name} is not linear in τ: the torque enters the equation of motion "
                     "linearly.")
    coefficient, rhs = linear.A[:, 0, 0], linear.b[:, 0]
    _check_coefficient(coefficient, points, name)
    values = {"tau": rhs / coefficient}
    tol = fp["tolerance"]
    branches = points["branch"]
    models = linkage.candidate_models(plain.used)
    fits = {m: linkage.branch_fit(_fits_2(values, fp, m)["tau"], branches) for m in models}
    for wanted in ("both", linkage.STATED_BRANCH):
        for model in models:
            if fits[model] == wanted:
                head = f"Correct: your equation gives the right τ at all {n} test points." \
                    if wanted == "both" else "Correct: " + linkage.branch_sentence(
                        "your equation is", _fits_2(values, fp, model)["tau"], branches)
                return Result("2a", "correct", 20, 20,
                              " ".join(x for x in (head, linkage.MODEL_NOTES[model]) if x))
    comparisons = {m: _compare(values, fp["exercise2"]["reference"][m], tol) for m in models}
    for model in models:
        if comparisons[model]["tau"][0] == "close":
            raise _Undecided(_close_message(comparisons[model], EX2, n))
    for model in models:
        if fits[model] == linkage.OTHER_BRANCH:
            raise _Wrong(" ".join(x for x in (
                linkage.other_branch_sentence("Your equation is", branches),
                linkage.MODEL_NOTES[model]) if x), ("2a.other_branch",))
    for model in models:
        for mistake in fp["parts"]["2a"]["mistakes"]:
            if _matches(values, mistake["values"][model], tol):
                raise _Wrong(f"✗ Recognised a common mistake: {mistake['name']}. "
                             f"{mistake['hint']}", (mistake["id"],))
    model = models[0]
    raise _Wrong(" ".join([f"Your equation is linear in τ, but the τ it gives differs from the "
                           f"reference at {comparisons[model]['tau'][1]} of {n} test points.",
                           *_missing_inputs_2(plain.used), *_model_note_wrong(models)]))


def _model_note_wrong(models) -> list[str]:
    return [linkage.NEITHER_MODEL] if len(models) > 1 else []


def _check_coefficient(coefficient, points, name):
    """τ's coefficient in 2a must not vanish (nor blow up) at any point."""
    n = len(coefficient)
    typical = np.median(np.abs(coefficient))
    vanishing = (np.abs(coefficient) <= 1e-12) | (np.abs(coefficient) < COLLAPSE * typical)
    if vanishing.any():
        at, guess = _state_text(points, int(np.nonzero(vanishing)[0][0]))
        raise _Wrong(f"τ's coefficient in {name} is zero at {int(vanishing.sum())} of {n} test "
                     f"points (at {at}{guess}): the equation does not determine τ there, while "
                     "the equation of motion does at every state.")
    if np.any(np.abs(coefficient) > typical / COLLAPSE):
        at, guess = _state_text(points, int(np.argmax(np.abs(coefficient))), "divided")
        raise _Wrong(f"At {at} {name} is unbounded{guess}: far larger than at every other test "
                     "state, it is not defined there. Do not divide the equation by a factor "
                     "that can vanish.")


def _missing_inputs_2(used) -> list[str]:
    hints = []
    if "G" not in used:
        hints.append("G does not appear: gravity acts on every link.")
    masses = [k for k in ("m1", "m2", "m3") if k not in used]
    if masses:
        hints.append(f"{', '.join(masses)} do{'es' * (len(masses) == 1)} not appear: every link "
                     "has mass.")
    return hints


_QUANTITIES = {"tau": ("tau",), "F_O": ("F_Ox", "F_Oy"), "F_A": ("F_Ax", "F_Ay"),
               "F_B": ("F_Bx", "F_By"), "F_C": ("F_Cx", "F_Cy")}
_CREDIT = {"tau": 8, "F_O": 3, "F_A": 3, "F_B": 3, "F_C": 3}
_MEANING = {"F_O": "the force of the ground on link 1 at O", "F_A": "the force of link 1 on "
            "link 2 at A", "F_B": "the force of link 2 on link 3 at B",
            "F_C": "the force of the ground on link 3 at C"}


def _grade_2b(answer, fp) -> Result:
    points = fp["exercise2"]["points"]
    n = len(points["theta"])
    if isinstance(answer, Mapping):
        values, problems, used = _solved_form(answer, points, n)
    else:
        values, problems, used = _equation_form(answer, points, n)
    return _score_2b(values, problems, used, fp, n)


def _key_spelling(key) -> str:
    """A dict key as the quantity it names: "F_A", "FA", "f_a", "τ" and fourbar.tau all spell
    "fa" or "tau" (no two quantities of 2b share a spelling, so case does not matter here)."""
    if isinstance(key, AppliedUndef):
        key = key.func.__name__
    elif isinstance(key, sp.Symbol):
        key = key.name
    return _spelling(_text_of(key)).replace(" ", "").casefold()


def _quantities_of(answer: Mapping):
    """{quantity: (how it was given, value)} of a mapping answer, matching keys by their
    spelling and accepting a pin force as two component keys ("F_Ox", "F_Oy"); and the keys
    that name nothing (ignored, with a note)."""
    keys = list(answer)
    by_spelling = {}
    for key in keys:
        by_spelling.setdefault(_key_spelling(key), []).append(key)
    found, used = {}, set()
    for quantity, components in _QUANTITIES.items():
        exact = [k for k in keys if isinstance(k, str) and k == quantity]
        same = exact or by_spelling.get(_key_spelling(quantity), [])
        if same:
            found[quantity] = (same[0], answer[same[0]])
            used.add(id(same[0]))
            continue
        parts = [by_spelling.get(_key_spelling(c), []) for c in components]
        if quantity != "tau" and all(parts):
            found[quantity] = (" and ".join(map(repr, (p[0] for p in parts))),
                               (answer[parts[0][0]], answer[parts[1][0]]))
            used.update(id(p[0]) for p in parts)
    extra = sorted(_text_of(k) for k in keys if id(k) not in used)
    return found, extra


def _solved_form(answer: Mapping, points, n):
    """The mapping form: each quantity an expression (τ) or a pair of them, judged on its own
    so that one broken entry costs only its own points. Keys that name no quantity are
    ignored, with a note."""
    name = "answer_2b"
    problems, values, used = {}, {}, set()
    found, extra = _quantities_of(answer)
    for quantity, keys in _QUANTITIES.items():
        label = f"{name}[{quantity!r}]"
        if quantity not in found:
            problems[quantity] = f"{name} has no {quantity!r}"
            continue
        try:
            _, value = found[quantity]
            entries = [_scalar(value, label)] if quantity == "tau" else _pair(value, label)
            plain = _plain(entries, EX2, label)
            unknown = sorted(plain.used & {"tau", *_PINS})
            if unknown:
                raise _Wrong(f"{label} still contains the unknowns {', '.join(unknown)}: in the "
                             "mapping form every value is solved (in θ, φ, ψ, their rates and "
                             "the parameters)")
            table = _compile(plain, EX2)(points, n)
        except _Wrong as wrong:
            problems[quantity] = wrong.message.rstrip(".")
            continue
        used |= plain.used
        values |= dict(zip(keys, table, strict=True))
    if extra:
        problems["extra"] = f"(Ignored keys, which name no quantity of 2b: {', '.join(extra)}.)"
    return values, problems, used


def _pair(value, name):
    if isinstance(value, sp.MatrixBase):
        entries = list(value) if 1 in value.shape else None
    elif isinstance(value, np.ndarray):
        entries = list(np.ravel(value)) if value.size == 2 else None
    elif isinstance(value, (list, tuple, sp.Tuple)):
        entries = list(value)
        if len(entries) == 2 and all(isinstance(x, (list, tuple)) and len(x) == 1
                                     for x in entries):
            entries = [x[0] for x in entries]  # a column [[Fx], [Fy]]
    else:
        entries = None
    if entries is None or len(entries) != 2:
        raise _Wrong(f"{name} is {_describe(value)}; expected a pair (Fx, Fy).")
    return [_scalar(x, name) for x in entries]


def _equation_form(answer, points, n):
    """The nine Newton–Euler equations in τ and the pin forces, solved at every point."""
    name = "answer_2b"
    exprs = _entries(answer, name, _EXPECTED["2b"])
    plain = _plain(exprs, EX2, name)
    unknowns = [k for k in ("tau", *_PINS) if k in plain.used]
    if not unknowns:
        raise _Wrong(f"{name} contains neither τ nor a pin force (fourbar.tau, fourbar.F_Ox, "
                     "...): the nine equations are in these unknowns.")
    linear = _linear_system(_compile(plain, EX2), points, unknowns, n)
    if linear.nonlinear:
        raise _Wrong(f"{name} is not linear in {_labels(EX2, linear.nonlinear)}: Newton–Euler "
                     "equations are linear in the torque and the pin forces.")
    solution = _solve(linear.A, linear.b)
    if solution.zero_rows:
        rows = ", ".join(map(str, solution.zero_rows))
        raise _Wrong(f"Equation {rows} of {name} contains no unknown and is not zero at the test "
                     "states.")
    if not solution.consistent.all():
        raise _Wrong(f"{name} is inconsistent at {int((~solution.consistent).sum())} of {n} "
                     "test points: no torque and pin forces satisfy all of its equations.")
    if solution.unbounded.any():
        _check_rank(solution, unknowns, points, EX2, name, "τ and the pin forces")
    problems, values = {}, {}
    for j, key in enumerate(unknowns):
        if solution.determined[j]:
            values[key] = solution.u[:, j]
    for quantity, keys in _QUANTITIES.items():
        absent = [k for k in keys if k not in plain.used]
        loose = [k for k in keys if k in plain.used and k not in values]
        if absent:
            problems[quantity] = f"{_labels(EX2, absent)} {_verb(absent, 'does', 'do')} not " \
                                 "appear in your equations"
        elif loose:
            problems[quantity] = f"your equations do not determine {_labels(EX2, loose)}" + \
                _where_rank_is_lost(solution, [unknowns.index(k) for k in loose], points)
    if len(exprs) < 9:
        problems["count"] = f"({len(exprs)} equations: the three links give nine)"
    return values, problems, plain.used


def _where_rank_is_lost(solution, columns, points) -> str:
    """" at θ = π/2 (multiplied by cos θ?)" when the equations lose rank at some states only."""
    lost = ~solution.determined_at[:, columns].all(axis=1)
    if lost.all() or not lost.any():
        return ""
    at, guess = _state_text(points, int(np.nonzero(lost)[0][0]))
    return f" at {at}{guess}: they lose rank there ({int(lost.sum())} of {len(lost)} test states)"


def _verb(items, one: str, many: str) -> str:
    return one if len(items) == 1 else many


_NOTES_2B = ("count", "extra")


def _score_2b(values, problems, used, fp, n) -> Result:
    """Credit per quantity, in the inertia model that gives the most (point masses or uniform
    rods for an answer without I_i); the verdict follows the points: correct exactly when
    every quantity is credited and nothing is undecided."""
    models = linkage.candidate_models(used)
    scored = [_score_2b_in(model, values, problems, fp, n) for model in models]
    points, lines, mistakes, undecided, model = max(scored, key=lambda r: (r[0], bool(r[2])))
    verdict = "undecided" if undecided else "correct" if points == 20 else "wrong"
    if verdict == "correct":
        fully = all(_branch_of(values, fp, model, k) == "both" for k in _QUANTITIES)
        head = f"Correct: τ and all four pin forces are right at all {n} test points." if fully \
            else "Correct: " + " ".join(lines)
        notes = [problems[k] for k in _NOTES_2B if k in problems]
        return Result("2b", "correct", 20, 20, " ".join(
            x for x in (head, *notes, linkage.MODEL_NOTES[model]) if x), mistakes)
    lines += [problems[k] for k in _NOTES_2B if k in problems]
    lines += [linkage.MODEL_NOTES[model]] if points > 0 or len(models) == 1 else \
        _model_note_wrong(models)
    return Result("2b", verdict, points, 20, " ".join(x for x in lines if x), mistakes)


def _branch_of(values, fp, model, quantity):
    keys = _QUANTITIES[quantity]
    if not all(k in values for k in keys):
        return None
    fits = _fits_2({k: values[k] for k in keys}, fp, model)
    return linkage.branch_fit(np.all([fits[k] for k in keys], axis=0),
                              fp["exercise2"]["points"]["branch"])


def _score_2b_in(model, values, problems, fp, n):
    """(points, feedback lines, mistake ids, undecided, model) of 2b in one inertia model."""
    reference = fp["exercise2"]["reference"][model]
    tol = fp["tolerance"]
    branches = fp["exercise2"]["points"]["branch"]
    comparison = _compare(values, reference, tol)
    points, lines, wrong_keys, undecided, other = 0.0, [], [], False, []
    for quantity, keys in _QUANTITIES.items():
        label = "τ" if quantity == "tau" else quantity
        if quantity in problems:
            lines.append(f"{label}: 0 — {problems[quantity]}.")
            continue
        states = [comparison[k][0] for k in keys]
        branch = _branch_of(values, fp, model, quantity)
        if branch in ("both", linkage.STATED_BRANCH):
            points += _CREDIT[quantity]
            lines.append(f"{label} right (+{_CREDIT[quantity]})." if branch == "both" else
                         f"{label} right for the {branch} assembly (+{_CREDIT[quantity]}).")
        elif branch == linkage.OTHER_BRANCH:
            other.append(label)
            lines.append(f"{label}: right for the {branch} assembly only (0/{_CREDIT[quantity]}).")
        elif "wrong" not in states:
            undecided = True
            lines.append(f"{label}: nearly right — flagged for a human.")
        else:
            wrong_keys.extend(k for k in keys if comparison[k][0] != "right")
            lines.append(f"{label}: wrong (0/{_CREDIT[quantity]}).")
    mistakes, hints = _mistakes_2b(values, wrong_keys, fp, model, reference)
    on_branch = [q for q in _QUANTITIES if q not in problems
                 and _branch_of(values, fp, model, q) == linkage.STATED_BRANCH]
    if on_branch:
        first = _QUANTITIES[on_branch[0]][0]
        ok = _fits_2({first: values[first]}, fp, model)[first]
        hints.append(linkage.branch_sentence("Your values are", ok, branches))
    if other:
        mistakes = (*mistakes, "2b.other_branch")
        hints.append(linkage.other_branch_sentence(f"{', '.join(other)} "
                                                   f"{_verb(other, 'is', 'are')}", branches))
    return points, lines + hints, tuple(mistakes), undecided, model


def _mistakes_2b(values, wrong_keys, fp, model, reference):
    """Name what explains the wrong quantities: pin forces of the opposite sign (the pin's
    meaning), and a mistake whose fingerprint matches every wrong quantity."""
    if not wrong_keys:
        return (), []
    tol = fp["tolerance"]
    hints, mistakes, rest = [], [], []
    flipped = []
    for key in wrong_keys:
        if key != "tau" and _agreement(-values[key], reference[key], tol["relative"])[0].all():
            flipped.append(key)
        else:
            rest.append(key)
    pins = sorted({k[:3] for k in flipped})
    if pins:
        mistakes.append("2b.pin_sign")
        meaning = "; ".join(f"{p} is {_MEANING[p]}" for p in pins)
        hints.append(f"✗ {', '.join(k for k in flipped)} {'has' if len(flipped) == 1 else 'have'}"
                     f" the opposite sign: {meaning}.")
    if rest:
        subset = {k: values[k] for k in rest}
        for mistake in fp["parts"]["2b"]["mistakes"]:
            if _matches(subset, mistake["values"][model], tol):
                mistakes.append(mistake["id"])
                hints.append(f"✗ Recognised a common mistake: {mistake['name']}. "
                             f"{mistake['hint']}")
                break
    return tuple(mistakes), hints


_GRADERS = {
    "1a": lambda answer, fp: _grade_motion("1a", answer, fp),
    "1b": lambda answer, fp: _grade_motion("1b", answer, fp),
    "1c": lambda answer, fp: _grade_motion("1c", answer, fp),
    "1d": _grade_1d,
    "1e": _grade_1e,
    "2a": _grade_2a,
    "2b": _grade_2b,
}
