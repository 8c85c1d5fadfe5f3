"""The sympy text of an answer read back: an srepr rebuilt by whitelisted constructors, within
limits, never evaluated — what :func:`lib.grading.wire.loads` does with a ``{"sympy": ...}`` leaf.

The text is parsed with :mod:`ast`; :func:`parse_sympy` builds the tree bottom-up, calling only
the constructors srepr prints (``Symbol``, ``Function``, ``Integer``, ``Rational``, ``Float``,
``Add``, ``Mul``, ``Pow``, ``Derivative``, ``Tuple``, ``Equality``, the elementary functions of
``_FUNCTIONS``, the matrices of ``_MATRICES``) and the names of ``_NAMES``; any other syntax is
refused, naming it. Each call is made only when the bound on the numbers it would make
(:mod:`lib.grading.number_sizes`) is within :data:`LIMITS`, since sympy evaluates as it builds.
A refusal is a :class:`WireError` (:func:`refuse`). :data:`LIMITS` and :class:`WireError` are
defined here, below the wire, and are the wire's: :mod:`lib.grading.wire` hands them on, and
the error keeps its public name ``lib.grading.wire.WireError``.

>>> parse_sympy("Mul(Rational(1, 2), Symbol('x'))", Budget())
x/2
>>> parse_sympy("Symbol('x').__class__", Budget())
Traceback (most recent call last):
  ...
lib.grading.wire.WireError: answer text refused: attribute access ('.__class__')
"""

from __future__ import annotations

import ast
import math
import re

import sympy as sp
from sympy.core.assumptions import _assume_defined
from sympy.core.function import AppliedUndef

from lib.grading.number_sizes import (
    NO_NUMBERS,
    Size,
    exp_size,
    expanded_size,
    function_size,
    is_radical,
    is_sum,
    power_size,
    product_size,
    radical_numerator,
    same,
    size_of_number,
    size_of_rational,
    sum_size,
)

__all__ = ["LIMITS", "Budget", "WireError", "check_brackets", "parse_sympy", "refuse"]

#: What :func:`lib.grading.wire.loads` accepts at most. Real answers are far below every one
#: (the largest, the four-bar's nine Newton–Euler equations, is about 20 000 characters and
#: 2 000 nodes).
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


WireError.__module__ = "lib.grading.wire"  # its public name, as before: the wire's error


# ----------------------------------------------------------------------------- refusals
def refuse(reason: str):
    """Refuse the answer's text, saying why (a :class:`WireError`)."""
    raise WireError(f"answer text refused: {reason}")


class Budget:
    """The syntax nodes one loads call has spent (at most ``LIMITS["nodes"]``), and the sympy
    leaves already built (``memo``, which may be kept between calls)."""

    def __init__(self, memo=None):
        self.nodes = 0
        self.memo = memo if memo is not None else {}

    def spend(self, count: int):
        self.nodes += count
        if self.nodes > LIMITS["nodes"]:
            refuse(f"more than {LIMITS['nodes']} syntax nodes")


def check_brackets(text: str, opening: str, closing: str):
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
        refuse(f"nested more than {LIMITS['depth']} levels deep")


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


def parse_sympy(text: str, budget: Budget):
    check_brackets(text, "([", ")]")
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
        refuse("nested too deeply for sympy")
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
# (the bounds come from lib.grading.number_sizes; these refuse what exceeds LIMITS)
def _check_literal(bits: int):
    if bits > LIMITS["integer_bits"]:
        refuse(f"an integer literal of {bits} bits (at most {LIMITS['integer_bits']})")


def _check_bits(bits: int, what: str):
    if bits > LIMITS["evaluation_bits"]:
        amount = f"{bits}" if bits < 10**9 else f"about 10**{len(str(bits)) - 1}"
        refuse(f"{what} could make a number of up to {amount} bits "
                f"(at most {LIMITS['evaluation_bits']})")


def _check_expansion(name: str, argument):
    """re and im multiply out the powers of sums in their argument, in time growing as the
    cube of the exponent (re((x + I*y)**300) takes seconds), into numbers that can be as large
    as those of the argument multiplied out."""
    for power in sp.preorder_traversal(argument):
        if isinstance(power, sp.Pow) and isinstance(power.exp, sp.Integer) \
                and abs(power.exp) > LIMITS["expanded_exponent"] \
                and any(isinstance(f, sp.Add) for f in sp.Mul.make_args(power.base)):
            refuse(f"{name} of a power of a sum with exponent {power.exp} (sympy multiplies "
                    f"it out; at most {LIMITS['expanded_exponent']})")
    _check_bits(expanded_size(argument, {}).most, name)


class _Builder:
    """Builds sympy objects from the syntax tree of an srepr, one whitelisted call at a time;
    every node it visits is spent from the budget (so a huge text stops early).

    Each built object comes with its :class:`Size`, propagated bottom-up, and a constructor
    is called only when the size of what it makes is within ``LIMITS["integer_bits"]``: sympy
    evaluates as it builds (``Pow(Mul(Integer(2**1000), x), Integer(1000))`` *is*
    ``2**1000000*x**1000``), so a check after the call would come too late."""

    def __init__(self, budget: Budget, source: bytes):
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
            refuse(f"nested more than {LIMITS['depth']} levels deep")
        if isinstance(node, ast.Name):
            if node.id in _NAMES:
                return _NAMES[node.id], size_of_number(_NAMES[node.id])
            refuse(f"unknown name {node.id[:40]!r}")
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            if isinstance(node.operand, ast.Name) and node.operand.id == "oo":
                return -sp.oo, NO_NUMBERS
            refuse("a minus sign other than in -oo or a number")
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        if isinstance(node, ast.Constant):
            refuse(f"a bare constant {str(node.value)[:40]!r} where a sympy object belongs")
        refuse(_what(node))

    # -- pieces of a call
    def args(self, node, depth, name=None):
        """The arguments' objects and sizes; ``name``: the arithmetic they go into, which takes
        no matrix (matrix arithmetic, M**1000, evaluates entry by entry and is never sent)."""
        built = [self.build(a, depth + 1) for a in node.args]
        if name is not None and any(isinstance(v, (sp.MatrixBase, sp.MatrixExpr))
                                    for v, _ in built):
            refuse(f"a matrix inside {name} (send the matrix the arithmetic makes)")
        return [v for v, _ in built], [s for _, s in built]

    @staticmethod
    def no_keywords(node, name):
        if node.keywords:
            refuse(f"keyword arguments to {name}")

    @staticmethod
    def string(node, name) -> str:
        if len(node.args) < 1 or not isinstance(node.args[0], ast.Constant) \
                or not isinstance(node.args[0].value, str):
            refuse(f"{name} needs a name string")
        text = node.args[0].value
        if len(text) > LIMITS["name_chars"]:
            refuse(f"a {name} name of {len(text)} characters (at most {LIMITS['name_chars']})")
        return text

    @staticmethod
    def integer(node) -> int:
        negative = isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub)
        if negative:
            node = node.operand
        if not isinstance(node, ast.Constant) or type(node.value) is not int:
            refuse("Integer and Rational take integer literals only")
        _check_literal(node.value.bit_length())
        return -node.value if negative else node.value

    @staticmethod
    def assumptions(node, name, extra=()) -> dict:
        found = {}
        for keyword in node.keywords:
            if keyword.arg in extra:
                continue
            if keyword.arg not in _ASSUMPTIONS:
                refuse(f"keyword {str(keyword.arg)[:40]!r} to {name} (not a sympy assumption)")
            if not isinstance(keyword.value, ast.Constant) or type(keyword.value.value) is not bool:
                refuse(f"assumption {keyword.arg}= of {name} must be True or False")
            found[keyword.arg] = keyword.value.value
        return found

    def call(self, node, depth):
        if isinstance(node.func, ast.Call):  # Function('x1', real=True)(t)
            inner = node.func
            if not (isinstance(inner.func, ast.Name) and inner.func.id == "Function"):
                refuse("a call of a call other than Function('name')(...)")
            if len(inner.args) != 1:
                refuse("Function takes one name")
            function = sp.Function(self.string(inner, "Function"),
                                   **self.assumptions(inner, "Function"))
            self.no_keywords(node, "an undefined function")
            arguments, sizes = self.args(node, depth, "an undefined function")
            if not arguments:
                refuse("an undefined function applied to nothing")
            # an undefined function does not evaluate: its arguments stay as they are
            return function(*arguments), Size(max(s.num for s in sizes),
                                               max(s.den for s in sizes))
        if not isinstance(node.func, ast.Name):
            refuse(_what(node.func))
        name = node.func.id
        method = getattr(self, f"make_{name}", None)
        if method is not None:
            return method(node, depth)
        if name in _FUNCTIONS:
            function, counts = _FUNCTIONS[name]
            self.no_keywords(node, name)
            if len(node.args) not in counts:
                refuse(f"{name} with {len(node.args)} arguments")
            arguments, sizes = self.args(node, depth, name)
            if name in ("re", "im"):
                _check_expansion(name, arguments[0])
            size = exp_size(arguments[0], sizes[0]) if name == "exp" \
                else function_size(name, arguments, sizes)
            _check_bits(size.most, name)
            return function(*arguments), size
        if name in _MATRICES:
            return self.matrix(node, depth, _MATRICES[name])
        if name == "Function":
            refuse("Function('name') not applied to arguments, as in Function('x1')(t)")
        refuse(f"call of {name[:40]!r} (not a sympy constructor the grader accepts)")

    # -- the constructors srepr prints
    def make_Symbol(self, node, depth):
        if len(node.args) != 1:
            refuse("Symbol takes one name")
        return sp.Symbol(self.string(node, "Symbol"), **self.assumptions(node, "Symbol")), \
            NO_NUMBERS

    def make_Dummy(self, node, depth):
        if len(node.args) != 1:
            refuse("Dummy takes one name")
        index = {k.arg: self.integer(k.value) for k in node.keywords if k.arg == "dummy_index"}
        return sp.Dummy(self.string(node, "Dummy"), **index,
                        **self.assumptions(node, "Dummy", ("dummy_index",))), NO_NUMBERS

    def make_Integer(self, node, depth):
        self.no_keywords(node, "Integer")
        if len(node.args) != 1:
            refuse("Integer takes one integer")
        value = sp.Integer(self.integer(node.args[0]))
        return value, size_of_rational(value)

    def make_Rational(self, node, depth):
        self.no_keywords(node, "Rational")
        if len(node.args) != 2:
            refuse("Rational takes two integers")
        p, q = (self.integer(a) for a in node.args)
        if q == 0:
            refuse("Rational with denominator 0")
        value = sp.Rational(p, q)
        return value, size_of_rational(value)

    def make_Float(self, node, depth):
        text = self.string(node, "Float")
        if len(node.args) != 1 or not _FLOAT_TEXT.fullmatch(text):
            refuse(f"Float of {text[:40]!r} (expected a decimal number)")
        precision = 53
        for keyword in node.keywords:
            if keyword.arg not in ("precision", "dps"):
                refuse(f"keyword {str(keyword.arg)[:40]!r} to Float")
            precision = self.integer(keyword.value)
            if keyword.arg == "dps":
                precision = int(precision * 3.33) + 1
        if not 1 <= precision <= LIMITS["float_precision"]:
            refuse(f"Float precision {precision} (1 to {LIMITS['float_precision']} bits)")
        # sympy never turns a Float into a Rational as it builds, and a Float's digits are
        # capped by its precision (the larger of two operands'), so it adds no integer bits
        return sp.Float(text, precision=precision), NO_NUMBERS

    def make_Add(self, node, depth):
        self.no_keywords(node, "Add")
        terms, sizes = self.args(node, depth, "Add")
        size = sum_size(sizes)
        _check_bits(size.most, "Add")
        return sp.Add(*terms), size

    def make_Mul(self, node, depth):
        self.no_keywords(node, "Mul")
        factors, sizes = self.args(node, depth, "Mul")
        size = product_size(factors, sizes)
        _check_bits(size.most, "Mul")
        extra = self.combined_powers(factors, sizes) + self.combined_radicals(factors)
        size = Size(size.num + extra, size.den + extra)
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
            exponent_size = sum_size(s for _, s in members)
            _check_bits(exponent_size.most, "Mul (the sum of a base's exponents)")
            total = sp.Add(*(e for e, _ in members))
            base_size = Size(max(s.num for _, s in members), max(s.den for _, s in members))
            if base is sp.E:
                extra += exp_size(total, exponent_size).most
            elif isinstance(total, sp.Rational):
                extra += power_size(base_size, total, exponent_size).most
        return extra

    @staticmethod
    def combined_radicals(factors) -> int:
        """Bits of the radicand sympy makes when it combines numeric radicals: 45**(1/3) *
        45**(1/5) * 45**(1/7) * 45**(1/11) is 3*(3**617*5**886)**(1/1155); it can be the
        product of the radicands, each to a power below the common denominator."""
        radicals = [inner for factor in factors for inner in sp.Mul.make_args(factor)
                    if is_radical(inner)]
        if len(radicals) < 2:
            return 0
        common = math.lcm(*(int(r.exp.q) for r in radicals))
        if common > LIMITS["exponent"]:
            refuse(f"numeric radicals in one product whose exponents' common denominator is "
                    f"{common} (at most {LIMITS['exponent']})")
        return common * sum(size_of_rational(r.base).most for r in radicals)

    def make_Pow(self, node, depth):
        self.no_keywords(node, "Pow")
        if len(node.args) != 2:
            refuse("Pow takes two arguments")
        (base, exponent), (base_size, exponent_size) = self.args(node, depth, "Pow")
        size = self.power_size(base, base_size, exponent, exponent_size)
        _check_bits(size.most, "Pow")
        return sp.Pow(base, exponent), size

    def power_size(self, base, base_size, exponent, exponent_size) -> Size:
        if isinstance(exponent, sp.Rational):
            if abs(exponent.p) > LIMITS["exponent"] or exponent.q > LIMITS["exponent"]:
                refuse(f"an exponent {exponent} (numerator and denominator at most "
                        f"{LIMITS['exponent']})")
            sums = sum(is_sum(f) for f in sp.Mul.make_args(base))
            if sums and exponent.q != 1:
                # a root of a product is split into roots of its factors, and a root of a sum
                # takes out the sum's content: sqrt(4*x + 4) = 2*sqrt(x + 1)
                base_size = same(base_size.most * (sums + 1))
            return power_size(base_size, exponent, exponent_size, radical_numerator(base),
                               bool(sums))
        if base is sp.E:
            return exp_size(exponent, exponent_size)
        # a power of a power multiplies the exponents, which may then be a number:
        # (b**(1000*pi))**(1/pi) is b**1000
        sizes = []
        for factor in sp.Mul.make_args(base):
            inner_base, inner_exponent = factor.as_base_exp()
            extra = self.combined_radicals([inner_exponent, exponent])
            product_size = Size(base_size.num + exponent_size.num + extra,
                                 base_size.den + exponent_size.den + extra)
            _check_bits(product_size.most, "Pow (the product of its exponents)")
            product = sp.Mul(inner_exponent, exponent)
            if isinstance(product, sp.Rational) and abs(product.p) <= LIMITS["exponent"] \
                    and product.q <= LIMITS["exponent"]:
                sizes.append(power_size(base_size, product, product_size))
            elif isinstance(product, sp.Rational):
                refuse(f"a power of a power whose exponents multiply to {str(product)[:40]} "
                        f"(numerator and denominator at most {LIMITS['exponent']})")
            elif inner_base is sp.E:
                sizes.append(exp_size(product, product_size))
            else:
                sizes.append(product_size)
        return Size(sum(s.num for s in sizes) + len(sizes).bit_length(),
                     sum(s.den for s in sizes))

    def make_Derivative(self, node, depth):
        self.no_keywords(node, "Derivative")
        arguments, sizes = self.args(node, depth, "Derivative")
        if len(arguments) < 2:
            refuse("Derivative needs an expression and a variable")
        order = 0
        for variable in arguments[1:]:
            count = variable[1] if isinstance(variable, sp.Tuple) and len(variable) == 2 else 1
            if not isinstance(count, sp.Integer):
                refuse("a derivative's order must be an Integer")
            order += int(count)
        if not 0 < order <= LIMITS["derivative_order"]:
            refuse(f"a derivative of order {order} (1 to {LIMITS['derivative_order']})")
        variables = Size(max(s.num for s in sizes[1:]), max(s.den for s in sizes[1:]))
        if isinstance(arguments[0], (AppliedUndef, sp.Symbol)):
            size = Size(max(sizes[0].num, variables.num), max(sizes[0].den, variables.den))
        else:
            # doit() multiplies coefficients by exponents (x**a -> a*x**(a-1), a by a little
            # more than its bits each time; q**order for the denominators), and the product
            # rule sums at most as many terms as the expression has nodes (fewer than its
            # text has characters)
            expression = node.args[0]
            characters = expression.end_col_offset - expression.col_offset
            step = sizes[0].most + order.bit_length() + characters.bit_length() + 2
            size = Size(max(sizes[0].num, variables.num) + order * step,
                         max(sizes[0].den, variables.den) * (order + 1) + order)
        _check_bits(size.most, "Derivative")
        return sp.Derivative(*arguments), size

    def make_Tuple(self, node, depth):
        self.no_keywords(node, "Tuple")
        items, sizes = self.args(node, depth)
        return sp.Tuple(*items), Size(max((s.num for s in sizes), default=0),
                                       max((s.den for s in sizes), default=0))

    def make_Equality(self, node, depth):
        self.no_keywords(node, "Equality")
        if len(node.args) != 2:
            refuse("Equality takes two sides")
        sides, sizes = self.args(node, depth)
        size = sum_size(sizes)  # Eq may subtract the sides to decide whether they are equal
        _check_bits(size.most, "Equality")
        return sp.Eq(*sides), size

    make_Eq = make_Equality

    def matrix(self, node, depth, cls):
        self.no_keywords(node, cls.__name__)
        if len(node.args) == 3:  # an empty matrix: (rows, cols, [])
            rows, cols = (self.integer(a) for a in node.args[:2])
            if not (isinstance(node.args[2], ast.List) and not node.args[2].elts) \
                    or rows * cols != 0 or max(rows, cols) > LIMITS["matrix_entries"]:
                refuse("a matrix given by its shape must be empty")
            return cls(rows, cols, []), NO_NUMBERS
        if len(node.args) != 1 or not isinstance(node.args[0], ast.List):
            refuse("a matrix is a list of rows")
        rows, sizes = [], []
        for row in node.args[0].elts:
            if not isinstance(row, ast.List):
                refuse("a matrix row must be a list")
            built = [self.build(entry, depth + 2) for entry in row.elts]
            if any(isinstance(v, (sp.MatrixBase, sp.MatrixExpr)) for v, _ in built):
                refuse("a matrix as the entry of a matrix")
            rows.append([v for v, _ in built])
            sizes.extend(s for _, s in built)
        if sum(len(r) for r in rows) > LIMITS["matrix_entries"]:
            refuse(f"a matrix of more than {LIMITS['matrix_entries']} entries")
        if len({len(r) for r in rows}) > 1:
            refuse("a matrix whose rows have different lengths")
        # a matrix's entries do not combine as it is built
        return cls(rows), Size(max((s.num for s in sizes), default=0),
                                max((s.den for s in sizes), default=0))
