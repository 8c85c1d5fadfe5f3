"""Practice: the slider–crank's pin forces and the rail's normal force, by Newton–Euler."""
import sympy as sp

from lib.problems.spec import Bodies, Body, Force, Mistake, Pin, Problem, Reaction, Torque, declare

s = declare(angles="theta", positive="a b m1 m2 m3 g", real="sigma P",
            unknowns="F_Ox F_Oy F_Ax F_Ay F_Bx F_By N tau")
theta, a, b, m1, m2, m3, g, sigma, P, *_, tau = s
A = (a * sp.cos(theta), a * sp.sin(theta))
B = (a * sp.cos(theta) + sigma * sp.sqrt(b**2 - a**2 * sp.sin(theta)**2), 0)
crank = Body("crank", m1, m1 * a**2 / 12, (A[0] / 2, A[1] / 2), theta)
rod = Body("rod", m2, m2 * b**2 / 12, ((A[0] + B[0]) / 2, A[1] / 2),
           sp.atan2(-A[1], B[0] - A[0]))
piston = Body("piston", m3, 0, B)
pins = (Pin("F_O", on="crank", by="ground", at=(0, 0)), Pin("F_A", on="rod", by="crank", at=A),
        Pin("F_B", on="piston", by="rod", at=B))

PROBLEM = Problem(
    key="slider_crank_pins", title="A slider–crank: the pin forces",
    statement=r"""For the slider–crank of the torque problem, find with the Newton–Euler
equations of the three bodies, given the motion $\theta, \dot\theta, \ddot\theta$: the force
$F_O$ of the ground on the crank, $F_A$ of the crank on the rod, $F_B$ of the rod on the
piston (each a pair $(F_x, F_y)$) and the rail's normal force $N$ on the piston (along $+y$):
`{"F_O": ..., "F_A": ..., "F_B": ..., "N": ...}`.""",
    symbols=s, points=16,
    ranges={"a": (0.3, 0.9), "b": (1.2, 2.5), "sigma": [-1, 1], "g": (5, 15)},
    system=Bodies(bodies=(crank, rod, piston), pins=pins, g=g,
                  reactions=(Reaction("N", on="piston", at=B, direction=(0, 1)),),
                  loads=(Torque(tau, on="crank"), Force(at=B, f=(-P, 0), on="piston"))),
    determine=("F_O", "F_A", "F_B", "N"),
    hint="Start at the piston (F_B and N from its force balance), then the rod (F_A from its "
         "force balance; its moment balance fixes the rest), then the crank (F_O).",
    mistakes=(
        Mistake("joint_sign", "the force of the rod on the crank at A",
                "F_A is the force of the crank on the rod; the rod pushes the crank with −F_A.",
                negate=("F_A",)),
        Mistake("gravity_sign", "gravity with the wrong sign",
                "The weights are −m_i g e_y: at rest the rail pushes the piston up, N > 0.",
                changes={"g": -g}),
    ),
)
