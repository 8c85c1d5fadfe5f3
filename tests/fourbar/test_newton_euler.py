"""lib.fourbar.newton_euler: the torque and the pin forces against the independent Newton
solution of tests/fourbar/reference.py, and the 9×9 system's documented structure.
"""

import doctest

import numpy as np
import sympy as sp

from lib import fourbar as fb
from lib.fourbar import newton_euler
from lib.symbols import fourbar as S
from tests.fourbar.reference import CASES, REL, plain_at, ref_newton, unpack

RNG = np.random.default_rng(20260523)


def test_torque_and_pin_forces_match_the_independent_newton_solution():
    worst = 0.0
    for lb, thetas in CASES:
        thd, thdd = RNG.uniform(-5, 5, len(thetas)), RNG.uniform(-10, 10, len(thetas))
        for branch in fb.BRANCHES:
            r = fb.inverse_dynamics(lb, thetas, thd, thdd, branch)
            got = np.array([*r["F_O"], *r["F_A"], *r["F_B"], *r["F_C"], r["tau"]])
            for k in range(len(thetas)):
                ref, kin = ref_newton(lb, thetas[k], thd[k], thdd[k], branch)
                scale = np.max(np.abs(ref))
                worst = max(worst, np.max(np.abs(got[:, k] - ref)) / scale)
                for name, value, expected in zip(
                        ("phi", "psi", "phi_dot", "psi_dot", "phi_ddot", "psi_ddot"),
                        (r[n][k] for n in ("phi", "psi", "phi_dot", "psi_dot", "phi_ddot",
                                           "psi_ddot")), kin, strict=True):
                    wrap = name in ("phi", "psi")
                    diff = np.angle(np.exp(1j * (value - expected))) if wrap else value - expected
                    assert abs(diff) <= REL * max(1.0, abs(expected)), (name, lb, thetas[k])
    assert worst <= REL, worst


def test_newton_euler_system_is_satisfied_and_has_the_documented_structure():
    ne = fb.newton_euler_equations()
    assert ne["A"].shape == (9, 9) and ne["b"].shape == (9, 1)
    assert list(ne["unknowns"]) == [S.F_Ox, S.F_Oy, S.F_Ax, S.F_Ay, S.F_Bx, S.F_By,
                                    S.F_Cx, S.F_Cy, S.tau]
    assert [link["name"] for link in ne["links"]] == ["crank OA", "coupler AB", "rocker CB"]
    # action and reaction: the A columns of a pin are opposite on the two links it joins
    A = sp.Matrix(ne["A"])
    assert A[0:2, 2:4] == -A[3:5, 2:4] and A[3:5, 4:6] == -A[6:8, 4:6]
    for lb, thetas in CASES[:3]:
        for theta in thetas:
            A_value, r = plain_at(A, lb, theta, 1.2, 0.4)
            b_value, _ = plain_at(ne["b"], lb, theta, 1.2, 0.4)
            x = unpack(r)
            residual = np.array(A_value, dtype=float) @ x - np.array(b_value, dtype=float).ravel()
            assert np.max(np.abs(residual)) < 1e-9 * np.max(np.abs(x))


def test_docstring_examples():
    result = doctest.testmod(newton_euler, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0


def test_inertia_rate_is_the_time_derivative_of_the_spatial_inertia():
    # Ṁ_i from planar.spatial_inertia_dot against differentiating M_i directly, and the rigid-body
    # identity Ṁ V = −ad_Vᵀ M V that momentum_rate uses
    from lib import planar
    from lib.symbols import t

    for link in fb.newton_euler_equations()["links"]:
        M, M_dot = sp.Matrix(link["inertia"]), sp.Matrix(link["inertia_dot"])
        assert sp.simplify(M.diff(t) - M_dot) == sp.zeros(3, 3)
        V = sp.Matrix(link["twist"])
        rate = sp.Matrix(link["momentum_rate"])
        assert sp.simplify(M * sp.Matrix(link["twist_rate"]) + M_dot * V - rate) == sp.zeros(3, 1)
        assert sp.simplify(-planar.ad(V).T * M * V - M_dot * V) == sp.zeros(3, 1)


def test_pin_matrix_with_symbolic_points_is_the_wrench_pattern():
    # each force f at p enters as (f_x, f_y, p_x f_y − p_y f_x), written out by hand here
    X = sp.symbols("O_x O_y A_x A_y B_x B_y C_x C_y")
    P = {"O": sp.Matrix(X[0:2]), "A": sp.Matrix(X[2:4]), "B2": sp.Matrix(X[4:6]),
         "B3": sp.Matrix(X[4:6]), "C": sp.Matrix(X[6:8])}
    A = newton_euler.pin_matrix(P)
    x = sp.Matrix(newton_euler.PIN_UNKNOWNS)
    F = {k: sp.Matrix([x[2 * n], x[2 * n + 1]]) for n, k in enumerate("OABC")}

    def rows(f, p):
        return sp.Matrix([f[0], f[1], p[0] * f[1] - p[1] * f[0]])

    expected = sp.Matrix.vstack(
        rows(F["O"], P["O"]) - rows(F["A"], P["A"]) + sp.Matrix([0, 0, x[8]]),
        rows(F["A"], P["A"]) - rows(F["B"], P["B2"]),
        rows(F["B"], P["B3"]) + rows(F["C"], P["C"]))
    assert sp.expand(A * x - expected) == sp.zeros(9, 1)
    lib_points = newton_euler.pin_matrix(fb.kinematics.points())
    assert lib_points == sp.Matrix(fb.newton_euler_equations()["A"])
