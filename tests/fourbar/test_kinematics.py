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
