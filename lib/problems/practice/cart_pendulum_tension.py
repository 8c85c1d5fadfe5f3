"""Practice: the rod's tension of the pendulum on a cart, from the multiplier."""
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
    key="cart_pendulum_tension", title="A pendulum on a cart: the rod's tension",
    statement=r"""For the cart and pendulum in Cartesian coordinates ($x$; $x_p, y_p$), find the
rod's tension $N$ — positive when the rod pulls the bob towards the cart — as a function of
the state ($x, x_p, y_p$ and their rates) and the force $F$: the answer is
`{"N": ...}`. Hint: the rod's force on the bob is $\lambda\,\partial c/\partial(x_p, y_p)$.""",
    symbols=s, points=10, ranges={"g": (5, 15)},
    system=Lagrangian(T=T, V=V, loads=(Force(at=(x, 0), f=(F, 0)),), constraints=(c,),
                      multipliers=(lam,),
                      sample={x_p: x + l * sp.sin(phi), y_p: -l * sp.cos(phi)}),
    determine={"N": -2 * l * lam},
    hint="Solve the equations of motion with c̈ = 0 for λ; the force on the bob is "
         "2λ(x_p − x, y_p), of size 2|λ| l, and a pulling rod has λ < 0 here.",
    mistakes=(
        Mistake("tension_sign", "the tension with the wrong sign",
                "A rod that pulls the bob towards the cart is in tension, N > 0: a pendulum "
                "hanging at rest has N = m g.", negate=("N",)),
        Mistake("cart_fixed", "the tension of a pendulum on a fixed pivot",
                "The cart accelerates under F and the rod's pull: the bob's acceleration "
                "includes the cart's, so N depends on F and M.",
                changes={"constraints": (x_p**2 + y_p**2 - l**2,)}),
    ),
)
