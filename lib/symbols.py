"""The book's sympy symbols, defined once and shared by every chapter, test and check.

Two namespaces, one per exercise of the homework, keep the homework's own names even where
the two exercises reuse a letter (in exercise 1 ``g`` is gravity and ``h`` the rod length;
in exercise 2 ``g`` is the ground link's length, ``G`` gravity and ``h`` the coupler length):

>>> from lib.symbols import ex1, fourbar
>>> ex1.q2_of(ex1.q1, ex1.theta).T        # the coordinate map of Fig. 1
Matrix([[h*cos(theta(t)) + x1(t), h*sin(theta(t)) + y1(t)]])
>>> fourbar.G, fourbar.g                  # gravity and the ground length of Fig. 2
(G, g)

Conventions (stated here and on the notation page, used everywhere):

- SI units; angles in radians, counter-clockwise positive, measured from the +x axis unless
  the symbol's description says otherwise (φ is measured from the crank).
- Gravity points along −y: its force on a mass m is (0, −m g) in exercise 1, (0, −m G) in 2.
- Coordinates that move are functions of time made with ``dynamicsymbols`` (time is
  :data:`t`, the same object sympy.physics.mechanics differentiates by), so ``diff(x1, t)``
  is ẋ1 and sympy.physics.mechanics can check our derivations directly.
- Lengths and masses are positive, inertias non-negative, forces and gravity real: these
  assumptions let sympy simplify ``sqrt(h**2)`` to ``h`` and nothing more.

Every symbol carries a meaning and a unit (:data:`ex1.table`, :data:`fourbar.table`), from
which the notation page renders its tables, so the page and the code cannot disagree.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

__all__ = ["DERIVATIVE_SUFFIX", "Entry", "ex1", "fourbar", "plain_name", "t", "to_plain"]

#: Time: the symbol ``dynamicsymbols`` functions depend on.
t = dynamicsymbols._t


@dataclass(frozen=True)
class Entry:
    """One row of a notation table: a symbol, what it means, its SI unit."""

    name: str  # the attribute name in the namespace, e.g. "f1x"
    symbol: sp.Basic
    meaning: str
    unit: str


class _Namespace:
    """A read-only bag of symbols that remembers each one's meaning and unit."""

    def __init__(self, title: str):
        object.__setattr__(self, "title", title)
        object.__setattr__(self, "table", [])

    def _add(self, name: str, symbol: sp.Basic, meaning: str, unit: str) -> sp.Basic:
        object.__setattr__(self, name, symbol)
        self.table.append(Entry(name, symbol, meaning, unit))
        return symbol

    def __setattr__(self, name, value):
        raise AttributeError(f"lib.symbols.{self.title} is read-only (tried to set {name!r})")

    def __repr__(self) -> str:
        return f"<symbols of {self.title}: {', '.join(e.name for e in self.table)}>"


def _const(ns, name, sympy_name, meaning, unit, **assumptions):
    return ns._add(name, sp.Symbol(sympy_name, **assumptions), meaning, unit)


def _moving(ns, name, sympy_name, meaning, unit):
    return ns._add(name, dynamicsymbols(sympy_name, real=True), meaning, unit)


# --------------------------------------------------------------------------- exercise 1
ex1 = _Namespace("exercise 1")
_const(ex1, "m1", "m1", "mass of particle 1", "kg", positive=True)
_const(ex1, "m2", "m2", "mass of particle 2", "kg", positive=True)
_const(ex1, "h", "h", "length of the massless rigid rod", "m", positive=True)
_const(ex1, "g", "g", "gravitational acceleration (acts along −y)", "m/s²", real=True)
_const(ex1, "f1x", "f_1x", "x component of the applied force f1 on particle 1", "N", real=True)
_const(ex1, "f1y", "f_1y", "y component of the applied force f1 on particle 1", "N", real=True)
_const(ex1, "f2x", "f_2x", "x component of the applied force f2 on particle 2", "N", real=True)
_const(ex1, "f2y", "f_2y", "y component of the applied force f2 on particle 2", "N", real=True)
_moving(ex1, "x1", "x1", "x coordinate of particle 1", "m")
_moving(ex1, "y1", "y1", "y coordinate of particle 1", "m")
_moving(ex1, "theta", "theta", "angle of the rod from the +x axis, q1 → q2", "rad")
_moving(ex1, "x2", "x2", "x coordinate of particle 2 (Approach 2 coordinate)", "m")
_moving(ex1, "y2", "y2", "y coordinate of particle 2 (Approach 2 coordinate)", "m")
_moving(ex1, "lam", "lambda", "Lagrange multiplier of the rod constraint (Approach 2)", "N/m")
_const(ex1, "alpha", "alpha", "Baumgarte damping gain of the constraint (simulation)", "1/s",
       nonnegative=True)
_const(ex1, "beta", "beta", "Baumgarte stiffness gain of the constraint (simulation)", "1/s",
       nonnegative=True)
object.__setattr__(ex1, "q1", sp.Matrix([ex1.x1, ex1.y1]))
object.__setattr__(ex1, "q2", sp.Matrix([ex1.x2, ex1.y2]))
object.__setattr__(ex1, "f1", sp.Matrix([ex1.f1x, ex1.f1y]))
object.__setattr__(ex1, "f2", sp.Matrix([ex1.f2x, ex1.f2y]))
#: Approach 1's generalized coordinates [q1, θ] and Approach 2's Cartesian ones [q1, q2].
object.__setattr__(ex1, "generalized", (ex1.x1, ex1.y1, ex1.theta))
object.__setattr__(ex1, "cartesian", (ex1.x1, ex1.y1, ex1.x2, ex1.y2))


def _q2_of(q1, theta, h=ex1.h):
    """The coordinate map of Fig. 1: q2 = q1 + h (cos θ, sin θ)."""
    return sp.Matrix(q1) + h * sp.Matrix([sp.cos(theta), sp.sin(theta)])


object.__setattr__(ex1, "q2_of", _q2_of)

# --------------------------------------------------------------------------- exercise 2
fourbar = _Namespace("exercise 2 (four-bar linkage)")
_const(fourbar, "a", "a", "length of the crank OA (link 1)", "m", positive=True)
_const(fourbar, "h", "h", "length of the coupler AB (link 2)", "m", positive=True)
_const(fourbar, "b", "b", "length of the rocker CB (link 3)", "m", positive=True)
_const(fourbar, "g", "g", "length of the ground link OC; C = (g, 0)", "m", positive=True)
for _i, _link in ((1, "crank"), (2, "coupler"), (3, "rocker")):
    _const(fourbar, f"m{_i}", f"m{_i}", f"mass of link {_i} (the {_link})", "kg", positive=True)
for _i in (1, 2, 3):
    _const(
        fourbar,
        f"I{_i}",
        f"I{_i}",
        f"moment of inertia of link {_i} about its centre of mass (0: point mass)",
        "kg·m²",
        nonnegative=True,
    )
_const(fourbar, "G", "G", "gravitational acceleration (acts along −y)", "m/s²", real=True)
_moving(fourbar, "theta", "theta", "crank angle: OA from the +x axis", "rad")
_moving(fourbar, "phi", "phi", "coupler angle relative to the crank: AB from OA's direction", "rad")
_moving(fourbar, "psi", "psi", "rocker angle: CB from the +x axis", "rad")
_moving(fourbar, "tau", "tau", "actuation torque applied to the crank at O", "N·m")
for _pin, _what in (
    ("O", "of the ground on link 1 at O"),
    ("A", "of link 1 on link 2 at A"),
    ("B", "of link 2 on link 3 at B"),
    ("C", "of the ground on link 3 at C"),
):
    for _axis in "xy":
        _const(
            fourbar, f"F_{_pin}{_axis}", f"F_{_pin}{_axis}", f"{_axis} component of the force "
            f"{_what}", "N", real=True,
        )
del _i, _link, _pin, _what, _axis


# --------------------------------------------------------------------------- plain symbols
#: The suffix of the plain name of a coordinate's derivative of each order (see plain_name).
DERIVATIVE_SUFFIX = {0: "", 1: "_dot", 2: "_ddot"}


def plain_name(coordinate: sp.Basic, order: int = 0) -> str:
    """Name of the plain symbol standing for a coordinate's derivative of a given order.

    These names are the keys of the book's numeric interfaces:

    >>> plain_name(ex1.theta, 1), plain_name(ex1.x1, 2)
    ('theta_dot', 'x1_ddot')
    """
    base = coordinate.func.__name__
    if base == "lambda":
        base = "lam"
    return base + DERIVATIVE_SUFFIX[order]


def to_plain(expr, coordinates):
    """Replace the coordinates q(t) and their first and second time derivatives by plain
    symbols named ``q``, ``q_dot``, ``q_ddot`` (see :func:`plain_name`).

    Equations of motion are compared and lambdified in these variables, with q, q̇ and q̈
    independent. The highest derivatives are replaced first so that ``diff(q, t, 2)`` does not
    turn into the derivative of a plain symbol.

    >>> to_plain(sp.diff(ex1.theta, t, 2) + ex1.theta, [ex1.theta])
    theta + theta_ddot
    """
    substitutions = {}
    for order in (2, 1, 0):
        for q in coordinates:
            key = q.diff(t, order) if order else q
            substitutions[key] = sp.Symbol(plain_name(q, order), real=True)
    pairs = list(substitutions.items())  # an ordered list: derivatives before the coordinate
    if isinstance(expr, sp.MatrixBase):
        return expr.subs(pairs)
    return sp.sympify(expr).subs(pairs)
