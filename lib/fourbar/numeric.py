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

import numpy as np
import sympy as sp

from lib.fourbar.kinematics import (
    DDPHI,
    DDPSI,
    DPHI,
    DPSI,
    acceleration_ratios,
    velocity_ratios,
)
from lib.fourbar.lagrange import LAMBDA, constrained_lagrange_equations, euler_lagrange_torque
from lib.fourbar.linkage import (
    ASSEMBLY_TOLERANCE,
    BRANCHES,
    COORDINATES,
    PARAMETERS,
    TOGGLE_TOLERANCE,
    FourBar,
    grashof,
    require_fourbar,
)
from lib.fourbar.newton_euler import PIN_UNKNOWNS, newton_euler_equations, pin_wrenches
from lib.symbols import fourbar as S
from lib.symbols import t, to_plain

__all__ = [
    "METHODS",
    "clear_caches",
    "closure",
    "generalized_dynamics",
    "inverse_dynamics",
    "lambdify_all",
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


def _lambdify(args, exprs):
    return sp.lambdify(args, list(exprs), modules="numpy", cse=True)


@functools.cache
def _f_ratios():
    dphi, dpsi = velocity_ratios()
    ddphi, ddpsi = acceleration_ratios()
    first = _lambdify([_UNIT, PARAMETERS], [_numeric(dphi), _numeric(dpsi)])
    second = _lambdify([_UNIT, _RATIO_ARGS[:2], PARAMETERS], [_numeric(ddphi), _numeric(ddpsi)])
    return first, second


@functools.cache
def _f_euler_lagrange():
    args = [_UNIT, _RATES, _RATIO_ARGS, PARAMETERS]
    return _lambdify(args, [_numeric(euler_lagrange_torque(in_ratios=True))])


def _solve_linear(matrix, rhs_symbols, unknowns):
    """Solve matrix · u = rhs_symbols (placeholders) for u with sympy's sparse linear solver."""
    (solution,) = sp.linsolve((matrix, sp.Matrix(rhs_symbols)), list(unknowns))
    return [sp.factor_terms(sp.cancel(x)) for x in solution]


@functools.cache
def _f_newton_euler():
    # x = A⁻¹ b. A depends on the pin positions only: solved once by sympy in the components of
    # A = a e(θ), B − A = h e(θ + φ) and B − C = b e(ψ), with placeholders β for b — a small
    # rational formula whose denominator is the toggle determinant (B − A) × (B − C).
    ne = newton_euler_equations()
    beta = sp.symbols("beta_1:10", real=True)
    geometry = sp.symbols("A_x A_y H_x H_y R_x R_y", real=True)
    A = sp.Matrix(geometry[0:2])
    C = sp.Matrix([S.g, 0])
    P = {"O": sp.Matrix([0, 0]), "A": A, "B2": A + sp.Matrix(geometry[2:4]),
         "B3": C + sp.Matrix(geometry[4:6]), "C": C}
    matrix = sp.Matrix.vstack(*(w.jacobian(PIN_UNKNOWNS) for w in pin_wrenches(P)))
    x = _solve_linear(matrix, beta, PIN_UNKNOWNS)
    f_b = _lambdify([_UNIT, _RATES, PARAMETERS], [_numeric(e) for e in ne["b"]])
    f_x = _lambdify([geometry, beta, PARAMETERS], x)
    return f_b, f_x


@functools.cache
def _f_constrained_lagrange():
    eqs = sp.Matrix(constrained_lagrange_equations()["equations"])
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
    tau = euler_lagrange_torque(in_ratios=True)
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
    lb = require_fourbar(lb)
    theta = _angles(theta, "theta")
    _phi_values, _psi_values, unit = _closure(lb, theta, sign)
    _check_toggle(theta, unit)
    f_first, f_second = _f_ratios()
    dphi, dpsi = _broadcast(f_first(unit, lb.values), theta.shape)
    ddphi, ddpsi = _broadcast(f_second(unit, [dphi, dpsi], lb.values), theta.shape)
    M, dM, dV = _broadcast(_f_generalized_dynamics()(unit, [dphi, dpsi, ddphi, ddpsi],
                                                     lb.values), theta.shape)
    return _out(M), _out(dM), _out(dV)


# =========================================================================== caches
_CACHED = (_f_ratios, _f_euler_lagrange, _f_newton_euler, _f_constrained_lagrange,
           _f_generalized_dynamics)


def lambdify_all() -> None:
    """Lambdify every numeric function now, once (:func:`inverse_dynamics` and
    :func:`generalized_dynamics` otherwise do it on demand, on their first call): to pay that
    cost up front, or to time it.

    >>> lambdify_all()
    """
    for build in _CACHED:
        build()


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
    for build in _CACHED:
        build.cache_clear()
