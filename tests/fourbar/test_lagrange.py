"""lib.fourbar.lagrange: the energies, the generalized inertia, the Euler–Lagrange torque and
the constrained Lagrange equations evaluated on the closure, against the independent
energies and Newton solution of tests/fourbar/reference.py.
"""

import doctest

import numpy as np
import pytest
import sympy as sp

from lib import fourbar as fb
from lib.fourbar import lagrange
from lib.symbols import fourbar as S
from lib.symbols import t
from tests.fourbar.reference import SAMPLE, plain_at, ref_energy, ref_newton


def test_kinetic_energy_generalized_inertia_and_the_closed_form_torque():
    lb = SAMPLE[0]
    T = fb.kinetic_energy()
    M = fb.generalized_inertia()
    tau = fb.euler_lagrange_torque()
    for theta in (0.3, 2.2, -1.9):
        T_value, _ = plain_at(T, lb, theta, 1.7, 0.0)
        M_value, _ = plain_at(M, lb, theta, 1.7, 0.0)
        assert float(T_value) == pytest.approx(float(M_value) * 1.7**2 / 2, rel=1e-12)
        assert float(T_value) == pytest.approx(
            ref_energy(lb, theta, 1.7, "open") - ref_energy(lb, theta, 0.0, "open"), rel=1e-12)
        tau_value, _ = plain_at(tau, lb, theta, 1.7, -0.6)
        assert float(tau_value) == pytest.approx(ref_newton(lb, theta, 1.7, -0.6, "open")[0][8],
                                                 rel=1e-10)
    # the in-ratios form has the named structure τ = M θ̈ + ½ M' θ̇² + V'
    tau_r = fb.euler_lagrange_torque(in_ratios=True)
    assert sp.simplify(tau_r.coeff(S.theta.diff(t, 2)) - fb.generalized_inertia(True)) == 0
    V_prime = tau_r.subs({S.theta.diff(t, 2): 0, S.theta.diff(t): 0})
    V = fb.potential_energy()
    total = V.diff(S.theta) + V.diff(S.phi) * fb.DPHI + V.diff(S.psi) * fb.DPSI
    assert sp.expand(V_prime - total) == 0
    assert sp.count_ops(tau) < 700  # a closed form that fits on a page


def test_kinetic_energy_equals_the_spatial_form_and_potential_the_heights():
    from lib import planar

    ne = fb.newton_euler_equations()
    spatial = sum(planar.kinetic_energy(link["inertia"], link["twist"]) for link in ne["links"])
    lb = SAMPLE[1]
    for theta in (0.4, 2.5):
        a_value, _ = plain_at(spatial, lb, theta, -1.1, 0.0)
        b_value, _ = plain_at(fb.kinetic_energy(), lb, theta, -1.1, 0.0)
        assert float(a_value) == pytest.approx(float(b_value), rel=1e-12)
        v_value, _ = plain_at(fb.potential_energy(), lb, theta, 0.0, 0.0)
        assert float(v_value) == pytest.approx(ref_energy(lb, theta, 0.0, "open"), rel=1e-12)


def test_constrained_lagrange_multipliers_are_the_force_at_B():
    cl = fb.constrained_lagrange_equations()
    eqs = sp.Matrix(cl["equations"])
    unknowns = [S.tau, *cl["multipliers"]]
    lb = SAMPLE[0]
    for theta, branch in ((0.5, "open"), (2.0, "crossed")):
        values, r = plain_at(eqs, lb, theta, 1.3, 0.8, branch)
        K = np.array(values.jacobian(unknowns), dtype=float)
        rest = np.array(values.subs(dict.fromkeys(unknowns, 0)), dtype=float).ravel()
        tau, lam1, lam2 = np.linalg.solve(K, -rest)
        assert tau == pytest.approx(r["tau"], rel=1e-10)
        assert (lam1, lam2) == pytest.approx((-r["F_B"][0], -r["F_B"][1]), rel=1e-10)


def test_docstring_examples():
    result = doctest.testmod(lagrange, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0
