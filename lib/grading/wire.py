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
(``Symbol``, ``Function``, ``Add``, ``Mul``, ``Pow``, ``sin`` ... ``ImmutableDenseMatrix``);
anything else — a call of another name, an attribute, a lambda, an operator, a subscript — is
refused, as is text that is too large, too deep or holds too large a number:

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
from them (:class:`_Size`: sums add the numerators' bits to the sum of the denominators',
products add bits, a power p/q multiplies them by about |p|/q + min(q, |p|), elementary
functions of inverse functions square, ``exp(c*log(b))`` is a power, a derivative's ``doit``
multiplies coefficients by exponents, a matrix is its largest entry), and a constructor is
called only when the bound of what it makes is within ``LIMITS["evaluation_bits"]``:

>>> loads('{"sympy": "Pow(Mul(Integer(%d), Symbol(\\'x\\')), Integer(1000))"}' % 2**300)
Traceback (most recent call last):
  ...
lib.grading.wire.WireError: answer text refused: Pow could make a number of up to 303010 bits
(at most 262144)
"""

from __future__ import annotations

import ast
import json
import math
import re
from typing import NamedTuple

import sympy as sp
from sympy.core.assumptions import _assume_defined
from sympy.core.function import AppliedUndef
from sympy.printing.repr import ReprPrinter

__all__ = ["LIMITS", "WireError", "dumps", "loads"]

#: What :func:`loads` accepts at most. Real answers are far below every one (the largest, the
#: four-bar's nine Newton–Euler equations, is about 20 000 characters and 2 000 nodes).
LIMITS = {
    "text_chars": 1_000_000,  # the whole answer's text
    "nodes": 100_000,  # syntax-tree nodes of all its sympy leaves together
    "depth": 100,  # nesting of calls (and of JSON containers)
    "integer_bits": 1024,  # any integer literal
    # a bound on any number sympy's evaluation could make as the answer is rebuilt, or by
    # doit(): conservative (the largest real answer, a closed-form four-bar torque derived by
    # sympy, gets 75 000; the book's own under 1 000); a 2**18-bit number is still quick to
    # compute with, a 10**9-bit one takes minutes and gigabytes
    "evaluation_bits": 2**18,
    "exponent": 1000,  # |p| and q of a numeric exponent p/q
    "float_precision": 1000,  # bits
    "expanded_exponent": 100,  # n of a power of a sum in re() or im(), which multiply it out
    "name_chars": 200,  # a symbol's or function's name
    "derivative_order": 10,
    "matrix_entries": 10_000,
}


class WireError(ValueError):
    """The answer's text was refused or could not be read; the message says why."""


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
def _refuse(reason: str):
    raise WireError(f"answer text refused: {reason}")


class _Budget:
    def __init__(self, memo=None):
        self.nodes = 0
        self.memo = memo if memo is not None else {}

    def spend(self, count: int):
        self.nodes += count
        if self.nodes > LIMITS["nodes"]:
            _refuse(f"more than {LIMITS['nodes']} syntax nodes")


def _parse_int(text: str) -> int:
    digits = text.lstrip("-")
    if len(digits) * math.log2(10) > LIMITS["integer_bits"] + 4:
        _refuse(f"an integer of {len(digits)} digits (at most {LIMITS['integer_bits']} bits)")
    return int(text)


def _parse_constant(name: str) -> float:
    return float(name)  # NaN, Infinity, -Infinity: Python floats a student may have computed


def loads(text, memo: dict | None = None):
    """The value :func:`dumps` wrote, rebuilt with whitelisted constructors only. Raises
    :class:`WireError` naming what was refused (or why the text cannot be read). ``memo`` (a
    dict kept between calls on one submission's answers) builds a sympy leaf that occurs
    again — answer_1d holds answer_1a and answer_1b — only once."""
    if not isinstance(text, str):
        _refuse(f"the text is a {type(text).__name__}, not a str")
    if len(text) > LIMITS["text_chars"]:
        _refuse(f"{len(text)} characters (at most {LIMITS['text_chars']})")
    _check_brackets(text, "[{", "]}")
    try:
        data = json.loads(text, parse_int=_parse_int, parse_constant=_parse_constant)
    except WireError:
        raise
    except (ValueError, RecursionError) as error:
        raise WireError(f"answer text is not valid JSON: {error}") from None
    return _decode(data, 0, _Budget(memo))


def _decode(data, depth: int, budget: _Budget):
    if depth > LIMITS["depth"]:
        _refuse(f"containers nested more than {LIMITS['depth']} deep")
    budget.spend(1)
    if data is None or isinstance(data, (bool, int, float, str)):
        return data
    if isinstance(data, list):
        return [_decode(v, depth + 1, budget) for v in data]
    if not isinstance(data, dict) or len(data) != 1:
        _refuse("a JSON object that is not a one-key tag")
    ((tag, inner),) = data.items()
    if tag == "sympy" and isinstance(inner, str):
        if inner not in budget.memo:  # sympy objects are immutable: one can be shared
            budget.memo[inner] = _parse_sympy(inner, budget)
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
                _refuse("a dict's pairs must be [key, value] lists")
            key = _decode(pair[0], depth + 1, budget)
            try:
                hash(key)
            except TypeError:
                _refuse(f"a dict key that cannot be a key (a {type(key).__name__})")
            found[key] = _decode(pair[1], depth + 1, budget)
        return found
    if tag == "unsupported" and isinstance(inner, str):
        raise WireError(f"the answer is (or contains) {inner[:120]}, which cannot be graded: "
                        "expected sympy expressions, equations, matrices, lists, tuples, dicts")
    _refuse(f"unknown tag {str(tag)[:40]!r}")


def _check_brackets(text: str, opening: str, closing: str):
    """Refuse deep nesting before a parser recurses into it (json and ast would raise
    RecursionError or MemoryError, slowly); brackets inside string literals do not count."""
    depth = deepest = 0
    quote = None
    escaped = False
    for char in text:
        if quote:
            if escaped:
                escaped = False
            elif char == "\\":
                escaped = True
            elif char == quote:
                quote = None
        elif char in "\"'":
            quote = char
        elif char in opening:
            depth += 1
            deepest = max(deepest, depth)
        elif char in closing:
            depth -= 1
    if deepest > LIMITS["depth"]:
        _refuse(f"nested more than {LIMITS['depth']} levels deep")


# ----------------------------------------------------------------------------- sympy leaves
_NAMES = {
    "pi": sp.pi, "E": sp.E, "I": sp.I, "oo": sp.oo, "zoo": sp.zoo, "nan": sp.nan,
    "true": sp.true, "false": sp.false, "Half": sp.S.Half, "One": sp.S.One, "Zero": sp.S.Zero,
    "NegativeOne": sp.S.NegativeOne, "EulerGamma": sp.EulerGamma,
}
_FUNCTIONS = {  # elementary functions, by the name srepr prints, with the argument counts
    name: (getattr(sp, name), (1,))
    for name in ("sin cos tan cot sec csc asin acos atan acot asec acsc sinh cosh tanh coth "
                 "asinh acosh atanh exp Abs sign re im conjugate").split()
}
_FUNCTIONS["atan2"] = (sp.atan2, (2,))
_FUNCTIONS["log"] = (sp.log, (1, 2))
_MATRICES = {"ImmutableDenseMatrix": sp.ImmutableMatrix, "MutableDenseMatrix": sp.Matrix,
             "ImmutableMatrix": sp.ImmutableMatrix, "Matrix": sp.Matrix}
_ASSUMPTIONS = frozenset(_assume_defined)
_FLOAT_TEXT = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d{1,5})?")
_NODE_NAMES = {
    ast.Attribute: "attribute access ('.')", ast.Lambda: "a lambda", ast.Subscript: "a subscript",
    ast.BinOp: "an operator", ast.BoolOp: "a boolean operator", ast.Compare: "a comparison",
    ast.IfExp: "a conditional expression", ast.ListComp: "a comprehension",
    ast.GeneratorExp: "a generator", ast.DictComp: "a comprehension",
    ast.SetComp: "a comprehension",
    ast.Dict: "a dict display", ast.Set: "a set display", ast.Starred: "a starred argument",
    ast.JoinedStr: "an f-string", ast.NamedExpr: "an assignment expression",
    ast.Await: "await", ast.Yield: "yield", ast.YieldFrom: "yield",
}


def _parse_sympy(text: str, budget: _Budget):
    _check_brackets(text, "([", ")]")
    try:
        tree = ast.parse(text, mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as error:
        raise WireError(f"answer text is not a sympy srepr: {type(error).__name__}: "
                        f"{str(error)[:200]}") from None
    try:
        return _Builder(budget, text.encode()).build(tree.body, 0)[0]
    except WireError:
        raise
    except RecursionError:
        _refuse("nested too deeply for sympy")
    except Exception as error:  # a whitelisted constructor refused its (well-formed) arguments
        raise WireError(f"sympy could not rebuild the answer: {type(error).__name__}: "
                        f"{str(error)[:200]}") from None


def _what(node) -> str:
    """The refused syntax, named for the reason."""
    if isinstance(node, ast.Attribute):
        return f"attribute access ('.{node.attr[:40]}')"
    if isinstance(node, ast.BinOp):
        return f"an operator ({_OPERATORS.get(type(node.op), type(node.op).__name__)!r})"
    return _NODE_NAMES.get(type(node), f"a {type(node).__name__} node")


_OPERATORS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**",
              ast.MatMult: "@", ast.Mod: "%", ast.FloorDiv: "//", ast.BitOr: "|",
              ast.BitAnd: "&", ast.BitXor: "^", ast.LShift: "<<", ast.RShift: ">>"}


# ----------------------------------------------------------------------------- number sizes
class _Size(NamedTuple):
    """A bound, in bits, on the numbers of a built object *and on every number sympy's
    automatic evaluation could make from them* when the object is put into a whitelisted
    constructor: ``num`` bounds any numerator and log2 of the sum of the magnitudes of the
    object's coefficients when multiplied out (a power or a product multiplies that sum, and
    ``re`` expands powers); ``den`` bounds any denominator and a common denominator of all of
    them (sums multiply denominators)."""

    num: int = 0
    den: int = 0

    @property
    def most(self) -> int:
        return max(self.num, self.den)


_NO_NUMBERS = _Size()


def _same(bits: int) -> _Size:
    return _Size(bits, bits)


def _size_of_rational(number: sp.Rational) -> _Size:
    return _Size(abs(int(number.p)).bit_length(), (int(number.q) - 1).bit_length())


def _sum_size(sizes) -> _Size:
    """p1/q1 + ... + pn/qn = (p1 q2...qn + ...)/(q1...qn): like terms' coefficients add."""
    sizes = list(sizes)
    den = sum(s.den for s in sizes)
    return _Size(max((s.num for s in sizes), default=0) + den + len(sizes).bit_length(), den)


def _power_factor(exponent: sp.Rational) -> int:
    """How many times the bits of a base's numbers an exponent p/q can multiply: the integer
    part b**ceil(|p|/q), and the radical Integer**Rational leaves, whose radicand can be
    b**min(q-1, |p|) (sympy collects the prime factors' leftover powers: 45**(999/1000) is
    3*(3**998*5**999)**(1/1000))."""
    p, q = abs(int(exponent.p)), int(exponent.q)
    return -(-p // q) + min(q - 1, p) + 1


def _power_size(base: _Size, exponent: sp.Rational, exponent_size: _Size,
                radical_numerator: int = 0, summand: bool = True) -> _Size:
    """A power's numbers: the base's raised (a number distributes over a product, and
    exponents of a power of a power multiply); a numeric radical r**(a/b) inside the base is
    raised to (a/b)(p/q), whose radicand can be r**(|a p|)."""
    factor = _power_factor(exponent)
    if radical_numerator:
        factor += radical_numerator * (abs(int(exponent.p)) + 1)
    p = abs(int(exponent.p))
    if exponent.q == 1 and not radical_numerator:
        if exponent.p > 0:  # (P/Q)**p = P**p/Q**p
            return _Size(p * base.num + exponent_size.num, p * base.den)
        if not summand:  # (P/Q)**-p = Q**p/P**p, and the numbers inside stay
            return _Size(max(base.num, p * base.den) + exponent_size.num,
                         max(base.den, p * base.num))
    # a root, or the reciprocal of a sum (1/(a + b*I) = (a - b*I)/(a**2 + b**2)), mixes them
    return _same(factor * base.most + exponent_size.num + exponent_size.den)


_INVERSES = (sp.asin, sp.acos, sp.atan, sp.acot, sp.asec, sp.acsc, sp.asinh, sp.acosh,
             sp.atanh)


def _of_an_inverse(argument) -> bool:
    """sin(acos(r)), cos(pi - atan(r)): a function sympy evaluates on an inverse function
    (a multiple of pi is split off first; sums and multiple angles are not expanded)."""
    terms = [t for t in sp.Add.make_args(argument) if not t.as_coeff_Mul()[1] == sp.pi]
    return len(terms) == 1 and isinstance(terms[0].as_coeff_Mul()[1], _INVERSES)


def _function_size(name: str, arguments, sizes) -> _Size:
    """An elementary function's numbers. Abs, sign and atan2, and a function of an inverse
    function, can square the arguments': Abs(a + b*I) = sqrt(a**2 + b**2), sin(acos(r)) =
    sqrt(1 - r**2), atan2(I, r) = -I*log(sqrt(r**2 - 1)/...); otherwise they are the
    argument's, or a value of sympy's tables (cos(pi/12) = sqrt(2)/4 + sqrt(6)/4): 2 bits
    more at most. Even without numbers it can make small ones: sin(atan(y)) = y/sqrt(y**2 + 1).
    """
    if name in ("Abs", "sign", "atan2") or any(_of_an_inverse(a) for a in arguments):
        total = sum(s.num + s.den for s in sizes)
        return _Size(2 * total + 2, 2 * total + 1)
    return _Size(max(s.num for s in sizes) + 2, max(s.den for s in sizes) + 1)


def _exp_size(argument, size: _Size) -> _Size:
    """exp(c*log(b) + ...) is b**c * ...: a power per term of the argument."""
    if not argument.has(sp.log):
        return _function_size("exp", [argument], [size])
    factor = max((_power_factor(r) for r in argument.atoms(sp.Rational)), default=1)
    terms = len(sp.Add.make_args(argument))
    return _same(terms * factor * size.most + size.most + terms.bit_length())


def _is_radical(factor) -> bool:
    return isinstance(factor, sp.Pow) and isinstance(factor.base, sp.Rational) \
        and isinstance(factor.exp, sp.Rational) and factor.exp.q != 1


def _radical_numerator(value) -> int:
    """The largest |a| of the numeric radicals r**(a/b) among a product's factors (0: none)."""
    return max((abs(int(f.exp.p)) for f in sp.Mul.make_args(value) if _is_radical(f)),
               default=0)


def _check_literal(bits: int):
    if bits > LIMITS["integer_bits"]:
        _refuse(f"an integer literal of {bits} bits (at most {LIMITS['integer_bits']})")


def _check_bits(bits: int, what: str):
    if bits > LIMITS["evaluation_bits"]:
        amount = f"{bits}" if bits < 10**9 else f"about 10**{len(str(bits)) - 1}"
        _refuse(f"{what} could make a number of up to {amount} bits "
                f"(at most {LIMITS['evaluation_bits']})")


def _is_sum(factor) -> bool:
    """A sum or a power of one: a factor whose numbers a product leaves alone."""
    return isinstance(factor.as_base_exp()[0], sp.Add)


def _product_size(factors, sizes) -> _Size:
    """A product's numbers: the factors' coefficients multiply (and a number distributes over a
    sum: 2*(x + 3) is 2*x + 6); the numbers inside the factors that are sums stay as they are
    (a product of sums, or of their powers, is not multiplied out as it is built)."""
    sums = [s for f, s in zip(factors, sizes, strict=True) if _is_sum(f)]
    others = [s for f, s in zip(factors, sizes, strict=True) if not _is_sum(f)]
    return _Size(sum(s.num for s in others) + max((s.num for s in sums), default=0)
                 + len(sizes).bit_length(),
                 sum(s.den for s in others) + max((s.den for s in sums), default=0))


def _expanded_size(value, seen: dict) -> _Size:
    """The numbers of ``value`` multiplied out — what re() and im() make of it: a product's
    coefficients all multiply, a power of a sum is expanded (multinomial coefficients)."""
    key = id(value)
    if key not in seen:
        if isinstance(value, sp.Rational):
            size = _size_of_rational(value)
        elif not value.args:
            size = _NO_NUMBERS
        else:
            inner = [_expanded_size(a, seen) for a in value.args]
            if isinstance(value, sp.Add):
                size = _sum_size(inner)
            elif isinstance(value, sp.Mul):
                size = _Size(sum(s.num for s in inner) + len(inner).bit_length(),
                             sum(s.den for s in inner))
            elif isinstance(value, sp.Pow) and isinstance(value.exp, sp.Rational):
                size = _power_size(inner[0], value.exp, inner[1])
            else:
                size = _same(2 * sum(s.num + s.den for s in inner) + 2)
        seen[key] = (value, size)  # the object is kept, so that its id is not reused
    return seen[key][1]


def _check_expansion(name: str, argument):
    """re and im multiply out the powers of sums in their argument, in time growing as the
    cube of the exponent (re((x + I*y)**300) takes seconds), into numbers that can be as large
    as those of the argument multiplied out."""
    for power in sp.preorder_traversal(argument):
        if isinstance(power, sp.Pow) and isinstance(power.exp, sp.Integer) \
                and abs(power.exp) > LIMITS["expanded_exponent"] \
                and any(isinstance(f, sp.Add) for f in sp.Mul.make_args(power.base)):
            _refuse(f"{name} of a power of a sum with exponent {power.exp} (sympy multiplies "
                    f"it out; at most {LIMITS['expanded_exponent']})")
    _check_bits(_expanded_size(argument, {}).most, name)


class _Builder:
    """Builds sympy objects from the syntax tree of an srepr, one whitelisted call at a time;
    every node it visits is spent from the budget (so a huge text stops early).

    Each built object comes with its :class:`_Size`, propagated bottom-up, and a constructor
    is called only when the size of what it makes is within ``LIMITS["integer_bits"]``: sympy
    evaluates as it builds (``Pow(Mul(Integer(2**1000), x), Integer(1000))`` *is*
    ``2**1000000*x**1000``), so a check after the call would come too late."""

    def __init__(self, budget: _Budget, source: bytes):
        self.budget, self.source = budget, source
        self.built: dict = {}  # the same text builds the same (immutable) sympy object

    def build(self, node, depth: int):
        """The object and its size."""
        self.budget.spend(1)
        if isinstance(node, ast.Call) and node.lineno == node.end_lineno == 1:
            key = self.source[node.col_offset:node.end_col_offset]  # offsets count bytes
            if key not in self.built:
                value, size = self._build(node, depth)
                if not isinstance(value, sp.Basic):
                    return value, size  # a mutable matrix is not shared
                self.built[key] = value, size
            return self.built[key]
        return self._build(node, depth)

    def _build(self, node, depth: int):
        if depth > LIMITS["depth"]:
            _refuse(f"nested more than {LIMITS['depth']} levels deep")
        if isinstance(node, ast.Name):
            if node.id in _NAMES:
                return _NAMES[node.id], _size_of_number(_NAMES[node.id])
            _refuse(f"unknown name {node.id[:40]!r}")
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            if isinstance(node.operand, ast.Name) and node.operand.id == "oo":
                return -sp.oo, _NO_NUMBERS
            _refuse("a minus sign other than in -oo or a number")
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        if isinstance(node, ast.Constant):
            _refuse(f"a bare constant {str(node.value)[:40]!r} where a sympy object belongs")
        _refuse(_what(node))

    # -- pieces of a call
    def args(self, node, depth, name=None):
        """The arguments' objects and sizes; ``name``: the arithmetic they go into, which takes
        no matrix (matrix arithmetic, M**1000, evaluates entry by entry and is never sent)."""
        built = [self.build(a, depth + 1) for a in node.args]
        if name is not None and any(isinstance(v, (sp.MatrixBase, sp.MatrixExpr))
                                    for v, _ in built):
            _refuse(f"a matrix inside {name} (send the matrix the arithmetic makes)")
        return [v for v, _ in built], [s for _, s in built]

    @staticmethod
    def no_keywords(node, name):
        if node.keywords:
            _refuse(f"keyword arguments to {name}")

    @staticmethod
    def string(node, name) -> str:
        if len(node.args) < 1 or not isinstance(node.args[0], ast.Constant) \
                or not isinstance(node.args[0].value, str):
            _refuse(f"{name} needs a name string")
        text = node.args[0].value
        if len(text) > LIMITS["name_chars"]:
            _refuse(f"a {name} name of {len(text)} characters (at most {LIMITS['name_chars']})")
        return text

    @staticmethod
    def integer(node) -> int:
        negative = isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub)
        if negative:
            node = node.operand
        if not isinstance(node, ast.Constant) or type(node.value) is not int:
            _refuse("Integer and Rational take integer literals only")
        _check_literal(node.value.bit_length())
        return -node.value if negative else node.value

    @staticmethod
    def assumptions(node, name, extra=()) -> dict:
        found = {}
        for keyword in node.keywords:
            if keyword.arg in extra:
                continue
            if keyword.arg not in _ASSUMPTIONS:
                _refuse(f"keyword {str(keyword.arg)[:40]!r} to {name} (not a sympy assumption)")
            if not isinstance(keyword.value, ast.Constant) or type(keyword.value.value) is not bool:
                _refuse(f"assumption {keyword.arg}= of {name} must be True or False")
            found[keyword.arg] = keyword.value.value
        return found

    def call(self, node, depth):
        if isinstance(node.func, ast.Call):  # Function('x1', real=True)(t)
            inner = node.func
            if not (isinstance(inner.func, ast.Name) and inner.func.id == "Function"):
                _refuse("a call of a call other than Function('name')(...)")
            if len(inner.args) != 1:
                _refuse("Function takes one name")
            function = sp.Function(self.string(inner, "Function"),
                                   **self.assumptions(inner, "Function"))
            self.no_keywords(node, "an undefined function")
            arguments, sizes = self.args(node, depth, "an undefined function")
            if not arguments:
                _refuse("an undefined function applied to nothing")
            # an undefined function does not evaluate: its arguments stay as they are
            return function(*arguments), _Size(max(s.num for s in sizes),
                                               max(s.den for s in sizes))
        if not isinstance(node.func, ast.Name):
            _refuse(_what(node.func))
        name = node.func.id
        method = getattr(self, f"make_{name}", None)
        if method is not None:
            return method(node, depth)
        if name in _FUNCTIONS:
            function, counts = _FUNCTIONS[name]
            self.no_keywords(node, name)
            if len(node.args) not in counts:
                _refuse(f"{name} with {len(node.args)} arguments")
            arguments, sizes = self.args(node, depth, name)
            if name in ("re", "im"):
                _check_expansion(name, arguments[0])
            size = _exp_size(arguments[0], sizes[0]) if name == "exp" \
                else _function_size(name, arguments, sizes)
            _check_bits(size.most, name)
            return function(*arguments), size
        if name in _MATRICES:
            return self.matrix(node, depth, _MATRICES[name])
        if name == "Function":
            _refuse("Function('name') not applied to arguments, as in Function('x1')(t)")
        _refuse(f"call of {name[:40]!r} (not a sympy constructor the grader accepts)")

    # -- the constructors srepr prints
    def make_Symbol(self, node, depth):
        if len(node.args) != 1:
            _refuse("Symbol takes one name")
        return sp.Symbol(self.string(node, "Symbol"), **self.assumptions(node, "Symbol")), \
            _NO_NUMBERS

    def make_Dummy(self, node, depth):
        if len(node.args) != 1:
            _refuse("Dummy takes one name")
        index = {k.arg: self.integer(k.value) for k in node.keywords if k.arg == "dummy_index"}
        return sp.Dummy(self.string(node, "Dummy"), **index,
                        **self.assumptions(node, "Dummy", ("dummy_index",))), _NO_NUMBERS

    def make_Integer(self, node, depth):
        self.no_keywords(node, "Integer")
        if len(node.args) != 1:
            _refuse("Integer takes one integer")
        value = sp.Integer(self.integer(node.args[0]))
        return value, _size_of_rational(value)

    def make_Rational(self, node, depth):
        self.no_keywords(node, "Rational")
        if len(node.args) != 2:
            _refuse("Rational takes two integers")
        p, q = (self.integer(a) for a in node.args)
        if q == 0:
            _refuse("Rational with denominator 0")
        value = sp.Rational(p, q)
        return value, _size_of_rational(value)

    def make_Float(self, node, depth):
        text = self.string(node, "Float")
        if len(node.args) != 1 or not _FLOAT_TEXT.fullmatch(text):
            _refuse(f"Float of {text[:40]!r} (expected a decimal number)")
        precision = 53
        for keyword in node.keywords:
            if keyword.arg not in ("precision", "dps"):
                _refuse(f"keyword {str(keyword.arg)[:40]!r} to Float")
            precision = self.integer(keyword.value)
            if keyword.arg == "dps":
                precision = int(precision * 3.33) + 1
        if not 1 <= precision <= LIMITS["float_precision"]:
            _refuse(f"Float precision {precision} (1 to {LIMITS['float_precision']} bits)")
        # sympy never turns a Float into a Rational as it builds, and a Float's digits are
        # capped by its precision (the larger of two operands'), so it adds no integer bits
        return sp.Float(text, precision=precision), _NO_NUMBERS

    def make_Add(self, node, depth):
        self.no_keywords(node, "Add")
        terms, sizes = self.args(node, depth, "Add")
        size = _sum_size(sizes)
        _check_bits(size.most, "Add")
        return sp.Add(*terms), size

    def make_Mul(self, node, depth):
        self.no_keywords(node, "Mul")
        factors, sizes = self.args(node, depth, "Mul")
        size = _product_size(factors, sizes)
        _check_bits(size.most, "Mul")
        extra = self.combined_powers(factors, sizes) + self.combined_radicals(factors)
        size = _Size(size.num + extra, size.den + extra)
        _check_bits(size.most, "Mul")
        return sp.Mul(*factors), size

    def combined_powers(self, factors, sizes) -> int:
        """Bits the powers of one base make when sympy adds their exponents: b**(1000*pi) *
        b**(1000 - 1000*pi) would be b**1000, with the numbers of b**1000."""
        groups: dict = {}
        for factor, size in zip(factors, sizes, strict=True):
            for inner in sp.Mul.make_args(factor):
                base, exponent = inner.as_base_exp()
                groups.setdefault(base, []).append((exponent, size))
        extra = 0
        for base, members in groups.items():
            if len(members) < 2:
                continue
            exponent_size = _sum_size(s for _, s in members)
            _check_bits(exponent_size.most, "Mul (the sum of a base's exponents)")
            total = sp.Add(*(e for e, _ in members))
            base_size = _Size(max(s.num for _, s in members), max(s.den for _, s in members))
            if base is sp.E:
                extra += _exp_size(total, exponent_size).most
            elif isinstance(total, sp.Rational):
                extra += _power_size(base_size, total, exponent_size).most
        return extra

    @staticmethod
    def combined_radicals(factors) -> int:
        """Bits of the radicand sympy makes when it combines numeric radicals: 45**(1/3) *
        45**(1/5) * 45**(1/7) * 45**(1/11) is 3*(3**617*5**886)**(1/1155); it can be the
        product of the radicands, each to a power below the common denominator."""
        radicals = [inner for factor in factors for inner in sp.Mul.make_args(factor)
                    if _is_radical(inner)]
        if len(radicals) < 2:
            return 0
        common = math.lcm(*(int(r.exp.q) for r in radicals))
        if common > LIMITS["exponent"]:
            _refuse(f"numeric radicals in one product whose exponents' common denominator is "
                    f"{common} (at most {LIMITS['exponent']})")
        return common * sum(_size_of_rational(r.base).most for r in radicals)

    def make_Pow(self, node, depth):
        self.no_keywords(node, "Pow")
        if len(node.args) != 2:
            _refuse("Pow takes two arguments")
        (base, exponent), (base_size, exponent_size) = self.args(node, depth, "Pow")
        size = self.power_size(base, base_size, exponent, exponent_size)
        _check_bits(size.most, "Pow")
        return sp.Pow(base, exponent), size

    def power_size(self, base, base_size, exponent, exponent_size) -> _Size:
        if isinstance(exponent, sp.Rational):
            if abs(exponent.p) > LIMITS["exponent"] or exponent.q > LIMITS["exponent"]:
                _refuse(f"an exponent {exponent} (numerator and denominator at most "
                        f"{LIMITS['exponent']})")
            sums = sum(_is_sum(f) for f in sp.Mul.make_args(base))
            if sums and exponent.q != 1:
                # a root of a product is split into roots of its factors, and a root of a sum
                # takes out the sum's content: sqrt(4*x + 4) = 2*sqrt(x + 1)
                base_size = _same(base_size.most * (sums + 1))
            return _power_size(base_size, exponent, exponent_size, _radical_numerator(base),
                               bool(sums))
        if base is sp.E:
            return _exp_size(exponent, exponent_size)
        # a power of a power multiplies the exponents, which may then be a number:
        # (b**(1000*pi))**(1/pi) is b**1000
        sizes = []
        for factor in sp.Mul.make_args(base):
            inner_base, inner_exponent = factor.as_base_exp()
            extra = self.combined_radicals([inner_exponent, exponent])
            product_size = _Size(base_size.num + exponent_size.num + extra,
                                 base_size.den + exponent_size.den + extra)
            _check_bits(product_size.most, "Pow (the product of its exponents)")
            product = sp.Mul(inner_exponent, exponent)
            if isinstance(product, sp.Rational) and abs(product.p) <= LIMITS["exponent"] \
                    and product.q <= LIMITS["exponent"]:
                sizes.append(_power_size(base_size, product, product_size))
            elif isinstance(product, sp.Rational):
                _refuse(f"a power of a power whose exponents multiply to {str(product)[:40]} "
                        f"(numerator and denominator at most {LIMITS['exponent']})")
            elif inner_base is sp.E:
                sizes.append(_exp_size(product, product_size))
            else:
                sizes.append(product_size)
        return _Size(sum(s.num for s in sizes) + len(sizes).bit_length(),
                     sum(s.den for s in sizes))

    def make_Derivative(self, node, depth):
        self.no_keywords(node, "Derivative")
        arguments, sizes = self.args(node, depth, "Derivative")
        if len(arguments) < 2:
            _refuse("Derivative needs an expression and a variable")
        order = 0
        for variable in arguments[1:]:
            count = variable[1] if isinstance(variable, sp.Tuple) and len(variable) == 2 else 1
            if not isinstance(count, sp.Integer):
                _refuse("a derivative's order must be an Integer")
            order += int(count)
        if not 0 < order <= LIMITS["derivative_order"]:
            _refuse(f"a derivative of order {order} (1 to {LIMITS['derivative_order']})")
        variables = _Size(max(s.num for s in sizes[1:]), max(s.den for s in sizes[1:]))
        if isinstance(arguments[0], (AppliedUndef, sp.Symbol)):
            size = _Size(max(sizes[0].num, variables.num), max(sizes[0].den, variables.den))
        else:
            # doit() multiplies coefficients by exponents (x**a -> a*x**(a-1), a by a little
            # more than its bits each time; q**order for the denominators), and the product
            # rule sums at most as many terms as the expression has nodes (fewer than its
            # text has characters)
            expression = node.args[0]
            characters = expression.end_col_offset - expression.col_offset
            step = sizes[0].most + order.bit_length() + characters.bit_length() + 2
            size = _Size(max(sizes[0].num, variables.num) + order * step,
                         max(sizes[0].den, variables.den) * (order + 1) + order)
        _check_bits(size.most, "Derivative")
        return sp.Derivative(*arguments), size

    def make_Tuple(self, node, depth):
        self.no_keywords(node, "Tuple")
        items, sizes = self.args(node, depth)
        return sp.Tuple(*items), _Size(max((s.num for s in sizes), default=0),
                                       max((s.den for s in sizes), default=0))

    def make_Equality(self, node, depth):
        self.no_keywords(node, "Equality")
        if len(node.args) != 2:
            _refuse("Equality takes two sides")
        sides, sizes = self.args(node, depth)
        size = _sum_size(sizes)  # Eq may subtract the sides to decide whether they are equal
        _check_bits(size.most, "Equality")
        return sp.Eq(*sides), size

    make_Eq = make_Equality

    def matrix(self, node, depth, cls):
        self.no_keywords(node, cls.__name__)
        if len(node.args) == 3:  # an empty matrix: (rows, cols, [])
            rows, cols = (self.integer(a) for a in node.args[:2])
            if not (isinstance(node.args[2], ast.List) and not node.args[2].elts) \
                    or rows * cols != 0 or max(rows, cols) > LIMITS["matrix_entries"]:
                _refuse("a matrix given by its shape must be empty")
            return cls(rows, cols, []), _NO_NUMBERS
        if len(node.args) != 1 or not isinstance(node.args[0], ast.List):
            _refuse("a matrix is a list of rows")
        rows, sizes = [], []
        for row in node.args[0].elts:
            if not isinstance(row, ast.List):
                _refuse("a matrix row must be a list")
            built = [self.build(entry, depth + 2) for entry in row.elts]
            if any(isinstance(v, (sp.MatrixBase, sp.MatrixExpr)) for v, _ in built):
                _refuse("a matrix as the entry of a matrix")
            rows.append([v for v, _ in built])
            sizes.extend(s for _, s in built)
        if sum(len(r) for r in rows) > LIMITS["matrix_entries"]:
            _refuse(f"a matrix of more than {LIMITS['matrix_entries']} entries")
        if len({len(r) for r in rows}) > 1:
            _refuse("a matrix whose rows have different lengths")
        # a matrix's entries do not combine as it is built
        return cls(rows), _Size(max((s.num for s in sizes), default=0),
                                max((s.den for s in sizes), default=0))


def _size_of_number(value) -> _Size:
    if isinstance(value, sp.Rational):
        return _size_of_rational(value)
    # pi, E, EulerGamma: cos(pi) = -1, exp(I*pi/3) = 1/2 + sqrt(3)*I/2
    return _Size(2, 2) if isinstance(value, sp.NumberSymbol) else _NO_NUMBERS
