"""The worked solution's four-bar mistakes, transcribed as functions, each next to the right form.

The homework's worked solution of exercise 2 (:mod:`lib.fourbar` is the book's own derivation)
contains mistakes. Each function here returns the quantity *as the worked solution has it*, so
that a chapter can show a numeric check telling the wrong form from the right one; each
docstring says what the solution wrote, what is right and why. Only mistakes verified
numerically (tests/fourbar/test_mistakes.py) are listed. What the solution gets right is
stated too (:data:`RIGHT`), so the book does not "correct" it.

Symbolic results are in the symbols of :mod:`lib.symbols` (θ(t), φ(t), ψ(t), ...), like those of
:mod:`lib.fourbar`; :func:`at_state` evaluates either kind at closure states of a linkage.

>>> from lib.fourbar import FourBar, potential_energy
>>> lb = FourBar(2.0, 2.5, 3.0, 1.0, 1.0, 2.0, 1.5)     # a drag link; at θ = 1, ψ ≈ 0.54
>>> wrong, right = at_state([seed_potential_energy(), potential_energy()], lb, 1.0)
>>> round(float(wrong), 3), round(float(right), 3)       # V in J: the seed's and the right one
(82.924, 51.151)
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from lib import fourbar, planar
from lib.symbols import fourbar as S
from lib.symbols import t, to_plain

__all__ = [
    "NE_MISTAKES",
    "RIGHT",
    "at_state",
    "newton_euler_variant",
    "seed_closure",
    "seed_explicit_torque",
    "seed_generalized_inertia",
    "seed_implicit_ratios",
    "seed_newton_euler_system",
    "seed_potential_energy",
    "seed_printed_torque",
    "seed_torque",
    "seed_velocity_ratios",
]

_theta, _phi, _psi = S.theta, S.phi, S.psi
_a, _h, _b, _g, _G = S.a, S.h, S.b, S.g, S.G
_m1, _m2, _m3 = S.m1, S.m2, S.m3
_thd, _thdd = _theta.diff(t), _theta.diff(t, 2)

#: What the worked solution's exercise 2 gets right (checked in the tests as well).
RIGHT = (
    "the point-mass kinetic energies T1, T2, T3 (with I_i = 0);",
    "the Euler–Lagrange template τ = M θ̈ + ½ M' θ̇² + V' for T = ½ M θ̇²;",
    "the velocity ratio D2 = dφ/dθ = (a sin(ψ − θ) − h sin(θ + φ − ψ))/(h sin(θ + φ − ψ));",
    "the implicit-differentiation ratios ψp, φp of its Mathematica session;",
    "that its ψ and φ formulas pick one consistent branch (the open one) — where they are "
    "defined and the arctangent lands in the right half-plane;",
    "the linear part of the coupler twist, v = ċ2 − ω2 J c2 = (a φ̇ sin θ, −a φ̇ cos θ);",
    "Ṁ1 with a zero corner: right for the crank, whose centre stays at |c1| = a/2 from O.",
)


# =========================================================================== evaluation
def at_state(exprs, lb, theta, theta_dot=0.0, theta_ddot=0.0, branch="open"):
    """Evaluate sympy expressions in θ, φ, ψ, θ̇, θ̈ (and the linkage constants) at the closure
    states of ``lb``: φ, ψ from :func:`lib.fourbar.closure`, φ̇, ψ̇, φ̈, ψ̈ from
    :func:`lib.fourbar.inverse_dynamics`. Returns a list of floats or arrays.
    """
    single = isinstance(exprs, sp.Basic)
    exprs = [exprs] if single else list(exprs)
    state = fourbar.inverse_dynamics(lb, theta, theta_dot, theta_ddot, branch)
    values = {"theta": np.asarray(theta, dtype=float), "phi": state["phi"], "psi": state["psi"],
              "theta_dot": np.asarray(theta_dot, dtype=float), "phi_dot": state["phi_dot"],
              "psi_dot": state["psi_dot"], "theta_ddot": np.asarray(theta_ddot, dtype=float),
              "phi_ddot": state["phi_ddot"], "psi_ddot": state["psi_ddot"]}
    names = list(values)
    args = [sp.Symbol(n, real=True) for n in names]
    f = sp.lambdify([args, fourbar.PARAMETERS],
                    [to_plain(sp.sympify(e), (_theta, _phi, _psi)) for e in exprs],
                    modules="numpy")
    shape = np.broadcast(*values.values()).shape
    out = [np.broadcast_to(np.asarray(v, dtype=float), shape) + 0.0
           for v in f([values[n] for n in names], lb.values)]
    out = [x[()] if x.ndim == 0 else x for x in out]
    return out[0] if single else out


# =========================================================================== (1) potential
def seed_potential_energy() -> sp.Expr:
    """The worked solution's potential energy, with the rocker term m3 G b / (2 sin ψ):

    V_seed = m1 G (a/2) sin θ + m2 G (a sin θ + (h/2) sin(θ + φ)) + m3 G b / (2 sin ψ).

    Right: the rocker's midpoint is at height (b/2) sin ψ, so its term is m3 G (b/2) sin ψ
    (:func:`lib.fourbar.potential_energy`). The sine slipped into the denominator: the two agree
    only where sin² ψ = 1 (the rocker vertical); near ψ = 0 or π the seed's term is unbounded.
    """
    return (_m1 * _G * _a / 2 * sp.sin(_theta)
            + _m2 * _G * (_a * sp.sin(_theta) + _h / 2 * sp.sin(_theta + _phi))
            + _m3 * _G * _b / (2 * sp.sin(_psi)))


# =========================================================================== (2) closure
def seed_closure(lb, theta):
    """The worked solution's closure: single-argument arctangent plus π,

    ψ = arctan(B1/A1) − arccos(C1/√(A1² + B1²)) + π,
    φ = arctan(B2/A2) − arccos(C2/√(A2² + B2²)) + π,

    with A1 = 2ab cos θ − 2gb, B1 = 2ab sin θ, C1 = a² + b² + g² − h² − 2ag cos θ (from
    |B − A|² = h²) and A2 = 2ah − 2gh cos θ, B2 = 2gh sin θ, C2 = b² − a² − g² − h² + 2ag cos θ
    (from |B − C|² = b²). Returns (φ, ψ) as the formulas give them (not wrapped).

    Right: A cos x + B sin x = C has x = atan2(B, A) ± arccos(C/√(A² + B²)); arctan(B/A) + π
    equals atan2(B, A) (modulo 2π) only where A < 0. So ψ is right where A1 < 0, i.e.
    a cos θ < g (always, when the crank is shorter than the ground), and φ is right only where
    A2 < 0, i.e. a < g cos θ — for a crank-rocker only on |θ| < arccos(a/g); elsewhere the
    formula's angle is off by π (and at A = 0 it divides by zero). The minus sign in front of
    both arccos picks the open branch in both formulas, consistently.
    """
    theta = np.asarray(theta, dtype=float)
    a, h, b, g = lb.a, lb.h, lb.b, lb.g
    A1, B1 = 2 * a * b * np.cos(theta) - 2 * g * b, 2 * a * b * np.sin(theta)
    C1 = b**2 + a**2 + g**2 - h**2 - 2 * a * g * np.cos(theta)
    A2, B2 = 2 * a * h - 2 * g * h * np.cos(theta), 2 * g * h * np.sin(theta)
    C2 = b**2 - a**2 - g**2 - h**2 + 2 * a * g * np.cos(theta)
    with np.errstate(divide="ignore", invalid="ignore"):
        psi = np.arctan(B1 / A1) - np.arccos(C1 / np.sqrt(A1**2 + B1**2)) + np.pi
        phi = np.arctan(B2 / A2) - np.arccos(C2 / np.sqrt(A2**2 + B2**2)) + np.pi
    return phi, psi


# =========================================================================== (3) ratios
def seed_velocity_ratios() -> tuple[sp.Expr, sp.Expr]:
    """The worked solution's velocity ratios (D1, D2), meant as (dψ/dθ, dφ/dθ):

    D1 = a sin θ / (b sin(θ + φ − ψ)),
    D2 = (a sin(ψ − θ) − h sin(θ + φ − ψ)) / (h sin(θ + φ − ψ)).

    D1 is wrong: dotting the velocity loop a θ̇ J e(θ) + h (θ̇ + φ̇) J e(θ + φ) = b ψ̇ J e(ψ) with
    e(θ + φ) removes the coupler term and leaves a θ̇ sin φ = b ψ̇ sin(θ + φ − ψ), so
    dψ/dθ = a sin φ / (b sin(θ + φ − ψ)) — sin φ, the crank–coupler angle, not sin θ.
    D2 is right (:func:`lib.fourbar.velocity_ratios`).
    """
    s = sp.sin(_theta + _phi - _psi)
    return (_a * sp.sin(_theta) / (_b * s),
            (_a * sp.sin(_psi - _theta) - _h * s) / (_h * s))


def seed_implicit_ratios() -> tuple[sp.Expr, sp.Expr]:
    """The worked solution's implicit-differentiation ratios (ψp, φp) of A cos x + B sin x = C:

    ψp = (C1' − A1' cos ψ − B1' sin ψ)/(−A1 sin ψ + B1 cos ψ), φp likewise with A2, B2, C2.

    These are *right* (equal to :func:`lib.fourbar.velocity_ratios` on the closure); the
    solution uses them for M' and V' but D1, D2 for the kinetic energy.
    """
    A1, B1 = 2 * _a * _b * sp.cos(_theta) - 2 * _g * _b, 2 * _a * _b * sp.sin(_theta)
    C1 = _b**2 + _a**2 + _g**2 - _h**2 - 2 * _a * _g * sp.cos(_theta)
    A2, B2 = 2 * _a * _h - 2 * _g * _h * sp.cos(_theta), 2 * _g * _h * sp.sin(_theta)
    C2 = _b**2 - _a**2 - _g**2 - _h**2 + 2 * _a * _g * sp.cos(_theta)

    def ratio(A, B, C, x):
        return ((C.diff(_theta) - A.diff(_theta) * sp.cos(x) - B.diff(_theta) * sp.sin(x))
                / (-A * sp.sin(x) + B * sp.cos(x)))

    return ratio(A1, B1, C1, _psi), ratio(A2, B2, C2, _phi)


# =========================================================================== (4) M and τ
def _seed_kinetic_energy(ratios):
    dpsi, dphi = ratios
    phid, psid = dphi * _thd, dpsi * _thd
    return (sp.Rational(1, 2) * _m1 * (_a**2 / 4 * _thd**2)
            + sp.Rational(1, 2) * _m2 * (_a**2 * _thd**2 + _h**2 / 4 * (_thd + phid) ** 2
                                         + _a * _h * sp.cos(_phi) * _thd * (_thd + phid))
            + sp.Rational(1, 2) * _m3 * _b**2 / 4 * psid**2)


def seed_generalized_inertia(seed_ratios: bool = True) -> sp.Expr:
    """The worked solution's generalized inertia M = T / θ̇², with T its (right) point-mass kinetic
    energy after φ̇ = D2 θ̇, ψ̇ = D1 θ̇ (``seed_ratios=False``: with the right ratios instead).

    Right: it then writes L = ½ M θ̇² − V, which needs T = ½ M θ̇², i.e. M = 2T/θ̇². Its M is
    half the generalized inertia (:func:`lib.fourbar.generalized_inertia` with I_i = 0), so its
    τ has half the inertial terms; on top of that D1 (see :func:`seed_velocity_ratios`)
    gives the wrong rocker share.
    """
    ratios = seed_velocity_ratios() if seed_ratios else fourbar.velocity_ratios()[::-1]
    return sp.expand(_seed_kinetic_energy(ratios) / _thd**2)


def seed_torque() -> sp.Expr:
    """The torque the worked solution's Mathematica session defines,
    τ = M θ̈ + ½ Mp θ̇² + Vp with its M (:func:`seed_generalized_inertia`), its potential
    (:func:`seed_potential_energy`), and Mp, Vp total θ-derivatives through its implicit ratios
    (:func:`seed_implicit_ratios`). Wrong through M (half, and D1) and V (the rocker term).
    """
    M, V = seed_generalized_inertia(), seed_potential_energy()
    psip, phip = seed_implicit_ratios()

    def along(f):
        return f.diff(_theta) + f.diff(_phi) * phip + f.diff(_psi) * psip

    return M * _thdd + along(M) / 2 * _thd**2 + along(V)


def seed_printed_torque() -> sp.Expr:
    """The worked solution's printed ``FullSimplify[τ]`` result, transcribed term by term.

    It is not even the torque its own session defines (:func:`seed_torque`): numerically it
    equals :func:`seed_explicit_torque`, M θ̈ + ½ (∂M/∂θ) θ̇² + ∂V/∂θ with *explicit* partial
    derivatives only — the chain-rule terms through φ(θ) and ψ(θ) are gone (no m3 G term at all,
    and the coupler's weight enters as G h m2 cos(θ + φ)/2 without the factor 1 + φ').
    Right: M' and V' are total derivatives along the closure
    (:func:`lib.fourbar.euler_lagrange_torque`).
    """
    X = _theta + _phi - _psi
    csc, cot = 1 / sp.sin(X), sp.cos(X) / sp.sin(X)
    return sp.Rational(1, 16) * (
        8 * _G * _h * _m2 * sp.cos(_theta + _phi)
        + 2 * _a * sp.cos(_theta) * (4 * _G * (_m1 + 2 * _m2)
                                     + _a * _m3 * _thd**2 * csc**2 * sp.sin(_theta))
        + 2 * _a**2 * ((_m1 + 4 * _m2) * _thdd + csc**2 * (
            -2 * _m2 * _thdd * sp.cos(_phi) ** 2
            + _m3 * (_thdd - _thd**2 * cot) * sp.sin(_theta) ** 2
            + 2 * _m2 * sp.cos(_phi) * (_thdd * sp.cos(2 * _theta + _phi - 2 * _psi)
                                        - _thd**2 * sp.sin(_phi))))
        + _a**2 * _m2 * csc**3 * (_thdd * sp.cos(_phi)
                                  - _thdd * sp.cos(2 * _theta + _phi - 2 * _psi)
                                  + 2 * _thd**2 * sp.sin(_phi)) * sp.sin(_theta - _psi))


def seed_explicit_torque() -> sp.Expr:
    """M θ̈ + ½ (∂M/∂θ) θ̇² + ∂V/∂θ with the worked solution's M and V and *explicit* partial
    derivatives in θ (φ and ψ held fixed): what its printed result equals
    (:func:`seed_printed_torque`). Wrong: θ moves φ and ψ, so the derivatives must be total.
    """
    M, V = seed_generalized_inertia(), seed_potential_energy()
    return M * _thdd + M.diff(_theta) / 2 * _thd**2 + V.diff(_theta)


# =========================================================================== (5) Newton–Euler
#: The worked solution's Newton–Euler mistakes, switchable in :func:`newton_euler_variant`.
NE_MISTAKES = {
    "same_sign_pins": "the same unknown with the same sign on both links of a pin (f2 on links "
                      "1 and 2, f3 on links 2 and 3): Newton's third law broken",
    "coupler_acceleration": "v̇ of the coupler twist without its φ̈ terms: "
                            "(a φ̇ θ̇ cos θ, a φ̇ θ̇ sin θ) instead of the derivative of "
                            "(a φ̇ sin θ, −a φ̇ cos θ)",
    "rocker_twist": "the rocker twist (0, ψ̇) as if the rocker turned about O; it turns about "
                    "C = (g, 0), so v = −ψ̇ J C = (0, −g ψ̇)",
    "inertia_dot_corner": "Ṁ with a zero corner; it is 2 m cᵀċ, zero only when |c| is constant "
                          "(the crank), not for the coupler and the rocker",
    "moment_at_C": "the moment of the pin force at C = (g, 0) as g F_Cx; it is C × F_C = g F_Cy",
    "rocker_gravity_sign": "the rocker's weight moved to the left side as −m3 G (its other "
                           "rows, and the other links, have the right +m G)",
}


def newton_euler_variant(lb, theta, theta_dot, theta_ddot, branch="open", mistakes=()):
    """The Newton–Euler system M V̇ + Ṁ V = F of the three links, built numerically with
    :mod:`lib.planar` in the worked solution's way (d/dt(MV) as M V̇ + Ṁ V, B as the rocker's
    end), with any of :data:`NE_MISTAKES` switched on. Returns (A, b, x) with x = A⁻¹ b =
    (F_Ox, F_Oy, F_Ax, F_Ay, F_Bx, F_By, F_Cx, F_Cy, τ) at one state (scalars).

    With no mistakes it gives :func:`lib.fourbar.inverse_dynamics`'s τ and pin forces; with all
    of them (and I_i = 0) it is the worked solution's system (:func:`seed_newton_euler_system`).
    Under ``same_sign_pins`` the unknowns mean the solution's f1..f4 (f2 acting with + on both
    link 1 and link 2, f3 on links 2 and 3).
    """
    unknown = set(mistakes) - set(NE_MISTAKES)
    if unknown:
        raise ValueError(f"unknown mistakes {sorted(unknown)}: use {sorted(NE_MISTAKES)}")
    on = set(mistakes).__contains__
    k = fourbar.inverse_dynamics(lb, theta, theta_dot, theta_ddot, branch)
    th, thd, thdd = float(theta), float(theta_dot), float(theta_ddot)
    ph, phd, phdd = float(k["phi"]), float(k["phi_dot"]), float(k["phi_ddot"])
    ps, psd, psdd = float(k["psi"]), float(k["psi_dot"]), float(k["psi_ddot"])
    a, h, b, g, G = lb.a, lb.h, lb.b, lb.g, lb.G
    e = lambda x: np.array([np.cos(x), np.sin(x)])  # noqa: E731
    Je = lambda x: np.array([-np.sin(x), np.cos(x)])  # noqa: E731
    A, C = a * e(th), np.array([g, 0.0])
    B = C + b * e(ps)
    c = [a / 2 * e(th), A + h / 2 * e(th + ph), C + b / 2 * e(ps)]
    c_dot = [a / 2 * thd * Je(th), a * thd * Je(th) + h / 2 * (thd + phd) * Je(th + ph),
             b / 2 * psd * Je(ps)]
    w, w_dot = [thd, thd + phd, psd], [thdd, thdd + phdd, psdd]
    v2 = a * phd * np.array([np.sin(th), -np.cos(th)])
    v2_dot = a * phdd * np.array([np.sin(th), -np.cos(th)]) + a * phd * thd * e(th)
    if on("coupler_acceleration"):
        v2_dot = a * phd * thd * e(th)
    v3, v3_dot = -psd * np.array([0.0, g]), -psdd * np.array([0.0, g])
    if on("rocker_twist"):
        v3, v3_dot = np.zeros(2), np.zeros(2)
    V = [np.r_[0.0, 0.0, w[0]], np.r_[v2, w[1]], np.r_[v3, w[2]]]
    V_dot = [np.r_[0.0, 0.0, w_dot[0]], np.r_[v2_dot, w_dot[1]], np.r_[v3_dot, w_dot[2]]]
    masses, inertias = (lb.m1, lb.m2, lb.m3), (lb.I1, lb.I2, lb.I3)
    rhs = []
    for i in range(3):
        M = planar.spatial_inertia(masses[i], c[i], inertias[i])
        M_dot = planar.spatial_inertia_dot(masses[i], c[i], c_dot[i])
        if on("inertia_dot_corner"):
            M_dot[2, 2] = 0.0
        weight = planar.weight_wrench(masses[i], c[i], G)
        row = M @ V_dot[i] + M_dot @ V[i] - weight
        if on("rocker_gravity_sign") and i == 2:
            row[1] -= 2 * masses[i] * G
        rhs.append(row)
    # pin wrenches: columns of F_O, F_A, F_B, F_C, τ in each link's three rows
    def pin(p):
        return np.array([[1.0, 0.0], [0.0, 1.0], [-p[1], p[0]]])

    matrix = np.zeros((9, 9))
    matrix[0:3, 0:2] = pin(np.zeros(2))
    matrix[0:3, 2:4] = pin(A) if on("same_sign_pins") else -pin(A)
    matrix[2, 8] = 1.0
    matrix[3:6, 2:4] = pin(A)
    matrix[3:6, 4:6] = pin(B) if on("same_sign_pins") else -pin(B)
    matrix[6:9, 4:6] = pin(B)
    matrix[6:9, 6:8] = pin(C)
    if on("moment_at_C"):
        matrix[8, 6:8] = [g, 0.0]
    rhs = np.concatenate(rhs)
    return matrix, rhs, np.linalg.solve(matrix, rhs)


def seed_newton_euler_system(lb, theta, theta_dot, theta_ddot, branch="open"):
    """The worked solution's 9×9 system ``A x = B``, transcribed entry by entry, for
    x = (f1x, f1y, f2x, f2y, f3x, f3y, f4x, f4y, τ), evaluated with the right closure
    kinematics (φ, ψ and their rates from :func:`lib.fourbar.inverse_dynamics`) and I_i = 0
    (its point-mass model). Returns (A, b, x = A⁻¹ b).

    It carries all of :data:`NE_MISTAKES` at once; :func:`newton_euler_variant` with all of
    them switched on reproduces it, and with each alone shows what that one changes.
    """
    k = fourbar.inverse_dynamics(lb, theta, theta_dot, theta_ddot, branch)
    th, thd, thdd = float(theta), float(theta_dot), float(theta_ddot)
    ph, phd, phdd = float(k["phi"]), float(k["phi_dot"]), float(k["phi_ddot"])
    ps, psd, psdd = float(k["psi"]), float(k["psi_dot"]), float(k["psi_ddot"])
    a, h, b, g, G, m1, m2, m3 = lb.a, lb.h, lb.b, lb.g, lb.G, lb.m1, lb.m2, lb.m3
    st, ct, sp_, cp = np.sin(th), np.cos(th), np.sin(ps), np.cos(ps)
    s12, c12, sphi, cphi = np.sin(th + ph), np.cos(th + ph), np.sin(ph), np.cos(ph)
    x1, y1 = a / 2 * ct, a / 2 * st
    w2, w2d = thd + phd, thdd + phdd
    A = np.array([
        [1, 0, 1, 0, 0, 0, 0, 0, 0],
        [0, 1, 0, 1, 0, 0, 0, 0, 0],
        [0, 0, -a * st, a * ct, 0, 0, 0, 0, 1],
        [0, 0, 1, 0, 1, 0, 0, 0, 0],
        [0, 0, 0, 1, 0, 1, 0, 0, 0],
        [0, 0, -a * st, a * ct, -b * sp_, g + b * cp, 0, 0, 0],
        [0, 0, 0, 0, 1, 0, 1, 0, 0],
        [0, 0, 0, 0, 0, 1, 0, 1, 0],
        [0, 0, 0, 0, -b * sp_, g + b * cp, g, 0, 0],
    ], dtype=float)
    rhs = np.array([
        -m1 * y1 * thdd - m1 * a * ct * thd**2 / 2,
        m1 * x1 * thdd - m1 * a * st * thd**2 / 2 + m1 * G,
        a**2 * m1 * thdd / 4 + m1 * G * a * ct / 2,
        (m2 * a * ct * phd * thd - m2 * a * st * w2d - m2 * h / 2 * s12 * w2d
         - m2 * a * ct * thd * w2 - m2 * h / 2 * c12 * w2**2),
        (m2 * a * st * phd * thd + m2 * a * ct * w2d + m2 * h / 2 * c12 * w2d
         - m2 * a * st * thd * w2 - m2 * h / 2 * s12 * w2**2 + m2 * G),
        (-m2 * a * h / 2 * thd * phd * sphi + m2 * w2d * (a**2 + h**2 / 4 + a * h * cphi)
         + m2 * a * h / 2 * sphi * phd * w2 + m2 * G * (a * ct + h / 2 * c12)),
        -m3 * b / 2 * sp_ * psdd - m3 * b * cp * psd**2 / 2,
        m3 * (g + b / 2 * cp) * psdd - m3 * b * sp_ * psd**2 / 2 - m3 * G,
        m3 * (g**2 + b**2 / 4 + g * b * cp) * psdd + m3 * G * (g + b / 2 * cp),
    ])
    return A, rhs, np.linalg.solve(A, rhs)
