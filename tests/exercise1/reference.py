"""Independent references for exercise 1, shared by its tests.

Nothing here uses lib's derivations: the system is set up again in sympy.physics.mechanics
(particles, points, a frame, forces) and its LagrangesMethod derives the equations; random
inputs come from a seeded generator.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp
import sympy.physics.mechanics as me

m1, m2, h, g = sp.symbols("m1 m2 h g", positive=True)
f1x, f1y, f2x, f2y = sp.symbols("f1x f1y f2x f2y", real=True)
x1, y1, theta, x2, y2 = me.dynamicsymbols("x1 y1 theta x2 y2")
INPUTS = (m1, m2, h, g, f1x, f1y, f2x, f2y)


def _particles(p1_position, p2_position, frame):
    origin = me.Point("O")
    origin.set_vel(frame, 0)
    p1 = origin.locatenew("P1", p1_position)
    p2 = origin.locatenew("P2", p2_position)
    for p in (p1, p2):
        p.set_vel(frame, p.pos_from(origin).dt(frame))
    b1, b2 = me.Particle("b1", p1, m1), me.Particle("b2", p2, m2)
    b1.potential_energy = m1 * g * p1.pos_from(origin).dot(frame.y)
    b2.potential_energy = m2 * g * p2.pos_from(origin).dot(frame.y)
    forces = [(p1, f1x * frame.x + f1y * frame.y), (p2, f2x * frame.x + f2y * frame.y)]
    return b1, b2, forces


@cache
def generalized_rhs():
    """q̈ = (ẍ1, ÿ1, θ̈) from LagrangesMethod in the coordinates (x1, y1, θ)."""
    N = me.ReferenceFrame("N")
    b1, b2, forces = _particles(
        x1 * N.x + y1 * N.y,
        (x1 + h * sp.cos(theta)) * N.x + (y1 + h * sp.sin(theta)) * N.y,
        N,
    )
    lm = me.LagrangesMethod(me.Lagrangian(N, b1, b2), [x1, y1, theta], forcelist=forces, frame=N)
    lm.form_lagranges_equations()
    rhs = lm.rhs()[3:, 0]  # [q̇; q̈]: keep q̈
    return _compile(rhs, [x1, y1, theta])


def cartesian_method():
    """The LagrangesMethod object of the constrained Cartesian formulation, equations formed."""
    N = me.ReferenceFrame("N")
    b1, b2, forces = _particles(x1 * N.x + y1 * N.y, x2 * N.x + y2 * N.y, N)
    constraint = (x1 - x2) ** 2 + (y1 - y2) ** 2 - h**2
    lm = me.LagrangesMethod(
        me.Lagrangian(N, b1, b2), [x1, y1, x2, y2], forcelist=forces, frame=N,
        hol_coneqs=[constraint],
    )
    lm.form_lagranges_equations()
    return lm


@cache
def cartesian_rhs():
    """(ẍ1, ÿ1, ẍ2, ÿ2, μ) from LagrangesMethod in (x1, y1, x2, y2) with the holonomic
    constraint c = (q1 − q2)ᵀ(q1 − q2) − h² = 0.

    Mind sympy's two signs. Its symbolic ``lm.eom`` contains the multiplier as
    d/dt ∂L/∂q̇ − ∂L/∂q − Q + (∂c/∂q)ᵀ lam1 = 0, i.e. lam1 = −λ of the book's augmented
    Lagrangian L + λc. Its ``mass_matrix_full``/``rhs()`` solve
    M q̈ − (∂c/∂q)ᵀ μ = forcing instead, so the μ returned here *is* the book's λ.
    test_lagranges_method_multiplier_signs pins both."""
    rhs = cartesian_method().rhs()[4:, 0]  # [q̇; q̈; multipliers]
    return _compile(rhs, [x1, y1, x2, y2])


def _compile(expressions, coordinates):
    t = me.dynamicsymbols._t
    plain_q = sp.symbols(f"q0:{len(coordinates)}")
    plain_u = sp.symbols(f"u0:{len(coordinates)}")
    subs = {q.diff(t): u for q, u in zip(coordinates, plain_u, strict=True)}
    subs |= dict(zip(coordinates, plain_q, strict=True))
    expressions = [sp.sympify(e).subs(subs) for e in expressions]
    return sp.lambdify((*INPUTS, *plain_q, *plain_u), expressions, modules="numpy", cse=True)


def random_inputs(rng: np.random.Generator, n: int):
    """n random parameter sets, states and applied forces (as the numeric interface takes
    them), over several orders of magnitude of mass ratio."""
    params = {
        "m1": 10 ** rng.uniform(-1, 1, n), "m2": 10 ** rng.uniform(-1, 1, n),
        "h": rng.uniform(0.1, 3.0, n), "g": rng.uniform(-2.0, 15.0, n),
    }
    state = {
        "x1": rng.uniform(-3, 3, n), "y1": rng.uniform(-3, 3, n),
        "theta": rng.uniform(-2 * np.pi, 2 * np.pi, n),
        "x1_dot": rng.normal(0, 2, n), "y1_dot": rng.normal(0, 2, n),
        "theta_dot": rng.normal(0, 3, n),
    }
    forces = {"f1": rng.normal(0, 5, (2, n)), "f2": rng.normal(0, 5, (2, n))}
    return params, state, forces


def reference_inputs(params, state, forces):
    """The arguments of the compiled references, in INPUTS order then the state."""
    p = [params[k] for k in ("m1", "m2", "h", "g")]
    f = [*forces["f1"], *forces["f2"]]
    return p + f


def relative_error(got, expected):
    got, expected = np.asarray(got, float), np.asarray(expected, float)
    scale = np.maximum(np.abs(expected), 1.0)
    return np.max(np.abs(got - expected) / scale)


#: A valid (params, state, forces) triple for the bad-input tests.
GOOD = (
    {"m1": 1.0, "m2": 2.0, "h": 0.5, "g": 9.81},
    {"x1": 0, "y1": 0, "theta": 0.3, "x1_dot": 0, "y1_dot": 0, "theta_dot": 1},
    {"f1": (0, 0), "f2": (1, 0)},
)


def good_inputs_with(which: int, key: str, value):
    """GOOD with one entry replaced: ``which`` 0, 1, 2 picks params, state or forces."""
    inputs = [dict(d) for d in GOOD]
    inputs[which][key] = value
    return inputs


def rk4_final_state(rhs, y, dt, steps):
    """The end state of a fixed-step RK4 integration of ẏ = rhs(y): the tests' own integrator,
    kept independent of lib.simulate."""
    for _ in range(steps):
        k1 = rhs(y)
        k2 = rhs(y + dt / 2 * k1)
        k3 = rhs(y + dt / 2 * k2)
        k4 = rhs(y + dt * k3)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y
