"""Bounds on the numbers sympy makes (lib/grading/number_sizes.py): every bound is at least the
bits of what sympy's evaluation makes — on numbers, on random expressions and their derivatives
— and no correct answer of the checks' corpus is refused for its numbers."""

import ast
import random

import pytest
import sympy as sp

from lib.grading import sympy_text
from lib.grading.number_sizes import (
    Size,
    function_size,
    power_size,
    product_size,
    size_of_rational,
    sum_size,
)
from lib.grading.wire import WireError, dumps, loads

X = "Symbol('x')"
#: Numbers with large numerators and denominators, small ones, negative ones.
NUMBERS = [sp.Rational(2**40 + 1, 3), sp.Rational(1, 2**15), sp.Rational(-5, 7),
           sp.Integer(2**39), sp.Rational(3, 2**20 + 1), sp.Integer(-1), sp.Integer(45)]


def _largest_number(value) -> int:
    return max((max(abs(int(r.p)).bit_length(), (int(r.q) - 1).bit_length())
                for r in sp.preorder_traversal(value) if isinstance(r, sp.Rational)),
               default=0)


def test_the_bits_of_a_rational():
    assert size_of_rational(sp.Rational(-5, 3)) == Size(3, 2)
    assert size_of_rational(sp.Integer(2**40)) == Size(41, 0)
    assert Size(3, 7).most == 7


@pytest.mark.parametrize("a", NUMBERS)
def test_sums_and_products_of_numbers_are_within_their_bounds(a):
    for b in NUMBERS:
        sizes = [size_of_rational(a), size_of_rational(b)]
        assert _largest_number(a + b) <= sum_size(sizes).most, (a, b)
        assert _largest_number(a * b) <= product_size([a, b], sizes).most, (a, b)


@pytest.mark.parametrize("a", NUMBERS)
@pytest.mark.parametrize("exponent", [sp.Integer(1), sp.Integer(3), sp.Integer(-2),
                                      sp.Rational(1, 2), sp.Rational(2, 3),
                                      sp.Rational(-3, 2)])
def test_powers_of_numbers_are_within_their_bounds(a, exponent):
    """As the builder asks for a number's power: no radical inside, not a sum."""
    bound = power_size(size_of_rational(a), exponent, size_of_rational(exponent), 0, False)
    assert _largest_number(a**exponent) <= bound.most


def test_a_function_of_an_inverse_function_squares():
    """sin(acos(r)) = sqrt(1 - r**2): the numbers of r squared."""
    r = sp.Rational(1, 2**100)
    inner = function_size("acos", [r], [size_of_rational(r)])
    bound = function_size("sin", [sp.acos(r)], [inner])
    assert 150 < _largest_number(sp.sin(sp.acos(r))) <= bound.most  # not r's 101 bits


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


def test_the_size_bound_holds_for_what_sympy_makes():
    """The invariant behind the refusals: every number of a built object (after sympy's own
    evaluation) is within its bound — on random expressions, and on their derivatives."""
    rng = random.Random(20240611)
    checked = 0
    for _ in range(400):
        text = _random_srepr(rng, 4)
        if rng.random() < 0.2:
            text = f"Derivative({text}, Tuple({X}, Integer({rng.randrange(1, 4)})))"
        builder = sympy_text._Builder(sympy_text.Budget(), text.encode())
        try:
            value, size = builder.build(ast.parse(text, mode="eval").body, 0)
        except (WireError, ValueError, TypeError, ZeroDivisionError):
            continue
        if isinstance(value, sp.Derivative):
            value = value.doit()
        assert _largest_number(value) <= size.most, text
        checked += 1
    assert checked > 300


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


