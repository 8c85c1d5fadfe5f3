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
