"""Students' derivations of the practice problems, written as a student would (sympy, the
problem's symbols from lib.grading.practice): the answers the judging tests grade."""

import sympy as sp

from lib.grading.practice import symbols, t


def euler_lagrange(L, forces):
    return [sp.Eq(L.diff(q.diff(t)).diff(t) - L.diff(q), Q) for q, Q in forces]


def cart_lagrange(sign=1, cart_in_bob=True):
    x, theta, M, m, l, g, F = symbols("cart_pendulum_lagrange")
    xd, thd = x.diff(t), theta.diff(t)
    vx = (xd if cart_in_bob else 0) + l * sp.cos(theta) * thd
    T = M * xd**2 / 2 + m * (vx**2 + (l * sp.sin(theta) * thd)**2) / 2
    V = -sign * m * g * l * sp.cos(theta)
    return euler_lagrange(T - V, ((x, F), (theta, 0)))


def cart_cartesian(scale=1, fixed_pivot=False, constraint=False, gravity=1):
    x, x_p, y_p, lam, M, m, l, g, F = symbols("cart_pendulum_cartesian")
    c = (x_p if fixed_pivot else x_p - x)**2 + y_p**2 - l**2
    T = M * x.diff(t)**2 / 2 + m * (x_p.diff(t)**2 + y_p.diff(t)**2) / 2
    eqs = euler_lagrange(T - gravity * m * g * y_p + scale * lam * c,
                         ((x, F), (x_p, 0), (y_p, 0)))
    return [*eqs, sp.Eq(c, 0)] if constraint else eqs


def cart_tension():
    x, x_p, y_p, lam, M, m, l, g, F = symbols("cart_pendulum_tension")
    c = (x_p - x)**2 + y_p**2 - l**2
    T = M * x.diff(t)**2 / 2 + m * (x_p.diff(t)**2 + y_p.diff(t)**2) / 2
    eqs = [e.lhs - e.rhs for e in euler_lagrange(T - m * g * y_p + lam * c,
                                                 ((x, F), (x_p, 0), (y_p, 0)))]
    acc = [q.diff(t, 2) for q in (x, x_p, y_p)]
    solution = sp.solve([*eqs, c.diff(t, 2)], [*acc, lam], dict=True)[0]
    return sp.simplify(-2 * l * solution[lam])


def double_pendulum(gravity=1):
    th1, th2, m1, m2, l1, l2, g, *_ = symbols("double_pendulum_pins")
    down1 = sp.Matrix([sp.sin(th1), -sp.cos(th1)])
    down2 = sp.Matrix([sp.sin(th2), -sp.cos(th2)])
    c1, c2 = l1 / 2 * down1, l1 * down1 + l2 / 2 * down2
    weight = sp.Matrix([0, gravity * g])
    F_A = m2 * (c2.diff(t, 2) + weight)
    F_O = F_A + m1 * (c1.diff(t, 2) + weight)
    return F_O, F_A


def slider_x(s):
    theta, a, b, sigma = s[0], s[1], s[2], s[3]
    return a * sp.cos(theta) + sigma * sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)


def slider_torque_equation(piston_sign=-1):
    theta, a, b, m1, m2, m3, g, sigma, P, tau = symbols("slider_crank_torque")
    A = sp.Matrix([a * sp.cos(theta), a * sp.sin(theta)])
    x = slider_x((theta, a, b, sigma))
    beta = sp.atan2(-A[1], x - A[0])
    c = (A + sp.Matrix([x, 0])) / 2
    w = theta.diff(t)
    T = (m1 * a**2 / 3 * w**2 + m2 * c.diff(t).dot(c.diff(t)) + m2 * b**2 / 12 *
         beta.diff(t)**2 + m3 * x.diff(t)**2) / 2
    L = T - g * (m1 * A[1] / 2 + m2 * c[1])
    return sp.Eq(L.diff(w).diff(t) - L.diff(theta), tau + piston_sign * P * x.diff(theta))


def slider_pins_equations():
    theta, a, b, m1, m2, m3, g, sigma, P, Fox, Foy, Fax, Fay, Fbx, Fby, N, _tau = \
        symbols("slider_crank_pins")
    A = sp.Matrix([a * sp.cos(theta), a * sp.sin(theta)])
    B = sp.Matrix([slider_x((theta, a, b, sigma)), 0])
    c1, c2 = A / 2, (A + B) / 2
    beta = sp.atan2(-A[1], B[0] - A[0])
    ey, ex = sp.Matrix([0, 1]), sp.Matrix([1, 0])
    FA, FB, FO = sp.Matrix([Fax, Fay]), sp.Matrix([Fbx, Fby]), sp.Matrix([Fox, Foy])

    def cross(p, f):
        return p[0] * f[1] - p[1] * f[0]

    return [*(FB + N * ey - P * ex - m3 * g * ey - m3 * B.diff(t, 2)),
            *(FA - FB - m2 * g * ey - m2 * c2.diff(t, 2)),
            cross(A - c2, FA) + cross(B - c2, -FB) - m2 * b**2 / 12 * beta.diff(t, 2),
            *(FO - FA - m1 * g * ey - m1 * c1.diff(t, 2))]
