"""Practice: (c) ⇒ (a) for a pinned rod — the combination of wrench rows that is Euler–Lagrange."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(angles="theta", positive="m l g")
theta, m, l, g = s
W = {"w_x": l / 2 * sp.cos(theta), "w_y": l / 2 * sp.sin(theta), "w_m": sp.S.One}

PROBLEM = Problem(
    key="rod_wrench_rows", title="A rod pinned at one end: Newton–Euler's rows give Lagrange's",
    statement=r"""The rod of *rod_pin_force* (mass $m$, length $l$, pinned at $O$, motor torque
$\tau$, centre $c = \tfrac{l}{2}(\sin\theta, -\cos\theta)$) has the Newton–Euler rows
$R_x = m\ddot c_x - F_{Ox}$, $R_y = m\ddot c_y + m g - F_{Oy}$ and, about its centre,
$R_m = \tfrac{m l^2}{12}\ddot\theta - \tau - (O - c)\times F_O$, and the Euler–Lagrange
equation $E = \tfrac{m l^2}{3}\ddot\theta + \tfrac{m g l}{2}\sin\theta - \tau$. Find the
weights, functions of $\theta$, with $w_x R_x + w_y R_y + w_m R_m = E$ identically (the pin
force drops out): `{"w_x": ..., "w_y": ..., "w_m": ...}`.""",
    symbols=s, points=8,
    system=Closed(values=W),
    determine=tuple(W),
    hint="The weights are the velocity's Jacobian: the centre's ∂c/∂θ for the force rows and "
         "∂θ/∂θ = 1 for the moment row — the pin force, which does no work, drops out.",
    mistakes=(
        Mistake("end_jacobian", "the Jacobian of the rod's end",
                "The force rows act at the centre of mass: their weights are ∂c/∂θ = "
                "(l/2)(cos θ, sin θ), not the tip's l (cos θ, sin θ).",
                changes={"values": W | {"w_x": l * sp.cos(theta), "w_y": l * sp.sin(theta)}}),
        Mistake("lever_sign", "the force rows' weights with the wrong sign",
                "With the weights −∂c/∂θ the pin force stays: the moment row's −(O − c) × F_O "
                "cancels only against +∂c/∂θ · (−F_O).", negate=("w_x", "w_y")),
    ),
)
