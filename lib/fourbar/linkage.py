"""The four-bar linkage of exercise 2: the model and its conventions.

Geometry and conventions (those of the homework's Fig. 2, stated once for every chapter and
every module of :mod:`lib.fourbar`):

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
  and the rocker are in line (a *dead point*: the transmission angle μ between them is 0 or π,
  |AC| = h + b or |h − b|); the two branches meet there, the velocity ratios are unbounded and
  the crank cannot drive the linkage through. (Where the crank and the *coupler* are in line,
  sin φ = 0, the rocker stands still at an extreme angle: a *limit position*, what Norton calls
  a toggle position; see :func:`lib.fourbar.rotatability.limit_positions`.)
- Pin forces: F_O is the force of the ground on link 1 at O, F_A of link 1 on link 2 at A,
  F_B of link 2 on link 3 at B, F_C of the ground on link 3 at C. Newton's third law is built
  in: link 1 feels F_O and −F_A, link 2 feels F_A and −F_B, link 3 feels F_B and F_C.
- Primes are derivatives with respect to θ along the closure: φ' = dφ/dθ, ψ'' = d²ψ/dθ², so
  φ̇ = φ' θ̇ and φ̈ = φ' θ̈ + φ'' θ̇².

This module holds the linkage itself (:class:`FourBar`, the model's symbols and tolerances);
Grashof's classification and the crank's assembly range are in :mod:`lib.fourbar.rotatability`.
The **symbolic** functions, one per named equation, derive the results in the
symbols of :mod:`lib.symbols` (functions of time θ(t), φ(t), ψ(t)): :mod:`lib.fourbar.kinematics`
(:func:`~lib.fourbar.kinematics.loop_closure`, the velocity and acceleration ratios, the centres
of mass), :mod:`lib.fourbar.lagrange` (the energies, the generalized inertia, the Euler–Lagrange
torque and the constrained Lagrange equations) and :mod:`lib.fourbar.newton_euler`. The
**numeric** functions of :mod:`lib.fourbar.numeric` (``closure``, ``inverse_dynamics``,
``generalized_dynamics``) evaluate them: each numeric formula is lambdified once (cached) from
the symbolic result, so what a chapter prints and what it computes cannot disagree.

>>> lb = FourBar(a=1.0, h=3.0, b=2.5, g=3.0, m1=1.0, m2=2.0, m3=1.5)
>>> lb.values[:4]
(1.0, 3.0, 2.5, 3.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lib.symbols import fourbar as S

__all__ = [
    "ASSEMBLY_TOLERANCE",
    "BRANCHES",
    "COORDINATES",
    "DEAD_POINT_TOLERANCE",
    "INERTIAS",
    "MASSES",
    "PARAMETERS",
    "FourBar",
    "require_fourbar",
]

#: The model's constants, in the order the numeric functions take them.
PARAMETERS = (S.a, S.h, S.b, S.g, S.m1, S.m2, S.m3, S.I1, S.I2, S.I3, S.G)
#: The assembly branches (see the module docstring).
BRANCHES = ("open", "crossed")
#: |sin(θ + φ − ψ)| below this counts as a dead point (transmission angle 0 or π, unbounded
#: ratios): ValueError.
DEAD_POINT_TOLERANCE = 1e-6
#: Relative slack on the assembly condition |h − b| ≤ |AC| ≤ h + b (rounding at its ends).
ASSEMBLY_TOLERANCE = 1e-12

#: The three coordinates (θ, φ, ψ), functions of time (see the module docstring).
COORDINATES = (S.theta, S.phi, S.psi)
#: The links' masses (m1, m2, m3) and centroidal inertias (I1, I2, I3), link by link.
MASSES = (S.m1, S.m2, S.m3)
INERTIAS = (S.I1, S.I2, S.I3)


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


def require_fourbar(lb) -> FourBar:
    """``lb`` itself when it is a :class:`FourBar`; TypeError otherwise (every function that
    takes a linkage checks it so).

    >>> require_fourbar((1.0, 3.0, 2.5, 3.0))
    Traceback (most recent call last):
    ...
    TypeError: expected a FourBar, got tuple: (1.0, 3.0, 2.5, 3.0)
    """
    if not isinstance(lb, FourBar):
        raise TypeError(f"expected a FourBar, got {type(lb).__name__}: {lb!r}")
    return lb
