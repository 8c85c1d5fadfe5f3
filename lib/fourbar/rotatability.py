"""Grashof's criterion and the crank angles where the four-bar assembles, as sympy formulas.

Which link of a four-bar can turn all the way round (its rotatability: Grashof's
classification) and where the crank angle θ can go (the assembly range) are decided by a few
comparisons of the lengths a (crank), h (coupler), b (rocker), g (ground). Here they are sympy
expressions — ``Piecewise`` where a case is decided, ``Min``/``Max`` for the ordering, ``acos``
for the range's ends — so that they have one source: :mod:`lib.fourbar.numeric` registers them
as the named formulas ``grashof_sums``, ``dead_point_cosine``, ``grashof_class`` and
``crank_range`` (see :func:`lib.fourbar.numeric.formulas`), :func:`grashof` evaluates them
lambdified (once, cached), and the static book's JavaScript is printed from the same
expressions (:mod:`lib.book.javascript`; sympy prints a ``Piecewise`` as nested ternaries).
The class codes index :data:`GRASHOF_LABELS`, the link codes :data:`LINKS`; the browser module
exports both, printed from here.

One function per named equation:

- :func:`grashof_sums` — **Grashof's sums** s + l and p + q: s and l the shortest and the longest
  length, p and q the other two. The four lengths are sorted by a network of ``Min``/``Max`` on
  the pairs (a, h) and (b, g), so that each sum adds the same two numbers as sorting would.
- :func:`shortest_link` — **the shortest link**, as a code into :data:`LINKS` (on a tie the
  first in the order crank, coupler, rocker, ground).
- :func:`grashof_class` — **Grashof's criterion**: a change point when
  |(s + l) − (p + q)| ≤ 10⁻¹² ((s + l) + (p + q)) (the links can fold flat), non-Grashof (a
  triple rocker) when s + l > p + q, and otherwise the class the shortest link gives; and
  whether the linkage is Grashof (s + l ≤ p + q, change points included).
- :func:`dead_point_cosine` — **the law of cosines** in the triangle O A C: the diagonal |AC| is
  d where cos θ = (a² + g² − d²) / (2 a g). The dead points are at d = h + κ b: κ = +1 gives
  |AC| = h + b (c_lo, the least cos θ that assembles), κ = −1 gives |AC| = |h − b| (c_hi, the
  greatest).
- :func:`limit_position_cosine` — **the limit positions** (Norton's toggle positions): the
  crank and the coupler in line, φ = 0 (extended, |OB| = h + a) or φ = π (folded,
  |OB| = |h − a|). Then B = (a + κ h) e(θ) with κ = cos φ = ±1, and the law of cosines in the
  triangle O B C (|BC| = b, |OC| = g) gives cos θ = κ ((h + κa)² + g² − b²) / (2g (h + κa)).
  There ψ' = 0: the rocker stands at an extreme angle. :func:`limit_positions` solves it on a
  branch; :func:`dead_points` gives the crank angles of the dead points.
- :func:`crank_range` — **the assembly range**: the linkage closes where c_lo ≤ cos θ ≤ c_hi.
  With θ₁ = acos c_hi and θ₂ = acos c_lo (each cosine clamped to [−1, 1]) that is one interval
  (−π, π) when both bounds reach past ±1 (to 10⁻¹²), (θ₁, 2π − θ₁) through π when only c_lo
  does, (−θ₂, θ₂) through 0 when only c_hi does, and the two intervals (−θ₂, −θ₁), (θ₁, θ₂)
  otherwise. Their ends are dead points (the coupler and the rocker in line).

>>> from lib.fourbar.linkage import FourBar
>>> r = grashof(FourBar(1.0, 3.0, 2.5, 3.0, 1, 1, 1))
>>> r.label, r.shortest, r.full_revolution
('crank-rocker', 'crank', True)
>>> [round(x, 6) for x in grashof(FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1)).theta_range[0]]
[-1.552938, 1.552938]
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sympy as sp

from lib.fourbar.linkage import PARAMETERS, FourBar, require_fourbar

__all__ = [
    "CHANGE_POINT_TOLERANCE",
    "COSINES",
    "COS_TOLERANCE",
    "GRASHOF_LABELS",
    "KAPPA",
    "LENGTHS",
    "LINKS",
    "SUMS",
    "GrashofResult",
    "LimitPosition",
    "crank_range",
    "dead_point_cosine",
    "dead_points",
    "grashof",
    "grashof_class",
    "grashof_sums",
    "limit_position_cosine",
    "limit_positions",
    "shortest_link",
]

#: The four lengths (a, h, b, g): crank, coupler, rocker, ground.
LENGTHS = PARAMETERS[:4]
#: The links, in the order of :data:`LENGTHS`; :func:`shortest_link` is a code into it.
LINKS = ("crank", "coupler", "rocker", "ground")
#: Grashof's classes, by code (:func:`grashof_class`). Codes 0–3 are the Grashof linkages whose
#: shortest link is ``LINKS[code]``: the crank (crank-rocker), the coupler (double-rocker), the
#: rocker (rocker-crank), the ground (double-crank); then the change point and the non-Grashof.
GRASHOF_LABELS = ("crank-rocker", "double-rocker", "rocker-crank", "double-crank",
                  "change-point", "non-Grashof (triple rocker)")
#: The codes of the change point and of the non-Grashof linkages in :data:`GRASHOF_LABELS`.
CHANGE_POINT, NON_GRASHOF = 4, 5
#: |(s + l) − (p + q)| up to this, relative to (s + l) + (p + q), is a change point.
CHANGE_POINT_TOLERANCE = 1e-12
#: A dead-point cosine this close to ±1 (absolute) counts as reaching it: θ = 0 or π assembles.
COS_TOLERANCE = 1e-12

#: The inputs of :func:`grashof_class`: s + l, p + q and the shortest link's code.
SUMS = sp.symbols("s_plus_l p_plus_q shortest", real=True)
#: The inputs of :func:`crank_range`: c_lo (at |AC| = h + b) and c_hi (at |AC| = |h − b|).
COSINES = sp.symbols("cos_lo cos_hi", real=True)
#: Which dead point :func:`dead_point_cosine` is at: +1 for |AC| = h + b, −1 for |AC| = |h − b|.
KAPPA = sp.Symbol("kappa", real=True)

# Written as a program writes them: an UnevaluatedExpr keeps sympy from distributing 1e-12 over
# a sum or folding −1 + 1e-12 into one constant, so the printed code rounds as these lines read.
_hold = sp.UnevaluatedExpr


# =========================================================================== the equations
def grashof_sums() -> tuple[sp.Expr, sp.Expr]:
    """Grashof's sums (s + l, p + q) of the lengths (a, h, b, g).

    >>> grashof_sums()[0]
    Max(a, b, g, h) + Min(a, b, g, h)
    >>> [s.subs(dict(zip(LENGTHS, (1, 3, 2.5, 3)))) for s in grashof_sums()]
    [4, 5.50000000000000]
    """
    a, h, b, g = LENGTHS
    low, high = (sp.Min(a, h), sp.Min(b, g)), (sp.Max(a, h), sp.Max(b, g))
    return sp.Min(*low) + sp.Max(*high), sp.Max(*low) + sp.Min(*high)


def shortest_link() -> sp.Expr:
    """The code in :data:`LINKS` of the shortest link (the first of them on a tie).

    >>> shortest_link()
    Piecewise((0, a <= Min(b, g, h)), (1, h <= Min(b, g)), (2, b <= g), (3, True))
    """
    a, h, b, g = LENGTHS
    return sp.Piecewise((0, a <= sp.Min(h, b, g)), (1, h <= sp.Min(b, g)), (2, b <= g),
                        (3, True))


def grashof_class() -> tuple[sp.Expr, sp.Expr]:
    """(class code, Grashof?) from :data:`SUMS`: the code indexes :data:`GRASHOF_LABELS`, the
    second is 1 when s + l ≤ p + q (a change point included), else 0.

    >>> grashof_class()[0]
    Piecewise((4, 1.0e-12*(p_plus_q + s_plus_l) >= Abs(p_plus_q - s_plus_l)),
              (5, p_plus_q < s_plus_l), (shortest, True))
    """
    s_plus_l, p_plus_q, shortest = SUMS
    change = sp.Abs(s_plus_l - p_plus_q) <= CHANGE_POINT_TOLERANCE * _hold(s_plus_l + p_plus_q)
    return (sp.Piecewise((CHANGE_POINT, change), (NON_GRASHOF, s_plus_l > p_plus_q),
                         (shortest, True)),
            sp.Piecewise((1, change | (s_plus_l < p_plus_q)), (0, True)))


def dead_point_cosine() -> sp.Expr:
    """cos θ where the diagonal |AC| = h + κ b (:data:`KAPPA`): the law of cosines.

    >>> dead_point_cosine()
    (a**2 + g**2 - (b*kappa + h)**2)/(2*a*g)
    >>> dead_point_cosine().subs(dict(zip((*LENGTHS, KAPPA), (1, 3, 2.5, 3, 1))))
    -3.37500000000000
    """
    a, h, b, g = LENGTHS
    return (a**2 + g**2 - (h + KAPPA * b) ** 2) / (2 * a * g)


def limit_position_cosine() -> sp.Expr:
    """cos θ where the crank and the coupler are in line, |OB| = h + κ a (:data:`KAPPA`: +1 the
    extended limit position, φ = 0; −1 the folded one, φ = π): the law of cosines in the
    triangle O B C with B = (a + κ h) e(θ).

    >>> limit_position_cosine()
    kappa*(-b**2 + g**2 + (a*kappa + h)**2)/(2*g*(a*kappa + h))
    >>> [limit_position_cosine().subs(dict(zip((*LENGTHS, KAPPA), (1, 3, 2.5, 3, k))))
    ...  for k in (1, -1)]
    [0.781250000000000, -0.562500000000000]
    """
    a, h, b, g = LENGTHS
    reach = h + KAPPA * a  # |OB| (for h > a; with a > h the folded one is signed, still right)
    return KAPPA * (reach**2 + g**2 - b**2) / (2 * g * reach)


def crank_range() -> tuple[sp.Expr, ...]:
    """(n, lo1, hi1, lo2, hi2) from :data:`COSINES`: the number of θ intervals where the linkage
    assembles and their ends in radians (the second interval only when n = 2).

    >>> crank_range()[0]
    Piecewise((1, (cos_lo <= -1 + 1.0e-12) | (cos_hi >= 1 - 1.0e-12)), (2, True))
    """
    cos_lo, cos_hi = COSINES
    reaches_pi = cos_lo <= -1 + _hold(COS_TOLERANCE)
    reaches_zero = cos_hi >= 1 - _hold(COS_TOLERANCE)
    theta_1 = sp.acos(sp.Min(sp.Max(cos_hi, -1), 1))  # where |AC| = |h − b|
    theta_2 = sp.acos(sp.Min(sp.Max(cos_lo, -1), 1))  # where |AC| = h + b
    full = reaches_pi & reaches_zero
    return (sp.Piecewise((1, reaches_pi | reaches_zero), (2, True)),
            sp.Piecewise((-sp.pi, full), (theta_1, reaches_pi), (-theta_2, True)),
            sp.Piecewise((sp.pi, full), (2 * sp.pi - theta_1, reaches_pi),
                         (theta_2, reaches_zero), (-theta_1, True)),
            theta_1, theta_2)


# =========================================================================== the numbers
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
      (lo, 2π − lo). Their ends are dead points, where |AC| = h + b or |h − b|.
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


@dataclass(frozen=True)
class LimitPosition:
    """One limit position of the rocker: ``kind`` (``"extended"``, φ = 0, |OB| = h + a, or
    ``"folded"``, φ = π, |OB| = |h − a|), the crank angle ``theta`` and the closure's ``phi``,
    ``psi`` there (radians; ψ is the rocker's extreme angle)."""

    kind: str
    theta: float
    phi: float
    psi: float


def limit_positions(lb: FourBar, branch: str = "open") -> dict[str, LimitPosition]:
    """The rocker's limit positions on a branch: where the crank and the coupler are in line,
    from :func:`limit_position_cosine` (κ = +1 ``"extended"``, −1 ``"folded"``), each with the
    closure's φ and ψ there. Of the two crank angles ±arccos(c) the one on ``branch`` is kept
    (the other is its mirror image, on the other branch). A kind the linkage never reaches
    (|c| > 1, or a folded position through O, h = a) is left out; a crank–rocker has both.

    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1, 1, 1)
    >>> {k: round(p.theta, 6) for k, p in limit_positions(lb).items()}
    {'extended': 0.674131, 'folded': -2.168203}
    """
    from lib.fourbar.numeric import closure, evaluator  # numeric registers the formula

    lb = require_fourbar(lb)
    if branch not in ("open", "crossed"):
        raise ValueError(f"unknown branch {branch!r}: use one of 'open', 'crossed'")
    sign = 1.0 if branch == "open" else -1.0
    lengths = lb.values[:4]
    out = {}
    for kind, kappa in (("extended", 1.0), ("folded", -1.0)):
        reach = lb.a + kappa * lb.h  # B = reach e(θ)
        if reach == 0:
            continue
        (c,) = evaluator("limit_position_cosine")(lengths, (kappa,))
        if not -1 - COS_TOLERANCE <= c <= 1 + COS_TOLERANCE:
            continue
        angle = math.acos(min(max(c, -1.0), 1.0))
        for theta in (angle, -angle):
            # B's side of A → C is the branch: sin(ψ − θ − φ) = κ sin(ψ − θ) at φ = 0 or π
            psi = math.atan2(reach * math.sin(theta), reach * math.cos(theta) - lb.g)
            if sign * kappa * math.sin(psi - theta) > 0:
                phi, psi = closure(lb, theta, branch)
                out[kind] = LimitPosition(kind, theta, float(phi), float(psi))
                break
    return out


def dead_points(lb: FourBar) -> tuple[float, ...]:
    """The crank angles in (−π, π] where the coupler and the rocker are in line (|AC| = h + b
    or |h − b|, from :func:`dead_point_cosine`): where the crank cannot drive the linkage. The
    same on both branches (they meet there); empty for a crank–rocker or a double crank.

    >>> [round(x, 6) for x in dead_points(FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1))]
    [-1.552938, 1.552938]
    >>> dead_points(FourBar(1.0, 3.0, 2.5, 3.0, 1, 1, 1))
    ()
    """
    from lib.fourbar.numeric import evaluator

    lengths = require_fourbar(lb).values[:4]
    found = set()
    for kappa in (1.0, -1.0):
        (c,) = evaluator("dead_point_cosine")(lengths, (kappa,))
        if -1 - COS_TOLERANCE <= c <= 1 + COS_TOLERANCE:
            theta = math.acos(min(max(c, -1.0), 1.0))
            found |= {theta, -theta if theta < math.pi else math.pi}
    return tuple(sorted(found))


def grashof(lb: FourBar) -> GrashofResult:
    """Grashof class of the linkage and the crank angles θ where it assembles: the formulas
    ``grashof_sums``, ``dead_point_cosine`` (at κ = +1 and −1), ``grashof_class`` and
    ``crank_range`` of :mod:`lib.fourbar.numeric`, chained as the browser chains them.

    >>> grashof(FourBar(1.0, 3.0, 2.5, 3.0, 1, 1, 1)).label
    'crank-rocker'
    >>> r = grashof(FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1))
    >>> r.label, [round(x, 4) for x in r.theta_range[0]]
    ('non-Grashof (triple rocker)', [-1.5529, 1.5529])
    """
    from lib.fourbar.numeric import evaluator  # numeric registers these formulas: at call time

    lengths = require_fourbar(lb).values[:4]
    s_plus_l, p_plus_q, shortest = evaluator("grashof_sums")(lengths)
    (cos_lo,) = evaluator("dead_point_cosine")(lengths, (1.0,))
    (cos_hi,) = evaluator("dead_point_cosine")(lengths, (-1.0,))
    code, is_grashof = evaluator("grashof_class")((s_plus_l, p_plus_q, shortest))
    n, lo1, hi1, lo2, hi2 = evaluator("crank_range")((cos_lo, cos_hi))
    theta_range = ((lo1, hi1),) if n == 1 else ((lo1, hi1), (lo2, hi2))
    return GrashofResult(GRASHOF_LABELS[int(code)], theta_range, bool(is_grashof),
                         LINKS[int(shortest)], s_plus_l, p_plus_q)
