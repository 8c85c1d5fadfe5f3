"""Four-bar numerics: the loop closure solved, the inverse dynamics (crank torque and pin
forces) and the one-coordinate model M(θ), M'(θ), V'(θ) for forward dynamics, at crank angles
given as numbers or arrays.

The conventions (geometry, branches, pin-force signs) are those of
:mod:`lib.fourbar.linkage`. Each numeric formula is lambdified once, on first use, from the
symbolic result of :mod:`lib.fourbar.kinematics`, :mod:`lib.fourbar.lagrange` or
:mod:`lib.fourbar.newton_euler`, and cached, so that what a chapter prints and what it computes
cannot disagree. :func:`lambdify_all` pays that cost up front; :func:`clear_caches` forgets the
lambdified functions (the next call lambdifies again).

>>> from lib.fourbar.linkage import FourBar
>>> lb = FourBar(a=1.0, h=3.0, b=2.5, g=3.0, m1=1.0, m2=2.0, m3=1.5)
>>> r = inverse_dynamics(lb, theta=0.5, theta_dot=2.0, theta_ddot=0.0)
>>> round(float(r["tau"]), 6)
11.788048
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import sympy as sp

from lib.fourbar.kinematics import (
    DDPHI,
    DDPSI,
    DPHI,
    DPSI,
    SIGMA,
    acceleration_ratios,
    centres_of_mass,
    points,
    transmission_angle,
    velocity_ratios,
)
from lib.fourbar.lagrange import LAMBDA, constrained_lagrange_equations, euler_lagrange_torque
from lib.fourbar.linkage import (
    ASSEMBLY_TOLERANCE,
    BRANCHES,
    COORDINATES,
    DEAD_POINT_TOLERANCE,
    PARAMETERS,
    FourBar,
    require_fourbar,
)
from lib.fourbar.newton_euler import PIN_UNKNOWNS, newton_euler_equations, pin_wrenches
from lib.fourbar.rotatability import (
    COSINES,
    KAPPA,
    LENGTHS,
    SUMS,
    crank_range,
    dead_point_cosine,
    grashof,
    grashof_class,
    grashof_sums,
    limit_position_cosine,
    shortest_link,
)
from lib.symbols import fourbar as S
from lib.symbols import t, to_plain

__all__ = [
    "METHODS",
    "SIGMA",
    "Formula",
    "clear_caches",
    "closure",
    "evaluator",
    "formula",
    "formulas",
    "generalized_dynamics",
    "inverse_dynamics",
    "lambdify_all",
    "transmission_angle_at",
]

#: How :func:`inverse_dynamics` may compute τ (all three agree; the pin forces are Newton–Euler's).
METHODS = ("newton_euler", "euler_lagrange", "constrained_lagrange")

_theta = S.theta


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
    expr = to_plain(expr, COORDINATES)
    expr = expr.xreplace(dict(zip((DPHI, DPSI, DDPHI, DDPSI), _RATIO_ARGS, strict=True)))
    expr = expr.replace(lambda e: isinstance(e, (sp.sin, sp.cos)), _unit_trig)
    left = expr.free_symbols & {_PLAIN["theta"], _PLAIN["phi"], _PLAIN["psi"]}
    assert not left, f"angles left outside sines and cosines: {left}"
    return expr


@dataclass(frozen=True)
class Formula:
    """One numeric formula as the numeric functions evaluate it: sympy ``expressions`` in the
    symbols of ``arguments`` (a tuple of groups: the unit vectors, the rates, the parameters,
    …), named by ``outputs``. :mod:`lib.fourbar.numeric` lambdifies each once, for ``modules``
    (``"numpy"``: arrays of crank states; ``"math"``: the per-linkage formulas, on Python floats);
    the book's browser code (:mod:`lib.book.javascript`) is printed from the same objects, so
    the two cannot disagree."""

    name: str
    arguments: tuple
    expressions: tuple
    outputs: tuple
    modules: str = "numpy"

    def lambdified(self):
        return sp.lambdify(list(self.arguments), list(self.expressions), modules=self.modules,
                           cse=True)


def _closure_formula() -> Formula:
    """B as the intersection of the circle of radius h about A = a e(θ) and the circle of
    radius b about C = (g, 0): with u = C − A and d = |u|, the foot of B on AC lies ``along``
    = (h² − b² + d²)/(2d) from A, and B is ``across`` = √(h² − along²) off the line, to the left
    of A→C on the open branch (σ = +1). Then e(θ + φ) = (B − A)/h, e(ψ) = (B − C)/b, and the
    angles come from atan2 (φ from e(θ) to e(θ + φ))."""
    c1, s1 = _UNIT[:2]
    a, h, b, g = PARAMETERS[:4]
    ux, uy = g - a * c1, -a * s1
    d = sp.sqrt(ux**2 + uy**2)
    along = (h**2 - b**2 + d**2) / (2 * d)
    across = sp.sqrt(sp.Max(h**2 - along**2, 0))  # 0 at a dead point, to rounding
    hx = (along * ux - SIGMA * across * uy) / d
    hy = (along * uy + SIGMA * across * ux) / d
    rx, ry = a * c1 + hx - g, a * s1 + hy
    phi = sp.atan2(c1 * hy - s1 * hx, c1 * hx + s1 * hy)
    return Formula("closure", (_UNIT[:2], (SIGMA,), PARAMETERS),
                   (phi, sp.atan2(ry, rx), hx / h, hy / h, rx / b, ry / b),
                   ("phi", "psi", *(str(u) for u in _UNIT[2:])))


def _kinematic_formulas() -> list[Formula]:
    dphi, dpsi = velocity_ratios()
    ddphi, ddpsi = acceleration_ratios()
    w, wd = _PLAIN["theta_dot"], _PLAIN["theta_ddot"]
    r1, r2, r11, r22 = _RATIO_ARGS
    c1, s1 = _UNIT[:2]
    a, h, b, g = PARAMETERS[:4]
    return [
        Formula("assembly", (_UNIT[:2], PARAMETERS),
                (sp.sqrt((g - a * c1) ** 2 + (a * s1) ** 2), sp.Abs(h - b), h + b),
                ("d", "lo", "hi")),
        _closure_formula(),
        Formula("dead_point", (_UNIT,), (_UNIT[3] * _UNIT[4] - _UNIT[2] * _UNIT[5],), ("sin",)),
        Formula("ratios", (_UNIT, PARAMETERS), (_numeric(dphi), _numeric(dpsi)),
                ("dphi", "dpsi")),
        Formula("ratios_second", (_UNIT, tuple(_RATIO_ARGS[:2]), PARAMETERS),
                (_numeric(ddphi), _numeric(ddpsi)), ("ddphi", "ddpsi")),
        Formula("rates", (tuple(_RATIO_ARGS), (w, wd)),
                (r1 * w, r2 * w, r1 * wd + r11 * w**2, r2 * wd + r22 * w**2),
                ("phi_dot", "psi_dot", "phi_ddot", "psi_ddot")),
        _positions_formula(),
        Formula("transmission_angle", (_UNIT[:2], PARAMETERS),
                (_numeric(transmission_angle().replace(
                    sp.acos, lambda x: sp.acos(sp.Min(sp.Max(x, -1), 1)))),),  # rounding at ±1
                ("mu",)),
    ]


def _positions_formula() -> Formula:
    """The pins A and B (B as the coupler's end) and the three centres of mass, from
    :func:`lib.fourbar.kinematics.points` and :func:`~lib.fourbar.kinematics.centres_of_mass`:
    what a drawing of the linkage needs (O and C are fixed)."""
    P = points()
    vectors = (P["A"], P["B2"], *centres_of_mass())
    names = ("A", "B", "G1", "G2", "G3")
    return Formula("positions", (_UNIT, PARAMETERS),
                   tuple(_numeric(v[k]) for v in vectors for k in (0, 1)),
                   tuple(f"{n}_{axis}" for n in names for axis in "xy"))


def _grashof_formulas() -> list[Formula]:
    """Per linkage, on Python floats, one formula per equation of
    :mod:`lib.fourbar.rotatability`: Grashof's sums and the shortest link, the cosine at a
    dead point (κ = ±1), the class, the assembly range. Chained rather than one formula, so that
    each comparison reads the very numbers it is written in (s + l, not its terms re-added)."""
    return [
        Formula("grashof_sums", (LENGTHS,), (*grashof_sums(), shortest_link()),
                ("s_plus_l", "p_plus_q", "shortest"), "math"),
        Formula("dead_point_cosine", (LENGTHS, (KAPPA,)), (dead_point_cosine(),), ("cos_theta",),
                "math"),
        Formula("limit_position_cosine", (LENGTHS, (KAPPA,)), (limit_position_cosine(),),
                ("cos_theta",), "math"),
        Formula("grashof_class", (SUMS,), grashof_class(), ("code", "grashof"), "math"),
        Formula("crank_range", (COSINES,), crank_range(), ("n", "lo1", "hi1", "lo2", "hi2"),
                "math"),
    ]


# Formulas come in groups derived together; a group is derived on the first use of one of its
# formulas (the constrained Lagrange equations are not derived for a Newton–Euler torque).
_GROUPS = {
    "kinematics": ("assembly", "closure", "dead_point", "ratios", "ratios_second", "rates",
                   "positions", "transmission_angle"),
    "newton_euler": ("geometry", "newton_euler_rhs", "newton_euler_solution",
                     "pin_force_magnitudes"),
    "lagrange": ("euler_lagrange", "constrained_rest", "constrained_solution",
                 "generalized_dynamics"),
    "grashof": ("grashof_sums", "dead_point_cosine", "limit_position_cosine", "grashof_class",
                "crank_range"),
}


@functools.cache
def _group(name: str) -> dict[str, Formula]:
    build = {"kinematics": _kinematic_formulas, "newton_euler": _newton_euler_formulas,
             "lagrange": _lagrange_formulas, "grashof": _grashof_formulas}[name]
    return {f.name: f for f in build()}


def formula(name: str) -> Formula:
    """One numeric formula of the four-bar by name (see :func:`formulas`); derived once per
    process, with its group.

    >>> formula("closure").outputs
    ('phi', 'psi', 'c_2', 's_2', 'c_3', 's_3')
    """
    for group, names in _GROUPS.items():
        if name in names:
            return _group(group)[name]
    raise KeyError(f"no four-bar formula {name!r}; the formulas are "
                   f"{', '.join(n for names in _GROUPS.values() for n in names)}")


def formulas() -> dict[str, Formula]:
    """Every numeric formula of the four-bar, by name, in the order a crank state is evaluated:

    - ``assembly``: (cos θ, sin θ), parameters → |AC| and the range [|h − b|, h + b] it must
      lie in for the linkage to close;
    - ``closure``: (cos θ, sin θ), σ, parameters → φ, ψ and the unit vectors e(θ + φ), e(ψ);
    - ``dead_point``: the unit vectors → sin(θ + φ − ψ) (zero at a dead point, where the
      transmission angle is 0 or π);
    - ``ratios``: unit vectors, parameters → φ', ψ'; ``ratios_second`` → φ'', ψ'';
    - ``rates``: the ratios, θ̇, θ̈ → φ̇, ψ̇, φ̈, ψ̈ (the chain rule along the closure);
    - ``positions``: the unit vectors, parameters → the pins A, B and the centres of mass
      G1, G2, G3 (what a drawing needs); ``transmission_angle``: (cos θ, sin θ), parameters →
      the transmission angle μ (:func:`lib.fourbar.kinematics.transmission_angle`);
    - ``geometry``: the link vectors a e(θ), h e(θ + φ), b e(ψ);
    - ``newton_euler_rhs`` and ``newton_euler_solution``: the 9×9 system's right side β and its
      solution x = A⁻¹β = (F_O, F_A, F_B, F_C, τ); ``pin_force_magnitudes``: the pin forces'
      components → |F_O|, |F_A|, |F_B|, |F_C|;
    - ``euler_lagrange``: τ; ``constrained_rest``, ``constrained_solution``: τ and λ;
    - ``generalized_dynamics``: M, M', V';
    - per linkage (:func:`grashof`): ``grashof_sums``: the lengths → s + l, p + q and the
      shortest link; ``dead_point_cosine``: the lengths, κ → cos θ where |AC| = h + κ b;
      ``limit_position_cosine``: the lengths, κ → cos θ where the crank and the coupler are in
      line, |OB| = h + κ a (:func:`lib.fourbar.rotatability.limit_position_cosine`);
      ``grashof_class``: s + l, p + q, the shortest → the class code and Grashof or not;
      ``crank_range``: the dead-point cosines → the θ intervals (n, lo1, hi1, lo2, hi2).

    >>> list(formulas())[:3]
    ['assembly', 'closure', 'dead_point']
    """
    return {name: formula(name) for names in _GROUPS.values() for name in names}


def _newton_euler_formulas() -> list[Formula]:
    # x = A⁻¹ b. A depends on the pin positions only: solved once by sympy in the components of
    # A = a e(θ), B − A = h e(θ + φ) and B − C = b e(ψ), with placeholders β for b — a small
    # rational formula whose denominator is the dead-point determinant (B − A) × (B − C).
    ne = newton_euler_equations()
    beta = sp.symbols("beta_1:10", real=True)
    geometry = sp.symbols("A_x A_y H_x H_y R_x R_y", real=True)
    A = sp.Matrix(geometry[0:2])
    C = sp.Matrix([S.g, 0])
    P = {"O": sp.Matrix([0, 0]), "A": A, "B2": A + sp.Matrix(geometry[2:4]),
         "B3": C + sp.Matrix(geometry[4:6]), "C": C}
    matrix = sp.Matrix.vstack(*(w.jacobian(PIN_UNKNOWNS) for w in pin_wrenches(P)))
    x = _solve_linear(matrix, beta, PIN_UNKNOWNS)
    c1, s1, c2, s2, c3, s3 = _UNIT
    a, h, b = PARAMETERS[:3]
    return [
        Formula("geometry", (_UNIT, PARAMETERS), (a * c1, a * s1, h * c2, h * s2, b * c3, b * s3),
                tuple(map(str, geometry))),
        Formula("newton_euler_rhs", (_UNIT, tuple(_RATES), PARAMETERS),
                tuple(_numeric(e) for e in ne["b"]), tuple(map(str, beta))),
        Formula("newton_euler_solution", (geometry, beta, PARAMETERS), tuple(x),
                tuple(map(str, PIN_UNKNOWNS))),
        Formula("pin_force_magnitudes", (PIN_UNKNOWNS[:8],),
                tuple(sp.sqrt(PIN_UNKNOWNS[k] ** 2 + PIN_UNKNOWNS[k + 1] ** 2)
                      for k in range(0, 8, 2)),
                tuple(f"|F_{pin}|" for pin in "OABC")),
    ]


def _lagrange_formulas() -> list[Formula]:
    tau = euler_lagrange_torque(in_ratios=True)
    eqs = sp.Matrix(constrained_lagrange_equations()["equations"])
    unknowns = [S.tau, *LAMBDA]
    K = eqs.jacobian(unknowns)
    rest = sp.expand(eqs - K * sp.Matrix(unknowns))
    rho = sp.symbols("rho_1:4", real=True)
    u = _solve_linear(K.applyfunc(_numeric), [-r for r in rho], unknowns)
    # the three coefficients of τ = M θ̈ + ½ M' θ̇² + V', exactly as euler_lagrange_torque has them
    thd, thdd = _theta.diff(t), _theta.diff(t, 2)
    M, half_M_prime = tau.coeff(thdd), tau.coeff(thd**2)
    V_prime = tau.xreplace({thdd: 0}).xreplace({thd: 0})
    ratios = tuple(_RATIO_ARGS)
    return [
        Formula("euler_lagrange", (_UNIT, tuple(_RATES), ratios, PARAMETERS), (_numeric(tau),),
                ("tau",)),
        Formula("constrained_rest", (_UNIT, tuple(_RATES), PARAMETERS),
                tuple(_numeric(e) for e in rest), tuple(map(str, rho))),
        Formula("constrained_solution", (_UNIT, rho, PARAMETERS), tuple(u),
                ("tau", "lambda_1", "lambda_2")),
        Formula("generalized_dynamics", (_UNIT, ratios, PARAMETERS),
                (_numeric(M), _numeric(2 * half_M_prime), _numeric(V_prime)), ("M", "dM", "dV")),
    ]


def _solve_linear(matrix, rhs_symbols, unknowns):
    """Solve matrix · u = rhs_symbols (placeholders) for u with sympy's sparse linear solver."""
    (solution,) = sp.linsolve((matrix, sp.Matrix(rhs_symbols)), list(unknowns))
    return [sp.factor_terms(sp.cancel(x)) for x in solution]


@functools.cache
def _f(name: str):
    return formula(name).lambdified()


def evaluator(name: str):
    """The lambdified function of :func:`formula` ``(name)``, made once and cached (what every
    numeric function evaluates; :func:`clear_caches` forgets it). It takes the formula's
    argument groups as sequences and returns its outputs as a list.

    >>> evaluator("dead_point_cosine")((1.0, 3.0, 2.5, 3.0), (1.0,))
    [-3.375]
    """
    return _f(name)


def _broadcast(values, shape):
    return [np.broadcast_to(np.asarray(v, dtype=float), shape) + 0.0 for v in values]


def _out(x):
    return x[()] if isinstance(x, np.ndarray) and x.ndim == 0 else x


# =========================================================================== numeric
def _branch_sign(branch) -> float:
    if branch not in BRANCHES:
        raise ValueError(f"unknown branch {branch!r}: use one of {', '.join(map(repr, BRANCHES))}")
    return 1.0 if branch == "open" else -1.0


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
    phi, psi, _ = _closure(require_fourbar(lb), _angles(theta, "theta"), _branch_sign(branch))
    return _out(phi), _out(psi)


def _closure(lb, theta, sign):
    """φ, ψ and the unit vectors (cos θ, sin θ, cos(θ+φ), sin(θ+φ), cos ψ, sin ψ), from the
    ``closure`` formula where the linkage assembles (checked here first)."""
    c1, s1 = np.cos(theta), np.sin(theta)
    d, lo, hi = _f("assembly")((c1, s1), lb.values)
    slack = ASSEMBLY_TOLERANCE * hi
    bad = (d < lo - slack) | (d > hi + slack)
    if np.any(bad):
        _cannot_close(lb, theta, d, bad, lo, hi)
    if np.any(d == 0):  # A on C (a = g, θ = 0): with h = b the coupler angle is undetermined
        raise ValueError("A coincides with C (a = g at θ = 0): the coupler angle is undetermined")
    phi, psi, c2, s2, c3, s3 = _f("closure")((c1, s1), (sign,), lb.values)
    return phi, psi, (c1, s1, c2, s2, c3, s3)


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


def _check_dead_point(theta, unit):
    (s,) = _f("dead_point")(unit)  # sin(θ + φ − ψ)
    near = np.abs(s) < DEAD_POINT_TOLERANCE
    if np.any(near):
        where = np.flatnonzero(np.ravel(near))
        at = _entries(theta, where)
        raise ValueError(
            f"a dead point at {at}: the transmission angle is 0 or π, sin(θ + φ − ψ) = "
            f"{np.ravel(s)[where[0]]:.3g} (|·| < {DEAD_POINT_TOLERANCE:g}): the coupler and the "
            f"rocker are in line (|AC| = h + b or |h − b|), so the crank cannot drive the linkage "
            f"there and the velocity ratios dφ/dθ, dψ/dθ and the pin forces are unbounded"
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

    Raises ValueError when the linkage cannot close at θ, at a dead point (sin(θ + φ − ψ) ≈ 0)
    and for an unknown branch or method.

    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    >>> r = inverse_dynamics(lb, 0.0, 0.0, 0.0)           # at rest: the weight on O and C
    >>> round(float(r["F_O"][1] + r["F_C"][1]), 9) == round(4.5 * 9.81, 9)
    True
    """
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}: use one of {', '.join(map(repr, METHODS))}")
    sign = _branch_sign(branch)
    require_fourbar(lb)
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
        _check_dead_point(theta, unit)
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
    _check_dead_point(theta, unit)
    params = lb.values
    dphi, dpsi = _broadcast(_f("ratios")(unit, params), shape)
    ddphi, ddpsi = _broadcast(_f("ratios_second")(unit, [dphi, dpsi], params), shape)
    ratios = [dphi, dpsi, ddphi, ddpsi]
    phi_dot, psi_dot, phi_ddot, psi_ddot = _broadcast(
        _f("rates")(ratios, [theta_dot, theta_ddot]), shape)
    rates = [theta_dot, phi_dot, psi_dot, theta_ddot, phi_ddot, psi_ddot]
    geometry = _broadcast(_f("geometry")(unit, params), shape)
    x = _broadcast(_f("newton_euler_solution")(
        geometry, _f("newton_euler_rhs")(unit, rates, params), params), shape)
    if method == "newton_euler":
        tau = x[8]
    elif method == "euler_lagrange":
        (tau,) = _broadcast(_f("euler_lagrange")(unit, rates, ratios, params), shape)
    else:
        rest = _f("constrained_rest")(unit, rates, params)
        tau = _broadcast(_f("constrained_solution")(unit, rest, params), shape)[0]
    return [tau, phi, psi, phi_dot, psi_dot, phi_ddot, psi_ddot, *x[:8]]


def transmission_angle_at(lb: FourBar, theta):
    """The transmission angle μ (radians, in [0, π]) at crank angle θ: the angle at B between
    the coupler and the rocker, :func:`lib.fourbar.kinematics.transmission_angle` lambdified.
    The same on both branches (they are mirror images across AC). θ may be an array.

    Raises ValueError where the linkage cannot close at θ (as :func:`closure` does).

    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    >>> [round(float(x), 6) for x in np.degrees(transmission_angle_at(lb, [0.0, np.pi]))]
    [41.409622, 92.865984]
    """
    lb = require_fourbar(lb)
    theta = _angles(theta, "theta")
    _closure(lb, theta, 1.0)  # raises where the linkage cannot close
    (mu,) = _broadcast(_f("transmission_angle")((np.cos(theta), np.sin(theta)), lb.values),
                       theta.shape)
    return _out(mu)


def generalized_dynamics(lb: FourBar, theta, branch: str = "open"):
    """The one-coordinate model at crank angle θ: the generalized inertia M(θ), its derivative
    M'(θ) = dM/dθ and the gravity torque V'(θ) = dV/dθ along the closure, so that

    τ = M θ̈ + ½ M' θ̇² + V'   and   θ̈ = (τ − ½ M' θ̇² − V') / M   (forward dynamics).

    Lambdified once from the three coefficients of :func:`euler_lagrange_torque` (in the
    ratios φ', ψ', φ'', ψ''). θ may be an array; returns (M, dM, dV). Raises
    ValueError where :func:`inverse_dynamics` does (no closure, dead point, unknown branch).

    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    >>> M, dM, dV = generalized_dynamics(lb, 0.5)
    >>> tau = inverse_dynamics(lb, 0.5, 2.0, 0.0)["tau"]
    >>> bool(abs(M * 0.0 + dM / 2 * 2.0**2 + dV - tau) < 1e-9)
    True
    """
    sign = _branch_sign(branch)
    lb = require_fourbar(lb)
    theta = _angles(theta, "theta")
    _phi_values, _psi_values, unit = _closure(lb, theta, sign)
    _check_dead_point(theta, unit)
    dphi, dpsi = _broadcast(_f("ratios")(unit, lb.values), theta.shape)
    ddphi, ddpsi = _broadcast(_f("ratios_second")(unit, [dphi, dpsi], lb.values), theta.shape)
    M, dM, dV = _broadcast(_f("generalized_dynamics")(unit, [dphi, dpsi, ddphi, ddpsi],
                                                      lb.values), theta.shape)
    return _out(M), _out(dM), _out(dV)


# =========================================================================== caches
def lambdify_all() -> None:
    """Lambdify every numeric function now, once (:func:`inverse_dynamics` and
    :func:`generalized_dynamics` otherwise do it on demand, on their first call): to pay that
    cost up front, or to time it.

    >>> lambdify_all()
    """
    for name in formulas():
        _f(name)


def clear_caches() -> None:
    """Forget the lambdified numeric functions, so that the next numeric call (or
    :func:`lambdify_all`) lambdifies them again: a cold start of the numerics, for timing.
    The symbolic derivations they come from stay cached in their modules (a fresh Python
    process is the cold start of everything). Results do not change.

    >>> from lib.fourbar.linkage import FourBar
    >>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    >>> before = inverse_dynamics(lb, 0.5, 2.0, 0.0)["tau"]
    >>> clear_caches()
    >>> bool(inverse_dynamics(lb, 0.5, 2.0, 0.0)["tau"] == before)
    True
    """
    _f.cache_clear()
