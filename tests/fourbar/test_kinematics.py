"""lib.fourbar.kinematics: the velocity and acceleration ratios against finite differences of
the closure and against the differentiated loop, and the reference's own rates checked.
"""

import doctest

import numpy as np
import pytest
import sympy as sp

from lib import fourbar as fb
from lib.fourbar import kinematics
from lib.symbols import fourbar as S
from tests.fourbar.reference import CASES, ref_closure, ref_rates

RNG = np.random.default_rng(20260522)


def test_velocity_and_acceleration_ratios_match_finite_differences_of_the_closure():
    step = 1e-4
    for lb, thetas in CASES[:60]:
        for branch in fb.BRANCHES:
            for theta in thetas:
                grid = theta + step * np.arange(-3, 4)
                phi, psi = (np.unwrap(x) for x in fb.closure(lb, grid, branch))
                r = fb.inverse_dynamics(lb, theta, 1.0, 0.0, branch)  # rates are the ratios
                for f, d1, d2 in ((phi, r["phi_dot"], r["phi_ddot"]),
                                  (psi, r["psi_dot"], r["psi_ddot"])):
                    fd1 = (f[6] - 9 * f[5] + 45 * f[4] - 45 * f[2] + 9 * f[1] - f[0]) / (60 * step)
                    fd2 = (2 * f[6] - 27 * f[5] + 270 * f[4] - 490 * f[3] + 270 * f[2]
                           - 27 * f[1] + 2 * f[0]) / (180 * step**2)
                    assert d1 == pytest.approx(fd1, rel=1e-6, abs=1e-6)
                    assert d2 == pytest.approx(fd2, rel=1e-4, abs=1e-4)


def test_reference_rates_match_finite_differences_of_reference_positions():
    """The reference's own kinematics, checked so that it can serve at 1e-9."""
    step = 1e-4
    for lb, thetas in CASES[:20]:
        theta0, thd, thdd = thetas[0], RNG.uniform(-3, 3), RNG.uniform(-3, 3)
        times = step * np.arange(-2, 3)
        traj = theta0 + thd * times + thdd * times**2 / 2
        phi, psi = (np.unwrap(x) for x in ref_closure(lb, traj, "open"))
        phd, psd, phdd, psdd = ref_rates(lb, theta0, phi[2], psi[2], thd, thdd)
        for f, d1, d2 in ((phi, phd, phdd), (psi, psd, psdd)):
            fd1 = (-f[4] + 8 * f[3] - 8 * f[1] + f[0]) / (12 * step)
            fd2 = (-f[4] + 16 * f[3] - 30 * f[2] + 16 * f[1] - f[0]) / (12 * step**2)
            assert d1 == pytest.approx(fd1, rel=1e-7, abs=1e-7)
            assert d2 == pytest.approx(fd2, rel=1e-4, abs=1e-4)


def test_symbolic_ratios_solve_the_differentiated_loop():
    Phi = fb.loop_closure()
    dphi, dpsi = fb.velocity_ratios()
    ddphi, ddpsi = fb.acceleration_ratios(in_ratios=False)
    first = Phi.diff(S.theta) + Phi.diff(S.phi) * dphi + Phi.diff(S.psi) * dpsi
    lb, thetas = CASES[0]
    for theta in thetas:
        phi, psi = fb.closure(lb, theta)
        values = {**lb.substitutions(), S.theta: theta, S.phi: phi, S.psi: psi}
        assert float(sp.Matrix(first).subs(values).norm()) < 1e-12
        r = fb.inverse_dynamics(lb, theta, 1.0, 0.0)
        assert float(ddphi.subs(values)) == pytest.approx(r["phi_ddot"], rel=1e-10)
        assert float(ddpsi.subs(values)) == pytest.approx(r["psi_ddot"], rel=1e-10)


def test_docstring_examples():
    result = doctest.testmod(kinematics, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0


def _wrap(x):
    return np.angle(np.exp(1j * np.asarray(x, dtype=float)))


def test_the_closure_solved_for_psi_and_phi_gives_both_branches():
    # A cos x + B sin x = C solved with atan2 − σ arccos, against lib's circle intersection
    solved = kinematics.closure_solution()
    args = [S.theta, kinematics.SIGMA, *fb.PARAMETERS[:4]]
    for lb, thetas in CASES[:80]:
        for branch, sigma in (("open", 1.0), ("crossed", -1.0)):
            phi, psi = fb.closure(lb, thetas, branch)
            for name, angle in (("psi", psi), ("phi", phi)):
                parts = solved[name]
                f = sp.lambdify(args, [parts["solution"], parts["A"], parts["B"], parts["C"]])
                x, A, B, C = (np.asarray(v, dtype=float) + 0 * thetas
                              for v in f(thetas, sigma, *lb.values[:4]))
                np.testing.assert_allclose(_wrap(x - angle), 0, atol=1e-7)
                scale = np.abs(A) + np.abs(B) + np.abs(C)
                np.testing.assert_allclose((A * np.cos(angle) + B * np.sin(angle) - C) / scale,
                                           0, atol=1e-12)


def test_the_transmission_angle_is_the_angle_between_coupler_and_rocker():
    for lb, thetas in CASES:
        for branch in fb.BRANCHES:
            phi, psi = fb.closure(lb, thetas, branch)
            A = lb.a * np.stack([np.cos(thetas), np.sin(thetas)])
            B = A + lb.h * np.stack([np.cos(thetas + phi), np.sin(thetas + phi)])
            BA, BC = A - B, np.array([[lb.g], [0.0]]) - B
            cross = BA[0] * BC[1] - BA[1] * BC[0]
            reference = np.arctan2(np.abs(cross), (BA * BC).sum(axis=0))  # in [0, π]
            mu = fb.transmission_angle_at(lb, thetas)
            np.testing.assert_allclose(mu, reference, atol=1e-9)
            np.testing.assert_allclose(np.sin(mu), np.abs(np.sin(thetas + phi - psi)),
                                       atol=1e-9)


def test_the_running_example_never_reaches_a_dead_point():
    lb = fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    mu = fb.transmission_angle_at(lb, np.linspace(-np.pi, np.pi, 20001))
    assert np.degrees(mu.min()) == pytest.approx(41.409622, abs=1e-5)  # at θ = 0, |AC| = g − a
    assert np.degrees(mu.max()) == pytest.approx(92.865984, abs=1e-5)  # at θ = π, |AC| = g + a
    with pytest.raises(ValueError, match="cannot close"):
        fb.transmission_angle_at(fb.FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1), np.pi)
