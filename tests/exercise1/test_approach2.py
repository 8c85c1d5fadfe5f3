"""Approach 2 (exercise 1b) against sympy.physics.mechanics, the sign of λ, gravity's absence
from λ, energy and constraint over an integration, and bad input."""

import numpy as np
import pytest
import sympy as sp

from lib.exercise1 import approach2, system
from lib.exercise1 import mistakes as worked_solution
from lib.symbols import ex1, t, to_plain
from tests.exercise1 import reference as ref
from tests.exercise1.reference import (
    GOOD,
    cartesian_method,
    cartesian_rhs,
    generalized_rhs,
    good_inputs_with,
    random_inputs,
    reference_inputs,
    relative_error,
    rk4_final_state,
)

RNG = np.random.default_rng(2)
CARTESIAN_KEYS = ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot", "lam")
s, c = sp.sin(ex1.theta), sp.cos(ex1.theta)
w = ex1.theta.diff(t)


def _cartesian_state(params, state):
    """q = (x1, y1, x2, y2) and q̇ of the references, particle 2 placed by the rod (written
    out here, independently of lib)."""
    h, th, w = params["h"], state["theta"], state["theta_dot"]
    q = [state["x1"], state["y1"], state["x1"] + h * np.cos(th), state["y1"] + h * np.sin(th)]
    u = [state["x1_dot"], state["y1_dot"],
         state["x1_dot"] - h * np.sin(th) * w, state["y1_dot"] + h * np.cos(th) * w]
    return q, u


def _reference(params, state, forces):
    """(ẍ1, ÿ1, ẍ2, ÿ2, λ) from the constrained Cartesian LagrangesMethod (its rhs multiplier
    is the book's λ: test_lagranges_method_multiplier_signs)."""
    q, u = _cartesian_state(params, state)
    return cartesian_rhs()(*reference_inputs(params, state, forces), *q, *u)


# --------------------------------------------------------------------------- the numbers
def test_accelerations_multiplier_and_rod_force_match_lagranges_method_at_random_states():
    params, state, forces = random_inputs(RNG, 200)
    got = approach2.accelerations(params, state, forces)
    expected = _reference(params, state, forces)
    for key, value in zip(CARTESIAN_KEYS, expected, strict=True):
        assert got[key].shape == (200,)
        assert relative_error(got[key], value) < 1e-10, key
    q, _ = _cartesian_state(params, state)
    lam = expected[-1]
    rod = got["rod_force_on_1"]
    assert isinstance(rod, tuple) and len(rod) == 2
    assert relative_error(rod[0], 2 * lam * (q[0] - q[2])) < 1e-10
    assert relative_error(rod[1], 2 * lam * (q[1] - q[3])) < 1e-10
    theta_ddot = generalized_rhs()(*reference_inputs(params, state, forces), *q[:2],
                                   state["theta"], state["x1_dot"], state["y1_dot"],
                                   state["theta_dot"])[2]
    assert relative_error(got["theta_ddot"], theta_ddot) < 1e-10


def test_closed_forms_of_the_multiplier_match_lagranges_method():
    params, state, forces = random_inputs(RNG, 200)
    lam = _reference(params, state, forces)[-1]
    # λ in θ: through the shared numeric interface
    compiled = system.lambdify_plain([to_plain(approach2.multiplier_in_theta(),
                                                  ex1.generalized)])
    (in_theta,) = compiled(*system.numeric_inputs(params, state, forces))
    assert relative_error(in_theta, lam) < 1e-10
    # λ in Cartesian form: at the Cartesian state, on the constraint
    plain = to_plain(approach2.multiplier(), ex1.cartesian)
    names = [f"{q}{suffix}" for suffix in ("", "_dot") for q in ("x1", "y1", "x2", "y2")]
    arguments = [ex1.m1, ex1.m2, ex1.h, ex1.g, ex1.f1x, ex1.f1y, ex1.f2x, ex1.f2y,
                 *(sp.Symbol(n, real=True) for n in names)]
    cartesian = sp.lambdify(arguments, plain)
    q, u = _cartesian_state(params, state)
    got = cartesian(*reference_inputs(params, state, forces), *q, *u)
    assert relative_error(got, lam) < 1e-10


def test_scalars_in_floats_out_and_arrays_broadcast():
    params = {"m1": 1.0, "m2": 3.0, "h": 2.0, "g": 0.0}
    state = dict.fromkeys(("x1", "y1", "theta", "x1_dot", "y1_dot"), 0.0) | {"theta_dot": 2.0}
    a = approach2.accelerations(params, state, {"f1": (0, 0), "f2": (0, 0)})
    assert all(isinstance(a[k], float) for k in (*CARTESIAN_KEYS, "theta_ddot"))
    assert all(isinstance(v, float) for v in a["rod_force_on_1"])
    # free spin: particle 1 accelerates towards the centre of mass, ω² h m2/(m1 + m2)
    assert a["x1_ddot"] == pytest.approx(2.0**2 * 2.0 * 0.75)
    assert a["theta_ddot"] == pytest.approx(0.0, abs=1e-12)
    angles = np.linspace(0.0, 3.0, 5)
    b = approach2.accelerations(params, state | {"theta": angles},
                                {"f1": (1.0, 0.0), "f2": np.ones((2, 5))})
    assert all(b[k].shape == (5,) for k in (*CARTESIAN_KEYS, "theta_ddot"))
    assert all(f.shape == (5,) for f in b["rod_force_on_1"])


# --------------------------------------------------------------------------- the sign of λ
def _to_book(expr):
    """The references' symbols replaced by the book's."""
    pairs = [(ref.x1, ex1.x1), (ref.y1, ex1.y1), (ref.x2, ex1.x2), (ref.y2, ex1.y2),
             (ref.m1, ex1.m1), (ref.m2, ex1.m2), (ref.h, ex1.h), (ref.g, ex1.g),
             (ref.f1x, ex1.f1x), (ref.f1y, ex1.f1y), (ref.f2x, ex1.f2x), (ref.f2y, ex1.f2y)]
    return sp.Matrix(expr).subs(pairs)


def test_lagranges_method_multiplier_signs():
    """LagrangesMethod's ``eom`` carries −λ, its ``rhs()`` solves for +λ (book convention)."""
    lm = cartesian_method()
    (lam1,) = lm.lam_vec
    book = sp.Matrix([eq.lhs - eq.rhs for eq in approach2.equations_of_motion()])
    # (a) lm.eom = d/dt ∂L/∂q̇ − ∂L/∂q − f − (∂c/∂q)ᵀ lam1 ... with lam1 = −λ it is the book's
    eom = _to_book(lm.eom)
    assert sp.expand(eom.subs(lam1, -ex1.lam) - book) == sp.zeros(4, 1)
    assert sp.expand(eom.subs(lam1, ex1.lam) - book) != sp.zeros(4, 1)
    # ... while rhs() solves mass_matrix_full · (q̇, q̈, μ) = forcing_full, whose dynamic rows
    # with μ = +λ are the book's equations: cartesian_rhs()'s multiplier is λ itself
    mu = sp.Symbol("mu")
    q = sp.Matrix([ref.x1, ref.y1, ref.x2, ref.y2])
    unknowns = sp.Matrix([*q.diff(t), *q.diff(t, 2), mu])
    rows = (lm.mass_matrix_full * unknowns - lm.forcing_full)[4:8, :]
    assert sp.expand(_to_book(rows).subs(mu, ex1.lam) - book) == sp.zeros(4, 1)


def test_a_rod_pulled_apart_is_in_tension_and_lambda_is_negative():
    F, h, theta = 3.0, 0.8, 0.6
    u = np.array([np.cos(theta), np.sin(theta)])
    params = {"m1": 1.3, "m2": 0.4, "h": h, "g": 9.81}
    state = {"x1": 0.5, "y1": -0.2, "theta": theta, "x1_dot": 0.7, "y1_dot": 0.1,
             "theta_dot": 0.0}
    forces = {"f1": tuple(-F * u), "f2": tuple(F * u)}  # along the rod, away from each other
    a = approach2.accelerations(params, state, forces)
    assert a["lam"] == pytest.approx(-F / (2 * h)) and a["lam"] < 0
    assert _reference(params, state, forces)[-1] == pytest.approx(a["lam"])
    # the rod pulls particle 1 towards particle 2 with the full force F: no net acceleration
    assert np.dot(a["rod_force_on_1"], u) == pytest.approx(F)
    assert a["x1_ddot"] == pytest.approx(0.0, abs=1e-12)
    assert a["y1_ddot"] == pytest.approx(-9.81)


def test_a_spinning_rod_is_in_tension():
    m1, m2, spin = 0.7, 2.1, 3.0
    params = {"m1": m1, "m2": m2, "h": 1.2, "g": 0.0}
    state = {"x1": 0.1, "y1": 0.2, "theta": 2.0, "x1_dot": 0.3, "y1_dot": -0.4,
             "theta_dot": spin}
    a = approach2.accelerations(params, state, {"f1": (0, 0), "f2": (0, 0)})
    assert a["lam"] == pytest.approx(-m1 * m2 * spin**2 / (2 * (m1 + m2)))
    assert a["lam"] < 0


def test_the_closed_forms_of_lambda():
    m1, m2, h = ex1.m1, ex1.m2, ex1.h
    force_term = (c * (m2 * ex1.f1x - m1 * ex1.f2x) + s * (m2 * ex1.f1y - m1 * ex1.f2y)) / (
        2 * h * (m1 + m2))
    expected = -m1 * m2 * w**2 / (2 * (m1 + m2)) + force_term
    assert sp.simplify(approach2.multiplier_in_theta() - expected) == 0
    # the worked solution's differs exactly by the sign of the force term
    assert sp.simplify(expected - worked_solution.approach2_lambda() - 2 * force_term) == 0
    d, d_dot = ex1.q1 - ex1.q2, (ex1.q1 - ex1.q2).diff(t)
    cartesian = -(m1 * m2 * d_dot.dot(d_dot) + d.dot(m2 * ex1.f1 - m1 * ex1.f2)) / (
        2 * h**2 * (m1 + m2))
    assert sp.expand(sp.together(approach2.multiplier() - cartesian)) == 0


# --------------------------------------------------------------------------- gravity
def test_gravity_does_not_appear_in_lambda():
    first, second = approach2.vector_equations()
    assert first.rhs.has(ex1.g) and second.rhs.has(ex1.g)  # each particle feels it ...
    assert approach2.relative_acceleration().diff(ex1.g) == sp.zeros(2, 1)  # ... both alike
    assert sp.simplify(approach2.multiplier().diff(ex1.g)) == 0
    assert sp.simplify(approach2.multiplier_in_theta().diff(ex1.g)) == 0


def test_lambda_is_independent_of_g_numerically():
    params, state, forces = random_inputs(RNG, 50)
    without = approach2.accelerations(params | {"g": np.zeros(50)}, state, forces)
    strong = approach2.accelerations(params | {"g": np.full(50, 30.0)}, state, forces)
    assert relative_error(strong["lam"], without["lam"]) < 1e-12
    assert relative_error(strong["y1_ddot"], without["y1_ddot"] - 30.0) < 1e-12


# --------------------------------------------------------------------------- the derivation
def test_euler_lagrange_equations_are_the_homeworks_vector_equations():
    e_y = sp.Matrix([0, 1])
    rod = 2 * ex1.lam * (ex1.q1 - ex1.q2)
    first, second = approach2.vector_equations()
    assert first.lhs == ex1.m1 * ex1.q1.diff(t, 2)
    assert second.lhs == ex1.m2 * ex1.q2.diff(t, 2)
    assert sp.expand(first.rhs - (ex1.f1 + rod - ex1.m1 * ex1.g * e_y)) == sp.zeros(2, 1)
    assert sp.expand(second.rhs - (ex1.f2 - rod - ex1.m2 * ex1.g * e_y)) == sp.zeros(2, 1)
    # and the four scalar equations say the same
    q_ddot = sp.Matrix(approach2.COORDINATES).diff(t, 2)
    for i, eq in enumerate(approach2.equations_of_motion()):
        vector, row = (first, second)[i // 2], i % 2
        assert sp.expand(eq.lhs - eq.rhs - (vector.lhs[row] - vector.rhs[row])) == 0
        assert eq.lhs.coeff(q_ddot[i]) == (ex1.m1, ex1.m2)[i // 2]


def test_rod_forces_are_equal_opposite_and_along_the_rod():
    on_1, on_2 = approach2.rod_force()
    assert sp.expand(on_1 + on_2) == sp.zeros(2, 1)
    d = ex1.q1 - ex1.q2
    assert sp.expand(on_1[0] * d[1] - on_1[1] * d[0]) == 0
    assert sp.expand(on_1 - 2 * ex1.lam * d) == sp.zeros(2, 1)


def test_constraint_acceleration_is_half_the_second_derivative():
    eq = approach2.constraint_acceleration()
    c_ddot = approach2.constraint().diff(t, 2)
    assert sp.expand(2 * (eq.lhs - eq.rhs) - c_ddot) == 0
    assert sp.expand(approach2.constraint_rate() - approach2.constraint().diff(t)) == 0
    d_dot = (ex1.q1 - ex1.q2).diff(t)
    assert sp.expand(eq.rhs + d_dot.dot(d_dot)) == 0


def test_theta_ddot_follows_from_the_rod_kinematics():
    theta_ddot = ex1.theta.diff(t, 2)
    expected = ex1.h * sp.Matrix([-s * theta_ddot - c * w**2, c * theta_ddot - s * w**2])
    assert sp.expand(approach2.rod_kinematics() - expected) == sp.zeros(2, 1)
    # projected across the rod, the centripetal term drops out
    normal = sp.Matrix([-s, c])
    assert sp.simplify(normal.dot(expected) - ex1.h * theta_ddot) == 0
    q1_ddot = ex1.q1.diff(t, 2)
    moved = {ex1.x2.diff(t, 2): q1_ddot[0] + expected[0],
             ex1.y2.diff(t, 2): q1_ddot[1] + expected[1]}
    assert sp.simplify(approach2.angular_acceleration().subs(moved) - theta_ddot) == 0


def test_equations_with_the_multiplier_substituted():
    q2 = ex1.q2_of(ex1.q1, ex1.theta)
    into_theta = [(ex1.x2.diff(t), q2[0].diff(t)), (ex1.y2.diff(t), q2[1].diff(t)),
                  (ex1.x2, q2[0]), (ex1.y2, q2[1])]
    lam = approach2.multiplier_in_theta()
    for got, eq in zip(approach2.equations_with_multiplier(), approach2.vector_equations(),
                       strict=True):
        assert got.lhs == eq.lhs
        expected = sp.Matrix(eq.rhs).subs(ex1.lam, lam).subs(into_theta)
        assert sp.simplify(sp.Matrix(got.rhs) - expected) == sp.zeros(2, 1)


def test_substituted_equations_hold_on_the_true_motion():
    params, state, forces = random_inputs(RNG, 3)
    for i in range(3):
        p, st = {k: v[i] for k, v in params.items()}, {k: v[i] for k, v in state.items()}
        f = {k: tuple(v[:, i]) for k, v in forces.items()}
        a = dict(zip(CARTESIAN_KEYS, _reference(p, st, f), strict=True))
        for eq in approach2.equations_with_multiplier():
            residual = system.substitute(sp.Matrix(eq.lhs - eq.rhs), p, st, f, a)
            assert np.max(np.abs(residual)) < 1e-9


# --------------------------------------------------------------------------- integration
_rk4 = rk4_final_state


def test_energy_is_conserved_and_the_rod_keeps_its_length():
    """Integrate (x1, y1, θ) and, alongside, particle 2's own (x2, y2) from ẍ2, ÿ2: energy is
    conserved, and the separately integrated particle 2 stays a rod's length away."""
    params = {"m1": 1.5, "m2": 0.4, "h": 0.8, "g": 9.81}
    forces = {"f1": (0.0, 0.0), "f2": (0.0, 0.0)}
    h = params["h"]

    def rhs(y):
        x1, y1, th, _, _, vx, vy, w, vx2, vy2 = y
        state = {"x1": x1, "y1": y1, "theta": th, "x1_dot": vx, "y1_dot": vy, "theta_dot": w}
        a = approach2.accelerations(params, state, forces)
        return np.array([vx, vy, w, vx2, vy2, a["x1_ddot"], a["y1_ddot"], a["theta_ddot"],
                         a["x2_ddot"], a["y2_ddot"]])

    def energy(y):  # written out here, in Cartesian coordinates
        _, y1, _, _, y2, vx, vy, _, vx2, vy2 = y
        T = 0.5 * params["m1"] * (vx**2 + vy**2) + 0.5 * params["m2"] * (vx2**2 + vy2**2)
        return T + params["g"] * (params["m1"] * y1 + params["m2"] * y2)

    x1, y1, th, vx, vy, w = 0.1, 0.2, 0.3, 1.0, 2.0, 4.0
    y0 = np.array([x1, y1, th, x1 + h * np.cos(th), y1 + h * np.sin(th),
                   vx, vy, w, vx - h * np.sin(th) * w, vy + h * np.cos(th) * w])
    y_end = _rk4(rhs, y0, 1e-3, 1000)
    assert abs(energy(y_end) - energy(y0)) / abs(energy(y0)) < 1e-8
    assert abs(y_end[2] - y0[2]) > np.pi  # the rod turned through more than half a revolution
    length2 = (y_end[0] - y_end[3]) ** 2 + (y_end[1] - y_end[4]) ** 2
    assert abs(length2 - h**2) / h**2 < 1e-8
    by_map = (y_end[0] + h * np.cos(y_end[2]), y_end[1] + h * np.sin(y_end[2]))
    assert np.hypot(y_end[3] - by_map[0], y_end[4] - by_map[1]) < 1e-8 * h


# --------------------------------------------------------------------------- bad input
_with = good_inputs_with


@pytest.mark.parametrize(
    ("inputs", "message"),
    [
        (_with(0, "h", 0.0), r"params\['h'\] must be finite and > 0, got 0.0"),
        (_with(0, "m2", np.array([1.0, -2.0])), r"params\['m2'\].*\[-2.0\] at \[\[1\]\]"),
        (_with(1, "theta_dot", float("nan")), r"state\['theta_dot'\] must be finite"),
        (_with(2, "f2", 3.0), r"forces\['f2'\] must be an \(x, y\) pair"),
    ],
)
def test_bad_values_name_the_parameter(inputs, message):
    with pytest.raises(ValueError, match=message):
        approach2.accelerations(*inputs)


def test_state_in_cartesian_coordinates_is_refused():
    params, state, forces = (dict(d) for d in GOOD)
    state["x2"] = 0.5  # Approach 2's coordinates, but the interface takes (x1, y1, θ)
    with pytest.raises(ValueError, match=r"unexpected \['x2'\]"):
        approach2.accelerations(params, state, forces)


def test_cartesian_accelerations_match_lagranges_method_off_the_constraint_too():
    rng = np.random.default_rng(11)
    n = 100
    params, _, forces = random_inputs(rng, n)
    state = {k: rng.normal(0, 1.5, n) for k in ("x1", "y1", "x2", "y2")}
    state |= {f"{k}_dot": rng.normal(0, 2, n) for k in ("x1", "y1", "x2", "y2")}
    got = approach2.cartesian_accelerations(params, state, forces)
    q = [state[k] for k in ("x1", "y1", "x2", "y2")]
    u = [state[f"{k}_dot"] for k in ("x1", "y1", "x2", "y2")]
    expected = cartesian_rhs()(*reference_inputs(params, state, forces), *q, *u)
    for key, value in zip(("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot", "lam"), expected,
                          strict=True):
        assert relative_error(got[key], value) < 1e-10, key


def test_baumgarte_terms_vanish_on_the_constraint_and_pull_back_off_it():
    params = {"m1": 1.0, "m2": 1.0, "h": 1.0, "g": 0.0}
    none = {"f1": (0.0, 0.0), "f2": (0.0, 0.0)}
    on = {"x1": 0, "y1": 0, "x2": 1, "y2": 0, "x1_dot": 0, "y1_dot": 0, "x2_dot": 0,
          "y2_dot": 1}
    plain = approach2.cartesian_accelerations(params, on, none)
    held = approach2.cartesian_accelerations(params, on, none, alpha=3.0, beta=4.0)
    assert held == pytest.approx(plain, abs=1e-14)  # c = ċ = 0: nothing to correct
    stretched = on | {"x2": 1.1, "y2_dot": 0.0}
    pulled = approach2.cartesian_accelerations(params, stretched, none, alpha=0.0, beta=4.0)
    assert pulled["x2_ddot"] < 0 < pulled["x1_ddot"]  # the stabilization shortens the rod


# --------------------------------------------------------------------------- the steps shown
def _reference_points(n=40, seed=21):
    """n random (params, state, forces) with the references' accelerations and λ at each."""
    rng = np.random.default_rng(seed)
    params, state, forces = random_inputs(rng, n)
    for i in range(n):
        p, st = {k: v[i] for k, v in params.items()}, {k: v[i] for k, v in state.items()}
        f = {k: tuple(v[:, i]) for k, v in forces.items()}
        yield p, st, f, dict(zip(CARTESIAN_KEYS, _reference(p, st, f), strict=True))


def test_constraint_jacobian_is_the_gradient_of_c():
    d = [ex1.x1 - ex1.x2, ex1.y1 - ex1.y2]
    expected = sp.Matrix([[2 * d[0], 2 * d[1], -2 * d[0], -2 * d[1]]])
    assert sp.expand(approach2.constraint_jacobian() - expected) == sp.zeros(1, 4)
    # and it maps the rates: ċ = G q̇
    q_dot = sp.Matrix(approach2.COORDINATES).diff(t)
    assert sp.expand((approach2.constraint_jacobian() * q_dot)[0]
                     - approach2.constraint_rate()) == 0


def test_multiplier_equation_holds_for_lagranges_method_lambda():
    eq = approach2.multiplier_equation()
    assert sp.expand(eq.lhs).coeff(ex1.lam) != 0
    for p, st, f, a in _reference_points():
        value = system.substitute(eq.lhs - eq.rhs, p, st, f, {"lam": a["lam"]})
        assert abs(value) < 1e-9 * max(1.0, abs(a["lam"]))


def test_rod_tension_is_minus_2h_lambda_of_lagranges_method():
    for p, st, f, a in _reference_points():
        S = system.substitute(approach2.rod_tension(), p, st, f)
        assert S == pytest.approx(-2 * p["h"] * a["lam"], rel=1e-10, abs=1e-10)


def test_equations_with_tension_hold_on_the_true_motion():
    S = approach2.ROD_TENSION
    for p, st, f, a in _reference_points(n=5):
        tension = -2 * p["h"] * a["lam"]  # the reference's λ, not lib's
        for eq in approach2.equations_with_tension():
            residual = system.substitute(sp.Matrix(eq.lhs - eq.rhs).subs(S, tension), p, st, f, a)
            assert np.max(np.abs(residual)) < 1e-9


def test_acceleration_system_solves_to_lagranges_method():
    A, b = approach2.acceleration_system()
    assert A == A.subs(ex1.lam, 0) and A[4, 4] == 0
    masses = sp.diag(ex1.m1, ex1.m1, ex1.m2, ex1.m2)
    G = approach2.constraint_jacobian()
    assert sp.expand(A[:4, :4] - masses) == sp.zeros(4, 4)
    assert sp.expand(A[4, :4] - G) == sp.zeros(1, 4)
    assert sp.expand(A[:4, 4] + G.T) == sp.zeros(4, 1)
    for p, st, f, a in _reference_points(n=10):
        x = np.linalg.solve(system.substitute(A, p, st, f), system.substitute(b, p, st, f))
        expected = [a[k] for k in CARTESIAN_KEYS]
        assert relative_error(x.ravel(), expected) < 1e-10
