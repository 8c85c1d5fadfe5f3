"""Planted mistakes for lib/exercise1/approach1.py (see tests/mutation_check.py)."""

MODULE = "lib/exercise1/approach1.py"
TESTS = ["tests/exercise1/test_approach1.py"]
MUTANTS = [
    (
        "f2 does virtual work through δq1 only (θ's generalized force lost)",
        "coordinate_jacobian(1).T * ex1.f1 + coordinate_jacobian(2).T * ex1.f2",
        "coordinate_jacobian(1).T * ex1.f1 + coordinate_jacobian(1).T * ex1.f2",
    ),
    (
        "L = T + V",
        "return sp.expand(sp.trigsimp(sp.expand(T - V)))",
        "return sp.expand(sp.trigsimp(sp.expand(T + V)))",
    ),
    (
        "Euler–Lagrange with the wrong sign of ∂L/∂q",
        "sp.Eq(sp.factor_terms(sp.expand(d_dt - partial)), Q[i])",
        "sp.Eq(sp.factor_terms(sp.expand(d_dt + partial)), Q[i])",
    ),
    (
        "velocity terms dropped from the accelerations",
        "return sp.ImmutableMatrix(generalized_forces() - velocity_terms() - gravity_terms())",
        "return sp.ImmutableMatrix(generalized_forces() - gravity_terms())",
    ),
    (
        "gravity counted twice",
        "rest = _left_sides() - mass_matrix() * _q_ddot - gravity_terms()",
        "rest = _left_sides() - mass_matrix() * _q_ddot",
    ),
    (
        "q̇2 computed from the Jacobian of particle 1",
        "return sp.ImmutableMatrix(coordinate_jacobian(2) * _q_dot)",
        "return sp.ImmutableMatrix(coordinate_jacobian(1) * _q_dot)",
    ),
    (
        "det M left unsimplified (sin²θ + cos²θ kept)",
        "return sp.factor(sp.trigsimp(mass_matrix().det()))",
        "return sp.factor(mass_matrix().det())",
    ),
    (
        "Christoffel symbols with the wrong sign of ∂M_jk/∂q_i",
        "+ M[i, k].diff(_q[j]) - M[j, k].diff(_q[i])) * _q_dot[k] / 2",
        "+ M[i, k].diff(_q[j]) + M[j, k].diff(_q[i])) * _q_dot[k] / 2",
    ),
    (
        "δW with δq2 = δq1: f2 does no virtual work through δθ",
        "ex1.f2.T * coordinate_jacobian(2) * delta",
        "ex1.f2.T * coordinate_jacobian(1) * delta",
    ),
    (
        "T without the spin term ½ m2 h² θ̇²",
        "return translation + coupling + spin",
        "return translation + coupling",
    ),
    (
        "V with y2 = y1: the rod's sin θ term lost",
        "return sp.factor(V.coeff(ex1.y1)) * ex1.y1 + sp.expand(V - V.coeff(ex1.y1) * ex1.y1)",
        "return sp.factor(V.coeff(ex1.y1)) * ex1.y1",
    ),
]
