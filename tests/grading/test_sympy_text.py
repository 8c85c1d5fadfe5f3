"""The sympy text of an answer read back (lib/grading/sympy_text.py): what is not a whitelisted
constructor is refused with a reason, nothing is ever executed, and a number that sympy's
evaluation would blow up is refused before any constructor makes it."""

import json
import time

import pytest

from lib.grading import wire
from lib.grading.sympy_text import LIMITS, Budget, WireError, parse_sympy
from lib.grading.wire import loads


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


def test_nothing_is_executed(tmp_path):
    """The refusals above are not a race against the payload: nothing runs at all."""
    mark = tmp_path / "pwned"
    for text in (f"__import__('os').system('touch {mark}')",
                 f"Symbol(__import__('os').system('touch {mark}'))"):
        with pytest.raises(WireError):
            loads(_sympy(text))
    assert not mark.exists()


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


def test_the_wire_hands_on_the_limits_and_the_error():
    """One LIMITS (a change to it holds on both sides), one WireError, under its public name."""
    assert wire.LIMITS is LIMITS and wire.WireError is WireError
    assert f"{WireError.__module__}.{WireError.__qualname__}" == "lib.grading.wire.WireError"


def test_a_budget_counts_the_nodes_of_every_leaf():
    budget = Budget()
    parse_sympy("Add(Symbol('x'), Integer(1))", budget)
    assert budget.nodes > 0
    budget.nodes = LIMITS["nodes"]
    with pytest.raises(WireError, match="syntax nodes"):
        parse_sympy("Symbol('y')", budget)
