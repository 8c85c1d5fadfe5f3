"""lib.fourbar against independent computations.

The reference here never calls lib.fourbar's derivation: its closure solves the Freudenstein
form A cos ψ + B sin ψ = C with atan2, its velocities and accelerations solve the differentiated
loop equations as 2×2 linear systems (checked against finite differences of positions), and its
forces come from Newton's second law and the moment equation about each link's centre of mass,
written out in coordinates and solved as a 9×9 system by numpy. Random linkages of every
Grashof class, random masses and inertias (zero included), both branches.
"""

import doctest
import math

import numpy as np
import pytest
import sympy as sp

from lib import fourbar as fb
from lib.symbols import fourbar as S
from lib.symbols import t, to_plain

RNG = np.random.default_rng(20260521)
REL = 1e-9


# =========================================================================== reference
def e(x):
    return np.array([np.cos(x), np.sin(x)])


def Je(x):
    return np.array([-np.sin(x), np.cos(x)])


def cross(p, q):
    return p[0] * q[1] - p[1] * q[0]


def ref_closure(lb, theta, branch):
    """ψ from A cos ψ + B sin ψ = C (|B − A|² = h²), then φ from B − A."""
    A1 = 2 * lb.a * lb.b * np.cos(theta) - 2 * lb.g * lb.b
    B1 = 2 * lb.a * lb.b * np.sin(theta)
    C1 = lb.a**2 + lb.b**2 + lb.g**2 - lb.h**2 - 2 * lb.a * lb.g * np.cos(theta)
    spread = np.arccos(np.clip(C1 / np.hypot(A1, B1), -1.0, 1.0))
    psi = np.arctan2(B1, A1) + (-spread if branch == "open" else spread)
    B = np.array([lb.g + lb.b * np.cos(psi), lb.b * np.sin(psi)])
    A = lb.a * e(theta)
    phi = np.arctan2(B[1] - A[1], B[0] - A[0]) - theta
    return np.angle(np.exp(1j * phi)), np.angle(np.exp(1j * psi))


def ref_rates(lb, theta, phi, psi, thd, thdd):
    """φ̇, ψ̇ from h ω2 J e2 − b ψ̇ J e3 = −a θ̇ J e1; φ̈, ψ̈ from the loop's second derivative."""
    t2 = theta + phi
    matrix = np.array([[lb.h * Je(t2)[0], -lb.b * Je(psi)[0]],
                       [lb.h * Je(t2)[1], -lb.b * Je(psi)[1]]])
    w2, psid = np.linalg.solve(matrix, -lb.a * thd * Je(theta))
    quadratic = -lb.a * thd**2 * e(theta) - lb.h * w2**2 * e(t2) + lb.b * psid**2 * e(psi)
    w2d, psidd = np.linalg.solve(matrix, -lb.a * thdd * Je(theta) - quadratic)
    return w2 - thd, psid, w2d - thdd, psidd


def ref_newton(lb, theta, thd, thdd, branch):
    """(F_O, F_A, F_B, F_C, τ) from F = m a_c and I α = Σ (p − c) × f per link."""
    phi, psi = ref_closure(lb, theta, branch)
    phd, psd, phdd, psdd = ref_rates(lb, theta, phi, psi, thd, thdd)
    t2, w2, w2d = theta + phi, thd + phd, thdd + phdd
    O, C, A = np.zeros(2), np.array([lb.g, 0.0]), lb.a * e(theta)
    B = A + lb.h * e(t2)
    A_acc = lb.a * (thdd * Je(theta) - thd**2 * e(theta))
    centres = [A / 2, A + lb.h / 2 * e(t2), C + lb.b / 2 * e(psi)]
    accs = [A_acc / 2, A_acc + lb.h / 2 * (w2d * Je(t2) - w2**2 * e(t2)),
            lb.b / 2 * (psdd * Je(psi) - psd**2 * e(psi))]
    alphas = [thdd, w2d, psdd]
    masses, inertias = (lb.m1, lb.m2, lb.m3), (lb.I1, lb.I2, lb.I3)
    # per link: the pins (column block, point, sign) acting on it
    pins = [[(0, O, 1), (1, A, -1)], [(1, A, 1), (2, B, -1)], [(2, B, 1), (3, C, 1)]]
    matrix, rhs = np.zeros((9, 9)), np.zeros(9)
    for i in range(3):
        rows = slice(3 * i, 3 * i + 3)
        for k, p, sign in pins[i]:
            r = p - centres[i]
            matrix[rows, 2 * k:2 * k + 2] = sign * np.array([[1, 0], [0, 1], [-r[1], r[0]]])
        rhs[rows] = [masses[i] * accs[i][0], masses[i] * accs[i][1] + masses[i] * lb.G,
                     inertias[i] * alphas[i]]
    matrix[2, 8] = 1.0  # τ on link 1
    return np.linalg.solve(matrix, rhs), (phi, psi, phd, psd, phdd, psdd)


def ref_energy(lb, theta, thd, branch):
    phi, psi = ref_closure(lb, theta, branch)
    phd, psd, _, _ = ref_rates(lb, theta, phi, psi, thd, 0.0)
    t2, w2 = theta + phi, thd + phd
    A_vel = lb.a * thd * Je(theta)
    vels = [A_vel / 2, A_vel + lb.h / 2 * w2 * Je(t2), lb.b / 2 * psd * Je(psi)]
    heights = [lb.a / 2 * np.sin(theta), lb.a * np.sin(theta) + lb.h / 2 * np.sin(t2),
               lb.b / 2 * np.sin(psi)]
    masses, inertias, omegas = (lb.m1, lb.m2, lb.m3), (lb.I1, lb.I2, lb.I3), (thd, w2, psd)
    return sum(m * v @ v / 2 + I * w**2 / 2 + m * lb.G * y
               for m, I, w, v, y in zip(masses, inertias, omegas, vels, heights, strict=True))


def random_linkage():
    """A random linkage that assembles somewhere, with masses and inertias (zero sometimes)."""
    while True:
        a, h, b, g = RNG.uniform(0.3, 3.0, 4)
        masses = RNG.uniform(0.1, 5.0, 3)
        inertias = RNG.uniform(0.0, 2.0, 3) * (RNG.random(3) < 0.7)
        try:
            return fb.FourBar(a, h, b, g, *masses, *inertias, G=RNG.uniform(0.0, 15.0))
        except ValueError:
            continue


def sample_states(lb, n, margin=0.1):
    """n crank angles inside the assembly range, away from the toggles (|sin| ≥ margin)."""
    ranges = fb.grashof(lb).theta_range
    out = []
    for _ in range(200 * n):
        lo, hi = ranges[RNG.integers(len(ranges))]
        theta = RNG.uniform(lo, hi)
        phi, psi = ref_closure(lb, theta, "open")
        if abs(math.sin(theta + phi - psi)) >= margin:
            out.append(theta)
        if len(out) == n:
            break
    return np.array(out)


def linkages_with_states(count, per):
    found = []
    while len(found) < count:
        lb = random_linkage()
        thetas = sample_states(lb, per)
        if len(thetas) == per:
            found.append((lb, thetas))
    return found


CASES = linkages_with_states(220, 3)
SAMPLE = [fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5, 0.1, 0.3, 0.2),
          fb.FourBar.uniform_rods(2.0, 2.5, 3.0, 1.0, 0.7, 1.1, 2.3)]  # crank-rocker, drag link


def unpack(r):
    return np.array([*r["F_O"], *r["F_A"], *r["F_B"], *r["F_C"], r["tau"]])


# =========================================================================== cheap checks first
def test_bad_parameters_name_the_parameter_and_value():
    good = dict(a=1.0, h=3.0, b=2.5, g=3.0, m1=1.0, m2=2.0, m3=1.5)
    for name in ("a", "h", "b", "g", "m1", "m2", "m3"):
        for value in (0.0, -1.0, float("nan"), float("inf")):
            with pytest.raises(ValueError, match=rf"^{name} .*must be a finite number > 0, got"):
                fb.FourBar(**{**good, name: value})
    for name in ("I1", "I2", "I3"):
        for value in (-0.1, float("nan"), float("inf")):
            with pytest.raises(ValueError, match=rf"^{name} must be a finite number >= 0"):
                fb.FourBar(**{**good, name: value})
        fb.FourBar(**{**good, name: 0.0})
    with pytest.raises(ValueError, match=r"G .*finite"):
        fb.FourBar(**good, G=float("nan"))
    with pytest.raises(ValueError, match=r"a .*got 'x'"):
        fb.FourBar(**{**good, "a": "x"})
    with pytest.raises(ValueError, match="cannot be assembled at any crank angle"):
        fb.FourBar(1.0, 1.0, 1.0, 5.0, 1, 1, 1)


def test_frozen_and_uniform_rods():
    lb = fb.FourBar.uniform_rods(1.2, 3.0, 2.4, 3.0, 1.0, 2.0, 1.5)
    assert (lb.I1, lb.I2, lb.I3) == pytest.approx((1.2**2 / 12, 2 * 9 / 12, 1.5 * 2.4**2 / 12))
    with pytest.raises(AttributeError):
        lb.a = 2.0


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


def test_toggle_raises_instead_of_huge_numbers():
    lb = fb.FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1)
    end = fb.grashof(lb).theta_range[0][1]
    phi, psi = fb.closure(lb, end)  # the position exists: coupler and rocker aligned
    assert abs(math.sin(end + phi - psi)) < 1e-6
    with pytest.raises(ValueError, match=r"toggle position at θ = 1\.55.*sin\(θ \+ φ − ψ\)"):
        fb.inverse_dynamics(lb, end, 1.0, 0.0)
    with pytest.raises(ValueError, match=r"toggle.*indices \[2\]"):
        fb.inverse_dynamics(lb, [0.0, 0.5, end], 1.0, 0.0)
    change = fb.FourBar(1.0, 3.0, 2.0, 2.0, 1, 1, 1)  # change point: folds flat at θ = 0
    with pytest.raises(ValueError, match="toggle"):
        fb.inverse_dynamics(change, 0.0, 0.0, 0.0)


def test_grashof_labels_of_known_linkages():
    cases = [((1.0, 3.0, 2.5, 3.0), "crank-rocker", True),
             ((2.0, 2.5, 3.0, 1.0), "double-crank", True),
             ((2.5, 1.0, 3.0, 2.8), "double-rocker", False),
             ((2.0, 3.0, 1.0, 2.5), "rocker-crank", False),
             ((1.0, 2.0, 2.0, 1.0), "change-point", True),
             ((2.0, 2.0, 2.0, 3.5), "non-Grashof (triple rocker)", False)]
    for lengths, label, full in cases:
        result = fb.grashof(fb.FourBar(*lengths, 1, 1, 1))
        assert result.label == label, (lengths, result)
        assert result.full_revolution == full, (lengths, result)


def test_assembly_range_ends_are_where_AC_is_h_plus_or_minus_b():
    for lb, _ in CASES[:60]:
        result = fb.grashof(lb)
        if result.full_revolution:
            continue
        for lo, hi in result.theta_range:
            for end in (lo, hi):
                d = math.hypot(lb.g - lb.a * math.cos(end), lb.a * math.sin(end))
                assert min(abs(d - (lb.h + lb.b)), abs(d - abs(lb.h - lb.b))) < 1e-9
                fb.closure(lb, end)  # assembles at its own ends
            outside = (lo - 1e-3, hi + 1e-3)
            if not result.contains(outside[0]):
                with pytest.raises(ValueError, match="cannot close"):
                    fb.closure(lb, outside[0])
            if not result.contains(outside[1]):
                with pytest.raises(ValueError, match="cannot close"):
                    fb.closure(lb, outside[1])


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


# =========================================================================== kinematics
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


# =========================================================================== dynamics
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


# =========================================================================== symbolic forms
def plain_at(expr, lb, theta, thd, thdd, branch="open"):
    r = fb.inverse_dynamics(lb, theta, thd, thdd, branch)
    values = {"theta": theta, "phi": r["phi"], "psi": r["psi"], "theta_dot": thd,
              "phi_dot": r["phi_dot"], "psi_dot": r["psi_dot"], "theta_ddot": thdd,
              "phi_ddot": r["phi_ddot"], "psi_ddot": r["psi_ddot"]}
    plain = to_plain(sp.sympify(expr), (S.theta, S.phi, S.psi))
    subs = {sp.Symbol(k, real=True): v for k, v in values.items()} | lb.substitutions()
    return plain.xreplace(subs), r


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
    for module in (fb,):
        result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
        assert result.failed == 0 and result.attempted > 5


def test_generalized_dynamics_rebuilds_the_torque_and_M_prime_is_dM_dtheta():
    for lb, thetas in CASES[:60]:
        for branch in fb.BRANCHES:
            try:
                M, dM, dV = fb.generalized_dynamics(lb, thetas, branch)
            except ValueError:  # the crossed branch may be near a toggle at these states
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
