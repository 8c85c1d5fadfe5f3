"""The graded checks' fingerprints: the reference's values at seeded points, and no expressions.

Instructor side (not in the student edition): this module imports the book's reference modules
(:mod:`lib.exercise1.approach1`, :mod:`lib.exercise1.approach2`, :mod:`lib.exercise1.newton_euler`,
:mod:`lib.fourbar` and the worked solution's mistakes) and evaluates them at seeded random points.
The checker (:mod:`lib.grading.checks`) compares a student's answer with these numbers only, so the
file it reads gives nothing away: it holds inputs and outputs, never a formula.

    python -m lib.grading.fingerprints            # writes book/assignments/fingerprints.json
    python -m lib.grading.fingerprints --check    # exit 1 if the file differs from a fresh build

What the file holds (:func:`build`):

- ``exercise1``: ``points`` — parameters m1, m2, h, g; the state x1, y1, θ and rates, with
  particle 2's coordinates and rates by the coordinate map (the last points at the special
  angles θ = 0, ±π/2, π); the applied forces — and
  ``reference``, the accelerations (ẍ1, ÿ1, θ̈, ẍ2, ÿ2) and λ in the book's convention
  (L̄ = T − V + λ c, c = |q1 − q2|² − h²). Parts 1a–1c share them: the three formulations are
  equivalent, so their accelerations are the same.
- ``exercise2``: ``points`` — per point a linkage (lengths, masses, inertias, gravity), a branch,
  the crank state θ, θ̇, θ̈ and the closure's φ, ψ and their rates, kept away from toggles; the
  last points are special (:data:`SPECIAL_CRANKS_2`: θ = 0, ±π/2, π and where the closure's
  coefficients vanish, each on both branches) — and ``reference`` τ and the pin forces, for
  the rigid links of the point (``rigid``), for point masses, I1 = I2 = I3 = 0
  (``point_mass``: the statement gives masses only) and for uniform slender rods,
  I_i = m_i L_i²/12 (``uniform_rod``). Mistakes have their values in the three models too.
- ``parts``: per part its mistake fingerprints — a stable id, a name, a hint, and the outputs of
  the mistaken formulation at the same points — and, for 1d and 1e, the seed and count of the
  identity points the checker draws itself.
- ``tolerance``: the relative tolerances of the comparisons.

Numbers are rounded to 12 significant digits (the checks compare to 1e-6).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from functools import cache
from pathlib import Path

import numpy as np
import sympy as sp

from lib import fourbar
from lib.exercise1 import approach1, approach2, newton_euler, system
from lib.exercise1 import mistakes as ws1
from lib.fourbar import mistakes as ws2
from lib.symbols import ex1, t, to_plain
from lib.symbols import fourbar as S

__all__ = ["PATH", "SEED", "build", "differences", "main", "write"]

#: Where the checker finds the fingerprints (the assignment folder, shipped to students).
PATH = Path(__file__).resolve().parents[2] / "book" / "assignments" / "fingerprints.json"
SEED = 20240607
POINTS_1, POINTS_2 = 32, 30  # random points; the special ones below come on top
#: Exercise 1's special crank angles: where sin θ or cos θ vanishes, so that an answer multiplied
#: (or divided) by one of them shows it (it loses rank, or is unbounded, there).
SPECIAL_ANGLES_1 = (0.0, math.pi / 2, -math.pi / 2, math.pi)
#: Exercise 2's special points, each on both branches: the crank along the axes (sin θ = 0 or
#: cos θ = 0), and where a coefficient of the A cos x + B sin x = C closure vanishes —
#: A2 = 2h(a − g cos θ) = 0 (cos θ = a/g) and A1 = 2b(a cos θ − g) = 0 (cos θ = g/a).
SPECIAL_CRANKS_2 = ("0", "pi/2", "-pi/2", "pi", "A2=0", "A1=0")
#: The inertia models of exercise 2's references: the point's own inertias, point masses
#: (I_i = 0) and uniform slender rods (I_i = m_i L_i²/12, L = a, h, b).
MODELS_2 = ("rigid", "point_mass", "uniform_rod")
IDENTITY_POINTS, IDENTITY_SEED = 24, 7
TOLERANCE = {
    "relative": 1e-6,  # agreement with the reference, relative to the value's scale
    "mistake": 1e-4,  # agreement with a mistake's fingerprint
    "loose": 1e-3,  # closer than this everywhere, but not within "relative": undecided
    "agreement": 0.8,  # right at this share of the points but not all: undecided
    "identity": 1e-8,  # an identity's residual relative to its terms (1d, 1e)
}
DIGITS = 12

_Q_DDOT_1 = ("x1_ddot", "y1_ddot", "theta_ddot", "x2_ddot", "y2_ddot")
_PINS = ("F_Ox", "F_Oy", "F_Ax", "F_Ay", "F_Bx", "F_By", "F_Cx", "F_Cy")
_OUTPUTS_2 = ("tau", *_PINS)


# =========================================================================== exercise 1
def _angles_away_from_axes(rng, n, margin=0.15):
    """Angles in (−π, π] with |sin| and |cos| above ``margin``: tan θ and 1/sin θ stay finite
    there, so answers written with them evaluate."""
    theta = rng.uniform(-np.pi, np.pi, n)
    while True:
        bad = (np.abs(np.sin(theta)) < margin) | (np.abs(np.cos(theta)) < margin)
        if not bad.any():
            return theta
        theta[bad] = rng.uniform(-np.pi, np.pi, int(bad.sum()))


def _signed(rng, n, lo, hi):
    """Values with lo ≤ |v| ≤ hi and a random sign: rates kept away from zero, so that terms
    in θ̇² cannot hide."""
    return rng.choice([-1.0, 1.0], n) * rng.uniform(lo, hi, n)


def exercise1_points(rng, n) -> dict:
    """Seeded inputs of exercise 1: parameters, state (with particle 2 by the coordinate map)
    and applied forces, each an array of n values with |sin θ|, |cos θ| > 0.15 and then the
    special angles :data:`SPECIAL_ANGLES_1`."""
    theta = np.concatenate([_angles_away_from_axes(rng, n), SPECIAL_ANGLES_1])
    n = len(theta)
    params = {"m1": rng.uniform(0.5, 3.0, n), "m2": rng.uniform(0.5, 3.0, n),
              "h": rng.uniform(0.4, 2.0, n), "g": rng.uniform(5.0, 15.0, n)}
    state = {"x1": rng.uniform(-2, 2, n), "y1": rng.uniform(-2, 2, n),
             "theta": theta,
             "x1_dot": rng.uniform(-2, 2, n), "y1_dot": rng.uniform(-2, 2, n),
             "theta_dot": _signed(rng, n, 0.5, 3.0)}
    forces = {name: _signed(rng, n, 0.3, 5.0) for name in ("f1x", "f1y", "f2x", "f2y")}
    cartesian = system.cartesian_state(params, state)
    return params | state | {k: cartesian[k] for k in ("x2", "y2", "x2_dot", "y2_dot")} | forces


def _interface(P, **changes):
    """(params, state, forces) of the book's numeric interface; ``changes`` override params."""
    params = {k: P[k] for k in system.PARAM_KEYS} | changes
    state = {k: P[k] for k in system.STATE_KEYS}
    forces = {"f1": (P["f1x"], P["f1y"]), "f2": (P["f2x"], P["f2y"])}
    return params, state, forces


def _with_particle_2(P, q1_ddot, theta_ddot) -> dict:
    """The five accelerations from (ẍ1, ÿ1, θ̈) and the second derivative of the coordinate
    map."""
    h, s, c, w = P["h"], np.sin(P["theta"]), np.cos(P["theta"]), P["theta_dot"]
    x1, y1 = q1_ddot
    return {"x1_ddot": x1, "y1_ddot": y1, "theta_ddot": theta_ddot,
            "x2_ddot": x1 - h * (c * w**2 + s * theta_ddot),
            "y2_ddot": y1 - h * (s * w**2 - c * theta_ddot)}


def exercise1_reference(P, **changes) -> dict:
    """Accelerations and λ (book's convention) from Approach 2's numeric interface."""
    a = approach2.accelerations(*_interface(P, **changes))
    return {k: np.asarray(a[k]) for k in (*_Q_DDOT_1, "lam")}


def _generalized_solution(residuals, P) -> dict:
    """The five accelerations of three equations (residuals) linear in (ẍ1, ÿ1, θ̈), solved at
    every point."""
    q_ddot = [q.diff(t, 2) for q in approach1.COORDINATES]
    A, b = sp.linear_eq_to_matrix([sp.expand(r) for r in residuals], q_ddot)
    f = system.lambdify_plain(list(to_plain(sp.Matrix([*A, *b]), approach1.COORDINATES)))
    arguments = system.numeric_inputs(*_interface(P))
    n = len(P["m1"])
    values = np.array([np.broadcast_to(np.asarray(v, float), (n,)) for v in f(*arguments)])
    matrix = np.moveaxis(values[:9].reshape(3, 3, n), -1, 0)
    solution = np.linalg.solve(matrix, values[9:].T[..., None])[..., 0].T
    return _with_particle_2(P, solution[:2], solution[2])


def _cartesian_solution(residuals, P) -> dict:
    """The five accelerations of five equations linear in (q̈1, q̈2, λ), solved at every point;
    θ̈ is the tangential part, n·(q̈2 − q̈1)/h with n = (−sin θ, cos θ)."""
    unknowns = [*(q.diff(t, 2) for q in ex1.cartesian), ex1.lam]
    A, b = sp.linear_eq_to_matrix([sp.expand(r) for r in residuals], unknowns)
    coordinates = (*ex1.cartesian, ex1.theta)
    plain = to_plain(sp.Matrix([*A, *b]), coordinates)
    names = [*system.PARAM_KEYS, "f1x", "f1y", "f2x", "f2y",
             *(k for q in coordinates for k in (q.func.__name__, q.func.__name__ + "_dot"))]
    symbols = [sp.Symbol(n, real=True) for n in names]
    renames = {ex1.m1: symbols[0], ex1.m2: symbols[1], ex1.h: symbols[2], ex1.g: symbols[3],
               ex1.f1x: symbols[4], ex1.f1y: symbols[5], ex1.f2x: symbols[6], ex1.f2y: symbols[7]}
    f = sp.lambdify(symbols, list(plain.xreplace(renames)), modules="numpy")
    n = len(P["m1"])
    values = np.array([np.broadcast_to(np.asarray(v, float), (n,))
                       for v in f(*(P[k] for k in names))])
    matrix = np.moveaxis(values[:25].reshape(5, 5, n), -1, 0)
    x = np.linalg.solve(matrix, values[25:].T[..., None])[..., 0].T
    s, c = np.sin(P["theta"]), np.cos(P["theta"])
    theta_ddot = (-s * (x[2] - x[0]) + c * (x[3] - x[1])) / P["h"]
    return {"x1_ddot": x[0], "y1_ddot": x[1], "theta_ddot": theta_ddot,
            "x2_ddot": x[2], "y2_ddot": x[3], "lam": x[4]}


def _residuals(equations):
    out = []
    for eq in equations:
        difference = sp.Matrix([eq.lhs]) - sp.Matrix([eq.rhs])
        out.extend(difference)
    return out


def _approach1_mistake_y(P):
    equations = list(approach1.equations_of_motion())
    equations[1] = ws1.approach1_y_equation()
    return _generalized_solution(_residuals(equations), P)


def _approach1_mistake_theta_rate(P):
    equations = list(approach1.equations_of_motion())
    partial = approach1.lagrange_terms()[ex1.theta][2]
    Q = approach1.generalized_forces()
    equations[2] = sp.Eq(ws1.approach1_momentum_rate_theta() - partial, Q[2])
    return _generalized_solution(_residuals(equations), P)


def _approach2_mistake_lambda(P):
    """The four right Cartesian equations with λ := the worked solution's closed form."""
    equations = [*approach2.equations_of_motion(), sp.Eq(ex1.lam, ws1.approach2_lambda())]
    return _cartesian_solution(_residuals(equations), P)


def _approach2_mistake_particle2(P):
    """Particle 2's rod force with particle 1's sign, and the constraint c̈ = 0."""
    equations = [*approach2.equations_of_motion()[:2], ws1.approach2_particle2_equation(),
                 approach2.constraint_acceleration()]
    return _cartesian_solution(_residuals(equations), P)


def _newton_euler_residuals(momentum_rate):
    """M V̇ + (a form of Ṁ V) − F with V̇ in Approach 1's accelerations."""
    M, V = sp.Matrix(newton_euler.spatial_inertia()), sp.Matrix(newton_euler.twist())
    V_dot = sp.Matrix(newton_euler.twist_rate())
    return list(M * V_dot + momentum_rate(M, V) - sp.Matrix(newton_euler.wrench()))


def _newton_euler_mistake_ad(P):
    return _generalized_solution(_newton_euler_residuals(ws1.newton_euler_momentum_rate), P)


def _newton_euler_mistake_no_rate(P):
    return _generalized_solution(_newton_euler_residuals(lambda M, V: sp.zeros(3, 1)), P)


_GRAVITY_1 = [
    ("gravity_missing", "gravity missing",
     "Your accelerations are those of the system without gravity: each particle's weight "
     "m_i g acts along −y (in the potential energy V = m1 g y1 + m2 g y2, or as the force "
     "−m_i g e_y).", {"g": 0.0}),
    ("gravity_sign", "gravity with the wrong sign",
     "Your accelerations are those with gravity pointing up: gravity acts along −y, so the "
     "potential energy grows with height, V = +m g y, and the weight is −m g e_y.", "flip"),
]

_MISTAKES_1 = {
    "1a": [
        ("swapped_y_terms", "θ̈ and θ̇² swapped in the y1 equation",
         "In the y1 equation the rod terms come from d/dt of m2 h cos θ θ̇: the product rule "
         "gives a θ̈ term with cos θ and a centripetal θ̇² term with −sin θ. A rod spinning at a "
         "constant rate (θ̈ = 0) still pulls particle 1 round, so a θ̇² term must be there.",
         _approach1_mistake_y),
        ("theta_momentum_rate", "d/dt ∂L/∂θ̇ garbled in the θ equation",
         "Differentiate ∂L/∂θ̇ term by term with the product rule: ẏ1 and ẋ1 become ÿ1 and ẍ1 "
         "with the same trigonometric factors, and each cos θ or sin θ brings a factor θ̇.",
         _approach1_mistake_theta_rate),
    ],
    "1b": [
        ("lambda_sign", "wrong sign on the force term of λ",
         "With q2 = q1 + h (cos θ, sin θ) the rod vector is q1 − q2 = −h (cos θ, sin θ), not "
         "+h (cos θ, sin θ). Physics decides: pull the two particles of a resting rod apart "
         "along it, and the rod must pull them together (tension), not push them apart.",
         _approach2_mistake_lambda),
        ("particle2_rod_sign", "rod force on particle 2 with the wrong sign",
         "The rod pushes or pulls the two particles with equal and opposite forces (Newton's "
         "third law): the multiplier's force on particle 2, λ ∂c/∂q2, is minus its force on "
         "particle 1, λ ∂c/∂q1.", _approach2_mistake_particle2),
    ],
    "1c": [
        ("ad_not_transposed", "−ad_V instead of −ad_Vᵀ",
         "Ṁ V = −ad_Vᵀ (M V): on a momentum — force first, like a wrench — acts the transpose "
         "of ad_V (the coadjoint action); ad_V itself acts on twists.", _newton_euler_mistake_ad),
        ("inertia_rate_missing", "Ṁ V missing",
         "d/dt (M V) = M V̇ + Ṁ V: the spatial inertia about the origin changes as the body "
         "moves, so the term Ṁ V (which equals −ad_Vᵀ M V) belongs in the equations.",
         _newton_euler_mistake_no_rate),
    ],
}


def _exercise1_mistakes(part, P) -> list[dict]:
    out = []
    for key, name, hint, compute in _MISTAKES_1[part]:
        values = compute(P)
        out.append(_mistake(f"{part}.{key}", name, hint, {k: values[k] for k in _Q_DDOT_1}))
    for key, name, hint, change in _GRAVITY_1:
        changes = {"g": -P["g"]} if change == "flip" else {"g": np.zeros_like(P["g"])}
        values = exercise1_reference(P, **changes)
        out.append(_mistake(f"{part}.{key}", name, hint, {k: values[k] for k in _Q_DDOT_1}))
    return out


def _mistake(identifier, name, hint, values) -> dict:
    return {"id": identifier, "name": name, "hint": hint, "values": values}


# =========================================================================== exercise 2
_LINKAGE_KEYS = ("a", "h", "b", "g", "m1", "m2", "m3", "I1", "I2", "I3", "G")
_STATE_KEYS_2 = ("theta", "theta_dot", "theta_ddot", "phi", "phi_dot", "phi_ddot",
                 "psi", "psi_dot", "psi_ddot")


def _crank_angle(rng, lb, margin=0.1):
    """A crank angle inside one of the linkage's assembly intervals, a share ``margin`` of the
    interval away from its ends (the toggles)."""
    intervals = fourbar.grashof(lb).theta_range
    lengths = np.array([hi - lo for lo, hi in intervals])
    lo, hi = intervals[rng.choice(len(intervals), p=lengths / lengths.sum())]
    if (lo, hi) == (-math.pi, math.pi):
        return rng.uniform(lo, hi)
    inset = margin * (hi - lo)
    return rng.uniform(lo + inset, hi - inset)


def _special_crank(rng, special, lb):
    """The crank angle of a special point (:data:`SPECIAL_CRANKS_2`) for the linkage, or None
    when the linkage has no such angle or does not assemble there."""
    if special in ("A2=0", "A1=0"):
        ratio = lb.a / lb.g if special == "A2=0" else lb.g / lb.a
        if not 0.05 < ratio < 0.95:
            return None
        theta = float(rng.choice([-1.0, 1.0])) * math.acos(ratio)
    else:
        theta = {"0": 0.0, "pi/2": math.pi / 2, "-pi/2": -math.pi / 2, "pi": math.pi}[special]
    return theta if fourbar.grashof(lb).contains(theta) else None


def _one_point_2(rng, special=None, branch=None) -> dict:
    """One well-conditioned exercise 2 point: far from toggles (|sin(θ + φ − ψ)| > 0.3) and from
    a horizontal rocker (|sin ψ| > 0.2, where the seed's rocker potential is unbounded). A
    ``special`` point (:data:`SPECIAL_CRANKS_2`) has that crank angle, on the given branch."""
    while True:
        a, h, b, g = rng.uniform(0.6, 3.0, 4)
        masses = rng.uniform(0.5, 3.0, 3)
        try:
            lb = fourbar.FourBar(a, h, b, g, *masses)
        except ValueError:
            continue
        if special is None:
            theta = float(_crank_angle(rng, lb))
            branch = str(rng.choice(fourbar.BRANCHES))
        else:
            theta = _special_crank(rng, special, lb)
            if theta is None:
                continue
        try:
            phi, psi = fourbar.closure(lb, theta, branch)
        except ValueError:  # at the end of the assembly range, to rounding
            continue
        if abs(math.sin(theta + phi - psi)) < 0.3 or abs(math.sin(psi)) < 0.2:
            continue
        inertias = masses * np.array([a, h, b]) ** 2 / 12 * rng.uniform(0.5, 1.5, 3)
        lb = fourbar.FourBar(a, h, b, g, *masses, *inertias, G=rng.uniform(5.0, 15.0))
        theta_dot, theta_ddot = float(_signed(rng, 1, 0.5, 3.0)[0]), rng.uniform(-5.0, 5.0)
        state = fourbar.inverse_dynamics(lb, theta, theta_dot, theta_ddot, branch)
        point = {k: getattr(lb, k) for k in _LINKAGE_KEYS} | {"branch": branch}
        point |= {"theta": theta, "theta_dot": theta_dot, "theta_ddot": theta_ddot}
        point |= {k: float(state[k]) for k in _STATE_KEYS_2[3:]}
        return point


def exercise2_points(rng, n) -> dict:
    """n seeded exercise 2 points, each with its own linkage, and then the special points
    (:data:`SPECIAL_CRANKS_2`, each on both branches), as columns."""
    rows = [_one_point_2(rng) for _ in range(n)]
    rows += [_one_point_2(rng, special, branch) for special in SPECIAL_CRANKS_2
             for branch in fourbar.BRANCHES]
    return {k: [row[k] for row in rows] if k == "branch" else np.array([row[k] for row in rows])
            for k in rows[0]}


def _linkages(P, model, **changes):
    """The FourBar of each point: ``rigid`` with the point's inertias, ``point_mass`` without,
    ``uniform_rod`` with I_i = m_i L_i²/12 (:meth:`lib.fourbar.FourBar.uniform_rods`)."""
    out = []
    for i in range(len(P["theta"])):
        values = {k: float(P[k][i]) for k in _LINKAGE_KEYS}
        if model == "point_mass":
            values |= {"I1": 0.0, "I2": 0.0, "I3": 0.0}
        elif model == "uniform_rod":
            rods = fourbar.FourBar.uniform_rods(*(values[k] for k in ("a", "h", "b", "g", "m1",
                                                                       "m2", "m3")))
            values |= {"I1": rods.I1, "I2": rods.I2, "I3": rods.I3}
        values |= {k: float(v[i]) if np.ndim(v) else v for k, v in changes.items()}
        out.append(fourbar.FourBar(**values))
    return out


def _per_point(P, model, evaluate, **changes) -> dict:
    """Stack ``evaluate(lb, θ, θ̇, θ̈, branch) -> dict`` over the points."""
    rows = [evaluate(lb, float(P["theta"][i]), float(P["theta_dot"][i]),
                     float(P["theta_ddot"][i]), P["branch"][i])
            for i, lb in enumerate(_linkages(P, model, **changes))]
    return {k: np.array([row[k] for row in rows]) for k in rows[0]}


def _inverse(lb, theta, theta_dot, theta_ddot, branch):
    r = fourbar.inverse_dynamics(lb, theta, theta_dot, theta_ddot, branch)
    out = {"tau": float(r["tau"])}
    for pin in "OABC":
        out[f"F_{pin}x"], out[f"F_{pin}y"] = (float(v) for v in r[f"F_{pin}"])
    return out


def exercise2_reference(P, model, **changes) -> dict:
    """τ and the pin forces from :func:`lib.fourbar.inverse_dynamics` at every point."""
    return _per_point(P, model, _inverse, **changes)


def _state_symbols():
    return [sp.Symbol(k, real=True) for k in _STATE_KEYS_2]


def _at_points(exprs, P, model) -> list[np.ndarray]:
    """Expressions in θ, φ, ψ, their rates and the linkage constants, evaluated at every point
    (vectorised over the points' different linkages)."""
    coordinates = (S.theta, S.phi, S.psi)
    plain = [to_plain(sp.sympify(e), coordinates) for e in exprs]
    f = sp.lambdify([_state_symbols(), fourbar.PARAMETERS], plain, modules="numpy")
    params = [_inertias(P, model)[k] if k.startswith("I") else P[k]
              for k in (s.name for s in fourbar.PARAMETERS)]
    n = len(P["theta"])
    return [np.broadcast_to(np.asarray(v, float), (n,)) + 0.0
            for v in f([P[k] for k in _STATE_KEYS_2], params)]


def _inertias(P, model) -> dict:
    """I1, I2, I3 at every point in a model (see :data:`MODELS_2`)."""
    if model == "rigid":
        return {k: P[k] for k in ("I1", "I2", "I3")}
    if model == "point_mass":
        return {k: np.zeros_like(P["theta"]) for k in ("I1", "I2", "I3")}
    return {f"I{i}": P[f"m{i}"] * P[length] ** 2 / 12
            for i, length in ((1, "a"), (2, "h"), (3, "b"))}


def _rate_along(expr):
    """d/dθ along the closure of an expression in θ, φ, ψ: its time derivative over θ̇."""
    return sp.diff(expr, t) / S.theta.diff(t)


def _torque_rocker_potential(P, model):
    extra = ws2.seed_potential_energy() - fourbar.potential_energy()
    (delta,) = _at_points([_rate_along(extra)], P, model)
    return exercise2_reference(P, model)["tau"] + delta


def _torque_half_inertia(P, model):
    def evaluate(lb, theta, theta_dot, theta_ddot, branch):
        M, dM, dV = fourbar.generalized_dynamics(lb, theta, branch)
        return {"tau": (M * theta_ddot + dM / 2 * theta_dot**2) / 2 + dV}

    return _per_point(P, model, evaluate)["tau"]


def _torque_partial_derivatives(P, model):
    """Right M and V, but ∂/∂θ with φ and ψ held fixed."""
    M, V = fourbar.generalized_inertia(), fourbar.potential_energy()
    thd, thdd = S.theta.diff(t), S.theta.diff(t, 2)
    (tau,) = _at_points([M * thdd + M.diff(S.theta) / 2 * thd**2 + V.diff(S.theta)], P, model)
    return tau


def _torque_rocker_ratio(P, model):
    """The one-coordinate model with the worked solution's D1 for dψ/dθ everywhere."""
    D1 = ws2.seed_velocity_ratios()[0]
    dphi = fourbar.velocity_ratios()[0]
    M = fourbar.generalized_inertia(in_ratios=True).xreplace({fourbar.DPHI: dphi,
                                                              fourbar.DPSI: D1})
    V = fourbar.potential_energy()
    V_prime = V.diff(S.theta) + V.diff(S.phi) * dphi + V.diff(S.psi) * D1
    thd, thdd = S.theta.diff(t), S.theta.diff(t, 2)
    (tau,) = _at_points([M * thdd + _rate_along(M) / 2 * thd**2 + V_prime], P, model)
    return tau


def _torque_of(expr):
    return lambda P, model: _at_points([expr()], P, model)[0]


_MISTAKES_2A = [
    ("rocker_potential", "the rocker's potential energy m3 G b/(2 sin ψ)",
     "The rocker's centre of mass is at height (b/2) sin ψ, so its potential energy is "
     "m3 G (b/2) sin ψ: the sine multiplies, it does not divide.", _torque_rocker_potential),
    ("half_inertia", "M = T/θ̇² (a factor 2)",
     "With L = ½ M θ̇² − V, the kinetic energy T = ½ M θ̇² needs M = 2T/θ̇²; with M = T/θ̇² "
     "every inertial term of τ is half as large.", _torque_half_inertia),
    ("chain_rule", "partial instead of total derivatives in θ",
     "θ moves φ and ψ: along the closure M' and V' are total derivatives, "
     "d/dθ = ∂/∂θ + φ' ∂/∂φ + ψ' ∂/∂ψ, not the partial derivatives with φ and ψ held fixed.",
     _torque_partial_derivatives),
    ("velocity_ratio", "wrong rocker velocity ratio dψ/dθ (sin θ for sin φ)",
     "Dot the velocity loop with the coupler's direction: the coupler term drops out and the "
     "sine of the crank–coupler angle φ — not of the crank angle θ — multiplies a θ̇.",
     _torque_rocker_ratio),
    ("printed_torque", "the worked solution's printed FullSimplify[τ]",
     "This is the worked solution's printed torque: its derivatives in θ are explicit partial "
     "ones — the chain-rule terms through φ(θ) and ψ(θ) are missing — on top of its inertia "
     "and potential-energy errors.", _torque_of(ws2.seed_printed_torque)),
    ("seed_torque", "the worked solution's τ (half M, the ratio D1, the rocker potential)",
     "This is the torque of the worked solution's own session: M = T/θ̇² is half the "
     "generalized inertia, its rocker ratio D1 has sin θ where sin φ belongs, and its rocker "
     "potential divides by sin ψ.", _torque_of(ws2.seed_torque)),
]

_GRAVITY_2 = [
    ("gravity_missing", "gravity missing",
     "Your values are those without gravity: each link's weight m_i G acts along −y at its "
     "midpoint.", lambda P: {"G": np.zeros_like(P["G"])}),
    ("gravity_sign", "gravity with the wrong sign",
     "Your values are those with gravity pointing up: gravity acts along −y, V = +m G y.",
     lambda P: {"G": -P["G"]}),
]

_NE_NAMES = {
    "same_sign_pins": "broken action–reaction: the same pin force with the same sign on both "
                      "links",
    "coupler_acceleration": "the coupler's twist rate without its φ̈ terms",
    "rocker_twist": "the rocker's twist as if it turned about O",
    "inertia_dot_corner": "Ṁ with a zero corner",
    "moment_at_C": "the moment of the pin force at C",
    "rocker_gravity_sign": "the rocker's weight with the wrong sign",
}
_NE_HINTS = {
    "same_sign_pins": "Newton's third law: if link 1 feels −F_A at A, link 2 feels +F_A there "
                      "(and likewise at B). The same unknown with the same sign on both links "
                      "of a pin breaks action–reaction.",
}


def _variant(mistakes):
    def evaluate(lb, theta, theta_dot, theta_ddot, branch):
        _, _, x = ws2.newton_euler_variant(lb, theta, theta_dot, theta_ddot, branch, mistakes)
        return dict(zip(_PINS, x[:8], strict=True)) | {"tau": x[8]}

    return evaluate


def _seed_system(lb, theta, theta_dot, theta_ddot, branch):
    _, _, x = ws2.seed_newton_euler_system(lb, theta, theta_dot, theta_ddot, branch)
    return dict(zip(_PINS, x[:8], strict=True)) | {"tau": x[8]}


def _exercise2_mistakes(part, P) -> list[dict]:
    models = MODELS_2
    out = []
    if part == "2a":
        for key, name, hint, compute in _MISTAKES_2A:
            out.append(_mistake(f"2a.{key}", name, hint,
                                {m: {"tau": compute(P, m)} for m in models}))
    else:
        for key in ws2.NE_MISTAKES:
            hint = _NE_HINTS.get(key, ws2.NE_MISTAKES[key][0].upper() + ws2.NE_MISTAKES[key][1:]
                                 + ".")
            values = {m: _per_point(P, m, _variant((key,))) for m in models}
            out.append(_mistake(f"2b.{key}", _NE_NAMES[key], hint, values))
        values = {m: _per_point(P, m, _seed_system) for m in models}
        out.append(_mistake("2b.seed_system", "the worked solution's 9×9 system",
                            "These are the values of the worked solution's Newton–Euler "
                            "system, with all of its mistakes at once: broken action–reaction "
                            "at A and B, the coupler's and the rocker's twists, Ṁ's corner, "
                            "the moment at C and the rocker's weight.", values))
    outputs = ("tau",) if part == "2a" else _OUTPUTS_2
    for key, name, hint, change in _GRAVITY_2:
        values = {m: {k: v for k, v in exercise2_reference(P, m, **change(P)).items()
                      if k in outputs} for m in models}
        out.append(_mistake(f"{part}.{key}", name, hint, values))
    return out


# =========================================================================== the file
def _rounded(value):
    """JSON-ready: arrays as lists of floats rounded to DIGITS significant digits."""
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)) and value and isinstance(value[0], (str, dict)):
        return [_rounded(v) for v in value]
    if isinstance(value, (list, tuple, np.ndarray)):
        return [float(f"{float(x):.{DIGITS}g}") for x in np.ravel(value)]
    if isinstance(value, (float, np.floating)):
        return float(f"{float(value):.{DIGITS}g}")
    return value


@cache
def build(seed: int = SEED) -> dict:
    """The fingerprints: seeded points, the reference's values there, and the mistakes'."""
    rng = np.random.default_rng(seed)
    P1 = exercise1_points(rng, POINTS_1)
    P2 = exercise2_points(rng, POINTS_2)
    parts = {part: {"exercise": 1, "mistakes": _exercise1_mistakes(part, P1)}
             for part in ("1a", "1b", "1c")}
    for part in ("1d", "1e"):
        parts[part] = {"exercise": 1, "identity_points": IDENTITY_POINTS,
                       "identity_seed": IDENTITY_SEED}
    for part in ("2a", "2b"):
        parts[part] = {"exercise": 2, "mistakes": _exercise2_mistakes(part, P2)}
    data = {
        "about": "Fingerprints of the homework's reference answers: values at seeded points, "
                 "no expressions. Generated by `python -m lib.grading.fingerprints`; do not "
                 "edit by hand.",
        "format": 1,
        "seed": seed,
        "tolerance": TOLERANCE,
        "exercise1": {"points": P1, "reference": exercise1_reference(P1)},
        "exercise2": {"points": P2,
                      "reference": {m: exercise2_reference(P2, m) for m in MODELS_2}},
        "parts": parts,
    }
    return _rounded(data)


def _text(data) -> str:
    return json.dumps(data, ensure_ascii=False, separators=(",", ":")) + "\n"


def write(path: Path = PATH, seed: int = SEED) -> Path:
    """Build the fingerprints and write them to ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(_text(build(seed)), encoding="utf-8")
    return path


def differences(on_disk, fresh, where="", rtol=1e-9) -> list[str]:
    """Where two fingerprint structures differ (numbers to a relative ``rtol``, for rounding
    in the last digit on another machine's BLAS)."""
    if isinstance(fresh, dict):
        if not isinstance(on_disk, dict) or on_disk.keys() != fresh.keys():
            return [f"{where or 'top'}: keys differ"]
        return [d for k in fresh for d in differences(on_disk[k], fresh[k], f"{where}/{k}", rtol)]
    if isinstance(fresh, list):
        if not isinstance(on_disk, list) or len(on_disk) != len(fresh):
            return [f"{where}: lengths differ"]
        return [d for i, (a, b) in enumerate(zip(on_disk, fresh, strict=True))
                for d in differences(a, b, f"{where}[{i}]", rtol)]
    if isinstance(fresh, float) and isinstance(on_disk, (int, float)):
        ok = math.isclose(on_disk, fresh, rel_tol=rtol, abs_tol=1e-300)
        return [] if ok else [f"{where}: {on_disk!r} != {fresh!r}"]
    return [] if on_disk == fresh else [f"{where}: {on_disk!r} != {fresh!r}"]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m lib.grading.fingerprints",
                                     description="Write the graded checks' fingerprints.")
    parser.add_argument("--check", action="store_true",
                        help="do not write: exit 1 if the file differs from a fresh build")
    parser.add_argument("--out", type=Path, default=PATH, help=f"the file (default {PATH})")
    args = parser.parse_args(argv)
    if args.check:
        try:
            on_disk = json.loads(args.out.read_text(encoding="utf-8"))
        except (OSError, ValueError) as error:
            print(f"{args.out}: cannot read it ({error}); run python -m lib.grading.fingerprints")
            return 1
        found = differences(on_disk, build())
        if found:
            print(f"{args.out} differs from a fresh build ({len(found)} differences), e.g.:")
            print("\n".join(found[:10]))
            return 1
        print(f"{args.out} is up to date")
        return 0
    path = write(args.out)
    print(f"wrote {path} ({path.stat().st_size / 1000:.0f} kB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
