"""cart_pendulum_tension judged: right as a dict and bare, with l² rewritten by the constraint,
× y_p as an equation in N refused, the named mistakes, malformed; at rest it is m g."""

import numpy as np
import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from lib.problems import loader, reference
from tests.problems.practice.derivations import cart_tension

KEY = "cart_pendulum_tension"
N_VALUE = cart_tension()


def test_right_in_any_form():
    x, x_p, y_p, _lam, _M, _m, l, _g, _F = symbols(KEY)
    assert grade(KEY, {"N": N_VALUE}).verdict == "correct"
    assert grade(KEY, N_VALUE).verdict == "correct"
    assert grade(KEY, {"n": N_VALUE.subs(l**2, (x_p - x)**2 + y_p**2)}).verdict == "correct"


def test_an_equation_in_N_multiplied_by_y_p_is_refused():
    y_p = symbols(KEY)[2]
    N = sp.Symbol("N")
    result = grade(KEY, sp.Eq(y_p * N, y_p * N_VALUE))
    assert result.verdict == "wrong"


def test_the_mistakes_are_named():
    assert grade(KEY, {"N": -N_VALUE}).mistakes == (f"{KEY}.tension_sign",)


def test_malformed():
    assert "has no 'N'" in grade(KEY, {"T": N_VALUE}).feedback
    assert grade(KEY, None).verdict == "wrong"


def test_at_rest_the_tension_is_the_weight():
    problem = loader.load(KEY)
    P = reference.points(problem, np.random.default_rng(2), 3)
    P = {k: (np.zeros_like(v) if k.endswith("_dot") or k == "F" else v) for k, v in P.items()}
    P["phi"] = np.zeros_like(P["phi"])
    P["x_p"], P["y_p"] = P["x"], -P["l"]
    np.testing.assert_allclose(reference.values(problem, P)["N"], P["m"] * P["g"], rtol=1e-12)
