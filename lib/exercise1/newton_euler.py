"""Exercise 1, part (c): Newton–Euler for the rod and its two particles as one rigid body.

The particles m1 at q1 and m2 at q2 = q1 + h (cos θ, sin θ) are fixed to one body that moves in
the plane. In the conventions of :mod:`lib.planar` its spatial twist is V = (v, θ̇), with
v = q̇1 − θ̇ J q1 the velocity of the body point passing through the origin; its spatial inertia
M (3×3, about the origin) is the sum of the particles' point-mass inertias; the total wrench F
about the origin collects f1, f2 and the two weights. Newton–Euler reads

    d/dt (M V) = M V̇ + Ṁ V = M V̇ − ad_Vᵀ M V = F,

three equations in the twist's rate V̇ = (v̇, θ̈) (:func:`equations_of_motion`). With
V̇ = (q̈1 − θ̈ J q1 − θ̇ J q̇1, θ̈) they become equations in Approach 1's accelerations
(:func:`equations_in_generalized_accelerations`), and :func:`accelerations` evaluates those
numerically. Every function returns sympy objects in the symbols of :mod:`lib.symbols`:

>>> from lib.exercise1 import newton_euler
>>> newton_euler.twist().T
Matrix([[y1(t)*Derivative(theta(t), t) + Derivative(x1(t), t),
         -x1(t)*Derivative(theta(t), t) + Derivative(y1(t), t), Derivative(theta(t), t)]])
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from lib import planar
from lib.exercise1 import system
from lib.symbols import ex1, t, to_plain

__all__ = [
    "COORDINATES",
    "NAMES",
    "TWIST_RATE",
    "accelerations",
    "applied_wrench",
    "body_frame",
    "body_frame_equations",
    "centre_of_mass",
    "centroidal_inertia",
    "coadjoint_term",
    "equations_in_generalized_accelerations",
    "equations_of_motion",
    "gravity_wrench",
    "kinetic_energy",
    "momentum_rate",
    "momentum_rate_named",
    "name_definitions",
    "particle_positions",
    "particle_velocities",
    "point_mass_inertias",
    "spatial_inertia",
    "spatial_inertia_com_form",
    "spatial_inertia_named",
    "spatial_inertia_rate",
    "spatial_inertia_rate_com_form",
    "twist",
    "twist_rate",
    "unname",
    "wrench",
    "wrench_named",
    "written_with_total_mass",
]

#: Approach 1's coordinates, in which the equations are finally written and evaluated.
COORDINATES = (ex1.x1, ex1.y1, ex1.theta)

_v_x, _v_y = dynamicsymbols("v_x v_y", real=True)
#: The rate of the twist, V̇ = (v̇_x, v̇_y, θ̈): the unknowns of :func:`equations_of_motion`
#: (v_x and v_y stand for the components of the twist's linear part v).
TWIST_RATE = sp.ImmutableMatrix([_v_x.diff(t), _v_y.diff(t), ex1.theta.diff(t, 2)])

_J = sp.Matrix(planar.J)
_q1 = sp.Matrix(ex1.q1)
_q1_dot = _q1.diff(t)
_q1_ddot = _q1.diff(t, 2)
_theta_dot = ex1.theta.diff(t)
_theta_ddot = ex1.theta.diff(t, 2)
_Q_DDOT = (ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), _theta_ddot)
_FORCES = (ex1.f1x, ex1.f1y, ex1.f2x, ex1.f2y, ex1.g)

_m = sp.Symbol("m", positive=True)
_c_x, _c_y = dynamicsymbols("c_x c_y", real=True)
_I_O = dynamicsymbols("I_O", positive=True)
#: The names a person gives the sums that recur (:func:`name_definitions` says what each
#: stands for): the total mass m, the centre of mass c = (c_x, c_y), the moment of inertia
#: about the origin I_O, and the twist's linear part (v_x, v_y).
NAMES = {"m": _m, "c_x": _c_x, "c_y": _c_y, "I_O": _I_O, "v_x": _v_x, "v_y": _v_y}


def _tidy(expr, unknowns=()):
    """Expanded, sin² + cos² removed, collected in the unknowns with factored coefficients."""
    expanded = sp.expand(sp.trigsimp(sp.expand(expr)))
    if not unknowns:
        return sp.factor_terms(expanded)
    return sp.collect(expanded, unknowns, func=sp.factor_terms)


def _matrix(M, unknowns=()) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix(sp.Matrix(M).applyfunc(lambda e: _tidy(e, unknowns)))


# --------------------------------------------------------------------------- kinematics
def particle_positions(cartesian: bool = False) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """(q1, q2) with q2 = q1 + h (cos θ, sin θ): the two body points, in Approach 1's
    coordinates.

    With ``cartesian=True`` particle 2 is written (x2, y2) instead, as shorthand for the
    coordinate map. The functions below that take this flag use it only to *display* their
    result more compactly; the relations that need the rod — such as Ṁ V = −ad_Vᵀ M V — hold
    with the default only.
    """
    q2 = ex1.q2 if cartesian else ex1.q2_of(_q1, ex1.theta)
    return sp.ImmutableMatrix(_q1), sp.ImmutableMatrix(q2)


@cache
def twist() -> sp.ImmutableMatrix:
    """The body's spatial twist V = (v, θ̇) with v = q̇1 − θ̇ J q1.

    v is the velocity of the body point that is passing through the origin: particle 1 moves
    with q̇1 = θ̇ J q1 + v (:func:`lib.planar.twist_from_point_velocity`).

    >>> twist()[0]
    y1(t)*Derivative(theta(t), t) + Derivative(x1(t), t)
    """
    return sp.ImmutableMatrix(planar.twist_from_point_velocity(_q1, _q1_dot, _theta_dot))


@cache
def particle_velocities() -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """(q̇1, q̇2) from the twist, q̇_i = θ̇ J q_i + v (:func:`lib.planar.point_velocity`).

    For particle 2 this must reproduce the time derivative of the coordinate map,
    q̇1 + h θ̇ (−sin θ, cos θ).
    """
    V = twist()
    return tuple(_matrix(planar.point_velocity(V, q)) for q in particle_positions())


@cache
def twist_rate() -> sp.ImmutableMatrix:
    """V̇ in Approach 1's accelerations: (q̈1 − θ̈ J q1 − θ̇ J q̇1, θ̈), the time derivative of
    :func:`twist`.

    >>> twist_rate()[2]
    Derivative(theta(t), (t, 2))
    """
    v_dot = _q1_ddot - _theta_ddot * _J * _q1 - _theta_dot * _J * _q1_dot
    return sp.ImmutableMatrix([*v_dot, _theta_ddot])


def _q1_ddot_from(V_dot, q1, q1_dot, theta_dot):
    """Particle 1's acceleration from the twist's rate: q̈1 = v̇ + θ̈ J q1 + θ̇ J q̇1."""
    v_dot, theta_ddot = sp.Matrix(V_dot[:2]), V_dot[2]
    return v_dot + theta_ddot * _J * q1 + theta_dot * _J * q1_dot


# --------------------------------------------------------------------------- inertia
def point_mass_inertias(cartesian: bool = False) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """The spatial inertias of the two particles, [[m_i I₂, m_i J q_i], [(m_i J q_i)ᵀ,
    m_i q_iᵀq_i]] (:func:`lib.planar.point_mass_inertia`)."""
    q1, q2 = particle_positions(cartesian)
    return (sp.ImmutableMatrix(planar.point_mass_inertia(ex1.m1, q1)),
            sp.ImmutableMatrix(planar.point_mass_inertia(ex1.m2, q2)))


@cache
def spatial_inertia(cartesian: bool = False) -> sp.ImmutableMatrix:
    """The body's spatial inertia about the origin: the sum of the particles' inertias.

    >>> spatial_inertia()[:2, :2]
    Matrix([
    [m1 + m2,       0],
    [      0, m1 + m2]])
    """
    M1, M2 = point_mass_inertias(cartesian)
    return _matrix(M1 + M2)


@cache
def centre_of_mass(cartesian: bool = False) -> sp.ImmutableMatrix:
    """c = (m1 q1 + m2 q2)/m with m = m1 + m2."""
    q1, q2 = particle_positions(cartesian)
    return _matrix((ex1.m1 * q1 + ex1.m2 * q2) / (ex1.m1 + ex1.m2))


@cache
def centroidal_inertia() -> sp.Expr:
    """I_c = Σ m_i |q_i − c|², the moment of inertia about the centre of mass (a constant).

    >>> centroidal_inertia()
    h**2*m1*m2/(m1 + m2)
    """
    c = centre_of_mass()
    total = sum((m * (q - c).dot(q - c) for m, q in zip((ex1.m1, ex1.m2),
                                                           particle_positions(), strict=True)),
                sp.S.Zero)
    return sp.factor(sp.trigsimp(sp.factor(total)))


@cache
def spatial_inertia_com_form(cartesian: bool = False) -> sp.ImmutableMatrix:
    """M in the centre of mass: [[m I₂, m J c], [(m J c)ᵀ, m1 q1ᵀq1 + m2 q2ᵀq2]]."""
    m = ex1.m1 + ex1.m2
    q1, q2 = particle_positions(cartesian)
    mJc = m * _J * centre_of_mass(cartesian)
    corner = ex1.m1 * q1.dot(q1) + ex1.m2 * q2.dot(q2)
    return _matrix(sp.Matrix(sp.BlockMatrix([[m * sp.eye(2), mJc], [mJc.T, sp.Matrix([corner])]])))


@cache
def kinetic_energy() -> sp.Expr:
    """T = ½ Vᵀ M V (:func:`lib.planar.kinetic_energy`), in Approach 1's coordinates."""
    return _tidy(planar.kinetic_energy(spatial_inertia(), twist()))


@cache
def spatial_inertia_rate(cartesian: bool = False) -> sp.ImmutableMatrix:
    """Ṁ, the sum of the particles' :func:`lib.planar.spatial_inertia_dot`, each particle
    moving with its velocity q̇_i."""
    total = sp.zeros(3, 3)
    for m, q in zip((ex1.m1, ex1.m2), particle_positions(cartesian), strict=True):
        total += planar.spatial_inertia_dot(m, q, q.diff(t))
    return _matrix(total)


@cache
def spatial_inertia_rate_com_form(cartesian: bool = False) -> sp.ImmutableMatrix:
    """Ṁ in the centre of mass, as the worked solution writes it:
    [[0, m J ċ], [(m J ċ)ᵀ, 2 m1 q1ᵀq̇1 + 2 m2 q2ᵀq̇2]]."""
    m = ex1.m1 + ex1.m2
    q1, q2 = particle_positions(cartesian)
    mJc_dot = m * _J * centre_of_mass(cartesian).diff(t)
    corner = 2 * ex1.m1 * q1.dot(q1.diff(t)) + 2 * ex1.m2 * q2.dot(q2.diff(t))
    blocks = [[sp.zeros(2, 2), mJc_dot], [mJc_dot.T, sp.Matrix([corner])]]
    return _matrix(sp.Matrix(sp.BlockMatrix(blocks)))


@cache
def coadjoint_term() -> sp.ImmutableMatrix:
    """−ad_Vᵀ (M V), which equals Ṁ V for a rigid body (:func:`lib.planar.ad`)."""
    V = sp.Matrix(twist())
    return _matrix(-sp.Matrix(planar.ad(V)).T * spatial_inertia() * V)


# --------------------------------------------------------------------------- wrenches
@cache
def applied_wrench(cartesian: bool = False) -> sp.ImmutableMatrix:
    """The wrench about the origin of f1 at q1 and f2 at q2: Σ (f_i, q_i × f_i), with the
    planar cross product q × f = fᵀ J q."""
    q1, q2 = particle_positions(cartesian)
    return _matrix(planar.wrench(ex1.f1, q1) + planar.wrench(ex1.f2, q2), _FORCES)


@cache
def gravity_wrench(cartesian: bool = False) -> sp.ImmutableMatrix:
    """The wrench about the origin of the two weights, (0, −m_i g) at q_i."""
    q1, q2 = particle_positions(cartesian)
    return _matrix(planar.weight_wrench(ex1.m1, q1, ex1.g)
                   + planar.weight_wrench(ex1.m2, q2, ex1.g), _FORCES)


@cache
def wrench(cartesian: bool = False) -> sp.ImmutableMatrix:
    """F, the total wrench about the origin: applied forces and gravity.

    >>> wrench()[:2, 0].T
    Matrix([[f_1x + f_2x, f_1y + f_2y - g*(m1 + m2)]])
    """
    return _matrix(applied_wrench(cartesian) + gravity_wrench(cartesian), _FORCES)


# --------------------------------------------------------------------------- named form
def name_definitions(cartesian: bool = False) -> dict:
    """What each of :data:`NAMES` stands for: m = m1 + m2, c = (m1 q1 + m2 q2)/m,
    I_O = m1 |q1|² + m2 |q2|², and (v_x, v_y) = q̇1 − θ̇ J q1 (:func:`twist`).

    >>> name_definitions()[NAMES["m"]]
    m1 + m2
    """
    q1, q2 = particle_positions(cartesian)
    c = centre_of_mass(cartesian)
    V = twist()
    return {_m: ex1.m1 + ex1.m2, _c_x: c[0], _c_y: c[1],
            _I_O: sp.expand(ex1.m1 * q1.dot(q1) + ex1.m2 * q2.dot(q2)),
            _v_x: V[0], _v_y: V[1]}


def unname(expr, cartesian: bool = False):
    """``expr`` with the names of :data:`NAMES` replaced by what they stand for
    (:func:`name_definitions`), their rates first; v̇ stays v̇, as in
    :data:`TWIST_RATE`."""
    definitions = name_definitions(cartesian)
    rates = {_c_x.diff(t): definitions[_c_x].diff(t), _c_y.diff(t): definitions[_c_y].diff(t),
             _I_O.diff(t): definitions[_I_O].diff(t)}
    kept = {d: sp.Dummy() for d in TWIST_RATE[:2]}
    expr = sp.sympify(expr).subs(rates).subs(kept).subs(definitions)
    return expr.subs({dummy: d for d, dummy in kept.items()})


@cache
def spatial_inertia_named() -> sp.ImmutableMatrix:
    """M in the names: ``[[m, 0, −m c_y], [0, m, m c_x], [−m c_y, m c_x, I_O]]``, the
    :func:`lib.planar.spatial_inertia` of mass m at c whose corner is I_O = I_c + m |c|²."""
    I_c = _I_O - _m * (_c_x**2 + _c_y**2)
    return sp.ImmutableMatrix(sp.expand(planar.spatial_inertia(_m, (_c_x, _c_y), I_c)))


@cache
def momentum_rate_named() -> sp.ImmutableMatrix:
    """d/dt (M V) = M V̇ + Ṁ V in the names, V = (v_x, v_y, θ̇); Ṁ is the time derivative of
    :func:`spatial_inertia_named` (m is constant; c and I_O move)."""
    M = sp.Matrix(spatial_inertia_named())
    V = sp.Matrix([_v_x, _v_y, _theta_dot])
    rate = M * sp.Matrix(TWIST_RATE) + M.diff(t) * V
    return sp.ImmutableMatrix(rate.applyfunc(sp.expand))


@cache
def wrench_named(cartesian: bool = True) -> sp.ImmutableMatrix:
    """F in the names: the applied forces at q1 and q2, and the total weight m g acting at the
    centre of mass c, ``(f1 + f2 − m g e_y, q1 × f1 + q2 × f2 − m g c_x)``."""
    q1, q2 = particle_positions(cartesian)
    F = (planar.wrench(ex1.f1, q1) + planar.wrench(ex1.f2, q2)
         + planar.weight_wrench(_m, (_c_x, _c_y), ex1.g))
    return sp.ImmutableMatrix(sp.Matrix(F).applyfunc(sp.expand))


def written_with_total_mass(expr):
    """``expr`` with m1 = m − m2, expanded: every m1 + m2 written as m (for display; the
    result is ``expr`` again once m = m1 + m2)."""
    return sp.sympify(expr).subs(ex1.m1, _m - ex1.m2).expand()


# --------------------------------------------------------------------------- body frame
@cache
def body_frame() -> dict:
    """The rod's own frame, at particle 1 with its x-axis along the rod (angle θ, origin q1),
    and what lives in it (Modern Robotics' body-frame quantities, in the book's (v, ω) order):

    - ``"Ad"``: :func:`lib.planar.adjoint` of the frame, with V = Ad V_b;
    - ``"V_b"``: the body twist (Rᵀ q̇1, θ̇) (:func:`lib.planar.body_twist`);
    - ``"G_b"``: the spatial inertia in the frame, Adᵀ M Ad — constant: m at the centre of
      mass (m2 h/m, 0) of the frame, and m2 h² about particle 1;
    - ``"F_b"``: the wrench in the frame, Adᵀ F (the inverse of
      :func:`lib.planar.wrench_adjoint`), moment about particle 1.
    """
    Ad = sp.Matrix(planar.adjoint(ex1.theta, _q1))
    V_b = sp.Matrix(planar.body_twist(ex1.theta, _q1_dot, _theta_dot))
    G_b = (Ad.T * sp.Matrix(spatial_inertia()) * Ad).applyfunc(
        lambda e: sp.factor(sp.trigsimp(sp.expand(e))))
    F_b = (Ad.T * sp.Matrix(wrench())).applyfunc(lambda e: _tidy(e, _FORCES))
    return {"Ad": sp.ImmutableMatrix(Ad), "V_b": sp.ImmutableMatrix(V_b),
            "G_b": sp.ImmutableMatrix(G_b), "F_b": sp.ImmutableMatrix(F_b)}


@cache
def body_frame_equations() -> sp.ImmutableMatrix:
    """Modern Robotics' body-frame Newton–Euler, ``G_b V̇_b − ad_{V_b}ᵀ G_b V_b − F_b``, with
    V̇_b in Approach 1's accelerations: the residual, a column of three. It is Adᵀ times the
    spatial equations :func:`equations_in_generalized_accelerations` (tests check it)."""
    frame = body_frame()
    V_b, G_b = sp.Matrix(frame["V_b"]), sp.Matrix(frame["G_b"])
    lhs = planar.momentum_rate(G_b, V_b, V_b.diff(t))
    return _matrix(sp.Matrix(lhs) - sp.Matrix(frame["F_b"]), _Q_DDOT)


# --------------------------------------------------------------------------- Newton–Euler
@cache
def momentum_rate(cartesian: bool = False) -> sp.ImmutableMatrix:
    """d/dt (M V) = M V̇ + Ṁ V, with V̇ the unknowns :data:`TWIST_RATE` and V from the state."""
    M, V = sp.Matrix(spatial_inertia(cartesian)), sp.Matrix(twist())
    rate = M * sp.Matrix(TWIST_RATE) + sp.Matrix(spatial_inertia_rate(cartesian)) * V
    return _matrix(rate, (*TWIST_RATE, _theta_dot))


@cache
def equations_of_motion(cartesian: bool = False) -> tuple[sp.Eq, ...]:
    """Newton–Euler d/dt (M V) = F: force x, force y and moment about the origin, in V̇."""
    F = wrench(cartesian)
    return tuple(sp.Eq(lhs, F[i]) for i, lhs in enumerate(momentum_rate(cartesian)))


@cache
def equations_in_generalized_accelerations() -> tuple[sp.Eq, ...]:
    """:func:`equations_of_motion` with V̇ = :func:`twist_rate`: three equations in
    (ẍ1, ÿ1, θ̈)."""
    substitution = dict(zip(TWIST_RATE, twist_rate(), strict=True))
    return tuple(
        sp.Eq(_tidy(eq.lhs.subs(substitution), _Q_DDOT), eq.rhs)
        for eq in equations_of_motion()
    )


@cache
def numeric_accelerations() -> tuple:
    """(ẍ1, ÿ1, θ̈) from M V̇ = F − Ṁ V solved for the twist's rate, in the plain variables of
    :data:`lib.exercise1.system.PLAIN_ARGUMENTS`: what :func:`accelerations` evaluates
    (lambdified once, :func:`acceleration_function`) and what the book's browser code is
    printed from (:mod:`lib.book.javascript`). Cached."""
    A, b = sp.linear_eq_to_matrix([eq.lhs - eq.rhs for eq in equations_of_motion()],
                                  list(TWIST_RATE))
    V_dot = A.LUsolve(b)  # M V̇ = F − Ṁ V
    q1_ddot = _q1_ddot_from(V_dot, _q1, _q1_dot, _theta_dot)
    q_ddot = sp.Matrix([*q1_ddot, V_dot[2]]).applyfunc(sp.cancel)
    return tuple(to_plain(q_ddot, COORDINATES))


@cache
def acceleration_function():
    """:func:`numeric_accelerations` lambdified once (cached): ``f(*PLAIN_ARGUMENTS)``. It
    checks nothing; :func:`accelerations` checks the inputs and names the results."""
    return system.lambdify_plain(numeric_accelerations())


def accelerations(params, state, forces) -> dict:
    """(ẍ1, ÿ1, θ̈) from the Newton–Euler equations: solve M V̇ = F − Ṁ V for V̇, then
    q̈1 = v̇ + θ̈ J q1 + θ̇ J q̇1.

    Inputs and bad-input errors: see :mod:`lib.exercise1.system`. Example, the rod spinning freely
    at 2 rad/s without gravity, particle 1 at the origin — it accelerates towards the centre of
    mass, 2² · h m2/(m1 + m2) = 2 m/s² along the rod:

    >>> a = accelerations({"m1": 1.0, "m2": 1.0, "h": 1.0, "g": 0.0},
    ...                   {"x1": 0, "y1": 0, "theta": 0, "x1_dot": 0, "y1_dot": 0, "theta_dot": 2},
    ...                   {"f1": (0, 0), "f2": (0, 0)})
    >>> {k: round(v, 12) for k, v in a.items()}
    {'x1_ddot': 2.0, 'y1_ddot': 0.0, 'theta_ddot': 0.0}
    """
    arguments = system.numeric_inputs(params, state, forces)
    return system.evaluate(acceleration_function(), arguments, ("x1_ddot", "y1_ddot", "theta_ddot"))
