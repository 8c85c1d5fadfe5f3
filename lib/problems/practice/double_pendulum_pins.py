"""Practice: the pin forces of a double pendulum of two uniform rods, by Newton–Euler."""
import sympy as sp

from lib.problems.spec import Bodies, Body, Mistake, Pin, Problem, Torque, declare

s = declare(angles="theta1 theta2", positive="m1 m2 l1 l2 g",
            unknowns="F_Ox F_Oy F_Ax F_Ay tau1 tau2")
theta1, theta2, m1, m2, l1, l2, g, *_, tau1, tau2 = s
down1, down2 = (sp.sin(theta1), -sp.cos(theta1)), (sp.sin(theta2), -sp.cos(theta2))
A = (l1 * down1[0], l1 * down1[1])
rod1 = Body("rod1", m1, m1 * l1**2 / 12, (l1 / 2 * down1[0], l1 / 2 * down1[1]), theta1)
rod2 = Body("rod2", m2, m2 * l2**2 / 12, (A[0] + l2 / 2 * down2[0], A[1] + l2 / 2 * down2[1]),
            theta2)

PROBLEM = Problem(
    key="double_pendulum_pins", title="A double pendulum: the pin forces",
    statement=r"""Two uniform rods hang in a vertical plane: rod 1 (mass $m_1$, length $l_1$) is
pinned to the ground at $O$, rod 2 ($m_2$, $l_2$) to the end $A$ of rod 1. $\theta_1,
\theta_2$ are the rods' angles from the downward vertical; gravity $g$ acts along $-y$. Given
the motion ($\theta_i$, $\dot\theta_i$, $\ddot\theta_i$), find with the Newton–Euler
equations the force $F_O$ of the ground on rod 1 and the force $F_A$ of rod 1 on rod 2:
`{"F_O": (F_Ox, F_Oy), "F_A": (F_Ax, F_Ay)}`.""",
    symbols=s, points=12, ranges={"g": (5, 15)},
    system=Bodies(bodies=(rod1, rod2), g=g,
                  pins=(Pin("F_O", on="rod1", by="ground", at=(0, 0)),
                        Pin("F_A", on="rod2", by="rod1", at=A)),
                  loads=(Torque(tau1, on="rod1"), Torque(tau2, on="rod2", by="rod1"))),
    determine=("F_O", "F_A"),
    hint="Rod 2's force balance gives F_A = m2 (c̈2 + g e_y); the two rods' together give "
         "F_O. The centres' accelerations follow from their positions, differentiated twice.",
    mistakes=(
        Mistake("joint_sign", "the force of rod 2 on rod 1",
                "F_A is the force of rod 1 on rod 2; rod 2 pushes rod 1 with −F_A (action and "
                "reaction).", negate=("F_A",)),
        Mistake("gravity_sign", "gravity with the wrong sign",
                "The weights are −m_i g e_y: hanging at rest, the pin at O holds the rods up, "
                "F_Oy = (m1 + m2) g > 0.", changes={"g": -g}),
    ),
)
