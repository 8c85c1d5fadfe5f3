"""Practice: the cart-pendulum's small-oscillation frequency, the time scale a step resolves."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(positive="M m l g")
M, m, l, g = s

PROBLEM = Problem(
    key="cart_pendulum_frequency", title="A pendulum on a cart: the frequency a step resolves",
    statement=r"""The pendulum on a cart of *cart_pendulum_lagrange* (cart $M$, bob $m$ on a rod
of length $l$, angle $\theta$ from the downward vertical), with no force ($F = 0$), swings
about $\theta = 0$. Linearize its equations there and find the angular frequency $\omega$ of
the small oscillations — the fastest time scale a fixed RK4 step $h$ must resolve
($h\,\omega \ll 1$): `{"omega": ...}` in $M, m, l, g$.""",
    symbols=s, points=6, ranges={"g": (5, 15)},
    system=Closed(values={"omega": sp.sqrt((M + m) * g / (M * l))}),
    determine=("omega",),
    hint="Linearized: (M + m) ẍ + m l θ̈ = 0 and ẍ + l θ̈ + g θ = 0; eliminate ẍ.",
    mistakes=(
        Mistake("cart_fixed", "the frequency of a pendulum on a fixed pivot",
                "The cart recoils as the bob swings: eliminating ẍ = −m l θ̈/(M + m) "
                "raises the frequency to √((M + m) g / (M l)).",
                changes={"values": {"omega": sp.sqrt(g / l)}}),
        Mistake("masses_swapped", "the masses swapped",
                "The cart's mass M divides: a light cart recoils more, so the frequency grows "
                "as M → 0.", changes={"values": {"omega": sp.sqrt((M + m) * g / (m * l))}}),
    ),
)
