"""Four-bar dynamics by Newton–Euler, symbolic: each link in spatial (screw) form with the
algebra of :mod:`lib.planar`, the pin forces with Newton's third law built in, and the nine
equations A x = b in the pin forces and the crank torque.

The conventions (geometry, coordinates, pin-force signs) are those of
:mod:`lib.fourbar.linkage`; the kinematics comes from :mod:`lib.fourbar.kinematics`, and
:func:`lib.fourbar.numeric.inverse_dynamics` solves the system numerically.

>>> ne = newton_euler_equations()
>>> list(ne["unknowns"]) == list(PIN_UNKNOWNS)
True
>>> ne["links"][0]["name"]
'crank OA'
"""

from __future__ import annotations

import functools

import sympy as sp

from lib import planar
from lib.fourbar.kinematics import angular_velocities, centres_of_mass, points, tidy
from lib.fourbar.linkage import COORDINATES, INERTIAS, MASSES
from lib.symbols import fourbar as S
from lib.symbols import t

__all__ = ["PIN_UNKNOWNS", "newton_euler_equations", "pin_matrix", "pin_wrenches"]

#: The unknowns x of the Newton–Euler system A x = b: the pin forces and the crank torque.
PIN_UNKNOWNS = (S.F_Ox, S.F_Oy, S.F_Ax, S.F_Ay, S.F_Bx, S.F_By, S.F_Cx, S.F_Cy, S.tau)


# =========================================================================== Newton–Euler
def pin_wrenches(P: dict) -> list:
    """The wrenches (about O) of the pin forces and the torque on each link, with Newton's third
    law: link 1 feels F_O at O and −F_A at A, link 2 F_A at A and −F_B at B, link 3 F_B at B
    and F_C at C; τ acts on link 1."""
    F = {k: sp.Matrix([getattr(S, f"F_{k}x"), getattr(S, f"F_{k}y")]) for k in "OABC"}
    tau = sp.Matrix([0, 0, S.tau])
    link1 = planar.wrench(F["O"], P["O"]) - planar.wrench(F["A"], P["A"]) + tau
    link2 = planar.wrench(F["A"], P["A"]) - planar.wrench(F["B"], P["B2"])
    link3 = planar.wrench(F["B"], P["B3"]) + planar.wrench(F["C"], P["C"])
    return [link1, link2, link3]


def pin_matrix(P: dict) -> sp.Matrix:
    """The 9×9 matrix A of the Newton–Euler system A x = b: row block i holds the coefficients
    of the unknowns x = (F_O, F_A, F_B, F_C, τ) in link i's pin wrench (:func:`pin_wrenches`),
    so it depends on the pin positions ``P`` alone (``P["B2"]``, ``P["B3"]``: B as the coupler's
    and as the rocker's end). With symbols for the positions it shows the pattern: a force f at
    p enters as the rows (f_x, f_y, p_x f_y − p_y f_x).

    >>> import sympy as sp
    >>> Ax, Ay = sp.symbols("A_x A_y")
    >>> P = {"O": sp.zeros(2, 1), "A": sp.Matrix([Ax, Ay]), "B2": sp.zeros(2, 1),
    ...      "B3": sp.zeros(2, 1), "C": sp.zeros(2, 1)}
    >>> pin_matrix(P)[2, :]
    Matrix([[0, 0, A_y, -A_x, 0, 0, 0, 0, 1]])
    """
    return sp.Matrix.vstack(*(w.jacobian(PIN_UNKNOWNS) for w in pin_wrenches(P)))


_RATE_TERMS = [q.diff(t, k) for k in (2, 1) for q in COORDINATES]


@functools.cache
def _newton_euler():
    links = []
    pins = pin_wrenches(points())
    rhs = []
    names = ("crank OA", "coupler AB", "rocker CB")
    for i, (m, I, c, w) in enumerate(zip(MASSES, INERTIAS, centres_of_mass(),
                                         angular_velocities(), strict=True)):
        V = sp.expand(planar.twist_from_point_velocity(c, c.diff(t), w))
        V_dot = V.diff(t)
        M = planar.spatial_inertia(m, c, I)
        M_dot = planar.spatial_inertia_dot(m, c, c.diff(t))
        rate = planar.momentum_rate(M, V, V_dot)
        weight = planar.weight_wrench(m, c, S.G)
        links.append({
            "name": names[i], "centre": sp.ImmutableMatrix(c), "twist": sp.ImmutableMatrix(V),
            "twist_rate": sp.ImmutableMatrix(V_dot), "inertia": sp.ImmutableMatrix(M),
            "inertia_dot": sp.ImmutableMatrix(M_dot),
            "momentum_rate": sp.ImmutableMatrix(rate), "weight": sp.ImmutableMatrix(weight),
            "pin_wrench": sp.ImmutableMatrix(pins[i]),
        })
        rhs.append((rate - weight).applyfunc(lambda e: tidy(e, [*_RATE_TERMS, S.G])))
    return {
        "links": tuple(links),
        "unknowns": sp.ImmutableMatrix(PIN_UNKNOWNS),
        "A": sp.ImmutableMatrix(pin_matrix(points())),
        "b": sp.ImmutableMatrix(sp.Matrix.vstack(*rhs)),
    }


def newton_euler_equations() -> dict:
    """Newton–Euler for each link in spatial (screw) form, d/dt (M_i V_i) = F_i, assembled.

    For link i with centre c_i and angular velocity ω_i: the twist V_i = (ċ_i − ω_i J c_i, ω_i)
    (:func:`lib.planar.twist_from_point_velocity`), the spatial inertia M_i
    (:func:`lib.planar.spatial_inertia`), the momentum rate M_i V̇_i − ad_{V_i}ᵀ M_i V_i
    (:func:`lib.planar.momentum_rate`) and the applied wrench F_i = pin wrenches + weight
    (+ τ on link 1), with F_O, −F_A on link 1; F_A, −F_B on link 2; F_B, F_C on link 3.

    Moving the weights to the right gives nine equations linear in the unknowns
    x = (F_Ox, F_Oy, F_Ax, F_Ay, F_Bx, F_By, F_Cx, F_Cy, τ): ``A x = b``, A (9×9) from the
    pin geometry, b the momentum rates minus the weights. Returns ``{"links": (one dict per
    link: name, centre, twist, twist_rate, inertia, inertia_dot (Ṁ_i, with the corner
    2 m_i c_iᵀ ċ_i), momentum_rate, weight, pin_wrench),
    "unknowns", "A", "b"}``. A is singular exactly at a dead point,
    sin(θ + φ − ψ) = 0.

    >>> ne = newton_euler_equations()
    >>> ne["A"].shape, ne["links"][2]["twist"].T
    ((9, 9), Matrix([[0, -g*Derivative(psi(t), t), Derivative(psi(t), t)]]))
    """
    result = dict(_newton_euler())
    result["links"] = tuple(dict(link) for link in result["links"])
    return result
