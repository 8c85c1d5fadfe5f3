"""Practice: a pendulum driven by a motor on a cart — pin, wheel and drive forces by
Newton–Euler."""
import sympy as sp

from lib.problems.spec import Bodies, Body, Mistake, Pin, Problem, Reaction, Torque, declare

s = declare(coordinates="x", angles="theta", positive="M m l w g",
            unknowns="F_Ax F_Ay N1 N2 F tau")
x, theta, M, m, l, w, g, *_, tau = s
cart = Body("cart", M, 0, (x, 0))
rod = Body("rod", m, m * l**2 / 12, (x + l / 2 * sp.sin(theta), -l / 2 * sp.cos(theta)),
           theta)
wheels = (Reaction("N1", on="cart", at=(x - w, 0), direction=(0, 1)),
          Reaction("N2", on="cart", at=(x + w, 0), direction=(0, 1)),
          Reaction("F", on="cart", at=(x, 0), direction=(1, 0)))
pin = (Pin("F_A", on="rod", by="cart", at=(x, 0)),)

PROBLEM = Problem(
    key="cart_pendulum_motor", title="A pendulum on a cart: the forces that drive it",
    statement=r"""A cart of mass $M$ (centre at $(x, 0)$, not turning) rolls on a horizontal
rail on two wheels at $(x \mp w, 0)$. A uniform rod (mass $m$, length $l$) hangs from a pin at
$(x, 0)$ at the angle $\theta$ from the downward vertical, driven by a motor on the cart that
applies the torque $\tau$ to the rod (and $-\tau$ to the cart). A horizontal force $F$ drives
the cart; gravity $g$ acts along $-y$. Given the motion $x, \theta$ and their rates and
accelerations, find with the Newton–Euler equations of the two bodies the force $F_A$ of the
cart on the rod, the wheels' normal forces $N_1$ (at $x - w$) and $N_2$ (along $+y$), $F$ and
$\tau$: `{"F_A": (F_Ax, F_Ay), "N1": ..., "N2": ..., "F": ..., "tau": ...}`.""",
    symbols=s, points=12, ranges={"g": (5, 15)},
    system=Bodies(bodies=(cart, rod), pins=pin, reactions=wheels, g=g,
                  loads=(Torque(tau, on="rod", by="cart"),)),
    determine=("F_A", "N1", "N2", "F", "tau"),
    hint="The rod's force balance gives F_A = m (c̈ + g e_y), its moment balance about its "
         "centre τ; the cart's force balance F and N1 + N2, its moment balance N2 − N1.",
    mistakes=(
        Mistake("joint_sign", "the force of the rod on the cart",
                "F_A is the force of the cart on the rod; the rod pulls the cart with −F_A.",
                negate=("F_A",)),
        Mistake("motor_reaction", "the motor's reaction on the cart left out",
                "The motor turns the rod with τ and the cart with −τ: the cart's moment balance "
                "about its centre is w (N2 − N1) = τ, so the wheels share the weight unevenly.",
                changes={"loads": (Torque(tau, on="rod"),)}),
    ),
)
