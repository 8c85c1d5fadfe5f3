"""The Lagrangian reference against second derivations: the Euler–Lagrange equations by hand,
the energy balance along a simulated motion, the multiplier against the constraint force."""

import numpy as np
import sympy as sp

from lib.problems import lagrange, loader, reference
from lib.problems.numbers import evaluate, plain
from lib.simulate import rk4
from lib.symbols import t


def test_the_equations_are_the_hand_derived_ones():
    problem = loader.load("cart_pendulum_lagrange")
    s, system = problem.symbols, problem.system
    x, theta, *_, F = s
    L = system.T - system.V
    hand = [L.diff(q.diff(t)).diff(t) - L.diff(q) - Q for q, Q in ((x, F), (theta, 0))]
    got = lagrange.equations(system, s)
    assert all(sp.simplify(a - b) == 0 for a, b in zip(got, hand, strict=True))


def test_the_multiplier_convention_is_the_books():
    """L̄ = T − V + λc: the bob's x equation is m ẍ_p = λ ∂c/∂x_p."""
    problem = loader.load("cart_pendulum_cartesian")
    s = problem.symbols
    x, x_p, _y_p, lam, _M, m, *_ = s
    eq = lagrange.equations(problem.system, s)[1]
    assert sp.expand(eq - (m * x_p.diff(t, 2) - lam * 2 * (x_p - x))) == 0


def test_energy_balance_along_a_simulated_motion():
    """d/dt (T + V) = F ẋ for the cart and pendulum: T + V − ∫ F ẋ stays constant."""
    problem = loader.load("cart_pendulum_lagrange")
    P0 = {k: v[:1] for k, v in reference.points(problem, np.random.default_rng(4), 1).items()}
    system, s = problem.system, problem.symbols

    def rate(_, y):
        P = P0 | {"x": y[:1], "theta": y[1:2], "x_dot": y[2:3], "theta_dot": y[3:4]}
        a = lagrange.motion(system, s, P)
        return np.array([y[2], y[3], a["x_ddot"][0], a["theta_ddot"][0],
                         P0["F"][0] * y[2]])

    energy = [plain(system.T + system.V)]

    def total(y):
        P = P0 | {"x": y[:1], "theta": y[1:2], "x_dot": y[2:3], "theta_dot": y[3:4]}
        return evaluate(energy, P)[0, 0] - y[4]

    y0 = np.array([P0["x"][0], P0["theta"][0], P0["x_dot"][0], P0["theta_dot"][0], 0.0])
    _, path = rk4(rate, y0, t_end=0.5, dt=0.005)
    drift = max(abs(total(y) - total(y0)) for y in path)
    assert drift < 1e-8 * (1 + abs(total(y0)))


def test_the_tension_is_the_constraint_force_along_the_rod():
    problem = loader.load("cart_pendulum_tension")
    P = reference.points(problem, np.random.default_rng(5), 8)
    solved = lagrange.motion(problem.system, problem.symbols, P)
    # the bob's Newton equation: m p̈ = f_rod + (0, −m g); f_rod = −N (p − pivot)/l
    N = reference.values(problem, P)["N"]
    rx, ry = P["x_p"] - P["x"], P["y_p"]
    np.testing.assert_allclose(P["m"] * solved["x_p_ddot"], -N * rx / P["l"], rtol=1e-9,
                               atol=1e-9)
    np.testing.assert_allclose(P["m"] * solved["y_p_ddot"], -N * ry / P["l"] - P["m"] * P["g"],
                               rtol=1e-9, atol=1e-9)


def test_constraint_rows_hold_for_the_solved_accelerations():
    problem = loader.load("cart_pendulum_cartesian")
    P = reference.points(problem, np.random.default_rng(6), 5)
    a = lagrange.motion(problem.system, problem.symbols, P)
    (row,) = lagrange.constraint_rows(problem.system, problem.symbols, P)
    lhs = sum(values * a[k] for k, values in row["A"].items())
    np.testing.assert_allclose(lhs, row["b"], rtol=1e-9, atol=1e-9)
