"""The four-bar linkage of exercise 2: kinematics, Euler–Lagrange and Newton–Euler.

Geometry and conventions (those of the homework's Fig. 2, stated once for every chapter):

- Ground pivots O = (0, 0) and C = (g, 0). Link 1, the crank OA, has length a and angle θ from
  +x and is driven by the torque τ at O. Link 2, the coupler AB, has length h and angle φ
  *relative to the crank* (absolute angle θ + φ). Link 3, the rocker CB, has length b and
  absolute angle ψ. Angles are counter-clockwise positive, in radians.
- Each link is a rigid body of mass m_i with its centre of mass at the link's midpoint and
  moment of inertia I_i about it (I_i = 0: the point-mass model of the worked solution;
  m_i L²/12: a uniform slender rod, :meth:`FourBar.uniform_rods`). Gravity G acts along −y.
- Loop closure: a (cos θ, sin θ) + h (cos(θ+φ), sin(θ+φ)) = (g, 0) + b (cos ψ, sin ψ).
- Assembly branches: ``"open"`` has sin(ψ − θ − φ) > 0 (seen from A, B lies to the left of
  the diagonal AC), ``"crossed"`` has sin(ψ − θ − φ) < 0. Where sin(θ + φ − ψ) = 0 the coupler
  and the rocker are aligned (a *toggle*: |AC| = h + b or |h − b|); the two branches meet
  there and the velocity ratios are unbounded.
- Pin forces: F_O is the force of the ground on link 1 at O, F_A of link 1 on link 2 at A,
  F_B of link 2 on link 3 at B, F_C of the ground on link 3 at C. Newton's third law is built
  in: link 1 feels F_O and −F_A, link 2 feels F_A and −F_B, link 3 feels F_B and F_C.
- Primes are derivatives with respect to θ along the closure: φ' = dφ/dθ, ψ'' = d²ψ/dθ², so
  φ̇ = φ' θ̇ and φ̈ = φ' θ̈ + φ'' θ̇².

The module has two halves. The **symbolic** functions, one per named equation, derive the
results in the symbols of :mod:`lib.symbols` (functions of time θ(t), φ(t), ψ(t)):
:func:`loop_closure`, :func:`velocity_ratios`, :func:`acceleration_ratios`,
:func:`kinetic_energy`, :func:`potential_energy`, :func:`generalized_inertia`,
:func:`euler_lagrange_torque`, :func:`constrained_lagrange_equations` and
:func:`newton_euler_equations`. The **numeric** functions :func:`grashof`, :func:`closure`,
:func:`inverse_dynamics` and :func:`generalized_dynamics` evaluate them: each numeric formula is
lambdified once (cached) from the symbolic result, so what a chapter prints and what it computes
cannot disagree.

>>> lb = FourBar(a=1.0, h=3.0, b=2.5, g=3.0, m1=1.0, m2=2.0, m3=1.5)
>>> grashof(lb).label
'crank-rocker'
>>> r = inverse_dynamics(lb, theta=0.5, theta_dot=2.0, theta_ddot=0.0)
>>> round(float(r["tau"]), 6)
11.788048
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from lib import planar
from lib.symbols import fourbar as S
from lib.symbols import t, to_plain

__all__ = [
    "BRANCHES",
    "DDPHI",
    "DDPSI",
    "DPHI",
    "DPSI",
    "LAMBDA",
    "METHODS",
    "PARAMETERS",
    "TOGGLE_TOLERANCE",
    "FourBar",
    "GrashofResult",
    "acceleration_ratios",
    "centres_of_mass",
    "closure",
    "constrained_lagrange_equations",
    "euler_lagrange_torque",
    "generalized_dynamics",
    "generalized_inertia",
    "grashof",
    "inverse_dynamics",
    "kinetic_energy",
    "loop_closure",
    "newton_euler_equations",
    "potential_energy",
    "velocity_ratios",
]

#: The model's constants, in the order the numeric functions take them.
PARAMETERS = (S.a, S.h, S.b, S.g, S.m1, S.m2, S.m3, S.I1, S.I2, S.I3, S.G)
#: The assembly branches (see the module docstring).
BRANCHES = ("open", "crossed")
#: How :func:`inverse_dynamics` may compute τ (all three agree; the pin forces are Newton–Euler's).
METHODS = ("newton_euler", "euler_lagrange", "constrained_lagrange")
#: |sin(θ + φ − ψ)| below this counts as a toggle position (unbounded ratios): ValueError.
TOGGLE_TOLERANCE = 1e-6
#: Relative slack on the assembly condition |h − b| ≤ |AC| ≤ h + b (rounding at its ends).
ASSEMBLY_TOLERANCE = 1e-12

#: Placeholders for the ratios along the closure, φ' = dφ/dθ, ψ' = dψ/dθ, φ'' and ψ''. The
#: ``in_ratios=True`` forms of the symbolic results keep them; :func:`velocity_ratios` and
#: :func:`acceleration_ratios` give their values in θ, φ, ψ.
DPHI, DPSI, DDPHI, DDPSI = sp.symbols("phi' psi' phi'' psi''", real=True)
#: The Lagrange multipliers of the two loop constraints (three-coordinate formulation).
LAMBDA = tuple(dynamicsymbols("lambda_1 lambda_2", real=True))

_theta, _phi, _psi = S.theta, S.phi, S.psi
_COORDINATES = (_theta, _phi, _psi)
_PIN_UNKNOWNS = (S.F_Ox, S.F_Oy, S.F_Ax, S.F_Ay, S.F_Bx, S.F_By, S.F_Cx, S.F_Cy, S.tau)


# =========================================================================== the linkage
@dataclass(frozen=True)
class FourBar:
    """A four-bar linkage: lengths a (crank), h (coupler), b (rocker), g (ground) in m, masses
    m1..m3 in kg, centroidal inertias I1..I3 in kg·m² (default 0: point masses at the
    midpoints) and gravity G in m/s² along −y.

    Validated on construction (ValueError naming the parameter) and immutable.

    >>> FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5).G
    9.81
    >>> FourBar(1.0, 3.0, -2.5, 3.0, 1.0, 2.0, 1.5)
    Traceback (most recent call last):
    ...
    ValueError: b (the length of the rocker CB) must be a finite number > 0, got -2.5
    """

    a: float
    h: float
    b: float
    g: float
    m1: float
    m2: float
    m3: float
    I1: float = 0.0
    I2: float = 0.0
    I3: float = 0.0
    G: float = 9.81

    def __post_init__(self):
        for entry in S.table:
            if entry.name not in _FIELDS:
                continue
            value = getattr(self, entry.name)
            kind = _FIELDS[entry.name]
            number = _real(value, entry.name, entry.meaning, kind)
            object.__setattr__(self, entry.name, number)
        lo, hi = abs(self.g - self.a), self.g + self.a
        reach_lo, reach_hi = abs(self.h - self.b), self.h + self.b
        slack = ASSEMBLY_TOLERANCE * (reach_hi + hi)
        if lo > reach_hi + slack or hi < reach_lo - slack:
            raise ValueError(
                f"this linkage cannot be assembled at any crank angle: |AC| ranges over "
                f"[|g − a|, g + a] = [{lo:.6g}, {hi:.6g}], which never meets "
                f"[|h − b|, h + b] = [{reach_lo:.6g}, {reach_hi:.6g}] (one link is longer "
                f"than the other three together)"
            )

    @classmethod
    def uniform_rods(cls, a, h, b, g, m1, m2, m3, G=9.81) -> FourBar:
        """Links as uniform slender rods: I_i = m_i L_i² / 12.

        >>> round(FourBar.uniform_rods(1.0, 3.0, 2.5, 3.0, 1.2, 2.0, 1.5).I1, 12)
        0.1
        """
        return cls(a, h, b, g, m1, m2, m3, m1 * a**2 / 12, m2 * h**2 / 12, m3 * b**2 / 12, G)

    @property
    def values(self) -> tuple[float, ...]:
        """The constants in the order of :data:`PARAMETERS`."""
        return tuple(getattr(self, symbol.name) for symbol in PARAMETERS)

    def substitutions(self) -> dict:
        """``{symbol: value}`` for sympy's ``subs``."""
        return dict(zip(PARAMETERS, self.values, strict=True))


_FIELDS = {"a": "length", "h": "length", "b": "length", "g": "length",
           "m1": "mass", "m2": "mass", "m3": "mass",
           "I1": "inertia", "I2": "inertia", "I3": "inertia", "G": "gravity"}


def _real(value, name: str, meaning: str, kind: str) -> float:
    condition = {"length": "> 0", "mass": "> 0", "inertia": ">= 0", "gravity": "(any sign)"}[kind]
    label = f"{name} (the {meaning.split(' (')[0]})" if kind != "inertia" else name
    message = f"{label} must be a finite number {condition}, got {value!r}"
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise ValueError(message)
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(message) from None
    if not math.isfinite(number):
        raise ValueError(message)
    if (kind in ("length", "mass") and number <= 0) or (kind == "inertia" and number < 0):
        raise ValueError(message)
    return number


# =========================================================================== Grashof
@dataclass(frozen=True)
class GrashofResult:
    """What kind of four-bar a linkage is, and where its crank angle can go.

    - ``label``: ``"crank-rocker"`` (the crank a is the shortest link: θ turns fully, the rocker
      oscillates), ``"double-crank"`` (the ground is the shortest), ``"double-rocker"`` (the
      coupler is the shortest: the coupler turns fully, crank and rocker oscillate),
      ``"rocker-crank"`` (the rocker is the shortest: the rocker turns fully, the driven crank
      θ only oscillates), ``"change-point"`` (s + l = p + q: the links can fold flat, where
      the branches meet) or ``"non-Grashof (triple rocker)"`` (s + l > p + q: no link turns
      fully relative to another).
    - ``theta_range``: the θ intervals (lo, hi), in radians, where the linkage assembles:
      ``((-π, π),)`` for a full revolution; an interval through π is given as
      (lo, 2π − lo). Their ends are the toggle positions, where |AC| = h + b or |h − b|.
    - ``grashof``: s + l ≤ p + q (s, l the shortest and longest length, p, q the others);
      ``shortest``: which link is the shortest ("crank", "coupler", "rocker", "ground").
    """

    label: str
    theta_range: tuple[tuple[float, float], ...]
    grashof: bool
    shortest: str
    s_plus_l: float
    p_plus_q: float

    @property
    def full_revolution(self) -> bool:
        """True when the crank can turn all the way round."""
        return self.theta_range == ((-math.pi, math.pi),)

    def contains(self, theta) -> np.ndarray:
        """Whether each crank angle lies in :attr:`theta_range` (angles taken modulo 2π)."""
        theta = np.asarray(theta, dtype=float)
        inside = np.zeros(theta.shape, dtype=bool)
        for lo, hi in self.theta_range:
            shifted = lo + np.mod(theta - lo, 2 * np.pi)
            inside |= shifted <= hi + 1e-12
        return inside

    def describe(self) -> str:
        """The assembly range as text, e.g. ``θ ∈ [-1.2, 1.2] rad``."""
        if self.full_revolution:
            return "every θ (a full revolution)"
        return " ∪ ".join(f"[{lo:.9g}, {hi:.9g}]" for lo, hi in self.theta_range) + " rad"


def grashof(lb: FourBar) -> GrashofResult:
    """Grashof class of the linkage and the crank angles θ where it assembles.

    The linkage closes at θ when the diagonal |AC| = √(a² + g² − 2 a g cos θ) lies in
    [|h − b|, h + b], that is when cos θ lies between (a² + g² − (h + b)²)/(2 a g) and
    (a² + g² − (h − b)²)/(2 a g).

    >>> grashof(FourBar(1.0, 3.0, 2.5, 3.0, 1, 1, 1)).label
    'crank-rocker'
    >>> r = grashof(FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1))
    >>> r.label, [round(x, 4) for x in r.theta_range[0]]
    ('non-Grashof (triple rocker)', [-1.5529, 1.5529])
    """
    lengths = {"crank": _linkage(lb).a, "coupler": lb.h, "rocker": lb.b, "ground": lb.g}
    ordered = sorted(lengths.values())
    s_plus_l, p_plus_q = ordered[0] + ordered[3], ordered[1] + ordered[2]
    shortest = min(lengths, key=lengths.get)
    change_point = abs(s_plus_l - p_plus_q) <= 1e-12 * (s_plus_l + p_plus_q)
    if change_point:
        label = "change-point"
    elif s_plus_l > p_plus_q:
        label = "non-Grashof (triple rocker)"
    else:
        label = {"crank": "crank-rocker", "ground": "double-crank", "coupler": "double-rocker",
                 "rocker": "rocker-crank"}[shortest]
    return GrashofResult(label, _theta_range(lb), change_point or s_plus_l < p_plus_q,
                         shortest, s_plus_l, p_plus_q)


def _theta_range(lb: FourBar) -> tuple[tuple[float, float], ...]:
    two_ag = 2 * lb.a * lb.g
    c_lo = (lb.a**2 + lb.g**2 - (lb.h + lb.b) ** 2) / two_ag  # |AC| = h + b
    c_hi = (lb.a**2 + lb.g**2 - (lb.h - lb.b) ** 2) / two_ag  # |AC| = |h − b|
    eps = 1e-12
    reaches_pi, reaches_zero = c_lo <= -1 + eps, c_hi >= 1 - eps
    theta_1 = math.acos(min(max(c_hi, -1.0), 1.0))  # where |AC| = |h − b|
    theta_2 = math.acos(min(max(c_lo, -1.0), 1.0))  # where |AC| = h + b
    if reaches_pi and reaches_zero:
        return ((-math.pi, math.pi),)
    if reaches_pi:  # cos θ ≤ c_hi: one interval through π
        return ((theta_1, 2 * math.pi - theta_1),)
    if reaches_zero:  # cos θ ≥ c_lo: one interval through 0
        return ((-theta_2, theta_2),)
    return ((-theta_2, -theta_1), (theta_1, theta_2))


# =========================================================================== symbolic: kinematics
def _e(angle):
    return sp.Matrix([sp.cos(angle), sp.sin(angle)])


@functools.cache
def _points() -> dict:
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
    P = _points()
    return (P["A"] / 2, P["A"] + S.h / 2 * _e(_theta + _phi), P["C"] + S.b / 2 * _e(_psi))


def loop_closure() -> sp.ImmutableMatrix:
    """The loop-closure constraint Φ(θ, φ, ψ) = 0, the two components of

    Φ = a e(θ) + h e(θ + φ) − (g, 0) − b e(ψ)

    (B reached along the coupler minus B reached along the rocker).

    >>> loop_closure()[1]
    a*sin(theta(t)) - b*sin(psi(t)) + h*sin(phi(t) + theta(t))
    """
    P = _points()
    return sp.ImmutableMatrix(P["B2"] - P["B3"])


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


@functools.cache
def _velocity_ratios():
    # Differentiate Φ = 0 in time: Φ_θ θ̇ + Φ_φ φ̇ + Φ_ψ ψ̇ = 0, two linear equations for
    # (φ', ψ') = (φ̇, ψ̇)/θ̇, solved by Cramer's rule (each cross product of two columns is a
    # sine of an angle difference).
    Phi = sp.Matrix(loop_closure())
    cols = [Phi.diff(q) for q in _COORDINATES]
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


def _along(expr):
    """d/dθ along the closure of an expression in θ, φ, ψ and the placeholders φ', ψ'."""
    return (sp.diff(expr, _theta) + sp.diff(expr, _phi) * DPHI + sp.diff(expr, _psi) * DPSI
            + sp.diff(expr, DPHI) * DDPHI + sp.diff(expr, DPSI) * DDPSI)


def _tidy(expr, variables=()):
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


def _in_theta(expr):
    """Replace φ'', ψ'', then φ', ψ' by their expressions in θ, φ, ψ."""
    for placeholder, value in _ratios_substitution():
        expr = expr.xreplace({placeholder: value})
    return expr


@functools.cache
def _acceleration_ratios():
    # Differentiate Φ_θ + Φ_φ φ' + Φ_ψ ψ' = 0 once more along the closure: it is linear in
    # (φ'', ψ'') with the same matrix [Φ_φ, Φ_ψ].
    Phi = sp.Matrix(loop_closure())
    cols = [Phi.diff(q) for q in _COORDINATES]
    first = cols[0] + cols[1] * DPHI + cols[2] * DPSI
    second = first.applyfunc(_along)
    rest = sp.expand(second - cols[1] * DDPHI - cols[2] * DDPSI)
    det = sp.trigsimp(_cross(cols[1], cols[2]))
    ddphi = _tidy(_cross(-rest, cols[2])) / det
    ddpsi = _tidy(_cross(cols[1], -rest)) / det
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


# =========================================================================== symbolic: energies
def _angular_velocities():
    return (_theta.diff(t), (_theta + _phi).diff(t), _psi.diff(t))


_MASSES = (S.m1, S.m2, S.m3)
_INERTIAS = (S.I1, S.I2, S.I3)


@functools.cache
def _kinetic_energy():
    terms = []
    for m, I, c, w in zip(_MASSES, _INERTIAS, centres_of_mass(), _angular_velocities(),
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
    return sp.Add(*(m * S.G * c[1] for m, c in zip(_MASSES, centres_of_mass(), strict=True)))


@functools.cache
def _generalized_inertia():
    thd = _theta.diff(t)
    reduced = _kinetic_energy().xreplace({_phi.diff(t): DPHI * thd, _psi.diff(t): DPSI * thd})
    M = sp.diff(reduced, thd, 2)
    return _tidy(M, [*_MASSES, *_INERTIAS])


def generalized_inertia(in_ratios: bool = False) -> sp.Expr:
    """M(θ) of the one-coordinate model, T = ½ M θ̇², from T with φ̇ = φ' θ̇ and ψ̇ = ψ' θ̇:

    M = I1 + m1 a²/4 + m2 (a² + a h (1 + φ') cos φ + (h²/4)(1 + φ')²) + I2 (1 + φ')²
        + (I3 + m3 b²/4) ψ'²

    (``in_ratios=True`` keeps φ', ψ'; the default writes them in θ, φ, ψ).

    >>> generalized_inertia(in_ratios=True).coeff(S.I3)
    psi'**2
    """
    M = _generalized_inertia()
    return M if in_ratios else _in_theta(M)


@functools.cache
def _euler_lagrange_torque():
    M = _generalized_inertia()
    V = potential_energy()
    thd, thdd = _theta.diff(t), _theta.diff(t, 2)
    half_M_prime = _tidy(_along(M) / 2, [*_MASSES, *_INERTIAS])
    V_prime = _tidy(_along(V), list(_MASSES))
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
    return tau if in_ratios else _in_theta(tau)


# =========================================================================== constrained Lagrange
@functools.cache
def _constrained_lagrange():
    q = _COORDINATES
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


# =========================================================================== Newton–Euler
def _pin_wrenches(P: dict) -> list:
    """The wrenches (about O) of the pin forces and the torque on each link, with Newton's third
    law: link 1 feels F_O at O and −F_A at A, link 2 F_A at A and −F_B at B, link 3 F_B at B
    and F_C at C; τ acts on link 1."""
    F = {k: sp.Matrix([getattr(S, f"F_{k}x"), getattr(S, f"F_{k}y")]) for k in "OABC"}
    tau = sp.Matrix([0, 0, S.tau])
    link1 = planar.wrench(F["O"], P["O"]) - planar.wrench(F["A"], P["A"]) + tau
    link2 = planar.wrench(F["A"], P["A"]) - planar.wrench(F["B"], P["B2"])
    link3 = planar.wrench(F["B"], P["B3"]) + planar.wrench(F["C"], P["C"])
    return [link1, link2, link3]


_RATE_TERMS = [q.diff(t, k) for k in (2, 1) for q in _COORDINATES]


@functools.cache
def _newton_euler():
    links = []
    pins = _pin_wrenches(_points())
    rows, rhs = [], []
    names = ("crank OA", "coupler AB", "rocker CB")
    for i, (m, I, c, w) in enumerate(zip(_MASSES, _INERTIAS, centres_of_mass(),
                                         _angular_velocities(), strict=True)):
        V = sp.expand(planar.twist_from_point_velocity(c, c.diff(t), w))
        V_dot = V.diff(t)
        M = planar.spatial_inertia(m, c, I)
        rate = planar.momentum_rate(M, V, V_dot)
        weight = planar.weight_wrench(m, c, S.G)
        links.append({
            "name": names[i], "centre": sp.ImmutableMatrix(c), "twist": sp.ImmutableMatrix(V),
            "twist_rate": sp.ImmutableMatrix(V_dot), "inertia": sp.ImmutableMatrix(M),
            "momentum_rate": sp.ImmutableMatrix(rate), "weight": sp.ImmutableMatrix(weight),
            "pin_wrench": sp.ImmutableMatrix(pins[i]),
        })
        rows.append(pins[i].jacobian(_PIN_UNKNOWNS))
        rhs.append((rate - weight).applyfunc(lambda e: _tidy(e, [*_RATE_TERMS, S.G])))
    return {
        "links": tuple(links),
        "unknowns": sp.ImmutableMatrix(_PIN_UNKNOWNS),
        "A": sp.ImmutableMatrix(sp.Matrix.vstack(*rows)),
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
    link: name, centre, twist, twist_rate, inertia, momentum_rate, weight, pin_wrench),
    "unknowns", "A", "b"}``. A is singular exactly at a toggle.

    >>> ne = newton_euler_equations()
    >>> ne["A"].shape, ne["links"][2]["twist"].T
    ((9, 9), Matrix([[0, -g*Derivative(psi(t), t), Derivative(psi(t), t)]]))
    """
    result = dict(_newton_euler())
    result["links"] = tuple(dict(link) for link in result["links"])
    return result


# =========================================================================== lambdified
# The numeric functions take the unit vectors e(θ), e(θ + φ), e(ψ) that the closure computes
# anyway, instead of the angles: every sine and cosine in a symbolic result is rewritten with
# the addition theorems in their components (sin(θ + φ − ψ) = s₂ c₃ − c₂ s₃, ...), so evaluating
# a formula costs no trigonometric call at all.
_PLAIN = {name: sp.Symbol(name, real=True) for name in (
    "theta", "phi", "psi", "theta_dot", "phi_dot", "psi_dot",
    "theta_ddot", "phi_ddot", "psi_ddot")}
_UNIT = sp.symbols("c_1 s_1 c_2 s_2 c_3 s_3", real=True)  # e(θ), e(θ + φ), e(ψ)
_ABSOLUTE = sp.symbols("alpha_1:4", real=True)  # θ, θ + φ, ψ
_RATIO_ARGS = [sp.Symbol(n, real=True) for n in ("dphi", "dpsi", "ddphi", "ddpsi")]
_RATES = [_PLAIN[n] for n in ("theta_dot", "phi_dot", "psi_dot",
                              "theta_ddot", "phi_ddot", "psi_ddot")]


def _unit_trig(f):
    a1, a2, a3 = _ABSOLUTE
    arg = f.args[0].xreplace({_PLAIN["theta"]: a1, _PLAIN["phi"]: a2 - a1, _PLAIN["psi"]: a3})
    expanded = sp.expand_trig(type(f)(sp.expand(arg)))
    table = {}
    for k, angle in enumerate(_ABSOLUTE):
        table[sp.cos(angle)] = _UNIT[2 * k]
        table[sp.sin(angle)] = _UNIT[2 * k + 1]
    return expanded.xreplace(table)


def _numeric(expr):
    """The form the numeric functions evaluate: plain symbols for the rates, the unit-vector
    components for the sines and cosines, safe names for the ratio placeholders."""
    expr = to_plain(expr, _COORDINATES)
    expr = expr.xreplace(dict(zip((DPHI, DPSI, DDPHI, DDPSI), _RATIO_ARGS, strict=True)))
    expr = expr.replace(lambda e: isinstance(e, (sp.sin, sp.cos)), _unit_trig)
    left = expr.free_symbols & {_PLAIN["theta"], _PLAIN["phi"], _PLAIN["psi"]}
    assert not left, f"angles left outside sines and cosines: {left}"
    return expr


def _lambdify(args, exprs):
    return sp.lambdify(args, list(exprs), modules="numpy", cse=True)


@functools.cache
def _f_ratios():
    dphi, dpsi = _velocity_ratios()
    ddphi, ddpsi = _acceleration_ratios()
    first = _lambdify([_UNIT, PARAMETERS], [_numeric(dphi), _numeric(dpsi)])
    second = _lambdify([_UNIT, _RATIO_ARGS[:2], PARAMETERS], [_numeric(ddphi), _numeric(ddpsi)])
    return first, second


@functools.cache
def _f_euler_lagrange():
    args = [_UNIT, _RATES, _RATIO_ARGS, PARAMETERS]
    return _lambdify(args, [_numeric(_euler_lagrange_torque())])


def _solve_linear(matrix, rhs_symbols, unknowns):
    """Solve matrix · u = rhs_symbols (placeholders) for u with sympy's sparse linear solver."""
    (solution,) = sp.linsolve((matrix, sp.Matrix(rhs_symbols)), list(unknowns))
    return [sp.factor_terms(sp.cancel(x)) for x in solution]


@functools.cache
def _f_newton_euler():
    # x = A⁻¹ b. A depends on the pin positions only: solved once by sympy in the components of
    # A = a e(θ), B − A = h e(θ + φ) and B − C = b e(ψ), with placeholders β for b — a small
    # rational formula whose denominator is the toggle determinant (B − A) × (B − C).
    ne = _newton_euler()
    beta = sp.symbols("beta_1:10", real=True)
    geometry = sp.symbols("A_x A_y H_x H_y R_x R_y", real=True)
    A = sp.Matrix(geometry[0:2])
    C = sp.Matrix([S.g, 0])
    P = {"O": sp.Matrix([0, 0]), "A": A, "B2": A + sp.Matrix(geometry[2:4]),
         "B3": C + sp.Matrix(geometry[4:6]), "C": C}
    matrix = sp.Matrix.vstack(*(w.jacobian(_PIN_UNKNOWNS) for w in _pin_wrenches(P)))
    x = _solve_linear(matrix, beta, _PIN_UNKNOWNS)
    f_b = _lambdify([_UNIT, _RATES, PARAMETERS], [_numeric(e) for e in ne["b"]])
    f_x = _lambdify([geometry, beta, PARAMETERS], x)
    return f_b, f_x


@functools.cache
def _f_constrained_lagrange():
    eqs = sp.Matrix(_constrained_lagrange()["equations"])
    unknowns = [S.tau, *LAMBDA]
    K = eqs.jacobian(unknowns)
    rest = sp.expand(eqs - K * sp.Matrix(unknowns))
    rho = sp.symbols("rho_1:4", real=True)
    u = _solve_linear(K.applyfunc(_numeric), [-r for r in rho], unknowns)
    f_rest = _lambdify([_UNIT, _RATES, PARAMETERS], [_numeric(e) for e in rest])
    f_u = _lambdify([_UNIT, rho, PARAMETERS], u)
    return f_rest, f_u


def _broadcast(values, shape):
    return [np.broadcast_to(np.asarray(v, dtype=float), shape) + 0.0 for v in values]


def _out(x):
    return x[()] if isinstance(x, np.ndarray) and x.ndim == 0 else x


# =========================================================================== numeric
def _branch_sign(branch) -> float:
    if branch not in BRANCHES:
        raise ValueError(f"unknown branch {branch!r}: use one of {', '.join(map(repr, BRANCHES))}")
    return 1.0 if branch == "open" else -1.0


def _linkage(lb) -> FourBar:
    if not isinstance(lb, FourBar):
        raise TypeError(f"expected a FourBar, got {type(lb).__name__}: {lb!r}")
    return lb


def _angles(values, name: str) -> np.ndarray:
    if np.iscomplexobj(values):
        raise ValueError(f"{name} must be real, got {values!r}")
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or an array of them, got {values!r}"
                         ) from None
    if not np.all(np.isfinite(array)):
        bad = np.flatnonzero(~np.isfinite(array))
        raise ValueError(f"{name} must be finite, got {_entries(array, bad, name)}")
    return array


def _entries(array, bad, symbol="θ") -> str:
    """``θ = 2.5`` for a scalar; ``θ = 2.5, 3 (indices [1, 3] of the array)`` for an array."""
    flat = np.ravel(array)
    if np.ndim(array) == 0:
        return f"{symbol} = {float(array):.6g}"
    more = ", ..." if len(bad) > 8 else ""
    shown = ", ".join(f"{flat[i]:.6g}" for i in bad[:8])
    positions = [tuple(int(k) for k in np.unravel_index(i, np.shape(array))) for i in bad[:8]]
    index = ", ".join(str(p[0]) if len(p) == 1 else str(p) for p in positions)
    return f"{symbol} = {shown}{more} (indices [{index}{more}] of the array)"


def closure(lb: FourBar, theta, branch: str = "open"):
    """Solve the loop closure: the coupler angle φ (relative to the crank) and the rocker angle
    ψ at crank angle θ, on the chosen branch (``"open"``: sin(ψ − θ − φ) > 0, ``"crossed"``: < 0).

    B is the intersection of the circle of radius h about A = a e(θ) and the circle of radius
    b about C; both angles come from ``arctan2`` (correct in every quadrant), φ in (−π, π] and
    ψ in (−π, π]. θ may be an array: the results have its shape.

    Raises ValueError when the linkage cannot close at θ (|AC| outside [|h − b|, h + b]),
    naming the entries, the numbers and the θ range where it does assemble.

    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1, 1, 1)
    >>> [round(float(x), 6) for x in closure(lb, 0.0)]
    [0.97339, 1.696124]
    """
    phi, psi, _ = _closure(_linkage(lb), _angles(theta, "theta"), _branch_sign(branch))
    return _out(phi), _out(psi)


def _closure(lb, theta, sign):
    """φ, ψ and the unit vectors (cos θ, sin θ, cos(θ+φ), sin(θ+φ), cos ψ, sin ψ)."""
    c1, s1 = np.cos(theta), np.sin(theta)
    ax, ay = lb.a * c1, lb.a * s1
    ux, uy = lb.g - ax, -ay  # A → C
    d2 = ux * ux + uy * uy
    d = np.sqrt(d2)
    lo, hi = abs(lb.h - lb.b), lb.h + lb.b
    slack = ASSEMBLY_TOLERANCE * hi
    bad = (d < lo - slack) | (d > hi + slack)
    if np.any(bad):
        _cannot_close(lb, theta, d, bad, lo, hi)
    if np.any(d == 0):  # A on C (a = g, θ = 0): with h = b the coupler angle is undetermined
        raise ValueError("A coincides with C (a = g at θ = 0): the coupler angle is undetermined")
    along = (lb.h**2 - lb.b**2 + d2) / (2 * d)  # distance from A to the foot of B on AC
    across = np.sqrt(np.maximum(lb.h**2 - along * along, 0.0))  # height of B over AC
    # h e(θ + φ) = B − A = (along · u + sign · across · J u)/|u|
    hx = (along * ux - sign * across * uy) / d
    hy = (along * uy + sign * across * ux) / d
    rx, ry = ax + hx - lb.g, ay + hy  # b e(ψ) = B − C
    phi = np.arctan2(c1 * hy - s1 * hx, c1 * hx + s1 * hy)  # from e(θ) to B − A
    psi = np.arctan2(ry, rx)  # direction of B − C
    n2, n3 = np.sqrt(hx * hx + hy * hy), np.sqrt(rx * rx + ry * ry)  # h and b, to rounding
    unit = (c1, s1, hx / n2, hy / n2, rx / n3, ry / n3)
    return phi, psi, unit


def _cannot_close(lb, theta, d, bad, lo, hi):
    where = np.flatnonzero(np.ravel(bad))
    d_flat = np.ravel(d)
    values = ", ".join(f"{d_flat[i]:.9g}" for i in where[:8])
    too = "beyond h + b: coupler and rocker cannot reach" if np.any(d > hi) else \
        "below |h − b|: coupler and rocker cannot fold that short"
    at = _entries(theta, where)
    raise ValueError(
        f"the linkage cannot close at {at}: |AC| = {values} is outside [|h − b|, h + b] = "
        f"[{lo:.9g}, {hi:.9g}] ({too}); this linkage assembles for θ in "
        f"{grashof(lb).describe()}"
    )


def _check_toggle(theta, unit):
    s = unit[3] * unit[4] - unit[2] * unit[5]  # sin(θ + φ − ψ)
    near = np.abs(s) < TOGGLE_TOLERANCE
    if np.any(near):
        where = np.flatnonzero(np.ravel(near))
        at = _entries(theta, where)
        raise ValueError(
            f"toggle position at {at}: sin(θ + φ − ψ) = {np.ravel(s)[where[0]]:.3g} "
            f"(|·| < {TOGGLE_TOLERANCE:g}): the coupler and the rocker are aligned "
            f"(|AC| = h + b or |h − b|), so the velocity ratios dφ/dθ, dψ/dθ and the pin forces "
            f"are unbounded there"
        )


def inverse_dynamics(lb: FourBar, theta, theta_dot, theta_ddot, branch: str = "open",
                     method: str = "newton_euler") -> dict:
    """Inverse dynamics: the crank torque and the pin forces for a prescribed crank motion.

    Returns a dict with ``"tau"`` (N·m), the closure angles ``"phi"``, ``"psi"`` and their rates
    ``"phi_dot"``, ``"psi_dot"``, ``"phi_ddot"``, ``"psi_ddot"``, and the pin forces ``"F_O"``
    (ground on link 1), ``"F_A"`` (link 1 on link 2), ``"F_B"`` (link 2 on link 3) and
    ``"F_C"`` (ground on link 3), each an (x, y) pair. Inputs may be arrays (broadcast).

    τ comes from ``method``: ``"newton_euler"`` (default: the 9×9 system of
    :func:`newton_euler_equations`), ``"euler_lagrange"`` (:func:`euler_lagrange_torque`) or
    ``"constrained_lagrange"`` (:func:`constrained_lagrange_equations`); all agree to
    rounding. The pin forces are always Newton–Euler's.

    Raises ValueError when the linkage cannot close at θ, at a toggle (sin(θ + φ − ψ) ≈ 0)
    and for an unknown branch or method.

    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    >>> r = inverse_dynamics(lb, 0.0, 0.0, 0.0)           # at rest: the weight on O and C
    >>> round(float(r["F_O"][1] + r["F_C"][1]), 9) == round(4.5 * 9.81, 9)
    True
    """
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}: use one of {', '.join(map(repr, METHODS))}")
    sign = _branch_sign(branch)
    _linkage(lb)
    theta, theta_dot, theta_ddot = np.broadcast_arrays(
        _angles(theta, "theta"), _angles(theta_dot, "theta_dot"),
        _angles(theta_ddot, "theta_ddot"))
    shape = theta.shape
    flat = [np.ascontiguousarray(x, dtype=float).reshape(-1) for x in (theta, theta_dot,
                                                                       theta_ddot)]
    out = np.empty((len(_OUTPUTS), flat[0].size))
    try:
        for start in range(0, flat[0].size, _CHUNK):  # blocks that stay in the CPU cache
            block = slice(start, start + _CHUNK)
            out[:, block] = _evaluate(lb, *(x[block] for x in flat), sign, method)
    except ValueError:  # say which entries of the whole input fail, not of one block
        _phi, _psi, unit = _closure(lb, theta, sign)
        _check_toggle(theta, unit)
        raise
    values = {name: _out(row.reshape(shape)) for name, row in zip(_OUTPUTS, out, strict=True)}
    result = {k: values[k] for k in _OUTPUTS[:7]}
    for pin in "OABC":
        result[f"F_{pin}"] = (values[f"F_{pin}x"], values[f"F_{pin}y"])
    return result


_CHUNK = 8192
_OUTPUTS = ("tau", "phi", "psi", "phi_dot", "psi_dot", "phi_ddot", "psi_ddot",
            "F_Ox", "F_Oy", "F_Ax", "F_Ay", "F_Bx", "F_By", "F_Cx", "F_Cy")


def _evaluate(lb, theta, theta_dot, theta_ddot, sign, method):
    """The rows of :data:`_OUTPUTS` for 1-D arrays of crank states."""
    shape = theta.shape
    phi, psi, unit = _closure(lb, theta, sign)
    _check_toggle(theta, unit)
    params = lb.values
    f_first, f_second = _f_ratios()
    dphi, dpsi = _broadcast(f_first(unit, params), shape)
    ddphi, ddpsi = _broadcast(f_second(unit, [dphi, dpsi], params), shape)
    w2 = theta_dot * theta_dot
    phi_dot, psi_dot = dphi * theta_dot, dpsi * theta_dot
    phi_ddot = dphi * theta_ddot + ddphi * w2
    psi_ddot = dpsi * theta_ddot + ddpsi * w2
    rates = [theta_dot, phi_dot, psi_dot, theta_ddot, phi_ddot, psi_ddot]
    f_b, f_x = _f_newton_euler()
    c1, s1, c2, s2, c3, s3 = unit
    geometry = [lb.a * c1, lb.a * s1, lb.h * c2, lb.h * s2, lb.b * c3, lb.b * s3]
    x = _broadcast(f_x(geometry, f_b(unit, rates, params), params), shape)
    if method == "newton_euler":
        tau = x[8]
    elif method == "euler_lagrange":
        (tau,) = _broadcast(_f_euler_lagrange()(unit, rates, [dphi, dpsi, ddphi, ddpsi], params),
                            shape)
    else:
        f_rest, f_u = _f_constrained_lagrange()
        tau = _broadcast(f_u(unit, f_rest(unit, rates, params), params), shape)[0]
    return [tau, phi, psi, phi_dot, psi_dot, phi_ddot, psi_ddot, *x[:8]]


@functools.cache
def _f_generalized_dynamics():
    # the three coefficients of τ = M θ̈ + ½ M' θ̇² + V', exactly as euler_lagrange_torque has them
    tau = _euler_lagrange_torque()
    thd, thdd = _theta.diff(t), _theta.diff(t, 2)
    M, half_M_prime = tau.coeff(thdd), tau.coeff(thd**2)
    V_prime = tau.xreplace({thdd: 0}).xreplace({thd: 0})
    return _lambdify([_UNIT, _RATIO_ARGS, PARAMETERS],
                     [_numeric(M), _numeric(2 * half_M_prime), _numeric(V_prime)])


def generalized_dynamics(lb: FourBar, theta, branch: str = "open"):
    """The one-coordinate model at crank angle θ: the generalized inertia M(θ), its derivative
    M'(θ) = dM/dθ and the gravity torque V'(θ) = dV/dθ along the closure, so that

    τ = M θ̈ + ½ M' θ̇² + V'   and   θ̈ = (τ − ½ M' θ̇² − V') / M   (forward dynamics).

    Lambdified once from the three coefficients of :func:`euler_lagrange_torque` (in the
    ratios φ', ψ', φ'', ψ''). θ may be an array; returns (M, dM, dV). Raises
    ValueError where :func:`inverse_dynamics` does (no closure, toggle, unknown branch).

    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    >>> M, dM, dV = generalized_dynamics(lb, 0.5)
    >>> tau = inverse_dynamics(lb, 0.5, 2.0, 0.0)["tau"]
    >>> bool(abs(M * 0.0 + dM / 2 * 2.0**2 + dV - tau) < 1e-9)
    True
    """
    sign = _branch_sign(branch)
    lb = _linkage(lb)
    theta = _angles(theta, "theta")
    _phi_values, _psi_values, unit = _closure(lb, theta, sign)
    _check_toggle(theta, unit)
    f_first, f_second = _f_ratios()
    dphi, dpsi = _broadcast(f_first(unit, lb.values), theta.shape)
    ddphi, ddpsi = _broadcast(f_second(unit, [dphi, dpsi], lb.values), theta.shape)
    M, dM, dV = _broadcast(_f_generalized_dynamics()(unit, [dphi, dpsi, ddphi, ddpsi],
                                                     lb.values), theta.shape)
    return _out(M), _out(dM), _out(dV)
