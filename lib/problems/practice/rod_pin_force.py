"""Practice: the pin force on a uniform rod pinned at one end, by Newton–Euler."""
import sympy as sp

from lib.problems.spec import Bodies, Body, Mistake, Pin, Problem, Torque, declare

s = declare(angles="theta", positive="m l g", unknowns="F_Ox F_Oy tau")
theta, m, l, g, _Fx, _Fy, tau = s
down = (sp.sin(theta), -sp.cos(theta))


def rod(arm):
    """The rod with its centre of mass at the distance ``arm`` from the pin."""
    return Body("rod", m, m * l**2 / 12, (arm * down[0], arm * down[1]), theta)


def system(arm=l / 2):
    return Bodies(bodies=(rod(arm),), g=g, pins=(Pin("F_O", on="rod", by="ground", at=(0, 0)),),
                  loads=(Torque(tau, on="rod"),))


PROBLEM = Problem(
    key="rod_pin_force", title="A rod pinned at one end: the pin force",
    statement=r"""A uniform rod of mass $m$ and length $l$ turns in a vertical plane about a pin
at its end $O = (0, 0)$, driven by a motor torque $\tau$ at the pin; $\theta$ is its angle from
the downward vertical, so its centre is at $\tfrac{l}{2}(\sin\theta,\ -\cos\theta)$. Gravity $g$
acts along $-y$. Given the motion ($\theta$, $\dot\theta$, $\ddot\theta$), find with the
Newton–Euler equations the force $F_O$ of the pin on the rod:
`{"F_O": (F_Ox, F_Oy)}`, in $\theta$, its rates and the parameters.""",
    symbols=s, points=8, ranges={"g": (5, 15)},
    system=system(),
    determine=("F_O",),
    hint="The force balance alone gives it: F_O − m g e_y = m c̈, with c̈ the centre's "
         "acceleration (tangential (l/2) θ̈, centripetal (l/2) θ̇² towards O).",
    mistakes=(
        Mistake("centre_at_end", "the rod's mass at its far end",
                "A uniform rod's centre of mass is at its middle, l/2 from the pin: its "
                "acceleration is half the tip's.", changes={"bodies": system(l).bodies}),
        Mistake("gravity_sign", "gravity with the wrong sign",
                "The weight is −m g e_y: at rest hanging down the pin holds the rod up, "
                "F_Oy = m g > 0.", changes={"g": -g}),
    ),
)
