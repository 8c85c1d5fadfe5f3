"""Practice: the pendulum on a cart in Cartesian coordinates, with a multiplier."""
import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from lib.problems.spec import Force, Lagrangian, Mistake, Problem, declare

s = declare(coordinates="x x_p y_p", multipliers="lam", positive="M m l g", real="F")
x, x_p, y_p, lam, M, m, l, g, F = s
phi = dynamicsymbols("phi")  # the rod's angle from the vertical: how the states are drawn
T = M * s.rate(x)**2 / 2 + m * (s.rate(x_p)**2 + s.rate(y_p)**2) / 2
V = m * g * y_p
c = (x_p - x)**2 + y_p**2 - l**2

PROBLEM = Problem(
    key="cart_pendulum_cartesian", title="A pendulum on a cart: Cartesian coordinates",
    statement=r"""The cart and pendulum of Approach 1's problem ("A pendulum on a cart"), now
in the Cartesian coordinates $x$ (the cart) and $x_p, y_p$ (the bob), with a Lagrange
multiplier $\lambda$ for the rod, $c = (x_p - x)^2 + y_p^2 - l^2 = 0$ and $\bar L = T - V +
\lambda c$. Derive the three equations of motion (the constraint may be a fourth). The feedback
names a state by the rod's angle $\varphi$ from the downward vertical.""",
    symbols=s, points=10, ranges={"g": (5, 15)},
    system=Lagrangian(T=T, V=V, loads=(Force(at=(x, 0), f=(F, 0)),), constraints=(c,),
                      multipliers=(lam,),
                      sample={x_p: x + l * sp.sin(phi), y_p: -l * sp.cos(phi)}),
    determine="accelerations",
    hint="Each coordinate q gets d/dt ∂T/∂q̇ + ∂V/∂q = Q_q + λ ∂c/∂q — the cart's equation "
         "too: the rod pulls on the cart as much as on the bob.",
    mistakes=(
        Mistake("fixed_pivot", "the rod's constraint with a fixed pivot",
                "The rod hangs from the cart, not from the origin: c = (x_p − x)² + y_p² − l², "
                "so the multiplier's force acts on the cart as well (∂c/∂x = −2(x_p − x)).",
                changes={"constraints": (x_p**2 + y_p**2 - l**2,)}),
        Mistake("potential_sign", "the potential energy with the wrong sign",
                "V = +m g y_p: the bob's potential energy grows with its height.",
                changes={"V": -V}),
    ),
)
