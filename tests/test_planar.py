"""lib.planar against independent computations.

The reference here never uses lib.planar's formulas: a rigid body is a cloud of particles
p_i(t) = R(θ(t)) r_i + d(t) written out in coordinates, velocities come from sympy's diff (or
from 3-D numpy cross products), and each identity is compared at random bodies and motions.
"""

import numpy as np
import pytest
import sympy as sp

from lib import planar

RNG = np.random.default_rng(20261213)
t = sp.Symbol("t")


def random_body(n_particles=3):
    masses = RNG.uniform(0.1, 5.0, n_particles)
    local_points = RNG.uniform(-2.0, 2.0, (n_particles, 2))
    return masses, local_points


def rigid_motion():
    """An explicit rigid motion: angle θ(t) and translation d(t), as sympy expressions."""
    a0, a1, a2, b0, b1, c0, c1 = RNG.uniform(-1.5, 1.5, 7)
    theta = a0 + a1 * t + a2 * sp.sin(t)
    d = sp.Matrix([b0 + b1 * sp.cos(2 * t), c0 + c1 * t**2])
    return theta, d


def rotation(theta):
    return sp.Matrix([[sp.cos(theta), -sp.sin(theta)], [sp.sin(theta), sp.cos(theta)]])


def spatial_twist(theta, d):
    """(v, ω) from the definition: ω = θ̇; v = velocity of the body point now at the origin.

    The body point with local coordinates r is at R r + d; the one at the origin has
    r = -Rᵀ d, and its velocity is Ṙ r + ḋ.
    """
    R = rotation(theta)
    r0 = -R.T * d
    v = R.diff(t) * r0 + d.diff(t)
    return sp.Matrix([v[0], v[1], theta.diff(t)])


def at(expr, t0):
    return np.array(sp.N(expr.subs(t, t0)), dtype=float).reshape(-1)


# --------------------------------------------------------------------------- J and ×
def test_J_is_the_plus_90_degree_rotation():
    Jn = np.array(planar.J, dtype=float)
    assert np.array_equal(Jn, [[0, -1], [1, 0]])
    assert np.array_equal(Jn @ Jn, -np.eye(2))
    for _ in range(20):
        p = RNG.normal(size=2)
        assert np.allclose(planar.perp(p), Jn @ p, rtol=0, atol=1e-15)
        angle = np.arctan2(*planar.perp(p)[::-1]) - np.arctan2(p[1], p[0])
        assert np.isclose(np.mod(angle, 2 * np.pi), np.pi / 2)


def test_cross_is_the_z_component_of_the_3d_cross_product_and_f_T_J_q():
    Jn = np.array(planar.J, dtype=float)
    for _ in range(50):
        q, f = RNG.normal(size=(2, 2))
        expected = np.cross(np.r_[q, 0.0], np.r_[f, 0.0])[2]
        assert np.isclose(planar.cross(q, f), expected, rtol=1e-13, atol=1e-13)
        assert np.isclose(planar.cross(q, f), f @ Jn @ q, rtol=1e-13, atol=1e-13)


# --------------------------------------------------------------------------- twists
def test_point_velocities_match_sympy_differentiation_of_a_rigid_motion():
    theta, d = rigid_motion()
    V = spatial_twist(theta, d)
    for r in RNG.uniform(-2, 2, (4, 2)):
        p = rotation(theta) * sp.Matrix(r) + d
        for t0 in RNG.uniform(0, 3, 3):
            Vn, pn = at(V, t0), at(p, t0)
            expected = at(p.diff(t), t0)
            assert np.allclose(planar.point_velocity(Vn, pn), expected, rtol=1e-12, atol=1e-12)
            homogeneous = planar.twist_hat(Vn) @ np.r_[pn, 1.0]
            assert np.allclose(homogeneous, np.r_[expected, 0.0], rtol=1e-12, atol=1e-12)
            back = planar.twist_from_point_velocity(pn, expected, Vn[2])
            assert np.allclose(back, Vn, rtol=1e-12, atol=1e-12)


def test_ad_is_the_lie_bracket_of_twist_hats():
    for _ in range(30):
        V, W = RNG.normal(size=(2, 3))
        hat_V, hat_W = planar.twist_hat(V), planar.twist_hat(W)
        bracket = hat_V @ hat_W - hat_W @ hat_V
        assert np.allclose(planar.twist_hat(planar.ad(V) @ W), bracket, atol=1e-13)
    # and symbolically, as an identity
    V = sp.Matrix(sp.symbols("v_x v_y omega"))
    W = sp.Matrix(sp.symbols("w_x w_y w"))
    bracket = planar.twist_hat(V) * planar.twist_hat(W) - planar.twist_hat(W) * planar.twist_hat(V)
    assert sp.simplify(planar.twist_hat(planar.ad(V) * W) - bracket) == sp.zeros(3, 3)


# --------------------------------------------------------------------------- inertia
def test_kinetic_energy_equals_the_sum_over_particles():
    for _ in range(10):
        masses, local = random_body(RNG.integers(1, 5))
        theta, d = rigid_motion()
        V = spatial_twist(theta, d)
        points = [rotation(theta) * sp.Matrix(r) + d for r in local]
        t0 = RNG.uniform(0, 3)
        pn = [at(p, t0) for p in points]
        M = sum(planar.point_mass_inertia(m, p) for m, p in zip(masses, pn, strict=True))
        expected = sum(
            0.5 * m * float(np.sum(at(p.diff(t), t0) ** 2))
            for m, p in zip(masses, points, strict=True)
        )
        assert np.isclose(planar.kinetic_energy(M, at(V, t0)), expected, rtol=1e-12)


def test_parallel_axis_form_equals_the_sum_of_point_masses():
    for _ in range(20):
        masses, points = random_body(RNG.integers(1, 6))
        total = masses.sum()
        c = masses @ points / total
        I_c = float(np.sum(masses * np.sum((points - c) ** 2, axis=1)))
        summed = sum(planar.point_mass_inertia(m, p) for m, p in zip(masses, points, strict=True))
        assert np.allclose(planar.spatial_inertia(total, c, I_c), summed, rtol=1e-12, atol=1e-12)


def test_slender_rod_inertia_matches_its_kinetic_energy_integral():
    m, L = 2.0, 1.5
    nodes, weights = np.polynomial.legendre.leggauss(8)
    s = nodes * L / 2  # positions along the rod about its centre
    V = RNG.normal(size=3)
    c, angle = RNG.normal(size=2), RNG.uniform(0, 2 * np.pi)
    direction = np.array([np.cos(angle), np.sin(angle)])
    integral = sum(
        0.5 * (m / L) * (L / 2) * w * np.sum(planar.point_velocity(V, c + si * direction) ** 2)
        for si, w in zip(s, weights, strict=True)
    )
    M = planar.spatial_inertia(m, c, m * L**2 / 12)
    assert np.isclose(planar.kinetic_energy(M, V), integral, rtol=1e-12)


def test_spatial_inertia_dot_is_the_time_derivative_and_the_coadjoint_form():
    for _ in range(5):
        theta, d = rigid_motion()
        V = spatial_twist(theta, d)
        m, I_c = RNG.uniform(0.5, 3.0, 2)
        r = RNG.uniform(-2, 2, 2)
        c = rotation(theta) * sp.Matrix(r) + d
        M_of_t = planar.spatial_inertia(sp.Float(m), c, sp.Float(I_c))
        t0 = RNG.uniform(0, 3)
        expected = np.array(sp.N(M_of_t.diff(t).subs(t, t0)), dtype=float)
        M_dot = planar.spatial_inertia_dot(m, at(c, t0), at(c.diff(t), t0))
        assert np.allclose(M_dot, expected, rtol=1e-12, atol=1e-12)
        Mn, adV = planar.spatial_inertia(m, at(c, t0), I_c), planar.ad(at(V, t0))
        assert np.allclose(M_dot, -adV.T @ Mn - Mn @ adV, rtol=1e-12, atol=1e-12)


def test_momentum_rate_is_the_time_derivative_of_the_spatial_momentum():
    for _ in range(5):
        theta, d = rigid_motion()
        V = spatial_twist(theta, d)
        m, I_c = RNG.uniform(0.5, 3.0, 2)
        c = rotation(theta) * sp.Matrix(RNG.uniform(-2, 2, 2)) + d
        momentum = planar.spatial_inertia(sp.Float(m), c, sp.Float(I_c)) * V
        t0 = RNG.uniform(0, 3)
        expected = at(momentum.diff(t), t0)
        M = planar.spatial_inertia(m, at(c, t0), I_c)
        got = planar.momentum_rate(M, at(V, t0), at(V.diff(t), t0))
        assert np.allclose(got, expected, rtol=1e-11, atol=1e-11)


def test_momentum_rate_of_a_particle_is_the_wrench_of_m_times_its_acceleration():
    theta, d = rigid_motion()
    V = spatial_twist(theta, d)
    m = 1.7
    p = rotation(theta) * sp.Matrix([0.4, -1.1]) + d
    t0 = 0.9
    net_force = m * at(p.diff(t, 2), t0)
    expected = np.r_[net_force, np.cross(np.r_[at(p, t0), 0], np.r_[net_force, 0])[2]]
    got = planar.momentum_rate(
        planar.point_mass_inertia(m, at(p, t0)), at(V, t0), at(V.diff(t), t0)
    )
    assert np.allclose(got, expected, rtol=1e-11, atol=1e-11)


# --------------------------------------------------------------------------- wrenches
def test_power_of_a_wrench_is_the_sum_of_force_dot_velocity():
    for _ in range(20):
        V = RNG.normal(size=3)
        points, forces = RNG.normal(size=(2, 4, 2))
        F = sum(planar.wrench(f, p) for f, p in zip(forces, points, strict=True))
        expected = sum(
            f @ planar.point_velocity(V, p) for f, p in zip(forces, points, strict=True)
        )
        assert np.isclose(planar.power(F, V), expected, rtol=1e-12, atol=1e-12)


def test_weight_pulls_along_minus_y_and_turns_clockwise_for_positive_x():
    F = planar.weight_wrench(2.0, (3.0, 5.0), 9.81)
    assert np.allclose(F, [0.0, -2.0 * 9.81, -3.0 * 2.0 * 9.81])
    m, g, cx, cy = sp.symbols("m g c_x c_y")
    assert planar.weight_wrench(m, (cx, cy), g) == sp.Matrix([0, -m * g, -m * g * cx])


# --------------------------------------------------------------------------- types
def test_symbolic_and_numeric_results_agree():
    vx, vy, w, m, cx, cy, Ic = syms = sp.symbols("v_x v_y omega m c_x c_y I_c", real=True)
    values = dict(zip(syms, RNG.uniform(0.2, 2.0, len(syms)), strict=True))
    V, c = (vx, vy, w), (cx, cy)
    symbolic = planar.kinetic_energy(planar.spatial_inertia(m, c, Ic), V)
    numeric = planar.kinetic_energy(
        planar.spatial_inertia(values[m], (values[cx], values[cy]), values[Ic]),
        (values[vx], values[vy], values[w]),
    )
    assert isinstance(symbolic, sp.Expr)
    assert np.isclose(float(symbolic.subs(values)), numeric, rtol=1e-13)


def test_numeric_functions_broadcast_over_a_batch():
    N = 7
    V = RNG.normal(size=(3, N))
    c = RNG.normal(size=(2, N))
    m = RNG.uniform(1, 2, N)
    M = planar.spatial_inertia(m, c, 0.3)
    assert M.shape == (3, 3, N)
    T = planar.kinetic_energy(M, V)
    assert T.shape == (N,)
    for k in range(N):
        Mk = planar.spatial_inertia(m[k], c[:, k], 0.3)
        assert np.isclose(T[k], planar.kinetic_energy(Mk, V[:, k]))
        batched = planar.momentum_rate(M, V, V)[:, k]
        assert np.allclose(batched, planar.momentum_rate(Mk, V[:, k], V[:, k]))


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: planar.cross((1.0, 2.0, 3.0), (1.0, 0.0)), "q must have 2 components"),
        (lambda: planar.twist_hat((1.0, 2.0)), "V must have 3 components"),
        (lambda: planar.wrench(1.0, (0.0, 0.0)), "f must have 2 components"),
        (lambda: planar.spatial_inertia(-1.0, (0.0, 0.0)), "m must be finite and >= 0"),
        (lambda: planar.spatial_inertia(1.0, (0.0, 0.0), float("nan")), "I_c must be finite"),
        (lambda: planar.kinetic_energy(np.eye(2), (0, 0, 1)), "M must be 3×3"),
    ],
)
def test_bad_input_names_the_parameter(call, message):
    with pytest.raises(ValueError, match=message):
        call()


# --------------------------------------------------------------------------- frames and Ad
def _homogeneous(alpha, p):
    """The 3×3 homogeneous matrix of the frame (α, p), written out (not lib's)."""
    c, s = np.cos(alpha), np.sin(alpha)
    return np.array([[c, -s, p[0]], [s, c, p[1]], [0.0, 0.0, 1.0]])


def _hat(V):
    vx, vy, w = V
    return np.array([[0.0, -w, vx], [w, 0.0, vy], [0.0, 0.0, 0.0]])


def test_rotation_turns_counter_clockwise():
    for _ in range(10):
        alpha = RNG.uniform(-np.pi, np.pi)
        x = RNG.normal(size=2)
        turned = planar.rotation(alpha) @ x
        assert np.isclose(np.hypot(*turned), np.hypot(*x), rtol=0, atol=1e-13)
        angle = np.arctan2(turned[1], turned[0]) - np.arctan2(x[1], x[0])
        assert np.isclose(np.angle(np.exp(1j * (angle - alpha))), 0.0, atol=1e-12)
    a = sp.Symbol("a")
    assert planar.rotation(a) == rotation(a)


def test_adjoint_maps_the_body_twist_to_the_spatial_twist_of_a_rigid_motion():
    # The body's own frame is (θ(t), d(t)): the body point with body coordinates r is at
    # R r + d. Its spatial twist is spatial_twist (from the point at the origin), its body
    # twist is from the definition: Rᵀ times the velocity of the frame's origin, and θ̇.
    for _ in range(8):
        theta, d = rigid_motion()
        V_s = spatial_twist(theta, d)
        v_b = rotation(theta).T * d.diff(t)
        V_b = sp.Matrix([*v_b, theta.diff(t)])
        for t0 in RNG.uniform(-2, 2, 3):
            alpha, p = float(theta.subs(t, t0)), at(d, t0)
            V_b_now, V_s_now = at(V_b, t0), at(V_s, t0)
            assert np.allclose(planar.adjoint(alpha, p) @ V_b_now, V_s_now, rtol=0, atol=1e-10)
            from_lib = planar.body_twist(alpha, at(d.diff(t), t0), V_b_now[2])
            assert np.allclose(from_lib, V_b_now, rtol=0, atol=1e-10)


def test_adjoint_relates_the_twists_seen_in_two_frames_from_point_velocities():
    # A moving body seen from a fixed frame B placed at (α, p): a point with B coordinates y
    # is at x = R y + p. Each frame's twist is computed from the velocities of three body
    # points in its own coordinates (ẏ = Rᵀ ẋ), by solving ẏ_i = ω J y_i + v for (v, ω).
    Jn = np.array([[0.0, -1.0], [1.0, 0.0]])
    for _ in range(20):
        alpha, p = RNG.uniform(-np.pi, np.pi), RNG.normal(size=2)
        R = np.array([[np.cos(alpha), -np.sin(alpha)], [np.sin(alpha), np.cos(alpha)]])
        omega, centre = RNG.normal(), RNG.normal(size=2)  # the body spins about `centre`
        points = RNG.normal(size=(3, 2))
        x_dot = np.array([omega * Jn @ (x - centre) for x in points])

        def twist_in(coords, vels):
            A = np.vstack([np.column_stack([np.eye(2), Jn @ y]) for y in coords])
            return np.linalg.lstsq(A, vels.reshape(-1), rcond=None)[0]

        V_fixed = twist_in(points, x_dot)
        V_B = twist_in((points - p) @ R, x_dot @ R)  # y = Rᵀ(x − p), ẏ = Rᵀ ẋ
        assert np.allclose(planar.adjoint(alpha, p) @ V_B, V_fixed, rtol=0, atol=1e-10)


def test_adjoint_is_the_conjugation_of_twist_hats_and_composes():
    for _ in range(20):
        a1, a2 = RNG.uniform(-np.pi, np.pi, 2)
        p1, p2 = RNG.normal(size=2), RNG.normal(size=2)
        V = RNG.normal(size=3)
        T1 = _homogeneous(a1, p1)
        assert np.allclose(_hat(planar.adjoint(a1, p1) @ V), T1 @ _hat(V) @ np.linalg.inv(T1),
                           rtol=0, atol=1e-12)
        T12 = T1 @ _homogeneous(a2, p2)
        composed = planar.adjoint(np.arctan2(T12[1, 0], T12[0, 0]), T12[:2, 2])
        assert np.allclose(composed, planar.adjoint(a1, p1) @ planar.adjoint(a2, p2),
                           rtol=0, atol=1e-12)


def test_wrench_adjoint_moves_a_force_and_keeps_the_power():
    for _ in range(20):
        alpha, p = RNG.uniform(-np.pi, np.pi), RNG.normal(size=2)
        R = np.array([[np.cos(alpha), -np.sin(alpha)], [np.sin(alpha), np.cos(alpha)]])
        f, y = RNG.normal(size=2), RNG.normal(size=2)  # a force f at y, in the frame's axes
        F_frame = np.array([f[0], f[1], y[0] * f[1] - y[1] * f[0]])
        fx, x = R @ f, R @ y + p  # the same force in the fixed frame, at the same point
        F_fixed = np.array([fx[0], fx[1], x[0] * fx[1] - x[1] * fx[0]])
        assert np.allclose(planar.wrench_adjoint(alpha, p) @ F_frame, F_fixed,
                           rtol=0, atol=1e-12)
        V = RNG.normal(size=3)
        power_frame = F_frame @ V
        power_fixed = (planar.wrench_adjoint(alpha, p) @ F_frame) @ (planar.adjoint(alpha, p) @ V)
        assert np.isclose(power_fixed, power_frame, rtol=0, atol=1e-10)
        assert np.allclose(planar.wrench_adjoint(alpha, p),
                           np.linalg.inv(planar.adjoint(alpha, p)).T, rtol=0, atol=1e-12)


def test_adjoint_symbolic_agrees_with_numeric():
    a, px, py = sp.symbols("alpha p_x p_y", real=True)
    values = {a: 0.7, px: -1.2, py: 0.4}
    for function in (planar.adjoint, planar.wrench_adjoint):
        symbolic = function(a, (px, py))
        assert isinstance(symbolic, sp.MatrixBase)
        numeric = function(0.7, (-1.2, 0.4))
        assert np.allclose(np.array(symbolic.subs(values), dtype=float), numeric, atol=1e-14)
    with pytest.raises(ValueError, match="p must have 2 components"):
        planar.adjoint(0.0, (1.0, 2.0, 3.0))
