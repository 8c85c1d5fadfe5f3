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
    DDPHI,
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
    "generalized_inertia_terms",
    "gravity_torque",
    "half_inertia_derivative_terms",
    "kinetic_energy",
    "link_kinetic_energies",
    "potential_energy",
]

#: The Lagrange multipliers of the two loop constraints (three-coordinate formulation).
LAMBDA = tuple(dynamicsymbols("lambda_1 lambda_2", real=True))

_theta, _phi, _psi = S.theta, S.phi, S.psi


# =========================================================================== energies
def _rate_tidy(expr):
    # collect in the coupler's absolute rate w = θ̇ + φ̇, each coefficient trig-simplified
    w, thd = sp.Dummy("w"), _theta.diff(t)
    expr = sp.expand(expr.xreplace({_phi.diff(t): w - thd}))
    terms = sp.collect(expr, [thd**2, thd * w, w**2, _psi.diff(t)**2], evaluate=False)
    return sp.Add(*(sp.factor_terms(sp.trigsimp(c)) * k for k, c in terms.items())).xreplace(
        {w: thd + _phi.diff(t)})


@functools.cache
def _link_kinetic_energies():
    out = []
    for m, I, c, w in zip(MASSES, INERTIAS, centres_of_mass(), angular_velocities(),
                          strict=True):
        c_dot = c.diff(t)
        out.append(m * _rate_tidy(c_dot.dot(c_dot)) / 2 + I * w**2 / 2)
    return tuple(out)


def link_kinetic_energies() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The links' kinetic energies (T1, T2, T3), T_i = ½ m_i |ċ_i|² + ½ I_i ω_i², with |ċ_i|²
    collected in the rates θ̇ and θ̇ + φ̇ (crank), θ̇ + φ̇ (coupler) and ψ̇ (rocker):

    T2 = ½ m2 (a² θ̇² + a h cos φ θ̇ (θ̇ + φ̇) + (h²/4)(θ̇ + φ̇)²) + ½ I2 (θ̇ + φ̇)².

    >>> link_kinetic_energies()[2]
    I3*Derivative(psi(t), t)**2/2 + b**2*m3*Derivative(psi(t), t)**2/8
    """
    return _link_kinetic_energies()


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
    rates (ω1 = θ̇, ω2 = θ̇ + φ̇, ω3 = ψ̇); link by link in :func:`link_kinetic_energies`.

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


def _reduced(expr):
    # the rates of φ and ψ through the crank's: φ̇ = φ' θ̇, ψ̇ = ψ' θ̇
    thd = _theta.diff(t)
    return expr.xreplace({_phi.diff(t): DPHI * thd, _psi.diff(t): DPSI * thd})


@functools.cache
def _generalized_inertia():
    M = sp.diff(_reduced(_kinetic_energy()), _theta.diff(t), 2)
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
def _generalized_inertia_terms():
    return tuple(tidy(sp.diff(_reduced(T_i), _theta.diff(t), 2), [m, I])
                 for T_i, m, I in zip(_link_kinetic_energies(), MASSES, INERTIAS, strict=True))


def generalized_inertia_terms(in_ratios: bool = True) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Each link's share (M1, M2, M3) of the generalized inertia, M_i = ∂²T_i/∂θ̇² with
    φ̇ = φ' θ̇, ψ̇ = ψ' θ̇ (so T_i = ½ M_i θ̇² and M = M1 + M2 + M3):

    M1 = I1 + m1 a²/4,  M2 = m2 (a² + a h (1 + φ') cos φ + (h²/4)(1 + φ')²) + I2 (1 + φ')²,
    M3 = (I3 + m3 b²/4) ψ'².

    ``in_ratios=False`` writes φ', ψ' in θ, φ, ψ.

    >>> generalized_inertia_terms()[0]
    I1 + a**2*m1/4
    """
    terms = _generalized_inertia_terms()
    return terms if in_ratios else tuple(in_theta(x) for x in terms)


def half_inertia_derivative_terms(in_ratios: bool = True) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The links' shares (½M1', ½M2', ½M3') of ½M', the coefficient of θ̇² in the torque, with
    M_i' = dM_i/dθ the derivative along the closure, ∂M_i/∂θ + ∂M_i/∂φ φ' + ∂M_i/∂φ' φ''
    + ∂M_i/∂ψ' ψ'' (the crank's share is constant: ½M1' = 0):

    ½M2' = m2 (−a h φ' (1 + φ') sin φ + (h/2) φ'' (2a cos φ + h (1 + φ'))) + I2 (1 + φ') φ'',
    ½M3' = (I3 + m3 b²/4) ψ' ψ''.

    >>> half_inertia_derivative_terms()[2]
    I3*psi'*psi'' + b**2*m3*psi'*psi''/4
    """
    terms = tuple(_by_second_ratios(along(M_i) / 2, [m, I]) for M_i, m, I in
                  zip(_generalized_inertia_terms(), MASSES, INERTIAS, strict=True))
    return terms if in_ratios else tuple(in_theta(x) for x in terms)


def _by_second_ratios(expr, variables):
    # collected in the variables, then in φ'' and sin φ, each coefficient factored with the
    # coupler's absolute ratio 1 + φ' kept whole
    w = sp.Dummy("w")
    out = []
    for key, value in sp.collect(sp.expand(expr), variables, evaluate=False).items():
        inner = sp.collect(sp.expand(value), [DDPHI, sp.sin(_phi)], evaluate=False)
        out.append(key * sp.Add(*(
            sp.factor(c.xreplace({DPHI: w - 1})).xreplace({w: 1 + DPHI}) * k
            for k, c in inner.items())))
    return sp.Add(*out)


def gravity_torque(in_ratios: bool = True) -> sp.Expr:
    """V' = dV/dθ along the closure, the torque that holds the linkage still against its weight:

    V' = ∂V/∂θ + ∂V/∂φ φ' + ∂V/∂ψ ψ'
       = G ((m1/2 + m2) a cos θ + m2 (h/2)(1 + φ') cos(θ + φ) + m3 (b/2) ψ' cos ψ).

    >>> gravity_torque().coeff(S.m3)
    G*b*psi'*cos(psi(t))/2
    """
    V_prime = tidy(along(potential_energy()), list(MASSES))
    return V_prime if in_ratios else in_theta(V_prime)


@functools.cache
def _euler_lagrange_torque():
    M = _generalized_inertia()
    thd, thdd = _theta.diff(t), _theta.diff(t, 2)
    half_M_prime = tidy(along(M) / 2, [*MASSES, *INERTIAS])
    return M * thdd + half_M_prime * thd**2 + gravity_torque()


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

