"""Four-bar kinematics, symbolic: the loop closure, the velocity and acceleration ratios along
it, the pin positions, the centres of mass and the angular velocities of the links.

The conventions (geometry, coordinates, branches, primes) are those of
:mod:`lib.fourbar.linkage`. Results are sympy expressions in the symbols of :mod:`lib.symbols`
(θ(t), φ(t), ψ(t)); the ratios along the closure are written with the placeholders
:data:`DPHI`, :data:`DPSI`, :data:`DDPHI`, :data:`DDPSI` (φ', ψ', φ'', ψ''). :func:`along`
(d/dθ along the closure), :func:`tidy` (collection in the ratios) and :func:`in_theta` (the
placeholders written out) serve the dynamics modules; :mod:`lib.fourbar.numeric` evaluates the
ratios numerically.

>>> dphi, dpsi = velocity_ratios()
>>> along(S.theta + S.phi)
phi' + 1
"""

from __future__ import annotations

import functools

import sympy as sp

from lib.fourbar.linkage import COORDINATES
from lib.symbols import fourbar as S
from lib.symbols import t

__all__ = [
    "DDPHI",
    "DDPSI",
    "DPHI",
    "DPSI",
    "acceleration_ratios",
    "along",
    "angular_velocities",
    "centres_of_mass",
    "in_theta",
    "loop_closure",
    "points",
    "tidy",
    "velocity_ratios",
]

#: Placeholders for the ratios along the closure, φ' = dφ/dθ, ψ' = dψ/dθ, φ'' and ψ''. The
#: ``in_ratios=True`` forms of the symbolic results keep them; :func:`velocity_ratios` and
#: :func:`acceleration_ratios` give their values in θ, φ, ψ.
DPHI, DPSI, DDPHI, DDPSI = sp.symbols("phi' psi' phi'' psi''", real=True)

_theta, _phi, _psi = S.theta, S.phi, S.psi


def _e(angle):
    return sp.Matrix([sp.cos(angle), sp.sin(angle)])


@functools.cache
def points() -> dict:
    """The pins' positions: O, A, C and B twice, ``"B2"`` as the coupler's end A + h e(θ + φ)
    and ``"B3"`` as the rocker's end C + b e(ψ) (equal on the closure). Cached: the same dict
    on every call, to be read, not changed.

    >>> points()["B3"].T
    Matrix([[b*cos(psi(t)) + g, b*sin(psi(t))]])
    """
    A = S.a * _e(_theta)
    C = sp.Matrix([S.g, 0])
    return {
        "O": sp.Matrix([0, 0]),
        "A": A,
        "B2": A + S.h * _e(_theta + _phi),  # B as the coupler's end
        "B3": C + S.b * _e(_psi),  # B as the rocker's end (equal on the closure)
        "C": C,
    }


def centres_of_mass() -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """The links' centres of mass, the midpoints of OA, AB and CB:

    c1 = (a/2) e(θ), c2 = a e(θ) + (h/2) e(θ + φ), c3 = (g, 0) + (b/2) e(ψ), e(α) = (cos α, sin α).

    >>> centres_of_mass()[2].T
    Matrix([[b*cos(psi(t))/2 + g, b*sin(psi(t))/2]])
    """
    P = points()
    return (P["A"] / 2, P["A"] + S.h / 2 * _e(_theta + _phi), P["C"] + S.b / 2 * _e(_psi))


def loop_closure() -> sp.ImmutableMatrix:
    """The loop-closure constraint Φ(θ, φ, ψ) = 0, the two components of

    Φ = a e(θ) + h e(θ + φ) − (g, 0) − b e(ψ)

    (B reached along the coupler minus B reached along the rocker).

    >>> loop_closure()[1]
    a*sin(theta(t)) - b*sin(psi(t)) + h*sin(phi(t) + theta(t))
    """
    P = points()
    return sp.ImmutableMatrix(P["B2"] - P["B3"])


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


@functools.cache
def _velocity_ratios():
    # Differentiate Φ = 0 in time: Φ_θ θ̇ + Φ_φ φ̇ + Φ_ψ ψ̇ = 0, two linear equations for
    # (φ', ψ') = (φ̇, ψ̇)/θ̇, solved by Cramer's rule (each cross product of two columns is a
    # sine of an angle difference).
    Phi = sp.Matrix(loop_closure())
    cols = [Phi.diff(q) for q in COORDINATES]
    det = sp.trigsimp(_cross(cols[1], cols[2]))
    dphi = sp.expand(sp.cancel(sp.trigsimp(_cross(-cols[0], cols[2])) / det))
    dpsi = sp.cancel(sp.trigsimp(_cross(cols[1], -cols[0])) / det)
    return dphi, dpsi


def velocity_ratios() -> tuple[sp.Expr, sp.Expr]:
    """(dφ/dθ, dψ/dθ) along the closure, in θ, φ, ψ: the solution of Φ_θ + Φ_φ φ' + Φ_ψ ψ' = 0,

    φ' = a sin(ψ − θ) / (h sin(θ + φ − ψ)) − 1,   ψ' = a sin φ / (b sin(θ + φ − ψ)).

    Both are unbounded at a toggle, sin(θ + φ − ψ) = 0.

    >>> velocity_ratios()[1]
    a*sin(phi(t))/(b*sin(phi(t) - psi(t) + theta(t)))
    """
    return _velocity_ratios()


def along(expr):
    """d/dθ along the closure of an expression in θ, φ, ψ and the placeholders φ', ψ'."""
    return (sp.diff(expr, _theta) + sp.diff(expr, _phi) * DPHI + sp.diff(expr, _psi) * DPSI
            + sp.diff(expr, DPHI) * DDPHI + sp.diff(expr, DPSI) * DDPSI)


def tidy(expr, variables=()):
    """Collect in the given variables and then in the ratios, each coefficient trig-simplified.

    φ' is collected through the coupler's absolute ratio 1 + φ' = d(θ + φ)/dθ, in which the
    formulas are shortest (e.g. I2 (φ' + 1)², not I2 (φ'² + 2 φ' + 1)).
    """
    w = sp.Dummy("w")
    expr = sp.expand(sp.sympify(expr).xreplace({DPHI: w - 1}))
    outer = sp.collect(expr, list(variables), evaluate=False) if variables else {1: expr}
    terms = []
    for key, coefficient in outer.items():
        inner = sp.collect(coefficient, [w, DPSI, DDPHI, DDPSI], evaluate=False)
        terms.append(key * sp.factor_terms(sp.Add(*(
            sp.factor_terms(sp.trigsimp(c)) * k for k, c in inner.items()))))
    return sp.Add(*terms).xreplace({w: 1 + DPHI})


def _ratios_substitution():
    dphi, dpsi = _velocity_ratios()
    ddphi, ddpsi = _acceleration_ratios()
    return [(DDPHI, ddphi), (DDPSI, ddpsi), (DPHI, dphi), (DPSI, dpsi)]


def in_theta(expr):
    """Replace φ'', ψ'', then φ', ψ' by their expressions in θ, φ, ψ."""
    for placeholder, value in _ratios_substitution():
        expr = expr.xreplace({placeholder: value})
    return expr


@functools.cache
def _acceleration_ratios():
    # Differentiate Φ_θ + Φ_φ φ' + Φ_ψ ψ' = 0 once more along the closure: it is linear in
    # (φ'', ψ'') with the same matrix [Φ_φ, Φ_ψ].
    Phi = sp.Matrix(loop_closure())
    cols = [Phi.diff(q) for q in COORDINATES]
    first = cols[0] + cols[1] * DPHI + cols[2] * DPSI
    second = first.applyfunc(along)
    rest = sp.expand(second - cols[1] * DDPHI - cols[2] * DDPSI)
    det = sp.trigsimp(_cross(cols[1], cols[2]))
    ddphi = tidy(_cross(-rest, cols[2])) / det
    ddpsi = tidy(_cross(cols[1], -rest)) / det
    return ddphi, ddpsi


def acceleration_ratios(in_ratios: bool = True) -> tuple[sp.Expr, sp.Expr]:
    """(d²φ/dθ², d²ψ/dθ²) along the closure, from differentiating the velocity loop again.

    With ``in_ratios=True`` (default) they are written with the first ratios φ', ψ'
    (:data:`DPHI`, :data:`DPSI`); with ``False`` those are replaced by :func:`velocity_ratios`.
    Then φ̈ = φ' θ̈ + φ'' θ̇² and ψ̈ = ψ' θ̈ + ψ'' θ̇².

    >>> ddphi, ddpsi = acceleration_ratios()
    >>> sorted(str(s) for s in ddpsi.free_symbols)
    ['a', 'b', 'h', "phi'", "psi'", 't']
    """
    ddphi, ddpsi = _acceleration_ratios()
    if in_ratios:
        return ddphi, ddpsi
    dphi, dpsi = _velocity_ratios()
    return tuple(x.xreplace({DPHI: dphi, DPSI: dpsi}) for x in (ddphi, ddpsi))


def angular_velocities():
    """The links' angular velocities (ω1, ω2, ω3) = (θ̇, θ̇ + φ̇, ψ̇).

    >>> angular_velocities()[1]
    Derivative(phi(t), t) + Derivative(theta(t), t)
    """
    return (_theta.diff(t), (_theta + _phi).diff(t), _psi.diff(t))

