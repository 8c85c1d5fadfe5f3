"""Answers travel from the student's kernel to the grader as text (lib.grading.wire): every form
an answer takes comes back equal, and text that is not what dumps writes is refused with a
reason — never evaluated."""

import json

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
    from lib import approach1, fourbar, newton_euler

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
    ({1: x1}, "keys are not all strings"),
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
    ("Pow(Integer(10), Integer(999))", "bits"),
    ("Mul(" + ", ".join(["Integer(" + "9" * 300 + ")"] * 10) + ")", "Mul would make"),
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
