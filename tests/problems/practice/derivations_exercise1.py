"""Students' derivations of exercise 1's new practice problems, written as a student would
(sympy, the problem's symbols from lib.grading.practice): the answers the judging tests grade."""

import sympy as sp

from lib.grading.practice import symbols, t
from tests.problems.practice.derivations import euler_lagrange


def elastic_pendulum(natural=True, transverse=True):
    r, theta, m, k, r0, g = symbols("elastic_pendulum_polar")
    rd, thd = r.diff(t), theta.diff(t)
    T = m * (rd**2 + (r if transverse else r0)**2 * thd**2) / 2
    V = k * (r - (r0 if natural else 0))**2 / 2 - m * g * r * sp.cos(theta)
    return euler_lagrange(T - V, ((r, 0), (theta, 0)))


HALF = sp.Rational(1, 2)


def rod_pin(arm=HALF, gravity=1):
    theta, m, l, g, *_ = symbols("rod_pin_force")
    c = arm * l * sp.Matrix([sp.sin(theta), -sp.cos(theta)])
    return m * (c.diff(t, 2) + sp.Matrix([0, gravity * g]))


def pendulum_lam(centripetal=True):
    """Radial projection of m q̈ = 2λ q − m g e_y along the rod, q = l (sin θ, −cos θ)."""
    theta, m, l, g = symbols("pendulum_multiplier")
    lam = sp.Symbol("lam")
    q = l * sp.Matrix([sp.sin(theta), -sp.cos(theta)])
    acc = q.diff(t, 2) if centripetal else sp.zeros(2, 1)
    radial = (m * acc - 2 * lam * q + m * g * sp.Matrix([0, 1])).dot(q / l)
    return sp.solve(sp.simplify(radial), lam)[0]


def rod_weights():
    """The weights solved from 'the pin force and τ drop out and θ̈ matches'."""
    theta, m, l, g = symbols("rod_wrench_rows")
    Fx, Fy, tau, wx, wy, wm = sp.symbols("F_x F_y tau w_x w_y w_m")
    c = l / 2 * sp.Matrix([sp.sin(theta), -sp.cos(theta)])
    a = c.diff(t, 2)
    O_c = -c
    R = [m * a[0] - Fx, m * a[1] + m * g - Fy,
         m * l**2 / 12 * theta.diff(t, 2) - tau - (O_c[0] * Fy - O_c[1] * Fx)]
    E = m * l**2 / 3 * theta.diff(t, 2) + m * g * l / 2 * sp.sin(theta) - tau
    residual = sp.expand(wx * R[0] + wy * R[1] + wm * R[2] - E)
    conditions = [residual.coeff(v) for v in (Fx, Fy, tau)]
    found = sp.solve(conditions, [wx, wy, wm], dict=True)[0]
    assert sp.simplify(residual.subs(found)) == 0
    return {"w_x": found[wx], "w_y": found[wy], "w_m": found[wm]}


def double_pendulum_torques(reaction=True):
    """By Euler–Lagrange: τ2 = Q_θ2, τ1 = Q_θ1 + Q_θ2 (with the reaction −τ2 on rod 1)."""
    th1, th2, m1, m2, l1, l2, g, *_ = symbols("double_pendulum_torques")
    d1 = sp.Matrix([sp.sin(th1), -sp.cos(th1)])
    d2 = sp.Matrix([sp.sin(th2), -sp.cos(th2)])
    c1, c2 = l1 / 2 * d1, l1 * d1 + l2 / 2 * d2
    T = (m1 * c1.diff(t).dot(c1.diff(t)) + m2 * c2.diff(t).dot(c2.diff(t))
         + m1 * l1**2 / 12 * th1.diff(t)**2 + m2 * l2**2 / 12 * th2.diff(t)**2) / 2
    L = T - g * (m1 * c1[1] + m2 * c2[1])
    Q1, Q2 = (e.lhs for e in euler_lagrange(L, ((th1, 0), (th2, 0))))
    return {"tau1": Q1 + Q2 if reaction else Q1, "tau2": Q2}


def cart_frequency(cart_moves=True):
    M, m, l, g = symbols("cart_pendulum_frequency")
    w = sp.Symbol("w", positive=True)
    if not cart_moves:
        return sp.sqrt(g / l)
    # x = X e^{iwt}, θ = Θ e^{iwt}: the linearized equations' determinant vanishes
    A = sp.Matrix([[-(M + m) * w**2, -m * l * w**2], [-w**2, g - l * w**2]])
    return next(r for r in sp.solve(A.det(), w) if r != 0)


def cart_momentum(cart_in_bob=True):
    """The cart's and the bob's horizontal momenta, the bob's from its position's rate."""
    x, theta, M, m, l = symbols("cart_pendulum_momentum")
    xd = x.diff(t)
    x_bob = (x if cart_in_bob else 0) + l * sp.sin(theta)
    return M * xd + m * x_bob.diff(t)
