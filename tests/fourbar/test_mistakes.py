"""Each transcribed mistake of the worked solution differs measurably from the right value, and
agrees with it exactly where the solution's form would (so the transcription is faithful)."""

import doctest
import math

import numpy as np
import pytest
import sympy as sp

from lib import fourbar as fb
from lib.fourbar import mistakes as fm
from lib.symbols import fourbar as S
from lib.symbols import t

CRANK_ROCKER = fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.3, 2.1, 1.7)  # point masses, as the seed
DRAG_LINK = fb.FourBar(2.0, 2.5, 3.0, 1.0, 0.8, 1.4, 2.2)  # a > g
STATES = [(0.4, 1.7, -0.8), (2.0, -1.1, 0.6), (-1.3, 2.4, 1.5), (-2.8, 0.9, -2.0)]


def wrap(x):
    return np.angle(np.exp(1j * np.asarray(x)))


# =========================================================================== (1) potential
def test_seed_potential_differs_by_its_rocker_term_only():
    lb = CRANK_ROCKER
    for theta, _, _ in STATES:
        wrong, right = fm.at_state([fm.seed_potential_energy(), fb.potential_energy()], lb, theta)
        psi = fb.closure(lb, theta)[1]
        expected = lb.m3 * lb.G * (lb.b / (2 * math.sin(psi)) - lb.b / 2 * math.sin(psi))
        assert wrong - right == pytest.approx(expected, rel=1e-12)
        assert abs(wrong - right) > 1e-3


def test_seed_potential_agrees_where_the_rocker_is_vertical():
    a, g, b, theta = 1.0, 3.0, 2.5, 0.5
    A, B = a * np.array([math.cos(theta), math.sin(theta)]), np.array([g, b])  # ψ = π/2
    lb = fb.FourBar(a, float(np.hypot(*(B - A))), b, g, 1.3, 2.1, 1.7)
    branch = next(br for br in fb.BRANCHES
                  if abs(fb.closure(lb, theta, br)[1] - math.pi / 2) < 1e-9)
    wrong, right = fm.at_state([fm.seed_potential_energy(), fb.potential_energy()], lb, theta,
                               branch=branch)
    assert wrong == pytest.approx(right, rel=1e-12)


# =========================================================================== (2) closure
def test_seed_closure_is_off_by_pi_where_its_arctangent_lands_in_the_wrong_half_plane():
    for lb in (CRANK_ROCKER, DRAG_LINK):
        theta = np.linspace(-3.1, 3.1, 125)
        theta = theta[np.abs(np.cos(theta) - lb.a / lb.g) > 1e-3]  # A2 = 0: division by zero
        phi, psi = fb.closure(lb, theta, "open")
        seed_phi, seed_psi = fm.seed_closure(lb, theta)
        A1 = lb.a * np.cos(theta) - lb.g  # sign of the solution's A1 (= 2b (a cos θ − g))
        A2 = lb.a - lb.g * np.cos(theta)  # sign of its A2 (= 2h (a − g cos θ))
        assert np.allclose(wrap(seed_psi - psi)[A1 < 0], 0, atol=1e-9)
        assert np.allclose(np.abs(wrap(seed_psi - psi)[A1 > 0]), np.pi, atol=1e-9)
        assert np.allclose(wrap(seed_phi - phi)[A2 < 0], 0, atol=1e-9)
        assert np.allclose(np.abs(wrap(seed_phi - phi)[A2 > 0]), np.pi, atol=1e-9)
        assert np.any(A2 > 0)
    assert np.any(DRAG_LINK.a * np.cos(theta) > DRAG_LINK.g)  # ψ wrong too when a > g


def test_seed_closure_on_a_crank_rocker_is_right_only_for_small_crank_angles():
    lb = CRANK_ROCKER
    edge = math.acos(lb.a / lb.g)
    theta = np.array([0.0, 0.9 * edge, 1.1 * edge, 2.0, math.pi - 0.1])
    seed_phi, _ = fm.seed_closure(lb, theta)
    phi, _ = fb.closure(lb, theta)
    assert list(np.abs(wrap(seed_phi - phi)) < 1e-9) == [True, True, False, False, False]


# =========================================================================== (3) ratios
def ratio_values(lb, theta, exprs, branch="open"):
    return fm.at_state(exprs, lb, theta, branch=branch)


def test_seed_D1_is_wrong_and_D2_right():
    D1, D2 = fm.seed_velocity_ratios()
    dphi, dpsi = fb.velocity_ratios()
    for lb in (CRANK_ROCKER, DRAG_LINK):
        for theta, _, _ in STATES:
            for branch in fb.BRANCHES:
                d1, d2, right_dphi, right_dpsi = ratio_values(lb, theta, [D1, D2, dphi, dpsi],
                                                              branch)
                assert d2 == pytest.approx(right_dphi, rel=1e-12)
                phi = fb.closure(lb, theta, branch)[0]
                assert d1 == pytest.approx(right_dpsi * math.sin(theta) / math.sin(phi),
                                           rel=1e-12)
                assert abs(d1 - right_dpsi) > 1e-3


def test_seed_D1_agrees_where_sin_theta_equals_sin_phi():
    lb = CRANK_ROCKER

    def gap(theta):
        return math.sin(theta) - math.sin(fb.closure(lb, theta)[0])

    grid = np.linspace(-3.0, 3.0, 601)
    values = [gap(x) for x in grid]
    k = next(i for i in range(600) if values[i] * values[i + 1] < 0)
    lo, hi = grid[k], grid[k + 1]
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if gap(lo) * gap(mid) > 0 else (lo, mid)
    D1, _ = fm.seed_velocity_ratios()
    d1, right = ratio_values(lb, lo, [D1, fb.velocity_ratios()[1]])
    assert d1 == pytest.approx(right, rel=1e-9)


def test_seed_implicit_ratios_are_right():
    psip, phip = fm.seed_implicit_ratios()
    dphi, dpsi = fb.velocity_ratios()
    for theta, _, _ in STATES:
        for branch in fb.BRANCHES:
            values = ratio_values(CRANK_ROCKER, theta, [psip, phip, dpsi, dphi], branch)
            assert values[0] == pytest.approx(values[2], rel=1e-11)
            assert values[1] == pytest.approx(values[3], rel=1e-11)


# =========================================================================== (4) M and τ
def test_seed_inertia_is_half_the_generalized_inertia():
    lb = CRANK_ROCKER  # I_i = 0, the seed's model
    for theta, _, _ in STATES:
        half, seed, right = fm.at_state(
            [fm.seed_generalized_inertia(seed_ratios=False), fm.seed_generalized_inertia(),
             fb.generalized_inertia()], lb, theta)
        assert half == pytest.approx(right / 2, rel=1e-12)
        assert abs(seed - right / 2) > 1e-3  # and D1 spoils the rocker's share


def test_seed_torque_is_wrong_and_right_once_its_three_mistakes_are_fixed():
    lb = CRANK_ROCKER
    psip, phip = fm.seed_implicit_ratios()
    M = 2 * fm.seed_generalized_inertia(seed_ratios=False)  # M = 2T/θ̇², right ratios
    V = fb.potential_energy()  # (b/2) sin ψ

    def along(f):
        return f.diff(S.theta) + f.diff(S.phi) * phip + f.diff(S.psi) * psip

    thd, thdd = S.theta.diff(t), S.theta.diff(t, 2)
    fixed = M * thdd + along(M) / 2 * thd**2 + along(V)  # the seed's own template
    for state in STATES:
        seed, repaired = fm.at_state([fm.seed_torque(), fixed], lb, *state)
        right = fb.inverse_dynamics(lb, *state)["tau"]
        assert repaired == pytest.approx(right, rel=1e-10)
        assert abs(seed - right) > 0.1


def test_seed_printed_torque_drops_the_chain_rule():
    lb = CRANK_ROCKER
    for state in STATES:
        printed, explicit, session = fm.at_state(
            [fm.seed_printed_torque(), fm.seed_explicit_torque(), fm.seed_torque()], lb, *state)
        assert printed == pytest.approx(explicit, rel=1e-10)
        assert abs(printed - session) > 0.1
        assert abs(printed - fb.inverse_dynamics(lb, *state)["tau"]) > 0.1
    printed = fm.seed_printed_torque()
    assert sp.expand(printed).coeff(S.m3).subs(
        {S.theta.diff(t, 2): 0, S.theta.diff(t): 0}) == 0  # no weight of the rocker at all


# =========================================================================== (5) Newton–Euler
def right_unknowns(lb, state):
    r = fb.inverse_dynamics(lb, *state)
    return np.array([*r["F_O"], *r["F_A"], *r["F_B"], *r["F_C"], r["tau"]])


def test_newton_euler_variant_without_mistakes_is_the_book_and_with_all_is_the_seed():
    for lb in (CRANK_ROCKER, fb.FourBar.uniform_rods(1.0, 3.0, 2.5, 3.0, 1.3, 2.1, 1.7)):
        for state in STATES:
            _, _, x = fm.newton_euler_variant(lb, *state)
            right = right_unknowns(lb, state)
            assert np.allclose(x, right, rtol=0, atol=1e-10 * np.max(np.abs(right)))
    for state in STATES:
        A, b, x = fm.newton_euler_variant(CRANK_ROCKER, *state, mistakes=list(fm.NE_MISTAKES))
        A_seed, b_seed, x_seed = fm.seed_newton_euler_system(CRANK_ROCKER, *state)
        assert np.allclose(A, A_seed, rtol=0, atol=1e-13)
        assert np.allclose(b, b_seed, rtol=0, atol=1e-12)
        assert abs(x_seed[8] - right_unknowns(CRANK_ROCKER, state)[8]) > 0.1


@pytest.mark.parametrize("mistake", sorted(fm.NE_MISTAKES))
def test_each_newton_euler_mistake_changes_the_answer(mistake):
    for state in STATES:
        _, _, x = fm.newton_euler_variant(CRANK_ROCKER, *state, mistakes=[mistake])
        right = right_unknowns(CRANK_ROCKER, state)
        assert np.max(np.abs(x - right)) > 1e-3 * np.max(np.abs(right)), state
        assert abs(x[8] - right[8]) > 1e-3  # the torque too


def test_motion_mistakes_vanish_at_rest_and_the_static_ones_do_not():
    for theta in (0.4, 2.0, -1.3):
        right = right_unknowns(CRANK_ROCKER, (theta, 0.0, 0.0))
        for mistake in fm.NE_MISTAKES:
            _, _, x = fm.newton_euler_variant(CRANK_ROCKER, theta, 0.0, 0.0, mistakes=[mistake])
            agree = np.allclose(x, right, rtol=0, atol=1e-10 * np.max(np.abs(right)))
            moving = mistake in ("coupler_acceleration", "rocker_twist", "inertia_dot_corner")
            assert agree == moving, mistake


def test_seed_coupler_twist_velocity_is_right():
    """The seed's v = (a φ̇ sin θ, −a φ̇ cos θ) is the twist's linear part (one of RIGHT)."""
    v = fb.newton_euler_equations()["links"][1]["twist"]
    phid = S.phi.diff(t)
    assert sp.simplify(v[0] - S.a * phid * sp.sin(S.theta)) == 0
    assert sp.simplify(v[1] + S.a * phid * sp.cos(S.theta)) == 0
    assert len(fm.RIGHT) >= 5


def test_unknown_mistake_is_rejected():
    with pytest.raises(ValueError, match="unknown mistakes"):
        fm.newton_euler_variant(CRANK_ROCKER, 0.4, 0.0, 0.0, mistakes=["typo"])


def test_docstring_examples():
    result = doctest.testmod(fm, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0
