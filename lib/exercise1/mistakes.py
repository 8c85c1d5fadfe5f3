"""The worked solution's mistakes in exercise 1 (a)–(c), transcribed as sympy objects.

The book corrects each in a "Common mistake" note, next to a numeric check that tells the
wrong form from the right one; the graded checks (later) recognise them and name them in their
feedback. Each function returns what the worked solution wrote, in the book's symbols
(:mod:`lib.symbols`), and its docstring says what is wrong and why. Only what has been verified
to be wrong is here; the tests (tests/exercise1/test_mistakes.py) check that each differs from
the correct result.

What the worked solution gets right in these parts is not listed: the coordinate and velocity
maps, the generalized forces, Approach 1's x equation, Approach 2's four Cartesian equations and
the second derivative of the constraint, the spatial inertia and its rate Ṁ. Approach 1's θ
equation is listed (:func:`approach1_theta_equation`) although it is right, because it does not
follow from the lines before it (:func:`approach1_theta_residual`).
"""

from __future__ import annotations

import sympy as sp

from lib.symbols import ex1, t

__all__ = [
    "approach1_momentum_rate_theta",
    "approach1_partial_theta",
    "approach1_theta_equation",
    "approach1_theta_residual",
    "approach1_y_equation",
    "approach2_lambda",
    "approach2_particle2_equation",
    "equivalence_particle2_acceleration",
    "newton_euler_momentum_rate",
]

_s, _c = sp.sin(ex1.theta), sp.cos(ex1.theta)
_xd, _yd, _wd = (q.diff(t) for q in (ex1.x1, ex1.y1, ex1.theta))
_xdd, _ydd, _wdd = (q.diff(t, 2) for q in (ex1.x1, ex1.y1, ex1.theta))


def approach1_y_equation() -> sp.Eq:
    """Approach 1, the y1 equation, with θ̈ and θ̇² swapped.

    The worked solution writes its Equation 2 as
    (m1 + m2) ÿ1 + m2 h (−sin θ θ̈ + cos θ θ̇²) + (m1 + m2) g = f1y + f2y,
    although one line earlier it had d/dt(∂L/∂ẏ1) right, with m2 h (−sin θ θ̇² + cos θ θ̈):
    the time derivative of h cos θ θ̇ is h (cos θ θ̈ − sin θ θ̇²). The centripetal term must be
    quadratic in θ̇ — at θ̈ = 0 a spinning rod still pulls particle 1 along the rod — which the
    swapped form is not.
    """
    lhs = (ex1.m1 + ex1.m2) * _ydd + ex1.m2 * ex1.h * (-_s * _wdd + _c * _wd**2) + (
        ex1.m1 + ex1.m2
    ) * ex1.g
    return sp.Eq(lhs, ex1.f1y + ex1.f2y)


def approach1_partial_theta() -> sp.Expr:
    """Approach 1, ∂L/∂θ without its factor θ̇.

    The worked solution writes m2((ẋ1 − h sin θ θ̇)(−h cos θ) + (ẏ1 + h cos θ θ̇)(−h sin θ))
    − m2 g h cos θ, but ∂q̇2/∂θ = −h θ̇ (cos θ, sin θ): each product needs the factor θ̇. (Its
    final θ equation is nonetheless right, but not because the errors cancel: see
    :func:`approach1_theta_residual`.)
    """
    return ex1.m2 * ((_xd - ex1.h * _s * _wd) * (-ex1.h * _c)
                     + (_yd + ex1.h * _c * _wd) * (-ex1.h * _s)) - ex1.m2 * ex1.g * ex1.h * _c


def approach1_momentum_rate_theta() -> sp.Expr:
    """Approach 1, d/dt(∂L/∂θ̇) as the worked solution writes it:
    m2 h (−sin θ ÿ1 + cos θ ẍ1 − cos θ θ̇ ẋ1 − sin θ ẍ1 + h θ̈).

    Differentiating ∂L/∂θ̇ = m2 h (cos θ ẏ1 − sin θ ẋ1 + h θ̇) gives
    m2 h (cos θ ÿ1 − sin θ θ̇ ẏ1 − sin θ ẍ1 − cos θ θ̇ ẋ1 + h θ̈): the first two terms of the
    worked solution are garbled (ÿ1 with −sin θ, and ẍ1 where −sin θ θ̇ ẏ1 belongs).
    """
    return ex1.m2 * ex1.h * (-_s * _ydd + _c * _xdd - _c * _wd * _xd - _s * _xdd + ex1.h * _wdd)


def approach1_theta_equation() -> sp.Eq:
    """Approach 1, the worked solution's final θ equation (its Equation 3):
    m2 cos θ ÿ1 − m2 sin θ ẍ1 + m2 h θ̈ = −f2x sin θ + f2y cos θ − m2 g cos θ.

    This one is *right* (h times it is the book's θ equation); it is here because it does not
    follow from the worked solution's own lines before it (:func:`approach1_theta_residual`).
    """
    lhs = ex1.m2 * _c * _ydd - ex1.m2 * _s * _xdd + ex1.m2 * ex1.h * _wdd
    return sp.Eq(lhs, -ex1.f2x * _s + ex1.f2y * _c - ex1.m2 * ex1.g * _c)


def approach1_theta_residual() -> sp.Expr:
    """What the worked solution's own θ lines leave over its final θ equation:

    [d/dt ∂L/∂θ̇ − ∂L/∂θ − Q_θ] − h [Equation 3's left side − its right side],

    with its :func:`approach1_momentum_rate_theta`, its :func:`approach1_partial_theta` and its
    (right) Q_θ = h (−f2x sin θ + f2y cos θ). The residual is
    m2 h (cos θ ẍ1 − (sin θ + cos θ) ÿ1 + cos θ (1 − θ̇) ẋ1 + sin θ ẏ1), not zero: the two
    wrong lines do not cancel each other, and subtracting them does not give Equation 3. The
    final equation is right in spite of the lines before it, not because of them.
    """
    theta_force = ex1.h * (-ex1.f2x * _s + ex1.f2y * _c)
    own = approach1_momentum_rate_theta() - approach1_partial_theta() - theta_force
    final = approach1_theta_equation()
    return sp.factor_terms(sp.expand(own - ex1.h * (final.lhs - final.rhs)))


def approach2_lambda() -> sp.Expr:
    """Approach 2, the multiplier with the wrong sign on its force term:

    λ = −m1 m2 θ̇² / (2(m1 + m2)) + [cos θ (m1 f2x − m2 f1x) + sin θ (m1 f2y − m2 f1y)]
        / (2 h (m1 + m2)).

    Substituting q1 − q2, the worked solution uses +h (cos θ, sin θ), but the coordinate map
    gives q1 − q2 = −h (cos θ, sin θ). The right force term is
    [cos θ (m2 f1x − m1 f2x) + sin θ (m2 f1y − m1 f2y)] / (2 h (m1 + m2)).

    The physics decides: pull the particles of a rod at rest apart along it with equal forces
    F, f1 = −F u and f2 = F u with u = (cos θ, sin θ). The rod must hold them together, so its
    force on particle 1, 2λ(q1 − q2) = −2λh u, points towards particle 2: λ < 0. The right λ is
    −F/(2h); the worked solution's is +F/(2h), a rod that pushes the particles apart. The θ̇²
    term is right, so the two agree when the applied forces have no component along the rod.
    """
    m = ex1.m1 + ex1.m2
    force = _c * (ex1.m1 * ex1.f2x - ex1.m2 * ex1.f1x) + _s * (ex1.m1 * ex1.f2y - ex1.m2 * ex1.f1y)
    return -ex1.m1 * ex1.m2 * _wd**2 / (2 * m) + force / (2 * ex1.h * m)


def approach2_particle2_equation() -> sp.Eq:
    """Approach 2, particle 2's final equation with the rod force's sign flipped:
    m2 q̈2 = f2 + 2λ (q1 − q2) − m2 g e_y (the worked solution's last line).

    Its own Equation 2 reads m2 q̈2 = f2 − 2λ(q1 − q2) − m2 g e_y: the rod pushes the two
    particles with opposite forces (Newton's third law); with λ substituted, the sign was lost.
    """
    rod = 2 * ex1.lam * (ex1.q1 - ex1.q2)
    return sp.Eq(ex1.m2 * ex1.q2.diff(t, 2),
                 ex1.f2 + rod - ex1.m2 * ex1.g * sp.Matrix([0, 1]))


def equivalence_particle2_acceleration() -> sp.Matrix:
    """Part (d), the second derivative of the coordinate map with θ̈² for θ̇²:

    ẍ2 = ẍ1 − h cos θ θ̈² − h sin θ θ̈,  ÿ2 = ÿ1 − h sin θ θ̈² + h cos θ θ̈.

    Differentiating x2 = x1 + h cos θ twice gives ẍ2 = ẍ1 − h cos θ θ̇² − h sin θ θ̈: the
    centripetal term is quadratic in the angular *velocity*. (The worked solution's later lines
    use θ̇², so the slip is in the stated derivative only.)
    """
    return sp.Matrix([
        _xdd - ex1.h * _c * _wdd**2 - ex1.h * _s * _wdd,
        _ydd - ex1.h * _s * _wdd**2 + ex1.h * _c * _wdd,
    ])


def newton_euler_momentum_rate(M, V):
    """Newton–Euler, the worked solution's Ṁ V = −[[θ̇ J, −J v], [0, 0]] M V = −ad_V (M V).

    The identity is Ṁ V = −ad_Vᵀ (M V): the transpose (the coadjoint action) is what acts on a
    momentum; ad_V itself acts on twists. The two differ whenever v ≠ 0 or the momentum has a
    force part (:func:`lib.planar.momentum_rate` has the right form).
    """
    from lib import planar

    M, V = sp.Matrix(M), sp.Matrix(V)
    return -planar.ad(V) * (M * V)
