"""Four-bar dynamics by Lagrange, symbolic: the kinetic and potential energies, the generalized
inertia and the Euler–Lagrange torque of the one-coordinate model θ, and the constrained
Lagrange equations of the three coordinates (θ, φ, ψ) with the multipliers :data:`LAMBDA`.

The conventions (geometry, coordinates, branches, primes) are those of
:mod:`lib.fourbar.linkage`; the kinematics comes from :mod:`lib.fourbar.kinematics`, and
:mod:`lib.fourbar.numeric` evaluates these results (``inverse_dynamics`` with
``method="euler_lagrange"`` or ``"constrained_lagrange"``, ``generalized_dynamics``).

>>> T = kinetic_energy()
>>> T.coeff(S.I3)
Derivative(psi(t), t)**2/2
"""

from __future__ import annotations

import functools

import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from lib.fourbar.kinematics import (
    DPHI,
    DPSI,
    along,
    angular_velocities,
    centres_of_mass,
    in_theta,
    loop_closure,
    tidy,
)
from lib.fourbar.linkage import COORDINATES, INERTIAS, MASSES
from lib.symbols import fourbar as S
from lib.symbols import t

__all__ = [
    "LAMBDA",
    "constrained_lagrange_equations",
    "euler_lagrange_torque",
    "generalized_inertia",
    "kinetic_energy",
    "potential_energy",
]

#: The Lagrange multipliers of the two loop constraints (three-coordinate formulation).
LAMBDA = tuple(dynamicsymbols("lambda_1 lambda_2", real=True))

_theta, _phi, _psi = S.theta, S.phi, S.psi


# =========================================================================== energies
@functools.cache
def _kinetic_energy():
    terms = []
    for m, I, c, w in zip(MASSES, INERTIAS, centres_of_mass(), angular_velocities(),
                          strict=True):
        c_dot = c.diff(t)
        terms.append(sp.trigsimp(sp.expand(m * c_dot.dot(c_dot) / 2)) + I * w**2 / 2)
    return sp.Add(*terms)


def kinetic_energy() -> sp.Expr:
    """Kinetic energy T = Σ ½ m_i |ċ_i|² + ½ I_i ω_i² in the three coordinates θ, φ, ψ and their
    rates (ω1 = θ̇, ω2 = θ̇ + φ̇, ω3 = ψ̇).

    >>> kinetic_energy().coeff(S.m1)
    a**2*Derivative(theta(t), t)**2/8
    """
    return _kinetic_energy()


def potential_energy() -> sp.Expr:
    """Potential energy of gravity, V = G Σ m_i c_iy (heights of the midpoints):

    V = G (m1 (a/2) sin θ + m2 (a sin θ + (h/2) sin(θ + φ)) + m3 (b/2) sin ψ).

    >>> potential_energy().coeff(S.m3)
    G*b*sin(psi(t))/2
    """
    return sp.Add(*(m * S.G * c[1] for m, c in zip(MASSES, centres_of_mass(), strict=True)))


@functools.cache
def _generalized_inertia():
    thd = _theta.diff(t)
    reduced = _kinetic_energy().xreplace({_phi.diff(t): DPHI * thd, _psi.diff(t): DPSI * thd})
    M = sp.diff(reduced, thd, 2)
    return tidy(M, [*MASSES, *INERTIAS])


def generalized_inertia(in_ratios: bool = False) -> sp.Expr:
    """M(θ) of the one-coordinate model, T = ½ M θ̇², from T with φ̇ = φ' θ̇ and ψ̇ = ψ' θ̇:

    M = I1 + m1 a²/4 + m2 (a² + a h (1 + φ') cos φ + (h²/4)(1 + φ')²) + I2 (1 + φ')²
        + (I3 + m3 b²/4) ψ'²

    (``in_ratios=True`` keeps φ', ψ'; the default writes them in θ, φ, ψ).

    >>> generalized_inertia(in_ratios=True).coeff(S.I3)
    psi'**2
    """
    M = _generalized_inertia()
    return M if in_ratios else in_theta(M)


@functools.cache
def _euler_lagrange_torque():
    M = _generalized_inertia()
    V = potential_energy()
    thd, thdd = _theta.diff(t), _theta.diff(t, 2)
    half_M_prime = tidy(along(M) / 2, [*MASSES, *INERTIAS])
    V_prime = tidy(along(V), list(MASSES))
    return M * thdd + half_M_prime * thd**2 + V_prime


def euler_lagrange_torque(in_ratios: bool = False) -> sp.Expr:
    """The crank torque from the Euler–Lagrange equation of the one-coordinate model θ:

    τ = d/dt ∂L/∂θ̇ − ∂L/∂θ = M θ̈ + ½ M' θ̇² + V',   L = ½ M(θ) θ̇² − V(θ),

    with M' and V' total derivatives along the closure (through φ(θ) and ψ(θ)). With
    ``in_ratios=True`` the result keeps φ', ψ', φ'', ψ''; the default writes them in θ, φ, ψ
    (a closed form with φ and ψ standing for the closure's solution at θ).

    >>> tau = euler_lagrange_torque(in_ratios=True)
    >>> tau.coeff(S.theta.diff(t, 2)) == generalized_inertia(in_ratios=True)
    True
    """
    tau = _euler_lagrange_torque()
    return tau if in_ratios else in_theta(tau)


# =========================================================================== constrained Lagrange
@functools.cache
def _constrained_lagrange():
    q = COORDINATES
    q_dot = [x.diff(t) for x in q]
    L = _kinetic_energy() - potential_energy()
    Phi = sp.Matrix(loop_closure())
    Q = (S.tau, 0, 0)
    equations = []
    for j in range(3):
        inertial = sp.diff(sp.diff(L, q_dot[j]), t) - sp.diff(L, q[j])
        constraint = sum(LAMBDA[k] * sp.diff(Phi[k], q[j]) for k in range(2))
        equations.append(sp.expand(inertial) - Q[j] - constraint)
    return {
        "coordinates": q,
        "multipliers": LAMBDA,
        "lagrangian": L,
        "constraints": sp.ImmutableMatrix(Phi),
        "equations": sp.ImmutableMatrix(equations),
    }


def constrained_lagrange_equations() -> dict:
    """The three-coordinate formulation: q = (θ, φ, ψ), L = T − V, the two loop constraints
    Φ(q) = 0 (:func:`loop_closure`) with multipliers λ = (λ1, λ2):

    d/dt ∂L/∂q̇_j − ∂L/∂q_j = Q_j + Σ_k λ_k ∂Φ_k/∂q_j,   Q = (τ, 0, 0).

    Returns ``{"coordinates", "multipliers", "lagrangian", "constraints", "equations"}``, the
    equations as a 3×1 matrix whose entries vanish. With Φ = B(coupler) − B(rocker), λ is
    the force of the rocker on the coupler at B, λ = −F_B. The three equations are linear in
    (τ, λ1, λ2); solving them (:func:`inverse_dynamics` with
    ``method="constrained_lagrange"``) gives the same τ as the one-coordinate model.

    >>> eqs = constrained_lagrange_equations()["equations"]
    >>> eqs[0].coeff(S.tau), eqs.shape
    (-1, (3, 1))
    """
    return dict(_constrained_lagrange())

