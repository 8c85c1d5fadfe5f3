"""cart_pendulum_lagrange judged: right, another form, × cos θ, the named mistakes, malformed;
and the reference against an independent closed form."""

import numpy as np
import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from lib.problems import loader, reference
from tests.problems.practice.derivations import cart_lagrange

KEY = "cart_pendulum_lagrange"


def test_right_and_in_another_form():
    eqs = cart_lagrange()
    assert grade(KEY, eqs).verdict == "correct"
    other = sp.Matrix([sp.expand(-2 * (eqs[1].lhs - eqs[1].rhs)), eqs[0].rhs - eqs[0].lhs])
    assert grade(KEY, sp.Eq(other, sp.zeros(2, 1))).verdict == "correct"


def test_multiplied_by_cos_theta_is_refused_and_the_state_named():
    _x, theta, *_ = symbols(KEY)
    eqs = cart_lagrange()
    result = grade(KEY, [eqs[0], sp.cos(theta) * (eqs[1].lhs - eqs[1].rhs)])
    assert result.verdict == "wrong" and "θ = π/2" in result.feedback


def test_the_mistakes_are_named():
    assert grade(KEY, cart_lagrange(sign=-1)).mistakes == (f"{KEY}.potential_sign",)
    assert grade(KEY, cart_lagrange(cart_in_bob=False)).mistakes == (f"{KEY}.bob_velocity",)


def test_malformed():
    assert "Python string" in grade(KEY, "M a = F").feedback
    assert "no acceleration" in grade(KEY, [symbols(KEY)[0]]).feedback


def test_the_reference_against_the_closed_form():
    """(M + m) ẍ + m l (θ̈ cos θ − θ̇² sin θ) = F, l θ̈ + ẍ cos θ + g sin θ = 0, solved."""
    problem = loader.load(KEY)
    P = reference.points(problem, np.random.default_rng(1), 10)
    v = reference.values(problem, P)
    M, m, l, g, F, th, w = (P[k] for k in ("M", "m", "l", "g", "F", "theta", "theta_dot"))
    s, c = np.sin(th), np.cos(th)
    x_ddot = (F + m * s * (l * w**2 + g * c)) / (M + m * s**2)
    np.testing.assert_allclose(v["x_ddot"], x_ddot, rtol=1e-10)
    np.testing.assert_allclose(v["theta_ddot"], -(x_ddot * c + g * s) / l, rtol=1e-10,
                               atol=1e-12)
