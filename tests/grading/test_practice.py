"""The student's side of the practice problems: symbols and statements from the fingerprints
file alone, the problem's own Exercise, the dispatch by kind."""

import pytest
import sympy as sp

from lib.grading import practice
from lib.grading.answers import in_placeholders
from lib.grading.feedback import Wrong


def test_symbols_come_in_the_statements_order_with_the_problems_names():
    x, theta, M, _m, _l, _g, F = practice.symbols("cart_pendulum_lagrange")
    assert str(x) == "x(t)" and theta.func.__name__ == "theta" and M.is_positive
    assert F.is_real and not F.is_positive
    assert practice.statement("cart_pendulum_lagrange").startswith("**A pendulum on a cart")


def test_an_unknown_problem_is_a_clear_error():
    with pytest.raises(KeyError, match="no practice problem 'nope'; the problems are"):
        practice.symbols("nope")


def test_the_exercise_reads_every_spelling_and_names_what_is_not_there():
    ex = practice.exercise("cart_pendulum_cartesian")
    _x, _x_p, *_ = practice.symbols("cart_pendulum_cartesian")
    xp = sp.Function("xp")(practice.t)
    plain = in_placeholders([xp + sp.Symbol("lam1") + sp.Symbol("λ")], ex, "a")
    assert plain.used == {"x_p", "lam"}
    with pytest.raises(Wrong, match=r"did you mean x_p .in symbols"):
        in_placeholders([sp.Symbol("x_P")], ex, "a")


def test_a_kind_the_edition_does_not_know_is_said():
    data = practice.load()
    bad = {**data, "problems": {**data["problems"], "x": {**data["problems"][
        "slider_crank_closure"], "kind": "poetry"}}}
    with pytest.raises(Wrong, match="kind this checker does not know"):
        practice.grade_problem("x", 1, bad)
