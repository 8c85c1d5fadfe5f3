"""Answers to and from text: :func:`dumps` runs in the student's kernel, :func:`loads` in the
grader, which parses the text against a whitelist and never evaluates it.

The text is JSON. ``None``, booleans, numbers, strings and lists are themselves; every JSON
object is a one-key tag: ``{"sympy": srepr}`` for a sympy object (an expression, an equation,
a matrix), ``{"tuple": [...]}``, ``{"dict": {...}}`` (string keys), ``{"pairs": [[key, value],
...]}`` (a dict with other keys, such as sympy symbols) and ``{"unsupported": what}``
for a value that cannot travel (a function, a module...), which :func:`loads` refuses with a
reason. So an answer comes back as what it was:

>>> import sympy as sp
>>> from lib.symbols import ex1, t
>>> answer = {"tau": ex1.m1 * ex1.x1.diff(t, 2) + sp.Rational(1, 2), "F_O": (0, 1.5)}
>>> text = dumps(answer)
>>> loads(text) == answer
True
>>> loads(dumps([sp.Eq(ex1.x1, sp.cos(ex1.theta))]))
[Eq(x1(t), cos(theta(t)))]

The sympy text is parsed with :mod:`ast` and built by calling the whitelisted constructors
(``Symbol``, ``Function``, ``Add``, ``Mul``, ``Pow``, ``sin`` ... ``ImmutableDenseMatrix``:
:mod:`lib.grading.sympy_text`); anything else — a call of another name, an attribute, a
lambda, an operator, a subscript — is refused, as is text that is too large, too deep or holds
too large a number:

>>> loads('{"sympy": "__import__(\\'os\\').system(\\'ls\\')"}')
Traceback (most recent call last):
  ...
lib.grading.wire.WireError: answer text refused: attribute access ('.system')
>>> loads('{"sympy": "Symbol(\\'x\\') + exec(\\'1\\')"}')
Traceback (most recent call last):
  ...
lib.grading.wire.WireError: answer text refused: an operator ('+')

sympy evaluates as it builds — ``Pow(Mul(Integer(2**300), x), Integer(1000))`` *is* a
300 000-bit number times ``x**1000``, and one more power a 10**8-bit one —, so every built
object carries a bound on the bits of the numbers it holds and of those evaluation could make
from them (:class:`lib.grading.number_sizes.Size`: sums add the numerators' bits to the sum of
the denominators', products add bits, a power p/q multiplies them by about |p|/q + min(q, |p|),
elementary functions of inverse functions square, ``exp(c*log(b))`` is a power, a derivative's
``doit`` multiplies coefficients by exponents, a matrix is its largest entry), and a
constructor is called only when the bound of what it makes is within
``LIMITS["evaluation_bits"]``:

>>> loads('{"sympy": "Pow(Mul(Integer(%d), Symbol(\\'x\\')), Integer(1000))"}' % 2**300)
Traceback (most recent call last):
  ...
lib.grading.wire.WireError: answer text refused: Pow could make a number of up to 303010 bits
(at most 262144)
"""

from __future__ import annotations

import json
import math

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.repr import ReprPrinter

from lib.grading.sympy_text import LIMITS, Budget, WireError, check_brackets, parse_sympy, refuse

__all__ = ["LIMITS", "WireError", "dumps", "loads"]


# ----------------------------------------------------------------------------- dumps
class _Printer(ReprPrinter):
    """sympy's srepr, but an undefined function keeps its assumptions (``dynamicsymbols(...,
    real=True)`` is ``Function('x1', real=True)(t)``): srepr drops them, and ``x1(t)`` without
    them is a different object from the book's ``ex1.x1``."""

    def _print_FunctionClass(self, expr):
        if not issubclass(expr, AppliedUndef):
            return super()._print_FunctionClass(expr)
        assumptions = _minimal_assumptions(expr)
        extra = "".join(f", {key}={value}" for key, value in assumptions.items())
        return f"Function({expr.__name__!r}{extra})"


def _minimal_assumptions(function_class) -> dict:
    derived = dict(getattr(function_class, "_kwargs", {}) or {})
    if not derived:
        return {}
    for guess in ({"real": True}, {"positive": True}, {"nonnegative": True}):
        if sp.Function("probe", **guess)._kwargs == derived:
            return guess
    return {key: value for key, value in derived.items() if isinstance(value, bool)}


def _describe(value) -> str:
    kind = type(value)
    if callable(value) and getattr(value, "__name__", "") == "<lambda>":
        return "a lambda function"
    if kind.__name__ == "module":
        return f"a module ({getattr(value, '__name__', '?')})"
    if callable(value) and not isinstance(value, type):
        return f"a function or callable ({kind.__name__})"
    return f"a {kind.__module__}.{kind.__qualname__} object"


def _encode(value, depth: int, cache: dict | None):
    if depth > LIMITS["depth"]:
        return {"unsupported": "containers nested too deeply"}
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        return value
    if isinstance(value, sp.Basic) and cache is not None:
        # sympy's Basic objects are immutable: the same object always has the same text (the
        # cache keeps the object, so its id is not reused)
        hit = cache.get(id(value))
        if hit is None:
            hit = cache[id(value)] = (value, _Printer().doprint(value))
        return {"sympy": hit[1]}
    if isinstance(value, (sp.Basic, sp.MatrixBase)):
        return {"sympy": _Printer().doprint(value)}
    if isinstance(value, list):
        return [_encode(v, depth + 1, cache) for v in value]
    if isinstance(value, tuple):
        return {"tuple": [_encode(v, depth + 1, cache) for v in value]}
    if isinstance(value, dict):
        if all(isinstance(k, str) for k in value):
            return {"dict": {k: _encode(v, depth + 1, cache) for k, v in value.items()}}
        # keys that are sympy symbols ({fourbar.tau: ...}) or numbers: as pairs
        return {"pairs": [[_encode(k, depth + 1, cache), _encode(v, depth + 1, cache)]
                          for k, v in value.items()]}
    if type(value).__module__ == "numpy" and hasattr(value, "tolist"):
        # numpy arrays and scalars travel as lists and Python numbers
        return _encode(value.tolist(), depth + 1, cache)
    return {"unsupported": _describe(value)}


def dumps(value, cache: dict | None = None) -> str:
    """The answer as wire text (JSON; sympy objects as srepr). Never raises for an odd
    value: what cannot travel is marked ``unsupported`` and refused by :func:`loads`.
    ``cache`` (a dict kept between calls) saves printing the same sympy object twice."""
    return json.dumps(_encode(value, 0, cache), ensure_ascii=True)


# ----------------------------------------------------------------------------- loads
def _parse_int(text: str) -> int:
    digits = text.lstrip("-")
    if len(digits) * math.log2(10) > LIMITS["integer_bits"] + 4:
        refuse(f"an integer of {len(digits)} digits (at most {LIMITS['integer_bits']} bits)")
    return int(text)


def _parse_constant(name: str) -> float:
    return float(name)  # NaN, Infinity, -Infinity: Python floats a student may have computed


def loads(text, memo: dict | None = None):
    """The value :func:`dumps` wrote, rebuilt with whitelisted constructors only. Raises
    :class:`WireError` naming what was refused (or why the text cannot be read). ``memo`` (a
    dict kept between calls on one submission's answers) builds a sympy leaf that occurs
    again — answer_1d holds answer_1a and answer_1b — only once."""
    if not isinstance(text, str):
        refuse(f"the text is a {type(text).__name__}, not a str")
    if len(text) > LIMITS["text_chars"]:
        refuse(f"{len(text)} characters (at most {LIMITS['text_chars']})")
    check_brackets(text, "[{", "]}")
    try:
        data = json.loads(text, parse_int=_parse_int, parse_constant=_parse_constant)
    except WireError:
        raise
    except (ValueError, RecursionError) as error:
        raise WireError(f"answer text is not valid JSON: {error}") from None
    return _decode(data, 0, Budget(memo))


def _decode(data, depth: int, budget: Budget):
    if depth > LIMITS["depth"]:
        refuse(f"containers nested more than {LIMITS['depth']} deep")
    budget.spend(1)
    if data is None or isinstance(data, (bool, int, float, str)):
        return data
    if isinstance(data, list):
        return [_decode(v, depth + 1, budget) for v in data]
    if not isinstance(data, dict) or len(data) != 1:
        refuse("a JSON object that is not a one-key tag")
    ((tag, inner),) = data.items()
    if tag == "sympy" and isinstance(inner, str):
        if inner not in budget.memo:  # sympy objects are immutable: one can be shared
            budget.memo[inner] = parse_sympy(inner, budget)
        value = budget.memo[inner]
        # a mutable matrix must not be shared between two places of an answer
        return value.copy() if isinstance(value, sp.MatrixBase) \
            and not isinstance(value, sp.Basic) else value
    if tag == "tuple" and isinstance(inner, list):
        return tuple(_decode(v, depth + 1, budget) for v in inner)
    if tag == "dict" and isinstance(inner, dict):
        return {k: _decode(v, depth + 1, budget) for k, v in inner.items()}
    if tag == "pairs" and isinstance(inner, list):
        found = {}
        for pair in inner:
            if not (isinstance(pair, list) and len(pair) == 2):
                refuse("a dict's pairs must be [key, value] lists")
            key = _decode(pair[0], depth + 1, budget)
            try:
                hash(key)
            except TypeError:
                refuse(f"a dict key that cannot be a key (a {type(key).__name__})")
            found[key] = _decode(pair[1], depth + 1, budget)
        return found
    if tag == "unsupported" and isinstance(inner, str):
        raise WireError(f"the answer is (or contains) {inner[:120]}, which cannot be graded: "
                        "expected sympy expressions, equations, matrices, lists, tuples, dicts")
    refuse(f"unknown tag {str(tag)[:40]!r}")
