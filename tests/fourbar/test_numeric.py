"""lib.fourbar.numeric: closure, inverse_dynamics and generalized_dynamics — bad input, the
closure on both branches against the reference's, shapes, the three methods' one torque,
statics, the power balance and the one-coordinate model.
"""

import doctest
import math

import numpy as np
import pytest

from lib import fourbar as fb
from lib.fourbar import numeric
from tests.fourbar.reference import (
    CASES,
    REL,
    SAMPLE,
    ref_closure,
    ref_energy,
    ref_newton,
    unpack,
)

RNG = np.random.default_rng(20260524)


def test_unknown_branch_and_method():
    lb = SAMPLE[0]
    with pytest.raises(ValueError, match=r"unknown branch 'up'.*'open', 'crossed'"):
        fb.closure(lb, 0.3, branch="up")
    with pytest.raises(ValueError, match=r"unknown branch.*'open', 'crossed'"):
        fb.inverse_dynamics(lb, 0.3, 0.0, 0.0, branch="elbow")
    with pytest.raises(ValueError, match="unknown method"):
        fb.inverse_dynamics(lb, 0.3, 0.0, 0.0, method="kane")
    with pytest.raises(ValueError, match="theta must be finite"):
        fb.closure(lb, [0.1, float("nan")])
    with pytest.raises(ValueError, match="theta_dot must be finite"):
        fb.inverse_dynamics(lb, 0.1, float("inf"), 0.0)
    with pytest.raises(ValueError, match="theta must be real"):
        fb.closure(lb, 0.1 + 1j)
    with pytest.raises(ValueError, match="theta_ddot must be a real number"):
        fb.inverse_dynamics(lb, 0.1, 0.0, "fast")
    with pytest.raises(TypeError, match="expected a FourBar"):
        fb.closure((1.0, 3.0, 2.5, 3.0), 0.1)


def test_cannot_close_says_which_condition_and_the_range():
    lb = fb.FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1)  # triple rocker: |θ| ≤ 1.55
    with pytest.raises(ValueError, match=r"cannot close at θ = 2\.5.*\|AC\| = 5\.2\d*.*outside "
                       r"\[\|h − b\|, h \+ b\] = \[0, 4\].*beyond h \+ b.*assembles for θ in "
                       r"\[-1\.55\d*, 1\.55\d*\]"):
        fb.closure(lb, 2.5)
    with pytest.raises(ValueError, match=r"θ = 2\.5, 3 \(indices \[1, 3\] of the array\)"):
        fb.inverse_dynamics(lb, [0.0, 2.5, 0.5, 3.0], 1.0, 0.0)
    short = fb.FourBar(1.0, 1.0, 5.0, 4.5, 1, 1, 1)  # |AC| = 3.5 at θ = 0 < |h − b| = 4
    with pytest.raises(ValueError, match=r"below \|h − b\|"):
        fb.closure(short, 0.0)
    fb.closure(short, math.pi)


def test_dead_point_raises_instead_of_huge_numbers():
    lb = fb.FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1)
    end = fb.grashof(lb).theta_range[0][1]
    phi, psi = fb.closure(lb, end)  # the position exists: coupler and rocker aligned
    assert abs(math.sin(end + phi - psi)) < 1e-6
    with pytest.raises(ValueError, match=r"dead point at θ = 1\.55\d*: the transmission angle is 0 "
                                         r"or π, sin\(θ \+ φ − ψ\)"):
        fb.inverse_dynamics(lb, end, 1.0, 0.0)
    with pytest.raises(ValueError, match=r"dead point.*indices \[2\]"):
        fb.inverse_dynamics(lb, [0.0, 0.5, end], 1.0, 0.0)
    change = fb.FourBar(1.0, 3.0, 2.0, 2.0, 1, 1, 1)  # change point: folds flat at θ = 0
    with pytest.raises(ValueError, match="dead point"):
        fb.inverse_dynamics(change, 0.0, 0.0, 0.0)


def test_closure_satisfies_the_loop_on_both_branches_over_the_whole_range():
    for lb, _ in CASES[:80]:
        for lo, hi in fb.grashof(lb).theta_range:
            theta = np.linspace(lo, hi, 301)
            for branch in fb.BRANCHES:
                phi, psi = fb.closure(lb, theta, branch)
                gap_x = (lb.a * np.cos(theta) + lb.h * np.cos(theta + phi) - lb.g
                         - lb.b * np.cos(psi))
                gap_y = lb.a * np.sin(theta) + lb.h * np.sin(theta + phi) - lb.b * np.sin(psi)
                scale = lb.a + lb.h + lb.b + lb.g
                assert np.max(np.hypot(gap_x, gap_y)) < 1e-12 * scale
                assert np.all(np.abs(phi) <= np.pi) and np.all(np.abs(psi) <= np.pi)


def test_branch_sign_and_agreement_with_the_reference_closure():
    for lb, thetas in CASES:
        for branch, sign in (("open", 1), ("crossed", -1)):
            phi, psi = fb.closure(lb, thetas, branch)
            assert np.all(sign * np.sin(psi - thetas - phi) > 0)
            ref_phi, ref_psi = ref_closure(lb, thetas, branch)
            assert np.allclose(np.angle(np.exp(1j * (phi - ref_phi))), 0, atol=1e-11)
            assert np.allclose(np.angle(np.exp(1j * (psi - ref_psi))), 0, atol=1e-11)


def test_shapes_scalars_and_broadcasting():
    lb = SAMPLE[0]
    r = fb.inverse_dynamics(lb, 0.3, 1.0, 2.0)
    assert isinstance(r["tau"], float) and isinstance(r["F_B"][1], float)
    assert set(r) == {"tau", "phi", "psi", "phi_dot", "psi_dot", "phi_ddot", "psi_ddot",
                      "F_O", "F_A", "F_B", "F_C"}
    theta = np.linspace(-1, 1, 6).reshape(2, 3)
    r2 = fb.inverse_dynamics(lb, theta, np.array([1.0, 2.0, 3.0]), 0.5)
    assert r2["tau"].shape == (2, 3) and r2["F_A"][0].shape == (2, 3)
    single = fb.inverse_dynamics(lb, theta[1, 2], 3.0, 0.5)
    assert single["tau"] == pytest.approx(r2["tau"][1, 2], rel=1e-13)
    big = np.linspace(-3, 3, 20001)  # more than one block
    r3 = fb.inverse_dynamics(lb, big, 1.5, -0.5)
    assert r3["tau"][12345] == pytest.approx(
        fb.inverse_dynamics(lb, big[12345], 1.5, -0.5)["tau"], rel=1e-13)


def test_euler_lagrange_newton_euler_and_constrained_lagrange_give_one_torque():
    for lb, thetas in CASES:
        thd, thdd = RNG.uniform(-5, 5, len(thetas)), RNG.uniform(-10, 10, len(thetas))
        for branch in fb.BRANCHES:
            taus = [fb.inverse_dynamics(lb, thetas, thd, thdd, branch, method=m)["tau"]
                    for m in fb.METHODS]
            scale = np.max(np.abs(taus[0])) + lb.G * (lb.m1 + lb.m2 + lb.m3) * lb.a
            for other in taus[1:]:
                assert np.max(np.abs(other - taus[0])) <= REL * scale, (lb, thetas)


def test_at_rest_the_ground_pins_carry_the_weight():
    for lb, thetas in CASES:
        for branch in fb.BRANCHES:
            r = fb.inverse_dynamics(lb, thetas, 0.0, 0.0, branch)
            weight = (lb.m1 + lb.m2 + lb.m3) * lb.G
            scale = max(weight, np.max(np.abs(unpack(r))))
            assert np.allclose(r["F_O"][1] + r["F_C"][1], weight, rtol=0, atol=REL * scale)
            assert np.allclose(r["F_O"][0] + r["F_C"][0], 0.0, rtol=0, atol=REL * scale)


def test_power_of_the_torque_is_the_rate_of_energy():
    step = 1e-4
    for lb, thetas in CASES[:80]:
        theta0, thd, thdd = thetas[0], RNG.uniform(-2, 2), RNG.uniform(-3, 3)
        for branch in fb.BRANCHES:
            energies = []
            for k in (-3, -2, -1, 1, 2, 3):
                time = k * step
                energies.append(ref_energy(lb, theta0 + thd * time + thdd * time**2 / 2,
                                           thd + thdd * time, branch))
            weights = np.array([-1, 9, -45, 45, -9, 1]) / (60 * step)
            rate = weights @ np.array(energies)
            tau = fb.inverse_dynamics(lb, theta0, thd, thdd, branch)["tau"]
            scale = abs(tau * thd) + abs(rate) + 1.0
            assert tau * thd == pytest.approx(rate, abs=1e-6 * scale), (lb, theta0, branch)


def test_inertias_matter_and_a_point_mass_model_is_the_zero_case():
    lb = SAMPLE[0]
    rod = fb.FourBar.uniform_rods(lb.a, lb.h, lb.b, lb.g, lb.m1, lb.m2, lb.m3)
    point = fb.FourBar(lb.a, lb.h, lb.b, lb.g, lb.m1, lb.m2, lb.m3)
    for method in fb.METHODS:
        t_rod = fb.inverse_dynamics(rod, 0.7, 2.0, 1.0, method=method)["tau"]
        t_point = fb.inverse_dynamics(point, 0.7, 2.0, 1.0, method=method)["tau"]
        assert abs(t_rod - t_point) > 1e-3
        ref, _ = ref_newton(rod, 0.7, 2.0, 1.0, "open")
        assert t_rod == pytest.approx(ref[8], rel=REL)


def test_generalized_dynamics_rebuilds_the_torque_and_M_prime_is_dM_dtheta():
    for lb, thetas in CASES[:60]:
        for branch in fb.BRANCHES:
            try:
                M, dM, dV = fb.generalized_dynamics(lb, thetas, branch)
            except ValueError:  # the crossed branch may be near a dead point at these states
                continue
            assert np.all(M > 0)
            for thd, thdd in ((0.0, 0.0), (1.7, 0.0), (-0.6, 2.3)):
                tau = fb.inverse_dynamics(lb, thetas, thd, thdd, branch)["tau"]
                scale = 1.0 + np.abs(tau).max()
                assert np.allclose(M * thdd + dM / 2 * thd**2 + dV, tau, rtol=0, atol=1e-9 * scale)
            eps = 1e-6
            ahead = fb.generalized_dynamics(lb, thetas + eps, branch)
            behind = fb.generalized_dynamics(lb, thetas - eps, branch)
            assert np.allclose((ahead[0] - behind[0]) / (2 * eps), dM, rtol=1e-5, atol=1e-5)
    with pytest.raises(ValueError, match="cannot close"):
        fb.generalized_dynamics(fb.FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1), 2.5)
    with pytest.raises(ValueError, match="unknown branch"):
        fb.generalized_dynamics(SAMPLE[0], 0.3, "upper")


def test_clear_caches_then_the_same_numbers():
    lb = SAMPLE[1]
    theta = np.linspace(-1.0, 1.0, 7)
    before = [fb.inverse_dynamics(lb, theta, 1.5, -0.5, method=m) for m in fb.METHODS]
    model = fb.generalized_dynamics(lb, theta)
    numeric.clear_caches()
    numeric.lambdify_all()
    after = [fb.inverse_dynamics(lb, theta, 1.5, -0.5, method=m) for m in fb.METHODS]
    for old, new in zip(before, after, strict=True):
        for key in old:
            assert np.array_equal(np.asarray(old[key]), np.asarray(new[key])), key
    for old, new in zip(model, fb.generalized_dynamics(lb, theta), strict=True):
        assert np.array_equal(old, new)


def test_the_drawing_formulas_are_the_linkage_s_points_and_the_forces_norms():
    """``positions`` (what a drawing of the linkage needs) against the pins written out here,
    from the closure's angles; ``pin_force_magnitudes`` against numpy's norm."""
    rng = np.random.default_rng(5)
    lb = fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    positions = numeric.formula("positions").lambdified()
    for branch in fb.BRANCHES:
        for theta in rng.uniform(-math.pi, math.pi, 20):
            phi, psi = (float(v) for v in fb.closure(lb, theta, branch))
            e = lambda angle: np.array([math.cos(angle), math.sin(angle)])  # noqa: E731
            A = lb.a * e(theta)
            B = A + lb.h * e(theta + phi)
            C = np.array([lb.g, 0.0])
            unit = [*e(theta), *e(theta + phi), *e(psi)]
            got = np.array(positions(unit, lb.values), dtype=float)
            wanted = np.concatenate([A, B, A / 2, (A + B) / 2, (C + B) / 2])
            assert np.allclose(got, wanted, rtol=0, atol=1e-12), (branch, theta)
    magnitudes = numeric.formula("pin_force_magnitudes").lambdified()
    forces = rng.normal(0, 10, 8)
    assert np.allclose(magnitudes(forces), np.hypot(forces[0::2], forces[1::2]), rtol=1e-15)


def test_docstring_examples():
    result = doctest.testmod(numeric, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0
