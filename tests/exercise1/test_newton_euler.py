"""Newton–Euler (exercise 1c) against sympy.physics.mechanics, the screw-algebra identities it
rests on, energy balance, and bad input."""

import numpy as np
import pytest
import sympy as sp

from lib import planar
from lib.exercise1 import approach1, system
from lib.exercise1 import newton_euler as ne
from lib.symbols import ex1, plain_name, t, to_plain
from tests.exercise1.reference import (
    GOOD,
    generalized_rhs,
    good_inputs_with,
    random_inputs,
    reference_inputs,
    relative_error,
    rk4_final_state,
)

RNG = np.random.default_rng(3)
KEYS = ("x1_ddot", "y1_ddot", "theta_ddot")
Q1 = ex1.q1
Q2 = ex1.q2_of(ex1.q1, ex1.theta)  # the coordinate map, written out again here


def _zero(expr) -> bool:
    return sp.simplify(sp.expand(expr)) == (sp.zeros(*expr.shape) if hasattr(expr, "shape")
                                            else 0)


def test_accelerations_match_lagranges_method_at_random_states():
    params, state, forces = random_inputs(RNG, 200)
    got = ne.accelerations(params, state, forces)
    q = [state[k] for k in ("x1", "y1", "theta")]
    u = [state[k] for k in ("x1_dot", "y1_dot", "theta_dot")]
    expected = generalized_rhs()(*reference_inputs(params, state, forces), *q, *u)
    for key, value in zip(KEYS, expected, strict=True):
        assert got[key].shape == (200,)
        assert relative_error(got[key], value) < 1e-10, key


# --------------------------------------------------------------------------- kinematics
def test_twist_moves_both_particles_as_the_coordinate_map_says():
    V = ne.twist()
    assert V[2] == ex1.theta.diff(t)
    q1_dot, q2_dot = ne.particle_velocities()
    assert _zero(sp.Matrix(q1_dot) - Q1.diff(t))
    assert _zero(sp.Matrix(q2_dot) - Q2.diff(t))


def test_twist_rate_is_the_time_derivative_of_the_twist():
    assert _zero(sp.Matrix(ne.twist_rate()) - sp.Matrix(ne.twist()).diff(t))


# --------------------------------------------------------------------------- inertia
def test_kinetic_energy_from_the_spatial_inertia_is_the_particles_kinetic_energy():
    T = ex1.m1 * Q1.diff(t).dot(Q1.diff(t)) / 2 + ex1.m2 * Q2.diff(t).dot(Q2.diff(t)) / 2
    assert _zero(ne.kinetic_energy() - T)
    V = sp.Matrix(ne.twist())
    assert _zero((V.T * ne.spatial_inertia() * V)[0] / 2 - T)


def test_centre_of_mass_form_and_parallel_axis_form_equal_the_sum():
    M = sp.Matrix(ne.spatial_inertia())
    assert M == M.T
    assert _zero(sp.Matrix(ne.spatial_inertia_com_form()) - M)
    c = (ex1.m1 * Q1 + ex1.m2 * Q2) / (ex1.m1 + ex1.m2)
    assert _zero(sp.Matrix(ne.centre_of_mass()) - c)
    I_c = ex1.m1 * ex1.m2 * ex1.h**2 / (ex1.m1 + ex1.m2)
    assert sp.simplify(ne.centroidal_inertia() - I_c) == 0
    assert _zero(planar.spatial_inertia(ex1.m1 + ex1.m2, c, I_c) - M)


def test_inertia_rate_is_the_time_derivative_of_the_inertia():
    M_dot = sp.Matrix(ne.spatial_inertia()).diff(t)
    assert _zero(sp.Matrix(ne.spatial_inertia_rate()) - M_dot)
    assert _zero(sp.Matrix(ne.spatial_inertia_rate_com_form()) - M_dot)
    c = sp.Matrix(ne.centre_of_mass())
    assert _zero(planar.spatial_inertia_dot(ex1.m1 + ex1.m2, c, c.diff(t)) - M_dot)


def test_inertia_rate_times_twist_is_the_coadjoint_term():
    M, M_dot, V = (sp.Matrix(x) for x in (ne.spatial_inertia(), ne.spatial_inertia_rate(),
                                          ne.twist()))
    ad = sp.Matrix(planar.ad(V))
    assert _zero(M_dot * V + ad.T * M * V)
    assert _zero(sp.Matrix(ne.coadjoint_term()) - M_dot * V)
    # the matrices themselves: Ṁ = −ad_Vᵀ M − M ad_V, and ad_V V = 0
    assert _zero(M_dot + ad.T * M + M * ad)
    assert _zero(ad * V)


def test_momentum_rate_is_the_time_derivative_of_the_momentum():
    M, V = sp.Matrix(ne.spatial_inertia()), sp.Matrix(ne.twist())
    rate = sp.Matrix(ne.momentum_rate())
    assert _zero(rate - planar.momentum_rate(M, V, ne.TWIST_RATE))
    substituted = rate.subs(dict(zip(ne.TWIST_RATE, ne.twist_rate(), strict=True)))
    assert _zero(substituted - (M * V).diff(t))


# --------------------------------------------------------------------------- wrenches
def test_applied_wrench_does_the_work_of_the_applied_forces():
    V = ne.twist()
    work_rate = ex1.f1.dot(Q1.diff(t)) + ex1.f2.dot(Q2.diff(t))
    assert _zero(planar.power(ne.applied_wrench(), V) - work_rate)
    assert ne.applied_wrench()[:2, 0] == sp.Matrix([ex1.f1x + ex1.f2x, ex1.f1y + ex1.f2y])


def test_gravity_wrench_power_is_minus_the_rate_of_the_potential():
    potential = ex1.g * (ex1.m1 * Q1[1] + ex1.m2 * Q2[1])
    assert _zero(planar.power(ne.gravity_wrench(), ne.twist()) + potential.diff(t))
    assert _zero(sp.Matrix(ne.wrench()) - ne.applied_wrench() - ne.gravity_wrench())


# --------------------------------------------------------------------------- equations
def _residuals(equations):
    """A numpy function of (params, state, forces, q̈) for lhs − rhs of the equations."""
    plain = [to_plain(eq.lhs - eq.rhs, ne.COORDINATES) for eq in equations]
    rates = [sp.Symbol(plain_name(q, order), real=True)
             for order in (0, 1, 2) for q in ne.COORDINATES]
    arguments = [ex1.m1, ex1.m2, ex1.h, ex1.g, *rates[:6], ex1.f1x, ex1.f1y, ex1.f2x, ex1.f2y,
                 *rates[6:]]
    assert set().union(*(e.free_symbols for e in plain)) <= set(arguments)
    return sp.lambdify(arguments, plain, modules="numpy")


def test_equations_in_generalized_accelerations_hold_on_the_reference_motion():
    params, state, forces = random_inputs(RNG, 50)
    q = [state[k] for k in ("x1", "y1", "theta")]
    u = [state[k] for k in ("x1_dot", "y1_dot", "theta_dot")]
    a = generalized_rhs()(*reference_inputs(params, state, forces), *q, *u)
    residual = _residuals(ne.equations_in_generalized_accelerations())
    values = residual(*(params[k] for k in ("m1", "m2", "h", "g")), *q, *u,
                      *forces["f1"], *forces["f2"], *a)
    for value in values:
        assert np.max(np.abs(value)) < 1e-9


def test_equations_are_combinations_of_approach1s():
    # force equations: Approach 1's x1 and y1 equations; moment about the origin: Approach 1's
    # θ equation (the moment about particle 1) plus q1 × (the force equations)
    ne_eqs = [eq.lhs - eq.rhs for eq in ne.equations_in_generalized_accelerations()]
    a1 = [eq.lhs - eq.rhs for eq in approach1.equations_of_motion()]
    assert _zero(sp.Matrix([ne_eqs[0] - a1[0], ne_eqs[1] - a1[1]]))
    assert _zero(ne_eqs[2] - (a1[2] + ex1.x1 * a1[1] - ex1.y1 * a1[0]))


def test_equations_of_motion_are_the_momentum_rate_equal_to_the_wrench():
    for eq, lhs, rhs in zip(ne.equations_of_motion(), ne.momentum_rate(), ne.wrench(),
                            strict=True):
        assert eq.lhs == lhs and eq.rhs == rhs
    # linear in V̇ with the spatial inertia as its matrix
    A, _ = sp.linear_eq_to_matrix([eq.lhs for eq in ne.equations_of_motion()],
                                  list(ne.TWIST_RATE))
    assert _zero(A - ne.spatial_inertia())


def test_cartesian_display_forms_are_the_same_with_the_coordinate_map():
    x2, y2 = ex1.x2, ex1.y2
    pairs = [(q.diff(t, n), value.diff(t, n)) for n in (2, 1, 0)
             for q, value in ((x2, Q2[0]), (y2, Q2[1]))]

    def mapped(expr):
        return sp.Matrix(expr).subs(pairs)

    for name in ("spatial_inertia", "spatial_inertia_com_form", "spatial_inertia_rate",
                 "spatial_inertia_rate_com_form", "wrench", "momentum_rate"):
        shown = getattr(ne, name)(cartesian=True)
        assert shown.has(x2) or shown.has(y2.diff(t)), name
        assert _zero(mapped(shown) - getattr(ne, name)()), name
    for shown, eq in zip(ne.equations_of_motion(cartesian=True), ne.equations_of_motion(),
                         strict=True):
        assert _zero(mapped(sp.Matrix([shown.lhs - shown.rhs])) - sp.Matrix([eq.lhs - eq.rhs]))


_rk4 = rk4_final_state


def test_energy_is_conserved_without_applied_forces():
    params = {"m1": 0.7, "m2": 1.6, "h": 1.2, "g": 9.81}
    forces = {"f1": (0.0, 0.0), "f2": (0.0, 0.0)}

    def rhs(y):
        state = dict(zip(system.STATE_KEYS, y, strict=True))
        a = ne.accelerations(params, state, forces)
        return np.r_[y[3:], a["x1_ddot"], a["y1_ddot"], a["theta_ddot"]]

    def energy(y):  # written out here, independently of lib
        _, y1, th, vx, vy, w = y
        v2 = (vx - params["h"] * np.sin(th) * w, vy + params["h"] * np.cos(th) * w)
        T = 0.5 * params["m1"] * (vx**2 + vy**2) + 0.5 * params["m2"] * (v2[0] ** 2 + v2[1] ** 2)
        V = params["g"] * (params["m1"] * y1 + params["m2"] * (y1 + params["h"] * np.sin(th)))
        return T + V

    y0 = np.array([-0.4, 0.5, 1.1, -1.0, 2.5, 3.5])
    y1 = _rk4(rhs, y0, 1e-3, 1000)
    assert abs(energy(y1) - energy(y0)) / abs(energy(y0)) < 1e-8
    assert abs(y1[2] - y0[2]) > np.pi  # the rod turned through more than half a revolution


def test_scalars_in_floats_out_and_arrays_broadcast():
    params = {"m1": 1.0, "m2": 3.0, "h": 2.0, "g": 0.0}
    state = dict.fromkeys(("x1", "y1", "x1_dot", "y1_dot"), 0.0) | {"theta": np.pi / 2,
                                                                   "theta_dot": 1.5}
    a = ne.accelerations(params, state, {"f1": (0, 0), "f2": (0, 0)})
    assert all(isinstance(v, float) for v in a.values())
    # free spin: particle 1 accelerates towards the centre of mass, ω² h m2/(m1 + m2), along +y
    assert a["x1_ddot"] == pytest.approx(0.0, abs=1e-12)
    assert a["y1_ddot"] == pytest.approx(1.5**2 * 2.0 * 3.0 / 4.0)
    assert a["theta_ddot"] == pytest.approx(0.0, abs=1e-12)
    # an array of gravities: the whole body falls with g, the rest is unchanged
    batch = ne.accelerations(params | {"g": np.array([0.0, 1.0, 9.81])}, state,
                             {"f1": (0, 0), "f2": (0, 0)})
    assert batch["y1_ddot"].shape == (3,)
    assert batch["y1_ddot"] == pytest.approx(a["y1_ddot"] - np.array([0.0, 1.0, 9.81]))


_with = good_inputs_with


@pytest.mark.parametrize(
    ("inputs", "message"),
    [
        (_with(0, "h", 0.0), r"params\['h'\] must be finite and > 0, got 0.0"),
        (_with(0, "m2", np.array([1.0, np.nan])), r"params\['m2'\].*at \[\[1\]\]"),
        (_with(1, "y1_dot", float("inf")), r"state\['y1_dot'\] must be finite"),
        (_with(2, "f2", (1.0, 2.0, 3.0)), r"forces\['f2'\] must be an \(x, y\) pair"),
        ([GOOD[0] | {"g": np.zeros(2)}, GOOD[1] | {"x1": np.zeros(3)}, GOOD[2]],
         r"inputs do not broadcast"),
    ],
)
def test_bad_values_name_the_parameter_and_the_allowed_range(inputs, message):
    with pytest.raises(ValueError, match=message):
        ne.accelerations(*inputs)


def test_missing_keys_list_the_expected_ones():
    params, state, forces = (dict(d) for d in GOOD)
    del forces["f2"]
    with pytest.raises(ValueError, match=r"forces must have exactly the keys .*missing \['f2'\]"):
        ne.accelerations(params, state, forces)


# --------------------------------------------------------------------------- named form
def _unname(expr):
    """The names replaced by their meanings, written out here (rates first)."""
    N = ne.NAMES
    m = ex1.m1 + ex1.m2
    c = (ex1.m1 * Q1 + ex1.m2 * Q2) / m
    I_O = ex1.m1 * Q1.dot(Q1) + ex1.m2 * Q2.dot(Q2)
    v = Q1.diff(t) - ex1.theta.diff(t) * sp.Matrix([-Q1[1], Q1[0]])
    vx_dot, vy_dot = sp.Dummy(), sp.Dummy()
    expr = sp.sympify(expr).subs({N["c_x"].diff(t): c[0].diff(t), N["c_y"].diff(t): c[1].diff(t),
                                  N["I_O"].diff(t): I_O.diff(t),
                                  N["v_x"].diff(t): vx_dot, N["v_y"].diff(t): vy_dot})
    expr = expr.subs({N["m"]: m, N["c_x"]: c[0], N["c_y"]: c[1], N["I_O"]: I_O,
                      N["v_x"]: v[0], N["v_y"]: v[1]})
    return expr.subs({vx_dot: ne.TWIST_RATE[0], vy_dot: ne.TWIST_RATE[1]})


def test_the_named_forms_are_the_spatial_inertia_the_momentum_rate_and_the_wrench():
    assert _zero(_unname(ne.spatial_inertia_named()) - ne.spatial_inertia())
    assert _zero(_unname(ne.momentum_rate_named()) - ne.momentum_rate())
    # the total weight acting at the centre of mass has the two weights' wrench
    assert _zero(_unname(ne.wrench_named(cartesian=False)) - ne.wrench())
    definitions = ne.name_definitions()
    assert _zero(sp.Matrix([definitions[ne.NAMES[k]] for k in ("v_x", "v_y")])
                 - sp.Matrix(ne.twist()[:2]))


def test_written_with_total_mass_changes_nothing_but_the_writing():
    for eq in ne.equations_in_generalized_accelerations():
        shown = ne.written_with_total_mass(eq.lhs - eq.rhs)
        assert ex1.m1 not in shown.free_symbols
        assert _zero(shown.subs(ne.NAMES["m"], ex1.m1 + ex1.m2) - (eq.lhs - eq.rhs))


# --------------------------------------------------------------------------- body frame
def test_body_twist_mapped_by_Ad_is_the_spatial_twist_and_G_b_is_constant():
    frame = ne.body_frame()
    assert _zero(sp.Matrix(frame["Ad"]) * sp.Matrix(frame["V_b"]) - sp.Matrix(ne.twist()))
    G_b = sp.Matrix(frame["G_b"])
    assert G_b.free_symbols <= {ex1.m1, ex1.m2, ex1.h}  # the inertia is constant in the body
    # its kinetic energy is the particles' (written out here, not lib's)
    V_b = sp.Matrix(frame["V_b"])
    T = ex1.m1 * Q1.diff(t).dot(Q1.diff(t)) / 2 + ex1.m2 * Q2.diff(t).dot(Q2.diff(t)) / 2
    assert _zero((V_b.T * G_b * V_b)[0] / 2 - T)
    # in the rod's frame particle 2 sits at (h, 0): the moment of inertia about particle 1
    assert _zero(G_b[2, 2] - ex1.m2 * ex1.h**2)


def test_body_frame_equations_hold_on_the_reference_motion_and_give_approach1s_theta_row():
    params, state, forces = random_inputs(RNG, 50)
    q = [state[k] for k in ("x1", "y1", "theta")]
    u = [state[k] for k in ("x1_dot", "y1_dot", "theta_dot")]
    a = generalized_rhs()(*reference_inputs(params, state, forces), *q, *u)
    rows = [sp.Eq(e, 0) for e in ne.body_frame_equations()]
    values = _residuals(rows)(*(params[k] for k in ("m1", "m2", "h", "g")), *q, *u,
                              *forces["f1"], *forces["f2"], *a)
    for value in values:
        assert np.max(np.abs(value)) < 1e-9
    # the body frame's moment is about particle 1: its row 3 is Approach 1's θ equation
    theta_row = approach1.equations_of_motion()[2]
    assert _zero(ne.body_frame_equations()[2] - (theta_row.lhs - theta_row.rhs))
