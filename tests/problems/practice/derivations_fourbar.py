"""Students' derivations of the four-bar chapters' practice problems (sympy, the problems'
symbols from lib.grading.practice): the answers the judging tests grade."""

import sympy as sp

from lib.grading.practice import symbols, t


def piston(theta, a, b, sigma):
    return a * sp.cos(theta) + sigma * sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)


def slider_energies(key, spin=True):
    """T and V of the slider–crank (crank m1, rod m2, piston m3) in θ, from the positions."""
    s = {str(v.func) if v.args else str(v): v for v in symbols(key)}
    theta, a, b = s["theta"], s["a"], s["b"]
    A = sp.Matrix([a * sp.cos(theta), a * sp.sin(theta)])
    x = piston(theta, a, b, s["sigma"])
    c = (A + sp.Matrix([x, 0])) / 2
    beta = sp.atan2(-A[1], x - A[0])
    T = (s["m1"] * a**2 / 3 * theta.diff(t)**2 + s["m2"] * c.diff(t).dot(c.diff(t)) +
         int(spin) * s["m2"] * b**2 / 12 * beta.diff(t)**2 + s["m3"] * x.diff(t)**2) / 2
    V = s["g"] * (s["m1"] * A[1] / 2 + s["m2"] * c[1]) if "g" in s else 0
    return T, V, x


def slider_acceleration(spin=True, piston_sign=-1):
    theta, *_, P, tau = symbols("slider_crank_acceleration")
    T, V, x = slider_energies("slider_crank_acceleration", spin)
    L, w = T - V, theta.diff(t)
    return sp.Eq(L.diff(w).diff(t) - L.diff(theta), tau + piston_sign * P * x.diff(theta))


def yoke_equation(velocity=sp.sin, flywheel=1):
    theta, a, J, m1, m3, g, P, tau = symbols("scotch_yoke_motion")
    w = theta.diff(t)
    L = (flywheel * J + m1 * a**2 / 3) * w**2 / 2 + m3 * (a * velocity(theta) * w)**2 / 2 - \
        m1 * g * a * sp.sin(theta) / 2
    return sp.Eq(L.diff(w).diff(t) - L.diff(theta), tau + P * a * sp.sin(theta))


def cart_motor_equations(reaction=True):
    x, theta, M, m, l, w, g, Fax, Fay, N1, N2, F, tau = symbols("cart_pendulum_motor")
    c = sp.Matrix([x + l / 2 * sp.sin(theta), -l / 2 * sp.cos(theta)])
    FA = sp.Matrix([Fax, Fay])
    rod = m * c.diff(t, 2) - FA + sp.Matrix([0, m * g])
    arm = sp.Matrix([x, 0]) - c  # from the rod's centre to the pin
    spin = m * l**2 / 12 * theta.diff(t, 2) - tau - (arm[0] * Fay - arm[1] * Fax)
    cart = [M * x.diff(t, 2) - F + Fax, N1 + N2 - M * g - Fay]
    moment = w * (N2 - N1) - (tau if reaction else 0)
    return [*rod, spin, *cart, moment]
