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
