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
from tests.fourbar.reference import (
    CASES,
    SAMPLE,
    Je,
    plain_at,
    ref_closure,
    ref_energy,
    ref_newton,
    ref_rates,
)

RNG = np.random.default_rng(20260602)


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


# ------------------------------------------------------------------ the named steps, link by link
RANDOM = [(lb, theta) for lb, thetas in CASES[:40] for theta in thetas[:1]]


def _ref_link_energies(lb, theta, thd, branch="open"):
    """T1, T2, T3 from the reference closure and rates (no lib derivation)."""
    phi, psi = ref_closure(lb, theta, branch)
    phd, psd, _, _ = ref_rates(lb, theta, phi, psi, thd, 0.0)
    w2 = thd + phd
    v = [lb.a / 2 * thd * Je(theta), lb.a * thd * Je(theta) + lb.h / 2 * w2 * Je(theta + phi),
         lb.b / 2 * psd * Je(psi)]
    return [m * u @ u / 2 + I * w**2 / 2 for m, I, w, u in
            zip((lb.m1, lb.m2, lb.m3), (lb.I1, lb.I2, lb.I3), (thd, w2, psd), v, strict=True)]


def test_link_energies_and_inertia_terms_match_the_reference_at_random_states():
    T_i = fb.lagrange.link_kinetic_energies()
    M_i = fb.lagrange.generalized_inertia_terms(in_ratios=False)
    assert sp.simplify(sum(T_i) - fb.kinetic_energy()) == 0
    assert sp.simplify(sum(fb.lagrange.generalized_inertia_terms())
                       - fb.generalized_inertia(in_ratios=True)) == 0
    for lb, theta in RANDOM:
        rate = RNG.uniform(-4, 4)
        ref = _ref_link_energies(lb, theta, rate)
        for k in range(3):
            T_value, _ = plain_at(T_i[k], lb, theta, rate, 0.0)
            M_value, _ = plain_at(M_i[k], lb, theta, 0.0, 0.0)
            scale = max(1.0, abs(ref[k]))
            assert abs(float(T_value) - ref[k]) < 1e-10 * scale
            assert abs(float(M_value) * rate**2 / 2 - ref[k]) < 1e-10 * scale


def test_half_inertia_derivative_and_gravity_torque_match_the_newton_reference():
    # ½M' θ̇² is the torque of steady motion minus the torque at rest, V' the torque at rest:
    # both from the independent Newton solution, at random linkages and states
    half_M_prime = sum(fb.lagrange.half_inertia_derivative_terms(in_ratios=False))
    V_prime = fb.lagrange.gravity_torque(in_ratios=False)
    assert fb.lagrange.half_inertia_derivative_terms()[0] == 0  # the crank's M1 is constant
    for lb, theta in RANDOM:
        rate = RNG.uniform(0.5, 4)
        moving = ref_newton(lb, theta, rate, 0.0, "open")[0][8]
        still = ref_newton(lb, theta, 0.0, 0.0, "open")[0][8]
        half_value, _ = plain_at(half_M_prime, lb, theta, 0.0, 0.0)
        V_value, _ = plain_at(V_prime, lb, theta, 0.0, 0.0)
        scale = max(1.0, abs(moving), abs(still))
        assert abs(float(half_value) * rate**2 - (moving - still)) < 1e-10 * scale
        assert abs(float(V_value) - still) < 1e-10 * scale


def test_each_link_share_of_M_prime_is_the_derivative_of_its_share_of_M():
    # central differences of the reference's 2 T_i / θ̇² along the closure
    M_prime = fb.lagrange.half_inertia_derivative_terms(in_ratios=False)
    for lb, theta in RANDOM[:12]:
        step = 1e-5
        ahead, behind = (np.array(_ref_link_energies(lb, theta + s, 1.0)) * 2
                         for s in (step, -step))
        differences = (ahead - behind) / (2 * step)
        for k in range(3):
            value, _ = plain_at(2 * M_prime[k], lb, theta, 0.0, 0.0)
            assert abs(float(value) - differences[k]) < 1e-6 * max(1.0, abs(differences[k]))
