"""Exercise 1 (d) and (e): the three formulations are equivalent — every step machine-checked.

A proof here is a list of :class:`Step` objects. Each step states a claim in words and as an
equation ``lhs = rhs`` between sympy expressions built from the three chapters' own equations
(:mod:`lib.exercise1.approach1`, :mod:`lib.exercise1.approach2`, :mod:`lib.exercise1.newton_euler`);
its :attr:`Step.residual` is ``lhs − rhs`` simplified, and the step holds when that is exactly zero.
The chapters display the steps; the tests assert every residual is 0 — and that a wrong equation
(the worked solution's, for instance) makes one non-zero, so the proofs can fail.

Equations enter in *residual form*: an equation ``lhs = rhs`` is the expression ``lhs − rhs``,
which vanishes on every motion of the system. Combining equations means combining residuals.

(a) ⇔ (b) rests on the coordinate map Q(q) = (q1, q1 + h(cos θ, sin θ)) from Approach 1's
coordinates q = (x1, y1, θ) to Approach 2's Q = (x1, y1, x2, y2), and its 4×3 Jacobian
J_Q = ∂Q/∂q: projecting the Cartesian equations onto the tangent space of the constraint,
J_Qᵀ E_b = E_a, and the multiplier drops out because J_Qᵀ ∇c = 0.

(a) ⇔ (c) rests on the twist map V = T(q) q̇ with T = [[I₂, −J q1], [0, 1]] (det T = 1):
by virtual power, Q = Tᵀ F, and Tᵀ E_c = E_a.

>>> all(step.holds for step in b_implies_a())
True
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache, cached_property

import sympy as sp

from lib.exercise1 import approach1, approach2, newton_euler
from lib.symbols import ex1, t

__all__ = [
    "COLLECTED",
    "E_A",
    "E_B",
    "E_C",
    "ROW_NAMES",
    "WRENCH",
    "Step",
    "a_implies_b",
    "a_implies_c",
    "b_implies_a",
    "c_implies_a",
    "cartesian_jacobian",
    "residuals",
    "tangent_projection",
    "to_generalized",
    "twist_map",
]

_q = sp.Matrix(approach1.COORDINATES)
_q_dot = _q.diff(t)
_q_ddot = _q_dot.diff(t)
_s, _c = sp.sin(ex1.theta), sp.cos(ex1.theta)

#: Names of the residuals, for showing which rows a step combines: Approach 1's (x1, y1, θ),
#: Approach 2's (x1, y1, x2, y2) and Newton–Euler's (force x, force y, moment about O) rows.
E_A = sp.ImmutableMatrix([sp.Symbol(rf"E_{{a,{k}}}") for k in ("x_1", "y_1", r"\theta")])
E_B = sp.ImmutableMatrix([sp.Symbol(rf"E_{{b,{k}}}") for k in ("x_1", "y_1", "x_2", "y_2")])
E_C = sp.ImmutableMatrix([sp.Symbol(rf"E_{{c,{k}}}") for k in ("x", "y", r"\theta")])
#: Names of a wrench's rows (force x, force y, moment about the origin).
WRENCH = sp.ImmutableMatrix(sp.symbols(r"F_x F_y \tau_O"))
#: The rows a step's right-hand side names (:attr:`Step.rhs_name`) stand for, one name per row:
#: the residuals, the generalized forces Q and the gravity rows.
ROW_NAMES = {
    "E_a": list(E_A), "E_c": list(E_C),
    "Q": [sp.Symbol(rf"Q_{{{k}}}") for k in ("x_1", "y_1", r"\theta")],
    r"-\partial V/\partial q": [rf"-\partial V/\partial {k}" for k in ("x_1", "y_1", r"\theta")],
}
#: What a row of these proofs is written in, in this order (then the forces and gravity): the
#: accelerations of Approach 1's coordinates and the centripetal θ̇².
COLLECTED = (ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), ex1.theta.diff(t, 2), ex1.theta.diff(t) ** 2)


@dataclass(frozen=True)
class Step:
    """One step of a proof: ``lhs = rhs``, with a sentence saying what it shows."""

    claim: str
    lhs: object
    rhs: object
    #: What lhs is built from, in names (:data:`E_A`, :data:`E_B`, :data:`E_C`,
    #: :data:`WRENCH`): which rows are combined with which factors. None for a step that
    #: combines nothing.
    combination: object = None
    #: The names' values: substituting them into ``combination`` gives ``lhs``.
    names: tuple = ()
    #: A name for the right side, as a person writes it (LaTeX), or None.
    rhs_name: str | None = None

    @cached_property
    def result(self):
        """lhs simplified: what the combination comes to."""
        value = sp.expand(sp.sympify(self.lhs))
        if isinstance(value, sp.MatrixBase):
            return sp.ImmutableMatrix(value.applyfunc(_simplify))
        return _simplify(value)

    @cached_property
    def residual(self):
        """lhs − rhs, simplified; exactly 0 (or a zero matrix) when the step holds."""
        difference = sp.expand(sp.sympify(self.lhs) - sp.sympify(self.rhs))
        if isinstance(difference, sp.MatrixBase):
            return sp.ImmutableMatrix(difference.applyfunc(_simplify))
        return _simplify(difference)

    @property
    def holds(self) -> bool:
        r = self.residual
        return bool(r.is_zero_matrix) if isinstance(r, sp.MatrixBase) else r == 0


def _simplify(expr):
    expr = sp.expand(sp.expand_trig(expr))
    expr = sp.expand(expr.subs(_s**2, 1 - _c**2)) if expr.has(_s) else expr
    return sp.simplify(expr) if expr != 0 else expr


def residuals(equations) -> sp.ImmutableMatrix:
    """The column of ``lhs − rhs`` of a sequence of equations (Eq, or matrix Eq)."""
    out = []
    for eq in equations:
        difference = eq.lhs - eq.rhs
        out.extend(difference if isinstance(difference, sp.MatrixBase) else [difference])
    return sp.ImmutableMatrix(out)


# --------------------------------------------------------------------------- (a) ⇔ (b)
def to_generalized(expr, q2_ddot=None):
    """Approach 2's coordinates in terms of Approach 1's: q2, q̇2, q̈2 by the coordinate map
    q2 = q1 + h (cos θ, sin θ) and its time derivatives (highest derivative first).

    ``q2_ddot`` replaces the second derivative (a test passes the worked solution's)."""
    q2 = approach1.coordinate_map()
    pairs = []
    for order in (2, 1, 0):
        for i, q in enumerate((ex1.x2, ex1.y2)):
            value = q2[i].diff(t, order)
            if order == 2 and q2_ddot is not None:
                value = q2_ddot[i]
            pairs.append((q.diff(t, order) if order else q, value))
    return sp.sympify(expr).subs(pairs)


@cache
def cartesian_jacobian() -> sp.ImmutableMatrix:
    """J_Q = ∂Q/∂q (4×3): how Approach 1's coordinates move Approach 2's, Q = (q1, q2(q))."""
    Q = sp.Matrix([*ex1.q1, *approach1.coordinate_map()])
    return sp.ImmutableMatrix(Q.jacobian(_q))


def _cartesian_residuals(equations_b, q2_ddot=None):
    equations_b = approach2.equations_of_motion() if equations_b is None else equations_b
    return sp.Matrix(residuals(equations_b)).applyfunc(lambda e: to_generalized(e, q2_ddot))


def b_implies_a(equations_b=None, q2_ddot=None) -> list[Step]:
    """(b) ⇒ (a): Approach 2's four equations, with q2 by the coordinate map, combine into
    Approach 1's three.

    ``equations_b`` defaults to :func:`lib.exercise1.approach2.equations_of_motion` (order x1,
    y1, x2, y2) and ``q2_ddot`` to the second derivative of the coordinate map; pass others to test
    whether *they* imply (a).
    """
    E_b = _cartesian_residuals(equations_b, q2_ddot)
    E_a = residuals(approach1.equations_of_motion())
    n = sp.Matrix([-_s, _c])  # across the rod
    rod = sp.Matrix([ex1.x1, ex1.y1]) - approach1.coordinate_map()
    names = tuple(zip(E_B, E_b, strict=True))
    return [
        Step("The x equations of the two particles add up to Approach 1's x1 equation: the rod "
             "forces on the two particles cancel (Newton's third law).",
             E_b[0] + E_b[2], E_a[0], E_B[0] + E_B[2], names, "E_{a,x_1}"),
        Step("The y equations add up to Approach 1's y1 equation, gravity included.",
             E_b[1] + E_b[3], E_a[1], E_B[1] + E_B[3], names, "E_{a,y_1}"),
        Step("Particle 2's equations projected across the rod, times h, give Approach 1's θ "
             "equation.",
             ex1.h * (n[0] * E_b[2] + n[1] * E_b[3]), E_a[2],
             ex1.h * (n[0] * E_B[2] + n[1] * E_B[3]), names, r"E_{a,\theta}"),
        Step("λ drops out of that projection: the rod force 2λ(q1 − q2) is along the rod, and "
             "(q1 − q2) is perpendicular to n = (−sin θ, cos θ).",
             sp.expand(n.dot(rod)), 0),
    ]


def tangent_projection(equations_b=None) -> list[Step]:
    """The principle behind (b) ⇒ (a): J_Qᵀ E_b = E_a, and J_Qᵀ ∇c = 0 on the constraint.

    The columns of J_Q span the directions the constrained system can move in (the tangent
    space of c = 0); ∇c is normal to it. Projecting the Cartesian equations onto the tangent
    space removes exactly the constraint force, which is along ∇c.
    """
    E_b = _cartesian_residuals(equations_b)
    E_a = residuals(approach1.equations_of_motion())
    J_Q = cartesian_jacobian()
    grad_c = sp.Matrix([approach2.constraint()]).jacobian(list(ex1.cartesian)).T
    return [
        Step("The Jacobian of the coordinate map projects Approach 2's equations onto "
             "Approach 1's: J_Qᵀ E_b = E_a.", J_Q.T * E_b, E_a, J_Q.T * sp.Matrix(E_B),
             tuple(zip(E_B, E_b, strict=True)), "E_a"),
        Step("The constraint's gradient is normal to the tangent space: J_Qᵀ ∇c = 0, so the "
             "constraint force λ ∇c does no virtual work and vanishes from the projection.",
             J_Q.T * grad_c.applyfunc(to_generalized), sp.zeros(3, 1)),
    ]


@cache
def _approach1_solution() -> dict:
    """q̈ solved from Approach 1's equations (symbolic): the motion (a) describes."""
    solution = approach1.mass_matrix().LUsolve(approach1.forcing())
    return dict(zip(_q_ddot, solution, strict=True))


def a_implies_b(multiplier=None) -> list[Step]:
    """(a) ⇒ (b): given a motion satisfying (a), put particle 2 where the coordinate map says
    and choose λ from the rod direction; then all four Cartesian equations and the constraint
    hold.

    λ is defined by projecting particle 1's equation on the rod (the only component (a) does
    not already fix): 2λ |q1 − q2|² = (q1 − q2)ᵀ(m1 q̈1 − f1 + m1 g e_y). ``multiplier``
    replaces this definition (a test passes the worked solution's λ).
    """
    rod = sp.Matrix([ex1.x1, ex1.y1]) - approach1.coordinate_map()
    e_y = sp.Matrix([0, 1])
    q1_ddot = ex1.q1.diff(t, 2)
    defined = (rod.dot(ex1.m1 * q1_ddot - ex1.f1 + ex1.m1 * ex1.g * e_y)) / (2 * ex1.h**2)
    lam = defined if multiplier is None else multiplier
    motion = _approach1_solution()
    E_b = _cartesian_residuals(None).subs(ex1.lam, lam).subs(motion)
    closed = to_generalized(approach2.multiplier_in_theta())
    return [
        Step("On the coordinate map the constraint holds identically: |q1 − q2|² − h² = 0.",
             to_generalized(approach2.constraint()), 0),
        Step("With q̈ from (a) and λ from the rod direction, the four Cartesian equations "
             "hold.", E_b, sp.zeros(4, 1)),
        Step("That λ is Approach 2's closed form: the multiplier is the same.",
             sp.sympify(lam).subs(motion), closed),
    ]


# --------------------------------------------------------------------------- (a) ⇔ (c)
@cache
def twist_map() -> sp.ImmutableMatrix:
    """T(q) with V = T(q) q̇: T = [[I₂, −J q1], [0, 1]] — from v = q̇1 − θ̇ J q1, ω = θ̇.

    det T = 1, so the map is invertible for every q.
    """
    V = sp.Matrix(newton_euler.twist())
    return sp.ImmutableMatrix(V.jacobian(_q_dot))


def c_implies_a(equations_c=None) -> list[Step]:
    """(c) ⇒ (a): the Newton–Euler equations, multiplied by Tᵀ, are Approach 1's.

    ``equations_c`` defaults to
    :func:`lib.exercise1.newton_euler.equations_in_generalized_accelerations` (the three rows of
    d/dt(MV) = F with V̇ in q̈).
    """
    if equations_c is None:
        equations_c = newton_euler.equations_in_generalized_accelerations()
    E_c = residuals(equations_c)
    E_a = residuals(approach1.equations_of_motion())
    T = twist_map()
    q1_cross = sp.Matrix([[ex1.y1, -ex1.x1]])  # row 3 of Tᵀ, apart from the 1
    F, F_g = newton_euler.applied_wrench(), newton_euler.gravity_wrench()
    names_c = tuple(zip(E_C, E_c, strict=True))
    return [
        Step("The twist is linear in the velocities: V = T(q) q̇.",
             newton_euler.twist(), T * _q_dot),
        Step("T is invertible for every configuration.", T.det(), 1),
        Step("Virtual power: the applied forces' wrench, mapped by Tᵀ, is Approach 1's "
             "generalized force, Tᵀ F = Q.",
             T.T * F, approach1.generalized_forces(), T.T * sp.Matrix(WRENCH),
             tuple(zip(WRENCH, F, strict=True)), "Q"),
        Step("Gravity's wrench maps to minus Approach 1's gravity terms, Tᵀ F_g = −∂V/∂q.",
             T.T * F_g, -approach1.gravity_terms(), T.T * sp.Matrix(WRENCH),
             tuple(zip(WRENCH, F_g, strict=True)), r"-\partial V/\partial q"),
        Step("So Tᵀ times the Newton–Euler equations is Approach 1's equations.",
             T.T * E_c, E_a, T.T * sp.Matrix(E_C), names_c, "E_a"),
        Step("Its third row, written out: the moment about the origin minus q1 × (the force "
             "balance) is the moment about particle 1 — Approach 1's θ equation.",
             E_c[2] + (q1_cross * sp.Matrix(E_c[:2]))[0], E_a[2],
             E_C[2] + (q1_cross * sp.Matrix(E_C[:2]))[0], names_c, r"E_{a,\theta}"),
    ]


def a_implies_c(equations_a=None) -> list[Step]:
    """(a) ⇒ (c): Approach 1's equations, multiplied by T⁻ᵀ, are the Newton–Euler equations.
    ``equations_a`` defaults to :func:`lib.exercise1.approach1.equations_of_motion`."""
    if equations_a is None:
        equations_a = approach1.equations_of_motion()
    E_a = residuals(equations_a)
    E_c = residuals(newton_euler.equations_in_generalized_accelerations())
    T_inv_T = twist_map().inv().T
    return [
        Step("T⁻ᵀ exists (det T = 1) and undoes the projection: T⁻ᵀ E_a = E_c.",
             T_inv_T * E_a, E_c, T_inv_T * sp.Matrix(E_A), tuple(zip(E_A, E_a, strict=True)),
             "E_c"),
        Step("In words: rows 1 and 2 are unchanged (the force balance), and row 3 adds back "
             "q1 × (the force balance) to turn the moment about particle 1 into the moment "
             "about the origin.", T_inv_T, sp.Matrix([[1, 0, 0], [0, 1, 0],
                                                      [-ex1.y1, ex1.x1, 1]])),
    ]
