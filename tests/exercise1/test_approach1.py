"""Approach 1 (exercise 1a) against sympy.physics.mechanics, energy balance, and bad input."""

import numpy as np
import pytest
import sympy as sp

from lib.exercise1 import approach1
from lib.symbols import ex1, t
from tests.exercise1.reference import (
    generalized_rhs,
    random_inputs,
    reference_inputs,
    relative_error,
    rk4_final_state,
)

RNG = np.random.default_rng(1)
KEYS = ("x1_ddot", "y1_ddot", "theta_ddot")


def test_accelerations_match_lagranges_method_at_random_states():
    params, state, forces = random_inputs(RNG, 200)
    got = approach1.accelerations(params, state, forces)
    q = [state[k] for k in ("x1", "y1", "theta")]
    u = [state[k] for k in ("x1_dot", "y1_dot", "theta_dot")]
    expected = generalized_rhs()(*reference_inputs(params, state, forces), *q, *u)
    for key, value in zip(KEYS, expected, strict=True):
        assert got[key].shape == (200,)
        assert relative_error(got[key], value) < 1e-10, key


def test_matrix_form_reassembles_the_euler_lagrange_equations():
    q_ddot = sp.Matrix(approach1.COORDINATES).diff(t, 2)
    lhs = sp.Matrix([eq.lhs for eq in approach1.equations_of_motion()])
    matrix_form = (approach1.mass_matrix() * q_ddot + approach1.velocity_terms()
                   + approach1.gravity_terms())
    assert sp.simplify(lhs - matrix_form) == sp.zeros(3, 1)
    rhs = sp.Matrix([eq.rhs for eq in approach1.equations_of_motion()])
    assert rhs == sp.Matrix(approach1.generalized_forces())


def test_generalized_forces_are_the_virtual_work_coefficients():
    s, c = sp.sin(ex1.theta), sp.cos(ex1.theta)
    expected = sp.Matrix([ex1.f1x + ex1.f2x, ex1.f1y + ex1.f2y,
                          ex1.h * (-s * ex1.f2x + c * ex1.f2y)])
    assert sp.expand(approach1.generalized_forces() - expected) == sp.zeros(3, 1)


def test_mass_matrix_is_symmetric_positive_definite():
    M = approach1.mass_matrix()
    assert M == M.T
    values = {ex1.m1: 1.3, ex1.m2: 0.7, ex1.h: 2.0}
    for angle in np.linspace(0, 2 * np.pi, 7):
        numeric = np.array(M.subs(values).subs(ex1.theta, angle), dtype=float)
        assert np.all(np.linalg.eigvalsh(numeric) > 0)


def test_mass_matrix_determinant_is_simplified_and_free_of_theta():
    det = approach1.mass_matrix_determinant()
    assert sp.expand(det - ex1.h**2 * ex1.m1 * ex1.m2 * (ex1.m1 + ex1.m2)) == 0
    assert not det.has(ex1.theta)
    assert sp.simplify(det - approach1.mass_matrix().det()) == 0


_rk4 = rk4_final_state


def test_energy_is_conserved_without_applied_forces():
    params = {"m1": 1.5, "m2": 0.4, "h": 0.8, "g": 9.81}
    forces = {"f1": (0.0, 0.0), "f2": (0.0, 0.0)}

    def rhs(y):
        state = dict(zip(("x1", "y1", "theta", "x1_dot", "y1_dot", "theta_dot"), y, strict=True))
        a = approach1.accelerations(params, state, forces)
        return np.r_[y[3:], a["x1_ddot"], a["y1_ddot"], a["theta_ddot"]]

    def energy(y):  # written out here, independently of lib
        _, y1, th, vx, vy, w = y
        v2 = (vx - params["h"] * np.sin(th) * w, vy + params["h"] * np.cos(th) * w)
        T = 0.5 * params["m1"] * (vx**2 + vy**2) + 0.5 * params["m2"] * (v2[0] ** 2 + v2[1] ** 2)
        V = params["g"] * (params["m1"] * y1 + params["m2"] * (y1 + params["h"] * np.sin(th)))
        return T + V

    y0 = np.array([0.1, 0.2, 0.3, 1.0, 2.0, 4.0])
    y1 = _rk4(rhs, y0, 1e-3, 1000)
    assert abs(energy(y1) - energy(y0)) / abs(energy(y0)) < 1e-8
    # and the integration went somewhere: the rod turned through more than half a revolution
    assert abs(y1[2] - y0[2]) > np.pi


def test_scalars_in_floats_out():
    params = {"m1": 1.0, "m2": 1.0, "h": 1.0, "g": 0.0}
    state = dict.fromkeys(("x1", "y1", "theta", "x1_dot", "y1_dot"), 0.0) | {"theta_dot": 2.0}
    a = approach1.accelerations(params, state, {"f1": (0, 0), "f2": (0, 0)})
    assert all(isinstance(v, float) for v in a.values())
    # free spin about the centre of mass: particle 1 accelerates towards it, ω² h m2/(m1+m2)
    assert a["x1_ddot"] == pytest.approx(2.0**2 * 0.5)
    assert a["theta_ddot"] == pytest.approx(0.0)


# --------------------------------------------------------------------------- the steps shown
def _plain_function(expr):
    """A numpy function of (m1, m2, h, g, state..., forces...) of a lib expression."""
    from lib.exercise1 import system
    from lib.symbols import to_plain

    return system.lambdify_plain([to_plain(sp.sympify(expr), approach1.COORDINATES)])


def _mechanics_particles():
    """The two particles set up again in sympy.physics.mechanics (independently of lib), their
    points' velocities in the frame N, and the frame."""
    import sympy.physics.mechanics as me

    from tests.exercise1 import reference as ref

    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    p1 = O.locatenew("P1", ref.x1 * N.x + ref.y1 * N.y)
    p2 = p1.locatenew("P2", ref.h * sp.cos(ref.theta) * N.x + ref.h * sp.sin(ref.theta) * N.y)
    for p in (p1, p2):
        p.set_vel(N, p.pos_from(O).dt(N))
    return N, O, p1, p2


def _at_random_states(ref_expr, n=200):
    """ref_expr (in tests.exercise1.reference's symbols) at n random states."""
    from tests.exercise1 import reference as ref

    rng = np.random.default_rng(11)
    params, state, forces = random_inputs(rng, n)
    q = [state[k] for k in ("x1", "y1", "theta")]
    u = [state[k] for k in ("x1_dot", "y1_dot", "theta_dot")]
    compiled = ref._compile([ref_expr], [ref.x1, ref.y1, ref.theta])
    (value,) = compiled(*reference_inputs(params, state, forces), *q, *u)
    return (params, state, forces), np.broadcast_to(value, (n,))


def _lib_at(expr, inputs):
    from lib.exercise1 import system

    (value,) = _plain_function(expr)(*system.numeric_inputs(*inputs))
    return value


def test_kinetic_and_potential_energy_match_sympy_mechanics():
    import sympy.physics.mechanics as me

    from tests.exercise1 import reference as ref

    N, O, p1, p2 = _mechanics_particles()
    b1, b2 = me.Particle("b1", p1, ref.m1), me.Particle("b2", p2, ref.m2)
    inputs, T = _at_random_states(me.kinetic_energy(N, b1, b2))
    assert relative_error(_lib_at(approach1.kinetic_energy(), inputs), T) < 1e-10
    V = ref.g * (ref.m1 * p1.pos_from(O).dot(N.y) + ref.m2 * p2.pos_from(O).dot(N.y))
    inputs, V = _at_random_states(V)
    assert relative_error(_lib_at(approach1.potential_energy(), inputs), V) < 1e-10
    assert sp.simplify(approach1.kinetic_energy() - approach1.potential_energy()
                       - approach1.lagrangian()) == 0


def test_virtual_work_gives_kanes_generalized_active_forces():
    # Kane: Q_r = Σ (∂v_i/∂u_r) · F_i with the partial velocities of sympy.physics.mechanics
    import sympy.physics.mechanics as me

    from tests.exercise1 import reference as ref

    N, _, p1, p2 = _mechanics_particles()
    speeds = [q.diff(me.dynamicsymbols._t) for q in (ref.x1, ref.y1, ref.theta)]
    f1 = ref.f1x * N.x + ref.f1y * N.y
    f2 = ref.f2x * N.x + ref.f2y * N.y
    partials = me.partial_velocity([p1.vel(N), p2.vel(N)], speeds, N)
    work = approach1.virtual_work()
    for r, delta in enumerate(approach1.VIRTUAL_DISPLACEMENTS):
        kane = partials[0][r].dot(f1) + partials[1][r].dot(f2)
        inputs, expected = _at_random_states(kane)
        assert relative_error(_lib_at(work.coeff(delta), inputs), expected) < 1e-10
        assert sp.expand(work.coeff(delta) - approach1.generalized_forces()[r]) == 0


def test_manipulator_equation_holds_on_lagranges_method_accelerations():
    # M q̈ + C q̇ + g = Q with q̈ from sympy.physics.mechanics at random states
    from lib.exercise1 import system

    params, state, forces = random_inputs(RNG, 200)
    q = [state[k] for k in ("x1", "y1", "theta")]
    u = [state[k] for k in ("x1_dot", "y1_dot", "theta_dot")]
    q_ddot = generalized_rhs()(*reference_inputs(params, state, forces), *q, *u)
    qd = sp.Matrix(approach1.COORDINATES).diff(t)
    lhs = (approach1.mass_matrix() * qd.diff(t) + approach1.coriolis_matrix() * qd
           + approach1.gravity_terms() - approach1.generalized_forces())
    accelerations = dict(zip(("x1_ddot", "y1_ddot", "theta_ddot"), q_ddot, strict=True))
    for row in lhs:
        for k in range(0, 200, 20):
            at = ({key: v[k] for key, v in params.items()}, {key: v[k] for key, v in state.items()},
                  {key: v[:, k] for key, v in forces.items()})
            value = system.substitute(row, *at, {n: a[k] for n, a in accelerations.items()})
            assert abs(value) < 1e-9 * max(1.0, float(np.max(np.abs(q_ddot[0]))))


def test_coriolis_matrix_makes_mdot_minus_2c_skew_symmetric():
    qd = sp.Matrix(approach1.COORDINATES).diff(t)
    C = approach1.coriolis_matrix()
    assert sp.expand(C * qd - approach1.velocity_terms()) == sp.zeros(3, 1)
    N = approach1.mass_matrix().diff(t) - 2 * C
    assert sp.expand(N + N.T) == sp.zeros(3, 3)
