"""Answers to and from text: :func:`dumps` runs in the student's kernel, :func:`loads` in the
grader, which parses the text against a whitelist and never evaluates it.

The text is JSON. ``None``, booleans, numbers, strings and lists are themselves; every JSON
object is a one-key tag: ``{"sympy": srepr}`` for a sympy object (an expression, an equation,
a matrix), ``{"tuple": [...]}``, ``{"dict": {...}}`` (string keys) and ``{"unsupported": what}``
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
"""

from __future__ import annotations

import ast
import json
import math
import re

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
    "integer_bits": 1024,  # any integer literal, and any number arithmetic would make
    "exponent": 1000,  # |p| and q of a numeric exponent p/q
    "float_precision": 1000,  # bits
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
        if not all(isinstance(k, str) for k in value):
            return {"unsupported": "a dict whose keys are not all strings"}
        return {"dict": {k: _encode(v, depth + 1, cache) for k, v in value.items()}}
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
        return _Builder(budget, text.encode()).build(tree.body, 0)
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


def _bits(number) -> int:
    if isinstance(number, sp.Rational):
        return max(abs(int(number.p)).bit_length(), int(number.q).bit_length())
    return 0


def _check_bits(bits: int, what: str):
    if bits > LIMITS["integer_bits"]:
        _refuse(f"{what} would make a number of about {bits} bits "
                f"(at most {LIMITS['integer_bits']})")


class _Builder:
    """Builds sympy objects from the syntax tree of an srepr, one whitelisted call at a time;
    every node it visits is spent from the budget (so a huge text stops early)."""

    def __init__(self, budget: _Budget, source: bytes):
        self.budget, self.source = budget, source
        self.built: dict = {}  # the same text builds the same (immutable) sympy object

    def build(self, node, depth: int):
        self.budget.spend(1)
        if isinstance(node, ast.Call) and node.lineno == node.end_lineno == 1:
            key = self.source[node.col_offset:node.end_col_offset]  # offsets count bytes
            if key not in self.built:
                value = self._build(node, depth)
                if not isinstance(value, sp.Basic):
                    return value  # a mutable matrix is not shared
                self.built[key] = value
            return self.built[key]
        return self._build(node, depth)

    def _build(self, node, depth: int):
        if depth > LIMITS["depth"]:
            _refuse(f"nested more than {LIMITS['depth']} levels deep")
        if isinstance(node, ast.Name):
            if node.id in _NAMES:
                return _NAMES[node.id]
            _refuse(f"unknown name {node.id[:40]!r}")
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            if isinstance(node.operand, ast.Name) and node.operand.id == "oo":
                return -sp.oo
            _refuse("a minus sign other than in -oo or a number")
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        if isinstance(node, ast.Constant):
            _refuse(f"a bare constant {str(node.value)[:40]!r} where a sympy object belongs")
        _refuse(_what(node))

    # -- pieces of a call
    def args(self, node, depth):
        return [self.build(a, depth + 1) for a in node.args]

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
        _check_bits(node.value.bit_length(), "an integer literal")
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
            arguments = self.args(node, depth)
            if not arguments:
                _refuse("an undefined function applied to nothing")
            return function(*arguments)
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
            return function(*self.args(node, depth))
        if name in _MATRICES:
            return self.matrix(node, depth, _MATRICES[name])
        if name == "Function":
            _refuse("Function('name') not applied to arguments, as in Function('x1')(t)")
        _refuse(f"call of {name[:40]!r} (not a sympy constructor the grader accepts)")

    # -- the constructors srepr prints
    def make_Symbol(self, node, depth):
        if len(node.args) != 1:
            _refuse("Symbol takes one name")
        return sp.Symbol(self.string(node, "Symbol"), **self.assumptions(node, "Symbol"))

    def make_Dummy(self, node, depth):
        if len(node.args) != 1:
            _refuse("Dummy takes one name")
        index = {k.arg: self.integer(k.value) for k in node.keywords if k.arg == "dummy_index"}
        return sp.Dummy(self.string(node, "Dummy"), **index,
                        **self.assumptions(node, "Dummy", ("dummy_index",)))

    def make_Integer(self, node, depth):
        self.no_keywords(node, "Integer")
        if len(node.args) != 1:
            _refuse("Integer takes one integer")
        return sp.Integer(self.integer(node.args[0]))

    def make_Rational(self, node, depth):
        self.no_keywords(node, "Rational")
        if len(node.args) != 2:
            _refuse("Rational takes two integers")
        p, q = (self.integer(a) for a in node.args)
        if q == 0:
            _refuse("Rational with denominator 0")
        return sp.Rational(p, q)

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
        return sp.Float(text, precision=precision)

    def make_Add(self, node, depth):
        self.no_keywords(node, "Add")
        terms = self.args(node, depth)
        numbers = [a for a in terms if isinstance(a, sp.Rational)]
        if numbers:  # a sum of fractions has at most the bits of all denominators and a numerator
            _check_bits(sum(int(n.q).bit_length() for n in numbers)
                        + max(_bits(n) for n in numbers), "Add")
        return sp.Add(*terms)

    def make_Mul(self, node, depth):
        self.no_keywords(node, "Mul")
        factors = self.args(node, depth)
        bits = 0
        for factor in factors:
            bits += _bits(factor)
            if isinstance(factor, sp.Pow) and isinstance(factor.base, sp.Rational):
                bits += _bits(factor.base)  # equal powers of numbers are multiplied out
        _check_bits(bits, "Mul")
        return sp.Mul(*factors)

    def make_Pow(self, node, depth):
        self.no_keywords(node, "Pow")
        if len(node.args) != 2:
            _refuse("Pow takes two arguments")
        base, exponent = self.args(node, depth)
        if isinstance(exponent, sp.Rational):
            if abs(exponent.p) > LIMITS["exponent"] or exponent.q > LIMITS["exponent"]:
                _refuse(f"an exponent {exponent} (numerator and denominator at most "
                        f"{LIMITS['exponent']})")
            if isinstance(base, sp.Rational):
                _check_bits(_bits(base) * (abs(exponent.p) // exponent.q + 1), "Pow")
        return sp.Pow(base, exponent)

    def make_Derivative(self, node, depth):
        self.no_keywords(node, "Derivative")
        arguments = self.args(node, depth)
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
        return sp.Derivative(*arguments)

    def make_Tuple(self, node, depth):
        self.no_keywords(node, "Tuple")
        return sp.Tuple(*self.args(node, depth))

    def make_Equality(self, node, depth):
        self.no_keywords(node, "Equality")
        if len(node.args) != 2:
            _refuse("Equality takes two sides")
        return sp.Eq(*self.args(node, depth))

    make_Eq = make_Equality

    def matrix(self, node, depth, cls):
        self.no_keywords(node, cls.__name__)
        if len(node.args) == 3:  # an empty matrix: (rows, cols, [])
            rows, cols = (self.integer(a) for a in node.args[:2])
            if not (isinstance(node.args[2], ast.List) and not node.args[2].elts) \
                    or rows * cols != 0 or max(rows, cols) > LIMITS["matrix_entries"]:
                _refuse("a matrix given by its shape must be empty")
            return cls(rows, cols, [])
        if len(node.args) != 1 or not isinstance(node.args[0], ast.List):
            _refuse("a matrix is a list of rows")
        rows = []
        for row in node.args[0].elts:
            if not isinstance(row, ast.List):
                _refuse("a matrix row must be a list")
            rows.append([self.build(entry, depth + 2) for entry in row.elts])
        if sum(len(r) for r in rows) > LIMITS["matrix_entries"]:
            _refuse(f"a matrix of more than {LIMITS['matrix_entries']} entries")
        if len({len(r) for r in rows}) > 1:
            _refuse("a matrix whose rows have different lengths")
        return cls(rows)
