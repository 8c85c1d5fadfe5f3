"""Answers travel from the student's kernel to the grader as text (lib.grading.wire): every form
an answer takes comes back equal, and text that is not what dumps writes is refused with a
reason — never evaluated."""

import ast
import json
import random
import time

import pytest
import sympy as sp

from lib.grading import wire
from lib.grading.wire import WireError, dumps, loads
from lib.symbols import ex1, t
from lib.symbols import fourbar as fb

x1, y1, th = ex1.x1, ex1.y1, ex1.theta
EQS = [sp.Eq(ex1.m1 * x1.diff(t, 2), ex1.f1x + 2 * ex1.lam * (x1 - ex1.x2)),
       sp.Eq(ex1.m2 * y1.diff(t, 2) + ex1.h * sp.sin(th) * th.diff(t) ** 2, ex1.g)]

FORMS = {
    "list of Eq": EQS,
    "tuple of expressions": tuple(e.lhs - e.rhs for e in EQS),
    "Matrix": sp.Matrix([e.lhs - e.rhs for e in EQS]),
    "ImmutableMatrix": sp.ImmutableMatrix([[1, sp.Rational(1, 3)], [x1, th.diff(t)]]),
    "Eq between matrices": sp.Eq(sp.Matrix([x1.diff(t, 2)]), sp.Matrix([ex1.f1x])),
    "empty matrix": sp.Matrix(0, 3, []),
    "proof dict": {"a": EQS, "b_implies_a": sp.ImmutableMatrix(3, 4, list(range(12))),
                   "a_implies_b": {"lam": -ex1.lam / 2, "C": sp.zeros(4, 3)}},
    "solved four-bar": {"tau": fb.m1 * fb.G * fb.a * sp.cos(fb.theta) / 2,
                        "F_O": (fb.F_Ox, 0), "F_A": [1.5, -2]},
    "numbers": [sp.Integer(-7), sp.Rational(-2, 3), sp.Float("0.1", 30), sp.Float(2.5),
                sp.pi, sp.E, sp.I, sp.oo, -sp.oo, sp.zoo, sp.nan, sp.sqrt(2) / 3,
                sp.Integer(2) ** 1000],
    "functions": [sp.atan2(y1, x1), sp.Abs(x1), sp.exp(-th), sp.log(x1, 2), sp.tan(th),
                  sp.acos(x1) + sp.cosh(y1), sp.sign(x1)],
    "symbols and assumptions": [sp.Symbol("k", positive=True), sp.Symbol("z"),
                                sp.Symbol("w", commutative=False), sp.Function("f")(t),
                                sp.Function("F", positive=True)(t, x1), sp.Dummy("d")],
    "Python values": [None, True, False, 0, -3, 2.5, "text", [], {}, ()],
    "booleans of sympy": [sp.true, sp.false, sp.Eq(x1, x1)],
    "nested Python containers": {"outer": [({"inner": (x1,)},)]},
}


@pytest.mark.parametrize("name", FORMS)
def test_every_answer_form_comes_back_equal(name):
    value = FORMS[name]
    back = loads(dumps(value))
    assert back == value or (name == "numbers" and str(back) == str(value))
    assert type(back) is type(value)


def test_dynamic_symbols_keep_their_assumptions():
    """srepr drops the real=True of dynamicsymbols; without it x1(t) would not be ex1.x1."""
    text = dumps(x1.diff(t, 2))
    assert "Function('x1', real=True)" in text
    assert loads(text) == x1.diff(t, 2) and loads(text).expr.is_real


def test_reference_answers_round_trip():
    """The largest answers, the book's own derivations, within the limits and quickly."""
    from lib import fourbar
    from lib.exercise1 import approach1, newton_euler

    for value in (approach1.equations_of_motion(), newton_euler.equations_of_motion(),
                  fourbar.euler_lagrange_torque(), fourbar.newton_euler_equations()["links"]):
        assert loads(dumps(value)) == value


def test_the_cache_gives_the_same_text():
    cache = {}
    assert dumps(EQS, cache) == dumps(EQS) == dumps(EQS, cache)
    assert len(cache) == 2


@pytest.mark.parametrize("value, says", [
    (lambda q: q, "lambda"),
    (sp, "module (sympy)"),
    (print, "callable"),
    ({(lambda: 1): x1}, "lambda"),  # a key that cannot travel
    (object(), "builtins.object"),
])
def test_what_cannot_travel_is_refused_by_name(value, says):
    with pytest.raises(WireError, match="cannot be graded") as error:
        loads(dumps(value))
    assert says in str(error.value)


def _sympy(text):
    return json.dumps({"sympy": text})


@pytest.mark.parametrize("text, says", [
    ("__import__('os').system('touch /tmp/wire-pwned')", "attribute access ('.system')"),
    ("__import__('os')", "call of '__import__'"),
    ("eval('1')", "call of 'eval'"),
    ("Symbol('x').__class__", "attribute access ('.__class__')"),
    ("(lambda: 1)()", "a lambda"),
    ("Symbol('x')(Symbol('t'))", "a call of a call other than Function"),
    ("lambda: 1", "a lambda"),
    ("Symbol('x')[0]", "a subscript"),
    ("Symbol('x') + Symbol('y')", "an operator ('+')"),
    ("os", "unknown name 'os'"),
    ("Integer(1) if True else Integer(2)", "a conditional expression"),
    ("[c for c in ()]", "a comprehension"),
    ("Symbol('x', evil=True)", "keyword 'evil'"),
    ("Symbol('x', real='yes')", "must be True or False"),
    ("Symbol(name)", "needs a name string"),
    ("Integer('1')", "integer literals only"),
    ("Integer(True)", "integer literals only"),
    ("Float('1e5; import os')", "expected a decimal number"),
    ("Float('1.0', precision=100000)", "Float precision"),
    ("Function('f', real=True)", "not applied to arguments"),
    ("Function(Symbol('x'))(Symbol('t'))", "needs a name string"),
    ("Piecewise((Integer(1), true))", "call of 'Piecewise'"),
    ("Rational(1, 0)", "denominator 0"),
    ("Pow(Integer(3), Integer(100000))", "exponent"),
    (f"Pow(Integer({10**300}), Integer(999))", "Pow could make a number of up to"),
    ("Integer(" + "9" * 400 + ")", "integer literal"),
    ("Derivative(Symbol('x'), Tuple(Symbol('x'), Integer(1000)))", "derivative of order"),
    ("Symbol('" + "x" * 1000 + "')", "name of 1000 characters"),
    ("import os", "not a sympy srepr"),
    ("Symbol('x'); Symbol('y')", "not a sympy srepr"),
    ("Symbol(\x00)", "not a sympy srepr"),
])
def test_refused_with_a_reason(text, says, tmp_path):
    with pytest.raises(WireError) as error:
        loads(_sympy(text))
    assert says in str(error.value)


@pytest.mark.parametrize("make, says", [
    (lambda: "x" * (wire.LIMITS["text_chars"] + 1), "characters"),
    (lambda: _sympy("Add(" * 150 + "Integer(1)" + ")" * 150), "nested more than"),
    (lambda: "[" * 5000 + "]" * 5000, "nested more than"),
    (lambda: json.dumps({"sympy": "Tuple(" + ", ".join(["pi"] * 150_000) + ")"}),
     "syntax nodes"),
    (lambda: json.dumps([0] * 200_000), "syntax nodes"),
    (lambda: "1" * 5000, "integer of 5000 digits"),
    (lambda: "{not json", "not valid JSON"),
    (lambda: '{"sympy": 1}', "unknown tag"),
    (lambda: '{"a": 1, "b": 2}', "not a one-key tag"),
    (lambda: '{"dict": {"a": {"sympy": "os"}}}', "unknown name 'os'"),
])
def test_huge_deep_and_malformed_text_is_refused(make, says):
    with pytest.raises(WireError) as error:
        loads(make())
    assert says in str(error.value)


def test_loads_wants_text():
    with pytest.raises(WireError, match="not a str"):
        loads(b"[]")


def test_nothing_is_executed(tmp_path):
    """The refusals above are not a race against the payload: nothing runs at all."""
    mark = tmp_path / "pwned"
    for text in (f"__import__('os').system('touch {mark}')",
                 f"Symbol(__import__('os').system('touch {mark}'))"):
        with pytest.raises(WireError):
            loads(_sympy(text))
    assert not mark.exists()


# ----------------------------------------------------------------------------- number sizes
def _corpus():
    from tests.grading.corpus.answers import CORPUS

    return [case for case in CORPUS if case.verdict == "correct"]


@pytest.mark.parametrize("case", _corpus(),
                         ids=lambda c: f"{c.part}-{c.name}")
def test_every_correct_answer_of_the_corpus_travels(case):
    """The size accounting refuses no real answer: every correct one of the checks' corpus comes
    back equal (the largest bound, of a closed-form torque derived by sympy, is 75 000 bits)."""
    here: dict = {}
    exec(case.code, here)
    value = here[f"answer_{case.part}"]
    assert _same_meaning(loads(dumps(value)), value)


def _same_meaning(back, value) -> bool:
    """Equal, or equal once sympy re-evaluates: 2*(a**2 + b**2) made unevaluated by diff comes
    back as 2*a**2 + 2*b**2 (a number distributes over a sum as it is built)."""
    if type(value).__module__ == "numpy":
        value = value.tolist()  # numpy travels as lists
    try:
        if back == value:
            return True
    except ValueError:  # a numpy array somewhere inside: compared piece by piece below
        pass
    if isinstance(value, (list, tuple)) and type(back) is type(value):
        return len(back) == len(value) and all(map(_same_meaning, back, value))
    if isinstance(value, dict) and isinstance(back, dict):
        return back.keys() == value.keys() and all(_same_meaning(back[k], value[k])
                                                   for k in value)
    if isinstance(value, sp.Equality) and isinstance(back, sp.Equality):
        back, value = back.lhs - back.rhs, value.lhs - value.rhs
    if isinstance(value, sp.MatrixBase) and isinstance(back, sp.MatrixBase):
        return back.shape == value.shape and all(map(_same_meaning, back, value))
    return isinstance(value, sp.Expr) and sp.expand(back - value) == 0


X = "Symbol('x')"
BIG = f"Integer({2**1000})"
ATTACKS = {  # each would take minutes and gigabytes if sympy were left to evaluate it
    "a power of a product of a big number": f"Pow(Pow(Mul({BIG}, {X}), Integer(1000)), "
                                             "Integer(1000))",
    "a tower of powers": "Pow(Pow(Pow(Integer(2), Integer(1000)), Integer(1000)), "
                         "Integer(1000))",
    "a product of many big integers": "Mul(" + ", ".join(f"Integer({2**1023 + 2 * k + 1})"
                                                         for k in range(300)) + ")",
    "a product of one big integer many times": "Mul(" + ", ".join([f"Integer({2**1023})"] * 300)
                                               + ")",
    "a sum of fractions with coprime denominators":
        "Add(" + ", ".join(f"Rational(1, {2**1000 - i})" for i in range(1, 900)) + ")",
    "the derivative of a huge power": f"Derivative(Pow(Mul({BIG}, {X}), Integer(60)), "
                                      f"Tuple({X}, Integer(10)))",
    "a matrix power": "Pow(ImmutableDenseMatrix([[Integer(2), Integer(1)], [Integer(1), "
                      "Integer(1)]]), Integer(1000))",
    "a matrix in a product": f"Mul({X}, ImmutableDenseMatrix([[Integer(2)]]))",
    "radicals of one number": "Mul(" + ", ".join(f"Pow(Integer(45), Rational(1, {p}))"
                                                 for p in (3, 5, 7, 11, 13, 17, 19, 23)) + ")",
    "exp of a multiple of a log": f"exp(Mul(Integer({10**300}), log(Integer(2))))",
    "E to a multiple of a log": f"Pow(E, Mul(Integer({10**300}), log(Integer(2))))",
    "a power of a power whose exponents cancel": f"Pow(Pow({BIG}, Mul(Integer(1000), pi)), "
                                                 "Pow(pi, Integer(-1)))",
    "powers of one base whose exponents add up to a number":
        f"Mul(Pow(Mul({BIG}, {X}), pi), Pow(Mul({BIG}, {X}), Add(Integer(1000), "
        "Mul(Integer(-1), pi))))",
    "a fraction to a negative power": f"Pow(Rational(3, {2**1000}), Integer(-1000))",
    "an integer to a fractional power": f"Pow(Integer({3**600 * 5}), Rational(999, 1000))",
    "the squares of Abs": f"Abs(Pow(Add({BIG}, Mul(Integer({3**600}), I)), Integer(200)))",
    "sin(acos(r)) to a power": f"Pow(sin(acos(Rational({2**1000 + 1}, {2**1000 + 3}))), "
                               "Integer(1000))",
    "re of a power of a sum": f"re(Pow(Add({X}, Mul(I, Symbol('y'))), Integer(1000)))",
    "a huge exponent on I": f"Pow(I, Integer({10**300}))",
}


@pytest.mark.parametrize("name", ATTACKS)
def test_number_blow_ups_are_refused_at_once(name):
    text = _sympy(ATTACKS[name])
    assert len(text) < wire.LIMITS["text_chars"]
    start = time.monotonic()
    with pytest.raises(WireError, match="answer text refused: "):
        loads(text)
    assert time.monotonic() - start < 0.5


def _random_srepr(rng: random.Random, depth: int) -> str:
    """An srepr of small numbers, symbols, sums, products, powers and elementary functions."""
    if depth == 0 or rng.random() < 0.25:
        return rng.choice([
            f"Integer({rng.choice([-1, 2, 3, 6, 12, 45, 2**rng.randrange(1, 40) + 1])})",
            f"Rational({rng.choice([1, -1, 2, 5, 2**20 + 1])}, {rng.choice([2, 3, 12, 2**15])})",
            "pi", "I", "E", "Symbol('x')", "Symbol('y')"])
    kind = rng.randrange(10)
    if kind < 6:
        inner = ", ".join(_random_srepr(rng, depth - 1) for _ in range(rng.randrange(2, 4)))
        return f"{'Add' if kind < 3 else 'Mul'}({inner})"
    if kind < 8:
        exponent = rng.choice(["Integer(2)", "Integer(3)", "Integer(-1)", "Integer(-2)",
                               "Rational(1, 2)", "Rational(-3, 2)", "Rational(5, 7)", X, "pi"])
        return f"Pow({_random_srepr(rng, depth - 1)}, {exponent})"
    function = rng.choice("sin cos tan asin acos atan Abs exp log re im sign".split())
    return f"{function}({_random_srepr(rng, depth - 1)})"


def _largest_number(value) -> int:
    return max((max(abs(int(r.p)).bit_length(), (int(r.q) - 1).bit_length())
                for r in sp.preorder_traversal(value) if isinstance(r, sp.Rational)),
               default=0)


def test_the_size_bound_holds_for_what_sympy_makes():
    """The invariant behind the refusals: every number of a built object (after sympy's own
    evaluation) is within its bound — on random expressions, and on their derivatives."""
    rng = random.Random(20240611)
    checked = 0
    for _ in range(400):
        text = _random_srepr(rng, 4)
        if rng.random() < 0.2:
            text = f"Derivative({text}, Tuple({X}, Integer({rng.randrange(1, 4)})))"
        builder = wire._Builder(wire._Budget(), text.encode())
        try:
            value, size = builder.build(ast.parse(text, mode="eval").body, 0)
        except (WireError, ValueError, TypeError, ZeroDivisionError):
            continue
        if isinstance(value, sp.Derivative):
            value = value.doit()
        assert _largest_number(value) <= size.most, text
        checked += 1
    assert checked > 300


def test_a_dict_keyed_by_symbols_travels_as_pairs():
    """{fourbar.tau: ..., fourbar.F_C: ...} is graded as the notebook's check grades it."""
    import sympy as sp

    from lib.symbols import fourbar

    answer = {fourbar.tau: fourbar.m1, "F_O": (0, 1), sp.Integer(3): [1]}
    assert loads(dumps(answer)) == answer
    with pytest.raises(WireError, match="cannot be a key"):
        loads('{"pairs": [[[1, 2], 3]]}')
    with pytest.raises(WireError, match="pairs must be"):
        loads('{"pairs": [[1, 2, 3]]}')
