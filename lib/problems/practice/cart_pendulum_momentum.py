"""Practice: the cart-pendulum's conserved horizontal momentum, a check of a simulation."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(coordinates="x", angles="theta", positive="M m l")
x, theta, M, m, l = s
xd, thd = s.rate(x), s.rate(theta)

PROBLEM = Problem(
    key="cart_pendulum_momentum", title="A pendulum on a cart: the momentum a simulation keeps",
    statement=r"""For the pendulum on a cart of *cart_pendulum_lagrange* with no force ($F = 0$),
$x$ does not appear in $L$, so $p = \partial L/\partial\dot x$ is conserved — a number an
integrator must keep constant along its steps, like the energy. Find $p$ in $\theta$, the rates
$\dot x, \dot\theta$ and the parameters: `{"p": ...}`.""",
    symbols=s, points=6,
    system=Closed(values={"p": (M + m) * xd + m * l * sp.cos(theta) * thd}),
    determine=("p",),
    hint="The bob's horizontal velocity is ẋ + l θ̇ cos θ: p is the total horizontal momentum "
         "of the cart and the bob.",
    mistakes=(
        Mistake("bob_without_cart", "the bob's velocity without the cart's",
                "The bob moves with the cart: its horizontal velocity is ẋ + l θ̇ cos θ, so "
                "p has (M + m) ẋ.",
                changes={"values": {"p": M * xd + m * l * sp.cos(theta) * thd}}),
        Mistake("sin_for_cos", "sin θ for cos θ",
                "The bob's horizontal position is x + l sin θ: its rate is ẋ + l θ̇ cos θ.",
                changes={"values": {"p": (M + m) * xd + m * l * sp.sin(theta) * thd}}),
    ),
)
