"""cart_pendulum_equivalence judged: the reference proof (T = Jᵀ, C = M_b J M_a⁻¹ and λ*)
earns both directions; a wrong T one; a wrong answer "a" none; malformed."""

import sympy as sp

from lib.grading.checks import grade
from lib.grading.practice import symbols, t
from tests.problems.practice.derivations import cart_cartesian, cart_lagrange

KEY = "cart_pendulum_equivalence"


def proof():
    x, x_p, y_p, theta, lam, M, m, l, _g, _F = symbols(KEY)
    E_a = sp.Matrix([e.lhs - e.rhs for e in cart_lagrange()])
    E_b = [e.lhs - e.rhs for e in cart_cartesian()]
    q_b = sp.Matrix([x, x + l * sp.sin(theta), -l * sp.cos(theta)])
    J = q_b.jacobian([x, theta])
    M_b = sp.diag(M, m, m)
    C = sp.simplify(M_b * J * (J.T * M_b * J).inv())
    on_map = {x_p.diff(t, 2): q_b[1].diff(t, 2), y_p.diff(t, 2): q_b[2].diff(t, 2),
              x_p.diff(t): q_b[1].diff(t), y_p.diff(t): q_b[2].diff(t)}
    rest = [e.subs(on_map).subs({x_p: q_b[1], y_p: q_b[2]}) for e in E_b]
    lam_star = sp.solve(sp.simplify(rest[2] - (C * E_a)[2]), lam)[0]
    return {"a": cart_lagrange(), "b": cart_cartesian(), "b_implies_a": J.T,
            "a_implies_b": {"lam": lam_star, "C": C}}


ANSWER = proof()


def test_the_reference_proof_earns_both_directions():
    assert grade(KEY, ANSWER).points == 15


def test_a_wrong_combination_earns_half():
    result = grade(KEY, ANSWER | {"b_implies_a": 2 * ANSWER["b_implies_a"]})
    assert result.points == 7.5 and "does not hold" in result.feedback


def test_an_identity_between_wrong_equations_earns_nothing():
    assert grade(KEY, ANSWER | {"a": cart_lagrange(sign=-1)}).points == 0


def test_an_identity_that_holds_between_wrong_answers_earns_nothing():
    """Both answers with gravity upwards: T = Jᵀ still combines them, but "a" is wrong."""
    wrong = ANSWER | {"a": cart_lagrange(sign=-1), "b": cart_cartesian(gravity=-1)}
    result = grade(KEY, wrong)
    assert result.points == 0
    assert "the identity holds, but your 'a' is not right" in result.feedback


def test_malformed():
    assert "expected a dict" in grade(KEY, [1]).feedback
