"""Exercise 1 in motion: the three formulations integrated side by side, and Approach 2's drift.

Each formulation's own ``accelerations`` (:mod:`lib.exercise1.approach1`,
:mod:`lib.exercise1.approach2`, :mod:`lib.exercise1.newton_euler`) drives the same fixed-step RK4
(:func:`lib.simulate.rk4`) from the same initial state with the same constant applied forces, so
equal equations must give equal trajectories sample by sample. Integrating Approach 2 in its own
Cartesian coordinates instead (:func:`simulate_cartesian`) shows what the other two avoid by
construction: the rod length is only kept by c̈ = 0, and the integrator's errors in c and ċ grow —
unless Baumgarte's stabilization feeds them back.

>>> params = {"m1": 1.0, "m2": 0.5, "h": 0.8, "g": 9.81}
>>> state = {"x1": 0, "y1": 0, "theta": 0.3, "x1_dot": 0, "y1_dot": 0, "theta_dot": 3}
>>> forces = {"f1": (0, 0), "f2": (0, 0)}
>>> runs = simulate_all(params, state, forces, t_end=0.5, dt=0.01)
>>> bool(abs(runs["approach1"][1] - runs["newton_euler"][1]).max() < 1e-10)
True
"""

from __future__ import annotations

from functools import cache

import numpy as np

from lib.exercise1 import approach1, approach2, newton_euler, system
from lib.simulate import rk4
from lib.symbols import ex1, t, to_plain

__all__ = [
    "FORMULATIONS",
    "cartesian_initial_state",
    "constraint_violation",
    "energy",
    "simulate",
    "simulate_all",
    "simulate_cartesian",
]

FORMULATIONS = {"approach1": approach1, "approach2": approach2, "newton_euler": newton_euler}
_GENERALIZED = system.STATE_KEYS
_CARTESIAN = system.CARTESIAN_STATE_KEYS


def simulate(formulation: str, params, state, forces, *, t_end: float, dt: float):
    """Integrate one formulation in the generalized coordinates (x1, y1, θ).

    Returns ``(times, ys)`` with ``ys[k] = (x1, y1, θ, ẋ1, ẏ1, θ̇)`` at ``times[k]``.
    """
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {sorted(FORMULATIONS)}, got {formulation!r}")
    module = FORMULATIONS[formulation]
    arguments = system.numeric_inputs(params, state, forces)  # checks the inputs once
    p, f = arguments[:4], arguments[-4:]
    # Each module's compiled equations (what its accelerations() evaluates after checking its
    # inputs), called directly: the first three outputs are ẍ1, ÿ1, θ̈ in all three.
    compiled = module.acceleration_function()

    def rhs(_t, y):
        x1_ddot, y1_ddot, theta_ddot = compiled(*p, *y, *f)[:3]
        return np.array([y[3], y[4], y[5], x1_ddot, y1_ddot, theta_ddot], dtype=float)

    return rk4(rhs, [state[k] for k in _GENERALIZED], t_end=t_end, dt=dt)


def simulate_all(params, state, forces, *, t_end: float, dt: float) -> dict:
    """:func:`simulate` for each of the three formulations: name → (times, ys)."""
    return {name: simulate(name, params, state, forces, t_end=t_end, dt=dt)
            for name in FORMULATIONS}


def cartesian_initial_state(params, state) -> dict:
    """The Cartesian state (q1, q2, q̇1, q̇2) of a generalized one, by the coordinate map
    (:func:`lib.exercise1.system.cartesian_state`)."""
    return system.cartesian_state(params, state)


def simulate_cartesian(params, state, forces, *, t_end: float, dt: float,
                       alpha: float = 0.0, beta: float = 0.0):
    """Integrate Approach 2 as it stands, in (x1, y1, x2, y2) and their rates, from the
    generalized ``state`` (converted by :func:`cartesian_initial_state`).

    ``alpha``, ``beta`` > 0 switch on Baumgarte stabilization. Returns ``(times, ys)`` with
    ``ys[k]`` ordered as :data:`lib.exercise1.system.CARTESIAN_STATE_KEYS`.
    """
    start = cartesian_initial_state(params, state)
    approach2.cartesian_accelerations(params, start, forces, alpha, beta)  # checks the inputs
    arguments = system.numeric_inputs(params, start, forces, _CARTESIAN)
    p, f = arguments[:4], arguments[-4:]
    compiled = approach2.cartesian_acceleration_function()

    def rhs(_t, y):
        q_ddot = compiled(*p, *y, *f, alpha, beta)[:4]
        return np.array([*y[4:], *q_ddot], dtype=float)

    return rk4(rhs, [start[k] for k in _CARTESIAN], t_end=t_end, dt=dt)


def constraint_violation(params, cartesian_ys) -> np.ndarray:
    """|q1 − q2| − h along a Cartesian trajectory: how far the rod has stretched (m)."""
    ys = np.asarray(cartesian_ys)
    return np.hypot(ys[:, 0] - ys[:, 2], ys[:, 1] - ys[:, 3]) - params["h"]


@cache
def _compiled_energy():
    T = system.kinetic_energy(ex1.q1.diff(t), approach1.velocity_map())
    V = system.potential_energy(ex1.q1, approach1.coordinate_map())
    return system.lambdify_plain([to_plain(T + V, ex1.generalized)])


def energy(params, ys) -> np.ndarray:
    """T + V along a generalized trajectory (x1, y1, θ, ẋ1, ẏ1, θ̇), compiled from the shared
    energies of :mod:`lib.exercise1.system` — the work of the applied forces changes it."""
    ys = np.asarray(ys, dtype=float)
    p = [params[k] for k in system.PARAM_KEYS]
    (value,) = _compiled_energy()(*p, *ys.T, 0.0, 0.0, 0.0, 0.0)
    return np.broadcast_to(value, ys.shape[:1]).copy()
