"""An answer as the checker reads it: its equations as residuals, its symbols as the exercise's
placeholders.

:func:`residuals` turns an answer made of equations (a list, a Matrix, an Eq between matrices,
...) into a flat list of expressions, or raises :class:`~lib.grading.feedback.Wrong` saying
what was expected and what came; :func:`scalar` and :func:`matrix_of` do the same for one
entry and for a matrix. :func:`in_placeholders` then replaces the coordinates, their
derivatives and the parameters by the placeholders of the exercise (:data:`EX1`, :data:`EX2`),
matched by name in every spelling the book shows; whatever the exercise does not have is named,
with the nearest book name. Nothing is sympified: no text is ever evaluated.

>>> from lib.symbols import ex1, t
>>> residuals([sp.Eq(ex1.x1.diff(t, 2), 1), ex1.y1], "answer_1a", "equations")
[Derivative(x1(t), (t, 2)) - 1, y1(t)]
>>> sorted(in_placeholders([ex1.m1 * ex1.x1.diff(t, 2)], EX1, "answer_1a").used)
['m1', 'x1_ddot']
>>> EX1.parameter("f_1x"), EX1.parameter("f1x"), spelling_of("θ_1")
('f1x', 'f1x', 'theta1')
"""

from __future__ import annotations

import difflib
import unicodedata
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from lib.grading.feedback import Wrong, describe
from lib.grading.language import N_, Messages, _
from lib.symbols import DERIVATIVE_SUFFIX, ex1, fourbar

__all__ = ["EX1", "EX2", "EXPECTED", "MAX_ENTRIES", "MAX_SIZE", "PINS", "Exercise", "Plain",
           "in_placeholders", "labelled", "matrix_of", "residuals", "scalar", "spelling_of"]

#: Answers with more nodes than this are refused (simplify them first).
MAX_SIZE = 200_000
#: More equations or entries than this in one answer are refused.
MAX_ENTRIES = 60


# =========================================================================== the variables
_DOT = {1: "\u0307", 2: "\u0308"}
_GREEK = {"theta": "θ", "lam": "λ", "phi": "φ", "psi": "ψ", "tau": "τ"}


def _dotted(label: str, order: int) -> str:
    """ẍ1 for ("x1", 2): the dots go on the first letter."""
    return label if order == 0 else unicodedata.normalize("NFC", label[0] + _DOT[order] + label[1:])


_GREEK_LETTERS = {"θ": "theta", "ϑ": "theta", "φ": "phi", "ϕ": "phi", "ψ": "psi",
                  "λ": "lambda", "τ": "tau"}


def spelling_of(name: str) -> str:
    """A name with underscores dropped and Greek letters spelled out: "f_1x" and "f1x", "θ"
    and "theta" have the same spelling (case is kept: g and G differ in exercise 2)."""
    for letter, word in _GREEK_LETTERS.items():
        name = name.replace(letter, word)
    return name.replace("_", "")


class Exercise:
    """The variables an exercise's answers may use, each a placeholder Dummy with a key (the
    fingerprints' name: "m1", "x1_dot", "lam") and a label for the feedback.

    Answers are matched by *name*, not by identity: a student's own ``Symbol("m1")`` or
    ``Function("x1")(t)`` (other assumptions) means the same as lib.symbols'. Every spelling
    the book shows is accepted — the sympy name (``f_1x``), the name in code (``ex1.f1x``,
    the notation table's "in code" column) — and any other with the same :func:`spelling_of`
    (``m_1``, ``θ``), as long as it names one symbol of the exercise only."""

    def __init__(self, namespace, parameters, functions, aliases=None, title=None,
                 source=None, angles=("theta",)):
        self.title = title or ("ex1" if namespace is ex1 else "fourbar")
        #: how the feedback names where a symbol comes from: "lib.symbols.ex1.{code}"
        self.source = source or f"lib.symbols.{self.title}.{{code}}"
        #: the angles whose special values the feedback names a state by
        self.angles = tuple(angles)
        #: the exercises whose symbols a wrong name may be ("a symbol of exercise 2")
        self.others = ()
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
            for spelling in {sympy_name, entry.name, spelling_of(sympy_name),
                             spelling_of(entry.name)}:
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

    @classmethod
    def declared(cls, title, parameters, functions, aliases=None, source=None,
                 angles=("theta",)):
        """An exercise of declared symbols rather than a :mod:`lib.symbols` namespace:
        ``parameters`` plain names, ``functions`` {name: highest order} (a practice problem's
        symbols, from its fingerprints)."""
        table = [_Declared(n, sp.Symbol(n)) for n in parameters]
        table += [_Declared(n, sp.Function(n)(sp.Symbol("t"))) for n in functions]
        return cls(_Table(table), tuple(parameters), dict(functions), aliases, title=title,
                   source=source, angles=angles)

    def parameter(self, name: str):
        """The key of the parameter a name spells, or None."""
        return self.parameters.get(name, self.parameters.get(spelling_of(name)))

    def function(self, name: str):
        """(key, highest order) of the coordinate a function name spells, or None."""
        return self.functions.get(name, self.functions.get(spelling_of(name)))

    def placeholder(self, function_name, order):
        key, top = self.function(function_name)
        return self.symbol[key + DERIVATIVE_SUFFIX[order]] if order <= top else None

    def spelled(self, key: str) -> str:
        """How the book writes a symbol: ``f_1x (lib.symbols.ex1.f1x)``."""
        sympy_name, code = self.book_name[key]
        # a practice problem's source is a message (N_): "in symbols({key})"
        where = _(self.source).format(code=code, key=repr(self.title))
        return f"{sympy_name} ({where})"


@dataclass(frozen=True)
class _Declared:
    """A declared symbol, as a row of a namespace's table."""

    name: str
    symbol: object


@dataclass(frozen=True)
class _Table:
    table: list


EX1 = Exercise(ex1, ("m1", "m2", "h", "g", "f1x", "f1y", "f2x", "f2y"),
               {"x1": 2, "y1": 2, "theta": 2, "x2": 2, "y2": 2, "lam": 0},
               # sympy.physics.mechanics.LagrangesMethod names its multiplier lam1(t)
               aliases={"lam1": "lam", "lambda1": "lam"})
EX2 = Exercise(fourbar, ("a", "h", "b", "g", "m1", "m2", "m3", "I1", "I2", "I3", "G",
                         "F_Ox", "F_Oy", "F_Ax", "F_Ay", "F_Bx", "F_By", "F_Cx", "F_Cy"),
               {"theta": 2, "phi": 2, "psi": 2, "tau": 0})
EX1.others, EX2.others = (EX2,), (EX1,)
PINS = ("F_Ox", "F_Oy", "F_Ax", "F_Ay", "F_Bx", "F_By", "F_Cx", "F_Cy")
_INERTIAS = ("I1", "I2", "I3")


def labelled(exercise, keys) -> str:
    """The feedback's labels of keys, in order: "ẍ1, θ̈" for ("x1_ddot", "theta_ddot")."""
    return ", ".join(exercise.label.get(k, k) for k in keys)


# =========================================================================== answer → residuals
#: What each part's answer should be, for the feedback (translated when read).
EXPECTED = Messages({
    "1a": N_("a list of three equations (sp.Eq, or expressions meaning \"= 0\"), a 3×1 "
             "Matrix, or one Eq between matrices"),
    "1b": N_("a list of the four Cartesian equations (sp.Eq or expressions; the constraint may "
             "be a fifth), a column Matrix, or Eq between matrices"),
    "1c": N_("a list of three equations (sp.Eq or expressions), a 3×1 Matrix, or one Eq "
             "between matrices"),
    "2a": N_("one equation (sp.Eq or an expression meaning \"= 0\") that contains τ"),
    "2b": N_("a dict {\"tau\": τ, \"F_O\": (Fx, Fy), \"F_A\": ..., \"F_B\": ..., \"F_C\": ...} "
             "or the list of the nine Newton–Euler equations"),
})


def residuals(answer, name: str, expected: str, depth: int = 0) -> list[sp.Expr]:
    """The residuals (left − right) of an answer made of equations: a flat list of sympy
    expressions. Malformed answers raise Wrong with what was expected and what came."""
    if depth > 6:  # [Eq(Matrix, Matrix), ...] is four levels deep
        raise Wrong(_("{name} is nested too deeply; expected {expected}.").format(
            name=name, expected=expected))
    if answer is None:
        raise Wrong(_("{name} is None — nothing was assigned yet; expected {expected}.").format(
            name=name, expected=expected))
    if depth == 0 and _as_number(answer) is not None:
        raise Wrong(_("{name} is the number {number}; expected {expected}.").format(
            name=name, number=repr(answer), expected=expected))
    if isinstance(answer, (str, bytes)):
        text = answer if isinstance(answer, str) else answer.decode("utf-8", "replace")
        raise Wrong(_("{name} is a Python string ({text}): write sympy expressions (not text "
                      "in quotes), e.g. [sp.Eq(lhs, rhs), ...] with the symbols of "
                      "lib.symbols.").format(name=name, text=repr(text[:30])))
    if isinstance(answer, (bool, np.bool_, sp.logic.boolalg.BooleanAtom)):
        raise Wrong(_("{name} contains {value}: sympy decided an equation at once — its two "
                      "sides are numbers or identical. Check that both sides contain the "
                      "symbols they should.").format(name=name, value=answer))
    if isinstance(answer, Mapping):
        raise Wrong(_("{name} is {what}; expected {expected}.").format(
            name=name, what=describe(answer), expected=expected))
    if isinstance(answer, sp.Equality):
        return residuals(_difference(answer, name), name, expected, depth + 1)
    if isinstance(answer, sp.core.relational.Relational):
        raise Wrong(_("{name} contains the relation {relation}: only equations (sp.Eq) or "
                      "expressions meaning \"= 0\" are equations of motion.").format(
                          name=name, relation=str(answer)[:60]))
    if isinstance(answer, sp.MatrixBase):
        if min(answer.shape) > 1:
            raise Wrong(_("{name} is {what}; a column of equations has one column (expected "
                          "{expected}).").format(name=name, what=describe(answer),
                                                 expected=expected))
        return residuals(list(answer), name, expected, depth + 1)
    if isinstance(answer, sp.Expr):
        return [answer]
    number = _as_number(answer)
    if number is not None:
        return [number]
    if isinstance(answer, (list, tuple, sp.Tuple, np.ndarray)):
        items = list(np.ravel(answer)) if isinstance(answer, np.ndarray) else list(answer)
        if len(items) > MAX_ENTRIES:
            raise Wrong(_("{name} has {count} entries: too many; expected {expected}.").format(
                name=name, count=len(items), expected=expected))
        out = []
        for item in items:
            out.extend(residuals(item, name, expected, depth + 1))
        if len(out) > MAX_ENTRIES:
            raise Wrong(_("{name} has {count} equations: too many; expected {expected}.")
                        .format(name=name, count=len(out), expected=expected))
        return out
    raise Wrong(_("{name} contains {what}, which is not an equation; expected {expected}.")
                .format(name=name, what=describe(answer), expected=expected))


def _difference(eq: sp.Equality, name: str):
    lhs, rhs = eq.lhs, eq.rhs
    if isinstance(lhs, sp.MatrixBase) or isinstance(rhs, sp.MatrixBase):
        if not (isinstance(lhs, sp.MatrixBase) and isinstance(rhs, sp.MatrixBase)) or \
                lhs.shape != rhs.shape:
            raise Wrong(_("{name} has an Eq between a {left} and a {right}: both sides of a "
                          "matrix equation must have the same shape.").format(
                              name=name, left=_shape(lhs), right=_shape(rhs)))
    return lhs - rhs


def _shape(value) -> str:
    return _("{rows}×{cols} matrix").format(rows=value.rows, cols=value.cols) \
        if isinstance(value, sp.MatrixBase) else _("scalar")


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


def scalar(value, name: str) -> sp.Expr:
    """One expression (or number) — an entry of a matrix, λ*, τ."""
    if isinstance(value, sp.Expr):
        return value
    number = _as_number(value)
    if number is not None:
        return number
    raise Wrong(_("{name} is {what}; expected a sympy expression or a number.").format(
        name=name, what=describe(value)))


def matrix_of(value, shape, name: str) -> list[list[sp.Expr]]:
    """The entries of a matrix answer (a sympy Matrix or nested lists), checked for shape.
    Entries are taken as they are — never sympified, so no text is ever evaluated."""
    if isinstance(value, sp.MatrixBase):
        rows = value.tolist()
    elif isinstance(value, (list, tuple)) and all(isinstance(r, (list, tuple)) for r in value):
        rows = [list(r) for r in value]
    else:
        raise Wrong(_("{name} is {what}; expected a {rows}×{cols} Matrix.").format(
            name=name, what=describe(value), rows=shape[0], cols=shape[1]))
    got = (len(rows), len(rows[0]) if rows else 0)
    if got != shape or any(len(r) != shape[1] for r in rows):
        raise Wrong(_("{name} is {rows}×{cols}; expected {expected_rows}×{expected_cols}.")
                    .format(name=name, rows=got[0], cols=got[1], expected_rows=shape[0],
                            expected_cols=shape[1]))
    entry = _("an entry of {name}").format(name=name)
    return [[scalar(x, entry) for x in r] for r in rows]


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
class Plain:
    """An answer's expressions in the exercise's placeholders, and which variables they use."""

    exprs: list
    used: set


def in_placeholders(exprs, exercise: Exercise, name: str) -> Plain:
    """Replace the coordinates, their derivatives and the parameters by the exercise's
    placeholders (matched by name). Anything else — a symbol, a function, a derivative of the
    wrong kind — is listed in a Wrong."""
    if _size(exprs, MAX_SIZE) > MAX_SIZE:
        raise Wrong(_("{name} has more than {size} terms and factors: too large to check. "
                      "Simplify it (e.g. sp.simplify or sp.expand on each equation).").format(
                          name=name, size=f"{MAX_SIZE:,}"))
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
        if any(isinstance(p, _UnknownFunction) for p in problems):  # t is in its arguments
            problems = [p for p in problems if p != _time_alone()]
        unique = list(dict.fromkeys(problems))
        raise Wrong(_("{name} uses what this exercise does not have: {problems}.").format(
            name=name, problems="; ".join(unique[:6])))
    exprs = [e.xreplace(renames) for e in exprs]
    used = {exercise.key_of[s] for e in exprs for s in e.free_symbols}
    return Plain(exprs, used)


class _UnknownFunction(str):
    """What is said about a function the exercise does not have (t is then in its arguments)."""


def _time_alone() -> str:
    return _("t on its own (time enters only through the coordinates)")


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
        problems.append(_("the derivative {derivative} (only time derivatives of the "
                          "coordinates are allowed)").format(derivative=str(d)[:50]))
        return None
    name = f.func.__name__
    if exercise.function(name) is None:
        problems.append(_UnknownFunction(_("the function {function}{hint}").format(
            function=f"{name}(t)", hint=_did_you_mean(name, exercise))))
        return None
    placeholder = exercise.placeholder(name, order)
    if placeholder is None:
        key, top = exercise.function(name)
        label = _GREEK.get(key, key)
        problems.append(_("{symbol} differentiated: it enters without derivatives").format(
            symbol=label) if top == 0 else _("{symbol} differentiated {order} times: equations "
                                             "of motion are of second order").format(
            symbol=label, order=order))
    return placeholder


def _function(f, exercise, problems):
    name = f.func.__name__
    known = exercise.function(name) is not None
    if known and len(f.args) == 1 and _is_time(f.args[0]):
        return exercise.placeholder(name, 0)
    problems.append(_UnknownFunction(_("the function {function}{hint}").format(
        function=str(f)[:40], hint=_did_you_mean(name, exercise))) if not known
        else _("{name} of {arguments} (coordinates are functions of t only)").format(
            name=name, arguments=f.args))
    return None


def _unknown_symbol(s, exercise) -> str:
    """What to say about a symbol the exercise does not have: a plain symbol with a coordinate's
    name (or λ's) gets the name of the function of time to use instead."""
    if _is_time(s):
        return _time_alone()
    namespace = exercise.title
    if exercise.function(s.name) is not None:
        key = exercise.function(s.name)[0]
        return _("the plain symbol {symbol} (use {function}, a function of time)").format(
            symbol=s.name, function=f"{namespace}.{key}")
    return _("the symbol {symbol}{hint}").format(symbol=s.name,
                                                 hint=_did_you_mean(s.name, exercise))


def _did_you_mean(name: str, exercise) -> str:
    """A hint for a name the exercise does not have: the book's spelling of the symbol it is
    closest to (same letters up to case, or nearly), or the other exercise's, or nothing."""
    for other in exercise.others:
        if (len(name) > 1 or name.isupper()) and (other.parameter(name) or other.function(name)):
            key = other.parameter(name) or other.function(name)[0]
            return _(" (a symbol of exercise {exercise}, {symbol})").format(
                exercise=1 if other is EX1 else 2, symbol=other.spelled(key))
    keys = {**exercise.parameters, **{k: v[0] for k, v in exercise.functions.items()}}
    folded = {spelling.casefold(): key for spelling, key in keys.items()}
    key = folded.get(spelling_of(name).casefold())
    if key is None:
        close = difflib.get_close_matches(spelling_of(name), list(keys), n=1, cutoff=0.75)
        key = keys[close[0]] if close else None
    return _(" — did you mean {symbol}?").format(symbol=exercise.spelled(key)) if key else ""
