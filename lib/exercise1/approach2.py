"""Exercise 1, part (b): Euler–Lagrange in Cartesian coordinates with a Lagrange multiplier.

Both particles keep their own coordinates, q1 = (x1, y1) and q2 = (x2, y2); the rod is not
built into the coordinates but imposed as a holonomic constraint,

    c(q1, q2) = (q1 − q2)ᵀ(q1 − q2) − h² = 0,

added to the Lagrangian with a multiplier λ(t): L̄ = T − V + λ c. The sign is the book's
convention (the homework's): with it, the rod pulls on particle 1 with 2λ(q1 − q2), so λ < 0
is tension. Each function below is one step of the derivation, as the chapter shows it; all
return sympy objects in the symbols of :mod:`lib.symbols`:

>>> from lib.exercise1 import approach2
>>> approach2.rod_force()[0].T
Matrix([[2*(x1(t) - x2(t))*lambda(t), 2*(y1(t) - y2(t))*lambda(t)]])

The four Euler–Lagrange equations d/dt(∂L̄/∂q̇) − ∂L̄/∂q = f contain five unknowns, q̈1, q̈2 and
λ; the constraint differentiated twice (:func:`constraint_acceleration`) is the fifth equation.
:func:`multiplier` solves them for λ by hand, as the homework does, and :func:`accelerations`
evaluates the solution numerically.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp

from lib.exercise1 import system
from lib.symbols import ex1, t, to_plain

__all__ = [
    "ALPHA",
    "BETA",
    "CARTESIAN_ARGUMENTS",
    "COORDINATES",
    "ROD_TENSION",
    "acceleration_function",
    "acceleration_system",
    "accelerations",
    "angular_acceleration",
    "applied_forces",
    "augmented_lagrangian",
    "cartesian_acceleration_function",
    "cartesian_accelerations",
    "constraint",
    "constraint_acceleration",
    "constraint_jacobian",
    "constraint_rate",
    "equations_of_motion",
    "equations_with_multiplier",
    "equations_with_tension",
    "lagrange_terms",
    "multiplier",
    "multiplier_equation",
    "multiplier_in_theta",
    "numeric_accelerations",
    "numeric_cartesian_accelerations",
    "relative_acceleration",
    "rod_force",
    "rod_kinematics",
    "rod_tension",
    "stabilized_constraint_acceleration",
    "vector_equations",
]

#: The Cartesian coordinates of Approach 2, in the order of every vector and matrix here.
COORDINATES = ex1.cartesian
_q = sp.Matrix(COORDINATES)
_q_dot = _q.diff(t)
_q_ddot = _q_dot.diff(t)
_rod = ex1.q1 - ex1.q2  # q1 − q2, from particle 2 to particle 1
_s, _c = sp.sin(ex1.theta), sp.cos(ex1.theta)
_u = sp.Matrix([_c, _s])  # unit vector along the rod, from particle 1 to particle 2
#: S, the rod's tension (its pull on each particle, along the rod): S = −2hλ, positive in tension.
ROD_TENSION = sp.Symbol("S", real=True)


def _collect_multiplier(expr) -> sp.Expr:
    """expr = a + b λ, written with the coefficient b factored (for display)."""
    expr = sp.expand(expr)
    b = expr.coeff(ex1.lam)
    return sp.expand(expr - b * ex1.lam) + sp.factor(b) * ex1.lam


def constraint() -> sp.Expr:
    """c = (q1 − q2)ᵀ(q1 − q2) − h², zero when the particles are a rod's length apart."""
    return _rod.dot(_rod) - ex1.h**2


def constraint_rate() -> sp.Expr:
    """ċ = 2 (q1 − q2)ᵀ(q̇1 − q̇2): zero along every motion that keeps c = 0."""
    return constraint().diff(t)


def constraint_jacobian() -> sp.ImmutableMatrix:
    """G = ∂c/∂q (1 × 4) in q = (x1, y1, x2, y2): ċ = G q̇, and the rod forces are Gᵀλ.

    >>> constraint_jacobian()
    Matrix([[2*x1(t) - 2*x2(t), 2*y1(t) - 2*y2(t), -2*x1(t) + 2*x2(t), -2*y1(t) + 2*y2(t)]])
    """
    return sp.ImmutableMatrix(sp.Matrix([constraint()]).jacobian(_q))


@cache
def constraint_acceleration() -> sp.Eq:
    """c̈ = 0 rearranged with the accelerations on the left:

    (q1 − q2)ᵀ(q̈1 − q̈2) = −(q̇1 − q̇2)ᵀ(q̇1 − q̇2).

    The right side is minus the squared relative speed: the relative acceleration must have
    a component towards the other particle (a centripetal one) to keep the distance fixed.

    >>> constraint_acceleration().rhs.subs({ex1.x2.diff(t): 0, ex1.y2.diff(t): 0})
    -Derivative(x1(t), t)**2 - Derivative(y1(t), t)**2
    """
    half = sp.factor_terms(constraint().diff(t, 2) / 2)
    velocity_terms, with_accelerations = half.as_independent(*_q_ddot)
    return sp.Eq(with_accelerations, -velocity_terms)


@cache
def augmented_lagrangian() -> sp.Expr:
    """L̄ = T − V + λ c with T = ½ m1 |q̇1|² + ½ m2 |q̇2|² and V = m1 g y1 + m2 g y2."""
    return system.kinetic_energy() - system.potential_energy() + ex1.lam * constraint()


def applied_forces() -> sp.ImmutableMatrix:
    """The generalized forces of the Cartesian coordinates: the applied forces themselves,
    (f1x, f1y, f2x, f2y), since δq1 and δq2 are the particles' own displacements."""
    return sp.ImmutableMatrix([*ex1.f1, *ex1.f2])


@cache
def lagrange_terms() -> dict:
    """For each coordinate q_i: (∂L̄/∂q̇_i, d/dt ∂L̄/∂q̇_i, ∂L̄/∂q_i), keyed by the coordinate.

    The multiplier enters only the ∂L̄/∂q_i, through λ ∂c/∂q_i:

    >>> lagrange_terms()[ex1.x2][2]
    2*(-x1(t) + x2(t))*lambda(t)
    """
    L = augmented_lagrangian()
    terms = {}
    for q, q_dot in zip(COORDINATES, _q_dot, strict=True):
        momentum = sp.factor_terms(sp.expand(L.diff(q_dot)))
        terms[q] = (momentum, momentum.diff(t), sp.factor_terms(L.diff(q)))
    return terms


@cache
def equations_of_motion() -> tuple[sp.Eq, ...]:
    """The four Euler–Lagrange equations d/dt(∂L̄/∂q̇_i) − ∂L̄/∂q_i = f_i (with λ unknown)."""
    f = applied_forces()
    return tuple(
        sp.Eq(sp.factor_terms(sp.expand(d_dt - partial)), f[i])
        for i, (_, d_dt, partial) in enumerate(lagrange_terms().values())
    )


@cache
def vector_equations() -> tuple[sp.Eq, sp.Eq]:
    """The four equations as two for the particles, solved for m_i q̈_i:

    m1 q̈1 = f1 + 2λ(q1 − q2) − m1 g e_y,   m2 q̈2 = f2 − 2λ(q1 − q2) − m2 g e_y.
    """
    equations = equations_of_motion()
    out = []
    for mass, rows in ((ex1.m1, (0, 1)), (ex1.m2, (2, 3))):
        inertia = sp.Matrix([mass * _q_ddot[i] for i in rows])
        # each lhs is m q̈_i + (the rest); move the rest to the right
        rest = sp.Matrix([equations[i].lhs for i in rows]) - inertia
        rhs = sp.Matrix([equations[i].rhs for i in rows]) - rest
        rhs = rhs.applyfunc(_collect_multiplier)
        out.append(sp.Eq(sp.ImmutableMatrix(inertia), sp.ImmutableMatrix(rhs)))
    return tuple(out)


@cache
def rod_force() -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """The constraint forces: the terms of ∂L̄/∂q1 and ∂L̄/∂q2 that contain λ, λ ∂c/∂q_i,

    on particle 1: 2λ(q1 − q2);   on particle 2: −2λ(q1 − q2) (equal and opposite).

    Both lie along the rod. λ < 0 is tension: particle 1 is pulled towards particle 2.
    """
    terms = lagrange_terms()
    forces = [sp.factor_terms(sp.expand(terms[q][2]).coeff(ex1.lam) * ex1.lam)
              for q in COORDINATES]
    return sp.ImmutableMatrix(forces[:2]), sp.ImmutableMatrix(forces[2:])


def _particle_accelerations() -> tuple[sp.Matrix, sp.Matrix]:
    """q̈1 and q̈2 from the vector equations, with λ still unknown."""
    first, second = vector_equations()
    return sp.Matrix(first.rhs) / ex1.m1, sp.Matrix(second.rhs) / ex1.m2


@cache
def relative_acceleration() -> sp.ImmutableMatrix:
    """q̈1 − q̈2 = f1/m1 − f2/m2 + 2λ (1/m1 + 1/m2)(q1 − q2).

    The difference of the two vector equations (each divided by its mass). Gravity gives both
    particles the same acceleration −g e_y, which cancels here.
    """
    q1_ddot, q2_ddot = _particle_accelerations()
    return sp.ImmutableMatrix((q1_ddot - q2_ddot).applyfunc(_collect_multiplier))


@cache
def multiplier() -> sp.Expr:
    """λ in Cartesian form. Substituting q̈1 − q̈2 from :func:`relative_acceleration` into
    (q1 − q2)ᵀ(q̈1 − q̈2) = −|q̇1 − q̇2|² (:func:`constraint_acceleration`) gives an equation
    linear in λ whose coefficient contains |q1 − q2|², which is h² by the constraint:

    λ = −[m1 m2 |q̇1 − q̇2|² + (q1 − q2)ᵀ(m2 f1 − m1 f2)] / (2 h² (m1 + m2)).

    >>> sp.Matrix([multiplier()]).jacobian([ex1.f1x, ex1.f2x])
    Matrix([[-m2*(x1(t) - x2(t))/(2*h**2*(m1 + m2)), m1*(x1(t) - x2(t))/(2*h**2*(m1 + m2))]])
    """
    # q̈1 − q̈2 is known as a whole: substitute it for q̈1, with q̈2 = 0
    accelerations = dict(zip(_q_ddot[:2], relative_acceleration(), strict=True))
    accelerations |= dict.fromkeys(_q_ddot[2:], 0)
    equation = constraint_acceleration()
    residual = (equation.lhs - equation.rhs).subs(accelerations)
    # in the relative position D = q1 − q2 and velocity V = q̇1 − q̇2 (plain symbols) ...
    D = sp.symbols("D_x D_y", real=True)
    V = sp.symbols("V_x V_y", real=True)
    relative = [(ex1.q1.diff(t)[i], ex1.q2.diff(t)[i] + V[i]) for i in (0, 1)]
    relative += [(ex1.q1[i], ex1.q2[i] + D[i]) for i in (0, 1)]
    residual = sp.expand(residual.subs(relative))
    # ... and on the constraint, |D|² = h²
    residual = sp.expand(residual.subs(D[1] ** 2, ex1.h**2 - D[0] ** 2))
    (lam,) = sp.solve(residual, ex1.lam)
    numerator, denominator = sp.fraction(sp.factor(lam))
    grouped = sp.collect(sp.expand(-numerator), D, evaluate=False)
    numerator = sp.Add(*(sp.factor(value) * key for key, value in grouped.items()))
    back = {D[i]: _rod[i] for i in (0, 1)} | {V[i]: _rod.diff(t)[i] for i in (0, 1)}
    return -numerator.subs(back) / denominator


@cache
def multiplier_equation() -> sp.Eq:
    """The one equation λ solves: (q1 − q2)ᵀ times :func:`relative_acceleration`, put into
    :func:`constraint_acceleration`, with |q1 − q2|² = h² (the constraint):

    (q1 − q2)ᵀ(f1/m1 − f2/m2) + 2 h² (1/m1 + 1/m2) λ = −|q̇1 − q̇2|².

    >>> multiplier_equation().lhs.coeff(ex1.lam)
    2*h**2*(m1 + m2)/(m1*m2)
    """
    relative = relative_acceleration()
    per_lambda = relative.applyfunc(lambda e: sp.expand(e).coeff(ex1.lam))
    free = (sp.Matrix(relative) - per_lambda * ex1.lam).applyfunc(sp.expand)
    # (q1 − q2)ᵀ(2λ(1/m1 + 1/m2)(q1 − q2)) = 2λ(1/m1 + 1/m2)|q1 − q2|², and |q1 − q2|² = h²
    coefficient = sp.factor(sp.cancel(_rod.dot(per_lambda) / _rod.dot(_rod)))
    forces = sp.Add(*(d * a for d, a in zip(_rod, free, strict=True)))
    return sp.Eq(forces + coefficient * ex1.h**2 * ex1.lam, constraint_acceleration().rhs)


def _theta_map() -> list:
    """q2, q̇2 by the coordinate map q2 = q1 + h (cos θ, sin θ), highest derivatives first."""
    q2 = ex1.q2_of(ex1.q1, ex1.theta)
    q2_dot = q2.diff(t)
    return [
        (ex1.x2.diff(t), q2_dot[0]), (ex1.y2.diff(t), q2_dot[1]),
        (ex1.x2, q2[0]), (ex1.y2, q2[1]),
    ]


def _by_coordinate_map(expr) -> sp.Expr:
    """expr with q2 and q̇2 by the coordinate map, simplified with sin²θ = 1 − cos²θ (so that
    |q1 − q2|² = h² and the coordinates of particle 1 cancel exactly)."""
    expr = sp.factor(sp.sympify(expr).subs(_theta_map()))
    return sp.factor(expr.subs(_s**2, 1 - _c**2))


@cache
def multiplier_in_theta() -> sp.Expr:
    """λ with q2 − q1 = h (cos θ, sin θ) and q̇2 − q̇1 = h θ̇ (−sin θ, cos θ):

    λ = −m1 m2 θ̇² / (2(m1 + m2))
        + [cos θ (m2 f1x − m1 f2x) + sin θ (m2 f1y − m1 f2y)] / (2 h (m1 + m2)),

    returned as the sum of these two terms, the spin term and the applied forces' term.

    >>> multiplier_in_theta().subs(ex1.theta.diff(t), 0).subs(ex1.theta, 0)
    (f_1x*m2 - f_2x*m1)/(2*h*(m1 + m2))
    """
    lam = sp.expand(sp.trigsimp(sp.expand(multiplier().subs(_theta_map()))))
    forces, spin = lam.as_independent(ex1.theta.diff(t))
    numerator, denominator = sp.fraction(sp.together(forces))
    along = sp.collect(sp.expand(numerator), [_c, _s], evaluate=False)
    forces = sp.Add(*(sp.factor(v) * k for k, v in along.items())) / sp.factor(denominator)
    return sp.Add(sp.factor(spin), forces, evaluate=False)


@cache
def equations_with_multiplier() -> tuple[sp.Eq, sp.Eq]:
    """The vector equations with λ from :func:`multiplier_in_theta` and the rod direction
    q1 − q2 = −h u, u = (cos θ, sin θ): with T = −2 h λ, the rod's pull along it,

    m1 q̈1 = f1 + T u − m1 g e_y,   m2 q̈2 = f2 − T u − m2 g e_y,
    T = [m1 m2 h θ̇² − cos θ (m2 f1x − m1 f2x) − sin θ (m2 f1y − m1 f2y)] / (m1 + m2).
    """
    on_1 = rod_force()[0].subs(_theta_map())
    pull = sp.trigsimp(sp.expand(_u.dot(on_1)))  # the rod force on 1 is pull · u
    per_lambda = sp.cancel(pull / ex1.lam)  # −2h
    pull = sp.Add(*(per_lambda * term for term in multiplier_in_theta().args))
    out = []
    for eq, rod, sign in zip(vector_equations(), rod_force(), (1, -1), strict=True):
        along = sp.Matrix([sp.Mul(sign, pull, component, evaluate=False) for component in _u])
        rhs = sp.expand(eq.rhs - rod) + along
        out.append(sp.Eq(eq.lhs, sp.ImmutableMatrix(rhs)))
    return tuple(out)


@cache
def rod_tension() -> sp.Expr:
    """S = −2hλ, the rod's tension (:data:`ROD_TENSION`: its pull on each particle towards the
    other; S < 0 is compression), with λ from :func:`multiplier_in_theta`:

    S = [m1 m2 h θ̇² − cos θ (m2 f1x − m1 f2x) − sin θ (m2 f1y − m1 f2y)] / (m1 + m2).

    >>> rod_tension().subs({ex1.f1x: 0, ex1.f1y: 0, ex1.f2x: 0, ex1.f2y: 0})
    h*m1*m2*Derivative(theta(t), t)**2/(m1 + m2)
    """
    lam = multiplier_in_theta()
    numerator, denominator = sp.fraction(sp.factor(sp.together(-2 * ex1.h * lam)))
    grouped = sp.collect(sp.expand(numerator), [_c, _s], evaluate=False)
    # the forces' terms as −cos θ (m2 f1x − m1 f2x): the λ of :func:`multiplier_in_theta`
    numerator = sp.Add(*(sp.Mul(-1, sp.factor(-v), k) if k != 1 else v
                         for k, v in grouped.items()))
    return numerator / denominator


@cache
def equations_with_tension() -> tuple[sp.Eq, sp.Eq]:
    """The vector equations with the rod force written by the tension S (:data:`ROD_TENSION`)
    and u = (cos θ, sin θ), the direction from particle 1 to particle 2:

    m1 q̈1 = f1 + S u − m1 g e_y,   m2 q̈2 = f2 − S u − m2 g e_y,

    with S = :func:`rod_tension` (:func:`equations_with_multiplier` has it substituted).

    >>> equations_with_tension()[1].rhs[0]
    -S*cos(theta(t)) + f_2x
    """
    out = []
    for eq, rod in zip(vector_equations(), rod_force(), strict=True):
        along = rod.subs(_theta_map()).applyfunc(sp.trigsimp)  # ∓2hλ u
        rhs = sp.expand(eq.rhs - rod) + along.subs(ex1.lam, -ROD_TENSION / (2 * ex1.h))
        out.append(sp.Eq(eq.lhs, sp.ImmutableMatrix(sp.expand(rhs))))
    return tuple(out)


@cache
def acceleration_system() -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """(A, b) of the linear system A (q̈1, q̈2, λ) = b that index reduction leaves: the four
    Euler–Lagrange equations and c̈ = G q̈ + Ġ q̇ = 0 (G = :func:`constraint_jacobian`),

    [[M, −Gᵀ], [G, 0]] (q̈, λ) = (f − ∂V/∂q, −Ġ q̇),   M = diag(m1, m1, m2, m2).

    >>> acceleration_system()[0][4, 4], acceleration_system()[0][0, 4]
    (0, -2*(x1(t) - x2(t)))
    """
    unknowns = [*_q_ddot, ex1.lam]
    equations = [eq.lhs - eq.rhs for eq in equations_of_motion()]
    equations.append(constraint().diff(t, 2))
    A, b = sp.linear_eq_to_matrix([sp.expand(e) for e in equations], unknowns)
    return sp.ImmutableMatrix(A.applyfunc(sp.factor)), sp.ImmutableMatrix(
        b.applyfunc(sp.factor))


@cache
def rod_kinematics() -> sp.ImmutableMatrix:
    """q̈2 − q̈1 = d²/dt² h (cos θ, sin θ) = h (−sin θ θ̈ − cos θ θ̇², cos θ θ̈ − sin θ θ̇²)."""
    return sp.ImmutableMatrix((ex1.q2_of(ex1.q1, ex1.theta) - ex1.q1).diff(t, 2))


@cache
def angular_acceleration() -> sp.Expr:
    """θ̈ from the particles' accelerations. In :func:`rod_kinematics`,
    q̈2 − q̈1 = h θ̈ n − h θ̇² u with u = (cos θ, sin θ) along the rod and n = (−sin θ, cos θ)
    across it: projecting on n removes the centripetal term (nᵀu = 0) and leaves h θ̈ (nᵀn = 1),

    θ̈ = nᵀ(q̈2 − q̈1) / h.

    >>> angular_acceleration().subs(ex1.theta, 0)  # the rod along +x: θ̈ = (ÿ2 − ÿ1)/h
    (-Derivative(y1(t), (t, 2)) + Derivative(y2(t), (t, 2)))/h
    """
    normal = sp.Matrix([-sp.sin(ex1.theta), sp.cos(ex1.theta)])
    return normal.dot(ex1.q2.diff(t, 2) - ex1.q1.diff(t, 2)) / ex1.h


_NAMES = ("x1_ddot", "y1_ddot", "theta_ddot", "x2_ddot", "y2_ddot", "lam")


@cache
def numeric_accelerations() -> tuple:
    """(ẍ1, ÿ1, θ̈, ẍ2, ÿ2), λ and the rod's force on particle 1 (x, y)
    solved from the four Cartesian equations and c̈ = 0, in the plain variables of
    :data:`lib.exercise1.system.PLAIN_ARGUMENTS`: what :func:`accelerations` evaluates
    (lambdified once, :func:`acceleration_function`) and what the book's browser code is
    printed from (:mod:`lib.book.javascript`). Cached."""
    # the four Euler–Lagrange equations and c̈ = 0, linear in (q̈1, q̈2, λ)
    unknowns = [*_q_ddot, ex1.lam]
    equations = [eq.lhs - eq.rhs for eq in (*equations_of_motion(), constraint_acceleration())]
    A, b = sp.linear_eq_to_matrix([sp.expand(e) for e in equations], unknowns)
    # the state is given in (x1, y1, θ): put q2 and q̇2 there by the coordinate map
    solution = [_by_coordinate_map(s) for s in A.LUsolve(b)]
    values = dict(zip(unknowns, solution, strict=True))
    theta_ddot = _by_coordinate_map(angular_acceleration().subs(values))
    rod = [_by_coordinate_map(f.subs(values)) for f in rod_force()[0]]
    expressions = [*solution[:2], theta_ddot, *solution[2:], *rod]
    return tuple(to_plain(sp.Matrix(expressions), ex1.generalized))


@cache
def acceleration_function():
    """:func:`numeric_accelerations` lambdified once (cached): ``f(*PLAIN_ARGUMENTS)``. It
    checks nothing; :func:`accelerations` checks the inputs and names the results."""
    return system.lambdify_plain(numeric_accelerations())


def accelerations(params, state, forces) -> dict:
    """(ẍ1, ÿ1, θ̈, ẍ2, ÿ2), λ and the rod's force on particle 1 from Approach 2's own equations:
    the four Cartesian Euler–Lagrange equations and c̈ = 0, solved for q̈1, q̈2 and λ.

    The state is Approach 1's, (x1, y1, θ) and rates (see :mod:`lib.exercise1.system`); q2 and q̇2
    follow from the coordinate map, and θ̈ from :func:`angular_acceleration`. ``"lam"`` is λ of
    L̄ = L + λ c and ``"rod_force_on_1"`` the pair 2λ(q1 − q2). Example: a rod at rest, pulled
    apart along its length by 3 N at each end, is in tension, λ = −3/(2h) < 0; the rod pulls
    particle 1 back with 3 N, and the particles fall together without turning:

    >>> a = accelerations({"m1": 1.0, "m2": 2.0, "h": 0.5, "g": 9.81},
    ...                   {"x1": 0, "y1": 0, "theta": 0, "x1_dot": 0, "y1_dot": 0, "theta_dot": 0},
    ...                   {"f1": (-3, 0), "f2": (3, 0)})
    >>> round(a["lam"], 12), tuple(round(f, 12) for f in a["rod_force_on_1"])
    (-3.0, (3.0, 0.0))
    >>> round(a["y1_ddot"], 12), round(a["y2_ddot"], 12), abs(a["theta_ddot"]) < 1e-12
    (-9.81, -9.81, True)
    """
    arguments = system.numeric_inputs(params, state, forces)
    values = system.evaluate(acceleration_function(), arguments, (*_NAMES, "rod_x", "rod_y"))
    values["rod_force_on_1"] = (values.pop("rod_x"), values.pop("rod_y"))
    return values


# --------------------------------------------------------------------------- as it stands
#: Baumgarte's stabilization gains: c̈ + 2α ċ + β² c = 0 replaces c̈ = 0.
ALPHA, BETA = ex1.alpha, ex1.beta


@cache
def stabilized_constraint_acceleration() -> sp.Eq:
    """Baumgarte's stabilized form of the constraint, c̈ + 2α ċ + β² c = 0, halved and with
    the accelerations on the left (α = β = 0 is :func:`constraint_acceleration`).

    c̈ = 0 holds the distance fixed only if c and ċ start at exactly zero; numerically they do
    not, and an integrator's errors in c and ċ then grow unchecked. With α, β > 0 the error
    obeys a damped oscillator and decays instead.
    """
    exact = constraint_acceleration()
    extra = (2 * ALPHA * constraint_rate() + BETA**2 * constraint()) / 2
    return sp.Eq(exact.lhs, exact.rhs - extra)


#: The arguments of the Cartesian accelerations, in order: the parameters (m1, m2, h, g), the
#: state (:data:`lib.exercise1.system.CARTESIAN_STATE_KEYS`), the forces (f1x, f1y, f2x, f2y)
#: and Baumgarte's gains (α, β).
CARTESIAN_ARGUMENTS = (
    (ex1.m1, ex1.m2, ex1.h, ex1.g),
    tuple(sp.Symbol(n, real=True) for n in system.CARTESIAN_STATE_KEYS),
    (ex1.f1x, ex1.f1y, ex1.f2x, ex1.f2y),
    (ALPHA, BETA),
)


@cache
def numeric_cartesian_accelerations() -> tuple:
    """[ẍ1, ÿ1, ẍ2, ÿ2, λ] solved from :func:`equations_of_motion` and
    :func:`stabilized_constraint_acceleration`, in the plain symbols of
    :data:`CARTESIAN_ARGUMENTS`: what :func:`cartesian_acceleration_function` lambdifies and
    what the book's browser code is printed from (:mod:`lib.book.javascript`). Cached."""
    unknowns = [*_q_ddot, ex1.lam]
    stabilized = stabilized_constraint_acceleration()
    equations = [eq.lhs - eq.rhs for eq in equations_of_motion()]
    equations.append(stabilized.lhs - stabilized.rhs)
    A, b = sp.linear_eq_to_matrix([sp.expand(e) for e in equations], unknowns)
    coordinates = (ex1.x1, ex1.y1, ex1.x2, ex1.y2)
    return tuple(to_plain(sp.Matrix(A.LUsolve(b)), coordinates))


@cache
def cartesian_acceleration_function():
    """The numeric function ``f(m1, m2, h, g, *state, f1x, f1y, f2x, f2y, alpha, beta)`` →
    ``[ẍ1, ÿ1, ẍ2, ÿ2, λ]``, lambdified once (cached) from
    :func:`numeric_cartesian_accelerations`; ``state`` in the order of
    :data:`lib.exercise1.system.CARTESIAN_STATE_KEYS`.

    It checks nothing: it is for integrators, which call it many times after
    :func:`cartesian_accelerations` has checked the inputs once.

    >>> f = cartesian_acceleration_function()
    >>> [round(float(v), 12) for v in f(1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0)]
    [2.0, 0.0, -2.0, 0.0, -1.0]
    """
    arguments = [symbol for group in CARTESIAN_ARGUMENTS for symbol in group]
    return sp.lambdify(arguments, list(numeric_cartesian_accelerations()), modules="numpy",
                       cse=True)


def cartesian_accelerations(params, state, forces, alpha=0.0, beta=0.0) -> dict:
    """(ẍ1, ÿ1, ẍ2, ÿ2) and λ from Approach 2's equations *as they stand*, at a state in its own
    Cartesian coordinates — which need not satisfy the constraint exactly.

    ``state`` has the keys :data:`lib.exercise1.system.CARTESIAN_STATE_KEYS`. This is what
    integrating Approach 2 in Cartesian coordinates evaluates; ``alpha`` and ``beta`` (≥ 0)
    switch on Baumgarte stabilization (:func:`stabilized_constraint_acceleration`).

    >>> a = cartesian_accelerations({"m1": 1.0, "m2": 1.0, "h": 1.0, "g": 0.0},
    ...     {"x1": 0, "y1": 0, "x2": 1, "y2": 0, "x1_dot": 0, "y1_dot": 0, "x2_dot": 0,
    ...      "y2_dot": 2}, {"f1": (0, 0), "f2": (0, 0)})
    >>> round(a["lam"], 12), round(a["x2_ddot"], 12)   # the free spin of the doctest above
    (-1.0, -2.0)
    """
    for name, value in (("alpha", alpha), ("beta", beta)):
        if not (np.isfinite(value) and value >= 0):
            raise ValueError(f"{name} must be finite and >= 0, got {value}")
    arguments = system.numeric_inputs(params, state, forces, system.CARTESIAN_STATE_KEYS)
    names = ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot", "lam")
    return system.evaluate(
        lambda *a: cartesian_acceleration_function()(*a, alpha, beta), arguments, names
    )
