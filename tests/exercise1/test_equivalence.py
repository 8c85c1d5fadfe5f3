"""The equivalence proofs of exercise 1 (d) and (e): every step's residual is exactly zero —
and a wrong equation (the worked solution's, mostly) makes some step's residual non-zero, so
the proof machinery can fail."""

import pytest
import sympy as sp

from lib.exercise1 import approach1, approach2, equivalence, newton_euler
from lib.exercise1 import mistakes as wrong
from lib.symbols import ex1, t

PROOFS = {
    "b_implies_a": equivalence.b_implies_a,
    "tangent_projection": equivalence.tangent_projection,
    "a_implies_b": equivalence.a_implies_b,
    "c_implies_a": equivalence.c_implies_a,
    "a_implies_c": equivalence.a_implies_c,
}


@pytest.mark.parametrize("name", PROOFS)
def test_every_step_has_an_exactly_zero_residual(name):
    steps = PROOFS[name]()
    assert len(steps) >= 2
    for step in steps:
        assert step.claim.endswith(".")
        residual = step.residual
        if isinstance(residual, sp.MatrixBase):
            assert residual.is_zero_matrix, (step.claim, residual)
        else:
            assert residual == 0, (step.claim, residual)
        assert step.holds


def _failing(steps):
    return [s.claim for s in steps if not s.holds]


def test_rod_force_with_the_wrong_sign_on_particle_2_breaks_b_implies_a():
    # the worked solution's final particle-2 equation: m2 q̈2 = f2 + 2λ(q1 − q2) − m2 g e_y
    seed = wrong.approach2_particle2_equation()
    equations = list(approach2.equations_of_motion())
    equations[2:] = [sp.Eq(seed.lhs[i], seed.rhs[i]) for i in (0, 1)]
    failing = _failing(equivalence.b_implies_a(equations))
    assert any("x equations" in c for c in failing)
    assert any("y equations" in c for c in failing)


def test_theta_ddot_squared_in_the_coordinate_map_breaks_b_implies_a():
    steps = equivalence.b_implies_a(q2_ddot=wrong.equivalence_particle2_acceleration())
    failing = _failing(steps)
    # the x and y sums see it; the projection across the rod does not (the centripetal
    # term is along the rod, whatever its factor)
    assert any("x equations" in c for c in failing)
    assert any("y equations" in c for c in failing)


def test_worked_solutions_multiplier_breaks_a_implies_b():
    failing = _failing(equivalence.a_implies_b(multiplier=wrong.approach2_lambda()))
    assert any("four Cartesian equations hold" in c for c in failing)
    assert any("closed form" in c for c in failing)


def test_swapped_terms_in_the_y_equation_break_a_implies_c():
    equations = list(approach1.equations_of_motion())
    equations[1] = wrong.approach1_y_equation()
    assert _failing(equivalence.a_implies_c(equations))


def test_worked_solutions_newton_euler_rate_breaks_c_implies_a():
    M, V = newton_euler.spatial_inertia(), newton_euler.twist()
    lhs = M * newton_euler.twist_rate() + wrong.newton_euler_momentum_rate(M, V)
    equations = [sp.Eq(lhs[i], newton_euler.wrench()[i]) for i in range(3)]
    failing = _failing(equivalence.c_implies_a(equations))
    assert any("Tᵀ times the Newton–Euler equations" in c for c in failing)


def test_a_dropped_gravity_wrench_breaks_c_implies_a():
    correct = newton_euler.equations_in_generalized_accelerations()
    weight = newton_euler.gravity_wrench()
    equations = [sp.Eq(eq.lhs, eq.rhs - weight[i]) for i, eq in enumerate(correct)]
    assert _failing(equivalence.c_implies_a(equations))


def test_twist_map_is_the_jacobian_of_the_twist_and_unimodular():
    T = equivalence.twist_map()
    q_dot = sp.Matrix(approach1.COORDINATES).diff(t)
    assert sp.expand(T * q_dot - sp.Matrix(newton_euler.twist())) == sp.zeros(3, 1)
    assert T.det() == 1
    assert T == sp.Matrix([[1, 0, ex1.y1], [0, 1, -ex1.x1], [0, 0, 1]])


def test_step_residual_is_the_simplified_difference():
    step = equivalence.Step("A trigonometric identity.", sp.sin(ex1.theta) ** 2,
                            1 - sp.cos(ex1.theta) ** 2)
    assert step.holds
    assert not equivalence.Step("False.", ex1.h, 2 * ex1.h).holds


@pytest.mark.parametrize("name", PROOFS)
def test_each_shown_combination_is_the_one_computed(name):
    names = {*equivalence.E_A, *equivalence.E_B, *equivalence.E_C, *equivalence.WRENCH}
    combined = 0
    for step in PROOFS[name]():
        if step.combination is None:
            continue
        combined += 1
        combination = sp.sympify(step.combination)
        assert combination.free_symbols & names, step.claim
        assert {name for name, _ in step.names} <= names
        difference = sp.expand(combination.subs(dict(step.names)) - sp.sympify(step.lhs))
        zero = difference.is_zero_matrix if isinstance(difference, sp.MatrixBase) else (
            difference == 0)
        assert zero, step.claim
        # and what it comes to is the right side
        result = sp.sympify(step.result) - sp.sympify(step.rhs)
        result = sp.simplify(result)
        assert (result.is_zero_matrix if isinstance(result, sp.MatrixBase) else result == 0)
    assert combined >= (0 if name == "a_implies_b" else 1)
