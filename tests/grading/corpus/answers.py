"""The graded checks' corpus: answers to every part of the homework, as a student would type
them, each with the verdict, the points and the recognised mistakes it must get.

The answers are Python source (``Case.code``), so that the same text can go into the cells of a
submitted notebook: each string imports only ``sympy as sp`` and ``lib.symbols`` (``ex1``,
``fourbar``, ``t``) and defines ``answer_<part>`` (the 1d/1e cases define ``answer_1a`` ... first).
The correct answers are written out by hand, in the many forms a student may choose; none calls
the book's reference modules.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Case:
    part: str  # "1a" ... "2b"
    name: str  # what the answer is, in a few words
    code: str  # Python source that defines answer_<part>
    verdict: str  # "correct" | "wrong" | "undecided"
    points: float  # the exact points it must get
    mistakes: tuple[str, ...] = ()  # the mistake ids the checker must name
    says: str = ""  # a phrase the feedback must contain (the specific hint)


# --------------------------------------------------------------------------- building blocks
EX1 = """\
import sympy as sp
from lib.symbols import ex1, t

x1, y1, th, x2, y2, lam = ex1.x1, ex1.y1, ex1.theta, ex1.x2, ex1.y2, ex1.lam
m1, m2, h, g = ex1.m1, ex1.m2, ex1.h, ex1.g
f1x, f1y, f2x, f2y = ex1.f1x, ex1.f1y, ex1.f2x, ex1.f2y
s, c = sp.sin(th), sp.cos(th)
"""

#: Approach 1, as derived: d/dt ∂L/∂q̇ − ∂L/∂q = Q for q = (x1, y1, θ).
A1 = EX1 + """\
answer_1a = [
    sp.Eq((m1 + m2) * x1.diff(t, 2) - m2 * h * (s * th.diff(t, 2) + c * th.diff(t) ** 2),
          f1x + f2x),
    sp.Eq((m1 + m2) * y1.diff(t, 2) + m2 * h * (c * th.diff(t, 2) - s * th.diff(t) ** 2)
          + (m1 + m2) * g, f1y + f2y),
    sp.Eq(m2 * h * (c * y1.diff(t, 2) - s * x1.diff(t, 2)) + m2 * h**2 * th.diff(t, 2)
          + m2 * g * h * c, h * (f2y * c - f2x * s)),
]
"""

#: Approach 2, the book's convention L̄ = T − V + λ c with c = |q1 − q2|² − h².
B1 = EX1 + """\
answer_1b = [
    sp.Eq(m1 * x1.diff(t, 2), f1x + 2 * lam * (x1 - x2)),
    sp.Eq(m1 * y1.diff(t, 2), f1y + 2 * lam * (y1 - y2) - m1 * g),
    sp.Eq(m2 * x2.diff(t, 2), f2x - 2 * lam * (x1 - x2)),
    sp.Eq(m2 * y2.diff(t, 2), f2y - 2 * lam * (y1 - y2) - m2 * g),
]
"""

#: Newton–Euler of the rod as one body: force balance and the moment about the origin.
C1 = EX1 + """\
q1 = sp.Matrix([x1, y1])
q2 = q1 + h * sp.Matrix([c, s])
a1, a2 = q1.diff(t, 2), q2.diff(t, 2)
ey = sp.Matrix([0, 1])


def cross(p, f):
    return p[0] * f[1] - p[1] * f[0]


force = ex1.f1 + ex1.f2 - (m1 + m2) * g * ey
moment = cross(q1, ex1.f1 - m1 * g * ey) + cross(q2, ex1.f2 - m2 * g * ey)
answer_1c = [
    sp.Eq(m1 * a1[0] + m2 * a2[0], force[0]),
    sp.Eq(m1 * a1[1] + m2 * a2[1], force[1]),
    sp.Eq(m1 * cross(q1, a1) + m2 * cross(q2, a2), moment),
]
"""

#: (b) ⇒ (a): sum the particles' equations, project particle 2's across the rod.
T_BA = """\
T = sp.Matrix([[1, 0, 1, 0], [0, 1, 0, 1], [0, 0, -h * s, h * c]])
"""
#: (a) ⇒ (b): λ from particle 1's equation along the rod, and E_b(λ*) in terms of E_a.
C_AB = """\
lam_star = -(c * (m1 * x1.diff(t, 2) - f1x) + s * (m1 * y1.diff(t, 2) + m1 * g - f1y)) / (2 * h)
C = sp.Matrix([[s**2, -s * c, s / h], [-s * c, c**2, -c / h],
               [c**2, s * c, -s / h], [s * c, s**2, c / h]])
"""

#: (c) ⇒ (a) and back: the moment about the origin versus about particle 1.
M_CA = """\
M = sp.Matrix([[1, 0, 0], [0, 1, 0], [y1, -x1, 1]])
W = sp.Matrix([[1, 0, 0], [0, 1, 0], [-y1, x1, 1]])
"""

EX2 = """\
import sympy as sp
from lib.symbols import fourbar, t

th, ph, ps, tau = fourbar.theta, fourbar.phi, fourbar.psi, fourbar.tau
a, hc, b, gl, G = fourbar.a, fourbar.h, fourbar.b, fourbar.g, fourbar.G
m1, m2, m3, I1, I2, I3 = fourbar.m1, fourbar.m2, fourbar.m3, fourbar.I1, fourbar.I2, fourbar.I3


def e(x):
    return sp.Matrix([sp.cos(x), sp.sin(x)])


def cross(p, f):
    return p[0] * f[1] - p[1] * f[0]


O, A, C = sp.zeros(2, 1), a * e(th), sp.Matrix([gl, 0])
B = A + hc * e(th + ph)
c1, c2, c3 = a / 2 * e(th), A + hc / 2 * e(th + ph), C + b / 2 * e(ps)
w1, w2, w3 = th.diff(t), th.diff(t) + ph.diff(t), ps.diff(t)
"""

#: The energies of the three links in θ, φ, ψ and their rates.
ENERGIES = """\
T = sum((m * cc.diff(t).dot(cc.diff(t)) + I * w**2) / 2
        for m, I, cc, w in ((m1, I1, c1, w1), (m2, I2, c2, w2), (m3, I3, c3, w3)))
V = G * (m1 * c1[1] + m2 * c2[1] + m3 * c3[1])
L = T - V
X = sp.sin(th + ph - ps)
"""

#: Euler–Lagrange in θ: the equations of (θ, φ, ψ) along the closure's tangent (1, φ', ψ').
A2 = EX2 + ENERGIES + """\
ratios = [1, a * sp.sin(ps - th) / (hc * X) - 1, a * sp.sin(ph) / (b * X)]
lagrange = [L.diff(q.diff(t)).diff(t) - L.diff(q) for q in (th, ph, ps)]
answer_2a = sp.Eq(sum(r * E for r, E in zip(ratios, lagrange)), tau)
"""

#: Newton–Euler of each link about its centre of mass, with Newton's third law at A and B.
NE2 = """\
FO = sp.Matrix([fourbar.F_Ox, fourbar.F_Oy])
FA = sp.Matrix([fourbar.F_Ax, fourbar.F_Ay])
FB = sp.Matrix([fourbar.F_Bx, fourbar.F_By])
FC = sp.Matrix([fourbar.F_Cx, fourbar.F_Cy])


def link(m, I, cc, w, forces, torque=0):
    weight = sp.Matrix([0, -m * G])
    total = sum((f for _, f in forces), weight)
    moment = sum(cross(p - cc, f) for p, f in forces) + torque
    acc = cc.diff(t, 2)
    return [sp.Eq(m * acc[0], total[0]), sp.Eq(m * acc[1], total[1]),
            sp.Eq(I * w.diff(t), moment)]


equations = (link(m1, I1, c1, w1, [(O, FO), (A, -FA)], tau)
             + link(m2, I2, c2, w2, [(A, FA), (B, -FB)])
             + link(m3, I3, c3, w3, [(B, FB), (C, FC)]))
"""
B2 = EX2 + NE2 + "answer_2b = equations\n"


# Approach 1 and Approach 2 by sympy from the Lagrangian, as a student may derive them.
LAGRANGE_1 = """\
q1 = sp.Matrix([x1, y1])
q2 = q1 + h * sp.Matrix([c, s])
T = (m1 * q1.diff(t).dot(q1.diff(t)) + m2 * q2.diff(t).dot(q2.diff(t))) / 2
V = m1 * g * y1 + m2 * g * q2[1]
L = T - V
Q = [f1x + f2x, f1y + f2y, h * (f2y * c - f2x * s)]
"""


def lagrange_2(constraint: str, sign: str = "+") -> str:
    """Approach 2 derived by sympy from L̄ = T − V ± λ c for a given constraint function."""
    return EX1 + f"""\
T = (m1 * (x1.diff(t)**2 + y1.diff(t)**2) + m2 * (x2.diff(t)**2 + y2.diff(t)**2)) / 2
V = m1 * g * y1 + m2 * g * y2
cons = {constraint}
L = T - V {sign} lam * cons
answer_1b = [sp.Eq(L.diff(q.diff(t)).diff(t) - L.diff(q), f)
             for q, f in ((x1, f1x), (y1, f1y), (x2, f2x), (y2, f2y))]
"""


SQUARED = "(x1 - x2)**2 + (y1 - y2)**2 - h**2"

#: The rigid body's spatial Newton–Euler, d/dt (M V) = F, typed from the definitions.
SPATIAL = EX1 + """\
J = sp.Matrix([[0, -1], [1, 0]])
q1 = sp.Matrix([x1, y1])
q2 = q1 + h * sp.Matrix([c, s])
w = th.diff(t)
v = q1.diff(t) - w * J * q1
V = sp.Matrix([v[0], v[1], w])


def inertia(m, p):
    Jp = J * p
    return sp.Matrix([[m, 0, m * Jp[0]], [0, m, m * Jp[1]],
                      [m * Jp[0], m * Jp[1], m * p.dot(p)]])


def wrench(f, p):
    return sp.Matrix([f[0], f[1], p[0] * f[1] - p[1] * f[0]])


M = inertia(m1, q1) + inertia(m2, q2)
ey = sp.Matrix([0, 1])
F = wrench(ex1.f1 - m1 * g * ey, q1) + wrench(ex1.f2 - m2 * g * ey, q2)
ad = sp.Matrix([[0, -w, v[1]], [w, 0, -v[0]], [0, 0, 0]])
"""

#: Exercise 2 by the reduced Lagrangian L(θ, θ̇) = ½ M(θ) θ̇² − V(θ) with velocity ratios.
REDUCED = """\
thd, thdd = th.diff(t), th.diff(t, 2)
dphi = a * sp.sin(ps - th) / (hc * X) - 1
dpsi = {dpsi}
reduced = T.subs({{ph.diff(t): dphi * thd, ps.diff(t): dpsi * thd}})
M = sp.expand(2 * reduced / thd**2)
V_prime = V.diff(th) + V.diff(ph) * dphi + V.diff(ps) * dpsi
torque = M * thdd + M.diff(t) * thd / 2 + V_prime
"""
RIGHT_RATIO = "a * sp.sin(ph) / (b * X)"
SEED_RATIO = "a * sp.sin(th) / (b * X)"

POINT_MASS = "I1, I2, I3 = 0, 0, 0\n"
SEED_V = """\
V = G * (m1 * c1[1] + m2 * c2[1]) + m3 * G * b / (2 * sp.sin(ps))
L = T - V
"""

PRINTED = EX2 + """\
thd, thdd = th.diff(t), th.diff(t, 2)
X = th + ph - ps
csc, cot = 1 / sp.sin(X), sp.cos(X) / sp.sin(X)
printed = sp.Rational(1, 16) * (
    8 * G * hc * m2 * sp.cos(th + ph)
    + 2 * a * sp.cos(th) * (4 * G * (m1 + 2 * m2) + a * m3 * thd**2 * csc**2 * sp.sin(th))
    + 2 * a**2 * ((m1 + 4 * m2) * thdd + csc**2 * (
        -2 * m2 * thdd * sp.cos(ph) ** 2
        + m3 * (thdd - thd**2 * cot) * sp.sin(th) ** 2
        + 2 * m2 * sp.cos(ph) * (thdd * sp.cos(2 * th + ph - 2 * ps) - thd**2 * sp.sin(ph))))
    + a**2 * m2 * csc**3 * (thdd * sp.cos(ph) - thdd * sp.cos(2 * th + ph - 2 * ps)
                            + 2 * thd**2 * sp.sin(ph)) * sp.sin(th - ps))
answer_2a = sp.Eq(tau, printed)
"""

SOLVED_2B = """\
unknowns = [tau, *FO, *FA, *FB, *FC]
A_, rhs_ = sp.linear_eq_to_matrix([e.lhs - e.rhs for e in equations], unknowns)
x = A_.LUsolve(rhs_)
answer_2b = {"tau": x[0], "F_O": (x[1], x[2]), "F_A": (x[3], x[4]),
             "F_B": sp.Matrix([x[5], x[6]]), "F_C": [x[7], x[8]]}
"""

#: Link 1 feels +F_A too: the worked solution's same-sign unknown at A and at B.
SAME_SIGN = NE2.replace("[(O, FO), (A, -FA)]", "[(O, FO), (A, FA)]").replace(
    "[(A, FA), (B, -FB)]", "[(A, FA), (B, FB)]")

#: F_A as the force of link 2 on link 1 (the opposite of the statement's convention).
REVERSED_A = NE2.replace("[(O, FO), (A, -FA)]", "[(O, FO), (A, FA)]").replace(
    "[(A, FA), (B, -FB)]", "[(A, -FA), (B, -FB)]")


#: The closure solved explicitly, A cos x + B sin x = C by x = atan2(B, A) ∓ arccos(C/√(A² + B²))
#: (the worked solution's equations, with atan2 instead of its arctan + π): "-" is the open
#: assembly, "+" the crossed one. ``explicit`` puts φ(θ), ψ(θ) and their rates into an answer.
CLOSURE = """\
A1, B1 = 2 * a * b * sp.cos(th) - 2 * gl * b, 2 * a * b * sp.sin(th)
C1 = b**2 + a**2 + gl**2 - hc**2 - 2 * a * gl * sp.cos(th)
A2, B2 = 2 * a * hc - 2 * gl * hc * sp.cos(th), 2 * gl * hc * sp.sin(th)
C2 = b**2 - a**2 - gl**2 - hc**2 + 2 * a * gl * sp.cos(th)
psi_of = sp.atan2(B1, A1) {sign} sp.acos(C1 / sp.sqrt(A1**2 + B1**2))
phi_of = sp.atan2(B2, A2) {sign} sp.acos(C2 / sp.sqrt(A2**2 + B2**2))
closed = {{ph.diff(t, 2): phi_of.diff(t, 2), ps.diff(t, 2): psi_of.diff(t, 2),
          ph.diff(t): phi_of.diff(t), ps.diff(t): psi_of.diff(t)}}


def explicit(e):
    return e.subs(closed).subs({{ph: phi_of, ps: psi_of}})
"""
OPEN, CROSSED = CLOSURE.format(sign="-"), CLOSURE.format(sign="+")

#: Uniform slender rods, I_i = m_i L_i²/12, substituted for the inertias.
RODS = "I1, I2, I3 = m1 * a**2 / 12, m2 * hc**2 / 12, m3 * b**2 / 12\n"

#: Exercise 1 in the student's own symbols: sp.symbols without assumptions, the "in code"
#: spellings f1x ... of the notation table, dynamicsymbols from sympy.physics.mechanics.
OWN_SYMBOLS = """\
import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

t = sp.symbols("t")
x1, y1, th, x2, y2 = dynamicsymbols("x1 y1 theta x2 y2")
m1, m2, h, g = sp.symbols("m1 m2 h g")
f1x, f1y, f2x, f2y = sp.symbols("f1x f1y f2x f2y")
s, c = sp.sin(th), sp.cos(th)
"""


def code(*pieces: str) -> str:
    return "".join(pieces)


W = "wrong"
OK = "correct"
U = "undecided"

CORPUS = [
    # ------------------------------------------------------------------ 1a correct
    Case("1a", "reference form: three Eq, as derived", A1, OK, 10),
    Case("1a", "own symbols: sp.symbols without real=True, f1x as in the notation table, "
         "dynamicsymbols", OWN_SYMBOLS + LAGRANGE_1 + """\
answer_1a = [sp.Eq(L.diff(q.diff(t)).diff(t) - L.diff(q), Qi) for q, Qi in zip((x1, y1, th), Q)]
""", OK, 10),
    Case("1a", "Greek names: Function('θ')(t), Symbol('m_1')", A1 + """\
answer_1a = [e.subs({th: sp.Function("θ")(t), m1: sp.Symbol("m_1")}) for e in answer_1a]
""", OK, 10),
    Case("1a", "a list of an Eq between 2×1 matrices and a scalar Eq", A1 + """\
answer_1a = [sp.Eq(sp.Matrix([answer_1a[0].lhs, answer_1a[1].lhs]),
                   sp.Matrix([answer_1a[0].rhs, answer_1a[1].rhs])), answer_1a[2]]
""", OK, 10),
    Case("1a", "expressions (= 0), reordered, sides swapped", A1 + """\
answer_1a = [answer_1a[2].lhs - answer_1a[2].rhs, sp.Eq(answer_1a[0].rhs, answer_1a[0].lhs),
             answer_1a[1].rhs - answer_1a[1].lhs]
""", OK, 10),
    Case("1a", "scaled by constants and by state-dependent factors, as a tuple", A1 + """\
e = [eq.lhs - eq.rhs for eq in answer_1a]
answer_1a = (-3 * e[0], (1 + x1**2 + th.diff(t)**2) * e[1], e[2] / (m2 * h**2))
""", OK, 10),
    Case("1a", "matrix form M q̈ + c + g = Q, one Eq between matrices", EX1 + """\
qdd = sp.Matrix([x1.diff(t, 2), y1.diff(t, 2), th.diff(t, 2)])
M = sp.Matrix([[m1 + m2, 0, -m2 * h * s], [0, m1 + m2, m2 * h * c],
               [-m2 * h * s, m2 * h * c, m2 * h**2]])
cg = sp.Matrix([-m2 * h * c * th.diff(t)**2, -m2 * h * s * th.diff(t)**2 + (m1 + m2) * g,
                m2 * g * h * c])
Q = sp.Matrix([f1x + f2x, f1y + f2y, h * (f2y * c - f2x * s)])
answer_1a = sp.Eq(M * qdd + cg, Q)
""", OK, 10),
    Case("1a", "a 3×1 Matrix of residuals", A1 + """\
answer_1a = sp.Matrix([eq.lhs - eq.rhs for eq in answer_1a])
""", OK, 10),
    Case("1a", "trig-rewritten: sin² + cos² = 1 inserted, sin θ as tan θ cos θ", A1 + """\
e = [eq.lhs - eq.rhs for eq in answer_1a]
answer_1a = [e[0].subs(s, sp.tan(th) * c), e[1] * (s**2 + c**2),
             sp.expand(e[2]).subs(c, sp.sin(th + sp.pi / 2))]
""", OK, 10),
    Case("1a", "derived by sympy from the Lagrangian", EX1 + LAGRANGE_1 + """\
answer_1a = [sp.Eq(L.diff(q.diff(t)).diff(t) - L.diff(q), Qi) for q, Qi in zip((x1, y1, th), Q)]
""", OK, 10),
    Case("1a", "solved for the accelerations", A1 + """\
qdd = [x1.diff(t, 2), y1.diff(t, 2), th.diff(t, 2)]
solution = sp.solve(answer_1a, qdd, dict=True)[0]
answer_1a = [sp.Eq(q, sp.factor(solution[q])) for q in qdd]
""", OK, 10),
    Case("1a", "an invertible combination: the θ equation about particle 2", A1 + """\
e = [eq.lhs - eq.rhs for eq in answer_1a]
answer_1a = [e[0], e[1], e[2] + h * s * e[0] - h * c * e[1]]
""", OK, 10),
    Case("1a", "cos θ, sin θ written with q2 = q1 + h (cos θ, sin θ) (x2, y2 as shorthand)",
         A1 + """\
e = [eq.lhs - eq.rhs for eq in answer_1a]
answer_1a = [x.subs({c: (x2 - x1) / h, s: (y2 - y1) / h}) for x in e]
""", OK, 10),
    Case("1a", "with q̈2 as shorthand for the map's second derivative", A1 + """\
answer_1a[:2] = [m1 * x1.diff(t, 2) + m2 * x2.diff(t, 2) - f1x - f2x,
                 m1 * y1.diff(t, 2) + m2 * y2.diff(t, 2) + (m1 + m2) * g - f1y - f2y]
""", OK, 10, says='q̈2 by the second derivative'),
    Case("1a", "Cartesian in disguise: no θ̈ at all", EX1 + """\
answer_1a = [
    m1 * x1.diff(t, 2) + m2 * x2.diff(t, 2) - f1x - f2x,
    m1 * y1.diff(t, 2) + m2 * y2.diff(t, 2) + (m1 + m2) * g - f1y - f2y,
    h * (c * (m2 * y2.diff(t, 2) + m2 * g - f2y) - s * (m2 * x2.diff(t, 2) - f2x)),
]
""", W, 0, says="does not contain θ̈"),
    # ------------------------------------------------------------------ 1a wrong
    Case("1a", "the worked solution's y1 equation (θ̈ and θ̇² swapped)", A1 + """\
answer_1a[1] = sp.Eq((m1 + m2) * y1.diff(t, 2) + m2 * h * (-s * th.diff(t, 2)
                     + c * th.diff(t)**2) + (m1 + m2) * g, f1y + f2y)
""", W, 0, ("1a.swapped_y_terms",)),
    Case("1a", "the worked solution's d/dt ∂L/∂θ̇ in the θ equation", EX1 + LAGRANGE_1 + """\
xd, yd, wd = x1.diff(t), y1.diff(t), th.diff(t)
xdd, ydd, wdd = x1.diff(t, 2), y1.diff(t, 2), th.diff(t, 2)
garbled = m2 * h * (-s * ydd + c * xdd - c * wd * xd - s * xdd + h * wdd)
answer_1a = [sp.Eq(L.diff(xd).diff(t) - L.diff(x1), Q[0]),
             sp.Eq(L.diff(yd).diff(t) - L.diff(y1), Q[1]),
             sp.Eq(garbled - L.diff(th), Q[2])]
""", W, 0, ("1a.theta_momentum_rate",)),
    Case("1a", "gravity left out", A1.replace("+ (m1 + m2) * g", "").replace(
        "+ m2 * g * h * c", ""), W, 0, ("1a.gravity_missing",)),
    Case("1a", "gravity along +y", A1.replace("+ (m1 + m2) * g", "- (m1 + m2) * g").replace(
        "+ m2 * g * h * c", "- m2 * g * h * c"), W, 0, ("1a.gravity_sign",)),
    Case("1a", "f2's moment missing from the θ equation", A1.replace(
        "h * (f2y * c - f2x * s)", "0"), W, 0, says='differ from the reference'),
    Case("1a", "constant ½ rounded to 0.49999: nearly right", A1 + """\
answer_1a[2] = sp.Eq(answer_1a[2].lhs + 0.00002 * m2 * g * h * c, answer_1a[2].rhs)
""", U, 0, says='A human will look at it'),
    Case("1a", "cos θ as √(1 − sin² θ): right only where cos θ > 0", A1 + """\
answer_1a = [(eq.lhs - eq.rhs).subs(c, sp.sqrt(1 - s**2)) for eq in answer_1a]
""", W, 0, says='at 14 of 36 test points'),
    Case("1a", "every equation multiplied by cos θ: loses rank at θ = ±π/2", A1 + """\
answer_1a = [c * (eq.lhs - eq.rhs) for eq in answer_1a]
""", W, 0, says="At θ = π/2 your equations do not determine ẍ1, ÿ1, θ̈ (multiplied by cos θ?)"),
    Case("1a", "the θ equation multiplied by sin θ: loses rank at θ = 0, π", A1 + """\
answer_1a[2] = s * (answer_1a[2].lhs - answer_1a[2].rhs)
""", W, 0, says="At θ = 0 your equations do not determine ÿ1, θ̈ (multiplied by sin θ?)"),
    Case("1a", "divided by cos θ, sin θ as tan θ: unbounded at θ = ±π/2", A1 + """\
answer_1a = [sp.expand((eq.lhs - eq.rhs) / c).subs(s / c, sp.tan(th)) for eq in answer_1a]
""", W, 0, says="is unbounded (divided by cos θ?)"),
    Case("1a", "a force symbol misspelt F1x", A1 + """\
answer_1a = [e.subs(f1x, sp.Symbol("F1x")) for e in answer_1a]
""", W, 0, says="the symbol F1x — did you mean f_1x (lib.symbols.ex1.f1x)?"),
    # ------------------------------------------------------------------ 1a malformed
    Case("1a", "None (not answered)", "answer_1a = None\n", W, 0, says='nothing was assigned'),
    Case("1a", "a Python string", 'answer_1a = "m1*x1dd + m2*x2dd = f1x + f2x"\n', W, 0,
         says='a Python string'),
    Case("1a", "a number", "answer_1a = 42\n", W, 0, says='the number 42'),
    Case("1a", "a dict", A1 + 'answer_1a = {"x1": answer_1a[0]}\n', W, 0,
         says="a dict with keys ['x1']"),
    Case("1a", "a set", A1 + "answer_1a = set(answer_1a)\n", W, 0, says='a set'),
    Case("1a", "two equations only", A1 + "answer_1a = answer_1a[:2]\n", W, 0,
         says='has 2 equations; expected three'),
    Case("1a", "a 3×3 matrix", A1 + "answer_1a = sp.eye(3) * answer_1a[0].lhs\n", W, 0,
         says='3×3 Matrix'),
    Case("1a", "plain symbols instead of the functions of time", """\
import sympy as sp
x1dd, y1dd, thdd, m1, m2, g = sp.symbols("x1dd y1dd thdd m1 m2 g")
answer_1a = [(m1 + m2) * x1dd, (m1 + m2) * (y1dd + g), thdd]
""", W, 0, says='the symbol x1dd'),
    Case("1a", "a coordinate of its own: Symbol x1 and Function q(t)", A1 + """\
answer_1a[0] = answer_1a[0].lhs - sp.Symbol("x1") - sp.Function("q")(t)
""", W, 0, says='use ex1.x1'),
    Case("1a", "symbols of exercise 2", A1 + """\
from lib.symbols import fourbar
answer_1a[1] = answer_1a[1].lhs - fourbar.G * fourbar.m3
""", W, 0, says='the symbol G'),
    Case("1a", "not linear in the accelerations", A1 + """\
answer_1a[0] = answer_1a[0].lhs ** 2 - answer_1a[0].rhs ** 2
""", W, 0, says='not linear in ẍ1'),
    Case("1a", "λ in Approach 1", A1 + "answer_1a[0] = answer_1a[0].lhs - lam * x1\n", W, 0,
         says='contains λ'),
    Case("1a", "a third derivative", A1 + "answer_1a[0] = answer_1a[0].lhs + x1.diff(t, 3)\n",
         W, 0, says='differentiated 3 times'),
    Case("1a", "an equation sympy evaluates to False", A1 + "answer_1a[2] = sp.Eq(1, 2)\n", W, 0,
         says='contains False'),
    Case("1a", "an inequality", A1 + "answer_1a[2] = x1.diff(t, 2) < f1x\n", W, 0,
         says='only equations'),
    Case("1a", "nan and zoo in it", A1 + """\
answer_1a[0] = answer_1a[0].lhs + sp.zoo * x1
answer_1a[1] = answer_1a[1].lhs * sp.nan
""", W, 0, says='zoo'),
    Case("1a", "division by zero at the test points", A1 + """\
answer_1a[0] = (answer_1a[0].lhs - answer_1a[0].rhs) / (s**2 + c**2 - 1)
""", W, 0, says='nan or infinity'),
    Case("1a", "nested garbage", A1 + "answer_1a = [[[[[answer_1a]]]], 'x', None]\n", W, 0,
         says='nested too deeply'),
    Case("1a", "a string among the equations", A1 + "answer_1a[1] = 'y1 equation'\n", W, 0,
         says='a Python string'),
    Case("1a", "complex coefficients", A1 + "answer_1a[0] = answer_1a[0].lhs * sp.I + 1\n",
         W, 0, says='complex values'),
    Case("1a", "an equation without acceleration", A1 + "answer_1a.append(sp.Eq(x1, 1))\n", W, 0,
         says='Equation 4 of answer_1a contains no acceleration'),
    Case("1a", "dependent equations: the θ equation missing", A1 + """\
answer_1a[2] = 2 * (answer_1a[0].lhs - answer_1a[0].rhs)
""", W, 0, says='does not determine'),
    Case("1a", "a huge expression (too large to check)", A1 + """\
big = x1
for i in range(22):
    big = sp.Mul(big, big + i, evaluate=False)
answer_1a[1] = sp.Add(answer_1a[1].lhs - answer_1a[1].rhs, big, evaluate=False)
""", W, 0, says='too large to check'),
    # ------------------------------------------------------------------ 1b correct
    Case("1b", "four Cartesian Eq, the book's λ convention", B1, OK, 10,
         says="λ has the book's convention"),
    Case("1b", "derived by sympy, L̄ = T − V + λc", lagrange_2(SQUARED), OK, 10),
    Case("1b", "sympy.physics.mechanics.LagrangesMethod: its multiplier lam1(t)",
         OWN_SYMBOLS + """\
from sympy.physics.mechanics import LagrangesMethod, Point, ReferenceFrame

N = ReferenceFrame("N")
P1, P2 = Point("P1"), Point("P2")
P1.set_vel(N, x1.diff(t) * N.x + y1.diff(t) * N.y)
P2.set_vel(N, x2.diff(t) * N.x + y2.diff(t) * N.y)
T = (m1 * (x1.diff(t)**2 + y1.diff(t)**2) + m2 * (x2.diff(t)**2 + y2.diff(t)**2)) / 2
method = LagrangesMethod(T - m1 * g * y1 - m2 * g * y2, [x1, y1, x2, y2],
                         hol_coneqs=[(x1 - x2)**2 + (y1 - y2)**2 - h**2],
                         forcelist=[(P1, f1x * N.x + f1y * N.y), (P2, f2x * N.x + f2y * N.y)],
                         frame=N)
answer_1b = method.form_lagranges_equations()
""", OK, 10, says="opposite sign to the book's"),
    Case("1b", "λ as dynamicsymbols('lam'), the name in code", B1 + """\
from sympy.physics.mechanics import dynamicsymbols
answer_1b = [eq.subs(lam, dynamicsymbols("lam")) for eq in answer_1b]
""", OK, 10),
    Case("1b", "the opposite sign, L̄ = T − V − λc", lagrange_2(SQUARED, "-"), OK, 10,
         says="opposite sign to the book's"),
    Case("1b", "c = ½(|q1 − q2|² − h²)", lagrange_2(f"({SQUARED}) / 2"), OK, 10,
         says="λ is twice the book's"),
    Case("1b", "c = |q1 − q2| − h", lagrange_2("sp.sqrt((x1 - x2)**2 + (y1 - y2)**2) - h"),
         OK, 10, says="2h times the book's"),
    Case("1b", "with c̈ = 0 as a fifth equation", B1 + """\
cons = (x1 - x2)**2 + (y1 - y2)**2 - h**2
answer_1b.append(sp.Eq(cons.diff(t, 2), 0))
""", OK, 10),
    Case("1b", "with the constraint itself (c = 0) as a fifth", B1 + """\
answer_1b.append((x1 - x2)**2 + (y1 - y2)**2 - h**2)
""", OK, 10, says='c̈ = 0, was added'),
    Case("1b", "matrix form, Eq between 4×1 matrices", EX1 + """\
qdd = sp.Matrix([x1, y1, x2, y2]).diff(t, 2)
grad = sp.Matrix([2 * (x1 - x2), 2 * (y1 - y2), -2 * (x1 - x2), -2 * (y1 - y2)])
f = sp.Matrix([f1x, f1y - m1 * g, f2x, f2y - m2 * g])
answer_1b = sp.Eq(sp.diag(m1, m1, m2, m2) * qdd, f + lam * grad)
""", OK, 10),
    Case("1b", "rescaled equations: divided by the masses, one times −(1 + θ̇²)", B1 + """\
e = [eq.lhs - eq.rhs for eq in answer_1b]
answer_1b = [e[0] / m1, -(1 + x1.diff(t)**2) * e[1], e[2] / m2, 7 * e[3]]
""", OK, 10),
    Case("1b", "solved for the accelerations", B1 + """\
answer_1b = [sp.Eq(q.diff(t, 2), sp.solve(eq, q.diff(t, 2))[0])
             for q, eq in zip((x1, y1, x2, y2), answer_1b)]
""", OK, 10),
    Case("1b", "written with θ: q2 = q1 + h (cos θ, sin θ) put in", B1 + """\
answer_1b = [eq.subs({x2: x1 + h * c, y2: y1 + h * s}).doit() for eq in answer_1b]
""", OK, 10),
    Case("1b", "λ eliminated by its (right) closed form", B1 + """\
D = sp.Matrix([x1 - x2, y1 - y2])
Vr = D.diff(t)
closed = -(m1 * m2 * Vr.dot(Vr) + D.dot(m2 * ex1.f1 - m1 * ex1.f2)) / (2 * h**2 * (m1 + m2))
answer_1b = [eq.subs(lam, closed) for eq in answer_1b]
""", OK, 10, says='λ is eliminated'),
    Case("1b", "expressions, reordered and sign-flipped", B1 + """\
e = [eq.lhs - eq.rhs for eq in answer_1b]
answer_1b = [-e[3], e[1], -e[0], e[2]]
""", OK, 10),
    Case("1b", "θ-form with the trigonometry rewritten (cos θ = 1 − 2 sin²(θ/2))", B1 + """\
answer_1b = [(eq.lhs - eq.rhs).subs({x2: x1 + h * c, y2: y1 + h * s}).doit()
             .subs(c, 1 - 2 * sp.sin(th / 2)**2) for eq in answer_1b]
""", OK, 10),
    # ------------------------------------------------------------------ 1b wrong
    Case("1b", "the worked solution's λ substituted", B1 + """\
lam_ws = (-m1 * m2 * th.diff(t)**2 / (2 * (m1 + m2))
          + (c * (m1 * f2x - m2 * f1x) + s * (m1 * f2y - m2 * f1y)) / (2 * h * (m1 + m2)))
answer_1b = [eq.subs(lam, lam_ws) for eq in answer_1b]
""", W, 0, ("1b.lambda_sign",)),
    Case("1b", "the worked solution's λ as a fifth equation", B1 + """\
lam_ws = (-m1 * m2 * th.diff(t)**2 / (2 * (m1 + m2))
          + (c * (m1 * f2x - m2 * f1x) + s * (m1 * f2y - m2 * f1y)) / (2 * h * (m1 + m2)))
answer_1b.append(sp.Eq(lam, lam_ws))
""", W, 0, ("1b.lambda_sign",)),
    Case("1b", "the rod force on particle 2 with particle 1's sign", B1.replace(
        "f2x - 2 * lam * (x1 - x2)", "f2x + 2 * lam * (x1 - x2)").replace(
        "f2y - 2 * lam * (y1 - y2)", "f2y + 2 * lam * (y1 - y2)"), W, 0,
        ("1b.particle2_rod_sign",)),
    Case("1b", "gravity left out", B1.replace(" - m1 * g", "").replace(" - m2 * g", ""), W, 0,
         ("1b.gravity_missing",)),
    Case("1b", "every equation multiplied by sin θ (θ from the particles)", B1 + """\
answer_1b = [s * (eq.lhs - eq.rhs) for eq in answer_1b]
""", W, 0, says="(multiplied by sin θ?)"),
    Case("1b", "gravity along +y", B1.replace(" - m1 * g", " + m1 * g").replace(
        " - m2 * g", " + m2 * g"), W, 0, ("1b.gravity_sign",)),
    Case("1b", "λ differentiated", B1 + "answer_1b[0] = answer_1b[0].lhs - lam.diff(t)\n", W, 0,
         says='λ differentiated'),
    Case("1b", "a plain symbol for λ (it enters without derivatives: the same unknown)",
         B1 + """\
answer_1b = [eq.subs(lam, sp.Symbol("lambda")) for eq in answer_1b]
""", OK, 10, says="λ has the book's convention"),
    Case("1b", "Approach 1's three equations instead", A1 + "answer_1b = answer_1a\n", W, 0,
         says='the four Cartesian equations'),
    Case("1b", "a wrong constraint acceleration as the fifth equation", B1 + """\
answer_1b.append((x1 - x2) * (x1 - x2).diff(t, 2) + (y1 - y2) * (y1 - y2).diff(t, 2))
""", W, 0),
    Case("1b", "a contradictory fifth and sixth equation", B1 + """\
answer_1b += [sp.Eq(lam, 1), sp.Eq(lam, 2)]
""", W, 0, says='inconsistent'),
    Case("1b", "not linear in λ", B1 + "answer_1b[0] = answer_1b[0].lhs - lam**2\n", W, 0,
         says="not linear in λ"),
    Case("1b", "a 2×2 matrix", B1 + "answer_1b = sp.Matrix([[e.lhs for e in answer_1b[:2]], "
         "[e.rhs for e in answer_1b[:2]]])\n", W, 0, says="2×2 Matrix"),
    Case("1b", "None", "answer_1b = None\n", W, 0),
    # ------------------------------------------------------------------ 1c correct
    Case("1c", "force balance and moment about the origin", C1, OK, 10),
    Case("1c", "the moment balance about particle 2", C1 + """\
def about(p):
    return cross(q1 - p, ex1.f1 - m1 * g * ey) + cross(q2 - p, ex1.f2 - m2 * g * ey)


answer_1c[2] = sp.Eq(m1 * cross(q1 - q2, a1), about(q2))
""", OK, 10),
    Case("1c", "spatial form d/dt (M V) = F", SPATIAL + """\
answer_1c = sp.Eq((M * V).diff(t), F)
""", OK, 10),
    Case("1c", "spatial form M V̇ − ad_Vᵀ (M V) = F", SPATIAL + """\
answer_1c = list(M * V.diff(t) - ad.T * (M * V) - F)
""", OK, 10),
    Case("1c", "moment about the centre of mass", EX1 + """\
q1 = sp.Matrix([x1, y1])
q2 = q1 + h * sp.Matrix([c, s])
com = (m1 * q1 + m2 * q2) / (m1 + m2)
ey = sp.Matrix([0, 1])


def cross(p, f):
    return p[0] * f[1] - p[1] * f[0]


Ic = m1 * m2 * h**2 / (m1 + m2)
force = ex1.f1 + ex1.f2 - (m1 + m2) * g * ey
answer_1c = [(m1 + m2) * com.diff(t, 2)[0] - force[0],
             (m1 + m2) * com.diff(t, 2)[1] - force[1],
             Ic * th.diff(t, 2) - cross(q1 - com, ex1.f1) - cross(q2 - com, ex1.f2)]
""", OK, 10),
    Case("1c", "moment about particle 1 (Approach 1's θ equation), scaled", A1 + """\
answer_1c = [2 * (eq.lhs - eq.rhs) for eq in answer_1a]
""", OK, 10),
    Case("1c", "reordered, sign-flipped, with tan θ cos θ for sin θ", C1 + """\
e = [(eq.lhs - eq.rhs).subs(s, sp.tan(th) * c) for eq in answer_1c]
answer_1c = (e[2], -e[0], e[1])
""", OK, 10),
    # ------------------------------------------------------------------ 1c wrong
    Case("1c", "the worked solution's shortcut −ad_V (M V)", SPATIAL + """\
answer_1c = list(M * V.diff(t) - ad * (M * V) - F)
""", W, 0, ("1c.ad_not_transposed",)),
    Case("1c", "Ṁ V left out: M V̇ = F", SPATIAL + """\
answer_1c = list(M * V.diff(t) - F)
""", W, 0, ("1c.inertia_rate_missing",)),
    Case("1c", "gravity left out", C1.replace(" - (m1 + m2) * g * ey", "").replace(
        " - m1 * g * ey", "").replace(" - m2 * g * ey", ""), W, 0, ("1c.gravity_missing",)),
    Case("1c", "the moment of f2 missing", C1.replace(
        "cross(q2, ex1.f2 - m2 * g * ey)", "cross(q2, -m2 * g * ey)"), W, 0),
    Case("1c", "a rod force λ in it", C1 + "answer_1c[0] = answer_1c[0].lhs + lam\n", W, 0,
         says='no multiplier'),
    Case("1c", "the moment balance multiplied by cos θ", C1 + """\
answer_1c[2] = c * (answer_1c[2].lhs - answer_1c[2].rhs)
""", W, 0, says="At θ = π/2 your equations do not determine ẍ1, θ̈ (multiplied by cos θ?)"),
    Case("1c", "a 2×2 matrix", C1 + "answer_1c = sp.Matrix([[1, 0], [0, 1]]) * answer_1c[0].lhs\n",
         W, 0, says="2×2 Matrix"),
    Case("1c", "a Python string", 'answer_1c = "d/dt (M V) = F"\n', W, 0),
    # ------------------------------------------------------------------ 1d
    Case("1d", "both directions, T and (λ*, C)", A1 + B1 + T_BA + C_AB + """\
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": T,
             "a_implies_b": {"lam": lam_star, "C": C}}
""", OK, 15),
    Case("1d", "the opposite λ convention, 1b with c̈ = 0 as a fifth, scaled 1a", code(
        A1, lagrange_2(SQUARED, "-"), """\
cons = (x1 - x2)**2 + (y1 - y2)**2 - h**2
answer_1b.append(sp.Eq(cons.diff(t, 2), 0))
answer_1a = [2 * (eq.lhs - eq.rhs) for eq in answer_1a]
T = 2 * sp.Matrix([[1, 0, 1, 0, 0], [0, 1, 0, 1, 0], [0, 0, -h * s, h * c, 0]])
lam_star = (c * (m1 * x1.diff(t, 2) - f1x) + s * (m1 * y1.diff(t, 2) + m1 * g - f1y)) / (2 * h)
C = sp.Matrix([[s**2, -s * c, s / h], [-s * c, c**2, -c / h],
               [c**2, s * c, -s / h], [s * c, s**2, c / h], [0, 0, 0]]) / 2
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": T,
             "a_implies_b": {"lam": lam_star, "C": C}}
"""), OK, 15),
    Case("1d", "answer_1b written with θ (q2 on the coordinate map)", A1 + B1 + T_BA + C_AB + """\
answer_1b = [eq.subs({x2: x1 + h * c, y2: y1 + h * s}).doit() for eq in answer_1b]
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": T,
             "a_implies_b": {"lam": lam_star, "C": C}}
""", OK, 15),
    Case("1d", "T as nested lists", A1 + B1 + C_AB + """\
answer_1d = {"a": answer_1a, "b": answer_1b,
             "b_implies_a": [[1, 0, 1, 0], [0, 1, 0, 1], [0, 0, -h * s, h * c]],
             "a_implies_b": {"lam": lam_star, "C": C}}
""", OK, 15),
    Case("1d", "the converse missing", A1 + B1 + T_BA + """\
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": T}
""", W, 7.5, says='is missing'),
    Case("1d", "T without the factor h in its last row", A1 + B1 + T_BA + C_AB + """\
T[2, 2], T[2, 3] = -s, c
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": T,
             "a_implies_b": {"lam": lam_star, "C": C}}
""", W, 7.5, says='row 3 fails'),
    Case("1d", "the worked solution's λ as λ*", A1 + B1 + T_BA + C_AB + """\
lam_ws = (-m1 * m2 * th.diff(t)**2 / (2 * (m1 + m2))
          + (c * (m1 * f2x - m2 * f1x) + s * (m1 * f2y - m2 * f1y)) / (2 * h * (m1 + m2)))
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": T,
             "a_implies_b": {"lam": lam_ws, "C": C}}
""", W, 7.5),
    Case("1d", "identities hold, but (a) and (b) both without gravity", code(
        A1.replace("+ (m1 + m2) * g", "").replace("+ m2 * g * h * c", ""),
        B1.replace(" - m1 * g", "").replace(" - m2 * g", ""), T_BA, """\
lam_star = -(c * (m1 * x1.diff(t, 2) - f1x) + s * (m1 * y1.diff(t, 2) - f1y)) / (2 * h)
C = sp.Matrix([[s**2, -s * c, s / h], [-s * c, c**2, -c / h],
               [c**2, s * c, -s / h], [s * c, s**2, c / h]])
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": T,
             "a_implies_b": {"lam": lam_star, "C": C}}
"""), W, 0, says='Fix 1a first'),
    Case("1d", "a trivial T = 0 and C = 0", A1 + B1 + """\
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": sp.zeros(3, 4),
             "a_implies_b": {"lam": 0, "C": sp.zeros(4, 3)}}
""", W, 0),
    Case("1d", "T of the wrong shape, C with a string", A1 + B1 + """\
answer_1d = {"a": answer_1a, "b": answer_1b, "b_implies_a": sp.eye(3),
             "a_implies_b": {"lam": 0, "C": [["s**2", 0, 0]] * 4}}
""", W, 0, says='3×3; expected 3×4'),
    Case("1d", "not a dict", A1 + "answer_1d = answer_1a\n", W, 0),
    Case("1d", "answer_1b missing from the dict", A1 + T_BA + """\
answer_1d = {"a": answer_1a, "b_implies_a": T}
""", W, 0, says="has no key 'b'"),
    # ------------------------------------------------------------------ 1e
    Case("1e", "both directions, M and W", A1 + C1 + M_CA + """\
answer_1e = {"a": answer_1a, "c": answer_1c, "c_implies_a": M, "a_implies_c": W}
""", OK, 15),
    Case("1e", "(c) about particle 1: M = W = identity", A1 + """\
answer_1c = [eq.lhs - eq.rhs for eq in answer_1a]
answer_1e = {"a": answer_1a, "c": answer_1c, "c_implies_a": sp.eye(3), "a_implies_c": sp.eye(3)}
""", OK, 15),
    Case("1e", "(c) in the spatial form d/dt (M V) = F", code(A1, SPATIAL.replace(
        "M = inertia", "Ms = inertia"), """\
answer_1c = sp.Eq((Ms * V).diff(t), F)
answer_1e = {"a": answer_1a, "c": answer_1c,
             "c_implies_a": sp.Matrix([[1, 0, 0], [0, 1, 0], [y1, -x1, 1]]),
             "a_implies_c": sp.Matrix([[1, 0, 0], [0, 1, 0], [-y1, x1, 1]])}
"""), OK, 15),
    Case("1e", "W = Mᵀ instead of M⁻¹", A1 + C1 + M_CA + """\
answer_1e = {"a": answer_1a, "c": answer_1c, "c_implies_a": M, "a_implies_c": M.T}
""", W, 7.5, says='the identity does not hold'),
    Case("1e", "identities hold, but (a) and (c) both without gravity", code(
        A1.replace("+ (m1 + m2) * g", "").replace("+ m2 * g * h * c", ""),
        C1.replace(" - (m1 + m2) * g * ey", "").replace(" - m1 * g * ey", "").replace(
            " - m2 * g * ey", ""), M_CA, """\
answer_1e = {"a": answer_1a, "c": answer_1c, "c_implies_a": M, "a_implies_c": W}
"""), W, 0, says='Fix 1a first'),
    Case("1e", "a dict without W", A1 + C1 + M_CA + """\
answer_1e = {"a": answer_1a, "c": answer_1c, "c_implies_a": M}
""", W, 7.5, says="is missing"),
    Case("1e", "None", "answer_1e = None\n", W, 0),
    # ------------------------------------------------------------------ 2a correct
    Case("2a", "Lagrange's equations of (θ, φ, ψ) along the closure", A2, OK, 20),
    Case("2a", "explicit closure φ(θ), ψ(θ) by atan2 − arccos: the open assembly",
         A2 + OPEN + "answer_2a = explicit(answer_2a)\n", OK, 20,
         says="right for the open assembly (at all 23 of its test points); the fingerprints "
              "test both assemblies"),
    Case("2a", "uniform slender rods, I_i = m_i L_i²/12 substituted", code(
        EX2, RODS, ENERGIES, REDUCED.format(dpsi=RIGHT_RATIO), "answer_2a = sp.Eq(tau, torque)\n"),
        OK, 20, says="Uniform slender rods"),
    Case("2a", "a plain Symbol('tau') (τ enters without derivatives)", A2 + """\
answer_2a = answer_2a.subs(tau, sp.Symbol("tau"))
""", OK, 20),
    Case("2a", "the reduced Lagrangian ½ M(θ) θ̇² − V(θ)", code(
        EX2, ENERGIES, REDUCED.format(dpsi=RIGHT_RATIO), "answer_2a = sp.Eq(tau, torque)\n"),
        OK, 20),
    Case("2a", "power balance τ θ̇ = d(T + V)/dt", EX2 + ENERGIES + """\
answer_2a = sp.Eq(tau * th.diff(t), (T + V).diff(t))
""", OK, 20),
    Case("2a", "solved for θ̈ (forward dynamics)", code(
        EX2, ENERGIES, REDUCED.format(dpsi=RIGHT_RATIO), """\
rest = torque.subs(thdd, 0)
answer_2a = sp.Eq(thdd, (tau - rest) / M)
"""), OK, 20),
    Case("2a", "ratios as φ̇/θ̇ and ψ̇/θ̇, scaled by −2", EX2 + ENERGIES + """\
ratios = [1, ph.diff(t) / th.diff(t), ps.diff(t) / th.diff(t)]
lagrange = [L.diff(q.diff(t)).diff(t) - L.diff(q) for q in (th, ph, ps)]
answer_2a = -2 * (sum(r * E for r, E in zip(ratios, lagrange)) - tau)
""", OK, 20),
    Case("2a", "trigonometry expanded by the addition theorems", A2 + """\
answer_2a = sp.expand_trig(answer_2a.lhs - answer_2a.rhs)
""", OK, 20),
    Case("2a", "point masses (no I_i), the worked solution's model", code(
        EX2, POINT_MASS, ENERGIES, REDUCED.format(dpsi=RIGHT_RATIO),
        "answer_2a = sp.Eq(tau, torque)\n"), OK, 20, says='Point-mass links'),
    # ------------------------------------------------------------------ 2a wrong
    Case("2a", "the rocker's potential m3 G b/(2 sin ψ)", code(
        EX2, ENERGIES, SEED_V, REDUCED.format(dpsi=RIGHT_RATIO),
        "answer_2a = sp.Eq(tau, torque)\n"), W, 0, ("2a.rocker_potential",)),
    Case("2a", "the rocker's potential, point masses", code(
        EX2, POINT_MASS, ENERGIES, SEED_V, REDUCED.format(dpsi=RIGHT_RATIO),
        "answer_2a = sp.Eq(tau, torque)\n"), W, 0, ("2a.rocker_potential",)),
    Case("2a", "the rocker's potential, uniform rods", code(
        EX2, RODS, ENERGIES, SEED_V, REDUCED.format(dpsi=RIGHT_RATIO),
        "answer_2a = sp.Eq(tau, torque)\n"), W, 0, ("2a.rocker_potential",)),
    Case("2a", "explicit closure with + arccos: the crossed assembly", A2 + CROSSED
         + "answer_2a = explicit(answer_2a)\n", W, 0, ("2a.other_branch",),
         says="right for the crossed assembly"),
    Case("2a", "multiplied by cos θ: τ undetermined at θ = ±π/2", A2 + """\
answer_2a = sp.cos(th) * (answer_2a.lhs - answer_2a.rhs)
""", W, 0, says="τ's coefficient in answer_2a is zero at 4 of 42 test points (at θ = π/2 "
                "(multiplied by cos θ?))"),
    Case("2a", "point masses with τ doubled: neither model", code(
        EX2, POINT_MASS, ENERGIES, REDUCED.format(dpsi=RIGHT_RATIO),
        "answer_2a = sp.Eq(2 * tau, torque)\n"), W, 0, says="it matches neither"),
    Case("2a", "M = T/θ̇²", code(EX2, ENERGIES, REDUCED.format(dpsi=RIGHT_RATIO).replace(
        "2 * reduced", "reduced"), "answer_2a = sp.Eq(tau, torque)\n"), W, 0,
        ("2a.half_inertia",)),
    Case("2a", "partial derivatives in θ (φ, ψ held fixed)", code(
        EX2, ENERGIES, REDUCED.format(dpsi=RIGHT_RATIO), """\
answer_2a = sp.Eq(tau, M * thdd + M.diff(th) * thd**2 / 2 + V.diff(th))
"""), W, 0, ("2a.chain_rule",)),
    Case("2a", "the worked solution's D1 = a sin θ / (b sin(θ + φ − ψ))", code(
        EX2, ENERGIES, REDUCED.format(dpsi=SEED_RATIO), "answer_2a = sp.Eq(tau, torque)\n"),
        W, 0, ("2a.velocity_ratio",)),
    Case("2a", "the worked solution's printed FullSimplify[τ]", PRINTED, W, 0,
         ("2a.printed_torque",)),
    Case("2a", "gravity left out", code(EX2, ENERGIES.replace("V = G *", "V = 0 *"),
                                        A2.replace(EX2 + ENERGIES, "")), W, 0,
         ("2a.gravity_missing",)),
    Case("2a", "τ with a factor 2 on it", A2 + "answer_2a = sp.Eq(answer_2a.lhs, 2 * tau)\n", W, 0,
         says="differs from the reference"),
    Case("2a", "three equations with multipliers", EX2 + ENERGIES + """\
lam1, lam2 = sp.symbols("lambda1 lambda2")
answer_2a = [L.diff(q.diff(t)).diff(t) - L.diff(q) - lam1 for q in (th, ph, ps)]
""", W, 0, says='has 3 equations'),
    Case("2a", "τ missing", EX2 + ENERGIES
         + "answer_2a = L.diff(th.diff(t)).diff(t) - L.diff(th)\n", W, 0,
         says='does not contain τ'),
    Case("2a", "τ squared", A2 + "answer_2a = answer_2a.lhs - tau**2\n", W, 0,
         says='not linear in τ'),
    Case("2a", "τ multiplied by something that vanishes", A2 + """\
answer_2a = (answer_2a.lhs - answer_2a.rhs) * (sp.sin(th)**2 + sp.cos(th)**2 - 1)
""", W, 0, says="τ's coefficient"),
    Case("2a", "a pin force in it", A2 + "answer_2a = answer_2a.lhs - tau - fourbar.F_Ox\n", W, 0,
         says='pin forces F_Ox'),
    Case("2a", "zoo in it", A2 + "answer_2a = answer_2a.lhs - tau + sp.zoo * th\n", W, 0,
         says="zoo"),
    Case("2a", "a dict", A2 + 'answer_2a = {"tau": answer_2a}\n', W, 0),
    Case("2a", "a Python string", 'answer_2a = "tau = M*thdd + M\'/2*thd**2 + V\'"\n', W, 0),
    # ------------------------------------------------------------------ 2b correct
    Case("2b", "the nine Newton–Euler equations", B2, OK, 20),
    Case("2b", "the nine equations with the explicit closure of the open assembly",
         B2 + OPEN + "answer_2b = [explicit(e) for e in equations]\n", OK, 20,
         says="τ right for the open assembly (+8)"),
    Case("2b", "mapping form with an extra key: ignored, with a note", B2 + SOLVED_2B + """\
answer_2b["comment"] = "solved with LUsolve"
""", OK, 20, says="Ignored keys, which name no quantity of 2b: comment"),
    Case("2b", "mapping form: keys spelt τ, FO, f_a, Symbol F_C, and F_B as two components",
         B2 + SOLVED_2B + """\
answer_2b = {"τ": x[0], "FO": (x[1], x[2]), "f_a": (x[3], x[4]), "F_Bx": x[5], "F_By": x[6],
             sp.Symbol("F_C"): [x[7], x[8]]}
""", OK, 20),
    Case("2b", "mapping form: a numpy pair and a column [[Fx], [Fy]]", B2 + SOLVED_2B + """\
import numpy as np
answer_2b["F_O"] = np.array([x[1], x[2]])
answer_2b["F_A"] = [[x[3]], [x[4]]]
""", OK, 20),
    Case("2b", "uniform slender rods substituted", EX2 + RODS + NE2 + "answer_2b = equations\n",
         OK, 20, says="Uniform slender rods"),
    Case("2b", "solved: the mapping form (tuple, Matrix and list pairs)", B2 + SOLVED_2B, OK, 20),
    Case("2b", "equations reordered, scaled, as expressions", B2 + """\
e = [eq.lhs - eq.rhs for eq in equations]
factors, order = (1, -2, 3, 0.5, -1, 4, 2, -3, 1), (8, 0, 4, 2, 6, 1, 3, 7, 5)
answer_2b = [k * e[i] for k, i in zip(factors, order)]
""", OK, 20),
    Case("2b", "matrix form A x = b, one Eq between matrices, trigonometry expanded", B2 + """\
unknowns = sp.Matrix([tau, *FO, *FA, *FB, *FC])
A_, rhs_ = sp.linear_eq_to_matrix([e.lhs - e.rhs for e in equations], list(unknowns))
answer_2b = sp.Eq(A_.applyfunc(sp.expand_trig) * unknowns, rhs_.applyfunc(sp.expand_trig))
""", OK, 20),
    Case("2b", "point masses (I_i = 0)", EX2 + POINT_MASS + NE2 + "answer_2b = equations\n", OK,
         20),
    # ------------------------------------------------------------------ 2b wrong
    Case("2b", "the same pin force with the same sign on both links", EX2 + SAME_SIGN
         + "answer_2b = equations\n", W, 0, ("2b.same_sign_pins",)),
    Case("2b", "F_A as the force of link 2 on link 1", EX2 + REVERSED_A
         + "answer_2b = equations\n", W, 17, ("2b.pin_sign",),
         says='F_A is the force of link 1 on link 2'),
    Case("2b", "the rocker about O, its weight with the wrong sign in the force balance",
         EX2 + NE2 + """\
acc3 = c3.diff(t, 2)
rocker = [sp.Eq(m3 * acc3[0], FB[0] + FC[0]), sp.Eq(m3 * acc3[1], FB[1] + FC[1] + m3 * G),
          sp.Eq(I3 * w3.diff(t) + m3 * cross(c3, acc3),
                cross(B, FB) + cross(C, FC) + cross(c3, sp.Matrix([0, -m3 * G])))]
answer_2b = equations[:6] + rocker
""", W, 0, ("2b.rocker_gravity_sign",)),
    Case("2b", "mapping form without F_C", B2 + SOLVED_2B + 'del answer_2b["F_C"]\n', W, 17,
         says="no 'F_C'"),
    Case("2b", "mapping form: F_B with three components, F_O a string", B2 + SOLVED_2B + """\
answer_2b["F_B"] = (x[5], x[6], 0)
answer_2b["F_O"] = "F_O"
""", W, 14, says='a tuple of 3'),
    Case("2b", "mapping form that still contains unknowns", B2 + SOLVED_2B + """\
answer_2b["tau"] = x[0] + fourbar.F_Cx
""", W, 12, says='still contains the unknowns F_Cx'),
    Case("2b", "the rocker's equations missing (six equations)", B2
         + "answer_2b = equations[:6]\n", W, 0, says='do not appear'),
    Case("2b", "not linear in the pin forces", B2 + """\
answer_2b = [equations[0].lhs - equations[0].rhs * fourbar.F_Ox] + equations[1:]
""", W, 0, says='not linear in F_Ox'),
    Case("2b", "mapping form with nan in F_O", B2 + SOLVED_2B + """\
answer_2b["F_O"] = (sp.nan, x[2])
""", W, 17, says="nan"),
    Case("2b", "the nine equations with the explicit closure of the crossed assembly",
         B2 + CROSSED + "answer_2b = [explicit(e) for e in equations]\n", W, 0,
         ("2b.other_branch",), says="right for the crossed assembly"),
    Case("2b", "the rocker's equations multiplied by sin θ", B2 + """\
answer_2b = equations[:6] + [sp.sin(th) * (e.lhs - e.rhs) for e in equations[6:]]
""", W, 0, says="(multiplied by sin θ?)"),
    Case("2b", "a pin-force symbol misspelt F_ox", B2 + """\
answer_2b = [e.subs(fourbar.F_Ox, sp.Symbol("F_ox")) for e in equations]
""", W, 0, says="the symbol F_ox — did you mean F_Ox (lib.symbols.fourbar.F_Ox)?"),
    Case("2b", "None", "answer_2b = None\n", W, 0),
    Case("2b", "a number", "answer_2b = 3.14\n", W, 0),
]

#: The corpus by label, "part: name".
CASES = {f"{c.part}: {c.name}": c for c in CORPUS}


def answer_of(case: Case | str, part: str | None = None):
    """The answer variable a case's code defines (``answer_<part>``, the case's own part by
    default); ``case`` is a :class:`Case` or its label in :data:`CASES`."""
    case = CASES[case] if isinstance(case, str) else case
    namespace = {}
    exec(case.code, namespace)  # the corpus is our own code, as a student would type it
    return namespace[f"answer_{part or case.part}"]
