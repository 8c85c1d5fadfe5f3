"""Practice: (c) ⇔ (a) for a double pendulum — the motors' torques by Newton–Euler are
Euler–Lagrange's generalized forces."""
import sympy as sp

from lib.problems.spec import Bodies, Body, Mistake, Pin, Problem, Torque, declare

s = declare(angles="theta1 theta2", positive="m1 m2 l1 l2 g",
            unknowns="F_Ox F_Oy F_Ax F_Ay tau1 tau2")
theta1, theta2, m1, m2, l1, l2, g, *_, tau1, tau2 = s
down1, down2 = (sp.sin(theta1), -sp.cos(theta1)), (sp.sin(theta2), -sp.cos(theta2))
A = (l1 * down1[0], l1 * down1[1])


def rods(k=12):
    """The two rods, with moments of inertia m l²/k about their centres."""
    return (Body("rod1", m1, m1 * l1**2 / k, (l1 / 2 * down1[0], l1 / 2 * down1[1]), theta1),
            Body("rod2", m2, m2 * l2**2 / k, (A[0] + l2 / 2 * down2[0], A[1] + l2 / 2 * down2[1]),
                 theta2))


PINS = (Pin("F_O", on="rod1", by="ground", at=(0, 0)), Pin("F_A", on="rod2", by="rod1", at=A))

PROBLEM = Problem(
    key="double_pendulum_torques", title="A double pendulum: the motors' torques",
    statement=r"""The double pendulum of *double_pendulum_pins* (uniform rods $m_1, l_1$ and
$m_2, l_2$, angles $\theta_1, \theta_2$ from the downward vertical) is driven by a motor at
$O$, torque $\tau_1$ of the ground on rod 1, and one at $A$, torque $\tau_2$ of rod 1 on rod 2
(rod 1 feels $-\tau_2$). Given the motion, find $\tau_1$ and $\tau_2$ with the Newton–Euler
equations, eliminating the pin forces: `{"tau1": ..., "tau2": ...}` (or equations linear in
them). Check: Euler–Lagrange's generalized forces are $Q_{\theta_1} = \tau_1 - \tau_2$ and
$Q_{\theta_2} = \tau_2$.""",
    symbols=s, points=12, ranges={"g": (5, 15)},
    system=Bodies(bodies=rods(), g=g, pins=PINS,
                  loads=(Torque(tau1, on="rod1"), Torque(tau2, on="rod2", by="rod1"))),
    determine=("tau1", "tau2"),
    hint="Rod 2's moment about A gives τ2; the moment of both rods about O gives τ1 — the pin "
         "forces drop out of each. Or compare with Euler–Lagrange: τ2 = Q_θ2, τ1 = Q_θ1 + Q_θ2.",
    mistakes=(
        Mistake("no_reaction", "the motor at A without its reaction on rod 1",
                "The motor at A sits between the rods: it turns rod 2 with τ2 and rod 1 with "
                "−τ2, so τ1 − τ2 is Q_θ1.",
                changes={"loads": (Torque(tau1, on="rod1"), Torque(tau2, on="rod2"))}),
        Mistake("inertia_about_end", "the rods' moment of inertia about their ends",
                "Newton–Euler's moment row is about the centre of mass: a uniform rod has "
                "m l²/12 there (m l²/3 is about its end).", changes={"bodies": rods(3)}),
    ),
)
