"""Four-bar kinematics, symbolic: the loop closure and its solution for φ and ψ, the velocity
and acceleration ratios along it, the transmission angle, the pin positions, the centres of
mass and the angular velocities of the links.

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
    "COEFFICIENTS",
    "DDPHI",
    "DDPSI",
    "DPHI",
    "DPSI",
    "SIGMA",
    "acceleration_ratios",
    "along",
    "angular_velocities",
    "centres_of_mass",
    "closure_solution",
    "in_theta",
    "loop_closure",
    "points",
    "tidy",
    "transmission_angle",
    "velocity_ratios",
]

#: Placeholders for the ratios along the closure, φ' = dφ/dθ, ψ' = dψ/dθ, φ'' and ψ''. The
#: ``in_ratios=True`` forms of the symbolic results keep them; :func:`velocity_ratios` and
#: :func:`acceleration_ratios` give their values in θ, φ, ψ.
DPHI, DPSI, DDPHI, DDPSI = sp.symbols("phi' psi' phi'' psi''", real=True)

#: Placeholders A, B, C of the closure's scalar equations A cos x + B sin x = C
#: (:func:`closure_solution`).
COEFFICIENTS = sp.symbols("A B C", real=True)
_A, _B, _C = COEFFICIENTS

#: The branch sign σ: +1 on the open branch, −1 on the crossed one (see
#: :mod:`lib.fourbar.linkage`).
SIGMA = sp.Symbol("sigma", real=True)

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


def closure_solution() -> dict:
    """The loop closure solved for ψ and for φ, each from one scalar equation A cos x + B sin x = C.

    Eliminating φ (|B − A|² = h² with B = C + b e(ψ)) leaves an equation in ψ alone, and
    eliminating ψ (|B − C|² = b² with B = A + h e(θ + φ)) one in φ alone, each of the form

    A cos x + B sin x = C,   solved by   x = atan2(B, A) − σ arccos(C / √(A² + B²)),

    σ = +1 on the open branch and −1 on the crossed one (:data:`SIGMA`): the two solutions of
    each equation are the two branches. Returns ``{"psi": {...}, "phi": {...}}``, each with
    ``"A"``, ``"B"``, ``"C"`` (in θ), ``"form"`` (the solution in the placeholders
    :data:`COEFFICIENTS` A, B, C and σ) and ``"solution"`` (in θ and σ); for the rocker
    A = 2ab cos θ − 2gb, B = 2ab sin θ, C = a² + b² + g² − h² − 2ag cos θ, for the coupler
    A = 2ah − 2gh cos θ, B = 2gh sin θ, C = b² − a² − g² − h² + 2ag cos θ. The linkage closes
    where |C| ≤ √(A² + B²).

    >>> closure_solution()["psi"]["B"]
    2*a*b*sin(theta(t))
    >>> closure_solution()["phi"]["A"]
    2*h*(a - g*cos(theta(t)))
    """
    P = points()
    out = {}
    # (angle, the gap whose length is known, that length, the side the worked solution's
    # A cos x + B sin x = C puts the cosines on: the rocker's from h² − |gap|² = 0)
    for name, x, gap, length, side in (("psi", _psi, P["B3"] - P["A"], S.h, -1),
                                       ("phi", _phi, P["B2"] - P["C"], S.b, 1)):
        squared = sp.expand(sp.expand_trig((gap.T * gap)[0]))
        for angle in (_theta, x):  # sin² + cos² = 1, so that only cos x, sin x remain in x
            squared = sp.expand(squared.subs(sp.sin(angle) ** 2, 1 - sp.cos(angle) ** 2))
        equation = sp.expand(side * (squared - length**2))  # = 0 on the closure
        A = sp.factor_terms(equation.coeff(sp.cos(x)))
        B = sp.factor_terms(equation.coeff(sp.sin(x)))
        C = -sp.expand(equation - A * sp.cos(x) - B * sp.sin(x))
        form = sp.atan2(_B, _A) - SIGMA * sp.acos(_C / sp.sqrt(_A**2 + _B**2))
        out[name] = {"A": A, "B": B, "C": C, "form": form,
                     "solution": form.xreplace({_A: A, _B: B, _C: C})}
    return out


def transmission_angle() -> sp.Expr:
    """The transmission angle μ(θ): the angle at B between the coupler BA and the rocker BC,
    0 ≤ μ ≤ π, from the law of cosines in the triangle A B C with |AC|² = a² + g² − 2ag cos θ:

    μ = arccos((h² + b² − a² − g² + 2ag cos θ) / (2hb)).

    On the closure cos μ = cos(θ + φ − ψ) and sin μ = |sin(θ + φ − ψ)|, on either branch (the
    crossed one is the mirror image of the open one across AC). μ = 0 or π is a dead point
    (the coupler and the rocker in line: the crank cannot drive the linkage, the ratios are
    unbounded); the nearer μ stays to π/2, the better the crank's force turns the rocker.

    >>> transmission_angle()
    acos((-a**2 + 2*a*g*cos(theta(t)) + b**2 - g**2 + h**2)/(2*b*h))
    """
    a, h, b, g = S.a, S.h, S.b, S.g
    return sp.acos((h**2 + b**2 - a**2 - g**2 + 2 * a * g * sp.cos(_theta)) / (2 * h * b))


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

    Both are unbounded at a dead point, sin(θ + φ − ψ) = 0 (the transmission angle 0 or π).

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

