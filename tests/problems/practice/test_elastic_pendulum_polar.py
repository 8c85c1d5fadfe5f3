"""elastic_pendulum_polar judged: right, another form, × cos θ refused with the state named,
the named mistakes, malformed; the reference against the closed form."""

import numpy as np
import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols
from lib.problems import loader, reference
from tests.problems.practice.derivations_exercise1 import elastic_pendulum

KEY = "elastic_pendulum_polar"


def test_right_and_in_another_form():
    eqs = elastic_pendulum()
    assert grade(KEY, eqs).verdict == "correct"
    r, *_ = symbols(KEY)
    other = [sp.expand(3 * (eqs[1].lhs - eqs[1].rhs) / r), eqs[0].rhs - eqs[0].lhs]
    assert grade(KEY, other).verdict == "correct"


def test_multiplied_by_cos_theta_is_refused_and_the_state_named():
    _r, theta, *_ = symbols(KEY)
    eqs = elastic_pendulum()
    result = grade(KEY, [sp.cos(theta) * (eqs[0].lhs - eqs[0].rhs), eqs[1]])
    assert result.verdict == "wrong" and "θ = π/2" in result.feedback


def test_the_mistakes_are_named():
    assert grade(KEY, elastic_pendulum(natural=False)).mistakes == (f"{KEY}.natural_length",)
    assert grade(KEY, elastic_pendulum(transverse=False)).mistakes == (f"{KEY}.fixed_radius",)


def test_malformed():
    assert "Python string" in grade(KEY, "m r'' = 0").feedback
    assert "no acceleration" in grade(KEY, [symbols(KEY)[0]]).feedback


def test_the_reference_against_the_closed_form():
    """r̈ = r θ̇² − (k/m)(r − r0) + g cos θ, r θ̈ = −2 ṙ θ̇ − g sin θ."""
    problem = loader.load(KEY)
    P = reference.points(problem, np.random.default_rng(2), 10)
    v = reference.values(problem, P)
    m, k, r0, g = (P[n] for n in ("m", "k", "r0", "g"))
    r, rd, th, w = (P[n] for n in ("r", "r_dot", "theta", "theta_dot"))
    np.testing.assert_allclose(v["r_ddot"], r * w**2 - k / m * (r - r0) + g * np.cos(th),
                               rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(v["theta_ddot"], (-2 * rd * w - g * np.sin(th)) / r, rtol=1e-10,
                               atol=1e-10)
