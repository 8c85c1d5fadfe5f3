"""Exercise 1, part (a): Euler–Lagrange in the generalized coordinates q = (x1, y1, θ).

The rod fixes particle 2 once particle 1 and the rod angle are known,

    q2 = q1 + h (cos θ, sin θ),

so three independent coordinates describe the system and no constraint force appears. Each
function below is one step of the derivation, as the chapter shows it; all return sympy objects
in the symbols of :mod:`lib.symbols` (functions of time, so ``diff(x1, t)`` is ẋ1):

>>> from lib.exercise1 import approach1
>>> approach1.generalized_forces().T
Matrix([[f_1x + f_2x, f_1y + f_2y, -f_2x*h*sin(theta(t)) + f_2y*h*cos(theta(t))]])

The equations of motion are d/dt(∂L/∂q̇) − ∂L/∂q = Q, in matrix form
M(q) q̈ + c(q, q̇) + g(q) = Q (:func:`mass_matrix`, :func:`velocity_terms`,
:func:`gravity_terms`), and :func:`accelerations` evaluates q̈ numerically.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from lib.exercise1 import system
from lib.symbols import ex1, t, to_plain

__all__ = [
    "COORDINATES",
    "VIRTUAL_DISPLACEMENTS",
    "accelerations",
    "coordinate_jacobian",
    "coordinate_map",
    "coriolis_matrix",
    "equations_of_motion",
    "forcing",
    "generalized_forces",
    "gravity_terms",
    "kinetic_energy",
    "lagrange_terms",
    "lagrangian",
    "mass_matrix",
    "mass_matrix_determinant",
    "potential_energy",
    "velocity_map",
    "velocity_terms",
    "virtual_work",
]

#: The generalized coordinates of Approach 1, in the order of every vector and matrix here.
COORDINATES = (ex1.x1, ex1.y1, ex1.theta)
_q = sp.Matrix(COORDINATES)
_q_dot = _q.diff(t)
_q_ddot = _q_dot.diff(t)
#: δx1, δy1, δθ: the virtual displacements of the coordinates (plain symbols, for δW).
VIRTUAL_DISPLACEMENTS = sp.symbols(r"\delta{x_1} \delta{y_1} \delta\theta", real=True)


def coordinate_map() -> sp.ImmutableMatrix:
    """q2(q) = q1 + h (cos θ, sin θ): where the rod puts particle 2."""
    return sp.ImmutableMatrix(ex1.q2_of(ex1.q1, ex1.theta))


def coordinate_jacobian(point: int = 2) -> sp.ImmutableMatrix:
    """∂q_i/∂q (2×3), which maps virtual displacements: δq_i = (∂q_i/∂q) δq.

    For particle 2, δq2 = δq1 + h (−sin θ, cos θ) δθ; for particle 1 it is [I₂ 0].
    """
    position = ex1.q1 if point == 1 else coordinate_map()
    return sp.ImmutableMatrix(sp.Matrix(position).jacobian(_q))


def velocity_map() -> sp.ImmutableMatrix:
    """q̇2 = (∂q2/∂q) q̇ = q̇1 + h θ̇ (−sin θ, cos θ)."""
    return sp.ImmutableMatrix(coordinate_jacobian(2) * _q_dot)


def virtual_work() -> sp.Expr:
    """δW = f1ᵀδq1 + f2ᵀδq2 with δq1 = (δx1, δy1) and δq2 = (∂q2/∂q) δq, collected by the
    coordinates' virtual displacements (:data:`VIRTUAL_DISPLACEMENTS`): the coefficient of each
    is the generalized force Q_i.

    >>> dx, dy, dtheta = VIRTUAL_DISPLACEMENTS
    >>> virtual_work().coeff(dtheta)
    -f_2x*h*sin(theta(t)) + f_2y*h*cos(theta(t))
    """
    delta = sp.Matrix(VIRTUAL_DISPLACEMENTS)
    work = (ex1.f1.T * coordinate_jacobian(1) * delta + ex1.f2.T * coordinate_jacobian(2) * delta)
    return sp.collect(sp.expand(work[0]), VIRTUAL_DISPLACEMENTS)


@cache
def generalized_forces() -> sp.ImmutableMatrix:
    """Q, the coefficients of δq in the applied forces' virtual work f1·δq1 + f2·δq2:

    Q = (∂q1/∂q)ᵀ f1 + (∂q2/∂q)ᵀ f2 = (f1 + f2, f2ᵀ h (−sin θ, cos θ)).

    Gravity is left in the potential energy, not in Q.
    """
    Q = coordinate_jacobian(1).T * ex1.f1 + coordinate_jacobian(2).T * ex1.f2
    return sp.ImmutableMatrix(sp.expand(Q))


@cache
def kinetic_energy() -> sp.Expr:
    """T(q, q̇) = ½ m1 |q̇1|² + ½ m2 |q̇2|² with q̇2 from the coordinate map, grouped by the
    velocities (sin²θ + cos²θ = 1 used):

    T = ½ (m1 + m2)(ẋ1² + ẏ1²) + m2 h θ̇ (cos θ ẏ1 − sin θ ẋ1) + ½ m2 h² θ̇².

    >>> sp.factor(kinetic_energy().subs({ex1.x1.diff(t): 0, ex1.y1.diff(t): 0}))
    h**2*m2*Derivative(theta(t), t)**2/2
    """
    T = sp.expand(sp.trigsimp(sp.expand(system.kinetic_energy(ex1.q1.diff(t), velocity_map()))))
    x1_dot, y1_dot, theta_dot = _q_dot
    translation = sp.factor(T.coeff(x1_dot, 2)) * (x1_dot**2 + y1_dot**2)
    spin = T.coeff(theta_dot, 2) * theta_dot**2
    coupling = sp.factor_terms(sp.expand(T - translation - spin))
    return translation + coupling + spin


@cache
def potential_energy() -> sp.Expr:
    """V(q) = m1 g y1 + m2 g y2 with y2 = y1 + h sin θ: (m1 + m2) g y1 + m2 g h sin θ.

    >>> potential_energy().subs(ex1.theta, 0)
    g*(m1 + m2)*y1(t)
    """
    V = sp.expand(system.potential_energy(ex1.q1, coordinate_map()))
    return sp.factor(V.coeff(ex1.y1)) * ex1.y1 + sp.expand(V - V.coeff(ex1.y1) * ex1.y1)


@cache
def lagrangian() -> sp.Expr:
    """L(q, q̇) = T − V with q2 and q̇2 expressed by the coordinate map:

    L = ½ m1 |q̇1|² + ½ m2 |q̇1 + h θ̇ (−sin θ, cos θ)|² − m1 g y1 − m2 g (y1 + h sin θ).
    """
    T = system.kinetic_energy(ex1.q1.diff(t), velocity_map())
    V = system.potential_energy(ex1.q1, coordinate_map())
    return sp.expand(sp.trigsimp(sp.expand(T - V)))


@cache
def lagrange_terms() -> dict:
    """For each coordinate q_i: (∂L/∂q̇_i, d/dt ∂L/∂q̇_i, ∂L/∂q_i), simplified — every partial
    derivative the chapter shows, keyed by the coordinate."""
    L = lagrangian()
    terms = {}
    for q, q_dot in zip(COORDINATES, _q_dot, strict=True):
        momentum = sp.factor_terms(sp.expand(L.diff(q_dot)))
        terms[q] = (
            momentum,
            sp.factor_terms(sp.expand(momentum.diff(t))),
            sp.factor_terms(sp.expand(L.diff(q))),
        )
    return terms


@cache
def equations_of_motion() -> tuple[sp.Eq, ...]:
    """The three Euler–Lagrange equations d/dt(∂L/∂q̇_i) − ∂L/∂q_i = Q_i."""
    Q = generalized_forces()
    return tuple(
        sp.Eq(sp.factor_terms(sp.expand(d_dt - partial)), Q[i])
        for i, (_, d_dt, partial) in enumerate(lagrange_terms().values())
    )


@cache
def mass_matrix() -> sp.ImmutableMatrix:
    """M(q) = ∂²L/∂q̇∂q̇ — the coefficients of q̈ in the equations of motion."""
    L = lagrangian()
    return sp.ImmutableMatrix(sp.hessian(L, _q_dot).applyfunc(sp.factor_terms))


@cache
def mass_matrix_determinant() -> sp.Expr:
    """det M, simplified and factored: h² m1 m2 (m1 + m2), the same for every θ — so M is
    invertible everywhere (and, its other leading minors m1 + m2 and (m1 + m2)² being positive
    too, positive definite).

    >>> mass_matrix_determinant()
    h**2*m1*m2*(m1 + m2)
    """
    return sp.factor(sp.trigsimp(mass_matrix().det()))


def _left_sides() -> sp.Matrix:
    return sp.Matrix([eq.lhs for eq in equations_of_motion()])


@cache
def gravity_terms() -> sp.ImmutableMatrix:
    """g(q) = ∂V/∂q, the gravity part of the equations (here (0, (m1 + m2) g, m2 g h cos θ))."""
    V = system.potential_energy(ex1.q1, coordinate_map())
    return sp.ImmutableMatrix(sp.Matrix([V]).jacobian(_q).T)


@cache
def velocity_terms() -> sp.ImmutableMatrix:
    """c(q, q̇): what is left of the left sides without the q̈ and gravity terms — the
    centripetal terms quadratic in the velocities."""
    rest = _left_sides() - mass_matrix() * _q_ddot - gravity_terms()
    return sp.ImmutableMatrix(sp.expand(rest).applyfunc(sp.factor_terms))


@cache
def coriolis_matrix() -> sp.ImmutableMatrix:
    """C(q, q̇) of the manipulator equation M(q) q̈ + C(q, q̇) q̇ + g(q) = Q, from the
    Christoffel symbols of M: C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k.

    C q̇ is :func:`velocity_terms`, and with this choice Ṁ − 2C is skew-symmetric. Here M
    depends on θ only, so C has a single non-zero column, the θ one:

    >>> coriolis_matrix()[:, :2] == sp.zeros(3, 2)
    True
    >>> coriolis_matrix()[0, 2]
    -h*m2*cos(theta(t))*Derivative(theta(t), t)
    """
    M = mass_matrix()
    n = len(COORDINATES)
    C = sp.zeros(n, n)
    for i in range(n):
        for j in range(n):
            C[i, j] = sum(
                (M[i, j].diff(_q[k]) + M[i, k].diff(_q[j]) - M[j, k].diff(_q[i])) * _q_dot[k] / 2
                for k in range(n)
            )
    return sp.ImmutableMatrix(C.applyfunc(sp.factor_terms))


@cache
def forcing() -> sp.ImmutableMatrix:
    """Q − c − g, so that the equations read M(q) q̈ = forcing (sympy.physics.mechanics'
    naming)."""
    return sp.ImmutableMatrix(generalized_forces() - velocity_terms() - gravity_terms())


@cache
def numeric_accelerations() -> tuple:
    """(ẍ1, ÿ1, θ̈) solved from M(q) q̈ = Q − c − g, in the plain variables of
    :data:`lib.exercise1.system.PLAIN_ARGUMENTS`: what :func:`accelerations` evaluates
    (lambdified once, :func:`acceleration_function`) and what the book's browser code is
    printed from (:mod:`lib.book.javascript`). Cached."""
    accelerations_ = mass_matrix().LUsolve(forcing()).applyfunc(sp.cancel)
    return tuple(to_plain(accelerations_, COORDINATES))


@cache
def acceleration_function():
    """:func:`numeric_accelerations` lambdified once (cached): ``f(*PLAIN_ARGUMENTS)``. It
    checks nothing; :func:`accelerations` checks the inputs and names the results."""
    return system.lambdify_plain(numeric_accelerations())


def accelerations(params, state, forces) -> dict:
    """(ẍ1, ÿ1, θ̈) from Approach 1's own equations, M(q) q̈ = Q − c − g.

    Inputs and bad-input errors: see :mod:`lib.exercise1.system`. Example, the rod at rest and
    horizontal with no applied force — both particles fall freely:

    >>> a = accelerations({"m1": 1.0, "m2": 2.0, "h": 0.5, "g": 9.81},
    ...                   {"x1": 0, "y1": 0, "theta": 0, "x1_dot": 0, "y1_dot": 0, "theta_dot": 0},
    ...                   {"f1": (0, 0), "f2": (0, 0)})
    >>> {k: round(v, 12) for k, v in a.items()}
    {'x1_ddot': 0.0, 'y1_ddot': -9.81, 'theta_ddot': 0.0}
    """
    arguments = system.numeric_inputs(params, state, forces)
    return system.evaluate(acceleration_function(), arguments, ("x1_ddot", "y1_ddot", "theta_ddot"))
